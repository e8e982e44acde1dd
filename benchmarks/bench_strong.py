"""The strong-damping pieces of the shipped modules against their series pieces (target: at most 2x).

``epsilon_u`` and ``collision_time_u`` of every shipped module on 10^6 values of u drawn in the series range and
in the strong-damping range (log-uniform from the end of the series to 1000), best of 5, in one process.

Run:  python benchmarks/bench_strong.py
"""

import time

import numpy as np

from derivation.codegen import model_module, shipped_models
from derivation.model import model_from


def best(f, n=5):
    out = []
    for _ in range(n):
        s = time.perf_counter()
        f()
        out.append(time.perf_counter() - s)
    return min(out)


def main(n=10**6):
    rng = np.random.default_rng(0)
    print(f"{'module, criterion':32s} {'series':>9s} {'strong':>9s} {'ratio':>6s}   (epsilon_u, then collision_time_u; {n} values)")
    for name in shipped_models():
        m = model_module(model_from(name))
        for criterion in m.CRITERIA:
            top = m.SERIES_RANGES[criterion]
            weak = rng.uniform(0.0, top, n)
            strong = np.exp(rng.uniform(np.log(top), np.log(1000.0), n))
            for f in (m.epsilon_u, m.collision_time_u):
                a = best(lambda f=f, x=weak, c=criterion: f(x, c))
                b = best(lambda f=f, x=strong, c=criterion: f(x, c))
                print(f"{name + ', ' + criterion + ', ' + f.__name__:32s} {a:9.4f} {b:9.4f} {b / a:6.2f}")


if __name__ == "__main__":
    main()
