r"""Direct numerical integration of the collision in physical units: the arbiter of every series.

The paper's first equation (xitaylor),

    xi'' + rho (xi^(3/2) + (3/2) A sqrt(xi) xi') = 0,   xi(0) = 0,  xi'(0) = g,

and every member ``xi'' + k xi^a + c xi^b xi' = 0`` of the family of contact
models (:mod:`derivation.model`) is integrated as it stands, in the user's
units, independently of the series.  The right-hand side is not smooth at
``xi = 0`` (``xi^(1/2)``), which spoils the error control of a Runge-Kutta
method at the start and at the end of the collision.  Near ``xi = 0`` the
integration therefore uses ``z = xi^(1/m)`` (``m`` the common denominator of
``a`` and ``b``; ``z = sqrt(xi)`` for the paper's law) as the independent
variable and ``P = xi'^2`` and ``t`` as dependent ones:

    dP/dz = m z^(m-1) (-2 k z^(m a) -/+ 2 c z^(m b) sqrt(P)),   dt/dz = +/- m z^(m-1) / sqrt(P),

(upper signs on the way in, ``xi' > 0``), which is smooth.  Between
``xi = xi_s`` on the way in and on the way out (through the maximum, where
``xi' = 0`` but ``xi > 0``) it integrates ``(xi, xi')`` in time.  ``xi_s`` is
a quarter of the undamped maximum compression, or where the speed has halved
if that comes first (strong damping).

The three phases are written once (:func:`phases`), for any number type, and
run by scipy's DOP853 (:func:`collide`, in physical units) and by mpmath's
Taylor integrator (:func:`collide_scaled_mp`).

Two separation criteria (CONVENTIONS.md): ``"xi"``, the collision ends when
``xi`` returns to 0 (the paper); ``"force"``, the spheres separate when the
contact force ``k xi^a + c xi^b xi'`` first vanishes on the way out.

For the criterion force the force ``F = k xi^a + c xi^b xi'`` is integrated
as a state of its own from ``xi_s`` on (:func:`force_rate`),

    F' = k a xi^(a-1) xi' + c b xi^(b-1) xi'^2 - c xi^b F,

and the separation is its zero.  Computed from ``(xi, xi')`` instead, F is a
difference of two terms each ``u`` times larger than F where the strongly
damped path crosses the force-free line, at a grazing angle: the state's
relative error ``rtol`` became an error of ``rtol u^2`` or so in the
separation time (4e-9 of the duration at u = 100, 3e-6 at u = 900 for
hertz-dashpot).  Tracked by its own equation, F keeps its relative accuracy
(the source terms have the state's relative error), and the zero is simple.
"""

from __future__ import annotations

import math
from fractions import Fraction

import mpmath
import numpy as np

from ..checks import InputError, nonnegative, positive
from ..model import VISCOELASTIC
from .strong_damping import critical_damping

__all__ = ["physical_scales", "collide", "collide_scaled_mp", "collide_many", "trajectory", "phases", "force_rate", "outward_state_mp",
           "U_MAX"]

#: Largest u integrated (for the paper's law u = (3/2) A rho^(2/5) g^(1/5)): eps of the paper's law is ~ 5.2 u^(-5)
#: there for the criterion xi (1e-15 at u = 1000), ~ u^(-5/3) for the force (:mod:`derivation.stages.strong_damping`).
#: Past a law's critical damping (criterion xi) nothing is integrated: eps = 0, the duration is infinite.
U_MAX = 1000.0


