"""Benchmark of the generated module: epsilon(g, A, rho) on 10^7 doubles against numpy's g ** 0.2.

In one run: the default module is generated to a temporary file and timed in a
subprocess in which ``derivation`` cannot be imported (best of seven):
``g ** 0.2`` alone, ``epsilon(g, A, rho)`` with the default threads and with
``THREADS = 1``, and ``collision_time``; then the cost per value of direct
integration with scipy's ``solve_ivp`` (``derivation.arbiter.integration.collide``).
Goal: epsilon <= 2x g ** 0.2 (1.5x stretch); the criterion force at most 1.5x g ** 0.2 and 1.1x the xi path.

Run:  python benchmarks/bench_codegen.py
"""

import json
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

from derivation.arbiter.integration import collide
from derivation.codegen import generate

SCRIPT = """
import sys
sys.modules["derivation"] = None
import importlib.util, json, time
import numpy as np
spec = importlib.util.spec_from_file_location("m", sys.argv[1]); m = importlib.util.module_from_spec(spec)
spec.loader.exec_module(m)
g = np.random.default_rng(0).uniform(0.01, 10.0, 10**7)
A, rho = 1e-6, 6.3e11          # steel-like: u <= 0.12
def best(f, n=7):
    t = []
    for _ in range(n):
        s = time.perf_counter(); f(); t.append(time.perf_counter() - s)
    return min(t)
m.epsilon(g[:1000], A, rho)
out = {"pow": best(lambda: g ** 0.2), "epsilon": best(lambda: m.epsilon(g, A, rho))}
out["force"] = best(lambda: m.epsilon(g, A, rho, criterion="force"))
m.THREADS = 1
out["epsilon_1_thread"] = best(lambda: m.epsilon(g, A, rho))
out["force_1_thread"] = best(lambda: m.epsilon(g, A, rho, criterion="force"))
m.THREADS = None
out["collision_time"] = best(lambda: m.collision_time(g, A, rho), 3)
out["pow_again"] = best(lambda: g ** 0.2)
print(json.dumps(out))
"""


def main():
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "restitution.py"
        path.write_text(generate("python"))
        r = subprocess.run([sys.executable, "-c", textwrap.dedent(SCRIPT), str(path)], capture_output=True, text=True,
                           check=True)
    t = json.loads(r.stdout)
    base = min(t["pow"], t["pow_again"])
    print(f"g ** 0.2 on 1e7 doubles: {base * 1e3:.1f} ms")
    print(f"epsilon(g, A, rho), default threads: {t['epsilon'] * 1e3:.1f} ms = {t['epsilon'] / base:.2f} x g**0.2 "
          "(goal <= 2, stretch 1.5)")
    print(f"epsilon(g, A, rho), THREADS = 1:     {t['epsilon_1_thread'] * 1e3:.1f} ms = "
          f"{t['epsilon_1_thread'] / base:.2f} x g**0.2")
    print(f"criterion force, default threads:    {t['force'] * 1e3:.1f} ms = {t['force'] / base:.2f} x g**0.2, "
          f"{t['force'] / t['epsilon']:.2f} x the xi path (goal <= 1.5 x g**0.2, <= 1.1 x xi)")
    print(f"criterion force, THREADS = 1:        {t['force_1_thread'] * 1e3:.1f} ms = "
          f"{t['force_1_thread'] / base:.2f} x g**0.2, {t['force_1_thread'] / t['epsilon_1_thread']:.2f} x the xi path")
    print(f"collision_time(g, A, rho):           {t['collision_time'] * 1e3:.1f} ms = "
          f"{t['collision_time'] / base:.2f} x g**0.2")
    n = 40
    s = time.perf_counter()
    for i in range(n):
        collide(0.5 + i * 0.2, 1e-6, 6.3e11)
    per = (time.perf_counter() - s) / n
    print(f"direct integration (solve_ivp, DOP853): {per * 1e3:.2f} ms per collision; generated module "
          f"{t['epsilon'] / 1e7 * 1e9:.1f} ns per value: speed-up {per / (t['epsilon'] / 1e7):.2e}")


if __name__ == "__main__":
    main()
