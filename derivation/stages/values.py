r"""Numerical values ``x_j^(n)(Theta_c0 / 2)`` that the later stages need.

Two steps, both at a working precision fixed locally:

1. ``x_j(h)`` and ``x_j'(h)`` for ``h = Theta_c0/2`` from the sqrt(Theta)
   series of :mod:`derivation.stages.series`, evaluated at ``h``.  The same
   recurrence runs in fixed-point integers on the coefficients scaled by
   ``h^p`` (so that every number is of order one).  In ``w = Theta^(5/2)`` the
   series has radius ``Theta_c0^(5/2)`` (the end of the undamped collision,
   where ``x_0`` has its next branch point), so at ``h`` each further power of
   ``w`` gains a factor ``2^(-5/2)``: about 0.75 decimal digits.  The number of
   terms is chosen from the precision and checked: the last few terms together
   must lie below the target.
2. Higher derivatives at ``h``, where ``x > 0`` and the solution is analytic,
   from the equation of motion ``X'' = -u sqrt(X) X' - X^(3/2)`` by a Taylor
   recurrence whose coefficients are series in ``u``; this avoids
   differentiating the Theta-series term by term.
"""

from __future__ import annotations

import math
from fractions import Fraction
from operator import mul

import mpmath

from . import powerseries as ps
from .closed_forms import theta_c0
from .series import _weights, eta_recurrence, model_recurrence

__all__ = ["values_at_half_time", "derivative_table"]



def values_at_half_time(terms, dps, truncation=None, model=None):
    """``x_j(h)`` and ``x_j'(h)`` for ``j <= terms`` at ``dps`` digits.

    Parameters
    ----------
    terms : int
        Highest power of u (index j).
    dps : int
        Decimal digits of the result (the absolute error is below
        ``10**-dps`` for values of order one).
    truncation : int, optional
        Number of powers of ``w = Theta^(a+1)`` to sum; chosen from ``dps``
        by default.
    model : derivation.model.Model, optional
        The contact model (default: the paper's viscoelastic law); ``h`` is half
        its undamped duration, :func:`derivation.stages.closed_forms.half_duration`.

    Returns
    -------
    (list, list, dict)
        ``X[j] = x_j(h)``, ``dX[j] = x_j'(h)`` as mpmath numbers, and a dict with
        the truncation used (``"truncation"``) and the size of the last five terms
        (``"tail"``).

    Raises
    ------
    ArithmeticError
        If the series has not converged to ``dps`` digits with the terms used.

    Examples
    --------
    ``x_0(h)`` is the undamped maximum ``(5/4)^(2/5)``:

    >>> X, dX, info = values_at_half_time(1, 30)
    >>> print(mpmath.nstr(X[0], 25), mpmath.nstr(dX[0], 5))
    1.093362073943278056368764 0.0
    >>> with mpmath.workdps(40):
    ...     abs(X[0] - (mpmath.mpf(5) / 4) ** (mpmath.mpf(2) / 5)) < mpmath.mpf(10) ** -30
    True
    """
    from ..model import VISCOELASTIC

    model = VISCOELASTIC if model is None else model
    if truncation is not None:
        return _values_at_half_time(terms, dps, truncation, model)
    # w at h over the radius (2h)^(a+1): 2^(-(a+1)) per term; rows of high j converge more slowly for some
    # models (their coefficients grow like a power of n), so the truncation is raised until the tail is small
    truncation = int(math.ceil((dps + 8) / (float(model.a + 1) * math.log10(2.0)))) + 8
    for _ in range(5):
        try:
            return _values_at_half_time(terms, dps, truncation, model)
        except ArithmeticError:
            if model == VISCOELASTIC:
                raise
            truncation = truncation * 3 // 2
    return _values_at_half_time(terms, dps, truncation, model)


def _values_at_half_time(terms, dps, truncation, model):
    from ..model import VISCOELASTIC
    from .closed_forms import half_duration

    special = model == VISCOELASTIC
    wb, wa = model.weights
    bits = int(math.ceil((dps + 12) * math.log2(10))) + 2 * int(math.log2(truncation * (terms + 1) + 2)) + 16
    with mpmath.workdps(dps + 20):
        h = theta_c0(dps + 20) / 2 if special else half_duration(model, dps + 20)
        scale = mpmath.mpf(2) ** bits
        hs = int(mpmath.nint(h ** (mpmath.mpf(wb.numerator) / wb.denominator) * scale))
        hw = int(mpmath.nint(h ** (mpmath.mpf(wa.numerator) / wa.denominator) * scale))

        def dot(xs, ys):
            return sum(map(mul, xs, ys)) >> bits

        options = dict(dot=dot, scale=lambda x, num, den: (x * num) // den, one=1 << bits,
                       shift_s=lambda x: (x * hs) >> bits, shift_w=lambda x: (x * hw) >> bits)
        nmax = [truncation] * (terms + 1)
        Q = eta_recurrence(nmax, **options) if special else model_recurrence(model, nmax, **options)
        WB, WA, L = _weights(model)
        X, dX, tail = [], [], 0
        for j, row in enumerate(Q):
            value = sum(row)
            slope = sum(c * (L + j * WB + n * WA) for n, c in enumerate(row))  # L (1 + p) c
            last = abs(sum(c * (L + j * WB + n * WA) for n, c in enumerate(row) if n > truncation - 5))
            tail = max(tail, last)
            X.append(h * mpmath.mpf(value) / scale)
            dX.append(mpmath.mpf(slope) / (L * scale))
        tail = mpmath.mpf(tail) / (L * scale)
        if tail > mpmath.mpf(10) ** (-dps - 2):
            raise ArithmeticError(f"Theta-series not converged at {dps} digits with {terms} terms (tail {mpmath.nstr(tail, 3)})")
        dX[0] = mpmath.mpf(0)  # exactly: the undamped maximum lies at h
    return X, dX, {"truncation": truncation, "tail": tail, "bits": bits}