def phases(a, b, k, c, m, sqrt):
    """Right-hand sides of the three phases of ``xi'' + k xi^a + c xi^b xi' = 0`` (any number type).

    ``m`` is the integer with ``m a``, ``m b`` integers; ``sqrt`` the square root of the number type.
    Returns ``(inward, motion, outward, force)``: ``inward(z, (P, t))`` and ``outward(z, (P, t))`` in
    ``z = xi^(1/m)`` (``outward`` as a function of decreasing z), ``motion(t, (xi, v))`` in time, and
    ``force(xi, v)`` the contact force divided by ``xi^b``.

    Examples
    --------
    >>> import math
    >>> inward, motion, outward, force = phases(1.5, 0.5, 1.0, 0.0, 2, math.sqrt)
    >>> inward(1.0, [4.0, 0.0])   # dP/dz = 2 z (-2 z^3), dt/dz = 2 z / sqrt(P)
    [-4.0, 1.0]
    """
    pa, pb = round(m * a), round(m * b)
    ab = a - b

    def inward(z, y):
        s = sqrt(y[0]) if y[0] > 0 else 0 * y[0]
        w = m * z ** (m - 1)
        return [w * (-2 * k * z**pa - 2 * c * z**pb * s), w / s]

    def outward(z, y):  # along decreasing z, xi' = -sqrt(P)
        s = sqrt(y[0]) if y[0] > 0 else 0 * y[0]
        w = m * z ** (m - 1)
        return [w * (-2 * k * z**pa + 2 * c * z**pb * s), -w / s]

    def motion(t, y):
        xi, v = y
        xi = xi if xi > 0 else 0 * xi
        return [v, -k * xi**a - c * xi**b * v]

    def force(xi, v):  # (k xi^a + c xi^b v) / xi^b
        return k * xi**ab + c * v

    return inward, motion, outward, force


def force_rate(a, b, k, c):
    """``F'(xi, xi', F)`` of the contact force ``F = k xi^a + c xi^b xi'`` along a path of the equation of motion
    (``xi'' = -F``), for floats.

    Examples
    --------
    >>> rate = force_rate(1.0, 0.0, 4.0, 1.0)   # F = 4 xi + xi': F' = 4 xi' - F
    >>> rate(0.5, 2.0, 3.0)
    5.0
    """
    def rate(xi, v, F):
        return k * a * xi ** (a - 1) * v + (c * b * xi ** (b - 1) * v * v if b else 0.0) - c * xi**b * F
    return rate


def _denominator(a, b):
    m = 1
    for q in (Fraction(a), Fraction(b)):
        m = m * q.denominator // math.gcd(m, q.denominator)
    return m


def _time_events(xi_s):
    """Events of the time-domain phase: back at ``xi_s`` on the way out (terminal), and the maximum."""
    def leaving(t, y):
        return y[0] - xi_s

    leaving.terminal, leaving.direction = True, -1

    def maximum(t, y):
        return y[1]

    maximum.direction = -1
    return leaving, maximum


def _switch_point(inward, g, z_quarter, atol, opts):
    """Where phase 1 hands over to the time domain: ``z_quarter``, or earlier where the speed has halved."""
    from scipy.integrate import solve_ivp  # heavy: scipy's import costs more than most calls

    def slowed(z, y):
        return y[0] - 0.25 * g * g

    slowed.terminal = True
    one = solve_ivp(inward, (0.0, z_quarter), [g * g, 0.0], atol=atol, events=slowed, **opts)
    return float(one.t_events[0][0]) if len(one.t_events[0]) else z_quarter


def physical_scales(g, stiffness, model=VISCOELASTIC):
    """``(xi_m0, t_scale)``: the undamped maximum compression and ``xi_m0 / g``, the scales of a collision in
    physical units; an InputError naming ``g`` and the stiffness where double precision cannot integrate it.

    Examples
    --------
    >>> physical_scales(1.0, 1.25)
    (1.0, 1.0)
    >>> physical_scales(1e-300, 6.3e11)
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: g and rho give a compression of 0 and a time scale of 0, outside what double precision integrates in physical units; rescale the units
    """
    a = float(model.a)
    with np.errstate(all="ignore"):
        xi_m0 = ((a + 1) * g * g / (2 * stiffness)) ** (1 / (a + 1))  # undamped maximum compression
        t_scale = xi_m0 / g
    if not (1e-250 < xi_m0 < 1e250 and 1e-250 < t_scale < 1e250 and g * g > 1e-290):
        q = model.parameters[1]
        raise InputError(f"g and {q} give a compression of {xi_m0:.3g} and a time scale of {t_scale:.3g}, outside "
                         "what double precision integrates in physical units; rescale the units", name="g", also=(q,))
    return float(xi_m0), float(t_scale)


