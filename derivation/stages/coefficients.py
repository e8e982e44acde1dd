r"""The coefficients ``C_k`` of ``eps(u)`` and ``T_k`` of the collision time.

This module chains the stages: :mod:`derivation.stages.values` (the numbers
``x_j^(n)(h)``), :mod:`derivation.stages.turning_point` (``delta``, ``x(Theta_m)``) and
:mod:`derivation.stages.inverse_collision` (matching, ``eps``, ``tau``), either on
sympy symbols (:func:`exact_coefficients`) or on mpmath numbers
(:func:`coefficients`).

Conventions (CONVENTIONS.md): ``u = alpha v^(1/5) = (3/2) A rho^(2/5) g^(1/5)``,

    eps(u) = 1 + sum_k (-1)^k C_k u^k,
    t_c = Theta_c0 rho^(-2/5) g^(-1/5) (1 + sum_k T_k u^k).

Every digit returned by :func:`coefficients` is checked: the whole computation
is done twice, the second time with twice the guard digits and a longer
Theta-series, and the results must agree to the digits requested after
rounding; otherwise the guard is raised and the check repeated.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from fractions import Fraction

import mpmath

from ..checks import InputError, integer, rational
from ..model import VISCOELASTIC
from ..progress import bar
from .inverse_collision import duration_series, restitution_series
from .kernels import kernels
from .separation import departs, force_series
from .turning_point import shift_of_maximum, symbolic_table, value_at_maximum
from .values import derivative_table, slow_rows, values_at_half_time
from .values import estimated_seconds as values_seconds

__all__ = [
    "MAX_TERMS",
    "MAX_DIGITS",
    "MAX_EXACT_TERMS",
    "coefficients",
    "exact_coefficients",
    "Expansion",
    "expansion",
    "exact_expansion",
    "decimal",
    "check_terms",
    "check_digits",
    "estimated_seconds",
    "estimated_minutes",
]

#: Largest K accepted by :func:`coefficients` (C_1..C_60 take about a minute).
MAX_TERMS = 60
#: Largest number of significant digits accepted by :func:`coefficients`.
MAX_DIGITS = 1000
#: Largest K for which :func:`exact_coefficients` builds expressions; beyond it
#: they run to tens of thousands of characters and minutes of simplification.
MAX_EXACT_TERMS = 5


def check_terms(terms, maximum=MAX_TERMS, name="terms"):
    """Validate a number K of coefficients (an integer from 1 to ``maximum``).

    Examples
    --------
    >>> check_terms(3)
    3
    >>> check_terms(0)
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: terms must be between 1 and 60, got 0
    """
    return integer(terms, name, 1, maximum)


def check_digits(digits, name="digits"):
    """Validate a number of significant digits (1 to MAX_DIGITS).

    Examples
    --------
    >>> check_digits(30)
    30
    """
    return integer(digits, name, 1, MAX_DIGITS)


def decimal(x, digits):
    """``x`` as a decimal string with ``digits`` significant digits, fixed notation.

    Examples
    --------
    >>> decimal(mpmath.mpf(1) / 8, 5)
    '0.12500'
    >>> decimal(mpmath.mpf(-2) / 3 * 10**-6, 3)
    '-0.000000667'
    """
    if x == 0:
        return "0." + "0" * (digits - 1) if digits > 1 else "0"
    return mpmath.libmp.to_str(x._mpf_, digits, strip_zeros=False, min_fixed=-math.inf, max_fixed=math.inf)


def _pipeline(V, terms, h, model=VISCOELASTIC):
    """Stages 2 and 3 in a row: the series ``eps(u)`` and ``tau(u)`` of the criterion ``xi`` (any number type)."""
    delta = shift_of_maximum(V, terms)
    M = value_at_maximum(V, delta, terms)
    eps = restitution_series(M, terms, model)
    tau = duration_series(h, delta, eps, terms, model)
    return eps, tau


def _negated(x):
    # exactly: -x would round to the ambient precision
    return mpmath.fneg(x, exact=True)


def _C_T(eps, tau, h, terms):
    return [(-1) ** k * eps[k] for k in range(1, terms + 1)], [tau[k] / (2 * h) for k in range(1, terms + 1)]


def _numeric(terms, dps, criterion, model):
    X, dX, info = values_at_half_time(terms, dps, model=model)
    with mpmath.workdps(dps):  # the entry point sets the precision; the stages use it
        V = derivative_table(X, dX, terms, model)
        h = kernels(model).half_duration(dps)
        eps, tau = _pipeline(V, terms, h, model)
        C, T = _C_T(eps, tau, h, terms)
        out = {"C": C, "T": T, "theta": 2 * h, "info": dict(info, dps=dps)}
        if criterion == "force":
            e, d = force_series(eps, tau, terms, convert=lambda f: mpmath.mpf(f.numerator) / f.denominator,
                                model=model)
            out["eps_terms"] = e
            out["duration_terms"] = {p: v / (2 * h) for p, v in d.items()}
        return out


def _values(run):
    vals = run["C"] + run["T"] + [run["theta"]]
    for key in ("eps_terms", "duration_terms"):
        vals += list(run.get(key, {}).values())
    return vals


def _zero_noise(run, floor):
    zero = mpmath.mpf(0)
    for key in ("C", "T"):
        run[key] = [zero if abs(x) < floor else x for x in run[key]]
    for key in ("eps_terms", "duration_terms"):
        if key in run:
            run[key] = {p: (zero if abs(x) < floor else x) for p, x in run[key].items()}


@functools.lru_cache(maxsize=64)
def _confirmed(terms, digits, criterion, model):
    """Two full runs with different guard digits; every value must round to the same ``digits`` digits."""
    guard = 10 + terms // 2
    for _ in range(6):
        first, second = (_numeric(terms, d, criterion, model)
                         for d in bar((digits + guard, digits + 2 * guard), desc="coefficients, 2 runs"))
        # a coefficient below the first run's absolute accuracy in both runs is zero to that accuracy
        # (C_10 of hertz-dashpot is, to 50 digits): it is reported as 0, not as digits of noise
        floor = mpmath.mpf(10) ** -(digits + guard - 8)
        pairs = list(zip(_values(first), _values(second), strict=True))
        # a value on a rounding tie (T_14 of the linear spring is the dyadic 0.0000127851963043212890625) may
        # round either way in the two runs: agreement to 6 digits beyond those asked for settles it
        close = mpmath.mpf(10) ** -(digits + 6)
        if all(decimal(x, digits) == decimal(y, digits) or (abs(x) < floor and abs(y) < floor)
               or abs(x - y) <= close * abs(y) for x, y in pairs):
            _zero_noise(second, floor)
            second["info"] = dict(second["info"], checked_against_dps=digits + guard)
            return second
        guard *= 2
    raise ArithmeticError(f"could not confirm {digits} digits for {terms} terms")  # pragma: no cover


def coefficients(terms, digits=20):
    """``C_1..C_K`` and ``T_1..T_K`` with every printed digit checked.

    Parameters
    ----------
    terms : int
        K, from 1 to :data:`MAX_TERMS`.
    digits : int
        Significant digits, from 1 to :data:`MAX_DIGITS`.

    Returns
    -------
    Expansion
        The paper's law, criterion xi; in the paper's notation ``C``, ``T`` (tuples of ``mpmath.mpf``,
        ``C[k - 1]`` is ``C_k``) and ``theta_c0``; ``paper_strings()`` gives them as decimal strings of
        ``digits`` significant digits.

    Raises
    ------
    ValueError
        If ``terms`` or ``digits`` is out of range.

    Examples
    --------
    >>> r = coefficients(3, 25)
    >>> C, T, theta = r.paper_strings()
    >>> C
    ['1.153448858095288799130567', '0.7982665609447954062502613', '0.5228825680884149638984915']
    >>> T[0], theta
    ('0.1153448858095288799130567', '3.218065459719043084535930')
    """
    terms, digits = check_terms(terms), check_digits(digits)
    minutes = estimated_seconds(terms, digits) / 60
    if minutes > MAX_MINUTES:
        raise InputError(f"terms = {terms} with digits = {digits} would take about {minutes:.0f} minutes "
                         f"(limit {MAX_MINUTES}); lower the number of terms or the digits", name="terms",
                         also=("digits",))
    return _coefficients(terms, digits)


#: Requests estimated to take longer than this many minutes are refused.
MAX_MINUTES = 10


def estimated_seconds(terms, digits):
    """Rough run time of :func:`coefficients` on this project's 2-core machine (fit to the benchmark).

    Examples
    --------
    >>> 1 < estimated_seconds(20, 50) < 5
    True
    """
    effective = digits + 20 + terms  # working digits of the confirming run
    return 2.2 * (terms / 20) ** 2.6 * (effective / 90) ** 2.8


def estimated_minutes(model, terms, digits, criterion="xi"):
    """Predicted run time of :func:`expansion` in minutes, made before the work (requests over
    :data:`MAX_MINUTES` are refused at once).

    The fit of :func:`estimated_seconds` times the model's kernel cost, plus for the force criterion its
    exact departure series (54 s for u^60 on this machine, growing like q^4.7), plus for members whose
    Theta-series converges slowly (the probe of :func:`derivation.stages.values.truncation_probe`, a fraction of
    a second) the predicted time of that series at the truncation they need, in both confirming runs.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> estimated_minutes(model_from("a=6,b=6"), 40, 60) > MAX_MINUTES > estimated_minutes(model_from("a=2,b=1"), 20, 30)
    True
    """
    extra = 54 * ((4 * terms // 5) / 48) ** 4.7 if criterion == "force" else 0
    seconds = estimated_seconds(terms, digits) * kernels(model).cost + extra
    if not model.fast_kernels and slow_rows(model):  # the fit above holds for the others
        guard = 10 + terms // 2
        seconds += sum(values_seconds(model, terms, d) for d in (digits + guard, digits + 2 * guard))
    return seconds / 60


@functools.lru_cache(maxsize=32)
def _coefficients(terms, digits):
    return _xi_expansion(Fraction(terms), digits, "xi", VISCOELASTIC, _confirmed(terms, digits, "xi", VISCOELASTIC))


def _xi_expansion(top, digits, criterion, model, r):
    e = {Fraction(k): c if k % 2 == 0 else _negated(c) for k, c in enumerate(r["C"], 1)}
    d = {Fraction(k): t for k, t in enumerate(r["T"], 1)}
    return Expansion(model, criterion, top, digits, e, d, r["theta"], r["info"])


@dataclass(frozen=True)
class Expansion:
    """``eps(u) = 1 + sum_p e_p u^p`` and ``duration(u) = T_0 (1 + sum_p d_p u^p)`` for a model and a criterion.

    The paper's notation is a view of the same numbers (criterion xi, integer powers): ``C_k = (-1)^k e_k``,
    ``T_k = d_k`` and ``Theta_c0 = T_0`` (:attr:`C`, :attr:`T`, :attr:`theta_c0`, :meth:`paper_strings`).

    Parameters
    ----------
    model : derivation.model.Model
        The contact model.
    criterion : str
        How the collision ends, ``"xi"`` or ``"force"``.
    max_power : Fraction
        Every power ``p <= max_power`` is present.
    digits : int
        The checked significant digits of every value.
    eps_terms, duration_terms : dict
        ``{p: value}`` (Fraction powers, signed mpmath values with ``digits``
        checked digits).
    T_0 : mpmath.mpf
        The undamped duration in scaled time (``Theta_c0``).
    info : dict
        Working precision and truncation of the accepted computation.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> r = expansion(2, 12, model=model_from("tsuji"))
    >>> r.paper_strings()[0], r.terms
    (['1.40496294621', '0.986960440109'], 2)
    """
    model: object
    criterion: str
    max_power: object
    digits: int
    eps_terms: dict
    duration_terms: dict
    T_0: object
    info: dict = field(default_factory=dict, compare=False)

    def strings(self):
        """``(eps_terms, duration_terms, T_0)`` with exact rational keys ("5/2") and decimal strings."""
        d = self.digits
        return ({str(p): decimal(v, d) for p, v in self.eps_terms.items()},
                {str(p): decimal(v, d) for p, v in self.duration_terms.items()}, decimal(self.T_0, d))

    @property
    def terms(self):
        """K, the highest integer power of u present."""
        return int(self.max_power)

    def _integer_powers(self):
        if self.criterion != "xi":
            raise InputError(f"criterion: C_k and T_k are the coefficients of the criterion xi; the criterion "
                             f"{self.criterion} has fractional powers (use eps_terms and duration_terms)", name="criterion")
        return range(1, self.terms + 1)

    @property
    def C(self):
        """``(C_1, ..., C_K)``, ``eps = 1 - C_1 u + C_2 u^2 - ...`` (criterion xi)."""
        return tuple(_negated(self.eps_terms[Fraction(k)]) if k % 2 else self.eps_terms[Fraction(k)]
                     for k in self._integer_powers())

    @property
    def T(self):
        """``(T_1, ..., T_K)``, ``t_c = Theta_c0 (1 + T_1 u + T_2 u^2 + ...)`` in scaled time (criterion xi)."""
        return tuple(self.duration_terms[Fraction(k)] for k in self._integer_powers())

    @property
    def theta_c0(self):
        """``Theta_c0``, the undamped duration in scaled time (:attr:`T_0`)."""
        return self.T_0

    def paper_strings(self):
        """``(C, T, theta_c0)`` as decimal strings of :attr:`digits` significant digits (criterion xi)."""
        d = self.digits
        return [decimal(c, d) for c in self.C], [decimal(t, d) for t in self.T], decimal(self.T_0, d)


def expansion(max_power, digits=20, criterion="xi", model=VISCOELASTIC):
    """The series of eps and of the duration for a separation criterion, every power ``p <= max_power``.

    Parameters
    ----------
    max_power : int, Fraction or str
        Highest power of u (an integer K gives every power up to u^K, half-integers included
        for the criterion ``force``); at most :data:`MAX_TERMS`.
    digits : int
        Significant digits, each checked by a second run with more guard digits.
    criterion : {"xi", "force"}
        How the collision ends (CONVENTIONS.md).
    model : str or derivation.model.Model
        A named contact model or ``"a=P,b=Q"`` (:func:`derivation.model.model_from`).

    Returns
    -------
    Expansion

    Examples
    --------
    For ``xi`` the terms are ``(-1)^k C_k`` and ``T_k``; for ``force`` the fractional powers start at 5/2
    with the exact ``4/15``:

    >>> e, d, T0 = expansion(3, 12).strings()
    >>> e["1"], d["1"]
    ('-1.15344885810', '0.115344885810')
    >>> e, d, T0 = expansion(3, 12, "force").strings()
    >>> list(e), e["5/2"]
    (['1', '2', '5/2', '3'], '0.266666666667')
    >>> d["1"]  # T_1 - 1/Theta_c0: the spheres part about u earlier
    '-0.195400812970'

    Hunt-Crossley's eps has rational coefficients (its relation separates), ``1 - 2u/3 + 4u^2/9 - ...``
    (:func:`derivation.stages.closed_forms.hunt_crossley_eps`):

    >>> from derivation.model import model_from
    >>> expansion(2, 12, model=model_from("hunt-crossley")).strings()[0]
    {'1': '-0.666666666667', '2': '0.444444444444'}
    """
    top = rational(max_power, "max_power")
    if not 1 <= top <= MAX_TERMS:
        raise InputError(f"max_power must be between 1 and {MAX_TERMS}, got {top}", name="max_power")
    digits = check_digits(digits)
    terms = int(top)
    minutes = estimated_minutes(model, terms, digits, criterion)
    if minutes > MAX_MINUTES:
        raise InputError(f"max_power = {top} with digits = {digits} would take about {minutes:.0f} minutes "
                         f"(limit {MAX_MINUTES}) for the model {model.name}; lower one of them", name="max_power",
                         also=("digits",))
    # with a <= b both criteria end the collision at the same moment (separation.departs)
    force = criterion == "force" and departs(model)
    r = _confirmed(terms, digits, "force" if force else "xi", model)
    if force:
        e = {p: v for p, v in r["eps_terms"].items() if p <= top}
        d = {p: v for p, v in r["duration_terms"].items() if p <= top}
    else:
        return _xi_expansion(top, digits, criterion, model, r)
    return Expansion(model, criterion, top, digits, e, d, r["theta"], r["info"])


def exact_expansion(max_power, criterion="xi"):
    """Exact ``e_p`` and ``d_p`` in the symbols ``C_k``, ``T_k`` and ``Theta_c0`` (and exact rationals).

    The ``C_k``, ``T_k`` themselves have exact forms in the ``x_j^(n)(h)``
    (:func:`exact_coefficients`); the force criterion adds only rationals (its
    departure series, :mod:`derivation.stages.separation`).

    Examples
    --------
    >>> e, d = exact_expansion(4, "force")
    >>> e["5/2"], e["7/2"], d["1"]
    (4/15, -2*C_1/5, T_1 - 1/Theta_c0)
    """
    import sympy  # heavy: only the exact expressions need it

    top = rational(max_power, "max_power")
    terms = int(top)
    C = sympy.symbols(f"C_1:{terms + 1}")
    T = sympy.symbols(f"T_1:{terms + 1}")
    theta = sympy.Symbol("Theta_c0", positive=True)
    eps = [sympy.Integer(1)] + [(-1) ** k * C[k - 1] for k in range(1, terms + 1)]
    tau = [theta] + [theta * t for t in T]
    if criterion == "xi":
        return ({str(k): eps[k] for k in range(1, terms + 1)}, {str(k): T[k - 1] for k in range(1, terms + 1)})
    e, d = force_series(eps, tau, terms, convert=sympy.Rational)
    return ({str(p): sympy.expand(v) for p, v in e.items() if p <= top},
            {str(p): sympy.expand(v / theta) for p, v in d.items() if p <= top and Fraction(p) > 0})


def _tidy(expr):
    import sympy  # heavy: only the exact expressions need it

    num, den = sympy.fraction(sympy.together(sympy.expand(expr)))
    return sympy.expand(num) / sympy.factor(den)


def exact_coefficients(terms):
    """Exact ``C_k`` and ``T_k`` in the values ``x_j^(n)(h)``, ``h = Theta_c0/2``.

    Parameters
    ----------
    terms : int
        K, from 1 to :data:`MAX_EXACT_TERMS`.

    Returns
    -------
    (list, list, sympy.Symbol)
        sympy expressions ``C_1..C_K``, ``T_1..T_K`` and the symbol ``h`` they
        contain; the other symbols are named ``x_j(h)``, ``x_j'(h)``, ...

    Examples
    --------
    The corrected eq. (Cdef) of the paper and eq. (Thetac):

    >>> C, T, h = exact_coefficients(2)
    >>> C
    [-5*x_1(h)/(2*x_0(h)), 15*x_1(h)**2/(4*x_0(h)**2)]
    >>> T[0]
    -x_1(h)/(4*x_0(h))
    """
    import sympy  # heavy: only the exact expressions need it

    terms = check_terms(terms, MAX_EXACT_TERMS)
    h = sympy.Symbol("h", positive=True)
    eps, tau = _pipeline(symbolic_table(terms), terms, h)
    C, T = _C_T(eps, tau, h, terms)
    return [_tidy(c) for c in C], [_tidy(t) for t in T], h
