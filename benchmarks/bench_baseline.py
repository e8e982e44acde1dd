"""The viscoelastic path (and one other model's) against a baseline revision, in the same run.

The target of a change that is not about speed: no case more than 5 % slower than the revision before it.

The baseline revision is exported with ``git archive`` into a temporary folder; every measurement runs
in a fresh subprocess with ``PYTHONPATH`` on one tree or the other, the two trees alternating, and the
best of several runs is kept for each:

1. the series engine to Theta^50 (stage 1), in process;
2. ``coefficients(30, 50)`` (every stage, two confirming runs), in process;
3. the cold first ``derivation.epsilon`` and the cold commands ``derivation --help``, ``derivation calibrate``
   and ``derivation coefficients --order 20 --digits 50``;
4. the shipped module of the paper's law: ``epsilon(g, A, rho)`` on 10^7 doubles, both criteria, and
   ``collision_time``.

Run:  python benchmarks/bench_baseline.py [REV [REPEAT]]   (default REV: 3ad705b; REPEAT 3).  Pass the revision
before the change measured.  With ``PYTHONDONTWRITEBYTECODE`` set every cold start compiles the sources it
imports; the figures differ with and without it.
"""

import json
import os
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

CASES = {
    "series to Theta^50": """
import time
from fractions import Fraction
import derivation.stages.series as s
t = time.perf_counter(); s.eta_terms(50); s.x_terms(50); print(time.perf_counter() - t)
""",
    "coefficients(30, 50)": """
import time
from derivation.stages.coefficients import coefficients
t = time.perf_counter(); coefficients(30, 50); print(time.perf_counter() - t)
""",
    "expansion(20, 30, tsuji, force)": """
import time
from derivation.model import model_from
from derivation.stages.coefficients import expansion
tsuji = model_from("tsuji")
t = time.perf_counter(); expansion(20, 30, "force", tsuji); print(time.perf_counter() - t)
""",
    "cold first derivation.epsilon": """
import subprocess, sys, time
t = time.perf_counter()
subprocess.run([sys.executable, "-c", "import derivation; derivation.epsilon(1.0, 1e-6, 6.3e11)"], check=True)
print(time.perf_counter() - t)
""",
    "cold CLI --help": """
import subprocess, sys, time
t = time.perf_counter()
subprocess.run([sys.executable, "-m", "derivation", "--help"], check=True, capture_output=True)
print(time.perf_counter() - t)
""",
    "cold CLI calibrate --eps 0.9 --g 1 --rho 6.3e11": """
import subprocess, sys, time
t = time.perf_counter()
subprocess.run([sys.executable, "-m", "derivation", "calibrate", "--eps", "0.9", "--g", "1", "--rho", "6.3e11"],
               check=True, capture_output=True)
print(time.perf_counter() - t)
""",
    "cold CLI coefficients --order 20 --digits 50": """
import subprocess, sys, time
t = time.perf_counter()
subprocess.run([sys.executable, "-m", "derivation", "coefficients", "--order", "20", "--digits", "50"], check=True,
               capture_output=True)
print(time.perf_counter() - t)
""",
}

MODULE = """
import json, time
import numpy as np
from derivation.codegen import default_module
m = default_module()
g = np.random.default_rng(0).uniform(0.01, 10.0, 10**7)
A, rho = 1e-6, 6.3e11
def best(f, n=5):
    out = []
    for _ in range(n):
        s = time.perf_counter(); f(); out.append(time.perf_counter() - s)
    return min(out)
m.epsilon(g[:1000], A, rho)
print(json.dumps({"epsilon xi, 1e7": best(lambda: m.epsilon(g, A, rho)),
                  "epsilon force, 1e7": best(lambda: m.epsilon(g, A, rho, criterion="force")),
                  "collision_time xi, 1e7": best(lambda: m.collision_time(g, A, rho), 3)}))
"""


def export(rev, where):
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", rev], check=True, capture_output=True).stdout
    path = Path(where) / "tree.tar"
    path.write_bytes(archive)
    with tarfile.open(path) as tar:
        tar.extractall(where, filter="data")
    return Path(where)


def run(tree, code, *args):
    env = dict(os.environ, PYTHONPATH=str(tree))
    r = subprocess.run([sys.executable, "-c", code, *args], check=True, capture_output=True, text=True, env=env,
                       cwd=tree)
    return r.stdout.strip().splitlines()[-1]


def main(rev="3ad705b", repeat=3):
    with tempfile.TemporaryDirectory() as tmp:
        old = export(rev, tmp)
        trees = {"baseline": old, "now": ROOT}
        best = {name: {} for name in trees}
        for _ in range(repeat):
            for name, tree in trees.items():
                for case, code in CASES.items():
                    value = float(run(tree, code))
                    best[name][case] = min(best[name].get(case, float("inf")), value)
                for case, value in json.loads(run(tree, MODULE)).items():
                    best[name][case] = min(best[name].get(case, float("inf")), value)
    print(f"baseline {rev} against the working tree (best of {repeat}, alternating):")
    for case in best["now"]:
        a, b = best["baseline"][case], best["now"][case]
        print(f"  {case:45s} baseline {a:8.3f} s   now {b:8.3f} s   ratio {b / a:5.2f}")


if __name__ == "__main__":
    main(*sys.argv[1:2], *(int(x) for x in sys.argv[2:3]))
