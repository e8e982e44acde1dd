"""Write derivation/data/synthetic_steel.csv (shipped with the package, ``fitting.EXAMPLE_DATA``): a synthetic drop-test table made by direct integration plus seeded noise.

No published table of measured eps(v) with numbers was found in the sources available to this project (the
search index holds citations and abstracts only, e.g. Bridges, Hatzes and Lin, Nature 309, 333 (1984), and the
survey of Guettler et al., arXiv:1204.0001, whose digitised data are not stored), so the example is synthetic and
says so.  Truth: the viscoelastic law, A = 3e-6 s, rho = 1e10 m^(-1/2) s^(-2), criterion xi; noise: Gaussian,
sigma = 0.005, seed 2026.

Run:  python examples/make_synthetic_data.py
"""

from pathlib import Path

import numpy as np

from derivation.arbiter.integration import collide

A, RHO, SIGMA, SEED = 3e-6, 1e10, 0.005, 2026


def main():
    rng = np.random.default_rng(SEED)
    g = np.geomspace(0.05, 5.0, 20)
    lines = ["# synthetic drop tests (examples/make_synthetic_data.py): viscoelastic law, A = 3e-6 s, rho = 1e10,",
             "# criterion xi, by direct integration; Gaussian noise sigma = 0.005, seed 2026", "g,eps,sigma"]
    for x in g:
        eps = collide(float(x), A, RHO)[0] + rng.normal(0.0, SIGMA)
        lines.append(f"{float(x):.6g},{float(eps):.6f},{SIGMA}")
    path = Path(__file__).resolve().parents[1] / "derivation" / "data" / "synthetic_steel.csv"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    print(path)


if __name__ == "__main__":
    main()
