"""The adhesive fast path against the integration it is built from, in the same run.

For each adhesive law (100 um aluminium spheres calibrated to eps = 0.8 at 5 cm/s) this measures: the build of
:func:`derivation.applications.adhesion.eps_curve` over [0, 1] m/s (its integrations and checks), the cost of one
eps by direct integration (:func:`predict_adhesive`, 20 speeds), and of one eps from the curve (10^6 speeds in one
array, and one speed at a time); the target of issue 34 is at most 1 ms a value.

Run:  python benchmarks/bench_adhesive.py
"""

import json
import time

import numpy as np

from derivation.applications.adhesion import calibrate_contact, eps_curve, predict_adhesive

CASES = [("dmt", 0.05, "viscoelastic"), ("jkr", 0.05, "viscoelastic"), ("sjkr", 3e8, "tsuji"), ("sjkr2", 3e8, "tsuji")]


def main():
    out = []
    for law, value, model in CASES:
        r = calibrate_contact(0.8, 0.05, 7e10, 0.3, 5e-5, 2700.0, law, value, model)
        t = time.perf_counter()
        curve = eps_curve(r, 1.0)
        build = time.perf_counter() - t
        speeds = np.linspace(r.g_sticking * 1.01, 1.0, 20)
        t = time.perf_counter()
        predict_adhesive(r, speeds)
        direct = (time.perf_counter() - t) / speeds.size
        many = np.linspace(0.0, 1.0, 10**6)
        t = time.perf_counter()
        curve(many)
        vector = (time.perf_counter() - t) / many.size
        t = time.perf_counter()
        for g in speeds:
            curve(float(g))
        scalar = (time.perf_counter() - t) / speeds.size
        row = {"law": law, "model": model, "g_sticking": r.g_sticking, "build_s": round(build, 3),
               "pieces": len(curve.pieces), "error": curve.error, "near_error": curve.near_error,
               "integration_ms": round(direct * 1e3, 3), "curve_array_us": round(vector * 1e6, 4),
               "curve_scalar_us": round(scalar * 1e6, 2), "speedup_array": round(direct / vector)}
        print(json.dumps(row), flush=True)
        out.append(row)
    return out


if __name__ == "__main__":
    main()
