"""Run every audit row of the installed DEM codes at ten targets: ``python tests/cases/measure_audit.py``.

Writes ``derivation/data/audit_measured.json`` (the versions, and for every row the target, what the project
predicts and what the code gave), which figure 10 of notebook 07 draws; ``tests/applications/test_dem_codes.py`` measures again
at other targets.  About a minute; needs LAMMPS, LIGGGHTS and Yade (Kratos and MercuryDPM where found).
"""

import json
from pathlib import Path

from derivation.applications.conversions import audit
from derivation.applications.runners import version

OUT = Path(__file__).resolve().parents[2] / "derivation" / "data" / "audit_measured.json"
TARGETS = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95)

if __name__ == "__main__":
    rows = [r for r in audit(targets=TARGETS, run=True) if r["measured"] is not None]
    codes = sorted({r["code"] for r in rows})   # MercuryDPM where DERIVATION_MERCURYDPM names a build
    doc = {"versions": {code: version(code) for code in codes}, "rows": rows}
    OUT.write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    print(OUT, len(rows))