def collide(g, damping, stiffness, rtol=3e-14, criterion="xi", model=VISCOELASTIC):
    """Integrate one collision in physical units; return ``(eps, duration, xi_max)``.

    Parameters
    ----------
    g : float
        Impact velocity (positive).
    damping, stiffness : float
        The model's two parameters, named by ``model.parameters``: for the paper's law the dissipative
        constant ``A`` (s, non-negative) and ``rho = 2 Y sqrt(R_eff) / (3 m_eff (1 - nu^2))``
        (m^(-1/2) s^(-2), positive); for the other members the damping ``c`` and the stiffness ``k`` of
        ``xi'' + k xi^a + c xi^b xi' = 0`` per unit effective mass.
    rtol : float
        Relative tolerance of scipy's DOP853.
    criterion : {"xi", "force"}
        ``"xi"`` (default, the paper): the collision ends at ``xi = 0``; ``"force"``: the spheres
        separate when the contact force first vanishes (as in codes that clip the normal force at zero),
        and the duration is the time until then.
    model : str or derivation.model.Model
        The contact model (default the paper's).

    Returns
    -------
    (float, float, float)
        Coefficient of restitution ``|xi'|/g`` at separation, the duration up to separation and the
        maximum compression.

    Raises
    ------
    derivation.checks.InputError
        For bad input, u beyond :data:`U_MAX`, a collision that does not end (overdamped) or numbers outside
        double precision.

    Examples
    --------
    The undamped collision of the paper's law lasts ``Theta_c0 rho^(-2/5) g^(-1/5)``:

    >>> eps, tc, _ = collide(1.0, 0.0, 1.0)
    >>> round(eps, 12), round(tc, 10)
    (1.0, 3.2180654597)

    The undamped linear spring lasts ``pi / sqrt(k)``:

    >>> from derivation.model import model_from
    >>> eps, t, x = collide(1.0, 0.0, 1.0, model=model_from("linear"))
    >>> round(eps, 12), round(t, 12), round(x, 12)
    (1.0, 3.14159265359, 1.0)
    """
    p_damping, p_stiffness = model.parameters
    g = positive(g, "g")
    damping = nonnegative(damping, p_damping)
    k = positive(stiffness, p_stiffness)
    with np.errstate(all="ignore"):
        u = model.u(g, damping, k)
    if not u <= U_MAX:
        raise InputError(f"g, {p_damping} and {p_stiffness} give u = {model.u_formula} = {u:.4g}, beyond the "
                         f"{U_MAX:g} up to which collisions are integrated")
    if criterion == "force" and model.a == model.b:
        # a = b (Hunt-Crossley): the force X^a (1 + u X') stays repulsive until X = 0, since u eps < 1
        # (derivation.stages.strong_damping.hunt_crossley_closed); both criteria are one collision, and at strong
        # damping the force's margin, ~ (1 + u) e^(-(1 + u)), is below what an event can resolve
        criterion = "xi"
    if criterion == "xi":
        u_c = critical_damping(model)
        if u_c is not None and u >= u_c:  # the spheres never return to xi = 0 (CONVENTIONS.md, "Strong damping")
            return 0.0, math.inf, _integrate(model, g, k, model.damping(damping, k), u, "maximum", rtol)[2]
    return _integrate(model, g, k, model.damping(damping, k), u, criterion, rtol)


