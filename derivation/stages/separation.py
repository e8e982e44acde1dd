r"""Stage 4: where the collision ends, for the force criterion (delayed recovery).

With the criterion ``force`` the spheres separate when the contact force
``X^(3/2) + u X^(1/2) X'`` first vanishes on the way out, that is where
``X = -u X'``, before ``X`` returns to 0.  Up to that point the trajectory is the
one of the paper's criterion ``xi``; only its end differs.

Seen from the end of the ``xi`` collision, time reversed, the outgoing branch is
the *inverse collision* (damping ``-u``, initial speed ``eps``).  Scaled by its
own speed it is ``y'' + y^(3/2) - w y^(1/2) y' = 0``, ``y(0) = 0``, ``y'(0) = 1``
with ``w = u eps^(1/5)``: the series ``y = theta (1 + eta(theta; -w))`` of
:mod:`derivation.stages.series`.  The force vanishes where ``y = w y'``, at
reversed scaled time ``theta* = w phi``, and the speed there is ``eps F`` with
``F = y'(theta*)``.  Every term ``c[j, n] (-w)^j theta^((3j+5n)/2)`` of ``eta``
at ``theta = w phi`` is of order ``q^(j+n)`` with

    q = w^(5/2) = u^(5/2) eps^(1/2),

so ``phi`` and ``F`` are power series in ``q`` with **exact rational**
coefficients (:func:`departure_series`), found order by order from

    phi (1 + eta) = 1 + (theta eta)'   at  theta = w phi,  u -> -w.

Then, with ``eps(u)`` and the duration ``tau(u)`` of the criterion ``xi``,

    eps_force(u) = eps(u) F(q),        tau_force(u) = tau(u) - u phi(q),

(the reversed time ``theta*`` is ``eps^(-1/5) theta*`` in the forward scaling,
and ``eps^(-1/5) w = u``).  Since ``q = u^(5/2) (1 + O(u))``, the powers of u that
occur are the integers and every half-integer from 5/2 on in ``eps_force``; the
integers and every half-integer from 7/2 on in ``tau_force``.  The leading
fractional terms are ``eps_force - eps = (4/15) u^(5/2) eps^(3/2) + O(u^5)``
(:func:`energy_estimate` derives them independently from the work of the
attractive force), and ``tau_force - tau = -u + O(u^(7/2))``.

The same code runs on sympy expressions (exact, in the ``C_k``, ``T_k``) and on
mpmath numbers at the ambient precision.

Examples
--------
>>> phi, F = departure_series(2)
>>> F
[Fraction(1, 1), Fraction(4, 15), Fraction(13, 150)]
"""

from __future__ import annotations

import functools
from fractions import Fraction

from ..progress import bar
from . import powerseries as ps
from .series import eta_coefficients

__all__ = ["departure_series", "force_series", "energy_estimate"]


@functools.lru_cache(maxsize=8)
def _departure(q_terms):
    c = eta_coefficients(Fraction(5 * q_terms, 2))
    one = Fraction(1)
    phi = [one] + [Fraction(0)] * q_terms
    slope = [one]
    for top in bar(range(1, q_terms + 1), desc="force criterion: departure series"):  # pass `top` fixes q^top
        powers = {}
        eta = [Fraction(0)] * (top + 1)
        slope = [Fraction(0)] * (top + 1)
        for (j, n), cjn in c.items():
            m = j + n
            if m > top or cjn == 0:
                continue
            p = Fraction(3 * j + 5 * n, 2)
            if p not in powers:
                powers[p] = ps.power(phi[: top + 1], p, top - 1) if top > 1 else [one]
            sign = -1 if j % 2 else 1
            for i, v in enumerate(powers[p][: top + 1 - m]):
                eta[i + m] += sign * cjn * v
                slope[i + m] += sign * cjn * (p + 1) * v
        eta[0] += 1
        slope[0] += 1
        phi = ps.mul(slope, ps.inverse(eta, top), top) + phi[top + 1:]
    return tuple(phi), tuple(slope)


def departure_series(q_terms):
    """Exact ``phi(q)`` and ``F(q)`` to ``q**q_terms`` (constant terms 1).

    ``theta* = w phi(q)`` is where the force vanishes on the inverse collision
    with damping ``-w`` and ``F(q) = y'(theta*)`` the speed there
    (``q = w^(5/2)``).

    Parameters
    ----------
    q_terms : int
        Highest power of q.

    Returns
    -------
    (list of Fraction, list of Fraction)

    Examples
    --------
    >>> phi, F = departure_series(1)
    >>> phi, F
    ([Fraction(1, 1), Fraction(4, 35)], [Fraction(1, 1), Fraction(4, 15)])
    """
    if isinstance(q_terms, bool) or not isinstance(q_terms, int) or q_terms < 0:
        raise ValueError(f"q_terms must be a non-negative integer, got {q_terms!r}")
    phi, F = _departure(q_terms)
    return list(phi), list(F)


