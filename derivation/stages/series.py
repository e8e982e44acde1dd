r"""Stage 1: the :math:`\sqrt{\Theta}` series of :math:`\eta` and :math:`x`.

The paper (eqs. (initial), (xtoeta), (etaeq)) writes the scaled compression as
``x(Theta) = v^(4/5) Theta (1 + eta(Theta))``.  With ``X = x / v^(4/5)`` the
equation of motion becomes

    X'' + u sqrt(X) X' + X^(3/2) = 0,   X(0) = 0,  X'(0) = 1,   u = alpha v^(1/5),

so ``eta`` depends on ``Theta`` and the single parameter ``u`` only.  Every term
of ``eta`` has the form ``c[j, n] u^j Theta^((3 j + 5 n) / 2)``: ``eta`` is an
ordinary power series in ``s = u Theta^(3/2)`` and ``w = Theta^(5/2)``.  Putting
``Q = 1 + eta``, ``S = sqrt(Q)`` and ``D = Theta d(eta)/dTheta`` into
``Theta * (etaeq)`` gives, with ``p = (3 j + 5 n) / 2``, the explicit recurrence

    p (p + 1) c[j, n] = -( (S (D + Q))[j - 1, n] + (S Q)[j, n - 1] ),
    2 S[j, n] = c[j, n] - sum' S[a, b] S[j - a, n - b],

where products are Cauchy products in ``(s, w)`` and ``sum'`` leaves out the two
terms that contain ``S[j, n]``.  It is carried out over any down-closed set of
indices with exact rationals (:class:`fractions.Fraction`); the same kernel runs in
fixed-point integers for high-precision evaluation (:mod:`derivation.stages.values`).

Exact arithmetic with Python's rationals was chosen over sympy's polynomial
rings: the recurrence is a structured double convolution, not a generic ring
operation, and avoiding the sympy import keeps ``derivation series`` fast; sympy
is imported only to build expressions (:func:`eta_expr`, :func:`x_expr`).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from math import lcm
from operator import mul

import numpy as np

from ..checks import InputError, rational
from ..progress import bar

__all__ = [
    "MAX_POWER",
    "Term",
    "eta_coefficients",
    "model_recurrence",
    "eta_terms",
    "x_terms",
    "x_components",
    "eta_expr",
    "x_expr",
    "parse_power",
    "evaluate_x",
    "residual_powers",
    "eta_recurrence",
]

#: Largest order (power of Theta) accepted by the public functions.  Order 150
#: holds about 3,000 terms of eta and takes about a minute (order 100: 8 s; the
#: time grows like the fifth power of the order, as the rationals lengthen);
#: nothing in the derivation needs more (high-precision evaluation uses
#: :mod:`derivation.stages.values`).
MAX_POWER = Fraction(150)


@dataclass(frozen=True, order=True)
class Term:
    """One term ``coefficient * alpha**alpha * v**v * Theta**theta``.

    Parameters
    ----------
    theta : Fraction
        Power of Theta.
    alpha : int
        Power of alpha (equal to the power of ``u = alpha v^(1/5)``).
    v : Fraction
        Power of v.
    coefficient : Fraction
        Exact rational coefficient.
    """
    theta: Fraction
    alpha: int
    v: Fraction
    coefficient: Fraction

    def as_dict(self) -> dict:
        """Return the term in the JSON shape of CONVENTIONS.md.

        Examples
        --------
        >>> Term(Fraction(5, 2), 1, Fraction(1), Fraction(-4, 15)).as_dict()
        {'alpha': 1, 'v': '1', 'theta': '5/2', 'coefficient': '-4/15'}
        """
        return {
            "alpha": self.alpha,
            "v": str(self.v),
            "theta": str(self.theta),
            "coefficient": str(self.coefficient),
        }


def parse_power(max_power, name: str = "max_power") -> Fraction:
    """Check an order (a power of Theta) and return it as an exact Fraction.

    Parameters
    ----------
    max_power : int, Fraction or str
        A positive integer or half-integer, for example ``5``, ``"11/2"`` or
        ``"5.5"``; at most :data:`MAX_POWER`.
    name : str
        Argument name used in the error message.

    Returns
    -------
    Fraction

    Raises
    ------
    ValueError
        If ``max_power`` is not a positive multiple of 1/2 up to MAX_POWER.

    Examples
    --------
    >>> parse_power("5.5")
    Fraction(11, 2)
    >>> parse_power(0)
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: max_power must be positive, got 0
    """
    value = rational(max_power, name)
    if value <= 0:
        raise InputError(f"{name} must be positive, got {value}", name=name)
    if (2 * value).denominator != 1:
        raise InputError(f"{name} must be a multiple of 1/2, got {value}", name=name)
    if value > MAX_POWER:
        raise InputError(f"{name} must be at most {MAX_POWER}, got {value}", name=name)
    return value


# ---------------------------------------------------------------------------
# the kernel
# ---------------------------------------------------------------------------


def _exact_dot(xs, ys):
    return sum(map(mul, xs, ys), Fraction(0))


def eta_recurrence(nmax, dot=_exact_dot, scale=None, one=Fraction(1), shift_s=None, shift_w=None):
    """Run the (s, w) recurrence of the module docstring over a down-closed set.

    This is the one kernel behind the exact series and the fixed-point
    evaluation; most users want :func:`eta_coefficients` instead.

    Parameters
    ----------
    nmax : list of int
        ``nmax[j]`` is the largest power of ``w`` kept at power ``j`` of ``s``;
        it must not increase with ``j``.
    dot : callable
        ``dot(xs, ys)``, the sum of products in the number domain.
    scale : callable, optional
        ``scale(x, num, den)`` returns ``x * num / den``; exact by default.
    one : number
        The domain's one.
    shift_s, shift_w : callable, optional
        Multiplication by the value of ``s`` (resp. ``w``) per unit power, used
        to evaluate the series at a point; identity (formal series) by default.

    Returns
    -------
    list of list
        ``Q[j][n]`` the coefficients of ``1 + eta`` (so ``Q[0][0] == one``).

    Examples
    --------
    >>> Q = eta_recurrence([1, 0])
    >>> Q[0][1], Q[1][0]
    (Fraction(-4, 35), Fraction(-4, 15))
    """
    if scale is None:
        def scale(x, num, den):
            return x * num / den
    jmax = len(nmax) - 1
    if any(nmax[j + 1] > nmax[j] for j in range(jmax)):
        raise InputError("nmax must not increase with j", name="nmax")
    zero = one - one
    Q = [[zero] * (nmax[j] + 1) for j in range(jmax + 1)]
    S = [[zero] * (nmax[j] + 1) for j in range(jmax + 1)]
    DQ = [[zero] * (nmax[j] + 1) for j in range(jmax + 1)]  # D + Q
    Q[0][0] = S[0][0] = DQ[0][0] = one
    # reversed rows, kept up to date, so that Cauchy sums are plain dot products
    Srev = [[] for _ in range(jmax + 1)]
    Srev[0] = [one]

    def cauchy(A, j, n):
        # (S * A)[j, n] with A a table of the same shape
        total = zero
        for a in range(j + 1):
            row = A[j - a]
            # sum_b S[a][b] * A[j-a][n-b]; S[a] has entries 0..n available
            srow = Srev[a]
            total += dot(srow[len(srow) - 1 - n:], row[: n + 1])
        return total

    for j in bar(range(jmax + 1), desc="series rows"):
        for n in range(nmax[j] + 1):
            if j == 0 and n == 0:
                continue
            acc = zero
            if j >= 1:
                v1 = cauchy(DQ, j - 1, n)
                acc += shift_s(v1) if shift_s else v1
            if n >= 1:
                v2 = cauchy(Q, j, n - 1)
                acc += shift_w(v2) if shift_w else v2
            q = 3 * j + 5 * n
            c = scale(-acc, 4, q * (q + 2))
            Q[j][n] = c
            DQ[j][n] = scale(c, q + 2, 2)
            # 2 S[j][n] = c - sum over (a,b) != (0,0),(j,n) of S[a][b] S[j-a][n-b]
            sq = zero
            for a in range(j + 1):
                srow = Srev[a]
                other = S[j - a]
                lo = 1 if a == 0 else 0
                hi = n - 1 if a == j else n
                if hi < lo:
                    continue
                # S[a][b] for b in lo..hi paired with S[j-a][n-b]
                sq += dot(srow[len(srow) - 1 - hi: len(srow) - lo], other[n - hi: n - lo + 1])
            S[j][n] = scale(c - sq, 1, 2)
            Srev[j].insert(0, S[j][n])
    return Q


def _weights(model):
    # integer weights: p(j, n) = (j WB + n WA) / L

    wb, wa = model.weights
    L = lcm(wb.denominator, wa.denominator)
    return int(wb * L), int(wa * L), L


def model_recurrence(model, nmax, dot=_exact_dot, scale=None, one=Fraction(1), shift_s=None, shift_w=None):
    r"""The recurrence of eta for any member ``X'' + X^a + u X^b X' = 0`` of the family (CONVENTIONS.md).

    With ``X = Theta Q``, ``Q = 1 + eta`` and ``D = Theta d(eta)/dTheta``, every
    term of ``eta`` is ``c[j, n] u^j Theta^p``, ``p = j (b + 1) + n (a + 1)``: a
    power series in ``s = u Theta^(b+1)`` and ``w = Theta^(a+1)`` with

        p (p + 1) c[j, n] = -( (Q^a)[j, n - 1] + (Q^b (D + Q))[j - 1, n] ).

    The powers ``Q^a`` and ``Q^b`` are built alongside by J. C. P. Miller's
    recurrence for the grading ``p`` (``Q E(Q^r) = r Q^r E(Q)`` with
    ``E = Theta d/dTheta``, which multiplies a term by its ``p``), so no square
    root or other special function is needed; exponents 0 and 1 cost nothing.
    For the viscoelastic law (``a = 3/2``, ``b = 1/2``) :func:`eta_recurrence`
    does the same faster with one square root; the tests check that the two agree.

    Parameters
    ----------
    model : derivation.model.Model
    nmax, dot, scale, one, shift_s, shift_w
        As for :func:`eta_recurrence`; ``shift_s`` multiplies by the value of
        ``u Theta^(b+1)``, ``shift_w`` by that of ``Theta^(a+1)``.

    Returns
    -------
    list of list
        ``Q[j][n]``, the coefficients of ``1 + eta``.

    Examples
    --------
    The linear spring-dashpot, ``X = e^(-u t/2) sin(w t)/w``: ``eta`` starts
    ``-u Theta/2 - Theta^2/6 + u^2 Theta^2/6``.

    >>> from derivation.model import MODELS
    >>> Q = model_recurrence(MODELS["linear"], [1, 1, 0])
    >>> Q[1][0], Q[0][1], Q[2][0]
    (Fraction(-1, 2), Fraction(-1, 6), Fraction(1, 6))
    """
    if scale is None:
        def scale(x, num, den):
            return x * num / den
    jmax = len(nmax) - 1
    if any(nmax[j + 1] > nmax[j] for j in range(jmax)):
        raise InputError("nmax must not increase with j", name="nmax")
    WB, WA, L = _weights(model)
    zero = one - one

    def table():
        return [[zero] * (nmax[j] + 1) for j in range(jmax + 1)]

    Q, DQ, EQ = table(), table(), table()
    Q[0][0] = DQ[0][0] = one

    def cauchy(A, B, j, n):
        # sum over i <= j, m <= n of A[i][m] B[j - i][n - m]
        return sum((dot(A[i][: n + 1], B[j - i][n::-1]) for i in range(j + 1)), zero)

    class _Power:
        # Q^r for r = num/den, with its graded copy E(Q^r) for Miller's recurrence
        def __init__(self, r):
            self.r = Fraction(r)
            if self.r == 0:
                self.P = table()
                self.P[0][0] = one
            elif self.r == 1:
                self.P = Q
            else:
                self.P, self.EP = table(), table()
                self.P[0][0] = one

        def update(self, j, n, weight):
            if self.r in (0, 1):
                return
            num, den = self.r.numerator, self.r.denominator
            total = num * cauchy(EQ, self.P, j, n) - den * cauchy(Q, self.EP, j, n)
            value = scale(total, 1, den * weight)
            self.P[j][n] = value
            self.EP[j][n] = value * weight

    power_a, power_b = _Power(model.a), _Power(model.b)
    B = table()  # Q^b (D + Q)
    B[0][0] = one
    for j in bar(range(jmax + 1), desc="series rows"):
        for n in range(nmax[j] + 1):
            if j == 0 and n == 0:
                continue
            acc = zero
            if j >= 1:
                acc += shift_s(B[j - 1][n]) if shift_s else B[j - 1][n]
            if n >= 1:
                v = power_a.P[j][n - 1]
                acc += shift_w(v) if shift_w else v
            P = j * WB + n * WA
            c = scale(-acc, L * L, P * (P + L))
            Q[j][n] = c
            DQ[j][n] = scale(c, P + L, L)
            EQ[j][n] = c * P
            power_a.update(j, n, P)
            power_b.update(j, n, P)
            B[j][n] = cauchy(power_b.P, DQ, j, n)
    return Q


def _nmax_for_power(max_power: Fraction) -> list[int]:
    # terms (j, n) with (3 j + 5 n) / 2 <= max_power
    limit = int(2 * max_power)
    return [(limit - 3 * j) // 5 for j in range(limit // 3 + 1)]


_CACHE: dict = {"max_power": Fraction(0), "coefficients": {}}


def _coefficients(max_power: Fraction) -> dict[tuple[int, int], Fraction]:
    # the largest table computed so far is kept; smaller orders are filtered from it
    if max_power > _CACHE["max_power"]:
        nmax = _nmax_for_power(max_power)
        Q = eta_recurrence(nmax)
        _CACHE["coefficients"] = {
            (j, n): Q[j][n] for j in range(len(nmax)) for n in range(nmax[j] + 1) if (j, n) != (0, 0)
        }
        _CACHE["max_power"] = max_power
    limit = 2 * max_power
    return {k: c for k, c in _CACHE["coefficients"].items() if 3 * k[0] + 5 * k[1] <= limit}


def eta_coefficients(max_power) -> dict[tuple[int, int], Fraction]:
    """Exact coefficients of ``eta = sum c[j, n] u^j Theta^((3 j + 5 n)/2)``.

    Parameters
    ----------
    max_power : int, Fraction or str
        Keep every term whose power of Theta is at most ``max_power``.

    Returns
    -------
    dict
        ``{(j, n): c}`` with Fraction values, zero terms included except
        ``(0, 0)``.

    Examples
    --------
    >>> c = eta_coefficients(4.5)
    >>> c[1, 0], c[0, 1], c[2, 0], c[1, 1], c[3, 0]
    (Fraction(-4, 15), Fraction(-4, 35), Fraction(1, 15), Fraction(3, 70), Fraction(-38, 2475))
    """
    return _coefficients(parse_power(max_power))


def eta_terms(max_power) -> list[Term]:
    """Terms of ``eta`` with power of Theta at most ``max_power``, in the paper's variables.

    The power of ``u = alpha v^(1/5)`` is split into ``alpha^j v^(j/5)``.

    Parameters
    ----------
    max_power : int, Fraction or str
        Highest power of Theta kept.

    Returns
    -------
    list of Term
        Sorted by power of Theta, then of alpha.

    Examples
    --------
    >>> [str(t.coefficient) for t in eta_terms(3)]
    ['-4/15', '-4/35', '1/15']
    >>> eta_terms(3)[0]
    Term(theta=Fraction(3, 2), alpha=1, v=Fraction(1, 5), coefficient=Fraction(-4, 15))
    """
    terms = [
        Term(Fraction(3 * j + 5 * n, 2), j, Fraction(j, 5), c)
        for (j, n), c in eta_coefficients(max_power).items()
        if c != 0
    ]
    return sorted(terms)


def x_terms(max_power) -> list[Term]:
    """Terms of ``x = v^(4/5) Theta (1 + eta)`` with power of Theta at most ``max_power``.

    Parameters
    ----------
    max_power : int, Fraction or str
        Highest power of Theta kept (at least 1 for a non-empty result).

    Returns
    -------
    list of Term
        Sorted by power of Theta, then of alpha; each with its exact rational coefficient.

    Examples
    --------
    >>> for t in x_terms("11/2"):
    ...     print(t.coefficient, t.alpha, t.v, t.theta)
    1 0 4/5 1
    -4/15 1 1 5/2
    -4/35 0 4/5 7/2
    1/15 2 6/5 4
    3/70 1 1 5
    -38/2475 3 7/5 11/2
    """
    max_power = parse_power(max_power)
    terms = [Term(Fraction(1), 0, Fraction(4, 5), Fraction(1))] if max_power >= 1 else []
    terms += [
        Term(t.theta + 1, t.alpha, t.v + Fraction(4, 5), t.coefficient)
        for t in eta_terms(max_power)
        if t.theta + 1 <= max_power
    ]
    return sorted(terms)


def _symbols():
    import sympy  # heavy: sympy's import costs about a second

    return sympy.symbols("alpha v Theta", positive=True)


def _expr(terms):
    import sympy  # heavy: sympy's import costs about a second

    alpha, v, Theta = _symbols()
    return sympy.Add(
        *[
            sympy.Rational(t.coefficient.numerator, t.coefficient.denominator)
            * alpha**t.alpha
            * v ** sympy.Rational(t.v.numerator, t.v.denominator)
            * Theta ** sympy.Rational(t.theta.numerator, t.theta.denominator)
            for t in terms
        ]
    )


def eta_expr(max_power):
    """``eta`` as a sympy expression in the positive symbols ``alpha, v, Theta``.

    Examples
    --------
    >>> import sympy
    >>> alpha, v, Theta = sympy.symbols("alpha v Theta", positive=True)
    >>> u = alpha * v**sympy.Rational(1, 5)
    >>> eta_expr(3) == sympy.expand(-sympy.Rational(4, 15) * u * Theta**sympy.Rational(3, 2)
    ...     - sympy.Rational(4, 35) * Theta**sympy.Rational(5, 2) + u**2 * Theta**3 / 15)
    True
    """
    return _expr(eta_terms(max_power))


def x_expr(max_power):
    """``x`` as a sympy expression in the positive symbols ``alpha, v, Theta``.

    Examples
    --------
    >>> import sympy
    >>> alpha, v, Theta = sympy.symbols("alpha v Theta", positive=True)
    >>> sympy.expand(x_expr(4) - v**sympy.Rational(4, 5) * Theta * (1 + eta_expr(3)))
    0
    """
    return _expr(x_terms(max_power))


def x_components(max_power) -> list:
    """The paper's ``x_0, x_1, ...`` of eq. (xkdef), ``x = sum alpha^k v^((4+k)/5) x_k``.

    Parameters
    ----------
    max_power : int, Fraction or str
        Highest power of Theta kept.

    Returns
    -------
    list of sympy expressions in ``Theta``
        ``result[k]`` is ``x_k(Theta)``.

    Examples
    --------
    >>> import sympy
    >>> Theta = sympy.Symbol("Theta", positive=True)
    >>> x0, x1, x2 = x_components(6)[:3]
    >>> x1 == -sympy.Rational(4, 15) * Theta**sympy.Rational(5, 2) + sympy.Rational(3, 70) * Theta**5
    True
    >>> x2
    Theta**4/15
    """
    import sympy  # heavy: sympy's import costs about a second

    _, _, Theta = _symbols()
    terms = x_terms(max_power)
    kmax = max(t.alpha for t in terms)
    parts = [[] for _ in range(kmax + 1)]
    for t in terms:
        parts[t.alpha].append(sympy.Rational(t.coefficient.numerator, t.coefficient.denominator)
                              * Theta ** sympy.Rational(t.theta.numerator, t.theta.denominator))
    return [sympy.Add(*p) for p in parts]


def evaluate_x(theta, u, max_power=40):
    """``X = x / v^(4/5) = Theta (1 + eta)`` in floats from the exact series (numpy, vectorised in theta).

    Parameters
    ----------
    theta : float or array
        Scaled time; the series converges for ``Theta`` below about ``Theta_c0``.
    u : float
        ``alpha v^(1/5)``.
    max_power : int or Fraction
        Highest power of Theta kept.

    Examples
    --------
    >>> round(float(evaluate_x(1.0, 0.0)), 12)   # undamped, Theta = 1
    0.891223598735
    """
    th = np.asarray(theta, dtype=float)
    total = np.zeros_like(th)
    for (j, n), c in sorted(eta_coefficients(max_power).items(), key=lambda kv: -(3 * kv[0][0] + 5 * kv[0][1])):
        total = total + float(c) * u**j * th ** ((3 * j + 5 * n) / 2)
    return th * (1 + total)


def residual_powers(coefficients, max_power):
    """Powers of Theta in the residual of ``Theta^2 * (etaeq)`` for a truncated series, below ``max_power + 3``.

    An independent check of the recurrence: the series is substituted into
    eq. (etaeq) with sympy (``sympy.series`` for the square root), not through
    the recurrence.  For the coefficients of :func:`eta_coefficients` at
    ``max_power`` the first power is above ``max_power``.

    Parameters
    ----------
    coefficients : dict
        ``{(j, n): Fraction}`` as returned by :func:`eta_coefficients`.
    max_power : int or Fraction
        The highest power of Theta kept in ``coefficients``.

    Returns
    -------
    list of Fraction

    Examples
    --------
    >>> residual_powers(eta_coefficients(4), 4)[0]
    Fraction(9, 2)
    """
    import sympy  # heavy: sympy's import costs about a second

    max_power = Fraction(max_power)
    t, u = sympy.symbols("t u", positive=True)
    eta = sum(sympy.Rational(c.numerator, c.denominator) * u**j * t ** (3 * j + 5 * n)
              for (j, n), c in coefficients.items())
    N = int(2 * max_power) + 6
    root = sympy.series(sympy.sqrt(1 + eta), t, 0, N).removeO()

    def d(f):  # d/dTheta with Theta = t^2
        return sympy.diff(f, t) / (2 * t)

    res = (t**4 * d(d(eta)) + 2 * t**2 * d(eta) + u * t**5 * d(eta) * root
           + (u * t**3 + t**5) * sympy.expand((1 + eta) * root))
    poly = sympy.Poly(sympy.expand(res), t)
    return sorted(Fraction(m, 2) for (m,), c in poly.terms() if m < N and c != 0)
