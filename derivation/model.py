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

__all__ = ["Model", "VISCOELASTIC", "MODELS", "CRITERIA", "model_from", "scaled_velocity", "velocities_for"]

#: Separation criteria (CONVENTIONS.md, "Two ways a collision ends").
CRITERIA = ("xi", "force")


@dataclass(frozen=True)
class Model:
    """A member of the family ``xi'' + k xi^a + c xi^b xi' = 0`` (``a > 0``, ``b >= 0`` rational).

    The exponents of the derivation follow from ``a`` and ``b`` alone
    (CONVENTIONS.md, "Contact models beyond the paper"): with the scale
    ``L = (g^2/k)^(1/(a+1))`` and the time unit ``L/g``, the inverse collision
    (speed ``eps g``, damping ``-c``) has the length ``eps^length_exponent L``,
    the time unit ``eps^time_exponent L/g`` and the parameter
    ``-u eps^velocity_exponent``.

    Examples
    --------
    >>> m = MODELS["hertz-dashpot"]
    >>> m.velocity_exponent, m.length_exponent, m.time_exponent
    (Fraction(-1, 5), Fraction(4, 5), Fraction(-1, 5))
    >>> m.spec
    'a=3/2,b=0'
    """

    name: str
    a: Fraction
    b: Fraction

    @property
    def velocity_exponent(self):
        """The power of g in u: ``(2b - a + 1)/(a + 1)`` (0: eps does not depend on g)."""
        return (2 * self.b - self.a + 1) / (self.a + 1)

    @property
    def stiffness_exponent(self):
        """The power of k in u: ``-(b + 1)/(a + 1)``."""
        return -(self.b + 1) / (self.a + 1)

    @property
    def length_exponent(self):
        """``2/(a + 1)``: lengths scale as ``g^(2/(a+1))``."""
        return 2 / (self.a + 1)

    @property
    def time_exponent(self):
        """``(1 - a)/(a + 1)``: the time unit ``L/g = k^(-1/(a+1)) g^((1-a)/(a+1))``."""
        return (1 - self.a) / (self.a + 1)

    @property
    def weights(self):
        """``(b + 1, a + 1)``: the powers of Theta carried by ``u`` and by one more undamped order."""
        return self.b + 1, self.a + 1

    @property
    def spec(self):
        """``"a=P,b=Q"``, the form ``--model`` accepts for any member."""
        return f"a={self.a},b={self.b}"

    def as_dict(self):
        """The JSON shape of CONVENTIONS.md: ``{"name": ..., "a": "3/2", "b": "1/2"}``."""
        return {"name": self.name, "a": str(self.a), "b": str(self.b)}


VISCOELASTIC = Model("viscoelastic", Fraction(3, 2), Fraction(1, 2))

#: The named models of CONVENTIONS.md.
MODELS = {
    "viscoelastic": VISCOELASTIC,
    "tsuji": Model("tsuji", Fraction(3, 2), Fraction(1, 4)),
    "hertz-dashpot": Model("hertz-dashpot", Fraction(3, 2), Fraction(0)),
    "linear": Model("linear", Fraction(1), Fraction(0)),
    "hunt-crossley": Model("hunt-crossley", Fraction(3, 2), Fraction(3, 2)),
}

#: Largest denominator of a or b accepted (the powers of Theta grow with it, and with them the work).
MAX_DENOMINATOR = 12
#: Largest a or b accepted.
MAX_EXPONENT = 6


def model_from(spec, name="model"):
    """The :class:`Model` for a name of :data:`MODELS` or ``"a=P,b=Q"`` (P, Q rationals), checked.

    Members the method cannot handle are refused with the reason: ``a`` must be
    positive (no restoring force otherwise) and ``b`` non-negative (the
    damping force would be singular at contact, and the series in ``Theta^(b+1)``
    would not start); very large or finely divided exponents make the series
    impractically long.

    Parameters
    ----------
    spec : str or Model
    name : str
        Argument name used in error messages.

    Returns
    -------
    Model

    Raises
    ------
    ValueError

    Examples
    --------
    >>> model_from("tsuji").b
    Fraction(1, 4)
    >>> model_from("a=3/2,b=1/2") == VISCOELASTIC
    True
    >>> model_from("a=2,b=1/3").name
    'a=2,b=1/3'
    >>> model_from("a=3/2,b=-1/2")
    Traceback (most recent call last):
    ...
    ValueError: model: b must be >= 0 (a damping force xi^b xi' with b < 0 is infinite at contact), got -1/2
    >>> model_from("kelvin")
    Traceback (most recent call last):
    ...
    ValueError: model must be one of viscoelastic, tsuji, hertz-dashpot, linear, hunt-crossley or a=P,b=Q, got 'kelvin'
    """
    from .checks import rational

    if isinstance(spec, Model):
        return model_from(spec.spec, name) if spec.name not in MODELS else spec
    if not isinstance(spec, str):
        raise ValueError(f"{name} must be a model name or a=P,b=Q, got {spec!r}")
    text = spec.strip().lower()
    if text in MODELS:
        return MODELS[text]
    parts = dict(p.split("=", 1) for p in text.replace(" ", "").split(",") if "=" in p)
    if set(parts) != {"a", "b"} or text.replace(" ", "").count(",") != 1:
        names = ", ".join(MODELS)
        raise ValueError(f"{name} must be one of {names} or a=P,b=Q, got {spec!r}")
    a, b = rational(parts["a"], f"{name}: a"), rational(parts["b"], f"{name}: b")
    if a <= 0:
        raise ValueError(f"{name}: a must be > 0 (xi^a with a <= 0 is no restoring force that vanishes at contact), "
                         f"got {a}")
    if b < 0:
        raise ValueError(f"{name}: b must be >= 0 (a damping force xi^b xi' with b < 0 is infinite at contact), got {b}")
    if max(a, b) > MAX_EXPONENT or max(a.denominator, b.denominator) > MAX_DENOMINATOR:
        raise ValueError(f"{name}: a and b must be at most {MAX_EXPONENT} with denominators at most {MAX_DENOMINATOR} "
                         f"(the series would be impractically long), got a={a}, b={b}")
    for known in MODELS.values():
        if (known.a, known.b) == (a, b):
            return known
    return Model(f"a={a},b={b}", a, b)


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
