r"""Fitting the damping of a contact model to a table of measured eps(g), with its uncertainty.

The model's one damping constant (``A`` for the viscoelastic law, ``c`` with ``k = rho`` for the others,
CONVENTIONS.md "Fitting measured data") is found by weighted least squares on the shipped *certified*
evaluators (no ODE in the loop):

    chi^2(p) = sum_i ((eps_i - eps(g_i; p)) / sigma_i)^2,

minimised over the range of p for which every point stays inside the module's certified range of u.  The
standard uncertainty is ``sqrt((J^T W J)^-1)`` from the Jacobian at the minimum, scaled by the reduced
chi-square when no ``sigma`` is given (the scatter of the residuals then measures the noise), as
``scipy.optimize.curve_fit`` with ``absolute_sigma`` true or false.  With several models (``model="all"``) the fits
are ranked by chi-square; all models have one parameter, so the Akaike criterion orders them the same way and
its differences say whether the data can tell them apart (``delta_aic < 2``: not).

Examples
--------
>>> import numpy as np
>>> from derivation.codegen import default_module
>>> g = np.geomspace(0.1, 10, 12)
>>> data = Data(g, default_module().epsilon(g, 2e-6, 1e10), None, list(range(2, 14)), "example")
>>> r = fit(data, 1e10)
>>> f"{r['value']:.6e}", r["parameter"], r["n"]
('2.000000e-06', 'A', 12)
"""

from __future__ import annotations

import csv
import io
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..model import CRITERIA, MODELS, VISCOELASTIC, model_from

__all__ = ["EXAMPLE_DATA", "Data", "read_data", "parse_data", "fit", "fit_all", "render_fits", "plot_fits", "draw_fits", "as_json"]


#: A synthetic drop-test table shipped with the package (made by examples/make_synthetic_data.py: direct
#: integration, A = 3e-6 s, rho = 1e10, plus seeded noise; no published table was available to the project).
EXAMPLE_DATA = str(Path(__file__).resolve().parents[1] / "data" / "synthetic_steel.csv")


@dataclass(frozen=True)
class Data:
    """Measured points: ``g``, ``eps``, optional ``sigma`` (arrays) and the line of each point in its file."""

    g: np.ndarray
    eps: np.ndarray
    sigma: object
    lines: list
    source: str


def _number(text, column, line, source):
    try:
        value = float(text)
    except (TypeError, ValueError):
        raise ValueError(f"{source}, line {line}: column {column!r} is not a number: {text!r}") from None
    if not math.isfinite(value):
        raise ValueError(f"{source}, line {line}: column {column!r} is not finite: {text!r}")
    return value


