"""Write ``survey.json``: the relations of e_3, R_3 and d_2 over the grid of ``derivation.stages.survey`` (D = 30).

Run from the repository root: ``python tests/cases/generate_survey.py`` (about two minutes).  ``tests/stages/test_exact.py``
checks every relation in the file to 70 digits, a second time and with more than twice the digits.
"""

import json
import pathlib

from derivation.model import model_from
from derivation.stages.survey import GRID, survey

EXTRA = tuple(model_from(spec) for spec in ("a=1/2,b=1", "a=1,b=7/3", model_from("a=2,b=3/2")))

if __name__ == "__main__":
    rows = survey(GRID + EXTRA, digits=30)
    path = pathlib.Path(__file__).with_name("survey.json")
    path.write_text(json.dumps({"digits": 30, "rows": rows}, indent=1) + "\n")
    print(f"wrote {path}: {sum(1 for r in rows for k in ('e_3', 'R_3', 'd_2') if r[k])} relations in {len(rows)} laws")
