"""``derivation series``: the exact Theta-series of eta and x (and, for the criterion force, where the
collision ends), in text, JSON or LaTeX.

One engine for every model (:func:`derivation.stages.separation.theta_series`); the paper's law is printed in the
paper's variables (alpha, v, Theta), every other member in the family's (u, Theta), as CONVENTIONS.md fixes them:
a view of :func:`derivation.interfaces.tables.render_series`.
"""

from __future__ import annotations

from ...stages.separation import MAX_ORDER, MAX_ORDER_FAST, theta_series
from ..options import call, criterion_option, format_option, model_of, model_option
from ..tables import render_series
from . import SUMMARIES

__all__ = ["NAME", "add_parser", "run"]

#: The subcommand this module implements.
NAME = "series"


def add_parser(sub):
    """Add ``derivation series`` to the subparsers ``sub`` (its options, help and limits); return its parser."""
    p = sub.add_parser(NAME, help=SUMMARIES[NAME])
    p.add_argument("--order", required=True,
                   help=f"highest power of Theta: a multiple of 1/2 from 1/2 to {MAX_ORDER_FAST}, e.g. 5.5 ({MAX_ORDER_FAST} takes "
                        f"about a minute); other models: any positive rational up to {MAX_ORDER}")
    criterion_option(p)
    model_option(p)
    format_option(p)
    return p


def run(args, out):
    """Run ``derivation series`` with the parsed ``args``, writing its output to the stream ``out``."""
    model = model_of(args)
    s = call(theta_series, model, args.order, args.criterion, rename={"order": "--order"})
    out.write(render_series(s, args.format))
