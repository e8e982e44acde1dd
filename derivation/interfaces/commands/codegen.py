"""``derivation codegen``: a generated numeric module (numpy only) or C header, to a file or standard output.

The options are checked once, by :func:`derivation.codegen.generate`; their names in its messages become the
flags typed here.
"""

from __future__ import annotations

from ...codegen import (
    MAX_MINUTES,
    MAX_PROBE_TERMS,
    MAX_SERIES_TERMS,
    SOFT_A_MINUS_B,
    SOFT_U_MAX_FORCE,
    TAIL_MINUTES,
    TARGETS,
    TOL_MIN,
    TRAP_MARGIN,
    U_MAX_LIMIT,
    generate,
)
from ..options import call, model_of, model_option, output_file, write_file
from . import SUMMARIES

__all__ = ["NAME", "add_parser", "run"]

#: The subcommand this module implements.
NAME = "codegen"
_RENAME = {"target": "--target", "terms_force": "--order-force", "terms": "--order", "u_max_force": "--u-max-force",
           "u_max": "--u-max", "tol": "--tol"}


def add_parser(sub):
    """Add ``derivation codegen`` to the subparsers ``sub`` (its options, help and limits); return its parser."""
    p = sub.add_parser(NAME, help=SUMMARIES[NAME])
    p.add_argument("-o", "--output", default=None, help="file to write (default: standard output)")
    p.add_argument("--target", choices=tuple(sorted(TARGETS)), default="python", help="python module or C header")
    p.add_argument("--u-max", default=None,
                   help=f"upper end of the range of u, in (0, {U_MAX_LIMIT['xi']:g}] (default {U_MAX_LIMIT['xi']}: "
                        "eps >= 0.095); other models: in (0, 1.5]")
    p.add_argument("--order", default=None,
                   help=f"number of series coefficients used, 2 to {MAX_SERIES_TERMS} (default from --u-max: 30, 40 "
                        "or 50)")
    p.add_argument("--u-max-force", default=None,
                   help=f"upper end of the range of u for the criterion force, in (0, {U_MAX_LIMIT['force']:g}] "
                        f"(default {U_MAX_LIMIT['force']}: eps >= 0.093)")
    p.add_argument("--order-force", default=None,
                   help=f"number of series terms (powers of u) for the criterion force, 2 to {MAX_SERIES_TERMS} "
                        "(default 30 or 40)")
    p.add_argument("--tol", default=None, help=f"design tolerance, {TOL_MIN:g} to 1e-3 (default 3e-13)")
    p.add_argument("--recompute", action="store_true",
                   help="compute even the default module afresh (otherwise it is the shipped one; other options "
                        "always recompute: 1 to 5 minutes, with a progress bar on a terminal)")
    model_option(p)
    p.epilog = (f"Limits: a module computed afresh is refused at once, before the work, where it is estimated to take "
                f"more than {MAX_MINUTES} minutes (the expansions' estimate plus {TAIL_MINUTES:g} for the strong-damping "
                f"pieces and the certification) or where its Theta-series needs more than {MAX_PROBE_TERMS} terms at the "
                f"probe (a=6,b=6), and for a trapping law (a > 1 + 2b, criterion xi) where --u-max "
                f"exceeds {TRAP_MARGIN:g} of its critical damping, and for a law with a - b < {SOFT_A_MINUS_B} where "
                f"--u-max-force exceeds {SOFT_U_MAX_FORCE:g}.  A module is written only once it is certified "
                "against direct integration to 1e-12; otherwise nothing is written.")
    return p


def run(args, out):
    """Run ``derivation codegen`` with the parsed ``args``, writing its output to the stream ``out``."""
    path = output_file(args.output, "--output")
    model = model_of(args)
    source = call(generate, args.target, u_max=args.u_max, terms=args.order, tol=args.tol,
                  use_shipped=not args.recompute, u_max_force=args.u_max_force, terms_force=args.order_force,
                  model=model, rename=_RENAME)
    if path:
        write_file(path, source, "--output")
    else:
        out.write(source)
