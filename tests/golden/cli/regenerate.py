"""Record the output of a fixed set of command lines: ``python tests/golden/cli/regenerate.py``.

Every subcommand, every named model and ``a=P,b=Q``, both criteria, text and JSON (LaTeX where a
subcommand has it), and a few refusals.  Each case is one file named for its command line (:func:`file_name`): the command line, the exit
status, then standard output and standard error as the command line wrote them.  ``tests/interfaces/test_cli_golden.py``
runs the same commands and compares byte for byte, so that a change of the library's structure that changes
what a user sees fails.  Review the diff before committing new files.
"""

import io
import os
import re
import shlex
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = Path(__file__).resolve().parents[2]
#: relative to ROOT, where the commands run (the outputs name the file)
DATA = "derivation/data/synthetic_steel.csv"

MODELS = ("viscoelastic", "tsuji", "hertz-dashpot", "linear", "hunt-crossley", "a=2,b=1/3")
STEEL = "--young 2e11 --poisson 0.3 --radius 0.01 --density 7800"


def commands():
    """The command lines (strings, ``{data}`` stands for the shipped example table)."""
    c = []
    for fmt in ("text", "json", "latex"):
        c += [f"series --order 5.5 --format {fmt}", f"series --order 5 --criterion force --format {fmt}",
              f"coefficients --order 5 --digits 20 --format {fmt}",
              f"coefficients --order 3 --digits 15 --exact --format {fmt}",
              f"coefficients --order 4 --digits 15 --criterion force --format {fmt}",
              f"coefficients --order 4 --digits 12 --criterion force --exact --format {fmt}"]
    for model in MODELS[1:]:
        for crit in ("xi", "force"):
            for fmt in ("text", "json", "latex"):
                c.append(f"series --order 4 --model {model} --criterion {crit} --format {fmt}")
                c.append(f"coefficients --order 4 --digits 15 --model {model} --criterion {crit} --format {fmt}")
    for crit in ("xi", "force"):
        for fmt in ("text", "json"):
            c.append(f"verify --A 1e-6 --rho 6.3e11 --g 0.1,1,10 --order 20 --criterion {crit} --format {fmt}")
            c.append(f"calibrate --eps 0.9 --g 1 --rho 6.3e11 --at 0.1,10 --criterion {crit} --format {fmt}")
            c.append(f"calibrate --eps 0.85 --g 2 {STEEL} --criterion {crit} --format {fmt}")
            c.append(f"calibrate --eps 0.85 --g 2 {STEEL} --wall --criterion {crit} --format {fmt}")
            c.append(f"calibrate --data {{data}} --rho 1.37e10 --criterion {crit} --format {fmt}")
            for model, extra in (("tsuji", "--c 30 --k 1e5"), ("hertz-dashpot", "--c 3000 --k 1e9 --g 0.5,2"),
                                 ("linear", "--c 50 --k 1e5"), ("hunt-crossley", "--c 0.2 --k 1 --g 0.3,1"),
                                 ("a=2,b=1/3", "--c 0.5 --k 2 --g 1")):
                c.append(f"verify --model {model} {extra} --order 12 --criterion {crit} --format {fmt}")
            for model, extra in (("tsuji", "--k 1e5"), ("hertz-dashpot", "--g 1 --k 1e9 --at 0.5,2"),
                                 ("linear", "--k 1e5"), ("hunt-crossley", "--g 1 --k 1"),
                                 ("a=2,b=1/3", "--g 1 --k 2")):
                c.append(f"calibrate --model {model} --eps 0.8 {extra} --criterion {crit} --format {fmt}")
    for fmt in ("text", "json"):
        c.append(f"calibrate --data {{data}} --rho 1.37e10 --model all --format {fmt}")
        c.append(f"calibrate --data {{data}} --rho 1.37e10 --model tsuji --format {fmt}")
        for code in ("lammps", "mercurydpm", "yade"):
            c.append(f"calibrate --eps 0.85 --g 2 {STEEL} --for {code} --format {fmt}")
            c.append(f"calibrate --eps 0.85 --g 2 {STEEL} --for {code} --wall --friction 0.4 --format {fmt}")
            c.append(f"calibrate --eps 0.8,0.85,0.9 --g 2 --young 2e11,7e10 --poisson 0.3,0.33 --radius 0.01,0.02 "
                     f"--density 7800,2700 --for {code} --format {fmt}")
            c.append(f"calibrate --model tsuji --eps 0.5 --k 1e5 --for {code} --format {fmt}")
            c.append(f"calibrate --model hertz-dashpot --eps 0.5 --k 1e9 --g 1 --criterion force --for {code} "
                     f"--format {fmt}")
    # adhesive contacts (100 um aluminium spheres): the damping, g_sticking and the snippets
    powder = "--young 7e10 --poisson 0.3 --radius 5e-5 --density 2700"
    for fmt in ("text", "json"):
        c.append(f"calibrate --eps 0.8 --g 0.05 {powder} --adhesion dmt --surface-energy 0.05 --at 0.001,1 "
                 f"--format {fmt}")
        c.append(f"calibrate --eps 0.8 --g 0.05 {powder} --adhesion sjkr2 --cohesion-energy-density 3e8 --model tsuji "
                 f"--wall --format {fmt}")
        c.append(f"calibrate --eps 0.8 --g 0.05 {powder} --adhesion dmt --surface-energy 0.05 --for lammps "
                 f"--format {fmt}")
        c.append(f"calibrate --eps 0.8 --g 0.05 {powder} --adhesion jkr --surface-energy 0.05 --for lammps "
                 f"--format {fmt}")
        c.append(f"calibrate --eps 0.8 --g 0.05 {powder} --adhesion sjkr --cohesion-energy-density 3e8 --model tsuji "
                 f"--for liggghts --format {fmt}")
    c += ["codegen", "codegen --target c", "codegen --model tsuji", "codegen --model hunt-crossley"]
    c += ["series --order 1e1", "series --order 5 --model kelvin", "coefficients --order 0",
          "coefficients --order 3 --digits 5000", "coefficients --order 3 --model tsuji --exact",
          "verify --A -1 --rho 6.3e11", "verify --A 1e-6", "calibrate --eps 1.5 --g 1 --rho 1e10",
          "calibrate --eps 0.9 --rho 1e10", "calibrate --model tsuji --eps 0.9 --rho 1e10",
          "codegen --model tsuji --target c", "codegen --u-max 9", "calibrate --data /nonexistent.csv --rho 1",
          "figures -o ''", "--version"]
    # the versions and codes the snippets are written for
    for fmt in ("text", "json"):
        c += [f"calibrate --eps 0.85 --g 2 {STEEL} --for yade@2024.02a --format {fmt}",
              f"calibrate --model tsuji --eps 0.6 --g 2 {STEEL} --criterion force --for yade --format {fmt}",
              f"calibrate --model tsuji --eps 0.6,0.7,0.8 --g 2 --young 2e11,7e10 --poisson 0.3,0.33 --radius 0.01,0.02 "
              f"--density 7800,2700 --criterion force --for yade --format {fmt}"]
        for crit in ("xi", "force"):
            c.append(f"calibrate --model tsuji --eps 0.6 --g 2 {STEEL} --criterion {crit} --for liggghts --format {fmt}")
    # the linear law (hooke) in LAMMPS and LIGGGHTS, and LIGGGHTS's walls
    for code in ("lammps", "liggghts"):
        for crit in ("xi", "force"):
            c.append(f"calibrate --model linear --eps 0.6,0.7,0.8,0.65,0.75 --g 2 --young 2e11,7e10 --poisson 0.3,0.33 "
                     f"--radius 0.01,0.02 --density 7800,2700 --criterion {crit} --wall --friction 0.3 --for {code}")
    # Kratos DEM: the Tsuji law with the force clipped (one material, a wall, two materials), and what it refuses
    for fmt in ("text", "json"):
        c += [f"calibrate --model tsuji --eps 0.6 --g 2 {STEEL} --criterion force --for kratos --format {fmt}",
              f"calibrate --model tsuji --eps 0.6,0.7,0.8,0.65,0.75 --g 2 --young 2e11,7e10 --poisson 0.3,0.33 "
              f"--radius 0.01,0.02 --density 7800,2700 --criterion force --wall --friction 0.3 --for kratos "
              f"--format {fmt}"]
    c += [f"calibrate --eps 0.6 --g 2 {STEEL} --for kratos", f"calibrate --model tsuji --eps 0.6 --g 2 {STEEL} --for kratos"]
    c += [f"calibrate --model tsuji --eps 0.6 --g 2 {STEEL} --wall --for liggghts",
          f"calibrate --model linear --eps 0.6 --g 2 {STEEL} --for liggghts --format json",
          f"calibrate --eps 0.6 --g 2 {STEEL} --for liggghts"]
    return c


