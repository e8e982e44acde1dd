"""``derivation measure``: one head-on collision in a real DEM code with a snippet's settings (CONVENTIONS.md,
"Real DEM codes"): the eps it gives, the contact duration, the steps per collision and the code's version."""

from __future__ import annotations

import json
import sys

from ...applications.runners import RUNNERS, measure
from ...checks import InputError, integer, number_list, positive, read_regular, read_stream
from ..options import call, format_option
from . import SUMMARIES

__all__ = ["NAME", "add_parser", "run"]

#: The longest snippet read (a printed snippet is a few kB).
MAX_SNIPPET_BYTES = 2**20
#: The subcommand this module implements.
NAME = "measure"


def add_parser(sub):
    """Add ``derivation measure`` to the subparsers ``sub`` (its options, help and limits); return its parser."""
    p = sub.add_parser(NAME, help=SUMMARIES[NAME])
    p.add_argument("--for", dest="code", required=True, choices=tuple(RUNNERS), help="the DEM code to run (mercurydpm: a source build, named by the environment variable DERIVATION_MERCURYDPM, see the README)")
    p.add_argument("snippet", help="file with the code's input, one placeholder line where the box and the particles "
                                   "go (Kratos: the JSON with one \"...\": \"...\" member), as calibrate --for "
                                   "prints it; - reads standard input")
    p.add_argument("--g", required=True, help="the relative normal impact speed (m/s): the speed at which the surfaces approach along the line of centres at contact (a sphere on a wall: its normal speed)")
    p.add_argument("--radius", required=True, help="sphere radius (m), one per particle type: R[,R2,...]")
    p.add_argument("--density", required=True, help="material density (kg/m^3), one per particle type: D[,D2,...]")
    p.add_argument("--pair", default=None, help="the two particle types that collide, I,J (default 1,1)")
    p.add_argument("--wall", default=None, help="instead of a pair: a sphere of type I falls on the wall z = 0")
    format_option(p, ("text", "json"))
    return p


def _read(path):
    # a snippet is a few kB: standard input or a regular file, at most MAX_SNIPPET_BYTES
    if path == "-":
        return read_stream(sys.stdin, "snippet", MAX_SNIPPET_BYTES)
    return read_regular(path, "snippet", MAX_SNIPPET_BYTES)


def run(args, out):
    """Run ``derivation measure`` with the parsed ``args``, writing its output to the stream ``out``."""
    g = positive(args.g, "--g")
    radii = [positive(x, "--radius") for x in number_list(args.radius, "--radius")]
    densities = [positive(x, "--density") for x in number_list(args.density, "--density")]
    if len(densities) == 1 and len(radii) > 1:
        densities = densities * len(radii)
    if len(radii) == 1 and len(densities) > 1:
        radii = radii * len(densities)
    if args.pair is not None and args.wall is not None:
        raise InputError("give --pair or --wall, not both")
    n = len(radii)
    pair = wall = None
    if args.wall is not None:
        wall = integer(args.wall, "--wall", 1, n)
    elif args.pair is not None:
        items = number_list(args.pair, "--pair")
        if len(items) != 2:
            raise InputError(f"--pair must name two particle types I,J, got {args.pair!r}", name="--pair")
        pair = tuple(integer(x, "--pair", 1, n) for x in items)
    snippet = _read(args.snippet)
    r = call(measure, args.code, snippet, g, radii, densities, pair, wall,
             rename={"g": "--g", "radius": "--radius", "density": "--density", "pair": "--pair", "wall": "--wall"})
    if args.format == "json":
        json.dump({"code": r["code"], "version": r["version"], "eps": repr(r["eps"]), "duration": repr(r["duration"]),
                   "steps_per_collision": r["steps_per_collision"]}, out)
        out.write("\n")
        return
    what = f"a sphere of type {wall} on the wall" if wall else f"types {pair[0]} and {pair[1]}" if pair else "two spheres of type 1"
    out.write(f"# {r['code']} {r['version']}: one head-on collision of {what} at g = {g:g} m/s\n")
    out.write(f"eps = {r['eps']!r}\nduration = {r['duration']!r} s   ({r['steps_per_collision']} steps)\n")
