"""Every documented option's bad or extreme value: one line on standard error and exit 2, within seconds.

In-process (``derivation.interfaces.cli.main``): a subprocess adds nothing here,
except for a full standard output.
"""

import io
import subprocess
import sys
import time
from pathlib import Path

import pytest

from derivation.interfaces import cli
from derivation.model import model_from

CASES = [
    ["coefficients", "--order", "6", "--model", "tsuji", "--exact"],
    ["coefficients", "--order", "3", "--model", "a=3/2,b=-1"],
    ["coefficients", "--order", "3", "--model", "a=0,b=0"],
    ["coefficients", "--order", "3", "--model", ""],
    ["series", "--order", "41", "--model", "linear"],
    ["codegen", "--model", "tsuji", "--u-max", "2"],
    ["verify", "--model", "tsuji", "--A", "1e-6", "--rho", "1e5"],
    ["verify", "--model", "tsuji", "--c", "1"],
    ["verify", "--A", "1e-6", "--rho", "6.3e11", "--c", "1"],
    ["calibrate", "--model", "hertz-dashpot", "--eps", "0.8", "--k", "1e5"],
    ["calibrate", "--model", "tsuji", "--eps", "0.8", "--rho", "1e5"],
    ["calibrate", "--model", "tsuji", "--eps", "0.8"],
    ["calibrate", "--model", "linear", "--eps", "0.8", "--young", "1e9", "--poisson", "0.3", "--radius", "0.01",
     "--density", "2500"],
    ["calibrate", "--eps", "0.8", "--rho", "1e5"],
    ["verify", "--A", "1e-1", "--rho", "6.3e11", "--g", "1"],
    ["verify", "--A", "1", "--rho", "6.3e11", "--g", "1"],
    ["verify", "--A", "1e-6", "--rho", "6.3e11", "--g", "1e-300"],
    ["verify", "--A", "1e-6", "--rho", "1e300", "--g", "1"],
    ["verify", "--A", "1e300", "--rho", "6.3e11", "--g", "1"],
    ["verify", "--A", "1e-6", "--rho", "6.3e11", "--g", ""],
    ["verify", "--A", "1e-6", "--rho", "6.3e11", "--g", "1,,2"],
    ["verify", "--A", "1e-6", "--rho", "6.3e11", "--g", "1", "--order", "1e1"],
    ["verify", "--A", "1e-6", "--rho", "6.3e11", "--g", "1", "--digits", "50"],
    ["codegen", "--order", "1", "-o", "{tmp}/x.py"],
    ["codegen", "--target", "c", "--u-max", "2", "--order", "5"],
    ["codegen", "-o", ""],
    ["codegen", "--tol", "1e-15"],
    ["codegen", "--u-max", "3"],
    ["codegen", "--u-max", "0"],
    ["codegen", "-o", "{tmp}/missing/x.py"],
    ["codegen", "-o", "{tmp}"],
    ["figures", "-o", "/proc/x"],
    ["figures", "-o", "{tmp}/a_file"],
    ["figures", "-o", ""],
    ["calibrate", "--eps", "0.9", "--g", "1", "--rho", "6.3e11", "--at", ""],
    ["calibrate", "--eps", "0.9", "--g", "1", "--rho", "6.3e11", "--at", "1,,2"],
    ["calibrate", "--eps", "0.9", "--g", "1", "--rho", "6.3e11", "--wall"],
    ["calibrate", "--eps", "0.9", "--g", "1", "--rho", "6.3e11", "--friction", "0.3"],
    ["calibrate", "--eps", "1.5", "--g", "1", "--rho", "6.3e11"],
    ["calibrate", "--eps", "", "--g", "1", "--rho", "6.3e11"],
    ["calibrate", "--eps", "0.9", "--g", "1", "--young", "2e11", "--poisson", "0.3", "--radius", "0.01"],
    ["calibrate", "--eps", "0.9", "--g", "1", "--young", "2e11", "--poisson", "0.7", "--radius", "0.01",
     "--density", "7800"],
    ["calibrate", "--eps", "0.9", "--g", "1", "--young", "1", "--poisson", "0.3", "--radius", "0", "--density", "1"],
    ["calibrate", "--eps", "0.9", "--g", "1", "--rho", "6.3e11", "--for", "lammps"],
    ["calibrate", "--eps", "0.9", "--g", "1", "--young", "2e11", "--poisson", "0.3", "--radius", "0.01,", "--density",
     "7800", "--for", "lammps"],
    ["coefficients", "--order", "6", "--exact"],
    ["coefficients", "--order", "2.0"],
    ["series", "--order", "1e1"],
]


