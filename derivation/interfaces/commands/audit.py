"""``derivation audit``: every conversion row of the DEM codes (code, version, setting in the code's own keywords,
the law and criterion it simulates, the target, what the project predicts the code gives and, with ``--measure``,
what the installed code gives); CONVENTIONS.md, "Real DEM codes"."""

from __future__ import annotations

import json

from ...applications.adhesive_audit import ADHESIVE_RUN, ADHESIVE_TARGETS, adhesive_audit
from ...applications.conversions import AUDIT_TARGETS, audit
from ...applications.runners import available
from ...checks import number_list
from ..options import call, format_option
from . import SUMMARIES

__all__ = ["NAME", "add_parser", "run"]

#: The subcommand this module implements.
NAME = "audit"


def add_parser(sub):
    """Add ``derivation audit`` to the subparsers ``sub`` (its options, help and limits); return its parser."""
    p = sub.add_parser(NAME, help=SUMMARIES[NAME])
    p.add_argument("--code", default=None, help="one code only: lammps, liggghts, yade, kratos or mercurydpm")
    p.add_argument("--targets", default=None,
                   help="comma-separated target eps in (0, 1] (default 0.1,0.5,0.9; with --adhesion the restitution "
                        "inputs, in (0, 1), default 0.7,0.9)")
    p.add_argument("--measure", action="store_true",
                   help="run every row of an installed release in that code (about a second a row)")
    p.add_argument("--adhesion", action="store_true",
                   help="the adhesive rows instead: what each code does with its restitution input when adhesion is "
                        "on (LAMMPS dmt, jkr; LIGGGHTS cohesion sjkr, sjkr2; Kratos DMT; Yade's DMT), for two 100 um aluminium "
                        "spheres at 5 cm/s with gamma = 0.05 J/m^2 or K = 3e7 J/m^3")
    format_option(p, ("text", "json"))
    return p


def _text(v):
    return None if v is None else repr(v)


def run(args, out):
    """Run ``derivation audit`` with the parsed ``args``, writing its output to the stream ``out``."""
    if args.adhesion:
        _adhesive(args, out)
        return
    targets = number_list(args.targets or ",".join(str(t) for t in AUDIT_TARGETS), "--targets")
    rows = call(audit, args.code, targets, args.measure, rename={"code": "--code", "targets": "--targets"})
    if args.format == "json":
        json.dump({"rows": [{"code": r["code"], "version": r["version"], "setting": r["setting"], "law": r["law"],
                             "criterion": r["criterion"], "target": repr(r["target"]), "predicted": _text(r["predicted"]),
                             "measured": _text(r["measured"]), "source": r["source"]} for r in rows]}, out)
        out.write("\n")
        return
    out.write("# eps each code's own conversion gives for a target: predicted (the exact eps of the law it simulates) "
              "and measured (run here)\n")
    # the columns are as wide as their longest entry: a version or setting is never cut (it names what was read)
    wv = max([len("version")] + [len(r["version"]) for r in rows])
    ws = max([len("setting")] + [len(r["setting"]) for r in rows])
    out.write(f"{'code':10s} {'version':{wv}s} {'setting':{ws}s} {'law':12s} {'crit':5s} {'target':>7s} {'predicted':>10s} "
              f"{'measured':>10s}\n")
    if args.measure:
        runnable = ("lammps", "liggghts", "yade", "kratos")
        missing = sorted({r["code"] for r in rows} & set(runnable) - {c for c in runnable if available(c)})
        if missing:
            out.write(f"# not installed here, so not measured: {', '.join(missing)}\n")
    for r in rows:
        p = "-" if r["predicted"] is None else f"{r['predicted']:.6f}"
        m = "-" if r["measured"] is None else f"{r['measured']:.6f}"
        out.write(f"{r['code']:10s} {r['version']:{wv}s} {r['setting']:{ws}s} {r['law']:12s} {r['criterion']:5s} "
                  f"{r['target']:7g} {p:>10s} {m:>10s}\n")


def _adhesive(args, out):
    targets = number_list(args.targets or ",".join(str(t) for t in ADHESIVE_TARGETS), "--targets")
    rows = call(adhesive_audit, args.code, targets, args.measure, rename={"code": "--code", "targets": "--targets"})
    if args.format == "json":
        json.dump({"run": {k: repr(v) for k, v in ADHESIVE_RUN.items()},
                   "rows": [{**r, "target": repr(r["target"]), "predicted": _text(r["predicted"]),
                             "measured": r["measured"] if isinstance(r["measured"], str) else _text(r["measured"])}
                            for r in rows]}, out)
        out.write("\n")
        return
    run = ADHESIVE_RUN
    out.write(f"# what each code does with its restitution input e when adhesion is on, and the eps it then gives: "
              f"predicted (the law it simulates, integrated with the attraction) and measured (run here); two "
              f"spheres of R = {run['radius']:g} m, density {run['density']:g} kg/m^3, Y = {run['young']:g} Pa, "
              f"nu = {run['poisson']:g} at g = {run['g']:g} m/s; gamma = {run['surface_energy']:g} J/m^2, "
              f"K = {run['cohesion_energy_density']:g} J/m^3\n")
    if args.measure:
        missing = sorted({r["code"] for r in rows if not available(r["code"])})
        if missing:
            out.write(f"# not installed here, so not measured: {', '.join(missing)}\n")
    wv = max([len("version")] + [len(r["version"]) for r in rows])
    ws = max([len("setting")] + [len(r["setting"]) for r in rows])
    out.write(f"{'code':9s} {'version':{wv}s} {'setting':{ws}s} {'e':>5s} {'predicted':>10s} {'measured':>10s}\n")
    behaviours = {}
    for r in rows:
        p = "refused" if r["predicted"] is None else f"{r['predicted']:.6f}"
        m = r["measured"]
        m = "-" if m is None else "refused" if isinstance(m, str) else f"{m:.6f}"
        out.write(f"{r['code']:9s} {r['version']:{wv}s} {r['setting']:{ws}s} {r['target']:5g} {p:>10s} {m:>10s}\n")
        behaviours.setdefault((r["code"], r["setting"]), (r["behaviour"], r["source"]))
    for (code, setting), (what, source) in behaviours.items():
        out.write(f"# {code} {setting}: {what} ({source})\n")
