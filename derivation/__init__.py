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

Examples
--------
>>> import derivation
>>> C, T, theta = derivation.coefficients(2, 12).strings()
>>> C
['1.15344885810', '0.798266560945']
"""

from .codegen import default_module
from .stages.coefficients import coefficients, exact_coefficients
from .stages.series import eta_terms, x_terms
from .version import __version__

__all__ = ["coefficients", "exact_coefficients", "eta_terms", "x_terms", "epsilon", "collision_time", "__version__"]


def epsilon(g, A, rho, criterion="xi"):
    """Coefficient of restitution ``eps(g)`` for dissipative constant A and rho.

    Runs the shipped, certified module (:func:`derivation.codegen.default_module`) for
    every ``u = (3/2) A rho^(2/5) g^(1/5) >= 0``: relative error below 1e-12 against
    direct integration for ``u <= 2`` with the criterion ``"xi"`` (the paper's) and
    ``u <= 4`` with ``"force"`` (the spheres part when the contact force vanishes),
    from the series; beyond, strong-damping pieces fitted to direct integration up to
    u = 1000 (within about 1e-13, the module's header says how much), then the derived
    power laws.  Negative, non-finite or non-real inputs raise ValueError naming the
    argument.

    Parameters
    ----------
    g, A, rho : float or numpy array
        Impact velocity, dissipative constant, and rho (consistent units).
    criterion : {"xi", "force"}
        ``"xi"``: the collision ends when the compression returns to 0 (the paper); ``"force"``: when the contact
        force first vanishes (delayed recovery, as in DEM codes that clip the force at zero).

    Returns
    -------
    float or numpy array
        eps in [0, 1]; 1 at g = 0.

    Raises
    ------
    ValueError
        Naming the argument, for a negative, non-finite or non-real input, or an unknown criterion.

    Examples
    --------
    >>> round(epsilon(1.0, 1e-6, 6.3e11), 12)
    0.913953289051
    >>> round(epsilon(1.0, 1e-6, 6.3e11, criterion="force"), 11)  # direct integration: 0.914358011936433
    0.91435801194
    """
    return default_module().epsilon(g, A, rho, criterion)


def collision_time(g, A, rho, criterion="xi"):
    """Duration ``t_c`` of the collision (for ``"force"``, until the spheres part); see :func:`epsilon`.

    ``t_c = Theta_c0 rho^(-2/5) g^(-1/5) (1 + T_1 u + T_2 u^2 + ...)``, from the same shipped module and with the
    same accuracy as :func:`epsilon` (relative error below 1e-12 against direct integration for ``u <= 2``, criterion
    ``"xi"``, and ``u <= 4``, criterion ``"force"``); past a critical damping it is infinite.

    Parameters
    ----------
    g, A, rho : float or numpy array
        Impact velocity (positive), dissipative constant, and rho (consistent units: SI gives seconds).
    criterion : {"xi", "force"}
        ``"xi"``: until the compression returns to 0 (the paper); ``"force"``: until the contact force vanishes.

    Returns
    -------
    float or numpy array
        The duration, in the time unit of the inputs; ``inf`` past a critical damping.

    Raises
    ------
    ValueError
        Naming the argument, for g <= 0 or a negative, non-finite or non-real input.

    Examples
    --------
    >>> print(f"{collision_time(1.0, 1e-6, 6.3e11):.10e}")
    6.1937831338e-05
    >>> print(f"{collision_time(1.0, 1e-6, 6.3e11, criterion='force'):.10e}")  # direct integration: 6.04375467071e-05
    6.0437546707e-05
    """
    return default_module().collision_time(g, A, rho, criterion)
