r"""Direct integration of an adhesive collision: an attraction while the spheres overlap.

Every law of the family with an adhesive force ``f(xi)`` per unit effective mass added while ``xi > 0``
(:mod:`derivation.adhesion`: DMT's constant, LIGGGHTS's sjkr and sjkr2; a number is DMT's ``f`` itself),

    xi'' + k xi^a + c xi^b xi' = f(xi),   xi(0) = 0,  xi'(0) = g,

the contact ending when ``xi`` returns to 0 (criterion ``xi``).  Undamped, the attraction is conservative inside
the contact and eps = 1.  Damped, the spheres may not come back: the mechanical energy per unit mass

    E = xi'^2 / 2 + k xi^(a+1) / (a+1) - W(xi),   W(xi) = integral_0^xi f

only falls (``dE/dt = -c xi^b xi'^2``), and at ``xi = 0`` it is ``xi'^2 / 2 >= 0``; so once ``E < 0`` the spheres
can never part.  That is the certificate of sticking (:func:`collide_dmt`), and the sticking velocity ``g_s`` is
the speed below which it is reached (:func:`sticking_velocity`, bisection on the integration).

Scaled with the undamped maximum overlap ``X = (g^2/k)^(1/(a+1))`` and the time ``X/g``, the DMT eps depends on
the model's ``u`` and on one adhesion group, ``w = f X / g^2`` (for Hertz, ``w = f k^(-2/5) g^(-6/5)``): large
speeds are weak adhesion.

Examples
--------
>>> r = collide_dmt(1.0, 0.0, 1.0, 0.3)      # undamped: the attraction gives back what it takes
>>> round(r.eps, 9), r.stuck
(1.0, False)
>>> collide_dmt(0.05, 0.5, 1.0, 0.3).stuck    # damped, slow and sticky: the spheres stay together
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..adhesion import adhesion_from
from ..checks import InputError, nonnegative, positive
from ..model import VISCOELASTIC

__all__ = ["AdhesiveCollision", "collide_adhesive", "collide_dmt", "collide_jkr", "sticking_velocity",
           "jkr_sticking_velocity", "adhesion_group", "U_STICK"]

#: The largest u at which :func:`sticking_velocity` looks for the spheres to part: a law still stuck there (the
#: paper's at strong damping, where eps ~ 5.2 u^-5) is taken to stick at every speed (the integration costs
#: seconds a collision beyond it).
U_STICK = 100.0


@dataclass(frozen=True)
class AdhesiveCollision:
    """One adhesive collision: ``eps`` (0 when stuck), the ``duration`` (inf when stuck), the maximum overlap,
    whether the spheres ``stuck``, and the time the energy certificate ``E < 0`` was reached (None if never)."""
    eps: float
    duration: float
    xi_max: float
    stuck: bool
    certified_at: float | None


def adhesion_group(g, stiffness, adhesion, model=VISCOELASTIC):
    """``w = f X / g^2`` with ``X = (g^2/k)^(1/(a+1))``: the adhesion relative to the impact (eps depends on u
    and w alone).

    Examples
    --------
    >>> round(adhesion_group(2.0, 1.0, 0.5), 12) == round(0.5 * 2.0 ** -1.2, 12)   # Hertz: f k^(-2/5) g^(-6/5)
    True
    """
    a = float(model.a)
    return adhesion * (g * g / stiffness) ** (1.0 / (a + 1.0)) / (g * g)


def collide_adhesive(g, damping, stiffness, adhesion, model=VISCOELASTIC, rtol=1e-12, clip=False, cap=False):
    """Integrate one collision with the attraction ``adhesion`` while the spheres overlap.

    Parameters
    ----------
    g : float
        Relative normal impact speed, positive.
    damping, stiffness : float
        The model's parameters (the paper's law: ``A`` and ``rho``; otherwise ``c`` and ``k``).
    adhesion : float or derivation.adhesion.AdhesiveTerm
        The attraction per unit effective mass: a number is DMT's constant ``f`` (non-negative, 0: the law without
        it); a term (:func:`derivation.adhesion.adhesive_term`, ``per_mass`` the effective mass) any adhesive law.
    model : derivation.model.Model
    rtol : float
        Relative tolerance of DOP853.
    clip : bool
        Whether the law's own force ``k xi^a + c xi^b xi'`` is clipped at zero (Kratos's DMT law: the damping may
        not pull; the attraction is added after the clip).  The energy still only falls: where the clip acts the
        spheres separate and the elastic force's power is negative.
    cap : bool
        Yade's cap (``Law2_ScGeom_MindlinPhys_Mindlin`` with ``includeAdhesion``): where the total force is
        tensile, the damping force is limited to the attraction ``F_a(xi)`` in magnitude.  Still dissipative.

    Returns
    -------
    AdhesiveCollision

    Examples
    --------
    >>> from derivation.arbiter.integration import collide
    >>> round(collide_adhesive(1.0, 0.2, 1.0, 0.0).eps - collide(1.0, 0.2, 1.0)[0], 9)   # no adhesion: today's law
    0.0
    >>> from derivation.adhesion import adhesive_term
    >>> sjkr = adhesive_term("sjkr", 1.0, 1.0)        # per unit mass: k = 1, a unit sphere on a wall
    >>> round(collide_adhesive(1.0, 0.0, 1.0, sjkr).eps, 9)   # undamped: what the attraction takes it gives back
    1.0
    """
    from scipy.integrate import solve_ivp  # heavy: scipy's import costs more than most calls

    g = positive(g, "g")
    p0, p1 = model.parameters
    damping = nonnegative(damping, p0)
    k = positive(stiffness, p1)
    term = adhesion_from(adhesion)
    c = model.damping(damping, k)
    a, b = float(model.a), float(model.b)
    X = (g * g / k) ** (1.0 / (a + 1.0))
    T = X / g
    force, work = term.force, term.work

    def motion(t, y):
        x = max(y[0], 0.0)
        if cap:
            pull, damp = force(y[0]), c * x**b * y[1]
            if k * x**a + damp - pull < 0 and abs(damp) > pull:
                damp = math.copysign(pull, damp)
            return [y[1], pull - k * x**a - damp]
        own = k * x**a + c * x**b * y[1]
        return [y[1], force(y[0]) - (max(own, 0.0) if clip else own)]

    def apart(t, y):
        return y[0] if t > 0 else 1.0

    def energy(t, y):
        x = max(y[0], 0.0)
        return 0.5 * y[1] ** 2 + k * x ** (a + 1) / (a + 1) - work(x)

    def turning(t, y):  # the maximum: xi' from + to -
        return y[1]

    def back(t, y):     # xi' from - to +: the spheres turn back inside (stuck) or, past a missed exit, outside
        return y[1]

    apart.terminal, apart.direction = True, -1
    energy.terminal, energy.direction = True, -1
    turning.terminal, turning.direction = False, -1
    back.terminal, back.direction = True, 1
    # the right-hand side is continued smoothly beyond xi = 0 (DMT's attraction on): a step may then cross xi = 0
    # and come back within itself, and the exit is missed by the sign test; the turn back (event "back") is not,
    # and where it lies at xi < 0 the exit is the zero of xi before it, found on the dense output
    sol = solve_ivp(motion, (0.0, 1e8 * T), [0.0, g], method="DOP853", rtol=rtol, atol=[1e-15 * X, 1e-15 * g],
                    events=(apart, energy, turning, back), dense_output=True)
    x_max = float(sol.y_events[2][0][0]) if sol.t_events[2].size else float(sol.y[0].max())
    firsts = {name: float(sol.t_events[i][0]) for i, name in enumerate(("apart", "energy", "turning", "back"))
              if sol.t_events[i].size}
    firsts.pop("turning", None)
    if not firsts:  # pragma: no cover - the energy certificate or the end is always reached
        raise InputError("the collision neither ended nor stuck within 1e8 collision times")
    first = min(firsts, key=firsts.get)
    if first == "apart":
        return AdhesiveCollision(-float(sol.y_events[0][0][1]) / g, firsts["apart"], x_max, False, None)
    if first == "back" and sol.y_events[3][0][0] < 0:  # out and back within a step: the exit before the turn
        from scipy.optimize import brentq  # heavy: only here

        t_turn = firsts["back"]
        t_in = float(sol.t_events[2][0]) if sol.t_events[2].size else 0.0
        t_exit = brentq(lambda t: sol.sol(t)[0], t_in, t_turn, xtol=1e-15 * T, rtol=1e-15)
        return AdhesiveCollision(-float(sol.sol(t_exit)[1]) / g, t_exit, x_max, False, None)
    return AdhesiveCollision(0.0, math.inf, x_max, True, firsts.get("energy", firsts.get("back")))


def collide_dmt(g, damping, stiffness, adhesion, model=VISCOELASTIC, rtol=1e-12):
    """:func:`collide_adhesive` with DMT's constant attraction ``adhesion`` (``f``, per unit effective mass).

    Examples
    --------
    >>> r = collide_dmt(0.05, 0.5, 1.0, 0.3)
    >>> r.stuck, r.eps, r.duration
    (True, 0.0, inf)
    """
    return collide_adhesive(g, damping, stiffness, nonnegative(adhesion, "adhesion"), model, rtol)


def sticking_velocity(damping, stiffness, adhesion, model=VISCOELASTIC, rel=1e-10, clip=False, cap=False):
    """The speed ``g_s`` below which the spheres stick (bisection on :func:`collide_adhesive`, each stuck side
    certified by the energy), to the relative tolerance ``rel``: the lowest speed above which they part.  A law
    whose damping grows with the speed (the paper's: at strong damping the rebound speed saturates while the work
    of adhesion grows with the overlap) may stick at every speed: then a ValueError names ``adhesion``.

    Returns
    -------
    float
        ``g_s`` (0.0 without adhesion or without damping: nothing sticks).

    Examples
    --------
    >>> gs = sticking_velocity(0.5, 1.0, 0.3)
    >>> collide_dmt(0.99 * gs, 0.5, 1.0, 0.3).stuck, collide_dmt(1.01 * gs, 0.5, 1.0, 0.3).stuck
    (True, False)
    """
    p0, p1 = model.parameters
    damping = nonnegative(damping, p0)
    k = positive(stiffness, p1)
    term = adhesion_from(adhesion)
    if term.value == 0 or damping == 0:
        return 0.0
    a = float(model.a)
    return _bisect(lambda g: collide_adhesive(g, damping, k, term, model, clip=clip, cap=cap).stuck,
                   _speed_scale(term, k, a),
                   lambda g: model.u(g, damping, k), model.u_formula, rel)


def _bisect(stuck, g, u_of, u_text, rel):
    """The speed between stuck and free (``stuck(g)``), from the start ``g``, to the relative tolerance ``rel``;
    a law still stuck at ``u = U_STICK`` is refused (it may stick at every speed)."""
    lo, hi = None, None
    for _ in range(200):  # bracket: stuck at lo, free at hi
        if stuck(g):
            lo, g = g, 2.0 * g
            # where the damping grows with the speed (the paper's law: u ~ g^(1/5)) the rebound speed saturates
            # while the work of adhesion grows with the overlap: such a law may stick at every speed
            if not u_of(g) <= U_STICK:
                raise InputError(f"adhesion: the spheres stick at every speed tried, up to u = {u_text} = "
                                 f"{U_STICK:g} (g = {lo:.6g}): no sticking velocity below it", name="adhesion")
        else:
            hi, g = g, 0.5 * g
        if lo is not None and hi is not None:
            break
    else:  # pragma: no cover
        raise InputError("no sticking velocity found between the speeds tried")
    while hi - lo > rel * hi:
        mid = 0.5 * (lo + hi)
        if stuck(mid):
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def collide_jkr(g, damping, stiffness, contact, model=VISCOELASTIC, rtol=1e-12):
    """Integrate one JKR collision (:class:`derivation.adhesion.JKRContact`, per unit effective mass) with the
    damping of ``model`` written in the contact radius: ``c (a^2/R)^b delta'`` (for Hertz ``a^2 = R delta``: the
    law's own ``c xi^b xi'``; the paper's law is LAMMPS's ``damping viscoelastic``, ``eta_n0 m_eff a delta'``).

    ``stiffness`` is the model's (the paper's ``rho``), used for the damping's units and the scales; the elastic
    force is the contact's.  The spheres snap in at ``delta = 0`` and part at ``-contact.pull_off``; stuck is
    certified by the energy ``delta'^2/2 + potential(delta) < 0``: the work needed to reach the pull-off point
    exceeds what is left.

    Returns
    -------
    AdhesiveCollision
        ``eps`` the relative speed at the pull-off point over ``g`` (0 when stuck).

    Examples
    --------
    >>> from derivation.adhesion import JKRContact
    >>> from derivation.arbiter.integration import collide
    >>> hertz = JKRContact(0.75, 1.0, 0.0)          # (4/3) E sqrt(R) = 1: k = 1 per unit mass, no adhesion
    >>> round(collide_jkr(1.0, 0.2, 1.0, hertz).eps - collide(1.0, 0.2, 1.0)[0], 9)
    0.0

    Undamped, the energy of the snap-in is lost at the snap-off (JKR's hysteresis): ``eps^2 = 1 + 2 U(0)/g^2``
    with ``U(0) = potential(0) < 0``, and below ``sqrt(-2 U(0))`` the spheres stick without any damping:

    >>> c = JKRContact(0.75, 1.0, 0.01)
    >>> round(collide_jkr(1.0, 0.0, 1.0, c).eps - math.sqrt(1 + 2 * c.potential(0.0)), 10)
    0.0
    """
    from scipy.integrate import solve_ivp  # heavy: scipy's import costs more than most calls

    g = positive(g, "g")
    p0, p1 = model.parameters
    damping = nonnegative(damping, p0)
    k = positive(stiffness, p1)
    c = model.damping(damping, k)
    b = float(model.b)
    R, end = contact.R, contact.pull_off
    X = (g * g / k) ** (1.0 / (float(model.a) + 1.0))
    T = X / g

    def motion(t, y):
        a = contact.radius(y[0])
        return [y[1], -contact.force(y[0]) - c * (a * a / R) ** b * y[1]]

    def apart(t, y):
        return y[0] + end if t > 0 else 1.0

    def energy(t, y):
        return 0.5 * y[1] ** 2 + contact.potential(y[0])

    def back(t, y):
        return y[1]

    apart.terminal, apart.direction = True, -1
    energy.terminal, energy.direction = True, -1
    back.terminal, back.direction = True, 1
    scale = X + end
    sol = solve_ivp(motion, (0.0, 1e8 * T), [0.0, g], method="DOP853", rtol=rtol, atol=[1e-15 * scale, 1e-15 * g],
                    events=(apart, energy, back), dense_output=True)
    firsts = {name: float(sol.t_events[i][0]) for i, name in enumerate(("apart", "energy", "back"))
              if sol.t_events[i].size}
    x_max = float(sol.y[0].max())
    if not firsts:  # pragma: no cover
        raise InputError("the collision neither ended nor stuck within 1e8 collision times")
    first = min(firsts, key=firsts.get)
    if first == "apart":
        return AdhesiveCollision(-float(sol.y_events[0][0][1]) / g, firsts["apart"], x_max, False, None)
    if first == "back" and sol.y_events[2][0][0] < -end:  # out beyond the pull-off point and back within a step
        from scipy.optimize import brentq  # heavy: only here

        t_exit = brentq(lambda t: sol.sol(t)[0] + end, 0.0 if sol.t.size < 3 else sol.t[1], firsts["back"],
                        xtol=1e-15 * T, rtol=1e-15)
        return AdhesiveCollision(-float(sol.sol(t_exit)[1]) / g, t_exit, x_max, False, None)
    return AdhesiveCollision(0.0, math.inf, x_max, True, firsts.get("energy", firsts.get("back")))


def jkr_sticking_velocity(damping, stiffness, contact, model=VISCOELASTIC, rel=1e-10):
    """The speed below which a JKR contact sticks (bisection on :func:`collide_jkr`, stuck sides certified by the
    energy); undamped it is ``sqrt(-2 potential(0))`` exactly (the elastic JKR limit).

    Examples
    --------
    >>> from derivation.adhesion import JKRContact
    >>> c = JKRContact(0.75, 1.0, 0.01)
    >>> gs = jkr_sticking_velocity(0.5, 1.0, c, rel=1e-6)
    >>> collide_jkr(0.99 * gs, 0.5, 1.0, c).stuck, collide_jkr(1.01 * gs, 0.5, 1.0, c).stuck
    (True, False)
    """
    p0, p1 = model.parameters
    damping = nonnegative(damping, p0)
    k = positive(stiffness, p1)
    if contact.gamma == 0:
        return 0.0
    # start where the snap-in energy, about the pull-off work, matches the kinetic energy
    g0 = math.sqrt(max(-2.0 * contact.potential(0.0), 1e-300))
    return _bisect(lambda g: collide_jkr(g, damping, k, contact, model).stuck, g0, lambda g: model.u(g, damping, k),
                   model.u_formula, rel)


def _speed_scale(term, k, a):
    """A speed at which the attraction matters as much as the elastic force (where the bracket starts): DMT's
    ``w = 1``; an attraction growing like ``kappa xi`` balances ``k xi^a`` at ``X = (kappa/k)^(1/(a-1))``."""
    if term.constant:
        f = term.force(0.0)
        return (f * k ** (-1.0 / (a + 1.0))) ** ((a + 1.0) / (2.0 * a))
    h = 1e-9 * term.r1
    if term.kind == "jkr-kratos":   # c xi^(3/4) balances k xi^a at X = (c/k)^(1/(a - 3/4))
        X = (term.force(h) / h**0.75 / k) ** (1.0 / (a - 0.75))
        return math.sqrt(2.0 * k * X ** (a + 1.0) / (a + 1.0))
    kappa = term.force(h) / h
    if a == 1.0 or kappa == 0:
        return 1.0
    X = (kappa / k) ** (1.0 / (a - 1.0))
    return math.sqrt(2.0 * k * X ** (a + 1.0) / (a + 1.0))
