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

import mpmath

from ..checks import integer
from ..progress import bar
from .closed_forms import theta_c0
from .inverse_collision import duration_series, restitution_series
from .turning_point import shift_of_maximum, symbolic_table, value_at_maximum
from .values import derivative_table, values_at_half_time

__all__ = [
    "MAX_TERMS",
    "MAX_DIGITS",
    "MAX_EXACT_TERMS",
    "Coefficients",
    "coefficients",
    "exact_coefficients",
    "decimal",
    "check_terms",
    "check_digits",
    "estimated_seconds",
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
    ValueError: terms must be between 1 and 60, got 0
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


@dataclass(frozen=True)
class Coefficients:
    """``C_1..C_K``, ``T_1..T_K`` and ``Theta_c0`` with ``digits`` correct digits.

    Attributes
    ----------
    terms, digits : int
    C, T : tuple of mpmath.mpf
        ``C[k - 1]`` is ``C_k``.
    theta_c0 : mpmath.mpf
    info : dict
        Working precision and truncation used by the accepted computation.
    """

    terms: int
    digits: int
    C: tuple
    T: tuple
    theta_c0: object
    info: dict = field(default_factory=dict, compare=False)

    def strings(self):
        """The numbers as decimal strings: ``(C, T, theta_c0)``."""
        d = self.digits
        return ([decimal(c, d) for c in self.C], [decimal(t, d) for t in self.T], decimal(self.theta_c0, d))


def _pipeline(V, terms, h):
    delta = shift_of_maximum(V, terms)
    M = value_at_maximum(V, delta, terms)
    eps = restitution_series(M, terms)
    tau = duration_series(h, delta, eps, terms)
    C = [(-1) ** k * eps[k] for k in range(1, terms + 1)]
    T = [tau[k] / (2 * h) for k in range(1, terms + 1)]
    return C, T, delta, M, eps


def _numeric(terms, dps):
    X, dX, info = values_at_half_time(terms, dps)
    with mpmath.workdps(dps):  # the entry point sets the precision; the stages use it
        V = derivative_table(X, dX, terms)
        h = theta_c0(dps) / 2
        C, T, *_ = _pipeline(V, terms, h)
        return C, T, 2 * h, dict(info, dps=dps)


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
    Coefficients

    Raises
    ------
    ValueError
        If ``terms`` or ``digits`` is out of range.

    Examples
    --------
    >>> r = coefficients(3, 25)
    >>> C, T, theta = r.strings()
    >>> C
    ['1.153448858095288799130567', '0.7982665609447954062502613', '0.5228825680884149638984915']
    >>> T[0], theta
    ('0.1153448858095288799130567', '3.218065459719043084535930')
    """
    terms, digits = check_terms(terms), check_digits(digits)
    minutes = estimated_seconds(terms, digits) / 60
    if minutes > MAX_MINUTES:
        raise ValueError(f"terms = {terms} with digits = {digits} would take about {minutes:.0f} minutes "
                         f"(limit {MAX_MINUTES}); lower the number of terms or the digits")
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


@functools.lru_cache(maxsize=32)
def _coefficients(terms, digits):
    guard = 10 + terms // 2
    for _ in range(6):
        runs = [_numeric(terms, d) for d in bar((digits + guard, digits + 2 * guard), desc="coefficients, 2 runs")]
        first, second = runs
        s1 = [decimal(x, digits) for x in first[0] + first[1] + [first[2]]]
        s2 = [decimal(x, digits) for x in second[0] + second[1] + [second[2]]]
        if s1 == s2:
            C, T, theta, info = second
            info = dict(info, checked_against_dps=digits + guard)
            return Coefficients(terms, digits, tuple(C), tuple(T), theta, info)
        guard *= 2
    raise ArithmeticError(f"could not confirm {digits} digits for {terms} terms")  # pragma: no cover


def _tidy(expr):
    import sympy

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
    import sympy

    terms = check_terms(terms, MAX_EXACT_TERMS)
    h = sympy.Symbol("h", positive=True)
    C, T, *_ = _pipeline(symbolic_table(terms), terms, h)
    return [_tidy(c) for c in C], [_tidy(t) for t in T], h
