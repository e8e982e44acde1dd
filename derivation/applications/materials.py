r"""Material parameters: ``rho`` of the collision equation from material data.

For two spheres (radii ``R1, R2``, masses ``m1, m2``) of one material with
Young's modulus ``Y`` and Poisson ratio ``nu`` the paper (eq. after (xitaylor))
gives

    rho = 2 Y sqrt(R_eff) / (3 m_eff (1 - nu^2)),
    R_eff = R1 R2 / (R1 + R2),   m_eff = m1 m2 / (m1 + m2).

For two different materials the Hertz contact uses the effective modulus
``1/Y_eff = (1 - nu1^2)/Y1 + (1 - nu2^2)/Y2`` (Hertz 1882; Landau-Lifshitz,
Theory of Elasticity, section 9), so that ``Y / (1 - nu^2)`` above becomes
``Y_eff`` and, for one material, ``Y_eff = Y / (2 (1 - nu^2))``; the paper's
``rho`` then reads ``rho = 4 Y_eff sqrt(R_eff) / (3 m_eff)`` -- the same for one
material (``Y / (1 - nu^2) = 2 Y_eff``).  A sphere on a wall is the limit
``R2, m2 -> infinity``: ``R_eff = R1``, ``m_eff = m1``.

All functions take any consistent units (SI in the examples).
"""

from __future__ import annotations

import math

import numpy as np

from ..checks import InputError, interval, nonnegative, positive

__all__ = ["effective_modulus", "rho_from_spheres", "rho_identical", "rho_wall", "rho_pairs", "sphere_mass",
           "dissipative_constant"]


def _poisson(name, nu):
    return interval(nu, name, -1.0, 0.5, lo_open=True, hi_open=True)


def effective_modulus(Y1, nu1, Y2=None, nu2=None):
    """``Y_eff = 1 / ((1 - nu1^2)/Y1 + (1 - nu2^2)/Y2)``; second material defaults to the first.

    Examples
    --------
    >>> effective_modulus(2e11, 0.3) == 2e11 / (2 * (1 - 0.09))
    True
    """
    Y1 = positive(Y1, "Y1")
    nu1 = _poisson("nu1", nu1)
    Y2 = Y1 if Y2 is None else positive(Y2, "Y2")
    nu2 = nu1 if nu2 is None else _poisson("nu2", nu2)
    return 1.0 / ((1 - nu1 * nu1) / Y1 + (1 - nu2 * nu2) / Y2)


def sphere_mass(radius, density):
    """Mass ``4/3 pi R^3 density``.

    Examples
    --------
    >>> round(sphere_mass(0.01, 7800), 6)
    0.032673
    """
    return 4.0 / 3.0 * math.pi * positive(radius, "radius") ** 3 * positive(density, "density")


def rho_from_spheres(Y1, nu1, R1, m1, R2=math.inf, m2=math.inf, Y2=None, nu2=None):
    """``rho`` for two spheres; ``R2 = m2 = inf`` (default) is a sphere on a wall.

    Parameters
    ----------
    Y1, nu1 : float
        Young's modulus and Poisson ratio of sphere 1 (and of sphere 2 unless
        ``Y2``, ``nu2`` are given).
    R1, m1, R2, m2 : float
        Radii and masses; ``math.inf`` for a wall.

    Returns
    -------
    float

    Examples
    --------
    Two steel spheres, 1 cm radius:

    >>> m = sphere_mass(0.01, 7800)
    >>> f"{rho_from_spheres(2.1e11, 0.3, 0.01, m, 0.01, m):.4e}"
    '6.6591e+11'
    """
    R1, m1 = positive(R1, "R1"), positive(m1, "m1")
    R2 = math.inf if R2 == math.inf else positive(R2, "R2")
    m2 = math.inf if m2 == math.inf else positive(m2, "m2")
    R_eff = R1 if math.isinf(R2) else R1 * R2 / (R1 + R2)
    m_eff = m1 if math.isinf(m2) else m1 * m2 / (m1 + m2)
    return 4.0 * effective_modulus(Y1, nu1, Y2, nu2) * math.sqrt(R_eff) / (3.0 * m_eff)


