r"""The description of the problem every stage receives: the contact model and the separation criterion.

Contact models are the power-law family of CONVENTIONS.md,
``xi'' + k xi^a + c xi^b xi' = 0``, scaled to one parameter
``u = c k^(-(b+1)/(a+1)) g^((2b-a+1)/(a+1))``.  The paper's viscoelastic law is
``a = 3/2``, ``b = 1/2`` with ``k = rho`` and ``c = (3/2) A rho``, which gives
``u = (3/2) A rho^(2/5) g^(1/5)``.  :meth:`Model.u` is the one place where u is computed
from physical parameters in the library (generated modules carry their own copy, from
:attr:`Model.scales`).  Strings become a :class:`Model` (:func:`model_from`) and a criterion
(:func:`criterion_from`) once, at the edge: the command line and the public entry points.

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

import mpmath

from .checks import InputError, choice, rational

__all__ = ["Model", "VISCOELASTIC", "MODELS", "CRITERIA", "model_from", "criterion_from", "scaled_velocity",
           "velocities_for"]

#: Separation criteria (CONVENTIONS.md, "Two ways a collision ends").
CRITERIA = ("xi", "force")


@dataclass(frozen=True)
class Model:
    """A member of the family ``xi'' + k xi^a + c xi^b xi' = 0`` (``a > 0``, ``b >= 0`` rational), as data.

    Everything the layers need is here, so that no layer treats the paper's law as a special case:

    * the exponents ``a``, ``b`` (exact rationals) and what follows from them
      (CONVENTIONS.md, "Contact models beyond the paper"): with the scale
      ``L = (g^2/k)^(1/(a+1))`` and the time unit ``L/g``, the inverse collision
      (speed ``eps g``, damping ``-c``) has the length ``eps^length_exponent L``,
      the time unit ``eps^time_exponent L/g`` and the parameter ``-u eps^velocity_exponent``;
    * its two physical parameters, named in :attr:`parameters` (damping first, then stiffness):
      ``c = damping_scale * P0 * P1^damping_power`` and ``k = P1`` per unit effective mass
      (the paper's law: ``(A, rho)`` with ``c = (3/2) A rho``; every other member: ``(c, k)`` itself);
    * ``u`` from them and back (:meth:`u`, :meth:`damping_for`), the time unit (:meth:`time_unit`) and
      whether material data (Hertz theory) give its stiffness (:attr:`hertzian`);
    * whether the fast square-root kernels of the stages apply (:attr:`fast_kernels`).

    Examples
    --------
    >>> m = MODELS["hertz-dashpot"]
    >>> m.velocity_exponent, m.length_exponent, m.time_exponent
    (Fraction(-1, 5), Fraction(4, 5), Fraction(-1, 5))
    >>> m.spec, m.parameters, m.u_formula
    ('a=3/2,b=0', ('c', 'k'), 'c k^(-2/5) g^(-1/5)')
    >>> VISCOELASTIC.parameters, VISCOELASTIC.u_formula
    (('A', 'rho'), '(3/2) A rho^(2/5) g^(1/5)')
    """
    name: str
    a: Fraction
    b: Fraction
    #: names of the two physical parameters: the damping constant, then the stiffness
    parameters: tuple = ("c", "k")
    #: ``c = damping_scale * P0 * P1**damping_power``
    damping_scale: Fraction = Fraction(1)
    damping_power: Fraction = Fraction(0)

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

    @property
    def family(self):
        """The same law in the family's own parameters, ``c`` and ``k`` per unit effective mass (named by its
        exponents, ``a=P,b=Q``).

        Examples
        --------
        >>> VISCOELASTIC.family.parameters, VISCOELASTIC.family.name
        (('c', 'k'), 'a=3/2,b=1/2')
        >>> round(VISCOELASTIC.family.u(1.0, 1.5e11, 1e11) / VISCOELASTIC.u(1.0, 1.0, 1e11), 12)   # c = (3/2) A rho
        1.0
        """
        return Model(self.spec, self.a, self.b)

    @property
    def fast_kernels(self):
        """Whether the stages' square-root kernels apply (``a = 3/2``, ``b = 1/2``: one square root instead of two
        Miller powers); :func:`derivation.stages.kernels.kernels` is the one place that reads it."""
        return (self.a, self.b) == (Fraction(3, 2), Fraction(1, 2))

    @property
    def hertzian(self):
        """Whether the stiffness follows from material data by Hertz theory (``a = 3/2``: ``k = rho``)."""
        return self.a == Fraction(3, 2)

    @property
    def g_independent(self):
        """Whether eps does not depend on the impact velocity (``velocity_exponent = 0``: tsuji, linear)."""
        return self.velocity_exponent == 0

    @property
    def scales(self):
        """``((s, power of P1, power of g), (power of P1, power of g))``: ``u = s P0 P1^p g^q`` and the time
        unit ``P1^p' g^q'`` as floats (the ``U_SCALE`` and ``TIME_SCALE`` of the generated modules)."""
        return ((float(self.damping_scale), float(self.damping_power + self.stiffness_exponent),
                 float(self.velocity_exponent)), (float(-1 / (self.a + 1)), float(self.time_exponent)))

    @property
    def u_formula(self):
        """u in the model's own parameters, as text: ``"(3/2) A rho^(2/5) g^(1/5)"``, ``"c k^(-1/2)"``."""
        p0, p1 = self.parameters
        scale = "" if self.damping_scale == 1 else f"({self.damping_scale}) "
        power = self.damping_power + self.stiffness_exponent
        text = f"{scale}{p0}" + (f" {p1}^({power})" if power else "")
        return text + (f" g^({self.velocity_exponent})" if self.velocity_exponent else "")

    def damping(self, p0, p1):
        """The damping constant ``c`` per unit effective mass from the model's two parameters (floats).

        Examples
        --------
        >>> VISCOELASTIC.damping(2e-6, 1e10), MODELS["tsuji"].damping(30.0, 1e4)
        (30000.0, 30.0)
        """
        return float(self.damping_scale) * p0 * p1 ** float(self.damping_power)

    def u(self, g, p0, p1):
        """``u`` from the impact velocity and the model's parameters: floats and numpy arrays, or mpmath numbers
        (then with exact exponents).  The one place the formula is evaluated in the library.

        Examples
        --------
        >>> round(VISCOELASTIC.u(1.0, 1e-6, 6.3e11), 12)
        0.078673320205
        >>> MODELS["tsuji"].u(5.0, 30.0, 1e4)
        0.3
        """
        if any(isinstance(x, mpmath.mpf) for x in (g, p0, p1)):
            def exact(q):
                return mpmath.mpf(q.numerator) / q.denominator

            pk, pg = self.damping_power + self.stiffness_exponent, self.velocity_exponent
            return exact(self.damping_scale) * p0 * p1 ** exact(pk) * g ** exact(pg)
        (s, pk, pg), _ = self.scales
        return (s * p0 if s != 1 else p0) * p1**pk * g**pg  # g**0.0 = 1 keeps the shape of g

    def damping_for(self, u, g, p1):
        """The damping parameter ``P0`` for which :meth:`u` gives ``u`` (``g`` is ignored where eps does not
        depend on it).

        Examples
        --------
        >>> round(VISCOELASTIC.damping_for(VISCOELASTIC.u(2.0, 1e-6, 6.3e11), 2.0, 6.3e11) * 1e6, 12)
        1.0
        """
        return u / self.u(g, 1.0, p1)

    def velocity_for(self, u, p0, p1):
        """The impact velocity at which :meth:`u` gives ``u`` (only where eps depends on g)."""
        (s, pk, pg), _ = self.scales
        return (u / (s * p0 * p1**pk)) ** (1 / pg)

    def time_unit(self, g, p1):
        """The unit of scaled time, ``L/g = k^(-1/(a+1)) g^((1-a)/(a+1))`` (the paper's ``rho^(-2/5) g^(-1/5)``)."""
        _, (pk, pg) = self.scales
        return p1**pk * g**pg

    def as_dict(self):
        """The JSON shape of CONVENTIONS.md: ``{"name": ..., "a": "3/2", "b": "1/2"}``."""
        return {"name": self.name, "a": str(self.a), "b": str(self.b)}


