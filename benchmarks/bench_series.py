"""Benchmark of stage 1: the series engine against the naive sympy route.

Measures, in one run:
1. the engine for every term up to Theta^50 (all powers of alpha), in process;
2. the cold command ``derivation series --order 50 --format json`` (interpreter
   start included), best of three;
3. the naive route (undetermined coefficients with sympy.series and
   sympy.solve, ``derivation.stages.naive``) at increasing orders until one takes
   more than a minute; the highest order reached within a minute, and the
   engine at that same order (fresh process state: cache cleared).

Run:  python benchmarks/bench_series.py
"""

import subprocess
import sys
import time
from fractions import Fraction

import derivation.stages.series as series
from derivation.stages.naive import naive_eta_terms


def engine_seconds(order, repeat=3):
    best = float("inf")
    for _ in range(repeat):
        series._CACHE.update(max_power=Fraction(0), coefficients={})
        t = time.perf_counter()
        series.eta_terms(order)
        series.x_terms(order)
        best = min(best, time.perf_counter() - t)
    return best


def cli_seconds(order, repeat=3):
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        subprocess.run([sys.executable, "-m", "derivation", "series", "--order", str(order), "--format", "json"],
                       check=True, capture_output=True)
        best = min(best, time.perf_counter() - t)
    return best


def main(budget=60.0):
    e50 = engine_seconds(50)
    c50 = cli_seconds(50)
    n_terms = len(series.eta_terms(50)) + len(series.x_terms(50))
    print(f"engine, order 50 ({n_terms} terms of eta and x): {e50:.3f} s")
    print(f"cold CLI 'derivation series --order 50 --format json': {c50:.3f} s (goal <= 1 s)")
    order, reached, naive_time = Fraction(2), None, None
    while True:
        t = time.perf_counter()
        naive_eta_terms(order)
        dt = time.perf_counter() - t
        print(f"  naive sympy, order {order}: {dt:.2f} s")
        if dt > budget:
            break
        reached, naive_time = order, dt
        order += Fraction(1, 2) if order < 8 else 1
    e = engine_seconds(reached)
    print(f"highest order the naive route reaches within {budget:.0f} s: {reached} ({naive_time:.2f} s)")
    print(f"engine at order {reached}: {e * 1e3:.2f} ms; ratio naive / engine = {naive_time / e:.0f}")


if __name__ == "__main__":
    main()
