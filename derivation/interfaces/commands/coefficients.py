"""``derivation coefficients``: the series of eps and of the duration to D checked digits, and their exact forms.

Every model and criterion has ``eps_terms``, ``duration_terms`` and ``T_0`` (CONVENTIONS.md, "Series of any
model and criterion"); the paper's law adds, as CONVENTIONS.md fixes, its own notation: ``C_k``, ``T_k`` and
``Theta_c0`` for the criterion xi, and the exact expressions of ``--exact``.
"""

from __future__ import annotations

import json

from ...arbiter.critical import critical_damping_minutes, u_critical
from ...checks import InputError, integer
from ...stages.coefficients import (
    MAX_DIGITS,
    MAX_EXACT_TERMS,
    MAX_MINUTES,
    MAX_TERMS,
    coefficients,
    exact_expansion,
    expansion,
)
from ...stages.exact import SYMBOLS, check_exact, exact_terms, paper_exact_forms
from ..formatting import expr_latex, fraction_key
from ..options import (
    call,
    closed_form_text,
    criterion_option,
    format_option,
    model_of,
    model_option,
)
from ..tables import paper_view
from . import SUMMARIES

__all__ = ["NAME", "add_parser", "run"]

#: The subcommand this module implements.
NAME = "coefficients"
_RENAME = {"max_power": "--order", "order": "--order", "digits": "--digits", "terms": "--order"}


def add_parser(sub):
    """Add ``derivation coefficients`` to the subparsers ``sub`` (its options, help and limits); return its parser."""
    p = sub.add_parser(NAME, help=SUMMARIES[NAME])
    p.add_argument("--order", required=True,
                   help=f"K, the number of coefficients, 1 to {MAX_TERMS} (K = 20 at 50 digits: 2 s; K = 60 at 20 digits: "
                        "about a minute)")
    p.add_argument("--digits", default="20",
                   help=f"significant digits, 1 to {MAX_DIGITS} (default 20); requests estimated over 10 minutes are "
                        "refused")
    p.add_argument("--exact", action="store_true",
                   help=f"add every coefficient as an exact expression, each checked against its value to D digits "
                        f"(K at most {MAX_EXACT_TERMS})")
    criterion_option(p)
    model_option(p)
    format_option(p)
    return p


def run(args, out):
    """Run ``derivation coefficients`` with the parsed ``args``, writing its output to the stream ``out``."""
    K = integer(args.order, "--order", 1, MAX_TERMS)
    D = integer(args.digits, "--digits", 1, MAX_DIGITS)
    model = model_of(args)
    if args.format == "json" and args.criterion == "xi":  # the JSON's u_critical: its estimate before any work
        minutes = critical_damping_minutes(model, D)
        if minutes > MAX_MINUTES:
            raise InputError(f"u_critical of {model.name} to {D} digits would take about {minutes:.0f} minutes "
                             f"(over {MAX_MINUTES}); ask for fewer --digits", name="--digits")
    (_paper if paper_view(model) else _family)(K, D, args, model, out)


def _rows(e, d, out):
    width = max([len(v) for v in e.values()] + [1])
    for p in sorted(set(e) | set(d), key=fraction_key):
        left = f"e_{p:<5}= {e[p]:<{width}}" if p in e else " " * (width + 8)
        right = f"   d_{p:<5}= {d[p]}" if p in d else ""
        out.write(left + right + "\n")


def _exact_forms(K, D, model, criterion):
    """``eps_exact``, ``duration_exact`` and ``T_0_exact`` (sympy), each checked against its value to D digits."""
    if K > MAX_EXACT_TERMS:
        raise InputError(f"--exact supports --order up to {MAX_EXACT_TERMS} (the expressions grow too large beyond)", name="--exact")
    e, d, T_0 = exact_terms(model, criterion, K)
    check_exact(model, criterion, K, D)  # ArithmeticError (an internal error) if any expression is off
    return e, d, T_0


def _exact_json(doc, exact):
    e, d, T_0 = exact
    doc.update({"eps_exact": {p: str(v) for p, v in e.items()}, "duration_exact": {p: str(v) for p, v in d.items()},
                "T_0_exact": str(T_0), "exact_symbols": SYMBOLS})


