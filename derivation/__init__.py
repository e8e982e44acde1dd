"""derivation: the coefficient of normal restitution of viscoelastic spheres, to any order.

The package follows the argument of Schwager and Pöschel, Phys. Rev. E 57, 650
(1998), one module per stage:

1. :mod:`derivation.stages.series` -- the sqrt(Theta) series of eta and x (exact);
2. :mod:`derivation.stages.values` -- the numbers x_j^(n)(Theta_c0/2);
3. :mod:`derivation.stages.turning_point` -- the shift delta of the maximum, x(Theta_m);
4. :mod:`derivation.stages.inverse_collision` -- matching with the inverse collision,
   eps = v'/v and the collision time;
5. :mod:`derivation.stages.coefficients` -- C_k, T_k exact and to any precision;

with :mod:`derivation.stages.closed_forms`, :mod:`derivation.arbiter.integration` (direct
numerical integration), :mod:`derivation.arbiter.verification` and
:mod:`derivation.arbiter.errata`; and for users :mod:`derivation.codegen` (standalone
numeric modules), :mod:`derivation.applications.materials`, :mod:`derivation.applications.calibration`,
:mod:`derivation.applications.dem` (LAMMPS, MercuryDPM, Yade), :mod:`derivation.applications.cooling`
and :mod:`derivation.interfaces.figures`.

Examples
--------
>>> import derivation
>>> C, T, theta = derivation.coefficients(2, 12).strings()
>>> C
['1.15344885810', '0.798266560945']
"""

from .stages.coefficients import coefficients, exact_coefficients
from .stages.series import eta_terms, x_terms

__version__ = "0.1.0"

__all__ = ["coefficients", "exact_coefficients", "eta_terms", "x_terms", "epsilon", "collision_time", "__version__"]


def epsilon(g, A, rho):
    """Coefficient of restitution ``eps(g)`` for dissipative constant A and rho.

    Uses the default generated module (:func:`derivation.codegen.default_module`,
    built in memory on first use, a few seconds): certified to 1e-12 relative
    for ``u = (3/2) A rho^(2/5) g^(1/5) <= 1``; larger u raise ValueError, so do
    negative or non-finite inputs.

    Parameters
    ----------
    g, A, rho : float or numpy array
        Impact velocity, dissipative constant, and rho (consistent units).

    Returns
    -------
    float or numpy array

    Examples
    --------
    >>> round(epsilon(1.0, 1e-6, 6.3e11), 12)
    0.913953289051
    """
    from .codegen import default_module

    return default_module().epsilon(g, A, rho)


def collision_time(g, A, rho):
    """Duration ``t_c`` of the collision; see :func:`epsilon` for range and errors.

    Examples
    --------
    >>> print(f"{collision_time(1.0, 1e-6, 6.3e11):.10e}")
    6.1937831338e-05
    """
    from .codegen import default_module

    return default_module().collision_time(g, A, rho)
