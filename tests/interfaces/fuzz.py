"""Strategies and the property of the command-line fuzzer, shared by ``tests/interfaces/test_fuzz.py`` and the
long run ``python tests/interfaces/fuzz.py N`` (which prints the figures docs/development.md reports).

The argument lists are built from the parser itself: every subcommand, every option it declares, its kind
(a flag, a choice, a value) and, for values, edge values chosen by what the option holds (an integer count,
a real number, a comma list, a model, a path).  Tables for ``calibrate --data`` are generated malformed and
well-formed alike.

The property is the contract of CONVENTIONS.md: exit status 0 or 2; on 2, exactly one line on standard error,
starting ``derivation: error:``; never a traceback or an internal error; no partial output file (a refused run
leaves a file it was to write absent, or unchanged); and a refusal within the time budget.

Requests that would be accepted and run long (``figures``, ``measure``, ``audit --measure``, a module computed
afresh by ``codegen``) always carry one value the command must refuse, so that what is measured there is the
refusal before the work.
"""

from __future__ import annotations

import argparse
import io
import json
import os
import sys
import time
from pathlib import Path

from hypothesis import strategies as st

from derivation.interfaces import cli

#: A refusal must come within this many seconds (the issue asks 2 s; the slack is for a loaded CI machine
#: running two test workers, and docs/development.md reports the largest time seen).
REFUSAL_BUDGET = 4.0
#: An accepted cheap request must finish within this many seconds.
ACCEPTED_BUDGET = 60.0

REALS = ["0", "-1", "1", "0.5", "2", "1e-6", "6.3e11", "1e308", "1e-320", "5e-324", "-0", "nan", "inf", "-inf",
         "1e400", "", " ", "1,,2", "0x10", "1_000", "abc", "1e", "--", "\u0661", "1\n2", "0.9,0.8", "3.2e7"]
COUNTS = ["1", "2", "3", "0", "-1", "61", "1e1", "2.5", "", "x", "99999999999999999999", "5\n"]
MODELS = ["viscoelastic", "tsuji", "hertz-dashpot", "linear", "hunt-crossley", "a=2,b=1", "a=1,b=1", "a=3/2,b=1/2",
          "a=0,b=0", "a=7,b=1", "a=1,b=-1", "a=1/1000,b=0", "a=1e1,b=0", "kelvin", "", "a=1\nb=2", "all",
          "a=2,b=1,c=3", "A=2,B=1"]
#: Options that hold counts (the others with values hold reals, lists of reals, models, paths or names).
COUNT_OPTIONS = {"--order", "--digits", "--order-force"}
PATH_OPTIONS = {"--output", "--plot", "--data", "snippet"}
#: Subcommands whose accepted requests run long: each case of these carries one value they must refuse.
HEAVY = {"figures", "measure", "audit"}
#: One value each option must refuse, for the heavy commands.
INVALID = {"--g": "-1", "--radius": "0", "--density": "nan", "--targets": "1.5", "--code": "fortran",
           "--output": "/proc/x", "--for": "fortran", "--format": "yaml"}


def _subparsers():
    p = cli.parser()
    sub = next(a for a in p._actions if isinstance(a, argparse._SubParsersAction))
    return sub.choices


def _options(subparser):
    """``[(flag, kind, choices)]`` of a subcommand: kind is flag, choice, count, model, path or real."""
    out = []
    for a in subparser._actions:
        if isinstance(a, argparse._HelpAction):
            continue
        flag = a.option_strings[-1] if a.option_strings else a.dest
        if a.nargs == 0:
            kind = "flag"
        elif a.choices:
            kind = "choice"
        elif flag in COUNT_OPTIONS:
            kind = "count"
        elif flag == "--model":
            kind = "model"
        elif flag in PATH_OPTIONS:
            kind = "path"
        else:
            kind = "real"
        out.append((flag, kind, tuple(a.choices or ())))
    return out


COMMANDS = {name: _options(sp) for name, sp in _subparsers().items()}


def _value(kind, choices, flag):
    if kind == "choice":
        return st.sampled_from(list(choices) + ["", "XI", "nope"])
    if kind == "count":
        return st.sampled_from(COUNTS)
    if kind == "model":
        return st.sampled_from(MODELS)
    if kind == "path":
        # special files (a FIFO, an endless device) and names at and past the file-name limit among them
        return st.sampled_from(["{tmp}/out.py" if flag == "--output" else "{tmp}/fit.png" if flag == "--plot"
                                else "{tmp}/table.csv", "{tmp}", "{missing}/x", "", "/dev/full", "/proc/x",
                                "{tmp}/existing", "{tmp}/table.json", "/dev/null", "{fifo}", "/dev/zero",
                                "{tmp}/" + "n" * 250 + ".py", "{tmp}/" + "n" * 300])
    return st.one_of(st.sampled_from(REALS), st.floats(allow_nan=True, allow_infinity=True).map(repr),
                     st.lists(st.sampled_from(REALS[:12]), min_size=1, max_size=3).map(",".join))