@pytest.mark.parametrize("argv", CASES, ids=[" ".join(a) for a in CASES])
def test_one_line_and_exit_2(argv, tmp_path):
    (tmp_path / "a_file").write_text("x")
    argv = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    out, err = io.StringIO(), io.StringIO()
    start = time.perf_counter()
    status = cli.main(argv, out=out, err=err)
    assert status == 2, err.getvalue()
    assert err.getvalue().count("\n") == 1 and err.getvalue().startswith("derivation: error: ")
    assert "Traceback" not in err.getvalue() and "internal error" not in err.getvalue()
    assert out.getvalue() == ""  # nothing partial
    assert time.perf_counter() - start < 20


def test_option_names_in_messages():
    err = io.StringIO()
    cli.main(["codegen", "--target", "c", "--u-max", "2", "--order", "5"], err=err)
    assert "--order" in err.getvalue() and "u_max" not in err.getvalue().split(":")[1]
    err = io.StringIO()
    cli.main(["calibrate", "--eps", "0.9", "--g", "1", "--young", "1", "--poisson", "0.3", "--radius", "1",
              "--density", "-1"], err=err)
    assert "--density" in err.getvalue() and "m1" not in err.getvalue()


def test_extreme_values_that_have_answers():
    # g = 1e-300 cannot be integrated in physical units, but A is well defined: the check runs in scaled units
    out = io.StringIO()
    assert cli.main(["calibrate", "--eps", "0.9", "--g", "1e-300", "--rho", "6.3e11"], out=out) == 0
    assert "scaled units" in out.getvalue()
    # eps = 0.1: a real material, inside the shipped module's range (u <= 2)
    out = io.StringIO()
    assert cli.main(["calibrate", "--eps", "0.1", "--g", "1", "--rho", "6.3e11", "--format", "json"], out=out) == 0
    import json

    doc = json.loads(out.getvalue())
    assert abs(float(doc["eps_direct_integration"]) - 0.1) < 1e-11


@pytest.mark.slow
def test_verify_marks_values_beyond_the_radius():
    out = io.StringIO()
    # u = 0.3 and u = 7.5: the second is beyond the radius 1.39, shown from integration only
    assert cli.main(["verify", "--A", "0.2", "--rho", "1", "--g", "1,3.2e7"], out=out) == 0
    lines = out.getvalue().splitlines()
    assert "(beyond radius)" in lines[3] and "(beyond radius)" not in lines[2]


def test_ctrl_c_exits_130(monkeypatch):
    from derivation.interfaces.commands import series

    def interrupted(args, out):
        raise KeyboardInterrupt

    monkeypatch.setattr(series, "run", interrupted)
    err = io.StringIO()
    assert cli.main(["series", "--order", "2"], err=err) == 130
    assert err.getvalue() == "derivation: interrupted\n"


def test_full_standard_output():
    with open("/dev/full", "w") as full:
        r = subprocess.run([sys.executable, "-m", "derivation", "coefficients", "--order", "3"], stdout=full,
                           stderr=subprocess.PIPE, text=True)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "No space" in r.stderr


def test_help_states_the_limits():
    for command, words in (("coefficients", ("1 to 60", "1 to 1000", "10 minutes", "at most 5")),
                           ("series", ("150",)), ("codegen", ("(0, 2]", "2 to 60", "1e-13")),
                           ("verify", ("u <= 20", "16 to 40"))):
        out = io.StringIO()
        with pytest.raises(SystemExit):
            cli.parser().parse_args([command, "--help"])
        del out
        text = cli.parser()._subparsers._group_actions[0].choices[command].format_help()
        for w in words:
            assert w in text.replace("\n", " ").replace("  ", " "), (command, w)


