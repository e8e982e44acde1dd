"""Run every adhesive audit row in the installed DEM codes: ``python tests/cases/measure_adhesive_audit.py``.

Writes ``derivation/data/adhesive_audit_measured.json`` (the versions, the run's material, and for every row at
the inputs 0.5, 0.7, 0.8, 0.9 and 0.95 what the project predicts and what the code gave, or the code's refusal);
``tests/applications/test_adhesive_codes.py`` checks the file against today's predictions and measures again at
another input.  About a minute; needs LAMMPS, LIGGGHTS, Kratos and Yade.
"""

import json
from pathlib import Path

from derivation.applications.adhesive_audit import ADHESIVE_RUN, adhesive_audit
from derivation.applications.runners import version

OUT = Path(__file__).resolve().parents[2] / "derivation" / "data" / "adhesive_audit_measured.json"
TARGETS = (0.5, 0.7, 0.8, 0.9, 0.95)

if __name__ == "__main__":
    rows = [r for r in adhesive_audit(targets=TARGETS, run=True) if r["measured"] is not None]
    codes = sorted({r["code"] for r in rows})
    doc = {"versions": {code: version(code) for code in codes}, "run": ADHESIVE_RUN, "rows": rows}
    OUT.write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    print(OUT, len(rows))
