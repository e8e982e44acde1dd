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

__all__ = ["calibrate", "predict", "solve_u"]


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
