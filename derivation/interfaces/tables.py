"""Text and JSON renderings of the library's results, shared by the command line and the notebooks.

The library returns data (rows, dicts); everything that turns it into tables or JSON documents is here
(plots: :mod:`derivation.interfaces.figures`).
"""

from __future__ import annotations

import io
import json
import math
from dataclasses import asdict
from fractions import Fraction

from ..model import VISCOELASTIC, entry
from ..stages.series import Term
from .formatting import expr_latex, frac_latex, fraction_key, terms_latex, terms_text

__all__ = ["paper_view", "json_strings", "calibration_json", "render_calibration", "comparison_json", "render_verification",
           "render_comparison", "render_comparison_mp", "render_family_comparison", "render_paper_fit",
           "fit_as_json", "render_fits", "render_audit_table", "render_code_comparison", "audit_table_cells",
           "render_strong_damping", "render_coefficients", "render_series", "render_chung_ooi"]


def paper_view(model):
    """Whether ``model``'s results are printed in the paper's notation (its :attr:`derivation.model.Entry.notation`:
    alpha, v and Theta in the series, C_k, T_k and Theta_c0 in the coefficients, A and rho as parameters), else in
    the family's (u, e_p, d_p, T_0, c and k).  The one place the text renderings ask."""
    return entry(model).notation == "paper"


def _real(x):
    return None if x is None else repr(x)


def calibration_json(r):
    """The JSON document of one :class:`derivation.applications.calibration.Calibration`, the same keys for every
    model: the two parameters under the model's own names (``A`` and ``rho``, or ``c`` and ``k``), reals as
    decimal strings."""
    p, q = r.model.parameters
    return {"model": r.model.as_dict(), "criterion": r.criterion, "parameter": p, p: repr(r.damping),
            q: repr(r.stiffness), "u": repr(r.u), "eps": repr(r.eps), "g": _real(r.g), "g_independent": r.g_independent,
            "collision_time": _real(r.collision_time), "eps_direct_integration": repr(r.check),
            "check": r.check_route, "route": r.route,
            "predictions": [{k: repr(v) for k, v in asdict(x).items()} for x in r.predictions]}


def _check_line(r):
    if r.check != r.check:  # NaN: u beyond what the arbiter integrates (the module's asymptotic piece)
        return f"no check by direct integration: {r.check_route} (target {r.eps})"
    return f"check by direct integration ({r.check_route}): eps = {r.check:.13f} (target {r.eps})"


def render_calibration(r):
    """The text report of one :class:`derivation.applications.calibration.Calibration`."""
    model, g = r.model, r.g
    if paper_view(model):
        lines = ["# criterion force: the spheres part when the contact force first vanishes (as in MercuryDPM, Yade)"
                 ] if r.criterion == "force" else []
        lines += [f"A = {r.damping!r} s   (u = {r.u:.12g} at g = {g:g} m/s)",
                  f"rho = {r.stiffness!r} m^(-1/2) s^(-2)",
                  f"collision time at g: {r.collision_time:.6e} s",
                  _check_line(r)]
        unit = " s"
    else:
        lines = [f"# model {model.name}: xi'' + k xi^({model.a}) + c xi^({model.b}) xi' = 0 per unit effective mass, "
                 f"criterion {r.criterion}"]
        if r.g_independent:
            lines.append(f"# eps does not depend on g for this model: u = c / sqrt(k) = {r.u:.15g} fixes it"
                         + (" (--g is not needed)" if g is None else ""))
        lines.append(f"c = {r.damping!r}   (u = {r.u:.12g}, k = {r.stiffness!r})")
        if r.collision_time is not None:
            lines.append(f"collision time at g = {g:g}: {r.collision_time:.6e}")
        lines.append(f"{_check_line(r)}; solved on the {r.route}")
        unit = ""
    for x in r.predictions:
        lines.append(f"  g = {x.g:<10g} u = {x.u:<10.6f} eps = {x.eps:.12f}   t_c = {x.collision_time:.6e}{unit}")
    return "\n".join(lines) + "\n"


#: The keys of a row of ``verify``'s JSON: those of :func:`derivation.arbiter.verification.compare`, and the same
#: durations and relative error under the names the other models' rows had (``t_series``, ``t_direct``,
#: ``t_rel_error``).
_ROW_KEYS = (("g", "g"), ("u", "u"), ("beyond_radius", "beyond_radius"), ("eps_series", "eps_series"),
             ("eps_direct", "eps_direct"), ("eps_error", "eps_error"), ("eps_rel_error", "eps_rel_error"),
             ("tc_series", "tc_series"), ("tc_direct", "tc_direct"), ("tc_relative_error", "tc_relative_error"),
             ("t_series", "tc_series"), ("t_direct", "tc_direct"), ("t_rel_error", "tc_relative_error"))


