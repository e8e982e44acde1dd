"""Benchmark of ``calibrate --data``: the cold command on 20 points (interpreter start included), best of five.

Goal: one model <= 2 s.  Also ``--model all`` (every named model and criterion) and ``--plot``.

Run:  python benchmarks/bench_fit.py
"""

import subprocess
import sys
import time
from pathlib import Path

DATA = Path(__file__).resolve().parents[1] / "derivation" / "data" / "synthetic_steel.csv"


def cold(*args, repeat=5):
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        subprocess.run([sys.executable, "-m", "derivation", "calibrate", "--data", str(DATA), "--rho", "1e10", *args],
                       check=True, capture_output=True)
        best = min(best, time.perf_counter() - t)
    return best


def main():
    print(f"cold CLI, 20 points, one model:         {cold():.2f} s (goal <= 2 s)")
    print(f"cold CLI, 20 points, --model all:       {cold('--model', 'all'):.2f} s")
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        print(f"cold CLI, 20 points, --model all --plot: {cold('--model', 'all', '--plot', str(Path(tmp) / 'f.png'), repeat=3):.2f} s")


if __name__ == "__main__":
    main()