def argv(command):
    return [a.replace("{data}", str(DATA)) for a in shlex.split(command)]


def run(command):
    """The recorded text of one command line, run in-process."""
    from derivation.interfaces import cli

    out, err = io.StringIO(), io.StringIO()
    here = os.getcwd()
    os.chdir(ROOT)
    try:
        code = cli.main(argv(command), out=out, err=err)
    except SystemExit as exc:  # argparse's --version before the refactor
        code = exc.code
    finally:
        os.chdir(here)
    return f"$ derivation {command}\n# exit {code}\n# stdout\n{out.getvalue()}# stderr\n{err.getvalue()}"


def file_name(command):
    """The file a command line is recorded in, named for what it runs: ``calibrate_eps-0.9_g-1_rho-6.3e11.txt``."""
    words = [w.lstrip("-") or "-" for w in argv(command.replace("{data}", "data"))] or ["none"]
    slug = "_".join(re.sub(r"[^A-Za-z0-9.,=+@-]+", "-", w).strip("-") or "empty" for w in words)
    return slug[:180] + ".txt"


def cases():
    """``{file name: command line}``; a name used twice (two lines that differ only in punctuation) gets a suffix."""
    out = {}
    for command in commands():
        name = file_name(command)
        stem, n = name[:-4], 2
        while name in out:
            name, n = f"{stem}_{n}.txt", n + 1
        out[name] = command
    return out


if __name__ == "__main__":
    only = set(sys.argv[1:])
    for name, command in cases().items():
        if only and name not in only:
            continue
        (HERE / name).write_text(run(command), encoding="utf-8")
        print(name, command, flush=True)
