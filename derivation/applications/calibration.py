r"""Calibration: the damping constant of a contact model from one measured restitution coefficient.

Given ``eps(G) = E`` at impact velocity ``G`` and the stiffness, solve ``eps(u) = E`` for ``u`` (``eps``
decreases monotonically in ``u``): from the closed forms where the law has one (the scale-free laws a = 1 + 2b,
exactly inverted for the criterion xi, and a = b; :func:`derivation.stages.strong_damping.u_for_eps`), else by
bisection to the last bit on the certified approximant of the model's shipped generated module, or for a member
``a=P,b=Q`` without one on direct integration; then turn ``u``
into the model's damping parameter (:meth:`derivation.model.Model.damping_for`): for the paper's law
``A = u / ((3/2) rho^(2/5) G^(1/5))``.  Every calibration is checked by direct integration of the collision
with the value found.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..arbiter.integration import U_MAX, collide, physical_scales
from ..arbiter.taylor import collide_units
from ..checks import InputError, interval, positive, positive_list
from ..codegen import model_module
from ..model import VISCOELASTIC
from ..stages.strong_damping import u_for_eps

__all__ = ["Calibration", "Prediction", "calibrate", "predict", "solve_u"]


@dataclass(frozen=True)
class Prediction:
    """eps and the duration of one collision: impact speed ``g``, ``u``, ``eps``, ``collision_time``."""
    g: float
    u: float
    eps: float
    collision_time: float


@dataclass(frozen=True)
class Calibration:
    """The damping of a model for a measured eps (:func:`calibrate`), its check and its predictions.

    Attributes
    ----------
    model : derivation.model.Model
    criterion : derivation.model.Criterion
    damping, stiffness : float
        The model's two parameters (``model.parameters``: ``A`` and ``rho`` for the paper's law, ``c`` and ``k``
        otherwise).
    u, eps : float
        The dimensionless damping and the target.
    g : float or None
        The impact speed of the measurement (None where eps does not depend on g).
    collision_time : float or None
        The duration at ``g`` (None without g).
    route : str
        Where ``eps(u) = E`` was solved: ``"closed form"``, ``"certified module"`` or direct integration.
    check : float
        eps of a direct integration with the damping found (nan where u is beyond what is integrated).
    check_route : str
        In which units it was integrated.
    predictions : tuple of Prediction
        At the further speeds asked for.
    """
    model: object
    criterion: str
    damping: float
    stiffness: float
    u: float
    eps: float
    g: float | None
    collision_time: float | None
    route: str
    check: float
    check_route: str
    predictions: tuple = ()

    @property
    def parameters(self):
        """``{name: value}`` of the model's two parameters, by their names (``{"A": ..., "rho": ...}``)."""
        p, q = self.model.parameters
        return {p: self.damping, q: self.stiffness}

    @property
    def g_independent(self):
        """Whether eps of the model depends on the impact speed at all (tsuji, linear: it does not)."""
        return self.model.g_independent

#: Largest u solved by direct integration for a member without a shipped module (the arbiter's limit).
_U_DIRECT = U_MAX


def calibrate(eps, g, stiffness, model=VISCOELASTIC, criterion="xi", at=()):
    """The damping parameter of ``model`` for which ``eps(g) = eps`` at the given stiffness, plus predictions.

    ``eps(u)`` is solved on the certified evaluator (the model's shipped generated module), not by
    integrating collisions; one direct integration with the value found checks the result.

    Parameters
    ----------
    eps : float
        Measured coefficient of restitution, in (0, 1]: every eps the law reaches with the criterion (the
        shipped modules cover every u >= 0; a member ``a=P,b=Q`` is solved by integration up to u = 1000).
    g : float or None
        Impact velocity at which it was measured (positive); None where eps does not depend on g
        (``model.g_independent``: tsuji, linear).
    stiffness : float
        The model's stiffness parameter (``model.parameters[1]``): ``rho = 2 Y sqrt(R_eff) / (3 m_eff (1 - nu^2))``
        for the paper's law (see :mod:`derivation.applications.materials`), ``k`` per unit effective mass
        otherwise.
    model : str or derivation.model.Model
    criterion : {"xi", "force"}
        How the collision ends: ``force`` for codes that clip the normal force at zero (MercuryDPM, Yade).
    at : sequence of float
        Further impact velocities at which to predict ``eps`` and the duration.

    Returns
    -------
    Calibration

    Raises
    ------
    derivation.checks.InputError
        Naming the argument, for bad input or a target outside the certified range.

    Examples
    --------
    >>> r = calibrate(0.9, 1.0, 6.3e11)
    >>> f"{r.damping:.10e}", abs(r.check - 0.9) < 1e-11, sorted(r.parameters)
    ('1.1725820537e-06', True, ['A', 'rho'])
    >>> r = calibrate(0.9, 1.0, 6.3e11, criterion="force")
    >>> r.damping > 1.1725820537e-06, abs(r.check - 0.9) < 1e-11
    (True, True)
    >>> from derivation.model import model_from
    >>> r = calibrate(0.5, None, 1e6, model_from("linear"))
    >>> round(r.u, 12), r.g_independent       # 2 |ln e| / sqrt(pi^2 + ln^2 e)
    (0.430907523932, True)
    """
    p_stiffness = model.parameters[1]
    E = interval(eps, "eps", 0, 1, lo_open=True)
    k = positive(stiffness, p_stiffness)
    if g is None and not model.g_independent:
        raise InputError(f"g is needed: eps of the model {model.name} depends on the impact velocity", name="g")
    g = None if g is None else positive(g, "g")
    at = positive_list(at, "at")
    m = model_module(model)
    if m is None and g is not None:  # its duration is integrated in physical units: refused before the solve
        physical_scales(g, k, model)
    u, route = _solve(m, model, criterion, E)
    g_phys = 1.0 if g is None else g
    value = model.damping_for(u, g_phys, k)
    try:  # the check integrates in physical units where double precision allows it
        check, check_route = _check(g_phys, value, k, criterion, model, u), "physical units"
    except InputError:  # e.g. g = 1e-300: the same collision in scaled units (stiffness = g = 1)
        if u > U_MAX:  # the asymptotic piece of the module, beyond what is integrated
            check, check_route = float("nan"), f"not integrated (u = {u:.4g} > {U_MAX:g})"
        else:
            check = collide(1.0, model.damping_for(u, 1.0, 1.0), 1.0, criterion=criterion, model=model)[0]
            check_route = f"scaled units, {p_stiffness} = g = 1"
    return Calibration(model, criterion, value, k, u, E, g,
                       None if g is None else _duration(m, model, g, value, k, criterion), route, check, check_route,
                       predict(value, k, at, criterion, model))


