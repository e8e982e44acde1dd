r"""The timestep a DEM code needs so that its integrator keeps eps within a tolerance.

The error that a code's integrator adds to eps was measured by running the code
(``tests/cases/measure_integrator_error.py`` writes ``derivation/data/integrator_error.json``, with the
version it ran): for LAMMPS's ``fix nve/sphere`` with ``pair_style granular`` (hertz/material, damping
viscoelastic) it is first order in the step, ``eps_code - eps = -K(eps) / N`` up to a spread with the phase
of the contact start within a step, N the steps per collision; ``K`` grows as the damping does (0.2 at
eps = 0.1, 0.005 at eps = 0.99 with the default settings).  The envelope ``K(eps)``, the largest
``|error| N`` over every N and phase measured, interpolated linearly in eps, gives the steps per collision
for a tolerance, ``N = 1.5 K(eps) / tol`` (:data:`SAFETY`), and the error expected at a timestep.

Examples
--------
>>> n = steps_per_collision("lammps", 0.85, 1e-4)
>>> 100 < n < 1000, expected_error("lammps", 0.85, n) <= 1e-4
(True, True)
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from ..checks import InputError, interval

__all__ = ["MEASURED", "error_constant", "steps_per_collision", "expected_error", "measured_version", "MIN_STEPS",
           "SAFETY"]

#: The measurements (see the module docstring).
MEASURED = json.loads((Path(__file__).resolve().parents[1] / "data" / "integrator_error.json").read_text("utf-8"))
#: Fewest steps per collision printed, whatever the tolerance (below, the error is not first order).
MIN_STEPS = 100
#: The measured envelope times this is what the timestep is chosen from: the spread with the material and the
#: speed that the measurements (one material) do not cover (a case at eps = 0.95 came out at 1.07 tol without it).
SAFETY = 1.5


def _envelope(code, criterion):
    if code not in MEASURED or criterion not in MEASURED[code]:
        raise InputError(f"code: the integrator error of {code} (criterion {criterion}) has not been measured here", name="code")
    return sorted((float(t), k) for t, k in MEASURED[code][criterion]["K"].items())


def measured_version(code):
    """The version of the code the error model was measured in."""
    return MEASURED[code]["version"]


def error_constant(code, eps, criterion="xi"):
    """``K(eps)``: the envelope of ``|eps_code - eps| N`` (linear in eps between the targets measured).

    Examples
    --------
    >>> error_constant("lammps", 0.3) > error_constant("lammps", 0.9)
    True
    """
    eps = interval(eps, "eps", 0, 1, lo_open=True)
    points = _envelope(code, criterion)
    if eps <= points[0][0]:
        return points[0][1]
    for (e0, k0), (e1, k1) in zip(points, points[1:], strict=False):
        if eps <= e1:
            return k0 + (k1 - k0) * (eps - e0) / (e1 - e0)
    return points[-1][1]


def steps_per_collision(code, eps, tol, criterion="xi"):
    """The steps per collision for which the code's error in eps stays below ``tol``."""
    tol = interval(tol, "eps_tol", 1e-7, 1e-2)
    return max(MIN_STEPS, math.ceil(SAFETY * error_constant(code, eps, criterion) / tol))


def expected_error(code, eps, steps, criterion="xi"):
    """The error in eps the code's integrator is expected to add with ``steps`` steps per collision."""
    return error_constant(code, eps, criterion) / steps
