"""``derivation figures``: the notebooks' figures as PNG files (needs matplotlib)."""

from __future__ import annotations

from ..figures import save_all
from ..options import output_dir

NAME = "figures"


def add_parser(sub):
    p = sub.add_parser(NAME, help="write the figures (PNG) of the notebooks; needs matplotlib (about 30 s)")
    p.add_argument("-o", "--output", default="figures", help="directory, created if missing (default: ./figures)")
    return p


def run(args, out):
    path = output_dir(args.output, "--output")
    for written in save_all(path):
        out.write(f"{written}\n")
