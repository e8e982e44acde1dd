"""``derivation series``: the exact Theta-series of eta and x (and, for the criterion force, where the
collision ends), in text, JSON or LaTeX.

The paper's law is printed in the paper's variables (alpha, v, Theta: :func:`derivation.stages.series.eta_terms`),
every other member in the family's (u, Theta: :func:`derivation.stages.kernels.model_eta_coefficients`), as
CONVENTIONS.md fixes them.
"""

from __future__ import annotations

import json
from fractions import Fraction

from ...checks import InputError, rational
from ...stages.kernels import model_eta_coefficients
from ...stages.separation import departs, departure_series, force_powers
from ...stages.series import eta_terms, parse_power, x_terms
from ..formatting import frac_latex, terms_latex, terms_text
from ..options import call, criterion_option, format_option, model_of, model_option
from ..tables import paper_view
from . import SUMMARIES

__all__ = ["NAME", "add_parser", "run"]

#: The subcommand this module implements.
NAME = "series"

#: Largest --order of `series` for the other models (the general kernel is slower than the paper's).
FAMILY_MAX_ORDER = 40


def add_parser(sub):
    """Add ``derivation series`` to the subparsers ``sub`` (its options, help and limits); return its parser."""
    p = sub.add_parser(NAME, help=SUMMARIES[NAME])
    p.add_argument("--order", required=True,
                   help="highest power of Theta: a multiple of 1/2 from 1/2 to 150, e.g. 5.5 (150 takes about a minute); "
                        f"other models: any positive rational up to {FAMILY_MAX_ORDER}")
    criterion_option(p)
    model_option(p)
    format_option(p)
    return p


def run(args, out):
    """Run ``derivation series`` with the parsed ``args``, writing its output to the stream ``out``."""
    model = model_of(args)
    (_paper if paper_view(model) else _family)(args, model, out)


def _departure_lines(departure, out, latex):
    for name in ("phi", "F"):
        if latex:
            body = " + ".join(frac_latex(c) + (f" q^{{{k}}}" if k != "0" else "") for k, c in departure[name].items())
            symbol = "\\phi" if name == "phi" else "F"
            out.write(f"\n{symbol}(q) = {body}\n")
        else:
            out.write(f"{name}(q) = " + " + ".join(c + (f" q^{k}" if k != "0" else "")
                                                  for k, c in departure[name].items()) + "\n")


def _paper(args, model, out):
    """The paper's notation: terms ``c alpha^i v^p Theta^q`` (CONVENTIONS.md, JSON of ``series``)."""
    order = call(parse_power, args.order, "--order")
    eta, x = eta_terms(order), x_terms(order)
    departure = None
    if args.criterion == "force":  # the trajectory is the same; the force criterion adds where it ends
        phi, F = departure_series(int(2 * order // 5), model)
        departure = {"q": "u^(5/2) eps^(1/2)", "phi": {str(k): str(c) for k, c in enumerate(phi)},
                     "F": {str(k): str(c) for k, c in enumerate(F)}}
    if args.format == "json":
        doc = {"order": str(order), "model": model.as_dict(), "criterion": args.criterion, "x": [t.as_dict() for t in x],
               "eta": [t.as_dict() for t in eta]}
        if departure:
            doc["departure"] = departure
        json.dump(doc, out)
        out.write("\n")
    elif args.format == "latex":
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


def _family(args, model, out):
    """The family's notation: the exact double series of eta in u and Theta, ``X = Theta (1 + eta)``."""
    order = call(rational, args.order, "--order")
    if not 0 < order <= FAMILY_MAX_ORDER:
        raise InputError(f"--order must be in (0, {FAMILY_MAX_ORDER}] for the model {model.name}, got {order}", name="--order")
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
        return (frac_latex(str(v)) + (f" u^{{{j}}}" if j > 1 else " u" if j == 1 else "")
                + f" \\Theta^{{{frac_latex(str(p))}}}")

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
        _departure_lines(departure, out, latex=False)
    elif args.criterion == "force":
        out.write("\n# criterion force: a <= b, the force does not vanish before xi = 0: the same as xi\n")

