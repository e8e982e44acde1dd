r"""The series against direct numerical integration, and the paper's own fit.

:func:`compare` evaluates ``eps`` and ``t_c`` from the coefficients and from
:func:`derivation.arbiter.integration.collide` in physical units.  :func:`paper_fit`
redoes the check at the end of the paper: integrate at ``alpha = 0.05`` for a
range of ``v``, fit ``eps = 1 - C_1 u + C_2 u^2`` (C_1, C_2 free) and
``Theta_c = Theta_c0 (1 + C_1 u / 10)`` (C_1 free), ``u = alpha v^(1/5)``.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import mpmath
import numpy as np

from ..checks import InputError
from ..model import VISCOELASTIC, criterion_from, entry
from ..progress import bar
from ..stages.coefficients import coefficients, decimal, expansion
from .integration import U_MAX, collide, collide_scaled_mp, physical_scales

__all__ = ["series_values", "radius_of_convergence", "series_radius", "compare", "compare_mp", "default_velocities", "paper_fit",
           "PAPER_VALUES", "Comparison", "PreciseComparison"]

@dataclass(frozen=True)
class Comparison:
    """The series against direct integration in physical units at one impact speed (:func:`compare`).

    Attributes
    ----------
    g, u : float
        The speed and its scaled damping.
    beyond_radius : bool
        u at or beyond the series' radius of convergence: the series values are None.
    eps_series, eps_direct : float
        eps from the summed series and from direct integration.
    eps_error, eps_rel_error : float
        Their difference, absolute and relative.
    tc_series, tc_direct, tc_relative_error : float
        The same for the collision time (s).
    """
    g: float
    u: float
    beyond_radius: bool
    eps_series: float | None
    eps_direct: float
    eps_error: float | None
    eps_rel_error: float | None
    tc_series: float | None
    tc_direct: float
    tc_relative_error: float | None


@dataclass(frozen=True)
class PreciseComparison:
    """The series against mpmath integration at one speed, as decimal strings (:func:`compare_mp`).

    Attributes
    ----------
    g, u : str
    order : int
        The terms summed.
    eps_series, eps_direct, eps_error, tc_relative_error : str
    """
    g: str
    u: str
    order: int
    eps_series: str
    eps_direct: str
    eps_error: str
    tc_relative_error: str


_U_DEFAULT = (0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.45, 0.6)
#: Terms of the radius estimate that decides where the series is shown (xi: 1.397 from 30 terms; force: 1.163)
_RADIUS_TERMS = 30


def series_values(u, terms, digits=20, criterion="xi", model=VISCOELASTIC):
    """``eps(u)`` and the duration factor ``1 + sum_p d_p u^p`` from the truncated series.

    Parameters
    ----------
    u : float or array
        The scaled velocity (for the paper's law ``(3/2) A rho^(2/5) g^(1/5)``).
    terms : int
        Every power of u up to ``terms`` is summed.
    digits : int
        Digits of the coefficients used.
    criterion : {"xi", "force"}
    model : str or derivation.model.Model

    Returns
    -------
    (ndarray, ndarray, float)
        ``eps``, the duration factor, and the undamped duration ``T_0`` (``Theta_c0``) in scaled time.

    Examples
    --------
    >>> eps, f, th = series_values(0.0, 3)
    >>> float(eps[0]), float(f[0]), round(th, 6)
    (1.0, 1.0, 3.218065)
    >>> eps, f, th = series_values([0.1], 20, criterion="force")
    >>> round(float(eps[0]), 12)
    0.892858875507
    """
    r = expansion(terms, digits, criterion, model)
    u = np.atleast_1d(np.asarray(u, dtype=float))
    eps = 1 + sum(float(v) * u ** float(p) for p, v in r.eps_terms.items())
    dur = 1 + sum(float(v) * u ** float(p) for p, v in r.duration_terms.items())
    return eps, dur, float(r.T_0)


@functools.lru_cache(maxsize=32)  # a pure function of its arguments, asked again by each comparison (seconds each)
def radius_of_convergence(terms=40, digits=20, criterion="xi", model=VISCOELASTIC):
    """Radius of convergence of the u-series of eps, from its coefficients.

    Where the ``C_k = (-1)^k e_k`` of an integer-power series are all positive (the paper's law with the
    criterion ``xi``) the ratios ``C_k / C_(k+1)`` approach the radius like ``R (1 + c/k)``; a
    straight-line fit of the last ten ratios against ``1/k`` is extrapolated to ``1/k = 0`` (Domb-Sykes),
    and the nearest singularity lies on the negative u axis (the energy-gaining inverse collision).
    Otherwise (the criterion ``force``, a series in ``u^(1/2)`` whose coefficients do not have one sign,
    or a law with a vanishing coefficient) the ratios do not settle; the root test ``|e_p|^(-1/p)`` over
    the last ten non-zero powers is used instead, and its smallest value returned (about 1.16 from 40
    terms for the paper's law: the force series converges on a smaller disc).

    Returns
    -------
    (float, float)
        The radius and the last ratio (or root).

    Examples
    --------
    >>> R, last = radius_of_convergence(16)        # 1.3968 from 30 terms, 1.39 extrapolated further
    >>> 1.39 < R < 1.43 < last < 1.45
    True
    >>> R, last = radius_of_convergence(16, criterion="force")
    >>> 1.1 < R < 1.3
    True
    """
    e = expansion(terms, digits, criterion, model).eps_terms
    powers = sorted(e)
    C = [(-1) ** int(p) * e[p] for p in powers]
    if all(p.denominator == 1 for p in powers) and all(c > 0 for c in C):
        C = np.array([float(c) for c in C])
        k = np.arange(1, len(C))
        ratio = C[:-1] / C[1:]
        slope, intercept = np.polyfit(1.0 / k[-10:], ratio[-10:], 1)
        return float(intercept), float(ratio[-1])
    last = [p for p in powers if e[p] != 0][-10:]
    roots = [float(abs(e[p]) ** (-1 / (mpmath.mpf(p.numerator) / p.denominator))) for p in last]
    return min(roots), roots[-1]


def series_radius(criterion="xi", model=VISCOELASTIC):
    """The radius of convergence of eps's u-series from :data:`_RADIUS_TERMS` terms: a named model's recorded
    value (:attr:`derivation.model.Entry.radius`), else :func:`radius_of_convergence` (seconds).

    Examples
    --------
    >>> round(series_radius(), 4), round(series_radius("force"), 4)
    (1.3968, 1.1633)
    """
    record = entry(model)
    if record.model == model and record.radius is not None:
        return record.radius[criterion_from(criterion).value]
    return radius_of_convergence(_RADIUS_TERMS, criterion=criterion, model=model)[0]


def default_velocities(damping, stiffness, model=VISCOELASTIC):
    """Impact velocities at which ``u`` takes the values 0.01 ... 0.6 (one velocity, 1, where eps does not
    depend on g).

    Examples
    --------
    >>> [round(g, 4) for g in default_velocities(0.01, 1.0)[:2]]
    [0.1317, 4.214]
    """
    if model.g_independent:
        return [1.0]
    return [model.velocity_for(u, damping, stiffness) for u in _U_DEFAULT]


def compare(damping, stiffness, velocities, terms=30, criterion="xi", model=VISCOELASTIC):
    """Rows comparing the series with direct integration in physical units, for each impact velocity.

    Parameters
    ----------
    damping, stiffness : float
        The model's parameters (``model.parameters``: A and rho for the paper's law, c and k otherwise).
    velocities : sequence of float
    terms : int
        The series is summed to ``u^terms``.
    criterion : {"xi", "force"}
    model : str or derivation.model.Model

    Returns
    -------
    list of Comparison
        One per velocity; the series values are None where u is at or beyond the radius of convergence
        (computed only where some u exceeds 1).

    Raises
    ------
    derivation.checks.InputError
        Before any work, if a velocity gives u beyond :data:`derivation.arbiter.integration.U_MAX`.

    Examples
    --------
    >>> row = compare(0.01, 1.0, [1.0], terms=10)[0]   # u^10 = 6e-19
    >>> row.u, abs(row.eps_error) < 1e-12
    (0.015, True)
    """
    g = np.asarray(velocities, dtype=float)
    with np.errstate(all="ignore"):
        u = model.u(g, damping, stiffness) * np.ones_like(g)
    for gi, ui in zip(g, u, strict=True):  # before any work: every velocity must be one the integrator treats
        if not ui <= U_MAX:
            raise InputError(f"g = {float(gi)!r} gives u = {model.u_formula} = {ui:.4g} > {U_MAX:g}: beyond "
                             "the direct integration (the collision is overdamped there)", name="g")
    for gi in g:  # and one that double precision integrates in physical units
        physical_scales(float(gi), stiffness, model)
    eps_s, f_s, theta = series_values(u, terms, criterion=criterion, model=model)
    radius = series_radius(criterion, model) if np.any(u > 1.0) else None
    rows = []
    for gi, ui, es, fs in bar(list(zip(g, u, eps_s, f_s, strict=True)), desc="direct integration"):
        ed, td, _ = collide(gi, damping, stiffness, criterion=criterion, model=model)
        beyond = radius is not None and ui >= radius
        _, (pk, pg) = model.scales
        ts = theta * stiffness**pk * gi**pg * fs
        rows.append(Comparison(float(gi), float(ui), bool(beyond), None if beyond else float(es), float(ed),
                               None if beyond else float(es - ed), None if beyond else float(es / ed - 1),
                               None if beyond else float(ts), float(td), None if beyond else float(ts / td - 1)))
    return rows


def compare_mp(damping, stiffness, velocities, digits, terms=None, criterion="xi", model=VISCOELASTIC):
    """The series against direct integration at ``digits`` digits (mpmath), for each velocity.

    ``damping``, ``stiffness`` (the model's parameters) and the velocities may be decimal strings, which
    are used exactly.  The integration is :func:`derivation.arbiter.integration.collide_scaled_mp` at the
    collision's u, with the duration ``tau`` times the model's time unit.  The number of terms defaults to
    the smallest with ``(u/R)^K < 10^-digits`` (R: :func:`radius_of_convergence`); u must lie below
    ``0.8 R``, where 60 terms still reach 40 digits.

    Returns
    -------
    list of PreciseComparison
        One per velocity, the numbers as decimal strings.

    Examples
    --------
    >>> row = compare_mp("0.1", "1", ["0.01"], 12)[0]     # u = 0.06: 14 terms
    >>> row.order, abs(float(row.eps_error)) < 1e-12
    (14, True)
    """
    dps = digits + 10
    radius = series_radius(criterion, model)
    rows = []
    with mpmath.workdps(dps):
        damping_, stiffness_ = mpmath.mpf(damping), mpmath.mpf(stiffness)
        for g in bar(velocities, desc="mpmath integration"):
            g_ = mpmath.mpf(g)
            u = model.u(g_, damping_, stiffness_)
            if float(u) >= 0.8 * radius:
                raise InputError(f"g = {g} gives u = {float(u):.4g}, too close to the series' radius {radius:.3f} "
                                 "for a comparison at this many digits (u < 0.8 R)", name="g")
            K = terms or min(60, max(5, math.ceil(digits / -math.log10(float(u) / radius)) + 5))
            r = expansion(K, digits + 5, criterion, model)
            eps_s = 1 + sum(v * u ** (mpmath.mpf(p.numerator) / p.denominator) for p, v in r.eps_terms.items())
            tau_s = r.T_0 * (1 + sum(v * u ** (mpmath.mpf(p.numerator) / p.denominator)
                                     for p, v in r.duration_terms.items()))
            eps_d, tau_d = collide_scaled_mp(u, dps, criterion, model)
            rows.append(PreciseComparison(str(g), decimal(u, 12), K, decimal(eps_s, digits), decimal(eps_d, digits),
                                          mpmath.nstr(eps_s - eps_d, 3), mpmath.nstr(tau_s / tau_d - 1, 3)))
    return rows


#: The paper's own fitted values at alpha = 0.05 (its last section).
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


