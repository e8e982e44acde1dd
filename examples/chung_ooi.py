"""Chung and Ooi's normal tests 1-3 in every installed DEM code, against the project's exact values.

    python examples/chung_ooi.py                 # every installed code (a progress bar on a terminal)
    python examples/chung_ooi.py --codes lammps,kratos --tests 3

Y. C. Chung and J. Y. Ooi, Granular Matter 13, 643 (2011); the conditions and the exact values are those of
:mod:`derivation.applications.chung_ooi`.  Each case runs twice where the code converts an e itself: given the
test's e (its own conversion) and given the input ``derivation calibrate --for CODE`` prints.  Writes
``derivation/data/chung_ooi_measured.json`` (the versions and every row), the Markdown table
``docs/guides/chung-ooi-table.md`` and the figure ``docs/guides/chung-ooi.png`` that the guide
``docs/guides/chung-ooi.md`` shows.  120 runs, about two minutes with the five codes on two cores (MercuryDPM: set
DERIVATION_MERCURYDPM to a source build, see the README).
"""

import argparse
import json
import sys
import time
from pathlib import Path

from derivation import progress
from derivation.applications import chung_ooi
from derivation.applications.runners import available, version
from derivation.interfaces.figures import figure_chung_ooi
from derivation.interfaces.tables import render_chung_ooi

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "derivation" / "data" / "chung_ooi_measured.json"
TABLE = ROOT / "docs" / "guides" / "chung-ooi-table.md"
FIGURE = ROOT / "docs" / "guides" / "chung-ooi.png"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--codes", default=None, help="comma-separated codes (default: every one installed here)")
    ap.add_argument("--tests", default="1,2,3", help="which tests, e.g. 3 or 1,2 (default 1,2,3)")
    args = ap.parse_args(argv)
    codes = [c for c in chung_ooi.CODES if available(c)] if args.codes is None else args.codes.split(",")
    unknown = [c for c in codes if c not in chung_ooi.CODES]
    if unknown or not codes:
        print(f"chung_ooi: --codes must name some of {', '.join(chung_ooi.CODES)}", file=sys.stderr)
        return 2
    missing = [c for c in codes if not available(c)]
    if missing:
        print(f"chung_ooi: not installed here: {', '.join(missing)}", file=sys.stderr)
        return 2
    try:
        tests = tuple(int(t) for t in args.tests.split(","))
    except ValueError:
        tests = ()
    if not tests or not set(tests) <= {1, 2, 3}:
        print(f"chung_ooi: --tests must be numbers among 1,2,3, got {args.tests!r}", file=sys.stderr)
        return 2
    progress.enable()
    start = time.time()
    try:
        rows = chung_ooi.run_all(codes, tests, progress=lambda jobs, n: progress.bar(jobs, total=n, desc="chung-ooi"))
    except ValueError as exc:  # a code that stopped (its message names it), or an argument refused
        print(f"chung_ooi: {exc}", file=sys.stderr)
        return 2
    doc = {"paper": "Y. C. Chung and J. Y. Ooi, Granular Matter 13, 643 (2011)",
           "versions": {c: version(c) for c in codes}, "rows": rows}
    DATA.write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    TABLE.write_text(render_chung_ooi(doc), encoding="utf-8")
    fig = figure_chung_ooi(doc)
    fig.savefig(FIGURE, dpi=120)
    print(f"{len(rows)} runs in {time.time() - start:.0f} s: {DATA.relative_to(ROOT)}, {TABLE.relative_to(ROOT)}, "
          f"{FIGURE.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