def comparison_json(model, damping, stiffness, order, criterion, rows, u_critical, fit=None, digits=None,
                    mp_rows=None):
    """The JSON document of ``verify``, the same keys for every model (the parameters under the model's names)."""
    p, q = model.parameters

    def cell(x):
        return x if x is None or isinstance(x, bool) else repr(x)

    doc = {"model": model.as_dict(), "criterion": criterion, "u_critical": u_critical, p: repr(damping),
           q: repr(stiffness), "order": order,
           "rows": [{name: cell(getattr(r, key)) for name, key in _ROW_KEYS} for r in rows]}
    if fit:
        doc["paper_fit"] = json_strings(fit)
    if mp_rows:
        doc["high_precision"] = {"digits": digits, "rows": [asdict(r) for r in mp_rows]}
    return doc


def json_strings(doc):
    """The JSON number rule: reals as decimal strings, counts as integers (CONVENTIONS.md)."""
    if isinstance(doc, dict):
        return {k: json_strings(v) for k, v in doc.items()}
    if isinstance(doc, (list, tuple)):
        return [json_strings(v) for v in doc]
    return repr(doc) if isinstance(doc, float) else doc


def render_verification(model, damping, stiffness, order, criterion, rows):
    """The text table of ``verify`` (:func:`derivation.arbiter.verification.compare` rows): absolute errors in
    the paper's notation, relative ones in the family's."""
    if not paper_view(model):
        return render_family_comparison(model, damping, stiffness, order, criterion, rows)
    head = "# criterion force: the spheres part when the contact force first vanishes\n" if criterion == "force" else ""
    return head + render_comparison(damping, stiffness, order, rows)


def render_comparison_mp(digits, rows, model=VISCOELASTIC):
    """Text table of :func:`derivation.arbiter.verification.compare_mp` rows."""
    lines = [f"# at {digits} digits: series against mpmath integration (odefun) at u = {model.u_formula}",
             f"{'g (m/s)':>10} {'u':>14} {'K':>3} {'eps series':>{digits + 3}} {'eps direct':>{digits + 3}} "
             f"{'difference':>10} {'t_c rel. diff':>13}"]
    for r in rows:
        lines.append(f"{r.g:>10} {r.u:>14} {r.order:>3} {r.eps_series:>{digits + 3}} "
                     f"{r.eps_direct:>{digits + 3}} {r.eps_error:>10} {r.tc_relative_error:>13}")
    return "\n".join(lines) + "\n"


def render_comparison(A, rho, terms, rows):
    """Text table of :func:`derivation.arbiter.verification.compare` rows of the paper's law (absolute errors)."""
    lines = [
        f"# A = {A:g} s, rho = {rho:g} m^(-1/2) s^(-2); series to u^{terms} against direct integration (DOP853, rtol 3e-14)",
        f"{'g (m/s)':>12} {'u':>8} {'eps series':>19} {'eps direct':>19} {'difference':>10} {'t_c series (s)':>15} {'rel. diff':>10}",
    ]
    for r in rows:
        if r.beyond_radius:
            lines.append(f"{r.g:12.5g} {r.u:8.4f} {'(beyond radius)':>19} {r.eps_direct:19.15f} {'':>10} "
                         f"{'(beyond radius)':>15}")
            continue
        lines.append(
            f"{r.g:12.5g} {r.u:8.4f} {r.eps_series:19.15f} {r.eps_direct:19.15f} "
            f"{r.eps_error:10.1e} {r.tc_series:15.9g} {r.tc_relative_error:10.1e}"
        )
    if any(r.beyond_radius for r in rows):
        lines.append("# (beyond radius): u is at or beyond the series' radius of convergence (1.39, or 1.16 for the")
        lines.append("# force criterion); the partial sums diverge there and are not shown")
    return "\n".join(lines) + "\n"


def render_paper_fit(fit):
    """Text report of :func:`derivation.arbiter.verification.paper_fit` with the explanation of the paper's numbers."""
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