def _integrate(model, g, k, c, u, criterion, rtol):
    """The three phases of one collision of ``xi'' + k xi^a + c xi^b xi' = 0`` (checked floats; ``u`` for
    messages)."""
    from scipy.integrate import solve_ivp  # heavy: scipy's import costs more than most calls

    a, b = float(model.a), float(model.b)
    m = _denominator(model.a, model.b)
    xi_m0, t_scale = physical_scales(g, k, model)
    inward, motion, outward, _ = phases(a, b, k, c, m, math.sqrt)  # the force: tracked as a state instead
    opts = dict(method="DOP853", rtol=rtol)
    atol_z = [rtol * g * g * 1e-3, rtol * t_scale * 1e-3]
    atol_t = [rtol * xi_m0 * 1e-3, rtol * g * 1e-3]

    # phase 1: z from 0 on the way in, to a quarter of the undamped maximum or until the speed has halved
    z_s = _switch_point(inward, g, (0.25 * xi_m0) ** (1 / m), atol_z, opts)
    one = solve_ivp(inward, (0.0, z_s), [g * g, 0.0], atol=atol_z, **opts)
    P1, t1 = one.y[0, -1], one.y[1, -1]
    if not one.success or P1 <= 0:
        raise ArithmeticError("integration failed on the way in")  # pragma: no cover
    xi_s = z_s**m

    # phase 2: time domain from xi_s (xi' > 0) until xi = xi_s again (xi' < 0), or the force vanishes; for the
    # criterion force with the force F as a third state (the module docstring says why)
    leaving, maximum = _time_events(xi_s)
    rate = force_rate(a, b, k, c)
    # F rides along for the force criterion's zero and for phase 3's start near the force-free line (a > b; with
    # a = b the force falls to e^(-(1+u)) on the way out, which a relative error control would follow step by step)
    tracked = c > 0 and (criterion == "force" or a > b)

    def motion_f(t, y):  # F rides along: the path itself stays that of (xi, xi'), whose eps is as accurate as before
        xi = y[0] if y[0] > 0 else 0.0
        return [y[1], -k * xi**a - c * xi**b * y[1], rate(xi, y[1], y[2])]

    def unloaded(t, y):
        return y[2] if y[1] < 0 else 1.0

    unloaded.terminal, unloaded.direction = True, -1
    maximum.terminal = criterion == "maximum"  # the maximum compression only (past a critical damping)
    events = [leaving, maximum] + ([unloaded] if tracked and criterion == "force" else [])
    v_s = math.sqrt(P1)
    f_scale = g * g / xi_m0  # k xi^a at the undamped maximum, up to a factor (a + 1) / 2
    start = [xi_s, v_s] + ([k * xi_s**a + c * xi_s**b * v_s] if tracked else [])
    atol_2 = atol_t + ([rtol * f_scale * 1e-30] if tracked else [])
    rhs = motion_f if tracked else motion
    span = 400 * t_scale * (1 + u) * (1 + math.log1p(u))  # the return along the force-free line takes ~ u ln u
    two = solve_ivp(rhs, (t1, t1 + span), start, events=events, atol=atol_2, dense_output=True, **opts)
    if two.status != 1:
        raise InputError(f"the collision does not end within {span / t_scale:.3g} time scales (u = {u:.4g})")
    xi_max = float(two.sol(two.t_events[1][0])[0]) if len(two.t_events[1]) else float("nan")
    if criterion == "maximum":
        return math.nan, math.nan, xi_max
    # event states come from the dense output, less accurate than a step end: integrate again to the event
    if criterion == "force" and tracked and len(two.t_events[2]):
        t_f = float(two.t_events[2][0])
        again = solve_ivp(rhs, (t1, t_f), start, atol=atol_2, **opts)
        v_f, t_f = _on_unloading(*again.y[:, -1], t_f, rate)
        return float(-v_f / g), t_f, xi_max
    t2 = float(two.t_events[0][0])
    again = solve_ivp(rhs, (t1, t2), start, atol=atol_2, **opts)
    xi2, v2 = again.y[0, -1], again.y[1, -1]
    z2 = xi2 ** (1 / m)

    # phase 3: z from z_s down to 0 on the way out, or until the force vanishes.  Where the damping force is at
    # least half the spring's, the path may be running along the force-free line, where dP/dz is a difference of
    # two nearly equal terms and the (z, P) form loses digits in proportion to how long it stays there (2e-8 of
    # eps near Tsuji's critical damping); there the state is the force per c xi^b, q = xi' + (k/c) xi^(a-b),
    # small along the line, with xi' = q - (k/c) xi^(a-b) a sum of two terms of one sign
    # (not for a = b, whose line xi' = -k/c does not reach xi = 0: there q falls as the force, to e^(-(1+u)))
    if tracked and a > b and k * xi2**a <= 2 * c * xi2**b * abs(v2):
        return _outward_near_line(a, b, k, c, m, z2, again.y[2, -1] / (c * xi2**b), t2, g, criterion, atol_z[1],
                                  opts) + (xi_max,)

    def outward_f(z, y):  # (P, t, F) along decreasing z
        dP, dt = outward(z, y)
        xi = z**m
        return [dP, dt, rate(xi, -math.sqrt(max(y[0], 0.0)), y[2]) * dt]

    def free(z, y):
        # the force per xi^b, k xi^(a-b) + c xi': with b > 0 the force itself also vanishes at xi = 0, and a step
        # that spans its zero and the end (DOP853 takes one for a = 2, b = 1 at u = 0.05) shows no change of sign
        if not b:
            return y[2]
        return y[2] / z ** (m * b) if z > 0 else -1.0

    free.terminal = True
    force_3 = tracked and criterion == "force"
    three_rhs = outward_f if force_3 else outward
    start_3 = [v2 * v2, t2] + ([again.y[2, -1]] if force_3 else [])
    # on the way out P = xi'^2 may end as small as eps^2 g^2 (1e-62 g^2 for eps = 1e-31 near a critical damping):
    # its error is controlled relative to itself, or the end speed would be only as good as rtol g^2 / P
    atol_3 = [1e-300, atol_z[1]] + ([rtol * f_scale * 1e-30] if force_3 else [])
    # strongly damped (u >> 1) the speed on the way out falls to ~ X*^(a-b)/u before the end, and a trial step may
    # overshoot P to 0 (dt/dz infinite); the step is rejected and retried, so the warnings are not errors here
    with np.errstate(divide="ignore", invalid="ignore"):
        three = solve_ivp(three_rhs, (z2, 0.0), start_3, atol=atol_3, events=[free] if force_3 else None, **opts)
    if force_3 and len(three.t_events[0]):
        z_f = float(three.t_events[0][0])
        with np.errstate(divide="ignore", invalid="ignore"):
            last = solve_ivp(three_rhs, (z2, z_f), start_3, atol=atol_3, **opts)
        P_f, t_f, F_f = last.y[:, -1]
        v_f, t_f = _on_unloading(z_f**m, -math.sqrt(P_f), F_f, float(t_f), rate)
        return -v_f / g, t_f, xi_max
    return math.sqrt(three.y[0, -1]) / g, float(three.y[1, -1]), xi_max