def rho_identical(Y, nu, radius, density):
    """``rho`` for two identical spheres of one material.

    Examples
    --------
    >>> f"{rho_identical(2.1e11, 0.3, 0.01, 7800):.4e}"
    '6.6591e+11'
    """
    m = sphere_mass(radius, density)
    return rho_from_spheres(Y, nu, radius, m, radius, m)


def rho_wall(Y, nu, radius, density, Y_wall=None, nu_wall=None):
    """``rho`` for a sphere hitting a wall (``R2, m2 -> infinity``), wall material optional.

    Examples
    --------
    >>> rho_wall(2.1e11, 0.3, 0.01, 7800) / rho_identical(2.1e11, 0.3, 0.01, 7800)  # R_eff x2, m_eff x2
    0.7071067811865476
    """
    return rho_from_spheres(Y, nu, radius, sphere_mass(radius, density), Y2=Y_wall, nu2=nu_wall)


def rho_pairs(Y, nu, radii, density):
    """``rho`` for every pair of a sample of spheres of one material (numpy, vectorised).

    Parameters
    ----------
    radii : array of shape (n,)

    Returns
    -------
    ndarray of shape (n, n)

    Examples
    --------
    >>> r = rho_pairs(2.1e11, 0.3, [0.01, 0.02], 7800)
    >>> bool(abs(r[0, 0] / rho_identical(2.1e11, 0.3, 0.01, 7800) - 1) < 1e-14)
    True
    """
    R = np.asarray(radii, dtype=float)
    if R.ndim != 1 or not np.all(np.isfinite(R)) or np.any(R <= 0):
        raise InputError("radii must be a 1-d array of positive finite numbers")
    m = 4.0 / 3.0 * np.pi * R**3 * positive(density, "density")
    R_eff = np.outer(R, R) / (R[:, None] + R[None, :])
    m_eff = np.outer(m, m) / (m[:, None] + m[None, :])
    return 4.0 * effective_modulus(Y, nu) * np.sqrt(R_eff) / (3.0 * m_eff)


def dissipative_constant(eta1, eta2, Y, nu):
    """``A`` from the viscous constants of the material (for users who have them).

    The formula of Brilliantov, Spahn, Hertzsch and Pöschel, Phys. Rev. E 53,
    5382 (1996), who derived the damped Hertz force of the paper from the
    viscoelastic stress tensor with viscous constants ``eta1`` (shear) and
    ``eta2`` (bulk), as it is quoted in the later literature:

        A = (1/3) (3 eta2 - eta1)^2 / (3 eta2 + 2 eta1) * (1 - nu^2) (1 - 2 nu) / (Y nu^2).

    It was not re-derived here; most users instead calibrate A from one
    measured restitution coefficient (:mod:`derivation.applications.calibration`).

    Parameters
    ----------
    eta1, eta2 : float
        Viscous constants (Pa s), non-negative.
    Y, nu : float
        Young's modulus (Pa) and Poisson ratio, ``0 < nu < 0.5``.

    Returns
    -------
    float
        A in seconds.

    Examples
    --------
    >>> f"{dissipative_constant(1e5, 2e5, 1e9, 0.3):.4e}"
    '4.2130e-04'
    """
    eta1 = nonnegative(eta1, "eta1")
    eta2 = nonnegative(eta2, "eta2")
    if eta1 == eta2 == 0:
        return 0.0
    Y = positive(Y, "Y")
    nu = _poisson("nu", nu)
    if nu <= 0:
        raise InputError(f"nu must be positive for this formula, got {nu!r}")
    return (3 * eta2 - eta1) ** 2 / (3 * (3 * eta2 + 2 * eta1)) * (1 - nu * nu) * (1 - 2 * nu) / (Y * nu * nu)