def render_family_comparison(model, c, k, terms, criterion, rows):
    """Text table of :func:`derivation.arbiter.verification.compare` rows of any model (relative errors)."""
    lines = [f"# model {model.name}, criterion {criterion}: {terms}-term series against direct integration "
             f"(physical units, c = {c!r}, k = {k!r})",
             f"{'g':>12} {'u':>10} {'eps series':>18} {'eps direct':>18} {'rel err':>9} {'t rel err':>9}"]
    for r in rows:
        if r.beyond_radius:
            lines.append(f"{r.g:12.6g} {r.u:10.5f} {'(beyond radius)':>18} {r.eps_direct:18.14f}")
            continue
        lines.append(f"{r.g:12.6g} {r.u:10.5f} {r.eps_series:18.14f} {r.eps_direct:18.14f} "
                     f"{r.eps_rel_error:9.1e} {r.tc_relative_error:9.1e}")
    return "\n".join(lines) + "\n"


def fit_as_json(r):
    """One fit in the JSON shape of CONVENTIONS.md (reals as strings)."""
    doc = {"model": r.model.as_dict(), "criterion": r.criterion, "parameter": r.parameter,
           "value": repr(r.value), "std": repr(r.std), "chi2_reduced": repr(r.chi2_reduced), "n": r.n,
           "residuals": [repr(x) for x in r.residuals], "chi2": repr(r.chi2),
           "sigma_given": r.sigma_given, "at_bound": r.at_bound}
    for key in ("aic", "delta_aic"):
        if getattr(r, key) is not None:
            doc[key] = repr(getattr(r, key))
    if r.indistinguishable is not None:
        doc["indistinguishable"] = r.indistinguishable
    return doc


def render_fits(fits, data, excluded=()):
    """A small text table of one or several fits."""
    lines = [f"# {len(data.g)} points from {data.source}; " + ("weights 1/sigma^2" if data.sigma is not None else
             "no sigma: uncertainty from the scatter of the residuals")]
    lines.append(f"{'model':14s} {'crit':5s} {'param':5s} {'value':>14s} {'std':>11s} {'chi2_red':>10s}"
                 + ("  dAIC" if len(fits) > 1 else ""))
    for r in fits:
        row = (f"{r.model.name:14s} {r.criterion:5s} {r.parameter:5s} {r.value:14.7e} {r.std:11.3e} "
               f"{r.chi2_reduced:10.4g}")
        if len(fits) > 1:
            row += f"  {r.delta_aic:5.2f}" + ("  (cannot be told apart from the best)" if r is not fits[0]
                                                 and r.indistinguishable else "")
        if r.at_bound:
            row += "  [at the end of the certified range]"
        lines.append(row)
    for e in excluded:
        lines.append(f"# excluded {e['model']} ({e['criterion']}): {e['reason']}")
    if len(fits) == 1:
        r = fits[0]
        lines.append("# residuals (measured - fitted): " + " ".join(f"{x:+.2e}" for x in r.residuals))
    return "\n".join(lines) + "\n"


def render_audit_table(rows):
    """The audit as a text table: the eps each code really produces for each target."""
    targets = sorted({r["target"] for r in rows})
    lines = ["eps produced by each code's own conversion and force law (exact eps(u) of the member it simulates)",
             f"{'code / setting':58s} {'model':13s} {'crit':5s} " + " ".join(f"{t:>7g}" for t in targets)]
    keys = []
    for r in rows:
        key = (r["code"], r["setting"], r["model"], r["criterion"])
        if key not in keys:
            keys.append(key)
    for key in keys:
        cells = {r["target"]: r for r in rows if (r["code"], r["setting"], r["model"], r["criterion"]) == key}
        vals = " ".join(f"{cells[t]['eps_produced']:7.4f}" if cells[t]["eps_produced"] is not None else "      -"
                        for t in targets)
        lines.append(f"{key[0] + ': ' + key[1]:58s} {key[2]:13s} {key[3]:5s} {vals}")
    return "\n".join(lines) + "\n"


