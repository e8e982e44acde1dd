"""``derivation coefficients``: the series of eps and of the duration to D checked digits, and their exact forms.

Every model and criterion has ``eps_terms``, ``duration_terms`` and ``T_0`` (CONVENTIONS.md, "Series of any
model and criterion"); the paper's law adds, as CONVENTIONS.md fixes, its own notation: ``C_k``, ``T_k`` and
``Theta_c0`` for the criterion xi, and the exact expressions of ``--exact``.  The command parses, calls
:func:`derivation.stages.coefficients.expansion` and :func:`derivation.stages.exact.exact_forms`, and renders with
:func:`derivation.interfaces.tables.render_coefficients`, where the paper's notation is a view.
"""

from __future__ import annotations

from ...arbiter.critical import critical_damping_minutes, u_critical
from ...checks import InputError, integer
from ...stages.coefficients import MAX_DIGITS, MAX_EXACT_TERMS, MAX_MINUTES, MAX_TERMS, expansion
from ...stages.exact import exact_forms
from ..options import call, closed_form_text, criterion_option, format_option, model_of, model_option
from ..tables import render_coefficients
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
    criterion = args.criterion
    if args.format == "json" and criterion == "xi":  # the JSON's u_critical: its estimate before any work
        minutes = critical_damping_minutes(model, D)
        if minutes > MAX_MINUTES:
            raise InputError(f"u_critical of {model.name} to {D} digits would take about {minutes:.0f} minutes "
                             f"(over {MAX_MINUTES}); ask for fewer --digits", name="--digits")
    if args.exact and K > MAX_EXACT_TERMS:
        raise InputError(f"--exact supports --order up to {MAX_EXACT_TERMS} (the expressions grow too large beyond)", name="--exact")
    r = call(expansion, K, D, criterion, model, rename=_RENAME)  # its estimate refuses before any work
    exact = exact_forms(r) if args.exact else None
    u_c = u_critical(model, criterion, D) if args.format == "json" else None
    closed = closed_form_text(model, criterion) if args.format == "json" else None  # the JSON's alone
    out.write(render_coefficients(r, args.format, exact, u_c, closed))