@st.composite
def argv(draw, command=None):
    """An argument list of one subcommand: a subset of its options, each with an edge value."""
    name = command or draw(st.sampled_from(sorted(COMMANDS)))
    options = COMMANDS[name]
    chosen = draw(st.lists(st.sampled_from(options), unique_by=lambda o: o[0], max_size=min(6, len(options))))
    args = [name]
    for flag, kind, choices in chosen:
        if kind == "flag":
            args.append(flag)
            continue
        value = draw(_value(kind, choices, flag))
        if flag.startswith("--"):
            args += [f"{flag}={value}"] if draw(st.booleans()) else [flag, value]
        else:
            args.append(value)
    if name in HEAVY or (name == "codegen" and len(args) > 1):
        # a heavy request: one value it must refuse, so that the refusal before the work is what is timed
        refusable = [f for f, _, _ in options if f in INVALID] or ["--format"]
        flag = draw(st.sampled_from(refusable))
        args += [flag, INVALID.get(flag, "yaml")] if name != "codegen" else ["--tol", "1e-20"]
    return args


#: Values a well-formed request may carry at the edges of what it accepts (the mutations mix them with ``REALS``).
NEAR_VALID = ["1e-300", "1e300", "5e-324", "1.7976931348623157e308", "0.9999999999999999", "1e-16", "4e-5", "0.999",
              "1e-3", "20", "19.99", "0.6", "1.5", "2.0000000000000004", "7e10,2e11", "0.01,1e-9", "1,1e300"]


def _bases():
    """The recorded command lines of the golden outputs (``tests/golden/cli/regenerate.py``): a well-formed
    request of every subcommand, each mutated by :func:`mutated`."""
    import importlib.util
    import shlex

    here = Path(__file__).resolve().parents[1]
    # loaded under its own name: tests/golden/regenerate.py is another module "regenerate" (test_codegen.py)
    spec = importlib.util.spec_from_file_location("golden_cli_commands", here / "golden" / "cli" / "regenerate.py")
    regenerate = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(regenerate)
    data = str(here.parent / "derivation" / "data" / "synthetic_steel.csv")
    out = []
    for line in regenerate.commands():
        args = shlex.split(line.format(data=data))
        if args and args[0] in COMMANDS and args[0] not in HEAVY:
            out.append(args)
    return out


BASES = _bases()


@st.composite
def mutated(draw):
    """A recorded well-formed command line with one to three changes: an option's value replaced by an edge
    value of its kind (or a near-valid one), an option dropped, or one added."""
    args = list(draw(st.sampled_from(BASES)))
    name = args[0]
    kinds = {flag: (kind, choices) for flag, kind, choices in COMMANDS[name]}
    for _ in range(draw(st.integers(1, 3))):
        valued = [i for i, a in enumerate(args[:-1]) if a in kinds and kinds[a][0] != "flag"]
        action = draw(st.sampled_from(["replace", "replace", "drop", "add"]))
        if action == "replace" and valued:
            i = draw(st.sampled_from(valued))
            kind, choices = kinds[args[i]]
            near = st.sampled_from(NEAR_VALID) if kind == "real" else _value(kind, choices, args[i])
            args[i + 1] = draw(st.one_of(near, _value(kind, choices, args[i])))
        elif action == "drop" and len(args) > 1:
            i = draw(st.integers(1, len(args) - 1))
            del args[i:i + (2 if args[i] in kinds and kinds[args[i]][0] != "flag" and i + 1 < len(args) else 1)]
        else:
            flag, kind, choices = draw(st.sampled_from(COMMANDS[name]))
            args += [flag] if kind == "flag" else [flag, draw(_value(kind, choices, flag))]
    if name == "codegen" and len(args) > 1 and args[1:] not in (["--target", "c"], ["--model", "tsuji"],
                                                                   ["--model", "hunt-crossley"]):
        args += ["--tol", "1e-20"]  # a module computed afresh takes minutes: what is timed is the refusal
    if name == "verify" and any(a.startswith("a=") for a in args):
        args += ["--order", "12"]  # the members' direct integrations stay within the accepted budget
    return args