def _outward_near_line(a, b, k, c, m, z2, q2, t2, g, criterion, atol_time, opts):
    """Phase 3 in ``(q, t)`` as functions of decreasing ``z = xi^(1/m)``, ``q = xi' + (k/c) xi^(a-b)``:

        dq/dz = m z^(m-1) [(k/c) (a-b) xi^(a-b-1) - c xi^b q / xi'],   dt/dz = m z^(m-1) / xi',

    from ``dq/dt = (k/c)(a-b) xi^(a-b-1) xi' - c xi^b q`` (the equation of motion is ``xi'' = -c xi^b q``).
    Returns ``(eps, t)`` at ``xi = 0``, or where q (the force) vanishes for the criterion force."""
    from scipy.integrate import solve_ivp  # heavy: scipy's import costs more than most calls

    pab = round(m * (a - b))
    kc = k / c

    def speed(z, q):  # xi' < 0 on the way out
        return q - kc * z**pab

    def rhs(z, y):
        w = m * z ** (m - 1)
        v = speed(z, y[0])
        slope = kc * (a - b) * m * z ** (pab - 1) if pab else 0.0  # (k/c)(a-b) xi^(a-b-1) m z^(m-1)
        return [slope - w * c * z ** round(m * b) * y[0] / v, w / v]

    def free(z, y):
        return y[0]

    free.terminal = True
    force = criterion == "force"
    with np.errstate(divide="ignore", invalid="ignore"):
        three = solve_ivp(rhs, (z2, 0.0), [q2, t2], atol=[1e-300, atol_time], events=[free] if force else None,
                          **opts)
    if force and len(three.t_events[0]):
        z_f = float(three.t_events[0][0])
        with np.errstate(divide="ignore", invalid="ignore"):
            last = solve_ivp(rhs, (z2, z_f), [q2, t2], atol=[1e-300, atol_time], **opts)
        q_f, t_f = last.y[:, -1]
        # onto q = 0: one Newton step in z (dq/dz from the equation), the time moved along with it
        dq, dt = rhs(z_f, [q_f, t_f])
        step = -q_f / dq if dq else 0.0
        return float(-speed(z_f + step, 0.0) / g), float(t_f + dt * step)
    q_e, t_e = three.y[:, -1]
    return float(-speed(0.0, q_e) / g), float(t_e)


def _on_unloading(xi, v, F, t, rate):
    """``(v, t)`` moved from a located unloading event onto the zero of the tracked force ``F``: the event's
    dense-output root is good to about 1e-13 of the time; one Newton step on F with ``F' = rate(xi, v, F)`` makes
    the separation time (and the speed there, ``v' = -F``) as accurate as the state."""
    slope = rate(xi, v, F)
    if slope == 0 or not math.isfinite(slope):
        return float(v), float(t)  # pragma: no cover
    dt = -F / slope
    return float(v - F * dt), float(t + dt)


