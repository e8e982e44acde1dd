"""Command line: ``derivation series|coefficients|verify|codegen|calibrate ...`` (see CONVENTIONS.md in the repository).

Exit status 0 on success, 2 on bad usage or input (one line on standard error),
1 on an internal failure.
"""

from __future__ import annotations

import argparse
import json
import sys

from ..model import CRITERIA

__all__ = ["main"]


class UsageError(Exception):
    """Bad usage or bad input: reported in one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2
        raise UsageError(message)


def _criterion_option(p, default="xi"):
    p.add_argument("--criterion", choices=CRITERIA, default=default,
                   help="how the collision ends: xi (default, the paper: the compression returns to 0) or force "
                        "(delayed recovery: the contact force first vanishes, as in codes that clip it at zero)")


def _model_option(p):
    p.add_argument("--model", default="viscoelastic",
                   help="contact model xi'' + k xi^a + c xi^b xi' = 0: viscoelastic (default, the paper), tsuji, "
                        "hertz-dashpot, linear, hunt-crossley, or a=P,b=Q for any other member (P, Q rationals)")


def _model(args):
    from ..model import model_from

    return _checked(model_from, args.model, "--model")


def _fmt_option(p, choices=("text", "json", "latex")):
    p.add_argument("--format", choices=choices, default="text", help="output format (default: text)")


def _parser():
    from .. import __version__

    parser = _Parser(prog="derivation", description="Coefficient of restitution of viscoelastic spheres, derived to any order.")
    parser.add_argument("--version", action="version", version=f"derivation {__version__}")
    sub = parser.add_subparsers(dest="command", parser_class=_Parser)
    sub.required = True

    p = sub.add_parser("series", help="sqrt(Theta) series of eta and x with exact coefficients")
    p.add_argument("--order", required=True,
                   help="highest power of Theta: a multiple of 1/2 from 1/2 to 150, e.g. 5.5 (150 takes about a minute); "
                        "other models: any positive rational up to 40")
    _criterion_option(p)
    _model_option(p)
    _fmt_option(p)

    p = sub.add_parser("coefficients", help="C_1..C_K and T_1..T_K to D significant digits")
    p.add_argument("--order", required=True,
                   help="K, the number of coefficients, 1 to 60 (K = 20 at 50 digits: 2 s; K = 60 at 20 digits: about "
                        "a minute)")
    p.add_argument("--digits", default="20",
                   help="significant digits, 1 to 1000 (default 20); requests estimated over 10 minutes are refused")
    p.add_argument("--exact", action="store_true", help="add closed forms and exact expressions (K at most 5)")
    _criterion_option(p)
    _model_option(p)
    _fmt_option(p)

    p = sub.add_parser("verify", help="compare the series with direct integration in physical units")
    p.add_argument("--A", dest="A", default=None, help="dissipative constant A (s) (model viscoelastic)")
    p.add_argument("--rho", default=None, help="rho (m^(-1/2) s^(-2)) (model viscoelastic)")
    p.add_argument("--c", dest="c", default=None, help="damping constant c of another model (units of k, b)")
    p.add_argument("--k", dest="k", default=None, help="stiffness k per unit effective mass of another model")
    p.add_argument("--g", default=None,
                   help="comma-separated impact velocities (m/s); default: a range with u <= 0.6.  Direct integration "
                        "needs u <= 20; the series is shown only inside its radius u < 1.39")
    p.add_argument("--order", default="30", help="number of series terms compared, 1 to 60 (default 30)")
    p.add_argument("--paper-fit", action="store_true", help="also redo the paper's fit at alpha = 0.05")
    _criterion_option(p)
    p.add_argument("--digits", default=None,
                   help="also compare at this many digits (16 to 40) with mpmath integration, at most 10 velocities "
                        "(a few s per velocity)")
    _model_option(p)
    _fmt_option(p, ("text", "json"))

    p = sub.add_parser("codegen", help="write a generated numeric module (numpy only, or a C header)")
    p.add_argument("-o", "--output", default=None, help="file to write (default: standard output)")
    p.add_argument("--target", choices=("python", "c"), default="python", help="python module or C header")
    p.add_argument("--u-max", default=None, help="upper end of the range of u, in (0, 2] (default 2.0: eps >= 0.095)")
    p.add_argument("--order", default=None,
                   help="number of series coefficients used, 2 to 60 (default from --u-max: 30, 40 or 50)")
    p.add_argument("--u-max-force", default=None,
                   help="upper end of the range of u for the criterion force, in (0, 4] (default 4.0: eps >= 0.093)")
    p.add_argument("--order-force", default=None,
                   help="number of series terms (powers of u) for the criterion force, 2 to 60 (default 30 or 40)")
    p.add_argument("--tol", default=None, help="design tolerance, 1e-13 to 1e-3 (default 3e-13)")
    p.add_argument("--recompute", action="store_true",
                   help="compute even the default module afresh (otherwise it is the shipped one; other options "
                        "always recompute: 5 to 25 s)")
    _model_option(p)

    p = sub.add_parser("figures", help="write the figures (PNG) of the notebooks; needs matplotlib (about 30 s)")
    p.add_argument("-o", "--output", default="figures", help="directory, created if missing (default: ./figures)")

    p = sub.add_parser("calibrate", help="the dissipative constant A for which epsilon(G) = E")
    p.add_argument("--data", default=None,
                   help="fit to a table of measurements instead: CSV with a header naming g, eps and optionally sigma "
                        "(# comments) or JSON, a list of objects with those keys; --model all ranks every model")
    p.add_argument("--plot", default=None, help="with --data: write a PNG of the data, the fits and the residuals")
    p.add_argument("--eps", default=None,
                   help="measured coefficient of restitution E, in (0, 1]; down to 0.0954 (u <= 2 in the shipped module). "
                        "With --for and several materials: one value per pair of types, in the order 1-1, 1-2, ..., 2-2, ...")
    p.add_argument("--g", default=None, help="impact velocity G at which E was measured (m/s)")
    p.add_argument("--rho", default=None, help="rho (m^(-1/2) s^(-2)); or give the material data below")
    p.add_argument("--young", default=None, help="Young's modulus Y (Pa)")
    p.add_argument("--poisson", default=None, help="Poisson ratio nu")
    p.add_argument("--radius", default=None,
                   help="sphere radius (m); with --for, --young --poisson --radius --density take comma-separated lists, "
                        "one particle type per entry (one value applies to all types)")
    p.add_argument("--density", default=None, help="material density (kg/m^3)")
    p.add_argument("--wall", action="store_true",
                   help="the measurement is of a sphere hitting a wall (needs the material data); with --for the "
                        "snippet adds the wall")
    p.add_argument("--friction", default=None,
                   help="with --for: friction coefficient of the tangential model (default: none, frictionless, "
                        "stated in the snippet)")
    p.add_argument("--at", default=None, help="comma-separated velocities for predictions of eps and t_c")
    p.add_argument("--k", dest="k", default=None,
                   help="other models: stiffness k per unit effective mass (for tsuji and linear eps does not depend "
                        "on g, and --g may be left out)")
    _criterion_option(p, default=None)  # None: xi, or both criteria for --data with --model all
    _model_option(p)
    p.add_argument("--for", dest="code", choices=("lammps", "mercurydpm", "yade"), default=None,
                   help="print parameters for a DEM code (needs the material data)")
    _fmt_option(p, ("text", "json"))
    return parser


def _checked(fn, *args, rename=None):
    """Call a check or library function; a ValueError becomes a UsageError, library names turned into flags."""
    try:
        return fn(*args)
    except ValueError as exc:
        msg = str(exc)
        for name, flag in (rename or {}).items():
            if msg.startswith(name + " ") or msg.startswith(name + ":"):
                msg = flag + msg[len(name):]
                break
        raise UsageError(msg) from None


def _output_file(path, flag):
    """Check before any work that ``path`` can be written (a file in an existing, writable folder)."""
    import os

    if path is None:
        return None
    if not path.strip():
        raise UsageError(f"{flag} must name a file, got an empty value")
    if os.path.isdir(path):
        raise UsageError(f"{flag}: {path} is a directory")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise UsageError(f"{flag}: the folder {folder} does not exist")
    if not os.access(folder, os.W_OK) or (os.path.exists(path) and not os.access(path, os.W_OK)):
        raise UsageError(f"{flag}: cannot write {path}")
    return path


def _output_dir(path, flag):
    """Create (if needed) and check a writable output folder before any work."""
    import os

    if not path.strip():
        raise UsageError(f"{flag} must name a folder, got an empty value")
    if os.path.exists(path) and not os.path.isdir(path):
        raise UsageError(f"{flag}: {path} exists and is not a folder")
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as exc:
        raise UsageError(f"{flag}: cannot create {path}: {exc.strerror}") from None
    if not os.access(path, os.W_OK):
        raise UsageError(f"{flag}: cannot write into {path}")
    return path


def _write_file(path, text, flag):
    try:
        with open(path, "w", encoding="utf-8") as fh:
            fh.write(text)
    except OSError as exc:
        raise UsageError(f"{flag}: cannot write {path}: {exc.strerror}") from None


def _cmd_series(args, out):
    from ..model import VISCOELASTIC
    from ..stages.series import eta_terms, parse_power, x_terms
    from .formatting import terms_latex, terms_text

    model = _model(args)
    if model != VISCOELASTIC:
        _series_model(args, model, out)
        return

    order = _checked(parse_power, args.order, "--order")
    eta, x = eta_terms(order), x_terms(order)
    departure = None
    if args.criterion == "force":  # the trajectory is the same; the force criterion adds where it ends
        from ..stages.separation import departure_series

        phi, F = departure_series(int(2 * order // 5))
        departure = {"q": "u^(5/2) eps^(1/2)", "phi": {str(k): str(c) for k, c in enumerate(phi)},
                     "F": {str(k): str(c) for k, c in enumerate(F)}}
    if args.format == "json":
        doc = {"order": str(order), "criterion": args.criterion, "x": [t.as_dict() for t in x],
               "eta": [t.as_dict() for t in eta]}
        if departure:
            doc["departure"] = departure
        json.dump(doc, out)
        out.write("\n")
    elif args.format == "latex":
        out.write(terms_latex("\\eta", eta) + "\n\n" + terms_latex("x", x) + "\n")
        if departure:
            for name in ("phi", "F"):
                body = " + ".join(_frac_latex(c) + (f" q^{{{k}}}" if k != "0" else "")
                                  for k, c in departure[name].items())
                symbol = "\\phi" if name == "phi" else "F"
                out.write(f"\n{symbol}(q) = {body}\n")
    else:
        out.write(f"# every term with power of Theta at most {order}; u = alpha v^(1/5)\n")
        out.write(terms_text("eta", eta) + "\n\n" + terms_text("x", x) + "\n")
        if departure:
            out.write("\n# criterion force: the same trajectory, ending where the contact force vanishes, at\n"
                      "# reversed scaled time theta* = w phi(q) with speed eps F(q); w = u eps^(1/5), q = w^(5/2)\n")
            for name in ("phi", "F"):
                out.write(f"{name}(q) = " + " + ".join(c + (f" q^{k}" if k != "0" else "")
                                                      for k, c in departure[name].items()) + "\n")


_MODEL_JSON = {"name": "viscoelastic", "a": "3/2", "b": "1/2"}

#: Largest --order of `series` for the other models (the general kernel is slower than the paper's).
_MODEL_SERIES_MAX = 40


def _series_model(args, model, out):
    """``series --model``: the exact double series of eta in u and Theta (and the departure series of ``force``)."""
    from fractions import Fraction

    from ..checks import rational
    from ..stages.separation import departs, departure_series, force_powers
    from ..stages.series import model_eta_coefficients

    order = _checked(rational, args.order, "--order")
    if not 0 < order <= _MODEL_SERIES_MAX:
        raise UsageError(f"--order must be in (0, {_MODEL_SERIES_MAX}] for the model {model.name}, got {order}")
    wb, wa = model.weights
    c = model_eta_coefficients(model, max_power=order)
    eta = sorted(((j * wb + n * wa, j, v) for (j, n), v in c.items() if v != 0))
    x = [(Fraction(1), 0, Fraction(1))] * (order >= 1) + [(p + 1, j, v) for p, j, v in eta if p + 1 <= order]
    departure = None
    if args.criterion == "force" and departs(model):
        r, kappa, _ = force_powers(model)
        gamma = model.velocity_exponent
        phi, F = departure_series(int(order / (model.a + 1)) + 1, model)
        departure = {"q": f"(u eps^({gamma}))^({r})", "theta_star": f"(u eps^({gamma}))^({kappa}) phi(q)",
                     "phi": {str(k): str(v) for k, v in enumerate(phi)}, "F": {str(k): str(v) for k, v in enumerate(F)}}

    def entry(p, j, v):
        return {"u": j, "theta": str(p), "coefficient": str(v)}

    if args.format == "json":
        doc = {"order": str(order), "model": model.as_dict(), "criterion": args.criterion,
               "x": [entry(*t) for t in x], "eta": [entry(*t) for t in eta]}
        if departure:
            doc["departure"] = departure
        json.dump(doc, out)
        out.write("\n")
        return

    def term_text(p, j, v):
        return f"{v}" + (f" u^{j}" if j > 1 else " u" if j == 1 else "") + f" Theta^({p})"

    def term_latex(p, j, v):
        return (_frac_latex(str(v)) + (f" u^{{{j}}}" if j > 1 else " u" if j == 1 else "")
                + f" \\Theta^{{{_frac_latex(str(p))}}}")

    if args.format == "latex":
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
        for name in ("phi", "F"):
            out.write(f"{name}(q) = " + " + ".join(v + (f" q^{k}" if k != "0" else "")
                                                  for k, v in departure[name].items()) + "\n")
    elif args.criterion == "force":
        out.write("\n# criterion force: a <= b, the force does not vanish before xi = 0: the same as xi\n")


def _u_formula(model):
    from ..model import VISCOELASTIC

    if model == VISCOELASTIC:
        return "(3/2) A rho^(2/5) g^(1/5)"
    ke, ge = model.stiffness_exponent, model.velocity_exponent
    return f"c k^({ke}) g^({ge})" if ge else f"c k^({ke})"


def _coefficients_model(K, D, args, model, out):
    """``coefficients --model``: every power p <= K of eps and of the duration of a contact model."""
    from ..stages.coefficients import expansion

    if args.exact:
        raise UsageError(f"--exact is for the model viscoelastic (the model {model.name} has numeric coefficients; "
                         "hunt-crossley's eps: derivation.stages.closed_forms.hunt_crossley_eps)")
    r = _checked(expansion, K, D, args.criterion, model, rename={"max_power": "--order", "digits": "--digits"})
    e, d, T_0 = r.strings()
    if args.format == "json":
        json.dump({"order": K, "digits": D, "u": _u_formula(model), "model": model.as_dict(),
                   "criterion": args.criterion, "eps_terms": e, "duration_terms": d, "T_0": T_0}, out)
        out.write("\n")
        return
    if args.format == "latex":
        out.write(f"u = {_u_formula(model)}, \\quad T_0 = {T_0}\n")
        for p in sorted(set(e) | set(d), key=_fraction_key):
            parts = ([f"e_{{{p}}} = {e[p]}"] if p in e else []) + ([f"d_{{{p}}} = {d[p]}"] if p in d else [])
            out.write(", \\quad ".join(parts) + "\n")
        return
    out.write(f"# model {model.name} (a = {model.a}, b = {model.b}), criterion {args.criterion}\n")
    out.write(f"# eps(u) = 1 + sum_p e_p u^p,  duration = T_0 (1 + sum_p d_p u^p) in the time unit L/g,  "
              f"u = {_u_formula(model)}\n")
    if not model.velocity_exponent:
        out.write("# u does not contain g: eps does not depend on the impact velocity\n")
    out.write(f"T_0 = {T_0}\n")
    width = max([len(v) for v in e.values()] + [1])
    for p in sorted(set(e) | set(d), key=_fraction_key):
        left = f"e_{p:<5}= {e[p]:<{width}}" if p in e else " " * (width + 8)
        right = f"   d_{p:<5}= {d[p]}" if p in d else ""
        out.write(left + right + "\n")


def _frac_latex(text):
    from fractions import Fraction

    q = Fraction(text)
    return str(q) if q.denominator == 1 else f"\\frac{{{q.numerator}}}{{{q.denominator}}}"


def _cmd_coefficients(args, out):
    from ..checks import integer
    from ..model import VISCOELASTIC
    from ..stages.coefficients import (
        MAX_DIGITS,
        MAX_EXACT_TERMS,
        MAX_TERMS,
        coefficients,
        decimal,
        exact_coefficients,
        expansion,
    )

    K = _checked(integer, args.order, "--order", 1, MAX_TERMS)
    D = _checked(integer, args.digits, "--digits", 1, MAX_DIGITS)
    model = _model(args)
    if model != VISCOELASTIC:
        _coefficients_model(K, D, args, model, out)
        return
    if args.exact and K > MAX_EXACT_TERMS:
        raise UsageError(f"--exact supports --order up to {MAX_EXACT_TERMS} (the expressions grow too large beyond)")
    if args.criterion == "force":
        _coefficients_force(K, D, args, out)
        return
    r = _checked(coefficients, K, D, rename={"order": "--order", "digits": "--digits"})
    C, T, theta = r.strings()
    exact = None
    if args.exact:
        import sympy

        from ..stages.closed_forms import c1_expr, max_compression_expr, t2, theta_c0_expr
        from .formatting import expr_latex

        Ce, Te, h = exact_coefficients(K)
        t2_closed = t2(D + 10)
        exact = {
            "h": "Theta_c0/2",
            "Theta_c0": str(theta_c0_expr()),
            "x_0(h)": str(max_compression_expr()),
            "x_0''(h)": "-x_0(h)**(3/2)",
            "C_1_closed_form": str(c1_expr()),
            "C_2_relation": f"C_2 = {sympy.simplify(Ce[1] / Ce[0] ** 2)} * C_1**2" if K >= 2 else "",
            # found by derivation.stages.closed_forms.search_closed_form (PSLQ), checked here to D digits
            "T_2_relation": (f"T_2 = 2/11 * C_1 / Theta_c0 (PSLQ; agrees to {D} digits here, not proven)"
                             if K >= 2 and decimal(r.T[1], D) == decimal(t2_closed, D) else ""),
            "C": {str(k + 1): str(e) for k, e in enumerate(Ce)},
            "T": {str(k + 1): str(e) for k, e in enumerate(Te)},
        }
        latex = {k: expr_latex(e) for k, e in enumerate(Ce, 1)}, {k: expr_latex(e) for k, e in enumerate(Te, 1)}
    if args.format == "json":
        e_terms, d_terms, T_0 = expansion(K, D).strings()
        doc = {
            "order": K,
            "digits": D,
            "u": "(3/2) A rho^(2/5) g^(1/5)",
            "Theta_c0": theta,
            "C": {str(k + 1): c for k, c in enumerate(C)},
            "T": {str(k + 1): t for k, t in enumerate(T)},
            "model": dict(_MODEL_JSON),
            "criterion": "xi",
            "eps_terms": e_terms,
            "duration_terms": d_terms,
            "T_0": T_0,
        }
        if exact:
            doc["exact"] = exact
        json.dump(doc, out)
        out.write("\n")
        return
    if args.format == "latex":
        # one formula a line, each valid LaTeX math (no \\ line breaks, no \tfrac: mathtext parses them too)
        out.write("u = \\frac{3}{2} A \\rho^{2/5} g^{1/5}, \\quad \\Theta_c^0 = " + theta + "\n")
        for k in range(K):
            out.write(f"C_{{{k + 1}}} = {C[k]}, \\quad T_{{{k + 1}}} = {T[k]}\n")
        if exact:
            for k in range(K):
                out.write(f"C_{{{k + 1}}} = {latex[0][k + 1]}\n")
            for k in range(K):
                out.write(f"T_{{{k + 1}}} = {latex[1][k + 1]}\n")
        return
    out.write("# eps(u) = 1 + sum_k (-1)^k C_k u^k,  t_c = Theta_c0 rho^(-2/5) g^(-1/5) (1 + sum_k T_k u^k)\n")
    out.write("# u = (3/2) A rho^(2/5) g^(1/5)\n")
    out.write(f"Theta_c0 = {theta}\n")
    width = max(len(c) for c in C)
    for k in range(K):
        out.write(f"C_{k + 1:<3d}= {C[k]:<{width}}   T_{k + 1:<3d}= {T[k]}\n")
    if exact:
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


def _coefficients_force(K, D, args, out):
    """``coefficients --criterion force``: every power p <= K of eps and of the duration."""
    from ..stages.coefficients import exact_expansion, expansion

    r = _checked(expansion, K, D, "force", rename={"max_power": "--order", "digits": "--digits"})
    e, d, T_0 = r.strings()
    exact = exact_expansion(K, "force") if args.exact else None
    if args.format == "json":
        doc = {"order": K, "digits": D, "u": "(3/2) A rho^(2/5) g^(1/5)", "model": dict(_MODEL_JSON),
               "criterion": "force", "eps_terms": e, "duration_terms": d, "T_0": T_0}
        if exact:
            doc["exact"] = {"eps_terms": {k: str(v) for k, v in exact[0].items()},
                            "duration_terms": {k: str(v) for k, v in exact[1].items()},
                            "symbols": "C_k, T_k: the coefficients of the criterion xi; Theta_c0 = T_0"}
        json.dump(doc, out)
        out.write("\n")
        return
    if args.format == "latex":
        import sympy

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
    out.write("# eps(u) = 1 + sum_p e_p u^p,  t = T_0 rho^(-2/5) g^(-1/5) (1 + sum_p d_p u^p),  u = (3/2) A rho^(2/5) g^(1/5)\n")
    out.write("# powers: integers, and every half-integer from 5/2 on (eps) and from 7/2 on (duration)\n")
    out.write(f"T_0 = {T_0}\n")
    width = max(len(v) for v in e.values())
    for p in sorted(set(e) | set(d), key=_fraction_key):
        left = f"e_{p:<5}= {e[p]:<{width}}" if p in e else " " * (width + 8)
        right = f"   d_{p:<5}= {d[p]}" if p in d else ""
        out.write(left + right + "\n")
    if exact:
        out.write("\n# exact forms in C_k, T_k (criterion xi) and Theta_c0\n")
        for p, v in exact[0].items():
            out.write(f"e_{p} = {v}\n")
        for p, v in exact[1].items():
            out.write(f"d_{p} = {v}\n")


def _fraction_key(text):
    from fractions import Fraction

    return Fraction(text)


def _verify_model(args, model, out):
    """``verify --model``: the series of another model against direct integration in physical units."""
    from ..arbiter.integration import collide_model
    from ..checks import integer, number_list, positive
    from ..stages.coefficients import MAX_TERMS, expansion

    if args.A is not None or args.rho is not None:
        raise UsageError(f"--A and --rho belong to the model viscoelastic; give --c and --k for the model {model.name}")
    if args.c is None or args.k is None:
        raise UsageError(f"verify --model {model.name} needs --c and --k")
    if args.digits is not None or args.paper_fit:
        raise UsageError("--digits and --paper-fit are for the model viscoelastic")
    c = _checked(positive, args.c, "--c")
    k = _checked(positive, args.k, "--k")
    K = _checked(integer, args.order, "--order", 1, MAX_TERMS)
    a, b, gamma = float(model.a), float(model.b), float(model.velocity_exponent)
    scale_u = c * k ** (-(b + 1) / (a + 1))
    if args.g is not None:
        gs = [_checked(positive, s, "--g") for s in _checked(number_list, args.g, "--g")]
    elif gamma:
        gs = [(u / scale_u) ** (1 / gamma) for u in (0.02, 0.05, 0.1, 0.2, 0.3, 0.45, 0.6)]
    else:
        gs = [1.0]
    rows = []
    r = _checked(expansion, K, 20, args.criterion, model, rename={"max_power": "--order"})
    for g in gs:
        u = scale_u * g**gamma
        if not (u <= 3.0):
            raise UsageError(f"--g {g!r} gives u = {u:.4g} > 3 for the model {model.name}: beyond what is compared here")
        e_d, t_d, _ = collide_model(a, b, g, k, c, args.criterion)
        unit = k ** (-1 / (a + 1)) * g ** float(model.time_exponent)
        e_s = 1 + sum(float(v) * u ** float(p) for p, v in r.eps_terms.items())
        t_s = float(r.T_0) * unit * (1 + sum(float(v) * u ** float(p) for p, v in r.duration_terms.items()))
        rows.append({"g": g, "u": u, "eps_series": e_s, "eps_direct": e_d, "eps_rel_error": e_s / e_d - 1,
                     "t_series": t_s, "t_direct": t_d, "t_rel_error": t_s / t_d - 1})
    if args.format == "json":
        json.dump({"model": model.as_dict(), "criterion": args.criterion, "c": repr(c), "k": repr(k), "order": K,
                   "rows": [{key: repr(v) for key, v in row.items()} for row in rows]}, out)
        out.write("\n")
        return
    out.write(f"# model {model.name}, criterion {args.criterion}: {K}-term series against direct integration "
              f"(physical units, c = {c!r}, k = {k!r})\n")
    out.write(f"{'g':>12} {'u':>10} {'eps series':>18} {'eps direct':>18} {'rel err':>9} {'t rel err':>9}\n")
    for row in rows:
        out.write(f"{row['g']:12.6g} {row['u']:10.5f} {row['eps_series']:18.14f} {row['eps_direct']:18.14f} "
                  f"{row['eps_rel_error']:9.1e} {row['t_rel_error']:9.1e}\n")


def _cmd_verify(args, out):
    from ..arbiter.integration import U_MAX
    from ..arbiter.verification import compare, default_velocities, paper_fit, render_comparison, render_paper_fit
    from ..checks import integer, number_list, positive
    from ..model import VISCOELASTIC, scaled_velocity
    from ..stages.coefficients import MAX_TERMS

    model = _model(args)
    if model != VISCOELASTIC:
        _verify_model(args, model, out)
        return
    if args.c is not None or args.k is not None:
        raise UsageError("--c and --k belong to the other models; the model viscoelastic takes --A and --rho")
    if args.A is None or args.rho is None:
        raise UsageError("verify needs --A and --rho (or --model NAME with --c and --k)")
    A = _checked(positive, args.A, "--A")
    rho = _checked(positive, args.rho, "--rho")
    K = _checked(integer, args.order, "--order", 1, MAX_TERMS)
    g_text = _checked(number_list, args.g, "--g") if args.g is not None else None
    gs = [_checked(positive, s, "--g") for s in g_text] if g_text else default_velocities(A, rho)
    digits = None
    if args.digits is not None:
        digits = _checked(integer, args.digits, "--digits", 16, 40)
        if len(gs) > 10:
            raise UsageError("--digits takes at most 10 velocities (give them with --g)")
    for g in gs:  # before any work: every velocity must be one the integrator treats
        with _np_quiet():
            u = scaled_velocity(g, A, rho)
        if not u <= U_MAX:
            raise UsageError(f"--g {g!r} with --A and --rho gives u = {u:.4g} > {U_MAX:g}: the collision is overdamped "
                             f"and beyond the direct integration (and far beyond the series' radius 1.39)")
    rows = _checked(compare, A, rho, gs, K, args.criterion,
                    rename={"g and rho": "--g and --rho", "g": "--g", "A": "--A", "rho": "--rho"})
    fit = paper_fit() if args.paper_fit else None
    mp_rows = None
    if digits:
        from ..arbiter.verification import compare_mp, render_comparison_mp

        texts = g_text if g_text else [repr(g) for g in gs]
        mp_rows = _checked(compare_mp, args.A.strip(), args.rho.strip(), texts, digits, None, args.criterion,
                           rename={"g": "--g"})
    if args.format == "json":
        doc = {"A": repr(A), "rho": repr(rho), "order": K, "criterion": args.criterion,
               "rows": [{k: (v if v is None or isinstance(v, bool) else repr(v)) for k, v in r.items()} for r in rows]}
        if fit:
            doc["paper_fit"] = _strings(fit)
        if mp_rows:
            doc["high_precision"] = {"digits": digits, "rows": mp_rows}
        json.dump(doc, out)
        out.write("\n")
    else:
        if args.criterion == "force":
            out.write("# criterion force: the spheres part when the contact force first vanishes\n")
        out.write(render_comparison(A, rho, K, rows))
        if mp_rows:
            out.write("\n" + render_comparison_mp(digits, mp_rows))
        if fit:
            out.write("\n" + render_paper_fit(fit))


def _strings(doc):
    """The JSON number rule: reals as decimal strings, counts as integers (CONVENTIONS.md)."""
    if isinstance(doc, dict):
        return {k: _strings(v) for k, v in doc.items()}
    if isinstance(doc, (list, tuple)):
        return [_strings(v) for v in doc]
    if isinstance(doc, float):
        return repr(doc)
    return doc


class _np_quiet:
    def __enter__(self):
        import numpy as np

        self._old = np.seterr(all="ignore")

    def __exit__(self, *exc):
        import numpy as np

        np.seterr(**self._old)


def _cmd_codegen(args, out):
    from ..checks import choice, integer, interval
    from ..codegen import MAX_SERIES_TERMS, TARGETS, TOL_MIN, U_MAX_LIMIT, generate
    from ..codegen.approximation import MODEL_U_MAX_LIMIT
    from ..model import VISCOELASTIC

    path = _output_file(args.output, "--output")
    target = _checked(choice, args.target, "--target", tuple(sorted(TARGETS)))
    model = _model(args)
    limits = U_MAX_LIMIT if model == VISCOELASTIC else {"xi": MODEL_U_MAX_LIMIT, "force": MODEL_U_MAX_LIMIT}
    if model != VISCOELASTIC and target != "python":
        raise UsageError(f"--target {target} is generated for the model viscoelastic only; use --target python for "
                         f"the model {model.name}")
    u_max = (_checked(lambda: interval(args.u_max, "--u-max", 0, limits["xi"], lo_open=True))
             if args.u_max is not None else None)
    u_max_force = (_checked(lambda: interval(args.u_max_force, "--u-max-force", 0, limits["force"], lo_open=True))
                   if args.u_max_force is not None else None)
    terms = _checked(integer, args.order, "--order", 2, MAX_SERIES_TERMS) if args.order is not None else None
    terms_force = (_checked(integer, args.order_force, "--order-force", 2, MAX_SERIES_TERMS)
                   if args.order_force is not None else None)
    tol = _checked(interval, args.tol, "--tol", TOL_MIN, 1e-3) if args.tol is not None else None
    if model != VISCOELASTIC and not args.recompute and (u_max, terms, tol, u_max_force, terms_force) == (None,) * 5:
        from ..codegen import model_module

        shipped = model_module(model)
        if shipped is not None:  # the shipped module of a named model: written as it is
            import inspect

            source = inspect.getsource(shipped)
            if path:
                _write_file(path, source, "--output")
            else:
                out.write(source)
            return
    source = _checked(lambda: generate(target, u_max=u_max, terms=terms, tol=tol, use_shipped=not args.recompute,
                                       u_max_force=u_max_force, terms_force=terms_force, model=model),
                      rename={"terms_force": "--order-force", "terms": "--order", "u_max_force": "--u-max-force",
                              "u_max": "--u-max", "tol": "--tol"})
    if path:
        _write_file(path, source, "--output")
    else:
        out.write(source)


def _material(args, several_radii=False):
    """Checked material data from the flags, or None if none was given."""
    from ..checks import interval, number_list, positive

    given = [args.young, args.poisson, args.radius, args.density]
    if not any(x is not None for x in given):
        return None
    if not all(x is not None for x in given):
        missing = [f for f, x in zip(("--young", "--poisson", "--radius", "--density"), given, strict=True) if x is None]
        raise UsageError(f"the material data need all of --young --poisson --radius --density (missing {' '.join(missing)})")
    if several_radii:  # --for: one particle type per entry (lists of one value are broadcast)
        def each(text, flag, check):
            return [_checked(check, x, flag) for x in _checked(number_list, text, flag)]

        Y = each(args.young, "--young", positive)
        nu = each(args.poisson, "--poisson", lambda x, f: interval(x, f, -1.0, 0.5, lo_open=True, hi_open=True))
        radii = each(args.radius, "--radius", positive)
        D = each(args.density, "--density", positive)
        n = max(len(Y), len(nu), len(radii), len(D))
        for values, flag in ((Y, "--young"), (nu, "--poisson"), (radii, "--radius"), (D, "--density")):
            if len(values) not in (1, n):
                raise UsageError(f"{flag} must give one value or one per particle type ({n}), got {len(values)}")
        return Y, nu, radii, D
    Y = _checked(positive, args.young, "--young")
    nu = _checked(lambda: interval(args.poisson, "--poisson", -1.0, 0.5, lo_open=True, hi_open=True))
    D = _checked(positive, args.density, "--density")
    return Y, nu, [_checked(positive, args.radius, "--radius")], D


def _calibrate_data(args, out):
    """``calibrate --data FILE``: weighted least squares of the damping on the certified evaluators."""
    from ..applications.fitting import as_json, fit, fit_all, plot_fits, read_data, render_fits
    from ..applications.materials import rho_identical, rho_wall
    from ..checks import positive

    for flag, value in (("--eps", args.eps), ("--g", args.g), ("--for", args.code), ("--at", args.at)):
        if value is not None:
            raise UsageError(f"{flag} does not go with --data (the table gives the measurements)")
    plot = _output_file(args.plot, "--plot") if args.plot is not None else None
    if plot is not None and not plot.lower().endswith(".png"):
        raise UsageError(f"--plot must name a .png file, got {plot}")
    all_models = args.model.strip().lower() == "all"
    model = None if all_models else _model(args)
    mat = _material(args)
    given = [x for x in (args.rho, args.k) if x is not None]
    if len(given) + (mat is not None) != 1:
        raise UsageError("--data needs exactly one of --rho, --k or the material data (--young --poisson --radius "
                         "--density); the other models use k = rho")
    if mat is not None:
        Y, nu, (R,), D = mat
        rho = (rho_wall if args.wall else rho_identical)(Y, nu, R, D)
    else:
        rho = _checked(positive, given[0], "--rho" if args.rho is not None else "--k")
    data = _checked(read_data, args.data, rename={"data": "--data"})
    if all_models:
        criteria = (args.criterion,) if args.criterion_given else ("xi", "force")
        fits, excluded = _checked(fit_all, data, rho, criteria, rename={"data": "--data"})
    else:
        fits, excluded = [_checked(fit, data, rho, model, args.criterion, rename={"data": "--data"})], []
    if plot:
        try:
            plot_fits(fits, data, plot)
        except ImportError:  # pragma: no cover
            raise UsageError("--plot needs matplotlib: pip install \".[notebooks]\" from the repository") from None
    if args.format == "json":
        doc = as_json(fits[0]) if not all_models else {"fits": [as_json(r) for r in fits], "excluded": excluded}
        json.dump(doc, out)
        out.write("\n")
        return
    out.write(render_fits(fits, data, excluded))
    if plot:
        out.write(f"# plot: {plot}\n")


def _calibrate_model(args, model, out):
    """``calibrate --model``: the damping constant c of another model (k per unit effective mass)."""
    from fractions import Fraction

    from ..applications.calibration import calibrate_model
    from ..applications.materials import rho_identical, rho_wall
    from ..checks import interval, number_list, positive

    eps = _checked(lambda: interval(args.eps, "--eps", 0, 1, lo_open=True))
    g = _checked(positive, args.g, "--g") if args.g is not None else None
    at = [_checked(positive, x, "--at") for x in _checked(number_list, args.at, "--at")] if args.at is not None else []
    mat = _material(args)
    if args.rho is not None:
        raise UsageError(f"--rho belongs to the model viscoelastic; give --k for the model {model.name}")
    if (args.k is None) == (mat is None):
        raise UsageError(f"give --k, or the material data (Hertz models, a = 3/2: k = rho), for the model {model.name}")
    if mat is not None:
        if model.a != Fraction(3, 2):
            raise UsageError(f"the material data give a Hertz stiffness (a = 3/2); the model {model.name} has "
                             f"a = {model.a}: give --k")
        Y, nu, (R,), D = mat
        k = (rho_wall if args.wall else rho_identical)(Y, nu, R, D)
    else:
        k = _checked(positive, args.k, "--k")
    if args.code:
        from ..applications.conversions import render_code_comparison

        out.write(render_code_comparison(args.code, model, eps, args.criterion, args.format))
        return
    r = _checked(calibrate_model, eps, g, k, model, args.criterion, at,
                 rename={"eps": "--eps", "g": "--g", "k": "--k", "at": "--at"})
    if args.format == "json":
        doc = {"model": model.as_dict(), "criterion": r["criterion"], "parameter": "c", "c": repr(r["c"]),
               "k": repr(r["k"]), "u": repr(r["u"]), "eps": repr(r["eps"]), "g": None if g is None else repr(g),
               "g_independent": r["g_independent"],
               "collision_time": None if r["collision_time"] is None else repr(r["collision_time"]),
               "eps_direct_integration": repr(r["check"]), "route": r["route"],
               "predictions": [{key: repr(v) for key, v in p.items()} for p in r["predictions"]]}
        json.dump(doc, out)
        out.write("\n")
        return
    out.write(f"# model {model.name}: xi'' + k xi^({model.a}) + c xi^({model.b}) xi' = 0 per unit effective mass, "
              f"criterion {r['criterion']}\n")
    if r["g_independent"]:
        out.write(f"# eps does not depend on g for this model: u = c / sqrt(k) = {r['u']:.15g} fixes it"
                  + (" (--g is not needed)" if g is None else "") + "\n")
    out.write(f"c = {r['c']!r}   (u = {r['u']:.12g}, k = {r['k']!r})\n")
    if r["collision_time"] is not None:
        out.write(f"collision time at g = {g:g}: {r['collision_time']:.6e}\n")
    out.write(f"check by direct integration (physical units): eps = {r['check']:.13f} (target {r['eps']}); "
              f"solved on the {r['route']}\n")
    for p in r["predictions"]:
        out.write(f"  g = {p['g']:<10g} u = {p['u']:<10.6f} eps = {p['eps']:.12f}   t_c = {p['collision_time']:.6e}\n")


def _cmd_calibrate(args, out):
    from ..applications.calibration import calibrate
    from ..applications.materials import rho_identical, rho_wall
    from ..checks import interval, number_list, positive
    from ..model import VISCOELASTIC

    args.criterion_given = args.criterion is not None
    args.criterion = args.criterion or "xi"
    if args.data is not None:
        _calibrate_data(args, out)
        return
    if args.plot is not None:
        raise UsageError("--plot goes with --data")
    if args.eps is None:
        raise UsageError("calibrate needs --eps (one measurement) or --data FILE (a table of them)")
    model = _model(args)
    if model != VISCOELASTIC:
        _calibrate_model(args, model, out)
        return
    if args.k is not None:
        raise UsageError("--k belongs to the other models; the model viscoelastic takes --rho or the material data")
    if args.g is None:
        raise UsageError("calibrate needs --g (the impact velocity of the measurement)")

    if args.code:  # one measured eps, or one per pair of particle types (several materials)
        eps = [_checked(lambda x=x: interval(x, "--eps", 0, 1, lo_open=True)) for x in _checked(number_list, args.eps, "--eps")]
        eps = eps[0] if len(eps) == 1 else eps
    else:
        eps = _checked(lambda: interval(args.eps, "--eps", 0, 1, lo_open=True))
    g = _checked(positive, args.g, "--g")
    at = [_checked(positive, x, "--at") for x in _checked(number_list, args.at, "--at")] if args.at is not None else []
    mat = _material(args, several_radii=bool(args.code))
    if args.rho is not None and mat is not None:
        raise UsageError("give either --rho or the material data (--young --poisson --radius --density), not both")
    if args.rho is None and mat is None:
        raise UsageError("give --rho, or all of --young --poisson --radius --density")
    if args.wall and mat is None:
        raise UsageError("--wall needs the material data (--young --poisson --radius --density), not --rho")
    if args.friction is not None and not args.code:
        raise UsageError("--friction goes with --for (it sets the DEM code's tangential model)")
    if args.code:
        if mat is None:
            raise UsageError(f"--for {args.code} needs --young --poisson --radius --density, not --rho")
        friction = _checked(interval, args.friction, "--friction", 0, 10) if args.friction is not None else None
        _dem(args.code, eps, g, mat, args.wall, friction, at, args.format, out)
        return
    if mat is not None:
        Y, nu, (R,), D = mat
        rho = (rho_wall if args.wall else rho_identical)(Y, nu, R, D)
    else:
        rho = _checked(positive, args.rho, "--rho")
    r = _checked(calibrate, eps, g, rho, at, args.criterion,
                 rename={"eps": "--eps", "g": "--g", "rho": "--rho", "at": "--at"})
    if args.format == "json":
        doc = {"A": repr(r["A"]), "rho": repr(r["rho"]), "u": repr(r["u"]), "eps": repr(r["eps"]), "g": repr(r["g"]),
               "collision_time": repr(r["collision_time"]), "eps_direct_integration": repr(r["check"]),
               "check": r["check_route"], "criterion": r["criterion"],
               "predictions": [{k: repr(v) for k, v in p.items()} for p in r["predictions"]]}
        json.dump(doc, out)
        out.write("\n")
        return
    if r["criterion"] == "force":
        out.write("# criterion force: the spheres part when the contact force first vanishes (as in MercuryDPM, Yade)\n")
    out.write(f"A = {r['A']!r} s   (u = {r['u']:.12g} at g = {r['g']:g} m/s)\n")
    out.write(f"rho = {r['rho']!r} m^(-1/2) s^(-2)\n")
    out.write(f"collision time at g: {r['collision_time']:.6e} s\n")
    out.write(f"check by direct integration ({r['check_route']}): eps = {r['check']:.13f} (target {r['eps']})\n")
    for p in r["predictions"]:
        out.write(f"  g = {p['g']:<10g} u = {p['u']:<10.6f} eps = {p['eps']:.12f}   t_c = {p['collision_time']:.6e} s\n")


def _cmd_figures(args, out):
    path = _output_dir(args.output, "--output")
    try:
        from .figures import save_all
    except ImportError:  # pragma: no cover
        raise UsageError("figures need matplotlib: pip install \".[notebooks]\" from the repository") from None
    for written in save_all(path):
        out.write(f"{written}\n")


def _dem(code, eps, g, mat, wall, friction, at, fmt, out):
    from ..applications.dem import CODES

    Y, nu, radii, D = mat
    def one(v):
        return v[0] if isinstance(v, list) and len(v) == 1 else v

    p = _checked(lambda: CODES[code](eps, g, one(Y), one(nu), radii, one(D), at, wall=wall, friction=friction),
                 rename={"eps": "--eps", "g": "--g", "at": "--at", "young": "--young", "poisson": "--poisson",
                         "radius": "--radius", "density": "--density"})
    if fmt == "json":
        json.dump(_strings({k: v for k, v in p.items()}), out)
        out.write("\n")
    else:
        out.write(p["snippet"] + "\n")


_COMMANDS = {"series": _cmd_series, "coefficients": _cmd_coefficients, "verify": _cmd_verify,
             "codegen": _cmd_codegen, "calibrate": _cmd_calibrate, "figures": _cmd_figures}


def main(argv=None, out=None, err=None):
    """Run the command line; return the exit status.

    Examples
    --------
    >>> import io
    >>> buf = io.StringIO()
    >>> main(["series", "--order", "2.5"], out=buf)
    0
    >>> print(buf.getvalue().splitlines()[1])
    eta = - 4/15 alpha v^(1/5) Theta^(3/2) - 4/35 Theta^(5/2)
    >>> main(["series", "--order", "1e1"], err=io.StringIO())
    2
    """
    out = out or sys.stdout
    err = err or sys.stderr
    try:
        args = _parser().parse_args(argv)
        _COMMANDS[args.command](args, out)
        out.flush()
        return 0
    except (UsageError, ValueError) as exc:
        err.write(f"derivation: error: {exc}\n")
        return 2
    except SystemExit as exc:  # --help / --version
        return int(exc.code or 0)
    except KeyboardInterrupt:
        err.write("derivation: interrupted\n")
        return 130
    except BrokenPipeError:  # pragma: no cover - the reader went away (| head)
        return 0
    except OSError as exc:  # standard output full or closed
        err.write(f"derivation: error: cannot write the output: {exc.strerror or exc}\n")
        return 2
    except Exception as exc:  # pragma: no cover - internal failure
        err.write(f"derivation: internal error: {type(exc).__name__}: {exc}\n")
        return 1


def main_entry():  # pragma: no cover - console script
    """Entry point of the ``derivation`` console script: progress bars on a terminal, clean exits."""
    import os

    from ..progress import enable

    enable()
    status = main()
    try:
        sys.stdout.flush()
    except BrokenPipeError:
        status = 0
    except OSError as exc:
        sys.stderr.write(f"derivation: error: cannot write the output: {exc.strerror or exc}\n")
        status = 2
    # nothing left for the interpreter to flush at exit (no second error message)
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass
    sys.exit(status)