def parse_data(text, source="data", fmt=None):
    """Points from CSV (header ``g,eps[,sigma]``, ``#`` comments) or JSON (a list of objects with those keys).

    Raises ValueError with the line number for a missing column, a non-numeric cell, eps outside (0, 1],
    g <= 0, sigma <= 0, a duplicated header name, an empty table.

    Examples
    --------
    >>> d = parse_data("# drop tests\\ng,eps\\n0.5,0.91\\n1.0,0.88\\n")
    >>> d.g.tolist(), d.lines
    ([0.5, 1.0], [3, 4])
    >>> parse_data("g,eps\\n1.0,1.2\\n")
    Traceback (most recent call last):
    ...
    ValueError: data, line 2: eps must be in (0, 1], got 1.2
    """
    if fmt is None:
        fmt = "json" if text.lstrip().startswith(("[", "{")) else "csv"
    rows = []  # (line, {column: text})
    if fmt == "json":
        try:
            doc = json.loads(text)
        except json.JSONDecodeError as exc:
            raise ValueError(f"{source}, line {exc.lineno}: not valid JSON ({exc.msg})") from None
        if not isinstance(doc, list):
            raise ValueError(f"{source}: JSON data must be a list of objects with keys g, eps (and sigma)")
        for i, item in enumerate(doc, 1):
            if not isinstance(item, dict):
                raise ValueError(f"{source}, entry {i}: not an object with keys g, eps")
            rows.append((i, {k: item.get(k) for k in ("g", "eps", "sigma") if k in item}))
        has_sigma = bool(rows) and all("sigma" in r for _, r in rows)
        if rows and any("sigma" in r for _, r in rows) and not has_sigma:
            first = next(i for i, r in rows if "sigma" not in r)
            raise ValueError(f"{source}, entry {first}: sigma is missing (give it for every point or none)")
        label = "entry"
    else:
        lines = text.splitlines()
        content = [(n, line) for n, line in enumerate(lines, 1) if line.strip() and not line.lstrip().startswith("#")]
        if not content:
            raise ValueError(f"{source}: empty (no header line and no data)")
        n0, header_line = content[0]
        header = [h.strip().lower() for h in next(csv.reader([header_line]))]
        seen = set()
        for h in header:
            if h in seen:
                raise ValueError(f"{source}, line {n0}: column {h!r} appears twice in the header")
            seen.add(h)
        for need in ("g", "eps"):
            if need not in header:
                raise ValueError(f"{source}, line {n0}: the header must name the columns g and eps "
                                 f"(and optionally sigma), got {header_line.strip()!r}")
        has_sigma = "sigma" in header
        for n, line in content[1:]:
            cells = next(csv.reader(io.StringIO(line)))
            if len(cells) != len(header):
                raise ValueError(f"{source}, line {n}: {len(cells)} cells for {len(header)} columns")
            rows.append((n, dict(zip(header, cells, strict=True))))
        label = "line"
    if not rows:
        raise ValueError(f"{source}: no data points")
    g, eps, sigma, where = [], [], [], []
    for n, r in rows:
        place = f"{source}, {label} {n}"
        for column in ("g", "eps") + (("sigma",) if has_sigma else ()):
            if column not in r or r[column] is None or (isinstance(r[column], str) and not r[column].strip()):
                raise ValueError(f"{place}: column {column!r} is missing")
        gv = _number(r["g"], "g", n, source)
        ev = _number(r["eps"], "eps", n, source)
        if not gv > 0:
            raise ValueError(f"{place}: g must be positive, got {gv!r}")
        if not 0 < ev <= 1:
            raise ValueError(f"{place}: eps must be in (0, 1], got {ev!r}")
        if has_sigma:
            sv = _number(r["sigma"], "sigma", n, source)
            if not sv > 0:
                raise ValueError(f"{place}: sigma must be positive, got {sv!r}")
            sigma.append(sv)
        g.append(gv)
        eps.append(ev)
        where.append(n)
    return Data(np.array(g), np.array(eps), np.array(sigma) if has_sigma else None, where, source)


def read_data(path):
    """:func:`parse_data` of a file (``.json`` as JSON, anything else as CSV)."""
    import os

    if not os.path.isfile(path):
        raise ValueError(f"data: no such file: {path}")
    try:
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
    except (OSError, UnicodeDecodeError) as exc:
        raise ValueError(f"data: cannot read {path}: {exc}") from None
    return parse_data(text, os.path.basename(path), "json" if path.lower().endswith(".json") else None)


def _evaluator(model):
    from ..codegen import model_module

    m = model_module(model)
    if m is None:
        raise ValueError(f"model {model.name}: fitting needs a shipped certified module (the named models)")
    return m


def _u_per_parameter(model, g, k):
    # u = p * s(g): s = (3/2) rho^(2/5) g^(1/5) (viscoelastic), k^(-(b+1)/(a+1)) g^gamma (others)
    if model == VISCOELASTIC:
        return 1.5 * k**0.4 * g**0.2
    return k ** float(model.stiffness_exponent) * g ** float(model.velocity_exponent)


