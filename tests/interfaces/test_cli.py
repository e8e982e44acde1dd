"""The command line contract of CONVENTIONS.md."""

import json
import subprocess
import sys
from fractions import Fraction

import pytest

from tests.conftest import run_cli


def test_series_json_shape(cli):
    r = cli("series", "--order", "5.5", "--format", "json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["order"] == "11/2"
    assert {"alpha": 3, "v": "7/5", "theta": "11/2", "coefficient": "-38/2475"} in doc["x"]
    assert {"alpha": 1, "v": "1/5", "theta": "3/2", "coefficient": "-4/15"} in doc["eta"]
    assert all(Fraction(e["theta"]) <= Fraction(11, 2) for e in doc["x"] + doc["eta"])
    # x = v^(4/5) Theta (1 + eta): every eta term below Theta^(9/2) reappears in x
    xs = {(e["alpha"], e["theta"]) for e in doc["x"]}
    for e in doc["eta"]:
        if Fraction(e["theta"]) + 1 <= Fraction(11, 2):
            assert (e["alpha"], str(Fraction(e["theta"]) + 1)) in xs


def test_series_text_and_latex(cli):
    r = cli("series", "--order", "6")
    assert r.returncode == 0
    assert "- 38/2475 alpha^3 v^(7/5) Theta^(11/2)" in r.stdout
    r = cli("series", "--order", "6", "--format", "latex")
    assert r.returncode == 0
    assert r"- \frac{38}{2475} \alpha^{3} v^{\frac{7}{5}} \Theta^{\frac{11}{2}}" in r.stdout


@pytest.mark.parametrize("order", ["-1", "0", "abc", "1e9", "201", "0.3", "nan", "inf", ""])
def test_series_bad_order(cli, order):
    r = cli("series", "--order", order)
    assert r.returncode == 2
    assert r.stderr.count("\n") == 1 and "Traceback" not in r.stderr
    assert "--order" in r.stderr


def test_usage_errors_are_one_line(cli):
    for args in (["series"], ["nonsense"], ["coefficients", "--order", "3", "--format", "xml"], []):
        r = cli(*args)
        assert r.returncode == 2, args
        assert r.stderr.count("\n") == 1 and "Traceback" not in r.stderr


def test_coefficients_json(cli):
    r = cli("coefficients", "--order", "3", "--digits", "12", "--format", "json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["order"] == 3 and doc["digits"] == 12
    assert doc["u"] == "(3/2) A rho^(2/5) g^(1/5)"
    assert doc["C"]["1"] == "1.15344885810"
    assert doc["Theta_c0"] == "3.21806545972"
    assert doc["T"]["1"] == "0.115344885810"
    assert set(doc["C"]) == set(doc["T"]) == {"1", "2", "3"}


def test_coefficients_exact(cli):
    r = cli("coefficients", "--order", "3", "--digits", "10", "--exact", "--format", "json")
    assert r.returncode == 0, r.stderr
    ex = json.loads(r.stdout)["exact"]
    assert ex["C"]["1"] == "-5*x_1(h)/(2*x_0(h))"
    assert ex["C_2_relation"].startswith("C_2 = 3/5")
    r = cli("coefficients", "--order", "2", "--exact", "--format", "latex")
    assert r.returncode == 0 and "\\frac" in r.stdout


@pytest.mark.parametrize("args", [["--order", "0"], ["--order", "-3"], ["--order", "x"], ["--order", "1000"],
                                  ["--order", "3", "--digits", "0"], ["--order", "3", "--digits", "-5"],
                                  ["--order", "3", "--digits", "1e6"], ["--order", "3", "--digits", "nan"],
                                  ["--order", "2.5"], ["--order", "9", "--exact"]])
def test_coefficients_bad_input(cli, args):
    r = cli("coefficients", *args)
    assert r.returncode == 2
    assert r.stderr.count("\n") == 1 and "Traceback" not in r.stderr


@pytest.mark.parametrize("args", [["--A", "-1", "--rho", "1"], ["--A", "0.1", "--rho", "nan"],
                                  ["--A", "0.1", "--rho", "1", "--g", "1,-2"], ["--A", "x", "--rho", "1"],
                                  ["--A", "0.1", "--rho", "1", "--g", "inf"]])
def test_verify_bad_input(cli, args):
    r = cli("verify", *args)
    assert r.returncode == 2
    assert r.stderr.count("\n") == 1 and "Traceback" not in r.stderr


@pytest.mark.slow
def test_verify_small_damping(cli):
    r = cli("verify", "--A", "0.01", "--rho", "1", "--g", "0.5,1,2", "--format", "json")
    assert r.returncode == 0, r.stderr
    rows = json.loads(r.stdout)["rows"]
    assert len(rows) == 3
    # the JSON number rule: reals are decimal strings
    assert all(isinstance(row["eps_error"], str) and isinstance(row["beyond_radius"], bool) for row in rows)
    assert all(abs(float(row["eps_error"])) < 1e-11 and abs(float(row["tc_relative_error"])) < 1e-11 for row in rows)


def test_module_and_script_agree(cli):
    import shutil
    import subprocess

    exe = shutil.which("derivation")
    if exe is None:
        pytest.skip("console script not on PATH")
    a = subprocess.run([exe, "series", "--order", "4", "--format", "json"], capture_output=True, text=True)
    b = cli("series", "--order", "4", "--format", "json")
    assert a.returncode == 0 and a.stdout == b.stdout


def test_coefficients_too_expensive(cli):
    r = cli("coefficients", "--order", "50", "--digits", "900")
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "minutes" in r.stderr


@pytest.mark.slow
def test_verify_high_precision(cli):
    r = cli("verify", "--A", "0.1", "--rho", "1", "--g", "1", "--digits", "16", "--format", "json")
    assert r.returncode == 0, r.stderr
    rows = json.loads(r.stdout)["high_precision"]["rows"]
    assert len(rows) == 1 and all(abs(float(x["eps_error"])) < 1e-16 for x in rows)
    for bad in ("5", "41", "x"):
        r = cli("verify", "--A", "0.1", "--rho", "1", "--digits", bad)
        assert r.returncode == 2 and r.stderr.count("\n") == 1


@pytest.mark.slow
def test_latex_output_parses_in_mathtext():
    # every formula line the CLI writes as LaTeX is valid math for matplotlib's mathtext parser (so for TeX)
    import io

    mathtext = pytest.importorskip("matplotlib.mathtext")
    for args in (["coefficients", "--order", "3", "--digits", "8", "--exact", "--format", "latex"],
                 ["coefficients", "--order", "3", "--digits", "8", "--criterion", "force", "--exact", "--format", "latex"],
                 ["series", "--order", "4", "--format", "latex"],
                 ["series", "--order", "5", "--criterion", "force", "--format", "latex"]):
        r = run_cli(*args)
        assert r.returncode == 0, r.stderr
        lines = [x for x in r.stdout.splitlines() if x.strip()]
        assert lines
        for line in lines:
            mathtext.math_to_image(f"${line}$", io.BytesIO(), format="png")


def test_progress_bars_only_when_enabled_on_a_terminal(monkeypatch):
    import os
    import sys

    from derivation import progress

    class Tty:
        def isatty(self):
            return True

        def fileno(self):
            return 99

        def write(self, text):
            pass

        def flush(self):
            pass

    assert progress.bar([1, 2]) == [1, 2]  # off by default: the library stays silent
    monkeypatch.setattr(sys, "stderr", Tty())
    monkeypatch.setattr(progress.os, "get_terminal_size", lambda fd: os.terminal_size((80, 24)))
    progress.enable()
    try:
        bar = progress.bar([1, 2], desc="work")
        assert type(bar).__name__ == "tqdm" and list(bar) == [1, 2]
    finally:
        progress.enable(False)


@pytest.mark.slow
def test_long_work_shows_progress_on_a_terminal():
    """An accepted request that takes more than 2 s shows that it works, on a terminal (here a pty that
    reports no width, where tqdm draws nothing: the heartbeat line does), and the line is erased at the end."""
    import os
    import pty
    import sys
    import time

    script = ("import time; from derivation.interfaces import cli; from derivation.interfaces.commands import series\n"
              "def slow(args, out):\n    time.sleep(3.5); out.write('done\\n')\n"
              "series.run = slow; import sys; sys.argv = ['derivation', 'series', '--order', '2']; cli.main_entry()")
    pid, fd = pty.fork()
    if pid == 0:  # pragma: no cover - the child
        os.execv(sys.executable, [sys.executable, "-c", script])
    seen, start = b"", time.monotonic()
    while time.monotonic() - start < 60:
        try:
            chunk = os.read(fd, 4096)
        except OSError:
            break
        if not chunk:
            break
        seen += chunk
    _, status = os.waitpid(pid, 0)
    assert os.waitstatus_to_exitcode(status) == 0
    assert b"derivation series: working, 2 s" in seen or b"derivation series: working, 3 s" in seen, seen
    assert seen.rstrip().endswith(b"done") and b"\r\x1b[K" in seen  # erased before the answer


def _example_lines():
    from derivation.interfaces.commands import EXAMPLES

    return [(name, line) for name, lines in EXAMPLES.items() for line in lines]


def test_every_subcommand_s_help_says_what_it_does_and_ends_with_examples(cli):
    from derivation.interfaces.commands import DESCRIPTIONS, EXAMPLES, SUMMARIES

    assert set(DESCRIPTIONS) == set(EXAMPLES) == set(SUMMARIES)
    for name in SUMMARIES:
        text = cli(name, "--help").stdout
        first = text.split("\n\n")[1]  # after the usage
        assert " ".join(first.split()) == DESCRIPTIONS[name], name
        assert text.rstrip().endswith(EXAMPLES[name][-1]), name
        assert 1 <= len(EXAMPLES[name]) <= 2 and all(line.startswith("derivation " + name) or "| derivation " + name
                                                     in line for line in EXAMPLES[name]), name


@pytest.mark.slow
@pytest.mark.parametrize("name, line", _example_lines(), ids=[line for _, line in _example_lines()])
def test_every_example_in_the_help_runs(name, line, tmp_path):
    # as a user pastes it into a shell, in an empty folder; the DEM code where the example runs one
    import os
    import shlex

    from derivation.applications.runners import available

    if "--measure" in line or name == "measure":
        if not available("lammps"):
            if os.environ.get("CI") == "true":
                pytest.fail("lammps must be installed for CI (.ci/run installs it)")
            pytest.skip("lammps is not installed here")
    if name == "figures":
        pytest.importorskip("matplotlib")
    command = line.replace("derivation ", f"{shlex.quote(sys.executable)} -m derivation ")
    r = subprocess.run(["bash", "-o", "pipefail", "-c", command], cwd=tmp_path, capture_output=True, text=True,
                       timeout=900, env=dict(os.environ, MPLBACKEND="Agg"))
    assert r.returncode == 0 and r.stderr == "", (line, r.stderr[-2000:])
    written = [p for p in tmp_path.rglob("*") if p.is_file()]
    assert r.stdout.strip() or written, line