@pytest.mark.parametrize("argv", [["calibrate", "--model", "tsuji", "--eps", "0.01", "--k", "1e5"],
                                  ["calibrate", "--eps", "0.05", "--g", "1", "--rho", "6.3e11"],
                                  ["calibrate", "--model", "hunt-crossley", "--eps", "0.3", "--g", "1", "--k", "1e5"]])
def test_low_eps_is_calibrated(argv):
    # every eps a law reaches is calibrated (the modules cover every u >= 0)
    out, err = io.StringIO(), io.StringIO()
    assert cli.main(argv, out=out, err=err) == 0, err.getvalue()
    assert "check by direct integration" in out.getvalue()



def _run(args, **streams):
    return subprocess.run([sys.executable, "-m", "derivation", *args], text=True, **streams)


@pytest.mark.parametrize("args", [["coefficients", "--order", "3"], ["--help"], ["--version"], ["codegen", "--help"]])
def test_closed_or_full_streams(args):
    # closed standard output (>&-): one line on standard error, exit 2; full (>/dev/full), --help included
    closed = subprocess.run(["sh", "-c", f'"$0" -m derivation {" ".join(args)} >&-', sys.executable],
                            stderr=subprocess.PIPE, text=True)
    assert closed.returncode == 2 and closed.stderr.count("\n") == 1, closed.stderr
    assert closed.stderr.startswith("derivation: error: ") and "Traceback" not in closed.stderr
    with open("/dev/full", "w") as full:
        r = _run(args, stdout=full, stderr=subprocess.PIPE)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "No space" in r.stderr, r.stderr


def test_closed_standard_error_still_gives_the_status():
    # nothing can be written: the exit status alone tells, and no traceback tries to reach the closed stream
    r = subprocess.run(["sh", "-c", '"$0" -m derivation coefficients --order 0 2>&-', sys.executable],
                       stdout=subprocess.PIPE, text=True)
    assert r.returncode == 2 and r.stdout == ""
    r = subprocess.run(["sh", "-c", '"$0" -m derivation coefficients --order 2 2>&-', sys.executable],
                       stdout=subprocess.PIPE, text=True)
    assert r.returncode == 0 and "C_2" in r.stdout


@pytest.mark.parametrize("model,words", [("a=5,b=0", ("--u-max", "trapping law")), ("a=6,b=6", ("minutes",))])
def test_codegen_refuses_before_the_work(model, words, tmp_path):
    # a trapping law too close to its critical damping, or a module estimated beyond 10 minutes: refused by an
    # estimate before the work (measured after the work before: 48 s and 47 s), and no file is written
    model = model_from(model)
    err = io.StringIO()
    start = time.perf_counter()
    assert cli.main(["codegen", "--model", model, "-o", str(tmp_path / "m.py")], out=io.StringIO(), err=err) == 2
    assert time.perf_counter() - start < 4.0
    assert err.getvalue().count("\n") == 1 and all(w in err.getvalue() for w in words), err.getvalue()
    assert not (tmp_path / "m.py").exists()


@pytest.mark.slow
def test_codegen_trap_check_against_the_critical_damping():
    # the coarse check decides as the bisection for u_c does, on either side of TRAP_MARGIN u_c
    from derivation.arbiter.strong_damping import critical_damping, returns
    from derivation.codegen import TRAP_MARGIN

    for model in map(model_from, ("a=5,b=0", "a=3,b=0", "a=2,b=0", "a=5/4,b=0", "hertz-dashpot")):
        u_c = critical_damping(model)
        assert returns(model, 0.99 * u_c, horizon=100, floor=1e-12, rtol=1e-9)
        assert not returns(model, 1.01 * u_c, horizon=100, floor=1e-12, rtol=1e-9)
    assert 0 < TRAP_MARGIN < 1