def render_code_comparison(comparison, fmt="text"):
    """``calibrate --for CODE --model M``: :func:`derivation.applications.conversions.code_comparison` as text or JSON."""
    name, model, criterion, eps = (comparison[k] for k in ("code", "model", "criterion", "eps"))
    u_exact, rows = comparison["u_exact"], comparison["rows"]
    if fmt == "json":
        doc = {"code": name, "model": model.as_dict(), "criterion": criterion, "eps": repr(eps),
               "u_exact": None if u_exact is None else repr(u_exact),
               "conversions": [{k: (repr(v) if isinstance(v, float) else v) for k, v in r.items()} for r in rows]}
        return json.dumps(doc) + "\n"
    lines = [f"# {name}, model {model.name}, target eps = {eps} (criterion {criterion})",
             ("no damping gives this eps with this end of contact" if u_exact is None else
              f"exact scaled damping u = {u_exact:.12g}  (the code's parameter for these laws, see "
              "derivation.applications.conversions)")]
    if not rows:
        lines.append(f"# {name} has no conversion formula for the model {model.name} in the audited sources")
    for r in rows:
        exact = ("no damping reaches it with this end of contact" if r["u_exact"] is None
                 else f"u = {r['u_exact']:.12g}")
        if r["u_code"] is None:
            lines.append(f"{r['setting']} ({r['criterion']}): no conversion formula; exact: {exact}   [{r['source']}]")
        else:
            target = ("" if r["input_for_target"] is None
                      else f"; to get {eps} give it e = {r['input_for_target']:.10f}")
            lines.append(f"{r['setting']} ({r['criterion']}): its formula gives u = {r['u_code']:.12g}, which produces "
                         f"eps = {r['eps_produced']:.10f}{target} (exact: {exact})   [{r['source']}]")
    return "\n".join(lines) + "\n"


def audit_table_cells(rows, measured, targets=(0.5, 0.1)):
    """The cells of the audit table: every row with its version, the eps predicted and, for the installed
    releases, the eps measured in the code, at ``targets``.

    ``rows`` are :func:`derivation.applications.conversions.audit` rows at ``targets``; ``measured`` the rows of
    ``derivation/data/audit_measured.json``.

    Returns
    -------
    header : list of str
    cells : list of list of str
        One list per code, version, setting and law (the setting in backquotes, as Markdown and the docs'
        audit page show code).

    Examples
    --------
    >>> from derivation.applications.conversions import audit
    >>> header, cells = audit_table_cells(audit(code="lammps", targets=(0.5, 0.1)), [])
    >>> header[-2:], cells[0][4:]
    (['eps predicted', 'eps measured here'], ['0.5000 / 0.1000', 'not run (read from source)'])
    """
    def cell(values):
        return " / ".join("-" if v is None else f"{v:.4f}" for v in values)

    got = {(r["code"], r["version"], r["setting"], r["target"]): r["measured"] for r in measured}
    header = ["code", "version", "setting", "law, end of contact", "eps predicted", "eps measured here"]
    cells = []
    seen = []
    for r in rows:
        key = (r["code"], r["version"], r["setting"], r["law"], r["criterion"])
        if key in seen:
            continue
        seen.append(key)
        mine = {x["target"]: x for x in rows if (x["code"], x["version"], x["setting"], x["law"], x["criterion"]) == key}
        predicted = cell(mine[t]["predicted"] for t in targets)
        values = [got.get((r["code"], r["version"], r["setting"], t)) for t in targets]
        if all(mine[t]["predicted"] is None for t in targets):
            run = "no conversion: the damping is given"
        else:
            run = cell(values) if any(v is not None for v in values) else "not run (read from source)"
        cells.append([r["code"], r["version"], f"`{r['setting']}`", f"{r['law']}, {r['criterion']}", predicted, run])
    return header, cells


def render_strong_damping(rows):
    """A text table of :func:`derivation.applications.evaluation.strong_damping_map`."""
    def show(x):
        return "-" if x is None else (f"{x:.10g}" if isinstance(x, float) else str(x))

    head = ("model", "a", "b", "regime", "u_c (xi)", "eps xi ~ K u^-p", "eps force ~ K u^-p", "Theta xi ~ D ...",
            "Theta force ~ D ...")
    lines = ["  ".join(f"{h:<18}" for h in head)]
    for r in rows:
        xi = "0 past u_c" if r["p_xi"] is None else f"{show(r['K_xi'])} u^-{r['p_xi']}"
        force = f"{show(r['K_force'])} u^-{r['p_force']}"
        d_xi = f"{r['D_xi']:.6g} {r['duration_xi']}" if r["duration_xi"] else "inf past u_c"
        d_force = f"{r['D_force']:.6g} {r['duration_force']}"
        cells = (r["model"], r["a"], r["b"], r["regime"], show(r["u_critical"]), xi, force, d_xi, d_force)
        lines.append("  ".join(f"{c:<18}" for c in cells))
    return "\n".join(lines) + "\n"


