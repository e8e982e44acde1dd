"""The command-line fuzzer: the contract of CONVENTIONS.md on generated and on recorded input.

Three parts:

- a fast profile in the default suite: command lines of every subcommand built from the parser's own
  options (:mod:`fuzz`), and malformed data tables for ``calibrate --data``;
- a long profile (thousands of cases), marked slow and run only with ``DERIVATION_FUZZ_LONG=N`` (N cases), whose
  figures docs/development.md reports;
- the regression cases ``tests/cases/fuzz_regressions.json``: every failure the fuzzer or a reviewer found,
  each with the exit status expected and the words the message must contain (the option the user typed).
"""

import json
import os
import sys
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).resolve().parent))
import fuzz  # noqa: E402

CASES = json.loads((Path(__file__).resolve().parents[1] / "cases" / "fuzz_regressions.json").read_text(encoding="utf-8"))


def fast(n):
    """The fast profile's settings: ``n`` cases, the same ones every run (derandomized, no database)."""
    return settings(max_examples=n, deadline=None, database=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                           HealthCheck.filter_too_much])


@fast(40)
@given(args=fuzz.argv())
def test_command_lines_meet_the_contract(args):
    with tempfile.TemporaryDirectory() as folder:
        fuzz.check(*fuzz.prepare(args, folder))


@fast(40)
@given(args=fuzz.mutated())
def test_mutated_requests_meet_the_contract(args):
    with tempfile.TemporaryDirectory() as folder:
        fuzz.check(*fuzz.prepare(args, folder))


@fast(30)
@given(data=fuzz.table(), kind=st.sampled_from(["csv", "json"]),
       extra=st.sampled_from([[], ["--model", "linear"], ["--criterion", "force"], ["--format", "json"]]))
def test_data_tables_meet_the_contract(data, kind, extra):
    with tempfile.TemporaryDirectory() as folder:
        fuzz.check(*fuzz.prepare(["calibrate", "--data", f"{{tmp}}/table.{kind}", *extra], folder, data))


@fast(15)
@given(case=fuzz.snippet(), g=st.sampled_from(["1", "2.5e-324", "0.5"]))
def test_defective_snippets_are_refused_before_any_run(case, g):
    # the defect names the snippet (not --g, --radius, --density) and comes before the DEM code is started
    code, text = case
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "snippet.in")
        with open(path, "w", encoding="utf-8") as fh:
            fh.write(text)
        args = ["measure", "--for", code, path, "--g", g, "--radius", "0.01", "--density", "2700"]
        status, err = fuzz.check(args, {}, keep_stderr=True)
        assert status == 2 and "computed from" not in err, err


@pytest.mark.slow
@fast(6)
@given(args=st.one_of(fuzz.mutated(), fuzz.argv()),
       streams=st.sampled_from(["<&-", ">&-", ">/dev/full", "2>&-", "</dev/null >&- 2>/dev/full", "<&- >/dev/full"]))
def test_closed_and_full_streams_meet_the_contract_s(args, streams):
    # standard streams closed or full, on generated requests: exit 0 or 2 (never 1 or a signal); what reaches an
    # open standard error is at most one line, and no traceback
    import subprocess

    with tempfile.TemporaryDirectory() as folder:
        argv, _ = fuzz.prepare(args, folder)
        quoted = " ".join("'" + a.replace("'", "'\\''") + "'" for a in argv)
        r = subprocess.run(["sh", "-c", f'"$0" -m derivation {quoted} {streams}', sys.executable],
                           stderr=subprocess.PIPE, timeout=60)
        err = r.stderr.decode("utf-8", "replace")
        assert r.returncode in (0, 2), (argv, streams, r.returncode, err)
        assert "Traceback" not in err and "internal error" not in err and err.count("\n") <= 1, (argv, streams, err)


@fast(4)
@given(case=fuzz.large_table())
def test_large_tables_with_a_bad_row_are_refused_within_the_budget(case):
    kind, data = case
    with tempfile.TemporaryDirectory() as folder:
        status, _ = fuzz.check(*fuzz.prepare(["calibrate", "--data", f"{{tmp}}/table.{kind}", "--rho", "1e10"],
                                             folder, data))
        assert status == 2


@pytest.mark.slow
@fast(12)
@given(env=st.sampled_from([{"MPLBACKEND": "nosuchbackend"}, {"MPLBACKEND": ""}, {"HOME": "/proc"},
                            {"MPLCONFIGDIR": "/proc/x"}, {"HOME": "/nonexistent", "MPLBACKEND": "agg"}]),
       args=st.sampled_from([["calibrate", "--data", "{tmp}/table.csv", "--rho", "1e10", "--plot", "{tmp}/fit.png"],
                             ["calibrate", "--eps", "0.9", "--g", "1", "--rho", "6.3e11"]]))
def test_the_environment_meets_the_contract(env, args):
    # the variables matplotlib and the command line read: what they hold is bad input at worst, never a traceback
    with pytest.MonkeyPatch.context() as mp, tempfile.TemporaryDirectory() as folder:
        for name, value in env.items():
            mp.setenv(name, value)
        fuzz.check(*fuzz.prepare(args, folder))


@pytest.mark.slow
@pytest.mark.skipif(not os.environ.get("DERIVATION_FUZZ_LONG"),
                    reason="the long profile: DERIVATION_FUZZ_LONG=3000 python -m pytest tests/interfaces/test_fuzz.py")
def test_long_profile():
    stats, broken = fuzz.long_run(int(os.environ["DERIVATION_FUZZ_LONG"]))
    assert not broken, broken[:3]


def _data(case):
    data = case.get("data")
    if isinstance(data, dict):  # a generated table: {"repeat": text, "times": n, "head": ..., "tail": ...}
        data = data.get("head", "") + data["repeat"] * data["times"] + data.get("tail", "")
    return data


@pytest.mark.parametrize("case", [pytest.param(c, marks=pytest.mark.slow) if c.get("slow") else c for c in CASES],
                         ids=[c["id"] for c in CASES])
def test_regression_cases(case):
    with tempfile.TemporaryDirectory() as folder:
        args, before = fuzz.prepare(case["args"], folder, _data(case))
        status, err = fuzz.check(args, before, keep_stderr=True)
    assert status == case["status"], err
    for words in case.get("names", []):
        assert words in err, (words, err)
