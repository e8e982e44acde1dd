"""What a user sees does not change by accident: fixed command lines against their recorded output.

The files were written by ``tests/golden/cli/regenerate.py``; a change of the output is a change of the files
(regenerated, and said in the changelog).  They must stay identical up to the last bits of numbers that
come from direct integration, which differ between CPUs (:func:`tests.conftest.same_up_to_rounding`, 1e-12).
"""

import importlib.util
from pathlib import Path

import pytest

from tests.conftest import same_up_to_rounding

_SCRIPT = Path(__file__).resolve().parents[1] / "golden" / "cli" / "regenerate.py"
_spec = importlib.util.spec_from_file_location("golden_cli", _SCRIPT)
golden = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(golden)

CASES = golden.cases()


def test_every_subcommand_every_model_both_criteria_are_recorded():
    commands = list(CASES.values())
    for sub in ("series", "coefficients", "verify", "codegen", "calibrate", "figures"):
        assert any(c.startswith(sub) for c in commands), sub
    for model in golden.MODELS[1:]:
        for sub in ("series", "coefficients", "verify", "calibrate"):
            assert any(c.startswith(sub) and f"--model {model}" in c and "--criterion force" in c for c in commands)
    assert sum("--format json" in c for c in commands) > 40


def _seconds(name):
    """The cases that integrate collisions (verify, save the linear law's; adhesive calibrations) or derive exact
    force series: slow."""
    return ((name.startswith("verify_") and "_model_linear_" not in name) or ("_exact_" in name and "force" in name)
            or "_adhesion_" in name)


@pytest.mark.parametrize("name", [pytest.param(n, marks=pytest.mark.slow) if _seconds(n) else n for n in sorted(CASES)])
def test_output_is_byte_identical(name):
    expected = (_SCRIPT.parent / name).read_text(encoding="utf-8")
    got = golden.run(CASES[name])
    assert same_up_to_rounding(got, expected), (got, expected)