def render_coefficients(r, fmt, exact=None, u_critical=None, closed_form=None):
    """The output of ``derivation coefficients`` for the expansion ``r`` (text, ``"json"`` or ``"latex"``).

    The paper's law is shown in its own notation (:func:`paper_view`: ``C_k``, ``T_k``, ``Theta_c0`` for the
    criterion xi, the force criterion's powers with their exact forms in ``C_k`` and ``T_k``); every other model in
    the family's (``e_p``, ``d_p``, ``T_0``).  ``exact`` is the :class:`derivation.stages.exact.ExactForms` of
    ``--exact``; ``u_critical`` and ``closed_form`` go into the JSON.
    """
    out = io.StringIO()
    if not paper_view(r.model):
        _family_coefficients(r, fmt, exact, u_critical, closed_form, out)
    elif r.criterion == "xi":
        _paper_coefficients(r, fmt, exact, u_critical, out)
    else:
        _paper_force_coefficients(r, fmt, exact, out)
    return out.getvalue()


def _coefficient_rows(e, d, out):
    width = max([len(v) for v in e.values()] + [1])
    for p in sorted(set(e) | set(d), key=fraction_key):
        left = f"e_{p:<5}= {e[p]:<{width}}" if p in e else " " * (width + 8)
        right = f"   d_{p:<5}= {d[p]}" if p in d else ""
        out.write(left + right + "\n")


def _exact_json(doc, exact):
    doc.update({"eps_exact": {p: str(v) for p, v in exact.eps_terms.items()},
                "duration_exact": {p: str(v) for p, v in exact.duration_terms.items()},
                "T_0_exact": str(exact.T_0), "exact_symbols": exact.symbols})


def _exact_text(exact, out, latex=False):
    import sympy  # heavy: only --exact needs it

    show = sympy.latex if latex else str
    if not latex:
        out.write(f"\n# exact forms, each checked against the value above ({exact.symbols})\n")
    out.write(f"T_0 = {show(exact.T_0)}\n")
    for p, v in exact.eps_terms.items():
        out.write(f"e_{{{p}}} = {show(v)}\n" if latex else f"e_{p} = {v}\n")
    for p, v in exact.duration_terms.items():
        out.write(f"d_{{{p}}} = {show(v)}\n" if latex else f"d_{p} = {v}\n")


def _family_coefficients(r, fmt, exact, u_critical, closed_form, out):
    """Every power p <= K of eps and of the duration of a contact model."""
    model, K, D = r.model, r.terms, r.digits
    e, d, T_0 = r.strings()
    if fmt == "json":
        doc = {"order": K, "digits": D, "u": model.u_formula, "model": model.as_dict(),
               "criterion": r.criterion, "eps_terms": e, "duration_terms": d, "T_0": T_0,
               "u_critical": u_critical, "closed_form": closed_form}
        if exact:
            _exact_json(doc, exact)
        out.write(json.dumps(doc) + "\n")
        return
    if fmt == "latex":
        out.write(f"u = {model.u_formula}, \\quad T_0 = {T_0}\n")
        for p in sorted(set(e) | set(d), key=fraction_key):
            parts = ([f"e_{{{p}}} = {e[p]}"] if p in e else []) + ([f"d_{{{p}}} = {d[p]}"] if p in d else [])
            out.write(", \\quad ".join(parts) + "\n")
        if exact:
            _exact_text(exact, out, latex=True)
        return
    out.write(f"# model {model.name} (a = {model.a}, b = {model.b}), criterion {r.criterion}\n")
    out.write(f"# eps(u) = 1 + sum_p e_p u^p,  duration = T_0 (1 + sum_p d_p u^p) in the time unit L/g,  "
              f"u = {model.u_formula}\n")
    if model.g_independent:
        out.write("# u does not contain g: eps does not depend on the relative normal impact speed\n")
    out.write(f"T_0 = {T_0}\n")
    _coefficient_rows(e, d, out)
    if exact:
        _exact_text(exact, out)


