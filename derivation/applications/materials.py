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

    Computed in a form that neither overflows nor underflows for any positive double moduli.

    Examples
    --------
    >>> effective_modulus(2e11, 0.3) == 2e11 / (2 * (1 - 0.09))
    True
    >>> effective_modulus(5e-324, 0.3) > 0
    True
    """
    Y1 = positive(Y1, "Y1")
    nu1 = _poisson("nu1", nu1)
    Y2 = Y1 if Y2 is None else positive(Y2, "Y2")
    nu2 = nu1 if nu2 is None else _poisson("nu2", nu2)
    direct = _direct(lambda: 1.0 / ((1 - nu1 * nu1) / Y1 + (1 - nu2 * nu2) / Y2))
    if direct is not None:
        return direct
    t = min(Y1, Y2)  # t/Y <= 1: no overflow; the stiffer material's term may underflow, where it does not count
    return t / ((1 - nu1 * nu1) * (t / Y1) + (1 - nu2 * nu2) * (t / Y2))


#: Natural logarithms of the largest and smallest positive normal doubles: what a derived quantity must stay in.
_LOG_MAX, _LOG_MIN = math.log(1.7976931348623157e308), math.log(2.2250738585072014e-308)
#: A steel sphere of 1 cm: the reference from which the inputs' shares of an out-of-range result are measured.
_REFERENCE = {"Y": 2e11, "radius": 0.01, "density": 7800.0}


def _log_ratio(x, reference):
    """``log(x / reference)`` without the quotient (which underflows for a subnormal ``x``)."""
    return math.log(x) - math.log(reference)


def _direct(formula):
    """The formula's value where it is a positive normal double, else None (then its logarithm decides)."""
    try:
        value = formula()
    except (OverflowError, ZeroDivisionError):
        return None
    return value if 2.2250738585072014e-308 <= value <= 1.7976931348623157e308 else None


def _in_range(log_value, what, shares, direct=None):
    """``direct`` (the formula's own rounding) or ``exp(log_value)`` where ``log_value`` is in double range, or an InputError naming the input whose share (``{name: (value, log share)}``) of
    ``log_value`` is largest in the direction it left double range."""
    if _LOG_MIN <= log_value <= _LOG_MAX:
        return math.exp(log_value) if direct is None else direct
    up = log_value > _LOG_MAX
    name = max(shares, key=lambda n: shares[n][1] if up else -shares[n][1])
    raise InputError(f"{name} = {shares[name][0]!r} gives {what} = 10^{log_value / math.log(10):.1f}, "
                     f"{'beyond' if up else 'below'} the range of double precision; rescale the units", name=name)


def sphere_mass(radius, density):
    """Mass ``4/3 pi R^3 density``.

    Examples
    --------
    >>> round(sphere_mass(0.01, 7800), 6)
    0.032673
    >>> sphere_mass(1e308, 7800)
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: radius = 1e+308 gives the mass = 10^928.5, beyond the range of double precision; rescale the units
    """
    R, D = positive(radius, "radius"), positive(density, "density")
    return _in_range(math.log(4.0 / 3.0 * math.pi) + 3 * math.log(R) + math.log(D), "the mass",
                     {"radius": (R, 3 * _log_ratio(R, _REFERENCE["radius"])),
                      "density": (D, _log_ratio(D, _REFERENCE["density"]))},
                     _direct(lambda: 4.0 / 3.0 * math.pi * R**3 * D))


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

    def log_harmonic(x, y):  # log(x y / (x + y)) without overflow or underflow
        if math.isinf(y):
            return math.log(x)
        lo, hi = min(x, y), max(x, y)
        return math.log(lo) - math.log1p(lo / hi)

    log_R, log_m = log_harmonic(R1, R2), log_harmonic(m1, m2)
    R_eff = R1 if math.isinf(R2) else _direct(lambda: R1 * R2 / (R1 + R2))
    m_eff = m1 if math.isinf(m2) else _direct(lambda: m1 * m2 / (m1 + m2))
    Y_eff = effective_modulus(Y1, nu1, Y2, nu2)
    direct = None if R_eff is None or m_eff is None else _direct(lambda: 4.0 * Y_eff * math.sqrt(R_eff) / (3.0 * m_eff))
    return _in_range(math.log(4.0 / 3.0) + math.log(Y_eff) + 0.5 * log_R - log_m, "rho",
                     {"Y1": (Y1, _log_ratio(Y_eff, _REFERENCE["Y"])), "R1": (R1, 0.5 * (log_R - math.log(0.01))),
                      "m1": (m1, -(log_m - math.log(0.03)))},
                     direct)


def _rho_material(Y, nu, radius, density, mass_factor, what):
    Y, R, D = positive(Y, "Y"), positive(radius, "radius"), positive(density, "density")
    Y_eff = effective_modulus(Y, nu)
    # rho = 4 Y_eff sqrt(R_eff) / (3 m_eff), R_eff = f R, m_eff = f 4/3 pi R^3 D (f = 1/2: two like spheres; 1: wall)
    log_rho = (math.log(4.0 / 3.0) + math.log(Y_eff) + 0.5 * math.log(mass_factor * R)
               - math.log(mass_factor * 4.0 / 3.0 * math.pi) - 3 * math.log(R) - math.log(D))
    shares = {"Y": (Y, _log_ratio(Y, _REFERENCE["Y"])), "radius": (R, -2.5 * _log_ratio(R, _REFERENCE["radius"])),
              "density": (D, -_log_ratio(D, _REFERENCE["density"]))}
    _in_range(math.log(4.0 / 3.0 * math.pi) + 3 * math.log(R) + math.log(D), "the mass",  # the mass too: the
              {"radius": (R, -shares["radius"][1] * 1.2), "density": (D, -shares["density"][1])})  # snippets print it
    m = _direct(lambda: 4.0 / 3.0 * math.pi * R**3 * D)
    direct = None if m is None else _direct(lambda: 4.0 * Y_eff * math.sqrt(mass_factor * R) / (3.0 * mass_factor * m))
    return _in_range(log_rho, what, shares, direct)


def rho_identical(Y, nu, radius, density):
    """``rho`` for two identical spheres of one material.

    Computed in logarithms: an input whose ``rho`` leaves double precision is named.

    Examples
    --------
    >>> f"{rho_identical(2.1e11, 0.3, 0.01, 7800):.4e}"
    '6.6591e+11'
    >>> rho_identical(1e308, 0.3, 0.01, 7800)
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: Y = 1e+308 gives rho = 10^308.5, beyond the range of double precision; rescale the units
    """
    return _rho_material(Y, nu, radius, density, 0.5, "rho")


def rho_wall(Y, nu, radius, density, Y_wall=None, nu_wall=None):
    """``rho`` for a sphere hitting a wall (``R2, m2 -> infinity``), wall material optional.

    Examples
    --------
    >>> rho_wall(2.1e11, 0.3, 0.01, 7800) / rho_identical(2.1e11, 0.3, 0.01, 7800)  # R_eff x2, m_eff x2
    0.7071067811865476
    """
    if Y_wall is None and nu_wall is None:
        return _rho_material(Y, nu, radius, density, 1.0, "rho")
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
        raise InputError("radii must be a 1-d array of positive finite numbers", name="radii")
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
        raise InputError(f"nu must be positive for this formula, got {nu!r}", name="nu")
    return (3 * eta2 - eta1) ** 2 / (3 * (3 * eta2 + 2 * eta1)) * (1 - nu * nu) * (1 - 2 * nu) / (Y * nu * nu)
