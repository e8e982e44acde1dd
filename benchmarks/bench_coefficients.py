"""Benchmark of stages 2-3: C_1..C_K and T_1..T_K to D digits.

Measures, in one run:
1. cold CLI calls (interpreter start included), best of three:
   ``derivation coefficients --order 20 --digits 50`` (goal <= 10 s) and
   ``--order 8 --digits 30`` (goal <= 2 s);
2. each in a fresh process (import excluded), the growth of the time with K at D = 50 and with D at K = 20
   (each call includes the confirming second run at higher precision).

Run:  python benchmarks/bench_coefficients.py
"""

import math
import subprocess
import sys
import time


def cli_seconds(K, D, repeat=3):
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        subprocess.run([sys.executable, "-m", "derivation", "coefficients", "--order", str(K), "--digits", str(D)],
                       check=True, capture_output=True)
        best = min(best, time.perf_counter() - t)
    return best


def seconds(K, D):
    """One computation in a fresh process (import excluded): the library caches results and tables, so a second
    call in the same process (K = 20, D = 50 of both series) would time a cache hit."""
    code = ("import time\nfrom derivation.stages.coefficients import coefficients\nt = time.perf_counter()\n"
            f"coefficients({K}, {D})\nprint(time.perf_counter() - t)")
    run = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True)
    return float(run.stdout)


def slope(xs, ys):
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly, strict=True)) / sum((a - mx) ** 2 for a in lx)


def main():
    print(f"cold CLI, K = 20, D = 50: {cli_seconds(20, 50):.2f} s (goal <= 10 s)")
    print(f"cold CLI, K = 8,  D = 30: {cli_seconds(8, 30):.2f} s (goal <= 2 s)")
    Ks = [5, 10, 20, 30, 40]
    tk = [seconds(K, 50) for K in Ks]
    for K, t in zip(Ks, tk, strict=True):
        print(f"  K = {K:2d}, D = 50: {t:7.2f} s")
    print(f"  time ~ K^{slope(Ks[1:], tk[1:]):.1f} at D = 50")
    Ds = [20, 50, 100, 200]
    td = [seconds(20, D) for D in Ds]
    for D, t in zip(Ds, td, strict=True):
        print(f"  K = 20, D = {D:3d}: {t:7.2f} s")
    print(f"  time ~ D^{slope(Ds, td):.1f} at K = 20")


if __name__ == "__main__":
    main()
