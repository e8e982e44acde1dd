"""``derivation verify``: the series against direct integration in physical units (and at high precision).

The model's own parameters are given by their flags: ``--A --rho`` for the paper's law, ``--c --k`` for the
other members (:attr:`derivation.model.Model.parameters`).
"""

from __future__ import annotations

import json

from ...arbiter.critical import u_critical
from ...arbiter.verification import compare, compare_mp, default_velocities, paper_fit
from ...checks import InputError, integer, number_list, positive
from ...model import VISCOELASTIC
from ...stages.coefficients import MAX_TERMS
from ..options import DEFAULT_MODEL, call, criterion_option, format_option, model_of, model_option
from ..tables import comparison_json, render_comparison_mp, render_paper_fit, render_verification
from . import SUMMARIES

__all__ = ["NAME", "add_parser", "run"]

#: The subcommand this module implements.
NAME = "verify"
#: every parameter flag of every model (the dest of ``--A`` is ``A``)
_PARAMETERS = ("A", "rho", "c", "k")


def add_parser(sub):
    """Add ``derivation verify`` to the subparsers ``sub`` (its options, help and limits); return its parser."""
    p = sub.add_parser(NAME, help=SUMMARIES[NAME])
    p.add_argument("--A", dest="A", default=None, help="dissipative constant A (s) (model viscoelastic)")
    p.add_argument("--rho", default=None, help="rho (m^(-1/2) s^(-2)) (model viscoelastic)")
    p.add_argument("--c", dest="c", default=None, help="damping constant c of another model (units of k, b)")
    p.add_argument("--k", dest="k", default=None, help="stiffness k per unit effective mass of another model")
    p.add_argument("--g", default=None,
                   help="comma-separated relative normal impact speeds (m/s); default: a range with u <= 0.6.  Direct integration "
                        "needs u <= 20; the series is shown only inside its radius (u < 1.39 for the paper's law)")
    p.add_argument("--order", default="30", help=f"number of series terms compared, 1 to {MAX_TERMS} (default 30)")
    p.add_argument("--paper-fit", action="store_true",
                   help="also redo the paper's fit at alpha = 0.05 (the paper's law)")
    criterion_option(p)
    p.add_argument("--digits", default=None,
                   help="also compare at this many digits (16 to 40) with mpmath integration, at most 10 velocities "
                        "(a few s per velocity)")
    model_option(p)
    format_option(p, ("text", "json"))
    return p


def run(args, out):
    """Run ``derivation verify`` with the parsed ``args``, writing its output to the stream ``out``."""
    model = model_of(args)
    p0, p1 = model.parameters
    flags = f"--{p0} and --{p1}"
    foreign = [f"--{n}" for n in _PARAMETERS if n not in model.parameters and getattr(args, n) is not None]
    if foreign:
        raise InputError(f"{' and '.join(foreign)} do not belong to the model {model.name}: it takes {flags}")
    if getattr(args, p0) is None or getattr(args, p1) is None:
        hint = " (or --model NAME with --c and --k)" if args.model == DEFAULT_MODEL else ""
        where = "" if args.model == DEFAULT_MODEL else f" --model {model.name}"
        raise InputError(f"verify{where} needs {flags}{hint}")
    if args.paper_fit and model != VISCOELASTIC:  # the paper's own check, its fit at alpha = 0.05, is of its law
        raise InputError("--paper-fit is the paper's own check, of the model viscoelastic", name="--paper-fit")
    damping = positive(getattr(args, p0), f"--{p0}")
    stiffness = positive(getattr(args, p1), f"--{p1}")
    K = integer(args.order, "--order", 1, MAX_TERMS)
    g_text = number_list(args.g, "--g") if args.g is not None else None
    gs = [positive(s, "--g") for s in g_text] if g_text else default_velocities(damping, stiffness, model)
    digits = None
    if args.digits is not None:
        digits = integer(args.digits, "--digits", 16, 40)
        if len(gs) > 10:
            raise InputError("--digits takes at most 10 velocities (give them with --g)", name="--digits")
    rename = {"g": "--g", p0: f"--{p0}", p1: f"--{p1}"}
    rows = call(compare, damping, stiffness, gs, K, args.criterion, model, rename=rename)
    fit = paper_fit() if args.paper_fit else None
    mp_rows = None
    if digits:
        texts = g_text if g_text else [repr(g) for g in gs]
        mp_rows = call(compare_mp, getattr(args, p0).strip(), getattr(args, p1).strip(), texts, digits, None,
                       args.criterion, model, rename=rename)
    if args.format == "json":
        json.dump(comparison_json(model, damping, stiffness, K, args.criterion, rows, u_critical(model, args.criterion),
                                  fit, digits, mp_rows), out)
        out.write("\n")
        return
    out.write(render_verification(model, damping, stiffness, K, args.criterion, rows))
    if mp_rows:
        out.write("\n" + render_comparison_mp(digits, mp_rows, model))
    if fit:
        out.write("\n" + render_paper_fit(fit))