def _exact_text(exact, out, latex=False):
    import sympy  # heavy: only --exact needs it

    e, d, T_0 = exact
    show = sympy.latex if latex else str
    if not latex:
        out.write(f"\n# exact forms, each checked against the value above ({SYMBOLS})\n")
    out.write(f"T_0 = {show(T_0)}\n")
    for p, v in e.items():
        out.write(f"e_{{{p}}} = {show(v)}\n" if latex else f"e_{p} = {v}\n")
    for p, v in d.items():
        out.write(f"d_{{{p}}} = {show(v)}\n" if latex else f"d_{p} = {v}\n")


def _family(K, D, args, model, out):
    """Every power p <= K of eps and of the duration of a contact model."""
    r = call(expansion, K, D, args.criterion, model, rename=_RENAME)  # its estimate refuses before any work
    exact = _exact_forms(K, D, model, args.criterion) if args.exact else None
    e, d, T_0 = r.strings()
    if args.format == "json":
        doc = {"order": K, "digits": D, "u": model.u_formula, "model": model.as_dict(),
               "criterion": args.criterion, "eps_terms": e, "duration_terms": d, "T_0": T_0,
               "u_critical": u_critical(model, args.criterion, D),
               "closed_form": closed_form_text(model, args.criterion)}
        if exact:
            _exact_json(doc, exact)
        json.dump(doc, out)
        out.write("\n")
        return
    if args.format == "latex":
        out.write(f"u = {model.u_formula}, \\quad T_0 = {T_0}\n")
        for p in sorted(set(e) | set(d), key=fraction_key):
            parts = ([f"e_{{{p}}} = {e[p]}"] if p in e else []) + ([f"d_{{{p}}} = {d[p]}"] if p in d else [])
            out.write(", \\quad ".join(parts) + "\n")
        if exact:
            _exact_text(exact, out, latex=True)
        return
    out.write(f"# model {model.name} (a = {model.a}, b = {model.b}), criterion {args.criterion}\n")
    out.write(f"# eps(u) = 1 + sum_p e_p u^p,  duration = T_0 (1 + sum_p d_p u^p) in the time unit L/g,  "
              f"u = {model.u_formula}\n")
    if model.g_independent:
        out.write("# u does not contain g: eps does not depend on the relative normal impact speed\n")
    out.write(f"T_0 = {T_0}\n")
    _rows(e, d, out)
    if exact:
        _exact_text(exact, out)


def _paper(K, D, args, model, out):
    """The paper's law: C_k, T_k and Theta_c0 (criterion xi), or the force criterion in C_k, T_k."""
    if args.exact and K > MAX_EXACT_TERMS:
        raise InputError(f"--exact supports --order up to {MAX_EXACT_TERMS} (the expressions grow too large beyond)", name="--exact")
    if args.criterion == "force":
        _paper_force(K, D, args, model, out)
        return
    r = call(coefficients, K, D, rename=_RENAME)
    C, T, theta = r.paper_strings()
    exact = _paper_exact(K, D, r) if args.exact else None
    forms = _exact_forms(K, D, model, "xi") if args.exact else None
    if args.format == "json":
        e_terms, d_terms, T_0 = expansion(K, D, "xi", model).strings()
        doc = {
            "order": K,
            "digits": D,
            "u": model.u_formula,
            "Theta_c0": theta,
            "C": {str(k + 1): c for k, c in enumerate(C)},
            "T": {str(k + 1): t for k, t in enumerate(T)},
            "model": model.as_dict(),
            "criterion": "xi",
            "eps_terms": e_terms,
            "duration_terms": d_terms,
            "T_0": T_0,
            "u_critical": u_critical(model, "xi", D),
            "closed_form": None,
        }
        if exact:
            doc["exact"] = exact[0]
            _exact_json(doc, forms)
        json.dump(doc, out)
        out.write("\n")
        return
    if args.format == "latex":
        # one formula a line, each valid LaTeX math (no \\ line breaks, no \tfrac: mathtext parses them too)
        out.write("u = \\frac{3}{2} A \\rho^{2/5} g^{1/5}, \\quad \\Theta_c^0 = " + theta + "\n")
        for k in range(K):
            out.write(f"C_{{{k + 1}}} = {C[k]}, \\quad T_{{{k + 1}}} = {T[k]}\n")
        if exact:
            latex = exact[1]
            for k in range(K):
                out.write(f"C_{{{k + 1}}} = {latex[0][k + 1]}\n")
            for k in range(K):
                out.write(f"T_{{{k + 1}}} = {latex[1][k + 1]}\n")
        return
    out.write("# eps(u) = 1 + sum_k (-1)^k C_k u^k,  t_c = Theta_c0 rho^(-2/5) g^(-1/5) (1 + sum_k T_k u^k)\n")
    out.write(f"# u = {model.u_formula}\n")
    out.write(f"Theta_c0 = {theta}\n")
    width = max(len(c) for c in C)
    for k in range(K):
        out.write(f"C_{k + 1:<3d}= {C[k]:<{width}}   T_{k + 1:<3d}= {T[k]}\n")
    if exact:
        exact = exact[0]
        out.write("\n# exact forms (h = Theta_c0/2; x_j^(n)(h) are the paper's x_j and derivatives at h)\n")
        for key in ("Theta_c0", "x_0(h)", "x_0''(h)", "C_1_closed_form"):
            out.write(f"{key} = {exact[key]}\n")
        if exact["C_2_relation"]:
            out.write(f"{exact['C_2_relation']}   (derived: C_2 / C_1**2 simplified exactly)\n")
        if exact["T_2_relation"]:
            out.write(exact["T_2_relation"] + "\n")
        for k in range(K):
            out.write(f"C_{k + 1} = {exact['C'][str(k + 1)]}\n")
        for k in range(K):
            out.write(f"T_{k + 1} = {exact['T'][str(k + 1)]}\n")
        _exact_text(forms, out)


