"""The closed-form fast path of the modules against their own pieces, in the same run.

For the shipped modules whose law has a closed form of eps (Tsuji, linear: a = 1 + 2b; Hunt-Crossley: a = b),
``epsilon_u`` on 10^6 values of u in [0, 3] with the closed form (what the module does now) and with the
pieces it still carries (``_CLOSED_EPS`` switched off), best of 5; and the largest relative error of each against
the closed forms in mpmath at 30 digits on 2000 of those u (below 0.99 u_c for the criterion xi).

Run:  python benchmarks/bench_closed.py
"""

import time

import numpy as np

from derivation.codegen import model_module
from derivation.model import model_from
from derivation.stages.strong_damping import critical_damping_exact, hunt_crossley_closed, scale_free_eps


def best(f, n=5):
    out = []
    for _ in range(n):
        s = time.perf_counter()
        f()
        out.append(time.perf_counter() - s)
    return min(out)


def main():
    rng = np.random.default_rng(0)
    u = rng.uniform(0.0, 3.0, 10**6)
    print(f"{'module':14s} {'criterion':9s} {'closed s':>9s} {'pieces s':>9s} {'ratio':>6s} "
          f"{'closed err':>10s} {'pieces err':>10s}")
    for law in ("tsuji", "linear", model_from("hunt-crossley")):
        m = model_module(model_from(law))
        for criterion in ("xi", "force"):
            sample = u[:2000]
            if criterion == "xi" and law != "hunt-crossley":
                sample = sample[sample < 0.99 * float(critical_damping_exact(model_from(law)))]
            ref = np.array([float(hunt_crossley_closed(float(x), 30)) if law == "hunt-crossley"
                            else float(scale_free_eps(model_from(law), float(x), criterion, 30)) for x in sample])
            closed = m._CLOSED_EPS[criterion]
            t_closed = best(lambda m=m, c=criterion: m.epsilon_u(u, c))
            e_closed = float(np.max(np.abs(m.epsilon_u(sample, criterion) / ref - 1)))
            m._CLOSED_EPS[criterion] = None
            try:
                t_pieces = best(lambda m=m, c=criterion: m.epsilon_u(u, c))
                e_pieces = float(np.max(np.abs(m.epsilon_u(sample, criterion) / ref - 1)))
            finally:
                m._CLOSED_EPS[criterion] = closed
            print(f"{law:14s} {criterion:9s} {t_closed:9.4f} {t_pieces:9.4f} {t_closed / t_pieces:6.2f} "
                  f"{e_closed:10.1e} {e_pieces:10.1e}")


if __name__ == "__main__":
    main()
