r"""The series against direct numerical integration, and the paper's own fit.

:func:`compare` evaluates ``eps`` and ``t_c`` from the coefficients and from
:func:`derivation.arbiter.integration.collide` in physical units.  :func:`paper_fit`
redoes the check at the end of the paper: integrate at ``alpha = 0.05`` for a
range of ``v``, fit ``eps = 1 - C_1 u + C_2 u^2`` (C_1, C_2 free) and
``Theta_c = Theta_c0 (1 + C_1 u / 10)`` (C_1 free), ``u = alpha v^(1/5)``.
"""

from __future__ import annotations

import numpy as np

from ..model import scaled_velocity, velocities_for
from ..progress import bar
from ..stages.coefficients import coefficients
from .integration import collide

__all__ = ["series_values", "radius_of_convergence", "compare", "compare_mp", "render_comparison_mp", "default_velocities",
           "paper_fit", "render_comparison", "render_paper_fit", "pade_of_series", "pade_anchors", "YADE_PADE_3_6"]

_U_DEFAULT = (0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.45, 0.6)


def series_values(u, terms, digits=20, criterion="xi"):
    """``eps(u)`` and the duration factor ``1 + sum_p d_p u^p`` from the truncated series.

    Parameters
    ----------
    u : float or array
        ``(3/2) A rho^(2/5) g^(1/5)``.
    terms : int
        Every power of u up to ``terms`` is summed.
    digits : int
        Digits of the coefficients used.
    criterion : {"xi", "force"}

    Returns
    -------
    (ndarray, ndarray, float)
        ``eps``, the duration factor, and ``Theta_c0``.

    Examples
    --------
    >>> eps, f, th = series_values(0.0, 3)
    >>> float(eps[0]), float(f[0]), round(th, 6)
    (1.0, 1.0, 3.218065)
    >>> eps, f, th = series_values([0.1], 20, criterion="force")
    >>> round(float(eps[0]), 12)
    0.892858875507
    """
    from ..stages.coefficients import expansion

    r = expansion(terms, digits, criterion)
    u = np.atleast_1d(np.asarray(u, dtype=float))
    eps = 1 + sum(float(v) * u ** float(p) for p, v in r.eps_terms.items())
    dur = 1 + sum(float(v) * u ** float(p) for p, v in r.duration_terms.items())
    return eps, dur, float(r.T_0)


def radius_of_convergence(terms=40, digits=20, criterion="xi"):
    """Radius of convergence of the u-series from the ratios ``C_k / C_(k+1)`` (Domb-Sykes).

    For the criterion ``force`` (a series in ``u^(1/2)`` whose coefficients do not have one sign) the
    ratios do not settle; the root test ``|e_p|^(-1/p)`` over the last ten powers is used instead, and its
    smallest value returned (about 1.16 from 40 terms: the force series converges on a smaller disc than
    the paper's).

    The ratios approach the radius like ``R (1 + c/k)``; a straight-line fit of
    the last ten ratios against ``1/k`` is extrapolated to ``1/k = 0``.  All
    ``C_k`` are positive, so the nearest singularity lies on the negative u
    axis (the energy-gaining inverse collision), at ``u = -R``.

    Returns
    -------
    (float, float)
        The extrapolated radius and the last ratio.

    Examples
    --------
    >>> R, last = radius_of_convergence(30)
    >>> 1.37 < R < 1.41 < last < 1.43
    True
    >>> R, last = radius_of_convergence(30, criterion="force")
    >>> 1.1 < R < 1.3
    True
    """
    if criterion == "force":
        from ..stages.coefficients import expansion

        e = expansion(terms, digits, "force").eps_terms
        powers = sorted(p for p, v in e.items() if v != 0)[-10:]
        roots = [float(abs(e[p]) ** (-1 / _as_mpf(p))) for p in powers]
        return min(roots), roots[-1]
    r = coefficients(terms, digits)
    C = np.array([float(c) for c in r.C])
    k = np.arange(1, terms)
    ratio = C[:-1] / C[1:]
    slope, intercept = np.polyfit(1.0 / k[-10:], ratio[-10:], 1)
    return float(intercept), float(ratio[-1])


def _as_mpf(p):
    """A Fraction as an mpmath number (exact at the working precision)."""
    import mpmath

    return mpmath.mpf(p.numerator) / p.denominator


def default_velocities(A, rho):
    """Impact velocities at which ``u`` takes the values 0.01 ... 0.6.

    Examples
    --------
    >>> [round(g, 4) for g in default_velocities(0.01, 1.0)[:2]]
    [0.1317, 4.214]
    """
    return [velocities_for(u, A, rho) for u in _U_DEFAULT]


