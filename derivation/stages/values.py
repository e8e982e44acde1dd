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

import functools
import math
import time
from operator import mul

import mpmath

from ..model import VISCOELASTIC
from .kernels import kernels
from .series import _weights

__all__ = ["values_at_half_time", "derivative_table", "truncation_probe", "slow_rows", "predicted_truncation", "estimated_seconds"]


def values_at_half_time(terms, dps, truncation=None, model=VISCOELASTIC):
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
    model : derivation.model.Model
        The contact model (default: the paper's viscoelastic law); ``h`` is half
        its undamped duration.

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
    if truncation is not None:
        return _values_at_half_time(terms, dps, truncation, model)
    # w at h over the radius (2h)^(a+1): 2^(-(a+1)) per term; rows of high j converge more slowly for some
    # models (their coefficients grow like a power of n), so the truncation is raised until the tail is small;
    # for those the probe's prediction is where it starts (a=6,b=6 at 45 digits: 384 terms instead of 34)
    truncation = _base_truncation(model, dps)
    if not model.fast_kernels:
        truncation = max(truncation, predicted_truncation(model, terms, dps))
    for _ in range(5):
        try:
            return _values_at_half_time(terms, dps, truncation, model)
        except ArithmeticError:
            truncation = truncation * 3 // 2
    return _values_at_half_time(terms, dps, truncation, model)


def _base_truncation(model, dps):
    return int(math.ceil((dps + 8) / (float(model.a + 1) * math.log10(2.0)))) + 8


#: The probe's size: rows ``j <= PROBE_TERMS`` at ``PROBE_DIGITS`` digits (a fraction of a second for any member).
PROBE_TERMS, PROBE_DIGITS = 4, 20


@functools.lru_cache(maxsize=64)
def truncation_probe(model):
    """``(N, seconds)``: the truncation the Theta-series of ``model`` needs for its rows ``j <= 4`` at 20 digits
    (raised by 1/4 from the textbook value until the tail is small), and the time of that last evaluation.

    The rows' coefficients grow like a power of ``n`` that rises with ``j``; how much more than the
    textbook truncation the low rows need measures it, before any real work (:func:`predicted_truncation`).

    Examples
    --------
    >>> from derivation.model import model_from
    >>> truncation_probe(model_from("a=2,b=1"))[0], truncation_probe(model_from("a=6,b=6"))[0]
    (40, 121)
    """
    truncation = _base_truncation(model, PROBE_DIGITS)
    while True:
        start = time.perf_counter()
        try:
            _values_at_half_time(PROBE_TERMS, PROBE_DIGITS, truncation, model)
            return truncation, time.perf_counter() - start
        except ArithmeticError:
            truncation = truncation * 5 // 4


def slow_rows(model):
    """Whether the probe needed more than the textbook truncation (rows that converge slowly)."""
    return truncation_probe(model)[0] > _base_truncation(model, PROBE_DIGITS)


def predicted_truncation(model, terms, dps):
    """The truncation the Theta-series of ``model`` is predicted to need for ``terms`` rows at ``dps`` digits.

    The probe's excess over the textbook truncation, grown with the rows like ``(terms/4)^0.35`` and with the
    digits like ``dps + 8`` (fit to a=6,b=6, a=5,b=0, a=2,b=1, a=1/12,b=0 at 4 to 30 rows; a=6,b=6 needs 384
    at 30 rows and 45 digits, predicted 436).
    """
    probe, _ = truncation_probe(model)
    grow = max(1.0, terms / PROBE_TERMS) ** 0.35 if slow_rows(model) else 1.0
    return max(_base_truncation(model, dps), int(probe * grow * (dps + 8) / (PROBE_DIGITS + 8)))


def estimated_seconds(model, terms, dps):
    """Predicted time of :func:`values_at_half_time` (its last, converged evaluation) from the probe: quadratic
    in the rows, like ``N^1.6`` in the truncation (measured on a=6,b=6: 114 s at 30 rows, N = 384, 45 digits)
    and like the working digits to the power 1.5."""
    probe, seconds = truncation_probe(model)
    n = predicted_truncation(model, terms, dps)
    return (seconds * (max(terms, PROBE_TERMS) / PROBE_TERMS) ** 2 * (n / probe) ** 1.6
            * ((dps + 20) / (PROBE_DIGITS + 20)) ** 1.5)


def _values_at_half_time(terms, dps, truncation, model):
    kernel = kernels(model)
    wb, wa = model.weights
    bits = int(math.ceil((dps + 12) * math.log2(10))) + 2 * int(math.log2(truncation * (terms + 1) + 2)) + 16
    with mpmath.workdps(dps + 20):
        h = kernel.half_duration(dps + 20)
        scale = mpmath.mpf(2) ** bits
        hs = int(mpmath.nint(h ** (mpmath.mpf(wb.numerator) / wb.denominator) * scale))
        hw = int(mpmath.nint(h ** (mpmath.mpf(wa.numerator) / wa.denominator) * scale))

        def dot(xs, ys):
            return sum(map(mul, xs, ys)) >> bits

        options = dict(dot=dot, scale=lambda x, num, den: (x * num) // den, one=1 << bits,
                       shift_s=lambda x: (x * hs) >> bits, shift_w=lambda x: (x * hw) >> bits)
        nmax = [truncation] * (terms + 1)
        Q = kernel.recurrence(nmax, **options)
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


def derivative_table(X, dX, terms, model=VISCOELASTIC):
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
    return kernels(model).derivative_table(X, dX, terms)


