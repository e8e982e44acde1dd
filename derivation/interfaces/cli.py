"""Command line: ``derivation series|coefficients|verify|codegen|calibrate ...`` (see CONVENTIONS.md).

Exit status 0 on success, 2 on bad usage or input (one line on standard error),
1 on an internal failure.
"""

from __future__ import annotations

import argparse
import json
import sys

__all__ = ["main"]


class UsageError(Exception):
    """Bad usage or bad input: reported in one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2
        raise UsageError(message)


def _fmt_option(p, choices=("text", "json", "latex")):
    p.add_argument("--format", choices=choices, default="text", help="output format (default: text)")


def _parser():
    from .. import __version__

    parser = _Parser(prog="derivation", description="Coefficient of restitution of viscoelastic spheres, derived to any order.")
    parser.add_argument("--version", action="version", version=f"derivation {__version__}")
    sub = parser.add_subparsers(dest="command", parser_class=_Parser)
    sub.required = True

    p = sub.add_parser("series", help="sqrt(Theta) series of eta and x with exact coefficients")
    p.add_argument("--order", required=True, help="highest power of Theta (integer or half-integer, e.g. 5.5)")
    _fmt_option(p)

    p = sub.add_parser("coefficients", help="C_1..C_K and T_1..T_K to D significant digits")
    p.add_argument("--order", required=True, help="K, the number of coefficients")
    p.add_argument("--digits", default="20", help="significant digits (default 20)")
    p.add_argument("--exact", action="store_true", help="add closed forms and exact expressions")
    _fmt_option(p)

    p = sub.add_parser("verify", help="compare the series with direct integration in physical units")
    p.add_argument("--A", dest="A", required=True, help="dissipative constant A (s)")
    p.add_argument("--rho", required=True, help="rho (m^(-1/2) s^(-2))")
    p.add_argument("--g", default=None, help="comma-separated impact velocities (m/s); default: a range with u <= 0.6")
    p.add_argument("--order", default="30", help="order of the series compared (default 30)")
    p.add_argument("--paper-fit", action="store_true", help="also redo the paper's fit at alpha = 0.05")
    p.add_argument("--digits", default=None,
                   help="also compare at this many digits (16 to 40) with mpmath integration (a few s per velocity)")
    _fmt_option(p, ("text", "json"))

    p = sub.add_parser("codegen", help="write a generated numeric module (numpy only, or a C header)")
    p.add_argument("-o", "--output", default=None, help="file to write (default: standard output)")
    p.add_argument("--target", choices=("python", "c"), default="python", help="python module or C header")
    p.add_argument("--u-max", default=None, help="upper end of the range of u (default 1.0, at most 2.0)")
    p.add_argument("--order", default=None, help="number of series coefficients used (default from --u-max)")
    p.add_argument("--tol", default=None, help="design tolerance (default 3e-13)")

    p = sub.add_parser("figures", help="write the figures (PNG) of the notebooks; needs matplotlib")
    p.add_argument("-o", "--output", default="figures", help="directory (default: ./figures)")

    p = sub.add_parser("calibrate", help="the dissipative constant A for which epsilon(G) = E")
    p.add_argument("--eps", required=True, help="measured coefficient of restitution E, in (0, 1)")
    p.add_argument("--g", required=True, help="impact velocity G at which E was measured (m/s)")
    p.add_argument("--rho", default=None, help="rho (m^(-1/2) s^(-2)); or give the material data below")
    p.add_argument("--young", default=None, help="Young's modulus Y (Pa)")
    p.add_argument("--poisson", default=None, help="Poisson ratio nu")
    p.add_argument("--radius", default=None, help="sphere radius (m)")
    p.add_argument("--density", default=None, help="material density (kg/m^3)")
    p.add_argument("--wall", action="store_true", help="a sphere hitting a wall instead of two identical spheres")
    p.add_argument("--at", default=None, help="comma-separated velocities for predictions of eps and t_c")
    p.add_argument("--for", dest="code", choices=("lammps", "mercurydpm", "yade"), default=None,
                   help="print parameters for a DEM code (needs the material data)")
    _fmt_option(p, ("text", "json"))
    return parser


def _number_list(text, name):
    items = [s for s in text.split(",") if s.strip()]
    if not items:
        raise ValueError(f"{name} must list at least one number")
    return items


def _cmd_series(args, out):
    from ..stages.series import eta_terms, parse_order, x_terms
    from .formatting import terms_latex, terms_text

    order = parse_order(args.order, "--order")
    eta, x = eta_terms(order), x_terms(order)
    if args.format == "json":
        json.dump({"order": str(order), "x": [t.as_dict() for t in x], "eta": [t.as_dict() for t in eta]}, out)
        out.write("\n")
    elif args.format == "latex":
        out.write(terms_latex("\\eta", eta) + "\n\n" + terms_latex("x", x) + "\n")
    else:
        out.write(f"# every term with power of Theta at most {order}; u = alpha v^(1/5)\n")
        out.write(terms_text("eta", eta) + "\n\n" + terms_text("x", x) + "\n")


def _cmd_coefficients(args, out):
    from ..stages.coefficients import (
        MAX_EXACT_ORDER,
        check_digits,
        check_order,
        coefficients,
        decimal,
        exact_coefficients,
    )

    try:
        K = check_order(_int(args.order, "--order"), name="--order")
        D = check_digits(_int(args.digits, "--digits"), name="--digits")
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    if args.exact and K > MAX_EXACT_ORDER:
        raise UsageError(f"--exact supports --order up to {MAX_EXACT_ORDER} (the expressions grow too large beyond)")
    r = coefficients(K, D)
    C, T, theta = r.strings()
    exact = None
    if args.exact:
        import mpmath
        import sympy

        from ..stages.closed_forms import c1_expr, max_compression_expr, theta_c0_expr

        Ce, Te, h = exact_coefficients(K)
        with mpmath.workdps(D + 10):
            t2_closed = 2 * r.C[0] / (11 * r.theta_c0)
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
        latex = {k: sympy.latex(e) for k, e in enumerate(Ce, 1)}, {k: sympy.latex(e) for k, e in enumerate(Te, 1)}
    if args.format == "json":
        doc = {
            "order": K,
            "digits": D,
            "u": "(3/2) A rho^(2/5) g^(1/5)",
            "Theta_c0": theta,
            "C": {str(k + 1): c for k, c in enumerate(C)},
            "T": {str(k + 1): t for k, t in enumerate(T)},
        }
        if exact:
            doc["exact"] = exact
        json.dump(doc, out)
        out.write("\n")
        return
    if args.format == "latex":
        out.write("u = \\tfrac{3}{2} A \\rho^{2/5} g^{1/5}, \\quad \\Theta_c^0 = " + theta + "\n")
        for k in range(K):
            line = f"C_{{{k + 1}}} = {C[k]}, \\quad T_{{{k + 1}}} = {T[k]}"
            if exact:
                line += f" \\\\ C_{{{k + 1}}} = {latex[0][k + 1]}, \\quad T_{{{k + 1}}} = {latex[1][k + 1]}"
            out.write(line + "\n")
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


def _int(text, name):
    value = _float(text, name, "an integer")
    if value != int(value):
        raise UsageError(f"{name} must be an integer, got {text!r}")
    return int(value)


def _cmd_verify(args, out):
    from ..arbiter.integration import check_physical
    from ..arbiter.verification import compare, default_velocities, paper_fit, render_comparison, render_paper_fit

    try:
        A = check_physical("--A", args.A)
        rho = check_physical("--rho", args.rho)
        K = _int(args.order, "--order")
        from ..stages.coefficients import check_order

        K = check_order(K, name="--order")
        gs = [check_physical("--g", s) for s in _number_list(args.g, "--g")] if args.g else default_velocities(A, rho)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    digits = None
    if args.digits is not None:
        digits = _int(args.digits, "--digits")
        if not 16 <= digits <= 40:
            raise UsageError(f"--digits must be between 16 and 40, got {digits}")
        if len(gs) > 10:
            raise UsageError("--digits takes at most 10 velocities (give them with --g)")
    rows = compare(A, rho, gs, K)
    fit = paper_fit() if args.paper_fit else None
    mp_rows = None
    if digits:
        g_text = _number_list(args.g, "--g") if args.g else [repr(g) for g in gs]
        from ..arbiter.verification import compare_mp, render_comparison_mp

        mp_rows = compare_mp(args.A, args.rho, [t.strip() for t in g_text], digits)
    if args.format == "json":
        doc = {"A": A, "rho": rho, "order": K, "rows": rows}
        if fit:
            doc["paper_fit"] = fit
        if mp_rows:
            doc["high_precision"] = {"digits": digits, "rows": mp_rows}
        json.dump(doc, out)
        out.write("\n")
    else:
        out.write(render_comparison(A, rho, K, rows))
        if mp_rows:
            out.write("\n" + render_comparison_mp(digits, mp_rows))
        if fit:
            out.write("\n" + render_paper_fit(fit))


def _cmd_codegen(args, out):
    from ..codegen import generate

    order = None
    if args.order is not None:
        from ..stages.coefficients import check_order

        try:
            order = check_order(_int(args.order, "--order"), name="--order")
        except ValueError as exc:
            raise UsageError(str(exc)) from None
    u_max = _float(args.u_max, "--u-max") if args.u_max is not None else None
    tol = _float(args.tol, "--tol") if args.tol is not None else None
    source = generate(args.target, u_max=u_max, order=order, tol=tol)
    if args.output:
        try:
            with open(args.output, "w", encoding="utf-8") as fh:
                fh.write(source)
        except OSError as exc:
            raise UsageError(f"cannot write {args.output}: {exc.strerror}") from None
    else:
        out.write(source)


def _cmd_calibrate(args, out):
    from ..applications.calibration import calibrate
    from ..applications.materials import rho_identical, rho_wall

    material = [args.young, args.poisson, args.radius, args.density]
    if args.rho is not None and any(x is not None for x in material):
        raise UsageError("give either --rho or the material data (--young --poisson --radius --density), not both")
    if args.rho is not None:
        rho = _float(args.rho, "--rho")
    elif all(x is not None for x in material):
        Y, nu, R, D = (_float(x, n) for x, n in zip(material, ("--young", "--poisson", "--radius", "--density")))
        try:
            rho = (rho_wall if args.wall else rho_identical)(Y, nu, R, D)
        except ValueError as exc:
            raise UsageError("--" + str(exc).replace("Y1", "young").replace("nu1", "poisson").lstrip("-")) from None
    else:
        raise UsageError("give --rho, or all of --young --poisson --radius --density")
    at = [_float(x, "--at") for x in _number_list(args.at, "--at")] if args.at else []
    if args.code:
        if args.rho is not None or args.wall:
            raise UsageError(f"--for {args.code} needs --young --poisson --radius --density (two identical spheres)")
        _dem(args.code, _float(args.eps, "--eps"), _float(args.g, "--g"), Y, nu, R, D, at, args.format, out)
        return
    try:
        r = calibrate(_float(args.eps, "--eps"), _float(args.g, "--g"), rho, at)
    except ValueError as exc:
        msg = str(exc)
        for name in ("eps", "g", "rho", "at"):
            if msg.startswith(name + " "):
                msg = "--" + msg
        raise UsageError(msg) from None
    if args.format == "json":
        doc = {"A": repr(r["A"]), "rho": repr(r["rho"]), "u": repr(r["u"]), "eps": repr(r["eps"]), "g": repr(r["g"]),
               "collision_time": repr(r["collision_time"]), "eps_direct_integration": repr(r["check"]),
               "predictions": [{k: repr(v) for k, v in p.items()} for p in r["predictions"]]}
        json.dump(doc, out)
        out.write("\n")
        return
    out.write(f"A = {r['A']!r} s   (u = {r['u']:.12g} at g = {r['g']:g} m/s)\n")
    out.write(f"rho = {r['rho']!r} m^(-1/2) s^(-2)\n")
    out.write(f"collision time at g: {r['collision_time']:.6e} s\n")
    out.write(f"check by direct integration: eps = {r['check']:.13f} (target {r['eps']})\n")
    for p in r["predictions"]:
        out.write(f"  g = {p['g']:<10g} u = {p['u']:<10.6f} eps = {p['eps']:.12f}   t_c = {p['collision_time']:.6e} s\n")


def _cmd_figures(args, out):
    from .figures import save_all

    for path in save_all(args.output):
        out.write(f"{path}\n")


def _dem(code, eps, g, Y, nu, R, D, at, fmt, out):
    from ..applications.dem import CODES

    try:
        p = CODES[code](eps, g, Y, nu, R, D, at)
    except ValueError as exc:
        msg = str(exc)
        raise UsageError(("--" + msg) if msg.split(" ")[0] in ("eps", "g", "at") else msg) from None
    if fmt == "json":
        json.dump({k: (repr(v) if isinstance(v, float) else v) for k, v in p.items()}, out)
        out.write("\n")
    else:
        out.write(p["snippet"] + "\n")


def _float(text, name, kind="a number"):
    try:
        value = float(text)
    except (TypeError, ValueError):
        raise UsageError(f"{name} must be {kind}, got {text!r}") from None
    if value != value or value in (float("inf"), float("-inf")):
        raise UsageError(f"{name} must be finite, got {text!r}")
    return value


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
    """
    out = out or sys.stdout
    err = err or sys.stderr
    try:
        args = _parser().parse_args(argv)
        _COMMANDS[args.command](args, out)
        return 0
    except UsageError as exc:
        err.write(f"derivation: error: {exc}\n")
        return 2
    except ValueError as exc:
        err.write(f"derivation: error: {exc}\n")
        return 2
    except SystemExit as exc:  # --help / --version
        return int(exc.code or 0)
    except BrokenPipeError:  # pragma: no cover
        return 0
    except Exception as exc:  # pragma: no cover - internal failure
        err.write(f"derivation: internal error: {type(exc).__name__}: {exc}\n")
        return 1


def main_entry():  # pragma: no cover - console script
    """Entry point of the ``derivation`` console script."""
    sys.exit(main())