def compare(A, rho, velocities, terms=30, criterion="xi"):
    """Rows comparing the series with direct integration for each impact velocity.

    Returns
    -------
    list of dict
        Keys ``g, u, beyond_radius, eps_series, eps_direct, eps_error, tc_series,
        tc_direct, tc_relative_error``; the series values are None where u is at
        or beyond the radius of convergence.

    Examples
    --------
    >>> row = compare(0.01, 1.0, [1.0])[0]
    >>> row["u"], abs(row["eps_error"]) < 1e-12
    (0.015, True)
    """
    g = np.asarray(velocities, dtype=float)
    u = scaled_velocity(g, A, rho)
    eps_s, f_s, theta = series_values(u, terms, criterion=criterion)
    radius = radius_of_convergence(30, criterion=criterion)[0] if np.any(u > 1.0) else None
    rows = []
    for gi, ui, es, fs in bar(list(zip(g, u, eps_s, f_s, strict=True)), desc="direct integration"):
        ed, td, _ = collide(gi, A, rho, criterion=criterion)
        beyond = radius is not None and ui >= radius
        ts = theta * rho**-0.4 * gi**-0.2 * fs
        rows.append(
            {
                "g": float(gi),
                "u": float(ui),
                "beyond_radius": bool(beyond),
                "eps_series": None if beyond else float(es),
                "eps_direct": float(ed),
                "eps_error": None if beyond else float(es - ed),
                "tc_series": None if beyond else float(ts),
                "tc_direct": float(td),
                "tc_relative_error": None if beyond else float(ts / td - 1),
            }
        )
    return rows


def compare_mp(A, rho, velocities, digits, terms=None, criterion="xi"):
    """The series against direct integration at ``digits`` digits (mpmath), for each velocity.

    ``A``, ``rho`` and the velocities may be decimal strings, which are used
    exactly.  The integration is :func:`derivation.arbiter.integration.collide_scaled_mp`
    at ``u = (3/2) A rho^(2/5) g^(1/5)``, with ``t_c = tau rho^(-2/5) g^(-1/5)``.
    The number of terms defaults to the smallest with ``(u/R)^K < 10^-digits`` (R: :func:`radius_of_convergence`);
    u must lie below ``0.8 R``, where 60 terms still reach 40 digits.

    Returns
    -------
    list of dict
        ``g, u, eps_series, eps_direct, eps_error, tc_relative_error`` as decimal strings.

    Examples
    --------
    >>> row = compare_mp("0.1", "1", ["1"], 16)[0]
    >>> abs(float(row["eps_error"])) < 1e-16
    True
    """
    import math

    import mpmath

    from ..stages.coefficients import decimal, expansion
    from .integration import collide_scaled_mp

    dps = digits + 10
    radius = radius_of_convergence(30, criterion=criterion)[0]
    rows = []
    with mpmath.workdps(dps):
        A_, rho_ = mpmath.mpf(A), mpmath.mpf(rho)
        for g in bar(velocities, desc="mpmath integration"):
            g_ = mpmath.mpf(g)
            u = scaled_velocity(g_, A_, rho_)
            if float(u) >= 0.8 * radius:
                raise ValueError(f"g = {g} gives u = {float(u):.4g}, too close to the series' radius {radius:.3f} "
                                 "for a comparison at this many digits (u < 0.8 R)")
            K = terms or min(60, max(5, math.ceil(digits / -math.log10(float(u) / radius)) + 5))
            r = expansion(K, digits + 5, criterion)
            eps_s = 1 + sum(v * u ** (mpmath.mpf(p.numerator) / p.denominator) for p, v in r.eps_terms.items())
            tau_s = r.T_0 * (1 + sum(v * u ** (mpmath.mpf(p.numerator) / p.denominator)
                                     for p, v in r.duration_terms.items()))
            eps_d, tau_d = collide_scaled_mp(u, dps, criterion)
            rows.append({"g": str(g), "u": decimal(u, 12), "order": K, "eps_series": decimal(eps_s, digits),
                         "eps_direct": decimal(eps_d, digits), "eps_error": mpmath.nstr(eps_s - eps_d, 3),
                         "tc_relative_error": mpmath.nstr(tau_s / tau_d - 1, 3)})
    return rows


