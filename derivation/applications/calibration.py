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
from ..model import scaled_velocity

__all__ = ["calibrate", "calibrate_clipped", "predict", "solve_u"]


def calibrate(eps, g, rho, at=()):
    """``A`` such that ``epsilon(g) = eps`` for the given ``rho``, plus predictions.

    Parameters
    ----------
    eps : float
        Measured coefficient of restitution, in (0, 1] (down to the end of the shipped module, 0.095).
    g : float
        Impact velocity at which it was measured (positive).
    rho : float
        ``2 Y sqrt(R_eff) / (3 m_eff (1 - nu^2))`` (see :mod:`derivation.applications.materials`).
    at : sequence of float
        Further impact velocities at which to predict ``eps`` and ``t_c``.

    Returns
    -------
    dict
        ``A``, ``rho``, ``u``, ``collision_time`` at ``g``, ``check`` (eps from
        direct integration with the A found) and ``predictions``.

    Raises
    ------
    ValueError
        Naming the argument, for bad input or a target outside the certified
        range of the model (``eps`` below ``epsilon_u(U_MAX)``).

    Examples
    --------
    >>> r = calibrate(0.9, 1.0, 6.3e11)
    >>> f"{r['A']:.10e}", abs(r["check"] - 0.9) < 1e-11
    ('1.1725820537e-06', True)
    """
    from ..checks import interval
    from ..codegen import default_module

    E = interval(eps, "eps", 0, 1, lo_open=True)
    g = positive(g, "g")
    rho = positive(rho, "rho")
    at = [positive(v, "at") for v in at]
    m = default_module()
    lowest = m.epsilon_u(m.U_MAX)
    if E < lowest:
        raise ValueError(f"eps = {E} is below {lowest:.4f} = epsilon(u = {m.U_MAX}), the end of the certified range")
    u = solve_u(m.epsilon_u, E, m.U_MAX)
    A = u / scaled_velocity(g, 1.0, rho)
    try:  # the check integrates in physical units where double precision allows it
        check, route = collide(g, A, rho)[0], "physical units"
    except ValueError:  # e.g. g = 1e-300: the same collision in scaled units (rho = g = 1, A = u / (3/2))
        check, route = collide(1.0, u / 1.5, 1.0)[0], "scaled units, rho = g = 1"
    out = {
        "A": A,
        "rho": rho,
        "u": u,
        "eps": E,
        "g": g,
        "collision_time": m.collision_time(g, A, rho),
        "check": check,
        "check_route": route,
        "predictions": predict(A, rho, at),
    }
    return out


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


def calibrate_clipped(eps, g, rho):
    """``A`` for which the law with the force clipped at zero gives ``eps`` at ``g`` (direct integration).

    Examples
    --------
    >>> A = calibrate_clipped(0.9, 1.0, 6.3e11)
    >>> abs(collide(1.0, A, 6.3e11, criterion="force")[0] - 0.9) < 1e-12
    True
    """
    start = calibrate(eps, g, rho)["A"]
    lo, hi = start * 0.5, start * 2.0
    f = lambda A: collide(g, A, rho, criterion="force")[0] - eps  # noqa: E731
    flo, fhi = f(lo), f(hi)
    if not (flo > 0 > fhi):
        raise ValueError(f"eps = {eps} cannot be reached by the clipped law near A = {start:g}")
    for _ in range(80):  # secant-bisection on a monotone function
        mid = hi - fhi * (hi - lo) / (fhi - flo)
        if not lo < mid < hi:
            mid = 0.5 * (lo + hi)
        fm = f(mid)
        if fm > 0:
            lo, flo = mid, fm
        else:
            hi, fhi = mid, fm
        if abs(fm) < 1e-14 or hi - lo < 1e-15 * hi:
            return mid
    return mid


def predict(A, rho, velocities):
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
        rows.append({"g": v, "u": scaled_velocity(v, A, rho), "eps": m.epsilon(v, A, rho),
                     "collision_time": m.collision_time(v, A, rho)})
    return rows
