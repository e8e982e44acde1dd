"""``derivation figures``: the notebooks' figures as PNG files (needs matplotlib)."""

from __future__ import annotations

from ..figures import save_all
from ..options import output_dir
from . import SUMMARIES

__all__ = ["NAME", "add_parser", "run"]

#: The subcommand this module implements.
NAME = "figures"


def add_parser(sub):
    """Add ``derivation figures`` to the subparsers ``sub`` (its options, help and limits); return its parser."""
    p = sub.add_parser(NAME, help=SUMMARIES[NAME])
    p.add_argument("-o", "--output", default="figures", help="directory, created if missing (default: ./figures)")
    p.add_argument("--only", default=None,
                   help="comma-separated figure numbers or names (3, fig3_restitution): write only these (default: all "
                        "twelve)")
    return p


def run(args, out):
    """Run ``derivation figures`` with the parsed ``args``, writing its output to the stream ``out``."""
    path = output_dir(args.output, "--output")
    for written in save_all(path, only=args.only):
        out.write(f"{written}\n")
