"""Measure the error in eps that a real DEM code's integrator adds, against steps per collision and phase.

Writes ``derivation/data/integrator_error.json`` (read by :mod:`derivation.applications.timestep`):
``python tests/cases/measure_integrator_error.py`` (about two minutes; needs the code installed).

For each target eps the snippet of ``derivation calibrate --for lammps`` (exact A for the target, criterion
xi) is run in the installed LAMMPS at N = 100 ... 1600 timesteps per collision and four phases of the contact
start within a step.  The error ``eps_code - target`` is first order in the step, ``K(eps) / N`` with a
phase-dependent spread; the file records every measurement and ``K(eps) = max over N and phases of
|error| N``, the envelope the printed timestep is chosen from.
"""

import json
import re
from pathlib import Path

from derivation.applications.dem import lammps
from derivation.applications.runners import measure, version

OUT = Path(__file__).resolve().parents[2] / "derivation" / "data" / "integrator_error.json"
TARGETS = (0.1, 0.2, 0.3, 0.45, 0.6, 0.75, 0.9, 0.95, 0.99)
STEPS = (100, 200, 400, 800, 1600)
PHASES = (0.0, 0.25, 0.5, 0.75)
G, R, DENSITY, Y, NU = 2.0, 0.01, 7800.0, 2e11, 0.3


def lammps_rows():
    rows = []
    for target in TARGETS:
        snippet = lammps(target, G, Y, NU, [R], DENSITY)["snippet"]
        t_c = float(re.search(r"shortest collision at the velocities given: (\S+) s", snippet).group(1))
        for n in STEPS:
            text = re.sub(r"^timestep \S+", f"timestep {t_c / n!r}", snippet, flags=re.M)
            for phase in PHASES:
                r = measure("lammps", text, G, [R], [DENSITY], phase=phase)
                rows.append({"target": target, "N": n, "phase": phase, "error": r["eps"] - target,
                             "steps": r["steps_per_collision"]})
                print(target, n, phase, f"{r['eps'] - target:+.3e}", flush=True)
    return rows


def envelope(rows):
    return {str(t): max(abs(r["error"]) * r["N"] for r in rows if r["target"] == t) for t in TARGETS}


if __name__ == "__main__":
    rows = lammps_rows()
    doc = {"lammps": {"version": version("lammps"), "criterion": "xi",
                      "setting": "pair_style granular, hertz/material + damping viscoelastic, fix nve/sphere",
                      "material": {"g": G, "radius": R, "density": DENSITY, "young": Y, "poisson": NU},
                      "K": envelope(rows), "rows": rows}}
    OUT.write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    print(OUT)
