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

import enum
from dataclasses import dataclass
from fractions import Fraction

import mpmath

from .checks import InputError, choice, rational

__all__ = ["Model", "Criterion", "Entry", "REGISTRY", "GENERIC", "entry", "VISCOELASTIC", "MODELS", "CRITERIA", "model_from", "criterion_from", "member", "scaled_velocity",
           "velocities_for"]

class Criterion(str, enum.Enum):
    """How a collision ends (CONVENTIONS.md, "Two ways a collision ends"): a typed value that is also its name.

    ``XI``: when the compression ``xi`` returns to 0 (the paper); ``FORCE``: when the contact force first vanishes
    (delayed recovery, as in DEM codes that clip the normal force at zero).  Made from a string once, at the edge
    (:func:`criterion_from`); each member equals, hashes, prints and serialises as its name, so tables keyed
    ``"xi"`` and JSON output take it as they take the string.

    Examples
    --------
    >>> criterion_from("force") is Criterion.FORCE, f"{Criterion.XI}", repr(Criterion.FORCE)
    (True, 'xi', "'force'")
    >>> import json; json.dumps({"criterion": Criterion.XI})
    '{"criterion": "xi"}'
    """
    XI = "xi"
    FORCE = "force"

    __hash__ = str.__hash__

    def __str__(self):
        return self.value

    def __repr__(self):
        return repr(self.value)

    def __format__(self, spec):
        return format(self.value, spec)


#: Separation criteria (CONVENTIONS.md, "Two ways a collision ends"), in their order everywhere.
CRITERIA = (Criterion.XI, Criterion.FORCE)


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

    Parameters
    ----------
    name : str
        The model's name (``"tsuji"``), or ``"a=P,b=Q"`` for a member without one.
    a, b : Fraction
        The exponents of the elastic and the damping force, ``a > 0``, ``b >= 0``.
    parameters : tuple of str
        The names of its two physical parameters, damping first (default ``("c", "k")``).
    damping_scale, damping_power : Fraction
        ``c = damping_scale * P0 * P1**damping_power`` (default 1 and 0: ``c = P0``).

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

    def __str__(self):
        """Its name (``"tsuji"``, ``"a=2,b=1/3"``): what ``--model`` takes for it."""
        return self.name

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


@dataclass(frozen=True, eq=False)
class Entry:
    """Every fact of a named model, in one record of :data:`REGISTRY` (members ``a=P,b=Q`` get :data:`GENERIC`).

    Adding a named model is adding one entry: its :class:`Model`, a one-line summary, the notation its results
    are printed in, and what its shipped module was generated with.

    Attributes
    ----------
    model : Model
        The law as data (``None`` for :data:`GENERIC`).
    summary : str
        One line: the law and where DEM codes use it.
    notation : {"paper", "family"}
        ``"paper"``: results printed in the paper's notation (alpha and v, C_k and T_k, A and rho); ``"family"``:
        the family's (u, e_p and d_p, T_0, c and k).
    shipped : str or None
        The stem of its shipped, certified approximants: ``derivation/data/approximants/<stem>.json``, loaded as
        the module ``derivation.codegen.models.<stem>`` (:mod:`derivation.codegen.store`).
    schedule : dict
        Per criterion: ``(largest u_max accepted, ((u_max up to, series terms), ...))``; the module's default range
        is the last pair's.
    certify_at : tuple
        ``(g, stiffness)`` in physical units at which the module's certification integrates.
    targets : tuple
        The code-generation targets the model is generated for.
    critical_digits : str or None
        The critical damping u_c of a trapping law to 30 digits, shot with mpmath's odefun (the test suite shoots
        again with :func:`derivation.arbiter.critical.critical_damping_mp`, a second route, to 28 digits; the
        double-precision bisection agrees to its 13 digits).
    radius : dict or None
        Per criterion, the radius of convergence of eps's u-series from 30 terms
        (:func:`derivation.arbiter.verification.radius_of_convergence`, 5 s each; the test suite computes them
        again), which the comparisons with the integration and the figures check their velocities against:
        recorded for the paper's law, which every figure, notebook and comparison asks for; computed (and kept for
        the process) for the others.
    """
    model: Model | None
    summary: str
    notation: str = "family"
    shipped: str | None = None
    schedule: dict = None
    certify_at: tuple = (1.3, 2.0)
    targets: tuple = ("c", "python")
    critical_digits: str | None = None
    radius: dict | None = None


