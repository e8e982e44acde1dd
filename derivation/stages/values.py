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
from .series import eta_recurrence

__all__ = ["values_at_half_time", "derivative_table"]

_DIGITS_PER_TERM = 2.5 * math.log10(2.0)  # w at h over the radius: 2^(-5/2)


def values_at_half_time(terms, dps, truncation=None):
    """``x_j(h)`` and ``x_j'(h)`` for ``j <= terms`` at ``dps`` digits.

    Parameters
    ----------
    terms : int
        Highest power of u (index j).
    dps : int
        Decimal digits of the result (the absolute error is below
        ``10**-dps`` for values of order one).
    truncation : int, optional
        Number of powers of ``w = Theta^(5/2)`` to sum; chosen from ``dps``
        by default.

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
    if truncation is None:
        truncation = int(math.ceil((dps + 8) / _DIGITS_PER_TERM)) + 8
    bits = int(math.ceil((dps + 12) * math.log2(10))) + 2 * int(math.log2(truncation * (terms + 1) + 2)) + 16
    with mpmath.workdps(dps + 20):
        h = theta_c0(dps + 20) / 2
        scale = mpmath.mpf(2) ** bits
        hs = int(mpmath.nint(h ** mpmath.mpf(1.5) * scale))
        hw = int(mpmath.nint(h ** mpmath.mpf(2.5) * scale))

        def dot(xs, ys):
            return sum(map(mul, xs, ys)) >> bits

        Q = eta_recurrence(
            [truncation] * (terms + 1),
            dot=dot,
            scale=lambda x, num, den: (x * num) // den,
            one=1 << bits,
            shift_s=lambda x: (x * hs) >> bits,
            shift_w=lambda x: (x * hw) >> bits,
        )
        X, dX, tail = [], [], 0
        for j, row in enumerate(Q):
            value = sum(row)
            slope = sum(c * (2 + 3 * j + 5 * n) for n, c in enumerate(row))  # 2 (1 + p) c
            last = abs(sum(c * (2 + 3 * j + 5 * n) for n, c in enumerate(row) if n > truncation - 5))
            tail = max(tail, last)
            X.append(h * mpmath.mpf(value) / scale)
            dX.append(mpmath.mpf(slope) / (2 * scale))
        tail = mpmath.mpf(tail) / scale
        if tail > mpmath.mpf(10) ** (-dps - 2):
            raise ArithmeticError(f"Theta-series not converged at {dps} digits with {terms} terms (tail {mpmath.nstr(tail, 3)})")
        dX[0] = mpmath.mpf(0)  # exactly: the undamped maximum lies at h
    return X, dX, {"truncation": truncation, "tail": tail, "bits": bits}


def derivative_table(X, dX, terms):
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
    return _derivative_table(X, dX, terms)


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