def _paper_coefficients(r, fmt, exact, u_critical, out):
    """The paper's law, criterion xi: C_k, T_k and Theta_c0."""
    model, K, D = r.model, r.terms, r.digits
    C, T, theta = r.paper_strings()
    if fmt == "json":
        e_terms, d_terms, T_0 = r.strings()
        doc = {"order": K, "digits": D, "u": model.u_formula, "Theta_c0": theta,
               "C": {str(k + 1): c for k, c in enumerate(C)}, "T": {str(k + 1): t for k, t in enumerate(T)},
               "model": model.as_dict(), "criterion": "xi", "eps_terms": e_terms, "duration_terms": d_terms,
               "T_0": T_0, "u_critical": u_critical, "closed_form": None}
        if exact:
            doc["exact"] = exact.paper
            _exact_json(doc, exact)
        out.write(json.dumps(doc) + "\n")
        return
    if fmt == "latex":
        # one formula a line, each valid LaTeX math (no \\ line breaks, no \tfrac: mathtext parses them too)
        out.write("u = \\frac{3}{2} A \\rho^{2/5} g^{1/5}, \\quad \\Theta_c^0 = " + theta + "\n")
        for k in range(K):
            out.write(f"C_{{{k + 1}}} = {C[k]}, \\quad T_{{{k + 1}}} = {T[k]}\n")
        if exact:
            for k, c in enumerate(exact.paper_C, 1):
                out.write(f"C_{{{k}}} = {expr_latex(c)}\n")
            for k, c in enumerate(exact.paper_T, 1):
                out.write(f"T_{{{k}}} = {expr_latex(c)}\n")
        return
    out.write("# eps(u) = 1 + sum_k (-1)^k C_k u^k,  t_c = Theta_c0 rho^(-2/5) g^(-1/5) (1 + sum_k T_k u^k)\n")
    out.write(f"# u = {model.u_formula}\n")
    out.write(f"Theta_c0 = {theta}\n")
    width = max(len(c) for c in C)
    for k in range(K):
        out.write(f"C_{k + 1:<3d}= {C[k]:<{width}}   T_{k + 1:<3d}= {T[k]}\n")
    if exact:
        forms = exact.paper
        out.write("\n# exact forms (h = Theta_c0/2; x_j^(n)(h) are the paper's x_j and derivatives at h)\n")
        for key in ("Theta_c0", "x_0(h)", "x_0''(h)", "C_1_closed_form"):
            out.write(f"{key} = {forms[key]}\n")
        if forms["C_2_relation"]:
            out.write(f"{forms['C_2_relation']}   (derived: C_2 / C_1**2 simplified exactly)\n")
        if forms["T_2_relation"]:
            out.write(forms["T_2_relation"] + "\n")
        for k in range(K):
            out.write(f"C_{k + 1} = {forms['C'][str(k + 1)]}\n")
        for k in range(K):
            out.write(f"T_{k + 1} = {forms['T'][str(k + 1)]}\n")
        _exact_text(exact, out)


def _paper_force_coefficients(r, fmt, exact, out):
    """The paper's law, criterion force: every power p <= K, with exact forms in C_k, T_k."""
    model = r.model
    e, d, T_0 = r.strings()
    if fmt == "json":
        doc = {"order": r.terms, "digits": r.digits, "u": model.u_formula, "model": model.as_dict(),
               "criterion": "force", "eps_terms": e, "duration_terms": d, "T_0": T_0, "u_critical": None,
               "closed_form": None}
        if exact:
            eps_C, dur_C = exact.in_C_T
            doc["exact"] = {"eps_terms": {k: str(v) for k, v in eps_C.items()},
                            "duration_terms": {k: str(v) for k, v in dur_C.items()},
                            "symbols": "C_k, T_k: the coefficients of the criterion xi; Theta_c0 = T_0"}
            _exact_json(doc, exact)
        out.write(json.dumps(doc) + "\n")
        return
    if fmt == "latex":
        import sympy  # heavy: only the LaTeX of --exact needs it

        out.write("u = \\frac{3}{2} A \\rho^{2/5} g^{1/5}, \\quad T_0 = \\Theta_c^0 = " + T_0 + "\n")
        for p in e:
            out.write(f"e_{{{p}}} = {e[p]}" + (f", \\quad d_{{{p}}} = {d[p]}" if p in d else "") + "\n")
        if exact:
            for p, v in exact.in_C_T[0].items():
                out.write(f"e_{{{p}}} = {sympy.latex(v)}\n")
            for p, v in exact.in_C_T[1].items():
                out.write(f"d_{{{p}}} = {sympy.latex(v)}\n")
        return
    out.write("# criterion force: the spheres separate when the contact force first vanishes (delayed recovery)\n")
    out.write(f"# eps(u) = 1 + sum_p e_p u^p,  t = T_0 rho^(-2/5) g^(-1/5) (1 + sum_p d_p u^p),  u = {model.u_formula}\n")
    out.write("# powers: integers, and every half-integer from 5/2 on (eps) and from 7/2 on (duration)\n")
    out.write(f"T_0 = {T_0}\n")
    _coefficient_rows(e, d, out)
    if exact:
        out.write("\n# exact forms in C_k, T_k (criterion xi) and Theta_c0\n")
        for p, v in exact.in_C_T[0].items():
            out.write(f"e_{p} = {v}\n")
        for p, v in exact.in_C_T[1].items():
            out.write(f"d_{p} = {v}\n")
        _exact_text(exact, out)