@st.composite
def table(draw):
    """The text of a data table for ``calibrate --data``: CSV or JSON, often malformed."""
    cells = st.one_of(st.sampled_from(["0.9", "1", "0.5", "0", "-1", "nan", "inf", "1e-320", "1e300", "", "x",
                                       "0.95", "2", "\ufeff", '"1"', "1,2", "true"]),
                      st.floats().map(repr), st.text(max_size=8))
    if draw(st.booleans()):
        header = draw(st.sampled_from(["g,eps", "g,eps,sigma", "\ufeffg,eps", "G, EPS", "g,g", "eps", "", "# c"]))
        rows = draw(st.lists(st.lists(cells, min_size=1, max_size=4).map(",".join), max_size=6))
        # every line end a table may have (\n, \r\n, \r), and the other characters str.splitlines() would split at
        # inside lines, comments and cells
        end = draw(st.sampled_from(["\n", "\r\n", "\r"]))
        odd = st.sampled_from(["", "", "\x0b", "\x0c", "\x1c", "\x1d", "\x1e", "\x85", "\u2028", "\u2029"])
        lines = [header + draw(odd), *(r + draw(odd) for r in rows)]
        if draw(st.booleans()):
            lines.insert(draw(st.integers(0, len(lines))), "# note" + draw(odd) + " here")
        return end.join(lines) + draw(st.sampled_from(["", end]))
    point = st.dictionaries(st.sampled_from(["g", "eps", "sigma", "x"]),
                            st.one_of(st.floats(), st.booleans(), st.none(), st.text(max_size=4),
                                      st.integers(), st.lists(st.integers(), max_size=2)), max_size=4)
    doc = draw(st.one_of(st.lists(point, max_size=5), point, st.integers(), st.text(max_size=10)))
    text = json.dumps(doc)
    return ("[" * draw(st.integers(0, 3))) + text if draw(st.integers(0, 9)) == 0 else text


@st.composite
def snippet(draw):
    """A DEM snippet for ``measure`` with at least one defect it must be refused for before any run: no
    placeholder or two, no timestep or one that moves the spheres by less than their positions resolve, a NUL
    byte; the rest drawn from what a snippet holds."""
    code = draw(st.sampled_from(["lammps", "liggghts", "yade"]))
    step = "O.dt = {}" if code == "yade" else "timestep {}"
    defect = draw(st.sampled_from(["placeholder", "two placeholders", "timestep", "tiny timestep", "nul"]))
    dt = draw(st.sampled_from(["1e-300", "5e-324", "1e-200"])) if defect == "tiny timestep" else \
        draw(st.sampled_from(["1e-7", "2e-8", "1e-6"]))
    lines = ["# ..."] if defect != "placeholder" else []
    lines += ["# ..."] if defect == "two placeholders" else []
    lines += [step.format(dt)] if defect != "timestep" else []
    lines += draw(st.lists(st.sampled_from(["units si", "atom_style sphere", "pair_style granular", "# note",
                                            "O.engines = []", ""]), max_size=3))
    lines = draw(st.permutations(lines))
    text = "\n".join(lines) + "\n"
    if defect == "nul":
        at = draw(st.integers(0, len(text)))
        text = text[:at] + "\x00" + text[at:]
    return code, text


@st.composite
def large_table(draw):
    """A CSV or JSON table of 50,000 to 200,000 rows with one bad row near its end: refused within the budget."""
    rows = draw(st.integers(50_000, 200_000))
    bad = draw(st.sampled_from(["1.0,abc", "1.0,", "-1,0.5", "1.0,1.5", "nan,0.5", "1,2,3"]))
    where = rows - draw(st.integers(0, 5))
    if draw(st.booleans()):
        body = [f"{0.1 + i * 1e-6:.6f},{0.9 - i * 1e-7:.7f}" for i in range(rows)]
        body[where - 1] = bad
        return "csv", "g,eps\n" + "\n".join(body) + "\n"
    points = [{"g": 0.1 + i * 1e-6, "eps": 0.9} for i in range(rows)]
    g, _, e = bad.partition(",")
    points[where - 1] = {"g": g, "eps": e or None}
    return "json", json.dumps(points)