#: The named models of CONVENTIONS.md, one entry each.  The schedules: the paper's law, beyond about 2 (xi) the
#: Pade approximants of degree <= 24 built from 50 coefficients no longer agree with each other to 1e-12, and the
#: force criterion's series in s = u^(1/2) reaches u = 4 (eps = 0.093) with degree 31; the other named models, the
#: largest round u_max whose Pade approximants agree to the default tolerance (found by trying; hertz-dashpot's
#: series, criterion xi, converges on the smallest disc), up to 1.5, where their 30 to 40 terms still reach.
REGISTRY = {
    "viscoelastic": Entry(
        VISCOELASTIC, "the paper's law: Hertz's force and the viscoelastic damping (3/2) A rho xi^(1/2) xi' "
        "(Brilliantov et al. 1996)", notation="paper", shipped="viscoelastic",
        schedule={"xi": (2.0, ((1.0, 30), (1.5, 40), (2.0, 50))), "force": (4.0, ((2.0, 30), (4.0, 40)))},
        certify_at=(1.0, 1.0),
        radius={"xi": 1.3967500693833454, "force": 1.1632949409112041}),
    "tsuji": Entry(
        Model("tsuji", Fraction(3, 2), Fraction(1, 4)), "Hertz's force and the damping c xi^(1/4) xi', proportional to "
        "sqrt(m k_n) (Tsuji, Tanaka and Ishida 1992)",
        shipped="tsuji", schedule={"xi": (1.5, ((1.5, 40),)), "force": (1.5, ((1.0, 30),))}),
    "hertz-dashpot": Entry(
        Model("hertz-dashpot", Fraction(3, 2), Fraction(0)), "Hertz's force and a constant dashpot c xi'",
        shipped="hertz_dashpot", schedule={"xi": (1.5, ((0.7, 40),)), "force": (1.5, ((1.0, 30),))},
        critical_digits="1.12798813552016921621316658002"),
    "linear": Entry(
        Model("linear", Fraction(1), Fraction(0)), "the linear spring-dashpot k xi + c xi'", shipped="linear",
        schedule={"xi": (1.5, ((1.0, 30),)), "force": (1.5, ((1.5, 40),))}),
    "hunt-crossley": Entry(
        Model("hunt-crossley", Fraction(3, 2), Fraction(3, 2)), "Hertz's force and the damping c xi^(3/2) xi', proportional to "
        "it (Hunt and Crossley 1975)", shipped="hunt_crossley",
        schedule={"xi": (1.5, ((1.0, 30),)), "force": (1.5, ((1.0, 30),))}),
}

#: What a member ``a=P,b=Q`` without an entry of its own gets.
GENERIC = Entry(None, "a member of the family", schedule={"xi": (1.5, ((0.6, 30),)), "force": (1.5, ((0.6, 30),))})

#: The named models, by name (the :attr:`Entry.model` of each :data:`REGISTRY` entry).
MODELS = {name: e.model for name, e in REGISTRY.items()}


def entry(model):
    """The :class:`Entry` of ``model`` (a :class:`Model`): its registry record, or :data:`GENERIC`.

    Examples
    --------
    >>> entry(MODELS["tsuji"]).shipped, entry(model_from("a=2,b=1")) is GENERIC
    ('tsuji', True)
    """
    return REGISTRY.get(model.name, GENERIC)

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
        raise InputError(f"{name} must be a model name or a=P,b=Q, got {spec!r}", name=name)
    text = spec.strip().lower()
    if text in MODELS:
        return MODELS[text]
    parts = dict(p.split("=", 1) for p in text.replace(" ", "").split(",") if "=" in p)
    if set(parts) != {"a", "b"} or text.replace(" ", "").count(",") != 1:
        names = ", ".join(MODELS)
        raise InputError(f"{name} must be one of {names} or a=P,b=Q, got {spec!r}", name=name)
    a, b = rational(parts["a"], f"{name}: a"), rational(parts["b"], f"{name}: b")
    _check_exponents(a, b, name)
    return member(a, b)


def member(a, b):
    """The member of exponents ``a``, ``b`` (rationals): its named model where it has one, else ``a=P,b=Q``.

    Examples
    --------
    >>> member(Fraction(3, 2), Fraction(1, 4)).name, member(2, Fraction(1, 3)).name
    ('tsuji', 'a=2,b=1/3')
    """
    a, b = Fraction(a), Fraction(b)
    for known in MODELS.values():
        if (known.a, known.b) == (a, b):
            return known
    return Model(f"a={a},b={b}", a, b)


def _check_exponents(a, b, name):
    if a <= 0:
        raise InputError(f"{name}: a must be > 0 (xi^a with a <= 0 is no restoring force that vanishes at contact), "
                         f"got {a}", name=name)
    if b < 0:
        raise InputError(f"{name}: b must be >= 0 (a damping force xi^b xi' with b < 0 is infinite at contact), got {b}", name=name)
    if max(a, b) > MAX_EXPONENT or max(a.denominator, b.denominator) > MAX_DENOMINATOR:
        raise InputError(f"{name}: a and b must be at most {MAX_EXPONENT} with denominators at most {MAX_DENOMINATOR} "
                         f"(the series would be impractically long), got a={a}, b={b}", name=name)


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
    if isinstance(value, Criterion):
        return value
    return Criterion(choice(value, name, CRITERIA))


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
