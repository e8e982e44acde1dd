"""derivation: the coefficient of normal restitution of viscoelastic spheres, to any order.

The package follows the argument of Schwager and Pöschel, Phys. Rev. E 57, 650
(1998), laid out by layer:

* ``derivation.stages`` -- the derivation, one module per stage:
  :mod:`~derivation.stages.series` (the sqrt(Theta) series of eta and x, exact),
  :mod:`~derivation.stages.values` (the numbers x_j^(n)(Theta_c0/2)),
  :mod:`~derivation.stages.turning_point` (the shift delta of the maximum, x(Theta_m)),
  :mod:`~derivation.stages.inverse_collision` (matching, eps = v'/v, the duration),
  :mod:`~derivation.stages.separation` (where the collision ends for the force criterion),
  :mod:`~derivation.stages.coefficients` (C_k, T_k and the expansions of both criteria),
  with :mod:`~derivation.stages.powerseries` and :mod:`~derivation.stages.closed_forms`;
* ``derivation.arbiter`` -- direct numerical integration, the comparisons, the errata;
* ``derivation.codegen`` -- standalone numeric modules (numpy, C) and the shipped, certified one;
* ``derivation.applications`` -- materials, calibration, DEM parameters, cooling of a granular gas;
* ``derivation.interfaces`` -- the command line, figures, formatting;

and :mod:`derivation.checks` (argument checks), :mod:`derivation.model` (the problem description),
:mod:`derivation.progress` (progress bars).

The public API (CONVENTIONS.md, "The public API") takes any contact model and criterion, as a name
(``"viscoelastic"``, ``"tsuji"``, ``"a=2,b=1/3"``) or a :class:`Model`, in SI units: :func:`stiffness` (or a
:class:`Pair` or :class:`Wall` of :class:`Material` values), :func:`calibrate`, :func:`epsilon`,
:func:`collision_time` and :func:`coefficients`.

Examples
--------
Glass beads (E = 63 GPa, nu = 0.24, R = 1 mm, density 2500 kg/m^3) whose eps is 0.7 at 0.5 m/s, Tsuji's law:

>>> import derivation
>>> k = derivation.stiffness(63e9, 0.24, 1e-3, 2500.0, model="tsuji")
>>> c = derivation.calibrate(0.7, 0.5, k, model="tsuji")
>>> derivation.epsilon([0.5, 1.0, 3.0], c, k, model="tsuji").round(9).tolist()   # eps does not depend on g
[0.7, 0.7, 0.7]
>>> A = derivation.calibrate(0.7, 0.5, k)                  # the paper's law: eps falls as g grows
>>> derivation.epsilon([0.5, 1.0, 3.0], A, k).round(6).tolist()
[0.7, 0.664624, 0.602555]
>>> C, T, theta = derivation.coefficients(2, 12).paper_strings()
>>> C
['1.15344885810', '0.798266560945']
"""

import importlib

from .version import __version__

#: The public names, each loaded from :mod:`derivation.api` on first use (PEP 562): importing the package (which
#: every ``derivation`` command does) costs nothing until a name is used.
__all__ = ["Model", "Material", "Pair", "Wall", "Expansion", "stiffness", "calibrate", "epsilon", "collision_time",
           "coefficients", "exact_coefficients", "eta_terms", "x_terms", "__version__"]


def __getattr__(name):
    if name in __all__:
        value = getattr(importlib.import_module(".api", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(__all__))