def render_comparison_mp(digits, rows):
    """Text table of :func:`compare_mp` rows."""
    lines = [f"# at {digits} digits: series against mpmath integration (odefun) at u = (3/2) A rho^(2/5) g^(1/5)",
             f"{'g (m/s)':>10} {'u':>14} {'K':>3} {'eps series':>{digits + 3}} {'eps direct':>{digits + 3}} "
             f"{'difference':>10} {'t_c rel. diff':>13}"]
    for r in rows:
        lines.append(f"{r['g']:>10} {r['u']:>14} {r['order']:>3} {r['eps_series']:>{digits + 3}} "
                     f"{r['eps_direct']:>{digits + 3}} {r['eps_error']:>10} {r['tc_relative_error']:>13}")
    return "\n".join(lines) + "\n"


def render_comparison(A, rho, terms, rows):
    """Text table of :func:`compare` rows."""
    lines = [
        f"# A = {A:g} s, rho = {rho:g} m^(-1/2) s^(-2); series to u^{terms} against direct integration (DOP853, rtol 3e-14)",
        f"{'g (m/s)':>12} {'u':>8} {'eps series':>19} {'eps direct':>19} {'difference':>10} {'t_c series (s)':>15} {'rel. diff':>10}",
    ]
    for r in rows:
        if r["beyond_radius"]:
            lines.append(f"{r['g']:12.5g} {r['u']:8.4f} {'(beyond radius)':>19} {r['eps_direct']:19.15f} {'':>10} "
                         f"{'(beyond radius)':>15}")
            continue
        lines.append(
            f"{r['g']:12.5g} {r['u']:8.4f} {r['eps_series']:19.15f} {r['eps_direct']:19.15f} "
            f"{r['eps_error']:10.1e} {r['tc_series']:15.9g} {r['tc_relative_error']:10.1e}"
        )
    if any(r["beyond_radius"] for r in rows):
        lines.append("# (beyond radius): u is at or beyond the series' radius of convergence (1.39, or 1.16 for the")
        lines.append("# force criterion); the partial sums diverge there and are not shown")
    return "\n".join(lines) + "\n"


PAPER_VALUES = {"C1_from_eps": 1.15356, "C2_from_eps": 0.80439, "C1_from_duration": 1.15342}


def paper_fit(alpha=0.05, u_max_values=(0.02, 0.05, 0.1, 0.2), points=40):
    """Redo the paper's fit of C_1, C_2 (from eps) and C_1 (from Theta_c) at ``alpha``.

    The scaled equation (initial) is integrated as eq. (xitaylor) with
    ``rho = 1`` and ``A = alpha / (3/2)``, so that ``g = v``; ``v`` runs over a
    uniform grid up to ``(u_max / alpha)^5`` for each ``u_max``.

    Returns
    -------
    dict
        ``"exact"`` (C_1, C_2, C_1), ``"paper"`` and a list ``"fits"`` with the
        fitted values for each ``u_max``.
    """
    r = coefficients(3, 12)
    C1, C2 = float(r.C[0]), float(r.C[1])
    theta = float(r.theta_c0)
    A, rho = alpha / 1.5, 1.0
    fits = []
    for um in u_max_values:
        v = np.linspace((um / alpha) ** 5 / points, (um / alpha) ** 5, points)
        u = alpha * v**0.2
        data = np.array([collide(x, A, rho)[:2] for x in v])
        eps, tc = data[:, 0], data[:, 1]
        theta_c = tc * v**0.2
        (c1, c2), *_ = np.linalg.lstsq(np.stack([-u, u**2], 1), eps - 1, rcond=None)
        c1t = np.linalg.lstsq((theta * u / 10)[:, None], theta_c - theta, rcond=None)[0][0]
        fits.append({"u_max": um, "v_max": float(v[-1]), "C1_from_eps": float(c1), "C2_from_eps": float(c2), "C1_from_duration": float(c1t)})
    return {"alpha": alpha, "exact": {"C1": C1, "C2": C2}, "paper": PAPER_VALUES, "fits": fits}