def _refused(argv, stdin=None):
    r = subprocess.run([sys.executable, "-m", "derivation", *argv], stdin=stdin, capture_output=True, timeout=30)
    err = r.stderr.decode("utf-8", "replace")
    assert r.returncode == 2 and err.count("\n") == 1 and err.startswith("derivation: error: "), err
    assert "Traceback" not in err and r.stdout == b""
    return err


def test_special_files_are_refused_at_once(tmp_path):
    # a FIFO would block the read (or the write) until killed, /dev/zero never ends: regular files only
    import os

    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    start = time.perf_counter()
    assert "not a regular file" in _refused(["calibrate", "--data", str(fifo), "--rho", "1e10"])
    assert "not a regular file" in _refused(["measure", "--for", "lammps", "--g", "1", "--radius", "0.01",
                                             "--density", "2700", "/dev/zero"])
    assert "nothing reads" in _refused(["codegen", "-o", str(fifo)])
    assert time.perf_counter() - start < 20


def test_standard_input_closed_or_not_text():
    measure = ["measure", "--for", "lammps", "--g", "1", "--radius", "0.01", "--density", "2700", "-"]
    r = subprocess.run(["sh", "-c", '"$0" -m derivation "$@" <&-', sys.executable, *measure], capture_output=True,
                       timeout=30)
    assert r.returncode == 2 and b"standard input is closed" in r.stderr
    r = subprocess.run([sys.executable, "-m", "derivation", *measure], input=b"\xe9\x00", capture_output=True,
                       timeout=30)
    assert r.returncode == 2 and b"not UTF-8" in r.stderr


def test_a_json_number_python_will_not_convert(tmp_path):
    big = tmp_path / "big.json"
    big.write_text('[{"g": 1, "eps": ' + "1" * 5000 + "}]", encoding="utf-8")
    assert "too many digits" in _refused(["calibrate", "--data", str(big), "--rho", "1e10"])


@pytest.mark.parametrize("inside", ["\x0b", "\x0c", "\x1c", "\x85", "\u2028", "\u2029"])
def test_tables_split_lines_at_newlines_only(tmp_path, inside):
    # a character str.splitlines() takes for a line end, inside a cell or after it, does not split the table
    from derivation.applications.fitting import parse_data

    d = parse_data(f"# drop tests{inside} of glass\ng,eps{inside}\n1,0.9\r\n2,0.85\r3,0.8{inside}\n")
    assert d.g.tolist() == [1.0, 2.0, 3.0] and d.lines == [3, 4, 5]


def test_an_output_name_at_the_file_name_limit(tmp_path):
    # the temporary file beside the target keeps its name within 255 bytes
    target = tmp_path / ("m" * 250 + ".py")
    out = io.StringIO()
    assert cli.main(["codegen", "-o", str(target)], out=out, err=io.StringIO()) == 0
    assert target.read_text(encoding="utf-8").startswith('"""') and len(list(tmp_path.iterdir())) == 1


@pytest.mark.parametrize("argv, words", [
    (["calibrate", "--eps", "0.5", "--g", "1e300", "--k", "1e300", "--model", "a=5/2,b=0"], ("--g", "--k")),
    (["coefficients", "--order", "5", "--exact", "--digits", "1000", "--model", "a=6,b=6"], ("--order", "--digits")),
    (["verify", "--A", "1e-6", "--rho", "6.3e11", "--g", "1e-300"], ("--g", "--rho")),
    (["coefficients", "--order", "1", "--digits", "400", "--model", "a=3,b=0", "--format", "json"], ("--digits",)),
])
def test_refused_by_a_check_before_the_work(argv, words):
    start = time.perf_counter()
    err = _refused(argv)
    assert time.perf_counter() - start < 10 and all(w in err for w in words), err


def test_outputs_checked_before_the_work(tmp_path):
    (tmp_path / "fig1_trajectory.png").mkdir()
    start = time.perf_counter()
    assert "is not a file" in _refused(["figures", "-o", str(tmp_path)])
    assert "longer than" in _refused(["codegen", "-o", str(tmp_path / ("m" * 300))])
    assert time.perf_counter() - start < 10


