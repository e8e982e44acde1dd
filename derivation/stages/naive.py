r"""The textbook route to the eta-series: undetermined coefficients with sympy.

Slow and independent of :mod:`derivation.stages.series`: ``eta = sum_k a_k t^k`` with
``t = sqrt(Theta)`` and unknown symbols ``a_k``, substituted into eq. (etaeq)
with ``sympy.series`` for the square roots, and solved with ``sympy.solve``
power by power.  It exists to check the recurrence and as the baseline of
``benchmarks/bench_series.py``.
"""

from __future__ import annotations

from fractions import Fraction

__all__ = ["naive_eta_terms"]


def naive_eta_terms(max_power):
    """eta up to ``Theta**max_power`` by undetermined coefficients; ``{(j, theta): c}``.

    Parameters
    ----------
    max_power : int or Fraction
        Highest power of Theta (multiple of 1/2).

    Returns
    -------
    dict
        ``{(power of u, power of Theta): Fraction}`` for the non-zero terms.

    Examples
    --------
    >>> naive_eta_terms(2.5)
    {(1, Fraction(3, 2)): Fraction(-4, 15), (0, Fraction(5, 2)): Fraction(-4, 35)}
    """
    import sympy  # heavy: sympy's import costs about a second

    t, u = sympy.symbols("t u", positive=True)
    kmax = int(2 * Fraction(max_power))
    a = sympy.symbols(f"a0:{kmax + 1}")
    known = {a[0]: 0, a[1]: 0}
    eta = sum(a[k] * t**k for k in range(kmax + 1))

    def d(f):  # d/dTheta with Theta = t^2
        return sympy.diff(f, t) / (2 * t)

    for k in range(2, kmax + 1):
        # the t^(k-2) coefficient of t^2*(etaeq)/... fixes a_k; expand with a_j (j > k) set to 0
        trial = eta.subs({a[i]: 0 for i in range(k + 1, kmax + 1)}).subs(known)
        root = sympy.series(sympy.sqrt(1 + trial), t, 0, k + 1).removeO()
        root3 = sympy.expand((1 + trial) * root)
        expr = (t**2 * d(d(trial)) + 2 * d(trial) + u * t**3 * d(trial) * root + (u * t + t**3) * root3)
        expr = sympy.expand(expr)
        coeff = expr.coeff(t, k - 2)
        sol = sympy.solve(coeff, a[k])
        known[a[k]] = sympy.expand(sol[0])
    terms = {}
    for k in range(2, kmax + 1):
        poly = sympy.Poly(known[a[k]], u)
        for (j,), c in poly.terms():
            if c != 0:
                terms[(j, Fraction(k, 2))] = Fraction(int(c.p), int(c.q))
    return dict(sorted(terms.items(), key=lambda kv: (kv[0][1], kv[0][0])))