#: Up to this u the check of the criterion xi is the Taylor-series integration of :mod:`derivation.arbiter.taylor`
#: (17 digits, a twentieth of a second, and no scipy to import); beyond it, where the strongly damped path crawls
#: back along the force-free line, scipy's DOP853 (:func:`derivation.arbiter.integration.collide`).
_TAYLOR_U = 10.0


def _check(g, value, k, criterion, model, u):
    """eps of one collision in physical units (the check of :func:`calibrate`)."""
    if criterion == "xi" and u <= _TAYLOR_U:
        physical_scales(g, k, model)  # the same refusal as the integration's, outside double precision
        return float(collide_units(g, value, k, model)[0])
    return collide(g, value, k, criterion=criterion, model=model)[0]


def _solve(m, model, criterion, E):
    """``(u, route)`` with ``eps(u) = E``: from the closed forms where the law has them (exact inverse for the
    scale-free laws and the criterion xi, else bisection on the closed form), on the shipped module, or by direct
    integration where there is neither."""
    closed = u_for_eps(model, E, criterion)
    if closed is not None:
        return float(closed), "closed form"
    if m is not None:
        top = m.RANGES[criterion]
        if top == float("inf"):  # every u: bracket by doubling (eps falls to 0 at a critical damping or as a power)
            top = 1.0
            while m.epsilon_u(top, criterion) > E:
                top *= 2
                if top > 1e300:  # pragma: no cover - eps > 0 at every double u: not a law of the family
                    raise InputError(f"eps = {E} is not reached by the model {model.name} (criterion {criterion!r})", name="eps")
        lowest = m.epsilon_u(top, criterion)
        if E < lowest:
            raise InputError(f"eps = {E} is below {lowest:.4f} = epsilon(u = {top}), the end of the certified range "
                             f"of the model {model.name} (criterion {criterion!r})", name="eps")
        return solve_u(lambda x: m.epsilon_u(x, criterion), E, top), "certified module"
    from scipy.optimize import brentq  # heavy: scipy's import costs more than most calls

    def eps_u(x):  # in scaled units: stiffness = g = 1
        return collide(1.0, model.damping_for(x, 1.0, 1.0), 1.0, criterion=criterion, model=model)[0] if x > 0 else 1.0

    top = 0.125  # bracket: double u until eps falls below the target (at most _U_DIRECT)
    while eps_u(top) > E:
        if top * 2 > _U_DIRECT:
            raise InputError(f"eps = {E} needs u > {_U_DIRECT:g} for the model {model.name}: beyond what is solved "
                             "here for a member without a shipped module", name="eps")
        top *= 2
    u = brentq(lambda x: eps_u(x) - E, 0.0, top, xtol=1e-15, rtol=1e-15)
    return u, "direct integration (no shipped module for this member)"


def _duration(m, model, g, value, k, criterion):
    if m is None:
        return collide(g, value, k, criterion=criterion, model=model)[1]
    return m.collision_time(g, value, k, criterion)


def solve_u(epsilon_u, eps, u_max):
    """The ``u`` in ``[0, u_max]`` with ``epsilon_u(u) = eps`` (``epsilon_u`` decreasing), bisected to the last bit.

    Examples
    --------
    >>> round(solve_u(lambda u: 1 - u, 0.25, 1.0), 12), solve_u(lambda u: 1 - u, 1.0, 1.0)
    (0.75, 0.0)
    """
    if eps >= 1:  # eps(0) = 1: no damping, exactly (the bisection would end at the smallest subnormal)
        return 0.0
    lo, hi = 0.0, float(u_max)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        if epsilon_u(mid) > eps:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def predict(damping, stiffness, velocities, criterion="xi", model=VISCOELASTIC):
    """``eps`` and the duration at each velocity: a tuple of :class:`Prediction`.

    On the model's shipped module (a u beyond its range raises InputError naming ``at``), or by direct
    integration for a member without one.

    Examples
    --------
    >>> [round(p.eps, 6) for p in predict(1e-6, 6.3e11, [1.0, 10.0])]
    [0.913953, 0.867653]
    """
    m = model_module(model)
    rows = []
    for v in positive_list(velocities, "at"):
        u = model.u(v, damping, stiffness)
        if m is not None:
            if not u <= m.RANGES[criterion]:
                raise InputError(f"at: g = {v!r} gives u = {u:.6g}, beyond {m.RANGES[criterion]!r}, the end of the "
                                 f"certified range (criterion {criterion!r})", name="at")
            e, t = m.epsilon(v, damping, stiffness, criterion), m.collision_time(v, damping, stiffness, criterion)
        else:
            e, t, _ = collide(v, damping, stiffness, criterion=criterion, model=model)
        rows.append(Prediction(v, u, float(e), float(t)))
    return tuple(rows)
