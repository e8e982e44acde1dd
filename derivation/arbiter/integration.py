r"""Direct numerical integration of the collision in physical units.

The paper's first equation (xitaylor),

    xi'' + rho (xi^(3/2) + (3/2) A sqrt(xi) xi') = 0,   xi(0) = 0,  xi'(0) = g,

is integrated as it stands, in the user's units, independently of the series.
Its right-hand side is not smooth at ``xi = 0`` (``sqrt(xi)``), which spoils
the error control of a Runge-Kutta method at the start and at the end of the
collision.  Near ``xi = 0`` the integration therefore uses ``z = sqrt(xi)`` as
the independent variable and ``P = xi'^2`` and ``t`` as dependent ones:

    dP/dz = -4 rho z^4 -/+ 6 rho A z^2 sqrt(P),   dt/dz = +/- 2 z / sqrt(P),

(upper signs on the way in, ``xi' > 0``), which is smooth.  Between
``xi = xi_s`` on the way in and on the way out (through the maximum, where
``xi' = 0`` but ``xi > 0``) it integrates ``(xi, xi')`` in time.  ``xi_s`` is a
fixed fraction of the undamped maximum compression.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np

from ..checks import nonnegative, positive
from ..model import scaled_velocity

__all__ = ["collide", "collide_scaled_mp", "collide_many", "trajectory", "U_MAX"]

#: Largest u = (3/2) A rho^(2/5) g^(1/5) integrated (eps(20) = 1.6e-6 for the criterion xi; beyond it
#: the return to xi = 0 takes ever longer and the collision is overdamped).
U_MAX = 20.0


def _scales(g, A, rho):
    """Checked ``g, A, rho`` and the undamped maximum compression; ValueError if outside what is integrated."""
    g = positive(g, "g")
    A = nonnegative(A, "A")
    rho = positive(rho, "rho")
    with np.errstate(all="ignore"):
        u = scaled_velocity(g, A, rho)
        xi_m0 = (5 * g * g / (4 * rho)) ** 0.4  # undamped maximum compression
        t_scale = rho**-0.4 * g**-0.2
    if not u <= U_MAX:
        raise ValueError(f"g, A and rho give u = (3/2) A rho^(2/5) g^(1/5) = {u:.4g}, beyond the {U_MAX:g} up to which "
                         f"collisions are integrated (the collision is overdamped: eps(20) = 1.6e-6)")
    if not (1e-250 < xi_m0 < 1e250 and 1e-250 < t_scale < 1e250 and g * g > 1e-290):
        raise ValueError(f"g and rho give a compression of {xi_m0:.3g} and a time scale of {t_scale:.3g}, outside what "
                         "double precision integrates in physical units; rescale the units")
    return g, A, rho, xi_m0



def collide(g, A, rho, rtol=3e-14, clip_attraction=False):
    """Integrate one collision; return ``(eps, t_c, xi_max)``.

    Parameters
    ----------
    g : float
        Impact velocity (m/s), positive.
    A : float
        Dissipative constant (s), non-negative.
    rho : float
        ``2 Y sqrt(R_eff) / (3 m_eff (1 - nu^2))`` (m^(-1/2) s^(-2)), positive.
    rtol : float
        Relative tolerance of scipy's DOP853.
    clip_attraction : bool
        If True the contact force is never attractive: the particles part
        when ``xi^(3/2) + (3/2) A sqrt(xi) xi'`` reaches zero on the way out
        (before ``xi = 0``), as in codes that clip the normal force.  The
        default is the paper's criterion, separation at ``xi = 0``.

    Returns
    -------
    (float, float, float)
        Coefficient of restitution ``-xi'(t_c)/g``, duration ``t_c`` (s) and
        maximum compression (m).

    Examples
    --------
    The undamped collision lasts ``Theta_c0 rho^(-2/5) g^(-1/5)``:

    >>> eps, tc, _ = collide(1.0, 0.0, 1.0)
    >>> round(eps, 12), round(tc, 10)
    (1.0, 3.2180654597)
    """
    from scipy.integrate import solve_ivp

    g, A, rho, xi_m0 = _scales(g, A, rho)
    z_s = math.sqrt(0.25 * xi_m0)
    t_scale = rho**-0.4 * g**-0.2
    opts = dict(method="DOP853", rtol=rtol)

    # phase 1: z from 0 to z_s on the way in; y = (P, t)
    def inward(z, y):
        sp = math.sqrt(max(y[0], 0.0))
        return [-4 * rho * z**4 - 6 * rho * A * z * z * sp, 2 * z / sp]

    def slowed(z, y):  # strong damping: switch to the time domain once the speed has halved
        return y[0] - 0.25 * g * g

    slowed.terminal = True
    atol1 = [rtol * g * g * 1e-3, rtol * t_scale * 1e-3]
    one = solve_ivp(inward, (0.0, z_s), [g * g, 0.0], atol=atol1, events=slowed, **opts)
    if len(one.t_events[0]):
        z_s = float(one.t_events[0][0])
        one = solve_ivp(inward, (0.0, z_s), [g * g, 0.0], atol=atol1, **opts)
    P1, t1 = one.y[0, -1], one.y[1, -1]
    if not one.success or P1 <= 0:
        raise ArithmeticError("integration failed on the way in")  # pragma: no cover

    # phase 2: time domain from xi_s with xi' > 0 until xi = xi_s with xi' < 0
    xi_s = z_s * z_s

    def motion(t, y):
        xi, dxi = y
        r = math.sqrt(max(xi, 0.0))
        return [dxi, -rho * (xi * r + 1.5 * A * r * dxi)]

    def leaving(t, y):
        return y[0] - xi_s

    leaving.terminal = True
    leaving.direction = -1

    def maximum(t, y):
        return y[1]

    maximum.direction = -1

    def unloaded(t, y):  # xi + (3/2) A xi' = 0: the force vanishes (clip_attraction only)
        return y[0] + 1.5 * A * y[1] if y[1] < 0 else 1.0

    unloaded.terminal = True
    unloaded.direction = -1
    span = (t1, t1 + 40 * t_scale)
    atol2 = [rtol * xi_m0 * 1e-3, rtol * g * 1e-3]
    events = [leaving, maximum] + ([unloaded] if clip_attraction else [])
    two = solve_ivp(motion, span, [xi_s, math.sqrt(P1)], events=events, atol=atol2, dense_output=True, **opts)
    if two.status != 1:
        raise ArithmeticError("the particles did not separate")  # pragma: no cover
    xi_max = float(two.sol(two.t_events[1][0])[0]) if len(two.t_events[1]) else float("nan")
    if clip_attraction and len(two.t_events[2]):
        t_free = float(two.t_events[2][0])
        again = solve_ivp(motion, (t1, t_free), [xi_s, math.sqrt(P1)], atol=atol2, **opts)
        xi_f, dxi_f = again.y[0, -1], again.y[1, -1]
        return -dxi_f / g, t_free + xi_f / -dxi_f, xi_max
    # the event's state comes from the dense output, which is less accurate than a step end:
    # integrate again to the event time, so that the state there is a genuine step end
    t2 = float(two.t_events[0][0])
    again = solve_ivp(motion, (t1, t2), [xi_s, math.sqrt(P1)], atol=atol2, **opts)
    xi2, dxi2 = again.y[0, -1], again.y[1, -1]
    z2 = math.sqrt(xi2)

    # phase 3: z from z_s down to 0 on the way out; xi' = -sqrt(P)
    def outward(z, y):
        sp = math.sqrt(max(y[0], 0.0))
        return [-4 * rho * z**4 + 6 * rho * A * z * z * sp, -2 * z / sp]

    atol3 = [rtol * g * g * 1e-3, rtol * t_scale * 1e-3]

    def free(z, y):  # z^2 - (3/2) A sqrt(P) = 0: the force vanishes on the way out
        return z * z - 1.5 * A * math.sqrt(max(y[0], 0.0))

    free.terminal = True
    three = solve_ivp(outward, (z2, 0.0), [dxi2 * dxi2, t2], atol=atol3, events=[free] if clip_attraction else None,
                      **opts)
    if clip_attraction and len(three.t_events[0]):
        z_f = float(three.t_events[0][0])
        last = solve_ivp(outward, (z2, z_f), [dxi2 * dxi2, t2], atol=atol3, **opts)
        P_f, t_f = last.y[0, -1], last.y[1, -1]
        # free flight over the remaining overlap z_f^2 at constant speed
        return math.sqrt(P_f) / g, float(t_f + z_f * z_f / math.sqrt(P_f)), xi_max
    P3, t3 = three.y[0, -1], three.y[1, -1]
    return math.sqrt(P3) / g, float(t3), xi_max


def collide_many(g, A, rho, rtol=3e-14):
    """:func:`collide` over an array of impact velocities; returns two arrays.

    Examples
    --------
    >>> eps, tc = collide_many([1.0, 2.0], 0.0, 1.0)
    >>> eps.round(12).tolist()
    [1.0, 1.0]
    """
    g = np.atleast_1d(np.asarray(g, dtype=float))
    out = np.array([collide(x, A, rho, rtol)[:2] for x in g])
    return out[:, 0], out[:, 1]


def trajectory(g, A, rho, points=400):
    """``(t, xi)`` along one collision, for plots (time-domain DOP853 from ``xi = 0``).

    ``A`` may be negative: the inverse collision of the paper, which gains energy.

    Examples
    --------
    >>> t, xi = trajectory(1.0, 0.0, 1.0)
    >>> round(float(t[-1]), 6), float(xi[0])
    (3.218065, 0.0)
    """
    from scipy.integrate import solve_ivp

    g = positive(g, "g")
    rho = positive(rho, "rho")
    A = float(A)
    if not math.isfinite(A):
        raise ValueError(f"A must be finite, got {A!r}")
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
    xi = np.maximum(sol.sol(t)[0], 0.0)
    xi[0] = 0.0
    return t, xi


def collide_scaled_mp(u, dps=30):
    """Direct integration at high precision of ``X'' + u sqrt(X) X' + X^(3/2) = 0``, ``X(0) = 0``, ``X'(0) = 1``.

    This is eq. (xitaylor) with ``rho = 1`` and ``g = 1`` (so ``u = (3/2) A``); a
    collision with other ``rho``, ``g`` is the same one with ``t_c`` multiplied
    by ``rho^(-2/5) g^(-1/5)``.  mpmath's Taylor-series ODE solver (``odefun``)
    with the three phases of :func:`collide`; ``u`` may be negative (the
    inverse collision).  About two seconds per call at 35 digits; against the
    series the results agree to 27 digits at ``dps = 25`` (pass ``u`` as a
    string or mpf to keep all its digits).

    Returns
    -------
    (mpf, mpf)
        ``eps`` and the duration ``tau`` in the scaled time.

    Examples
    --------
    >>> eps, tau = collide_scaled_mp(0, 30)
    >>> print(mpmath.nstr(tau, 16))
    3.218065459719043
    """
    with mpmath.workdps(dps):
        u = mpmath.mpf(u)
        zs = mpmath.mpf(1) / 2  # switch at X = 1/4 (the undamped maximum is about 1.09)

        def inward(z, y):
            s = mpmath.sqrt(y[0])
            return [-4 * z**4 - 4 * u * z * z * s, 2 * z / s]

        P1, t1 = mpmath.odefun(inward, 0, [mpmath.mpf(1), mpmath.mpf(0)])(zs)

        def motion(t, y):
            r = mpmath.sqrt(y[0])
            return [y[1], -(y[0] * r + u * r * y[1])]

        sol = mpmath.odefun(motion, t1, [zs * zs, mpmath.sqrt(P1)])
        # back at X = 1/4 after about 2.7 time units on the undamped path
        t2 = mpmath.findroot(lambda t: sol(t)[0] - zs * zs, t1 + mpmath.mpf("2.6") * (1 + u / 10))
        X2, dX2 = sol(t2)

        def outward(s, y):  # s = zs - z runs from 0 to zs
            z = zs - s
            sq = mpmath.sqrt(y[0])
            return [4 * z**4 - 4 * u * z * z * sq, 2 * z / sq]

        P3, t3 = mpmath.odefun(outward, 0, [dX2 * dX2, t2])(zs)
        return mpmath.sqrt(P3), t3