def derivative_table(X, dX, terms, model=None):
    """``V[j][n] = x_j^(n)(h)`` for ``j + n <= terms + 1`` from the equation of motion, at the ambient precision.

    Parameters
    ----------
    X, dX : list
        ``x_j(h)`` and ``x_j'(h)`` for ``j <= terms`` (mpmath numbers).
    terms : int
        Highest power of u.

    Returns
    -------
    list of list
        The table expected by :mod:`derivation.stages.turning_point`.

    Examples
    --------
    ``x_0''(h) = -x_0(h)^(3/2)``:

    >>> X, dX, _ = values_at_half_time(1, 30)
    >>> with mpmath.workdps(30):
    ...     V = derivative_table(X, dX, 1)
    ...     abs(V[0][2] + X[0] ** mpmath.mpf(1.5)) < mpmath.mpf(10) ** -28
    True
    """
    from ..model import VISCOELASTIC

    if model is None or model == VISCOELASTIC:
        return _derivative_table(X, dX, terms)
    return _derivative_table_model(X, dX, terms, model)


class _TaylorPower:
    """``(sum_m A[m] tau^m)^r`` for a Taylor series whose coefficients are u-series, one tau-order at a time
    (Miller's recurrence in tau; ``A[0]`` has a non-zero constant term)."""

    def __init__(self, A, r):
        self.A, self.r, self.P, self.inv = A, Fraction(r), [], None

    def next(self, lu):
        # append the coefficient of tau^m, m = len(P), to u-order lu
        A, r, m = self.A, self.r, len(self.P)
        if r == 1:
            self.P.append(_pad(A[m], lu))
            return
        if r == 0:
            self.P.append(_pad([mpmath.mpf(1)] if m == 0 else [], lu))
            return
        if m == 0:
            c0 = A[0][0]
            self.inv = ps.inverse(_pad(A[0], lu), lu)
            self.P.append([(c0 ** (mpmath.mpf(r.numerator) / r.denominator)) * c
                           for c in ps.power([x / c0 for x in _pad(A[0], lu)], r, lu)])
            return
        total = [mpmath.mpf(0)] * (lu + 1)
        for i in range(1, m + 1):
            weight = r * i - (m - i)
            if weight:
                w = mpmath.mpf(weight.numerator) / weight.denominator
                prod = ps.mul(_pad(A[i], lu), _pad(self.P[m - i], lu), lu)
                total = [t + w * p for t, p in zip(total, prod, strict=True)]
        self.P.append([x / m for x in ps.mul(total, self.inv[: lu + 1], lu)])


def _pad(a, n):
    a = list(a[: n + 1])
    return a + [mpmath.mpf(0)] * (n + 1 - len(a))


def _derivative_table_model(X, dX, terms, model):
    # X'' = -X^a - u X^b X' as a Taylor recurrence in tau about h: a_m (a u-series) is needed to u-order
    # top - m, so the powers at tau^k, which enter a_(k+2), to u-order top - k - 2
    K = terms
    top = K + 1
    a = [_pad(X[: K + 1], top), _pad(dX[: K + 1], top)]
    Pa, Pb = _TaylorPower(a, model.a), _TaylorPower(a, model.b)
    slope = []  # Taylor coefficients of X', (i + 1) a_(i+1)
    for m in range(2, top + 1):
        k = m - 2
        lu = top - m
        Pa.next(lu)
        Pb.next(lu)
        slope.append([(k + 1) * c for c in a[k + 1]])
        damp_k = [mpmath.mpf(0)] * (lu + 1)
        for i in range(k + 1):
            damp_k = [t + p for t, p in zip(damp_k, ps.mul(_pad(Pb.P[i], lu), _pad(slope[k - i], lu), lu),
                                            strict=True)]
        damp = ps.shift(damp_k, lu)
        a.append([-(p + q) / ((k + 1) * (k + 2)) for p, q in zip(damp, Pa.P[k], strict=True)])
    V = []
    for j in range(K + 1):
        V.append([a[n][j] * math.factorial(n) for n in range(top - j + 1)])
    V[0][1] = mpmath.mpf(0)
    return V



def _derivative_table(X, dX, terms):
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