def fit(data, k, model="viscoelastic", criterion="xi"):
    """Weighted least-squares fit of one model's damping constant to measured points.

    Parameters
    ----------
    data : Data
    k : float
        ``rho`` of the material (for the other models their stiffness ``k = rho``).
    model : str or Model
    criterion : {"xi", "force"}

    Returns
    -------
    dict
        ``model``, ``criterion``, ``parameter`` (``"A"`` or ``"c"``), ``value``, ``std``, ``chi2``,
        ``chi2_reduced``, ``n``, ``residuals`` (measured minus fitted), ``sigma_given``, ``u_range``.

    Raises
    ------
    ValueError
        Fewer than two points, or a point no parameter can reach (named by its line).
    """
    from scipy.optimize import minimize_scalar

    from ..checks import choice, positive

    model = model_from(model)
    criterion = choice(criterion, "criterion", CRITERIA)
    k = positive(k, "rho")
    n = len(data.g)
    if n < 2:
        raise ValueError(f"data: {n} point(s) for one parameter and its uncertainty; give at least 2")
    m = _evaluator(model)
    top = m.RANGES[criterion]
    lowest = float(m.epsilon_u(top, criterion))
    for e, line in zip(data.eps, data.lines, strict=True):
        if e < lowest:
            raise ValueError(f"{data.source}, line {line}: eps = {e!r} is below {lowest:.4f}, the lowest eps of the "
                             f"model {model.name} (criterion {criterion!r}) in its certified range: no damping fits it")
    s = _u_per_parameter(model, data.g, k)
    if not (np.all(np.isfinite(s)) and np.all(s > 0)):
        raise ValueError(f"rho = {k!r} and the velocities give a scale of u outside double precision; rescale the units")
    # the parameter in units of the largest one that keeps every point in the certified range, q = p / p_max in
    # [0, 1], so that the search and the Jacobian are of order one whatever the units
    p_max = top / float(np.max(s))
    r = s / float(np.max(s)) * top  # u = q r
    w = 1.0 / data.sigma**2 if data.sigma is not None else np.ones(n)

    def f(q):
        return m.epsilon_u(np.minimum(q * r, top), criterion)

    def chi2(q):
        return float(np.sum(w * (data.eps - f(q)) ** 2))

    # the minimum in [0, 1]: a coarse scan, then bounded Brent on the best bracket
    grid = np.linspace(0.0, 1.0, 65)
    i = int(np.argmin([chi2(q) for q in grid]))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]
    q = float(minimize_scalar(chi2, bounds=(lo, hi), method="bounded", options={"xatol": 1e-14}).x)

    def jacobian(q):
        h = 1e-6 * max(q, 1e-3)
        lo_, hi_ = max(q - h, 0.0), min(q + h, 1.0)
        return (f(hi_) - f(lo_)) / (hi_ - lo_)

    # chi^2 is flat to rounding within sqrt(machine epsilon) of its minimum: Gauss-Newton steps on the
    # residuals themselves give the last digits
    for _ in range(3):
        J = jacobian(q)
        info = float(np.sum(w * J**2))
        if not info > 0:
            break
        q = min(max(q + float(np.sum(w * J * (data.eps - f(q)))) / info, 0.0), 1.0)
    J = jacobian(q)
    resid = data.eps - f(q)
    chi2_min = float(np.sum(w * resid**2))
    red = chi2_min / (n - 1)
    info = float(np.sum(w * J**2))
    var = 1.0 / info if info > 0 else math.inf
    if data.sigma is None:
        var *= red
    p = q * p_max
    return {"model": model, "criterion": criterion, "parameter": "A" if model == VISCOELASTIC else "c",
            "value": p, "std": math.sqrt(var) * p_max, "chi2": chi2_min, "chi2_reduced": red, "n": n,
            "residuals": resid.tolist(), "sigma_given": data.sigma is not None, "k": k,
            "at_bound": q >= 1 - 1e-9, "u_range": (float(q * np.min(r)), float(q * top))}


def fit_all(data, k, criteria=CRITERIA):
    """:func:`fit` for every named model and criterion, best first, with Akaike differences.

    The criterion is ``n ln(chi2/n) + 2`` without sigma (Gaussian likelihood, noise fitted) and ``chi2 + 2``
    with it; ``delta_aic`` is the difference to the best, and ``indistinguishable`` marks ``delta_aic < 2``.
    Points a model cannot reach exclude that model (reported under ``excluded``).
    """
    fits, excluded = [], []
    from ..stages.separation import departs

    for name in MODELS:
        for criterion in criteria:
            if criterion == "force" and not departs(MODELS[name]) and "xi" in criteria:
                continue  # a <= b: the same curve as xi (hunt-crossley)
            try:
                fits.append(fit(data, k, name, criterion))
            except ValueError as exc:
                excluded.append({"model": name, "criterion": criterion, "reason": str(exc)})
    if not fits:
        raise ValueError("data: no model fits these points: " + "; ".join(e["reason"] for e in excluded))
    for r in fits:
        r["aic"] = (r["chi2"] + 2) if r["sigma_given"] else (r["n"] * math.log(max(r["chi2"], 1e-300) / r["n"]) + 2)
    fits.sort(key=lambda r: r["aic"])
    for r in fits:
        r["delta_aic"] = r["aic"] - fits[0]["aic"]
        r["indistinguishable"] = r["delta_aic"] < 2
    return fits, excluded


