r"""Calibration: the dissipative constant ``A`` from one measured restitution coefficient.

Given ``eps(G) = E`` at impact velocity ``G`` and ``rho``, solve ``eps(u) = E`` for
``u`` (``eps`` decreases monotonically in ``u``; bisection to the last bit on
the certified approximant of the default generated module) and
return ``A = u / ((3/2) rho^(2/5) G^(1/5))``.  Every calibration is checked by
direct integration of the collision with the A found.
"""

from __future__ import annotations

import math

from ..arbiter.integration import check_physical, collide

__all__ = ["calibrate", "predict"]


def calibrate(eps, g, rho, at=()):
    """``A`` such that ``epsilon(g) = eps`` for the given ``rho``, plus predictions.

    Parameters
    ----------
    eps : float
        Measured coefficient of restitution, in (0, 1).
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
    from ..codegen import default_module

    try:
        E = float(eps)
    except (TypeError, ValueError):
        raise ValueError(f"eps must be a number, got {eps!r}") from None
    if not (math.isfinite(E) and 0 < E < 1):
        raise ValueError(f"eps must lie in (0, 1), got {eps!r}")
    g = check_physical("g", g)
    rho = check_physical("rho", rho)
    at = [check_physical("at", v) for v in at]
    m = default_module()
    lowest = m.epsilon_u(m.U_MAX)
    if E < lowest:
        raise ValueError(f"eps = {E} is below {lowest:.4f} = epsilon(u = {m.U_MAX}), the end of the certified range")
    lo, hi = 0.0, m.U_MAX
    for _ in range(200):  # bisection to the last bit
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        if m.epsilon_u(mid) > E:
            lo = mid
        else:
            hi = mid
    u = 0.5 * (lo + hi)
    k = 1.5 * rho**0.4 * g**0.2
    A = u / k
    out = {
        "A": A,
        "rho": rho,
        "u": u,
        "eps": E,
        "g": g,
        "collision_time": m.collision_time(g, A, rho),
        "check": collide(g, A, rho)[0],
        "predictions": predict(A, rho, at),
    }
    return out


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
        v = check_physical("at", v)
        rows.append({"g": v, "u": 1.5 * A * rho**0.4 * v**0.2, "eps": m.epsilon(v, A, rho),
                     "collision_time": m.collision_time(v, A, rho)})
    return rows
