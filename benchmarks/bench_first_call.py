"""Cold-process costs a new user meets first, against numpy's import measured in the same run.

- ``import numpy`` alone (the baseline);
- ``import derivation; derivation.epsilon(1.0, 1e-7, 2e14)`` (goal: at most 0.5 s beyond the baseline);
- ``derivation calibrate --eps 0.9 --g 1 --rho 6.3e11`` and ``--eps 0.1``, both criteria (goal: at most 1 s each);
- ``derivation codegen`` with default options (the shipped module).

Each is the best of five fresh processes.  Run:  python benchmarks/bench_first_call.py
"""

import subprocess
import sys
import time


def best(argv, n=5):
    times = []
    for _ in range(n):
        start = time.perf_counter()
        subprocess.run(argv, check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    return min(times)


def main():
    py = sys.executable
    base = best([py, "-c", "import numpy"])
    first = best([py, "-c", "import derivation; derivation.epsilon(1.0, 1e-7, 2e14)"])
    print(f"import numpy:                               {base:.3f} s")
    print(f"first derivation.epsilon in a cold process:  {first:.3f} s = numpy + {first - base:.3f} s (goal <= 0.5 s)")
    for eps, criterion in (("0.9", "xi"), ("0.1", "xi"), ("0.9", "force"), ("0.1", "force")):
        t = best([py, "-m", "derivation", "calibrate", "--eps", eps, "--g", "1", "--rho", "6.3e11", "--criterion",
                  criterion])
        print(f"cold CLI calibrate --eps {eps} --criterion {criterion:<5}: {t:.3f} s (goal <= 1 s)")
    t = best([py, "-m", "derivation", "codegen"])
    print(f"cold CLI codegen (default, shipped module):  {t:.3f} s")


if __name__ == "__main__":
    main()