def test_an_unknown_matplotlib_backend_is_bad_input(tmp_path):
    data = tmp_path / "d.csv"
    data.write_text("g,eps\n1,0.9\n2,0.85\n3,0.8\n", encoding="utf-8")
    r = subprocess.run([sys.executable, "-m", "derivation", "calibrate", "--data", str(data), "--rho", "1e10",
                        "--plot", str(tmp_path / "p.png")], capture_output=True, text=True, timeout=60,
                       env={**__import__("os").environ, "MPLBACKEND": "nosuchbackend"})
    assert r.returncode == 2 and r.stderr.startswith("derivation: error: MPLBACKEND") and r.stderr.count("\n") == 1


@pytest.mark.slow
def test_ctrl_c_on_the_whole_process_group_prints_one_line(tmp_path):
    # a terminal's Ctrl-C reaches the workers of codegen --recompute too: they ignore it, the parent says so once
    import os
    import signal

    p = subprocess.Popen([sys.executable, "-m", "derivation", "codegen", "--recompute", "--model", "linear", "-o",
                          str(tmp_path / "m.py")], stderr=subprocess.PIPE, start_new_session=True,
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    # once its workers are running (Linux lists a process's children in /proc), not a fixed guess of seconds
    children = Path(f"/proc/{p.pid}/task/{p.pid}/children")
    start = time.monotonic()
    while time.monotonic() - start < 30 and not (children.exists() and children.read_text().split()):
        time.sleep(0.05)
    time.sleep(2.0)   # their signal handlers set
    os.killpg(p.pid, signal.SIGINT)
    err = p.communicate(timeout=60)[1].decode()
    assert p.returncode == 130 and err == "derivation: interrupted\n", err
    assert not (tmp_path / "m.py").exists()


@pytest.mark.parametrize("code", ["lammps", pytest.param("liggghts", marks=pytest.mark.slow),
                                  pytest.param("yade", marks=pytest.mark.slow)])
def test_a_snippet_is_blamed_for_itself_and_hopeless_runs_are_refused_at_once(code, tmp_path):
    # what is wrong with the snippet names the snippet, not the numbers typed; a step that moves the spheres by
    # less than their positions resolve (timestep 1e-300, or g = 2.5e-324) and a NUL byte are refused before a run
    dt = "O.dt = {}" if code == "yade" else "timestep {}"
    base = ["measure", "--for", code, "--radius", "0.01", "--density", "2700"]
    cases = {"no_placeholder": (f"{dt.format('1e-7')}\n", "1", "placeholder"),
             "no_timestep": ("# ...\n", "1", "timestep"),
             "tiny_step": (f"# ...\n{dt.format('1e-300')}\n", "1", "--g and the timestep"),
             "tiny_g": (f"# ...\n{dt.format('1e-7')}\n", "2.5e-324", "--g and the timestep"),
             "nul": (f"# ...\x00\n{dt.format('1e-7')}\n", "1", "NUL")}
    start = time.perf_counter()
    for name, (text, g, words) in cases.items():
        path = tmp_path / f"{name}.in"
        path.write_text(text, encoding="utf-8")
        err = _refused([*base, "--g", g, str(path)])
        assert words in err and "--radius=" not in err and "computed from" not in err, err
    assert time.perf_counter() - start < 20


def test_an_append_only_folder_is_written_in_place(tmp_path):
    # entries there can be made but never renamed or removed: a temporary file would stay for good
    folder = tmp_path / "kept"
    folder.mkdir()
    if subprocess.run(["chattr", "+a", str(folder)], capture_output=True).returncode != 0:
        pytest.skip("chattr +a needs root and a file system with attributes")
    try:
        for _ in range(2):  # a new file, then the same one again
            assert cli.main(["codegen", "-o", str(folder / "m.py")], out=io.StringIO(), err=io.StringIO()) == 0
        assert [p.name for p in folder.iterdir()] == ["m.py"]
        assert (folder / "m.py").read_text(encoding="utf-8").startswith('"""')
    finally:
        subprocess.run(["chattr", "-a", str(folder)], capture_output=True)
