"""Write the golden files of the code generators: ``python tests/golden/regenerate.py``.

Both targets render one small fixed approximant (u <= 0.3, 20 series terms,
tolerance 1e-10) with a fixed certificate, so that the files change only when
a generator or the runtime it copies changes; ``tests/codegen/test_codegen.py``
compares fresh renderings with them byte for byte.  Review the diff before
committing new golden files.
"""

from pathlib import Path

from derivation.codegen import c_target, python_target
from derivation.codegen.approximation import build

HERE = Path(__file__).resolve().parent
CERTIFICATE = {"eps": 1e-13, "collision_time": 2e-13, "points": 0}
VERSION, COMMAND = "GOLDEN", "derivation codegen --recompute --u-max 0.3 --order 20 --tol 1e-10 --u-max-force 0.3 --order-force 20"


def variants():
    """The fixed input of both golden files."""
    return {"xi": (build(0.3, terms=20, tol=1e-10, strong=False), CERTIFICATE),
            "force": (build(0.3, terms=20, tol=1e-10, criterion="force", strong=False), CERTIFICATE)}


def renderings():
    """``{file name: source}`` of both targets."""
    v = variants()
    return {"small.py": python_target.render(v, VERSION, COMMAND), "small.h": c_target.render(v, VERSION, COMMAND)}


if __name__ == "__main__":
    for name, text in renderings().items():
        (HERE / name).write_text(text, encoding="utf-8")
        print(HERE / name)
