r"""Calibration: the dissipative constant ``A`` from one measured restitution coefficient.

Given ``eps(G) = E`` at impact velocity ``G`` and ``rho``, solve ``eps(u) = E`` for
``u`` (``eps`` decreases monotonically in ``u``; bisection to the last bit on
the certified approximant of the default generated module) and
return ``A = u / ((3/2) rho^(2/5) G^(1/5))``.  Every calibration is checked by
direct integration of the collision with the A found.
"""

from __future__ import annotations

from ..arbiter.integration import collide
from ..checks import positive
from ..model import CRITERIA, scaled_velocity

__all__ = ["calibrate", "calibrate_model", "predict", "solve_u"]


def calibrate(eps, g, rho, at=(), criterion="xi"):
    """``A`` such that ``epsilon(g) = eps`` for the given ``rho``, plus predictions.

    ``eps(u)`` is solved on the certified evaluator (the shipped generated
    module), not by integrating collisions; one direct integration with the A
    found checks the result.

    Parameters
    ----------
    eps : float
        Measured coefficient of restitution, in (0, 1], down to the end of the shipped module's range
        (0.095 for the criterion ``xi``, 0.093 for ``force``).
    g : float
        Impact velocity at which it was measured (positive).
    rho : float
        ``2 Y sqrt(R_eff) / (3 m_eff (1 - nu^2))`` (see :mod:`derivation.applications.materials`).
    at : sequence of float
        Further impact velocities at which to predict ``eps`` and ``t_c``.
    criterion : {"xi", "force"}
        How the collision ends: ``force`` for codes that clip the normal force at zero (MercuryDPM, Yade).

    Returns
    -------
    dict
        ``A``, ``rho``, ``u``, ``collision_time`` at ``g``, ``check`` (eps from
        direct integration with the A found), ``check_route``, ``criterion`` and ``predictions``.

    Raises
    ------
    ValueError
        Naming the argument, for bad input or a target outside the certified
        range (``eps`` below ``epsilon_u(RANGES[criterion])``).

    Examples
    --------
    >>> r = calibrate(0.9, 1.0, 6.3e11)
    >>> f"{r['A']:.10e}", abs(r["check"] - 0.9) < 1e-11
    ('1.1725820537e-06', True)
    >>> r = calibrate(0.9, 1.0, 6.3e11, criterion="force")
    >>> r["A"] > 1.1725820537e-06, abs(r["check"] - 0.9) < 1e-11
    (True, True)
    """
    from ..checks import choice, interval
    from ..codegen import default_module

    E = interval(eps, "eps", 0, 1, lo_open=True)
    g = positive(g, "g")
    rho = positive(rho, "rho")
    criterion = choice(criterion, "criterion", CRITERIA)
    at = [positive(v, "at") for v in at]
    m = default_module()
    top = m.RANGES[criterion]
    lowest = m.epsilon_u(top, criterion)
    if E < lowest:
        raise ValueError(f"eps = {E} is below {lowest:.4f} = epsilon(u = {top}), the end of the certified range "
                         f"(criterion {criterion!r})")
    u = solve_u(lambda x: m.epsilon_u(x, criterion), E, top)
    A = u / scaled_velocity(g, 1.0, rho)
    try:  # the check integrates in physical units where double precision allows it
        check, route = collide(g, A, rho, criterion=criterion)[0], "physical units"
    except ValueError:  # e.g. g = 1e-300: the same collision in scaled units (rho = g = 1, A = u / (3/2))
        check, route = collide(1.0, u / 1.5, 1.0, criterion=criterion)[0], "scaled units, rho = g = 1"
    return {
        "A": A,
        "rho": rho,
        "u": u,
        "eps": E,
        "g": g,
        "criterion": criterion,
        "collision_time": m.collision_time(g, A, rho, criterion),
        "check": check,
        "check_route": route,
        "predictions": predict(A, rho, at, criterion),
    }


def solve_u(epsilon_u, eps, u_max):
    """The ``u`` in ``[0, u_max]`` with ``epsilon_u(u) = eps`` (``epsilon_u`` decreasing), bisected to the last bit.

    Examples
    --------
    >>> round(solve_u(lambda u: 1 - u, 0.25, 1.0), 12)
    0.75
    """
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