def as_json(r):
    """One fit in the JSON shape of CONVENTIONS.md (reals as strings)."""
    doc = {"model": r["model"].as_dict(), "criterion": r["criterion"], "parameter": r["parameter"],
           "value": repr(r["value"]), "std": repr(r["std"]), "chi2_reduced": repr(r["chi2_reduced"]), "n": r["n"],
           "residuals": [repr(x) for x in r["residuals"]], "chi2": repr(r["chi2"]),
           "sigma_given": r["sigma_given"], "at_bound": r["at_bound"]}
    for key in ("aic", "delta_aic"):
        if key in r:
            doc[key] = repr(r[key])
    if "indistinguishable" in r:
        doc["indistinguishable"] = r["indistinguishable"]
    return doc


def render_fits(fits, data, excluded=()):
    """A small text table of one or several fits."""
    lines = [f"# {len(data.g)} points from {data.source}; " + ("weights 1/sigma^2" if data.sigma is not None else
             "no sigma: uncertainty from the scatter of the residuals")]
    lines.append(f"{'model':14s} {'crit':5s} {'param':5s} {'value':>14s} {'std':>11s} {'chi2_red':>10s}"
                 + ("  dAIC" if len(fits) > 1 else ""))
    for r in fits:
        row = (f"{r['model'].name:14s} {r['criterion']:5s} {r['parameter']:5s} {r['value']:14.7e} {r['std']:11.3e} "
               f"{r['chi2_reduced']:10.4g}")
        if len(fits) > 1:
            row += f"  {r['delta_aic']:5.2f}" + ("  (cannot be told apart from the best)" if r is not fits[0]
                                                 and r["indistinguishable"] else "")
        if r["at_bound"]:
            row += "  [at the end of the certified range]"
        lines.append(row)
    for e in excluded:
        lines.append(f"# excluded {e['model']} ({e['criterion']}): {e['reason']}")
    if len(fits) == 1:
        r = fits[0]
        lines.append("# residuals (measured - fitted): " + " ".join(f"{x:+.2e}" for x in r["residuals"]))
    return "\n".join(lines) + "\n"


def plot_fits(fits, data, path, best=4):
    """Data with error bars, the fitted curves of the (best few) models and the residuals, written to ``path``."""
    import matplotlib.figure

    fig = matplotlib.figure.Figure(figsize=(7, 6))
    draw_fits(fig, fits, data, best)
    fig.savefig(path, dpi=110, metadata={"Software": None})
    return path


def draw_fits(fig, fits, data, best=4):
    """Draw the data, the fitted curves and the residuals into a matplotlib Figure (two axes)."""
    from ..codegen import model_module

    ax, ax_r = fig.subplots(2, 1, sharex=True, gridspec_kw={"height_ratios": (3, 1.3)})
    yerr = data.sigma if data.sigma is not None else None
    ax.errorbar(data.g, data.eps, yerr=yerr, fmt="ko", ms=4, capsize=2, label="measured")
    gg = np.geomspace(float(np.min(data.g)), float(np.max(data.g)), 200)
    for i, r in enumerate(fits[:best]):
        m = model_module(r["model"])
        s = _u_per_parameter(r["model"], gg, r["k"])
        u = np.minimum(r["value"] * s, m.RANGES[r["criterion"]])
        label = f"{r['model'].name} ({r['criterion']}): {r['parameter']} = {r['value']:.4g} ± {r['std']:.2g}"
        ax.plot(gg, m.epsilon_u(u, r["criterion"]), color=f"C{i}", lw=1.6, label=label)
        ax_r.plot(data.g, r["residuals"], "o-", color=f"C{i}", ms=3, lw=0.8)
    ax.set_xscale("log")
    ax.set_ylabel(r"coefficient of restitution $\epsilon$")
    ax.legend(fontsize=7)
    ax_r.axhline(0, color="k", lw=0.6)
    if yerr is not None:
        ax_r.errorbar(data.g, np.zeros_like(data.g), yerr=yerr, fmt="none", ecolor="0.6", capsize=2)
    ax_r.set_xlabel("impact velocity g (m/s)")
    ax_r.set_ylabel("measured − fit")
    fig.tight_layout()
    return fig