#: The paper's law: ``xi'' + rho (xi^(3/2) + (3/2) A sqrt(xi) xi') = 0``, parameters A and rho.
VISCOELASTIC = Model("viscoelastic", Fraction(3, 2), Fraction(1, 2), ("A", "rho"), Fraction(3, 2), Fraction(1))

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
    derivation.checks.InputError: model: b must be >= 0 (a damping force xi^b xi' with b < 0 is infinite at contact), got -1/2
    >>> model_from("kelvin")
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: model must be one of viscoelastic, tsuji, hertz-dashpot, linear, hunt-crossley or a=P,b=Q, got 'kelvin'
    """
    if isinstance(spec, Model):  # already parsed: checked, and kept as it is (its parameters with it)
        _check_exponents(Fraction(spec.a), Fraction(spec.b), name)
        return spec
    if not isinstance(spec, str):
        raise InputError(f"{name} must be a model name or a=P,b=Q, got {spec!r}")
    text = spec.strip().lower()
    if text in MODELS:
        return MODELS[text]
    parts = dict(p.split("=", 1) for p in text.replace(" ", "").split(",") if "=" in p)
    if set(parts) != {"a", "b"} or text.replace(" ", "").count(",") != 1:
        names = ", ".join(MODELS)
        raise InputError(f"{name} must be one of {names} or a=P,b=Q, got {spec!r}")
    a, b = rational(parts["a"], f"{name}: a"), rational(parts["b"], f"{name}: b")
    _check_exponents(a, b, name)
    for known in MODELS.values():
        if (known.a, known.b) == (a, b):
            return known
    return Model(f"a={a},b={b}", a, b)


def _check_exponents(a, b, name):
    if a <= 0:
        raise InputError(f"{name}: a must be > 0 (xi^a with a <= 0 is no restoring force that vanishes at contact), "
                         f"got {a}")
    if b < 0:
        raise InputError(f"{name}: b must be >= 0 (a damping force xi^b xi' with b < 0 is infinite at contact), got {b}")
    if max(a, b) > MAX_EXPONENT or max(a.denominator, b.denominator) > MAX_DENOMINATOR:
        raise InputError(f"{name}: a and b must be at most {MAX_EXPONENT} with denominators at most {MAX_DENOMINATOR} "
                         f"(the series would be impractically long), got a={a}, b={b}")


def criterion_from(value, name="criterion"):
    """A separation criterion of :data:`CRITERIA`, checked (the edge parses it once; the stages take it as is).

    Examples
    --------
    >>> criterion_from("force")
    'force'
    >>> criterion_from("clip")
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: criterion must be one of 'xi', 'force', got 'clip'
    """
    return choice(value, name, CRITERIA)


def scaled_velocity(g, A, rho):
    """``u = (3/2) A rho^(2/5) g^(1/5)`` of the paper's law (:meth:`Model.u` of :data:`VISCOELASTIC`).

    Examples
    --------
    >>> import mpmath
    >>> with mpmath.workdps(30):
    ...     print(mpmath.nstr(scaled_velocity(mpmath.mpf(1), mpmath.mpf("1e-6"), mpmath.mpf("6.3e11")), 25))
    0.07867332020506259865991526
    """
    return VISCOELASTIC.u(g, A, rho)


def velocities_for(u, A, rho):
    """The impact velocities ``g`` at which ``scaled_velocity(g, A, rho) = u`` (inverse of the above).

    Examples
    --------
    >>> round(velocities_for(scaled_velocity(1.0, 1e-6, 6.3e11), 1e-6, 6.3e11), 9)
    1.0
    """
    return VISCOELASTIC.velocity_for(u, A, rho)