def collide_many(g, damping, stiffness, rtol=3e-14, criterion="xi", model=VISCOELASTIC):
    """:func:`collide` over an array of impact velocities; returns two arrays (eps and the duration).

    Examples
    --------
    >>> eps, tc = collide_many([1.0, 2.0], 0.0, 1.0)
    >>> eps.round(12).tolist()
    [1.0, 1.0]
    """
    g = np.atleast_1d(np.asarray(g, dtype=float))
    out = np.array([collide(x, damping, stiffness, rtol, criterion, model)[:2] for x in g])
    return out[:, 0], out[:, 1]


def trajectory(g, A, rho, points=400, velocity=False):
    """``(t, xi)`` along one collision (to ``xi = 0``), for plots (time-domain DOP853 from ``xi = 0``).

    ``A`` may be negative: the inverse collision of the paper, which gains energy.
    With ``velocity=True`` returns ``(t, xi, xi')``.

    Examples
    --------
    >>> t, xi = trajectory(1.0, 0.0, 1.0)
    >>> round(float(t[-1]), 6), float(xi[0])
    (3.218065, 0.0)
    """
    from scipy.integrate import solve_ivp  # heavy: scipy's import costs more than most calls

    g = positive(g, "g")
    rho = positive(rho, "rho")
    A = float(A)
    if not math.isfinite(A):
        raise InputError(f"A must be finite, got {A!r}", name="A")
    t_scale = rho**-0.4 * g**-0.2
    xi_m0 = (5 * g * g / (4 * rho)) ** 0.4

    def motion(t, y):
        r = math.sqrt(max(y[0], 0.0))
        return [y[1], -rho * (y[0] * r + 1.5 * A * r * y[1])]

    def apart(t, y):
        return y[0] if t > 0 else 1.0

    apart.terminal, apart.direction = True, -1
    sol = solve_ivp(motion, (0.0, 20 * t_scale), [0.0, g], method="DOP853", rtol=1e-11,
                    atol=[1e-14 * xi_m0, 1e-14 * g], dense_output=True, events=apart)
    t_end = float(sol.t_events[0][0])
    t = np.linspace(0.0, t_end, points)
    state = sol.sol(t)
    xi = np.maximum(state[0], 0.0)
    xi[0] = 0.0
    return (t, xi, state[1]) if velocity else (t, xi)


def _time_domain_guesses(a, b, u, xs, t1, P1):
    """Time of the maximum and of the return to ``X = xs`` (double precision), to start mpmath's root finding."""
    from scipy.integrate import solve_ivp  # heavy: scipy's import costs more than most calls

    _, motion, _, _ = phases(a, b, 1.0, u, 1, math.sqrt)
    back, top = _time_events(xs)
    r = solve_ivp(motion, (t1, t1 + 400.0), [xs, math.sqrt(P1)], method="DOP853", rtol=1e-10, atol=1e-13,
                  events=[back, top])
    return float(r.t_events[1][0]), float(r.t_events[0][0])


def collide_scaled_mp(u, dps=30, criterion="xi", model=VISCOELASTIC):
    """Direct integration at high precision of ``X'' + X^a + u X^b X' = 0``, ``X(0) = 0``, ``X'(0) = 1``.

    For the paper's law (the default model) this is eq. (xitaylor) with
    ``rho = 1`` and ``g = 1`` (so ``u = (3/2) A``); a collision with other
    ``rho``, ``g`` is the same one with ``t_c`` multiplied by
    ``rho^(-2/5) g^(-1/5)``.  mpmath's Taylor-series ODE solver (``odefun``)
    runs the phases of :func:`phases`; ``u`` may be negative (the inverse
    collision).  About two seconds per call at 35 digits; against the series
    the results agree to 27 digits at ``dps = 25`` (pass ``u`` as a string or
    mpf to keep all its digits).

    Every result is confirmed by a second run with 8 more digits (mpmath's
    ``odefun`` chooses its steps heuristically and was seen to lose 9 digits in
    one phase of a Hunt-Crossley collision at exactly 25 digits); if the two
    disagree a third run at ``dps + 20`` decides, and it must agree with one
    of them.

    Returns
    -------
    (mpf, mpf)
        ``eps`` and the duration ``tau`` in the scaled time (to separation).

    Examples
    --------
    >>> eps, tau = collide_scaled_mp(0, 20)
    >>> print(mpmath.nstr(tau, 16))
    3.218065459719043
    """
    runs = [_collide_scaled_mp_once(u, d, criterion, model) for d in (dps, dps + 8)]
    with mpmath.workdps(dps):
        close = lambda x, y: all(abs(p - q) <= abs(q) * mpmath.mpf(10) ** (3 - dps) for p, q in zip(x, y, strict=True))  # noqa: E731
        if close(runs[0], runs[1]):
            return runs[1]
        third = _collide_scaled_mp_once(u, dps + 20, criterion, model)
        for r in runs:
            if close(r, third):
                return third
    raise ArithmeticError(f"mpmath integration did not settle at {dps} digits (u = {u})")  # pragma: no cover