def _paper_exact(K, D, r):
    """The exact forms of ``--exact`` (JSON) and the LaTeX of the C_k and T_k."""
    exact, (Ce, Te) = paper_exact_forms(K, D, r)
    latex = {k: expr_latex(e) for k, e in enumerate(Ce, 1)}, {k: expr_latex(e) for k, e in enumerate(Te, 1)}
    return exact, latex


def _paper_force(K, D, args, model, out):
    """Every power p <= K of eps and of the duration, criterion force, with exact forms in C_k, T_k."""
    r = call(expansion, K, D, "force", model, rename=_RENAME)
    e, d, T_0 = r.strings()
    exact = exact_expansion(K, "force") if args.exact else None
    forms = _exact_forms(K, D, model, "force") if args.exact else None
    if args.format == "json":
        doc = {"order": K, "digits": D, "u": model.u_formula, "model": model.as_dict(),
               "criterion": "force", "eps_terms": e, "duration_terms": d, "T_0": T_0, "u_critical": None,
               "closed_form": None}
        if exact:
            doc["exact"] = {"eps_terms": {k: str(v) for k, v in exact[0].items()},
                            "duration_terms": {k: str(v) for k, v in exact[1].items()},
                            "symbols": "C_k, T_k: the coefficients of the criterion xi; Theta_c0 = T_0"}
            _exact_json(doc, forms)
        json.dump(doc, out)
        out.write("\n")
        return
    if args.format == "latex":
        import sympy  # heavy: only the LaTeX of --exact needs it

        out.write("u = \\frac{3}{2} A \\rho^{2/5} g^{1/5}, \\quad T_0 = \\Theta_c^0 = " + T_0 + "\n")
        for p in e:
            out.write(f"e_{{{p}}} = {e[p]}" + (f", \\quad d_{{{p}}} = {d[p]}" if p in d else "") + "\n")
        if exact:
            for p, v in exact[0].items():
                out.write(f"e_{{{p}}} = {sympy.latex(v)}\n")
            for p, v in exact[1].items():
                out.write(f"d_{{{p}}} = {sympy.latex(v)}\n")
        return
    out.write("# criterion force: the spheres separate when the contact force first vanishes (delayed recovery)\n")
    out.write(f"# eps(u) = 1 + sum_p e_p u^p,  t = T_0 rho^(-2/5) g^(-1/5) (1 + sum_p d_p u^p),  u = {model.u_formula}\n")
    out.write("# powers: integers, and every half-integer from 5/2 on (eps) and from 7/2 on (duration)\n")
    out.write(f"T_0 = {T_0}\n")
    _rows(e, d, out)
    if exact:
        out.write("\n# exact forms in C_k, T_k (criterion xi) and Theta_c0\n")
        for p, v in exact[0].items():
            out.write(f"e_{p} = {v}\n")
        for p, v in exact[1].items():
            out.write(f"d_{p} = {v}\n")
        _exact_text(forms, out)