def predict(A, rho, velocities, criterion="xi"):
    """``eps`` and ``t_c`` at each velocity: list of dicts (``u`` beyond the range raises ValueError).

    Examples
    --------
    >>> [round(p["eps"], 6) for p in predict(1e-6, 6.3e11, [1.0, 10.0])]
    [0.913953, 0.867653]
    """
    from ..codegen import default_module

    m = default_module()
    rows = []
    for v in velocities:
        v = positive(v, "at")
        rows.append({"g": v, "u": scaled_velocity(v, A, rho), "eps": m.epsilon(v, A, rho, criterion),
                     "collision_time": m.collision_time(v, A, rho, criterion)})
    return rows


def calibrate_model(eps, g, k, model, criterion="xi", at=()):
    """The damping constant ``c`` of a contact model for which ``eps(g) = eps`` at stiffness ``k``.

    Per unit effective mass the law is ``xi'' + k xi^a + c xi^b xi' = 0`` and
    ``u = c k^(-(b+1)/(a+1)) g^gamma`` (CONVENTIONS.md).  ``eps(u) = eps`` is solved
    on the model's shipped certified module (bisection; for a member given as
    ``a=P,b=Q``, which has none, on direct integration in scaled units), and
    the result is checked by one direct integration in physical units.  For
    models whose eps does not depend on g (``gamma = 0``: tsuji, linear) ``g`` may
    be None: ``c / sqrt(k)`` is then all that eps fixes.

    Returns
    -------
    dict
        ``c``, ``u``, ``k``, ``g``, ``eps``, ``model``, ``criterion``, ``g_independent``,
        ``collision_time`` (None without g), ``check`` (eps by direct integration), ``route``
        and ``predictions`` (eps and duration at the velocities ``at``).

    Examples
    --------
    >>> r = calibrate_model(0.5, None, 1e6, "linear")
    >>> round(r["u"], 12), r["g_independent"]       # 2 |ln e| / sqrt(pi^2 + ln^2 e)
    (0.430907523932, True)
    >>> r = calibrate_model(0.8, 2.0, 1e5, "hertz-dashpot", "force")
    >>> abs(r["check"] - 0.8) < 1e-11
    True
    """
    from ..arbiter.integration import collide_model
    from ..checks import choice, interval
    from ..codegen import model_module
    from ..model import model_from

    model = model_from(model)
    E = interval(eps, "eps", 0, 1, lo_open=True)
    k = positive(k, "k")
    criterion = choice(criterion, "criterion", CRITERIA)
    gamma = float(model.velocity_exponent)
    g_independent = gamma == 0
    if g is None and not g_independent:
        raise ValueError(f"g is needed: eps of the model {model.name} depends on the impact velocity")
    g = None if g is None else positive(g, "g")
    at = [positive(v, "at") for v in at]
    a, b = float(model.a), float(model.b)
    m = model_module(model)
    if m is not None:
        top = m.RANGES[criterion]
        lowest = m.epsilon_u(top, criterion)
        if E < lowest:
            raise ValueError(f"eps = {E} is below {lowest:.4f} = epsilon(u = {top}), the end of the certified range "
                             f"of the model {model.name} (criterion {criterion!r})")
        u = solve_u(lambda x: m.epsilon_u(x, criterion), E, top)
        route = "certified module"
    else:
        from scipy.optimize import brentq

        def eps_u(x):
            return collide_model(a, b, 1.0, 1.0, x, criterion)[0] if x > 0 else 1.0

        top = 0.125  # bracket: double u until eps falls below the target (at most u = 1)
        while eps_u(top) > E:
            if top >= 1.0:
                raise ValueError(f"eps = {E} needs u > 1 for the model {model.name}: beyond what is solved here "
                                 "for a member without a shipped module")
            top *= 2
        u = brentq(lambda x: eps_u(x) - E, 0.0, top, xtol=1e-15, rtol=1e-15)
        route = "direct integration (no shipped module for this member)"
    g_phys = 1.0 if g is None else g
    c = u * k ** ((b + 1) / (a + 1)) * g_phys ** -gamma
    check = collide_model(a, b, g_phys, k, c, criterion)[0]

    def duration(v):
        return collide_model(a, b, v, k, c, criterion)[1] if m is None else m.collision_time(v, c, k, criterion)

    predictions = []
    for v in at:
        uv = c * k ** (-(b + 1) / (a + 1)) * v**gamma
        e_v = m.epsilon(v, c, k, criterion) if m is not None else collide_model(a, b, v, k, c, criterion)[0]
        predictions.append({"g": v, "u": uv, "eps": e_v, "collision_time": duration(v)})
    return {"model": model, "criterion": criterion, "c": c, "u": u, "k": k, "g": g, "eps": E,
            "g_independent": g_independent, "collision_time": None if g is None else duration(g),
            "check": check, "route": route, "predictions": predictions}