def outward_state_mp(u, x_star, dps=30, model=VISCOELASTIC):
    """``X'`` where the scaled path of ``model`` at damping ``u`` comes back down to ``X = x_star`` after its
    maximum (mpmath's Taylor integrator through the phases of :func:`phases`, at ``dps`` digits); ``x_star`` must
    lie below the phase switch (a quarter of the undamped maximum compression).

    Examples
    --------
    >>> from derivation.model import model_from
    >>> print(mpmath.nstr(outward_state_mp(0, "0.01", 20, model_from("linear")), 15))   # X'^2 = 1 - X^2 undamped
    -0.999949998749937
    """
    with mpmath.workdps(dps):
        return _collide_scaled_mp_once(u, dps, "xi", model, mpmath.mpf(x_star))


def _collide_scaled_mp_once(u, dps, criterion, model, x_star=None):
    a_q, b_q = model.a, model.b
    m = _denominator(a_q, b_q)
    with mpmath.workdps(dps):
        u = mpmath.mpf(u)
        a_, b_ = mpmath.mpf(a_q.numerator) / a_q.denominator, mpmath.mpf(b_q.numerator) / b_q.denominator
        inward, motion, outward, force = phases(a_, b_, 1, u, m, mpmath.sqrt)
        xm0 = ((a_ + 1) / 2) ** (1 / (a_ + 1))
        inward_f = phases(float(a_), float(b_), 1.0, float(u), m, math.sqrt)[0]
        z_q = float((xm0 / 4) ** (mpmath.mpf(1) / m))
        zs = mpmath.mpf(_switch_point(inward_f, 1.0, z_q, [1e-16, 1e-16], dict(method="DOP853", rtol=1e-12)))
        P1, t1 = mpmath.odefun(inward, 0, [mpmath.mpf(1), mpmath.mpf(0)])(zs)
        sol = mpmath.odefun(motion, t1, [zs**m, mpmath.sqrt(P1)])
        # starting guesses from a double-precision run of the same phase, refined at full precision
        t_m, t_guess = _time_domain_guesses(float(a_), float(b_), float(u), float(zs**m), float(t1), float(P1))
        t_back = mpmath.findroot(lambda t: sol(t)[0] - zs**m, t_guess)
        if criterion == "force":
            f = lambda t: force(sol(t)[0], sol(t)[1])  # noqa: E731
            if f(t_back) < 0:  # the force vanishes before X = xs: in the time domain, after the maximum
                tf = mpmath.findroot(f, (mpmath.mpf(t_m), t_back), solver="illinois")
                return -sol(tf)[1], tf
        X2, dX2 = sol(t_back)
        pab = round(m * (a_q - b_q))

        def outward_s(s, y):  # s = zs - z runs from 0 to zs
            dP, dt = outward(zs - s, y)
            return [-dP, -dt]

        out = mpmath.odefun(outward_s, 0, [dX2 * dX2, t_back])
        if x_star is not None:
            z_star = x_star ** (mpmath.mpf(1) / m)
            if not 0 < z_star < zs:
                raise InputError(f"x_star must lie in (0, {mpmath.nstr(zs**m, 6)}), got {x_star}", name="x_star")
            return -mpmath.sqrt(out(zs - z_star)[0])
        if criterion == "force":
            g_f = lambda s: (zs - s) ** pab - u * mpmath.sqrt(out(s)[0])  # noqa: E731
            if g_f(zs) < 0:
                sf = mpmath.findroot(g_f, (mpmath.mpf(0), zs), solver="illinois")
                P, t = out(sf)
                return mpmath.sqrt(P), t
        P3, t3 = out(zs)
        return mpmath.sqrt(P3), t3