def render_series(s, fmt):
    """The output of ``derivation series`` for the :class:`derivation.stages.separation.ThetaSeries` ``s`` (text,
    ``"json"`` or ``"latex"``).

    The paper's law (:func:`paper_view`) is shown in the paper's variables: ``u = alpha v^(1/5)`` and
    ``x = v^(4/5) X`` (terms ``c alpha^i v^p Theta^q``), its departure ``phi`` and ``F`` to ``q^(2 K / 5)``;
    every other model in the family's (``u``, ``Theta``, ``X``).
    """
    out = io.StringIO()
    (_paper_series if paper_view(s.model) else _family_series)(s, fmt, out)
    return out.getvalue()


def _departure_lines(departure, out, latex):
    for name in ("phi", "F"):
        if latex:
            body = " + ".join(frac_latex(c) + (f" q^{{{k}}}" if k != "0" else "") for k, c in departure[name].items())
            symbol = "\\phi" if name == "phi" else "F"
            out.write(f"\n{symbol}(q) = {body}\n")
        else:
            out.write(f"{name}(q) = " + " + ".join(c + (f" q^{k}" if k != "0" else "")
                                                  for k, c in departure[name].items()) + "\n")


def _paper_series(s, fmt, out):
    """The paper's notation: terms ``c alpha^i v^p Theta^q`` (CONVENTIONS.md, JSON of ``series``)."""
    order = s.order
    eta = [Term(p, j, Fraction(j, 5), c) for p, j, c in s.eta]
    x = [Term(p, j, Fraction(4, 5) + Fraction(j, 5), c) for p, j, c in s.x]
    departure = None
    if s.departure:  # the trajectory is the same; the force criterion adds where it ends
        n = int(2 * order // 5) + 1
        departure = {"q": "u^(5/2) eps^(1/2)", "phi": {str(k): str(c) for k, c in enumerate(s.departure["phi"][:n])},
                     "F": {str(k): str(c) for k, c in enumerate(s.departure["F"][:n])}}
    if fmt == "json":
        doc = {"order": str(order), "model": s.model.as_dict(), "criterion": s.criterion,
               "x": [t.as_dict() for t in x], "eta": [t.as_dict() for t in eta]}
        if departure:
            doc["departure"] = departure
        out.write(json.dumps(doc) + "\n")
    elif fmt == "latex":
        out.write(terms_latex("\\eta", eta) + "\n\n" + terms_latex("x", x) + "\n")
        if departure:
            _departure_lines(departure, out, latex=True)
    else:
        out.write(f"# every term with power of Theta at most {order}; u = alpha v^(1/5)\n")
        out.write(terms_text("eta", eta) + "\n\n" + terms_text("x", x) + "\n")
        if departure:
            out.write("\n# criterion force: the same trajectory, ending where the contact force vanishes, at\n"
                      "# reversed scaled time theta* = w phi(q) with speed eps F(q); w = u eps^(1/5), q = w^(5/2)\n")
            _departure_lines(departure, out, latex=False)


def _family_series(s, fmt, out):
    """The family's notation: the exact double series of eta in u and Theta, ``X = Theta (1 + eta)``."""
    model, order, eta, x = s.model, s.order, s.eta, s.x
    departure = None
    if s.departure:
        d = s.departure
        departure = {"q": f"(u eps^({d['gamma']}))^({d['r']})", "theta_star": f"(u eps^({d['gamma']}))^({d['kappa']}) phi(q)",
                     "phi": {str(k): str(v) for k, v in enumerate(d["phi"])}, "F": {str(k): str(v) for k, v in enumerate(d["F"])}}

    def entry(p, j, v):
        return {"u": j, "theta": str(p), "coefficient": str(v)}

    if fmt == "json":
        doc = {"order": str(order), "model": model.as_dict(), "criterion": s.criterion,
               "x": [entry(*t) for t in x], "eta": [entry(*t) for t in eta]}
        if departure:
            doc["departure"] = departure
        out.write(json.dumps(doc) + "\n")
        return

    def term_text(p, j, v):
        return f"{v}" + (f" u^{j}" if j > 1 else " u" if j == 1 else "") + f" Theta^({p})"

    def term_latex(p, j, v):
        return (frac_latex(str(v)) + (f" u^{{{j}}}" if j > 1 else " u" if j == 1 else "")
                + f" \\Theta^{{{frac_latex(str(p))}}}")

    if fmt == "latex":
        out.write("\\eta = " + " + ".join(term_latex(*t) for t in eta) + "\n\n")
        out.write("X = " + " + ".join(term_latex(*t) for t in x) + "\n")
        return
    out.write(f"# model {model.name}: X'' + X^({model.a}) + u X^({model.b}) X' = 0, X = Theta (1 + eta); "
              f"every term with power of Theta at most {order}\n")

    def joined(terms):
        text = " + ".join(term_text(*t) for t in terms)
        return text.replace("+ -", "- ")

    out.write("eta = " + joined(eta) + "\n\n")
    out.write("X = " + joined(x) + "\n")
    if departure:
        out.write(f"\n# criterion force: the force vanishes at reversed scaled time {departure['theta_star']}, "
                  f"with speed eps F(q), q = {departure['q']}\n")
        _departure_lines(departure, out, latex=False)
    elif s.same_as_xi:
        out.write("\n# criterion force: a <= b, the force does not vanish before xi = 0: the same as xi\n")


#: The quantities of the Chung-Ooi table: the key of a row of :func:`derivation.applications.chung_ooi.run` and the
#: column's head.
CHUNG_OOI_COLUMNS = (("rebound_speed", "rebound speed"), ("max_overlap", "max. overlap"), ("max_force", "max. force"),
                     ("contact_time", "contact time"))


def render_chung_ooi(doc):
    """The Markdown tables of a Chung-Ooi run (:func:`derivation.applications.chung_ooi.run_all`, as
    ``examples/chung_ooi.py`` stores it: ``{"versions": ..., "rows": [...]}``): per test, each code's value
    relative to the exact one, ``(code - exact) / exact``, of the rebound speed, the maximum overlap, the maximum
    force and (elastic tests) the contact time, both ways of setting e.

    Examples
    --------
    >>> row = {"test": 3, "case": "3 alumina e=0.5", "code": "lammps", "variant": "own", "steps_per_collision": 3015,
    ...        "rebound_speed": 2.146, "exact_rebound_speed": 1.95, "max_overlap": 1.0, "exact_max_overlap": 1.0,
    ...        "max_force": 1.0, "exact_max_force": 1.0, "contact_time": 1.0, "exact_contact_time": float("nan")}
    >>> print(render_chung_ooi({"versions": {"lammps": "22 Jul 2025"}, "rows": [row]}).splitlines()[-1])
    | 3 alumina e=0.5 | lammps | own e | 3015 | +1.01e-01 | +0.00e+00 | +0.00e+00 | — |
    """
    out = []
    for test in sorted({r["test"] for r in doc["rows"]}):
        out += ["", f"**Test {test}**", "",
                "| case | code | e set by | steps | " + " | ".join(h for _, h in CHUNG_OOI_COLUMNS) + " |",
                "|---|---|---|---:|" + "---:|" * len(CHUNG_OOI_COLUMNS)]
        notes = []
        for r in doc["rows"]:
            if r["test"] != test:
                continue
            cells = []
            for key, _ in CHUNG_OOI_COLUMNS:
                exact = r.get("exact_" + key)
                cells.append("—" if exact is None or math.isnan(exact) else f"{(r[key] - exact) / exact:+.2e}")
            how = "own e" if r["variant"] == "own" else ("e = 1" if r.get("e") == 1 else "derivation")
            steps = r["steps_per_collision"]
            if r.get("note"):
                notes.append(r["note"])
                steps = f"[{len(notes)}]"
            out.append(f"| {r['case']} | {r['code']} | {how} | {steps} | " + " | ".join(cells) + " |")
        out += [""] + [f"[{n}] not run: {note}" + ("  " if n < len(notes) else "") for n, note in enumerate(notes, 1)]
    return "\n".join(x for x in out[1:]).rstrip("\n") + "\n"