def _half(series_u, n):
    # a series in u as a series in s = sqrt(u), truncated after s**n
    out = [series_u[0] - series_u[0]] * (n + 1)
    for k, c in enumerate(series_u):
        if 2 * k <= n:
            out[2 * k] = c
    return out


def force_series(eps, tau, terms, convert=None):
    """``eps`` and ``tau`` of the force criterion from those of the criterion ``xi``.

    Parameters
    ----------
    eps, tau : list
        ``[1, e_1, ..., e_K]`` and ``[tau_0, tau_1, ..., tau_K]``: the series in u
        of the criterion ``xi`` (:mod:`derivation.stages.inverse_collision`).
    terms : int
        K: every power of u up to K is returned.
    convert : callable, optional
        Turns a Fraction into the number type of ``eps`` (default: left as it is,
        which suits sympy and Fractions; pass an mpmath converter for mpf).

    Returns
    -------
    (dict, dict)
        ``{p: coefficient}`` of ``eps_force`` and of ``tau_force``, ``p`` the
        Fraction powers of u (``p > 0``), zero terms left out where they are
        exactly zero.

    Examples
    --------
    With ``eps = 1 - C u`` to first order and ``tau = t0 + t1 u``:

    >>> import sympy
    >>> C, t0, t1 = sympy.symbols("C t0 t1")
    >>> e, d = force_series([1, -C, 0, 0, 0], [t0, t1, 0, 0, 0], 4)
    >>> e[Fraction(5, 2)], e[Fraction(7, 2)], d[Fraction(1)]
    (4/15, -2*C/5, t1 - 1)
    """
    convert = convert or (lambda f: f)
    n = 2 * terms
    q_terms = (2 * n) // 5
    phi, F = departure_series(q_terms)
    one = eps[0] / eps[0] if not isinstance(eps[0], int) else 1
    E = _half(list(eps[: terms + 1]), n)
    Tau = _half(list(tau[: terms + 1]), n)
    root = ps.power(E, Fraction(1, 2), n)
    q = ([E[0] - E[0]] * 5 + root)[: n + 1]  # s^5 sqrt(eps)
    Fq = ps.compose([one * convert(f) for f in F], q, n)
    phiq = ps.compose([one * convert(f) for f in phi], q, n)
    eps_f = ps.mul(E, Fq, n)
    tau_f = [a - b for a, b in zip(Tau, ([E[0] - E[0]] * 2 + phiq)[: n + 1], strict=True)]
    keep_e = {Fraction(i, 2): eps_f[i] for i in range(1, n + 1) if not _is_zero(eps_f[i])}
    keep_t = {Fraction(i, 2): tau_f[i] for i in range(1, n + 1) if not _is_zero(tau_f[i])}
    return keep_e, keep_t


def _is_zero(x):
    try:
        return x == 0 and not hasattr(x, "free_symbols") or (hasattr(x, "is_zero") and x.is_zero is True)
    except TypeError:  # pragma: no cover
        return False


def energy_estimate(C1, C2):
    """The leading fractional terms of ``eps_force`` derived from the work of the attractive force.

    Between the separation (force zero, ``X_f = u |X'_f|``) and ``X = 0`` on the
    trajectory of the criterion ``xi``, energy balance gives
    ``eps^2 = eps_f^2 + (4/5) X_f^(5/2) - 2u int X^(1/2) X'^2 dt``; with
    ``X' = -eps (1 + O(u^(5/2)))`` on that short stretch the integral is
    ``(2/3) eps X_f^(3/2)``, so ``eps_f^2 = eps^2 + (8/15) (u eps)^(5/2)`` and

        eps_f = eps + (4/15) u^(5/2) eps^(3/2) + O(u^5).

    Expanding ``eps^(3/2)`` with ``eps = 1 - C1 u + C2 u^2 - ...`` gives the
    coefficients of ``u^(5/2)``, ``u^(7/2)``, ``u^(9/2)``, exact in this
    approximation (the neglected terms start at ``u^5``).  This is a second,
    independent route to the terms :func:`force_series` produces.

    Returns
    -------
    dict
        ``{Fraction(5, 2): ..., Fraction(7, 2): ..., Fraction(9, 2): ...}``.

    Examples
    --------
    >>> import sympy
    >>> C1, C2 = sympy.symbols("C1 C2")
    >>> energy_estimate(C1, C2)[Fraction(9, 2)]
    C1**2/10 + 2*C2/5
    """
    k = Fraction(4, 15)
    # eps^(3/2) = 1 - (3/2) C1 u + ((3/2) C2 + (3/8) C1^2) u^2 + ...
    return {Fraction(5, 2): k, Fraction(7, 2): -k * Fraction(3, 2) * C1,
            Fraction(9, 2): k * (Fraction(3, 2) * C2 + Fraction(3, 8) * C1 * C1)}
