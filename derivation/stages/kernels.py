r"""The kernels of the stages, and the one place that chooses them for a model.

Two stages have a fast kernel for the paper's law (``a = 3/2``, ``b = 1/2``: one square root where a general
member needs two Miller powers) and a general one for every member of the family:

* the recurrence of the Theta-series (:func:`derivation.stages.series.eta_recurrence` against
  :func:`derivation.stages.series.model_recurrence`), exact or in fixed point;
* the Taylor table of the derivatives at the half time ``h`` (a square root of a Taylor series whose
  coefficients are u-series, against Miller powers of it);

and the half duration ``h`` itself has a closed form for the paper's law (``Theta_c0 / 2``) besides its
Beta-function form.  :func:`kernels` makes the choice from :attr:`derivation.model.Model.fast_kernels`;
no other place in the package asks which law it works on.  The tests check the two kernels against each
other on the paper's law (the same exact table; the same derivatives to 1e-30).

Examples
--------
>>> from derivation.model import MODELS, VISCOELASTIC
>>> kernels(VISCOELASTIC).cost, kernels(MODELS["tsuji"]).cost
(1, 3)
>>> c = model_eta_coefficients(MODELS["hunt-crossley"], max_order=1)
>>> c[1, 0], c[0, 1]
(Fraction(-4, 35), Fraction(-4, 35))
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from fractions import Fraction

import mpmath

from ..checks import InputError
from . import powerseries as ps
from .closed_forms import half_duration, theta_c0
from .series import eta_recurrence, model_recurrence

__all__ = ["Kernels", "kernels", "model_eta_coefficients", "power_table", "Arithmetic", "MPMATH", "sympy_arithmetic"]


@dataclass(frozen=True)
class Kernels:
    """The kernels the stages run for one model.

    Attributes
    ----------
    recurrence : callable
        ``recurrence(nmax, **fixed_point_options)``, the table ``Q[j][n]`` of ``1 + eta``
        (:func:`derivation.stages.series.eta_recurrence` takes the same arguments).
    derivative_table : callable
        ``derivative_table(X, dX, terms)``, ``V[j][n] = x_j^(n)(h)`` at the ambient precision.
    half_duration : callable
        ``half_duration(dps)``: ``h``, half the undamped duration in scaled time.
    cost : int
        Run time relative to the fast kernels (the time estimates of the coefficients use it).
    """

    recurrence: object
    derivative_table: object
    half_duration: object
    cost: int


@functools.lru_cache(maxsize=64)
def kernels(model):
    """The kernels for ``model`` (a :class:`derivation.model.Model`): the fast ones where they apply."""
    if model.fast_kernels:
        return Kernels(eta_recurrence, _square_root_table, lambda dps: theta_c0(dps) / 2, 1)
    return Kernels(functools.partial(model_recurrence, model), functools.partial(power_table, model=model),
                   functools.partial(half_duration, model), 3)


@dataclass(frozen=True)
class Arithmetic:
    """The numbers a general kernel computes with: mpmath at the ambient precision, or exact (sympy).

    Attributes
    ----------
    zero, one : number
    of : callable
        A Fraction as such a number.
    root : callable
        ``root(c, r)``: ``c ** r`` for a Fraction r.
    """

    zero: object
    one: object
    of: object
    root: object


#: mpmath numbers at the ambient precision (the numeric stages).
MPMATH = Arithmetic(mpmath.mpf(0), mpmath.mpf(1), lambda f: mpmath.mpf(f.numerator) / f.denominator,
                    lambda c, r: c ** (mpmath.mpf(r.numerator) / r.denominator))


def sympy_arithmetic():
    """Exact sympy numbers (:mod:`derivation.stages.exact`); sympy is imported only here."""
    import sympy  # heavy: only the exact forms need it

    def of(f):
        return sympy.Rational(f.numerator, f.denominator)

    return Arithmetic(sympy.Integer(0), sympy.Integer(1), of, lambda c, r: c ** of(r))


class _TaylorPower:
    """``(sum_m A[m] tau^m)^r`` for a Taylor series whose coefficients are u-series, one tau-order at a time
    (Miller's recurrence in tau; ``A[0]`` has a non-zero constant term)."""

    def __init__(self, A, r, number=MPMATH):
        self.A, self.r, self.P, self.inv, self.number = A, Fraction(r), [], None, number

    def next(self, lu):
        # append the coefficient of tau^m, m = len(P), to u-order lu
        A, r, m, num = self.A, self.r, len(self.P), self.number
        if r == 1:
            self.P.append(_pad(A[m], lu, num))
            return
        if r == 0:
            self.P.append(_pad([num.one] if m == 0 else [], lu, num))
            return
        if m == 0:
            c0 = A[0][0]
            self.inv = ps.inverse(_pad(A[0], lu, num), lu)
            self.P.append([num.root(c0, r) * c for c in ps.power([x / c0 for x in _pad(A[0], lu, num)], r, lu)])
            return
        total = [num.zero] * (lu + 1)
        for i in range(1, m + 1):
            weight = r * i - (m - i)
            if weight:
                w = num.of(weight)
                prod = ps.mul(_pad(A[i], lu, num), _pad(self.P[m - i], lu, num), lu)
                total = [t + w * p for t, p in zip(total, prod, strict=True)]
        self.P.append([x / m for x in ps.mul(total, self.inv[: lu + 1], lu)])


def _pad(a, n, number=MPMATH):
    a = list(a[: n + 1])
    return a + [number.zero] * (n + 1 - len(a))


def power_table(X, dX, terms, model, number=MPMATH):
    """The general table ``V[j][n] = x_j^(n)(h)``: ``X^a`` and ``X^b`` as Miller powers of the Taylor series about h.

    Parameters
    ----------
    X, dX : list
        ``x_j(h)`` and ``x_j'(h)``, ``j <= terms`` (``dX[0]`` is set to an exact 0).
    terms : int
    model : derivation.model.Model
    number : Arithmetic
        :data:`MPMATH` (default) or :func:`sympy_arithmetic` (symbols and exact numbers).

    Examples
    --------
    The linear oscillator: ``x_0 = sin``, so ``x_0^(n)(pi/2)`` cycles 1, 0, -1, 0:

    >>> from derivation.model import MODELS
    >>> one = sympy_arithmetic().one
    >>> power_table([one, 0 * one], [0 * one, 0 * one], 1, MODELS["linear"], sympy_arithmetic())[0]
    [1, 0, -1]
    """
    # X'' = -X^a - u X^b X' as a Taylor recurrence in tau about h: a_m (a u-series) is needed to u-order
    # top - m, so the powers at tau^k, which enter a_(k+2), to u-order top - k - 2
    K = terms
    top = K + 1
    a = [_pad(X[: K + 1], top, number), _pad(dX[: K + 1], top, number)]
    Pa, Pb = _TaylorPower(a, model.a, number), _TaylorPower(a, model.b, number)
    slope = []  # Taylor coefficients of X', (i + 1) a_(i+1)
    for m in range(2, top + 1):
        k = m - 2
        lu = top - m
        Pa.next(lu)
        Pb.next(lu)
        slope.append([(k + 1) * c for c in a[k + 1]])
        damp_k = [number.zero] * (lu + 1)
        for i in range(k + 1):
            damp_k = [t + p for t, p in zip(damp_k, ps.mul(_pad(Pb.P[i], lu, number), _pad(slope[k - i], lu, number),
                                                             lu), strict=True)]
        damp = ps.shift(damp_k, lu)
        a.append([-(p + q) / ((k + 1) * (k + 2)) for p, q in zip(damp, Pa.P[k], strict=True)])
    V = []
    for j in range(K + 1):
        V.append([a[n][j] * math.factorial(n) for n in range(top - j + 1)])
    V[0][1] = number.zero
    return V


def _square_root_table(X, dX, terms):
    """The paper's table: ``sqrt(X)`` of the Taylor series about h, one tau-order at a time."""
    K = terms
    top = K + 1
    a = [list(X[: K + 1]), list(dX[: K + 1])]  # Taylor coefficients in tau, each a u-series
    # square root of a_0 as a u-series
    c0 = a[0][0]
    r0 = mpmath.sqrt(c0)
    R = [[r0 * c for c in ps.power([x / c0 for x in a[0]], Fraction(1, 2), K)]]
    inv2r0 = ps.inverse([2 * c for c in R[0]], K)
    for m in range(1, top + 1):
        if m >= 2:
            k = m - 2  # a_m from the equation at tau^k
            lu = top - m  # u-order needed for a_m
            rx = _cauchy(R, a, k, lu)
            rdx = _cauchy(R, [[(i + 1) * c for c in a[i + 1]] for i in range(k + 1)], k, lu)
            damp = ps.shift(rdx, lu)
            a.append([-(p + q) / ((k + 1) * (k + 2)) for p, q in zip(damp, rx, strict=True)])
        lu = top - m
        s = list(a[m][: lu + 1]) + [mpmath.mpf(0)] * max(0, lu + 1 - len(a[m]))
        for i in range(1, m):
            s = [x - y for x, y in zip(s, ps.mul(R[i], R[m - i], lu), strict=True)]
        R.append(ps.mul(s, inv2r0, lu))
    V = []
    for j in range(K + 1):
        V.append([a[n][j] * math.factorial(n) for n in range(top - j + 1)])
    V[0][1] = mpmath.mpf(0)
    return V



def _cauchy(A, B, k, lu):
    # sum_{i=0}^k A[i] * B[k-i] as u-series truncated at lu
    total = [mpmath.mpf(0)] * (lu + 1)
    for i in range(k + 1):
        total = [t + p for t, p in zip(total, ps.mul(A[i], B[k - i], lu), strict=True)]
    return total


_MODEL_CACHE: dict = {}


def model_eta_coefficients(model, max_power=None, max_order=None) -> dict[tuple[int, int], Fraction]:
    """Exact ``c[j, n]`` of ``eta = sum c[j, n] u^j Theta^(j (b+1) + n (a+1))`` for a contact model.

    Parameters
    ----------
    model : derivation.model.Model
    max_power : Fraction, optional
        Keep the terms whose power of Theta is at most this.
    max_order : int, optional
        Keep the terms with ``j + n`` at most this (what the departure series of
        :mod:`derivation.stages.separation` needs).

    Returns
    -------
    dict
        ``{(j, n): Fraction}``, ``(0, 0)`` left out.

    Examples
    --------
    >>> from derivation.model import MODELS
    >>> c = model_eta_coefficients(MODELS["hunt-crossley"], max_order=1)
    >>> c[1, 0], c[0, 1]
    (Fraction(-4, 35), Fraction(-4, 35))
    """
    wb, wa = model.weights
    if (max_power is None) == (max_order is None):
        raise InputError("give one of max_power and max_order")
    if max_power is not None:
        top = Fraction(max_power)
        jmax = int(top / wb)
        nmax = [int((top - j * wb) / wa) for j in range(jmax + 1)]

        def keep(j, n):
            return j * wb + n * wa <= top
    else:
        nmax = [max_order - j for j in range(max_order + 1)]

        def keep(j, n):
            return j + n <= max_order
    key = (model.a, model.b)
    cached = _MODEL_CACHE.get(key)
    old = cached[0] if cached else []
    if cached is None or any(j >= len(old) or n > old[j] for j, n in enumerate(nmax)):
        # grow to cover both the old and the new request (the maximum of two non-increasing rows is one)
        length = max(len(nmax), len(old))
        nmax = [max(x, y) for x, y in zip(nmax + [-1] * (length - len(nmax)), old + [-1] * (length - len(old)),
                                          strict=True)]
        Q = kernels(model).recurrence(nmax)
        cached = (nmax, {(j, n): Q[j][n] for j in range(len(nmax)) for n in range(nmax[j] + 1) if (j, n) != (0, 0)})
        _MODEL_CACHE[key] = cached
    return {k: c for k, c in cached[1].items() if keep(*k)}