def render_paper_fit(fit):
    """Text report of :func:`paper_fit` with the explanation of the paper's numbers."""
    ex, pa = fit["exact"], fit["paper"]
    lines = [
        f"# the paper's check: fits to direct integration at alpha = {fit['alpha']}",
        f"{'u_max':>6} {'v_max':>10} {'C1 (eps)':>10} {'C2 (eps)':>10} {'C1 (Theta_c)':>13}",
    ]
    for f in fit["fits"]:
        lines.append(f"{f['u_max']:6.3f} {f['v_max']:10.4g} {f['C1_from_eps']:10.5f} {f['C2_from_eps']:10.5f} {f['C1_from_duration']:13.5f}")
    lines.append(f"{'paper':>17} {pa['C1_from_eps']:10.5f} {pa['C2_from_eps']:10.5f} {pa['C1_from_duration']:13.5f}")
    lines.append(f"{'exact':>17} {ex['C1']:10.5f} {ex['C2']:10.5f} {ex['C1']:13.5f}")
    lines += [
        "# A two-term fit absorbs the omitted terms -C3 u^3 + ... (C3 > 0) and T2 u^2 + ... (T2 > 0):",
        "# it always gives C1 and C2 below the exact values from eps, and C1 above it from Theta_c,",
        "# approaching them as u_max -> 0.  The paper's values lie on the other side (C1, C2 too high",
        "# from eps, C1 too low from Theta_c), so they are not the fit's truncation bias: they match the",
        "# exact C1 to 1e-4 and C2 to 0.8%, as expected from integration data with errors near 1e-5 in eps.",
    ]
    return "\n".join(lines) + "\n"


#: Yade's [3/6] Pade approximant of the restitution function of v* = u^(1/2) (Mueller and Poeschel 2011),
#: as printed in Yade's pkg/dem/HertzMindlin.cpp, function restitutionCoefficient (coefficients of v*^0, v*^1, ...)
YADE_PADE_3_6 = ((1.0, 1.07232, 0.574198, 0.141552), (1.0, 1.07232, 1.72765, 1.37842, 1.19449, 0.467273, 0.235585))


def pade_of_series(L, M, digits=20):
    """The ``[L/M]`` Padé approximant in ``v* = u^(1/2)`` of the exact force-criterion series of eps.

    Returns ``(numerator, denominator)`` coefficient tuples (lowest power first), floats.

    Examples
    --------
    Our [3/6] reproduces the coefficients Yade prints (6 digits) -- two routes to one function:

    >>> num, den = pade_of_series(3, 6)
    >>> [round(c, 5) for c in num], [round(c, 5) for c in den]
    ([1.0, 1.07232, 0.5742, 0.14155], [1.0, 1.07232, 1.72765, 1.37842, 1.19449, 0.46727, 0.23559])
    """
    import mpmath

    from ..stages.coefficients import expansion

    n = L + M
    r = expansion((n + 1) // 2 + 1, digits, "force")
    with mpmath.workdps(digits + 5):
        c = [mpmath.mpf(0)] * (n + 1)
        c[0] = mpmath.mpf(1)
        for p, v in r.eps_terms.items():
            if 2 * p <= n:
                c[int(2 * p)] = v
        p, q = mpmath.pade(c, L, M)
    return tuple(float(x) for x in p), tuple(float(x) for x in q)


def rational_in_sqrt_u(coefficients, u):
    """Evaluate ``num(v*)/den(v*)`` at ``v* = u^(1/2)`` (coefficients lowest power first)."""
    num, den = coefficients
    s = np.sqrt(np.asarray(u, dtype=float))
    return np.polyval(num[::-1], s) / np.polyval(den[::-1], s)


def pade_anchors(u_max=4.0, points=4001, ranges=(0.1, 0.5, 1.0, 2.0, 4.0)):
    """Errors of the [3/6] (Yade's coefficients) and [1/4] Padé approximants against the exact eps (force criterion).

    The exact eps is the shipped module's (certified to 1.3e-13 for u <= 4). The [1/4] is built here from
    the exact series and rounded to 6 digits as the published approximants are.

    Returns
    -------
    dict
        ``{name: {"coefficients": ..., "max_abs": {u_max: ...}, "max_rel": {u_max: ...}}}``.
    """
    from ..codegen import default_module

    m = default_module()
    u = np.linspace(0.0, u_max, points)
    exact = m.epsilon_u(u, "force")
    p14 = tuple(tuple(float(f"{c:.6g}") for c in part) for part in pade_of_series(1, 4))
    out = {}
    for name, coeffs, source in (("[3/6]", YADE_PADE_3_6, "Yade pkg/dem/HertzMindlin.cpp (Mueller and Poeschel 2011)"),
                                 ("[1/4]", p14, "built from the exact series, rounded to 6 digits")):
        err = rational_in_sqrt_u(coeffs, u) - exact
        out[name] = {"coefficients": coeffs, "source": source,
                     "max_abs": {r: float(np.max(np.abs(err[u <= r]))) for r in ranges if r <= u_max},
                     "max_rel": {r: float(np.max(np.abs(err[u <= r] / exact[u <= r]))) for r in ranges if r <= u_max}}
    return out