def prepare(args, folder, data=None):
    """Substitute the placeholders of ``args`` with paths in ``folder`` (a fresh temporary folder) and write the
    files they refer to; returns the argument list and ``{path: bytes or None}`` of the output files before."""
    os.makedirs(os.path.join(folder, "sub"), exist_ok=True)
    with open(os.path.join(folder, "existing"), "w") as fh:
        fh.write("old contents\n")
    good = "g,eps\n0.5,0.95\n1,0.93\n2,0.9\n4,0.87\n"
    with open(os.path.join(folder, "table.csv"), "w", encoding="utf-8") as fh:
        fh.write(good if data is None else data)
    with open(os.path.join(folder, "table.json"), "w", encoding="utf-8") as fh:
        fh.write(json.dumps([{"g": 1, "eps": 0.9}, {"g": 2, "eps": 0.88}]) if data is None else data)
    fifo = os.path.join(folder, "fifo")
    if any("{fifo}" in a for a in args) and not os.path.exists(fifo):
        os.mkfifo(fifo)  # nothing ever writes or reads it: a reader or writer that opens it blocks
    out = [a.replace("{tmp}", os.path.join(folder, "sub")).replace("{missing}", os.path.join(folder, "missing"))
           .replace("{fifo}", fifo) for a in args]
    out = [a.replace(os.path.join(folder, "sub", "existing"), os.path.join(folder, "existing"))
           .replace(os.path.join(folder, "sub", "table"), os.path.join(folder, "table")) for a in out]
    before = {}
    for a in out:
        path = a.split("=", 1)[1] if a.startswith("--") and "=" in a else a
        if path.startswith(folder) and not os.path.isdir(path) and path != fifo:
            before[path] = Path(path).read_bytes() if os.path.exists(path) else None
    return out, before


def check(args, before, keep_stderr=False):
    """Run the command line in-process on ``args`` and assert the contract; returns ``(status, seconds)``, or
    ``(status, standard error)`` with ``keep_stderr``."""
    out, err = io.StringIO(), io.StringIO()
    start = time.perf_counter()
    status = cli.main(args, out=out, err=err)
    seconds = time.perf_counter() - start
    text = err.getvalue()
    where = f"derivation {' '.join(repr(a) if not a.isprintable() or ' ' in a else a for a in args)}"
    assert status in (0, 2), f"{where}: exit {status}: {text}"
    assert "Traceback" not in text and "internal error" not in text, f"{where}: {text}"
    if status == 2:
        assert text.count("\n") == 1 and text.startswith("derivation: error: "), f"{where}: {text!r}"
        assert seconds < REFUSAL_BUDGET, f"{where}: refused after {seconds:.1f} s"
        for path, old in before.items():  # a refused run leaves no partial file and changes none
            now = Path(path).read_bytes() if os.path.exists(path) else None
            assert now == old, f"{where}: {path} changed by a refused run"
    else:
        assert text == "", f"{where}: exit 0 with {text!r} on standard error"
        assert seconds < ACCEPTED_BUDGET, f"{where}: took {seconds:.1f} s"
    return (status, text) if keep_stderr else (status, seconds)


def long_run(n, seed=0):  # pragma: no cover - the figures of docs/development.md: python tests/interfaces/fuzz.py 3000
    """Run ``n`` cases (command lines and tables), print each case that broke the contract and the figures."""
    import tempfile

    from hypothesis import HealthCheck, given, settings
    from hypothesis import seed as seeded

    stats = {"cases": 0, "exit 0": 0, "exit 2": 0, "broken": 0, "max refusal s": 0.0, "max accepted s": 0.0}
    broken = []

    @settings(max_examples=n, deadline=None, database=None, derandomize=seed == 0,
              suppress_health_check=list(HealthCheck))
    @given(args=st.one_of(argv(), mutated(), mutated()), data=st.one_of(st.none(), table()))
    def case(args, data):
        with tempfile.TemporaryDirectory() as folder:
            a, before = prepare(args, folder, data)
            try:
                status, seconds = check(a, before)
            except AssertionError as exc:  # kept and counted, so that one run reports them all
                stats["cases"] += 1
                stats["broken"] += 1
                broken.append({"args": args, "data": data, "why": str(exc)[:300]})
                print(json.dumps(broken[-1]), flush=True)
                return
        stats["cases"] += 1
        stats[f"exit {status}"] += 1
        key = "max refusal s" if status == 2 else "max accepted s"
        stats[key] = max(stats[key], round(seconds, 2))

    start = time.perf_counter()
    (seeded(seed)(case) if seed else case)()
    stats["seconds"] = round(time.perf_counter() - start)
    print(json.dumps(stats))
    return stats, broken


if __name__ == "__main__":  # pragma: no cover
    sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
    # python tests/interfaces/fuzz.py N [SEED]: N cases, the fixed sequence (SEED 0) or a random one from SEED
    long_run(int(sys.argv[1]) if len(sys.argv) > 1 else 3000, int(sys.argv[2]) if len(sys.argv) > 2 else 0)
