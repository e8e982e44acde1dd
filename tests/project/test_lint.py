"""The code passes ruff (the version pinned in the test extra), run as ``python -m ruff``."""

import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_ruff_clean():
    r = subprocess.run([sys.executable, "-m", "ruff", "check", "derivation", "tests", "benchmarks", "docs"], cwd=ROOT,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
