r"""The description of the problem every stage receives: the contact model and the separation criterion.

Contact models are the power-law family of CONVENTIONS.md,
``xi'' + k xi^a + c xi^b xi' = 0``, scaled to one parameter
``u = c k^(-(b+1)/(a+1)) g^((2b-a+1)/(a+1))``.  The paper's viscoelastic law is
``a = 3/2``, ``b = 1/2`` with ``k = rho`` and ``c = (3/2) A rho``, which gives
``u = (3/2) A rho^(2/5) g^(1/5)`` (:func:`scaled_velocity`, the one place that
formula is written in the library; generated modules carry their own copy).

Examples
--------
>>> VISCOELASTIC.velocity_exponent
Fraction(1, 5)
>>> round(scaled_velocity(1.0, 1e-6, 6.3e11), 12)
0.078673320205
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

__all__ = ["Model", "VISCOELASTIC", "CRITERIA", "scaled_velocity", "velocities_for"]

#: Separation criteria (CONVENTIONS.md, "Two ways a collision ends").
CRITERIA = ("xi", "force")


@dataclass(frozen=True)
class Model:
    """A member of the family ``xi'' + k xi^a + c xi^b xi' = 0`` (``a > 0``, ``b >= 0`` rational)."""

    name: str
    a: Fraction
    b: Fraction

    @property
    def velocity_exponent(self):
        """The power of g in u: ``(2b - a + 1)/(a + 1)``."""
        return (2 * self.b - self.a + 1) / (self.a + 1)

    @property
    def stiffness_exponent(self):
        """The power of k in u: ``-(b + 1)/(a + 1)``."""
        return -(self.b + 1) / (self.a + 1)


VISCOELASTIC = Model("viscoelastic", Fraction(3, 2), Fraction(1, 2))


def scaled_velocity(g, A, rho):
    """``u = (3/2) A rho^(2/5) g^(1/5)`` for floats and numpy arrays, or mpmath numbers (exact exponents).

    Examples
    --------
    >>> import mpmath
    >>> with mpmath.workdps(30):
    ...     print(mpmath.nstr(scaled_velocity(mpmath.mpf(1), mpmath.mpf("1e-6"), mpmath.mpf("6.3e11")), 25))
    0.07867332020506259865991526
    """
    import mpmath

    if any(isinstance(x, mpmath.mpf) for x in (g, A, rho)):
        two_fifths, fifth = mpmath.mpf(2) / 5, mpmath.mpf(1) / 5
        return mpmath.mpf(3) / 2 * A * rho**two_fifths * g**fifth
    return 1.5 * A * rho**0.4 * g**0.2


def velocities_for(u, A, rho):
    """The impact velocities ``g`` at which ``scaled_velocity(g, A, rho) = u`` (inverse of the above).

    Examples
    --------
    >>> round(velocities_for(scaled_velocity(1.0, 1e-6, 6.3e11), 1e-6, 6.3e11), 9)
    1.0
    """
    return (u / (1.5 * A * rho**0.4)) ** 5
