r"""The reversal of a collision, and the relations among the C_k and T_k it implies, proven for every law.

Run a collision (criterion ``xi``) backwards: it is a collision with the damping ``-c`` that starts at the
rebound speed ``eps g`` and ends at ``g``.  With ``u ~ g^gamma``, ``gamma = (2b - a + 1)/(a + 1)``, and the time
unit ``~ g^mu``, ``mu = (1 - a)/(a + 1)`` (:class:`derivation.model.Model`), that reads

    eps(u) eps(-u eps^gamma) = 1,                tau(u) = eps^mu tau(-u eps^gamma),                   (R)

for the scaled restitution ``eps(u) = 1 + sum e_k u^k`` and duration ``tau(u) = T_0 (1 + sum d_k u^k)``.  The
``u^k`` coefficient of the first is ``2 e_k + (e_1..e_(k-1))`` for even k and carries no ``e_k`` for odd k; of the
second the reverse.  So (R) fixes every even ``e_k`` and every odd ``d_k`` by those before them
(:func:`reversal_relations`), e.g.

    C_2 = (1 + b)/(1 + a) C_1^2,      T_1 = (a - 1)/(2 (a + 1)) C_1,

and the paper's ``C_2 = 3 C_1^2/5`` is the case a = 3/2, b = 1/2.  :func:`general_proof` derives both a second
way, from the stages themselves run with symbolic a and b (the matching of the inverse collision,
:mod:`derivation.stages.inverse_collision`): the two routes agree identically in a and b.

**Vanishing coefficients.**  With ``gamma < 0`` (``a > 1 + 2b``) the rebound speed
``f_c(g) = g eps(u(g))`` is a series in falling powers ``g^(1 + k gamma)`` and (R) says ``f_(-c) = f_c^(-1)``.
For ``f(z) = z + ...`` the coefficient of ``1/z`` changes sign under inversion (the residue of the inverse:
``res f^(-1) = res z f'(z) = -res f``), while ``c -> -c`` multiplies the ``u^K`` term by ``(-1)^K``.  The term
``g^(-1)`` is ``u^K`` with ``K = -2/gamma = 2 (a + 1)/(a - 1 - 2b)``; if K is an even integer,
``(-1)^K e_K = -e_K`` forces ``e_K = 0``.  Hertz with a linear dashpot (a = 3/2, b = 0) has K = 10: its
``C_10`` vanishes, the observation without an explanation until now (:func:`vanishing_orders`).  The residue
of ``f^n`` gives more relations of the same kind, ``(-1)^K [u^K] eps^n = -n e_K`` at ``K = -(n + 1)/gamma``
(:func:`residue_relations`).

**The T_2 of the laws with a = b + 1** (the paper's law is one): ``T_2 = C_1/((3a + 1) Theta_c0)``
(:func:`derivation.stages.exact.t2_relation`), the paper's ``2 C_1/(11 Theta_c0)``.  Found by PSLQ at a = 1, 5/4, 3/2, 2, 3 and checked
to twice the digits it was found with, not proven.  What the stages show: in the general
``T_2 = (a^2 - ab - 2a + b + 1) x_1^2/(2 m^2) + ((1 + b) x_1 x_1'/m - x_2')/(h x_0'')`` (values at h) the first
coefficient is ``(a - 1 - b)(a - 1)``, zero exactly when a = b + 1; what is left,
``x_2'(h) - a x_1(h) x_1'(h)/m = m^a C_1/(2 (3a + 1))``, is the open identity.  For a = b + 1 the damping force is a total derivative,
``c xi^(a-1) xi' = (c/a) d(xi^a)/dt``, which is the likely way to a proof.

Examples
--------
>>> import sympy
>>> rel = reversal_relations(4)
>>> sympy.factor(rel["e_2"]), rel["d_1"]
(e_1**2*(gamma + 1)/2, e_1*mu/2)
>>> from derivation.model import model_from
>>> vanishing_orders(model_from("hertz-dashpot"))
[10]
"""

from __future__ import annotations

from fractions import Fraction
from types import SimpleNamespace

import mpmath

from ..checks import integer
from . import powerseries as ps
from .coefficients import _pipeline, expansion
from .exact import t2_relation
from .turning_point import symbolic_table

__all__ = ["reversal_relations", "general_proof", "vanishing_orders", "residue_relations", "check_relations"]


def _symbols(terms):
    import sympy  # heavy: only the exact forms need it

    e = list(sympy.symbols(f"e_1:{terms + 1}"))
    d = list(sympy.symbols(f"d_1:{terms + 1}"))
    return sympy, e, d


def _reversal_residuals(e, d, gamma, mu, terms):
    """The u^k coefficients (k = 1..terms) of ``eps(u) eps(-u eps^gamma) - 1`` and ``tau(u) - eps^mu tau(...)``."""
    one = e[0] / e[0] if hasattr(e[0], "free_symbols") else 1
    eps = [one] + list(e)
    tau = [one] + list(d)  # tau / T_0
    w = [-c for c in ps.shift(ps.power(eps, gamma, terms), terms)]  # -u eps^gamma
    back = ps.compose(eps, w, terms)
    r1 = ps.mul(eps, back, terms)
    r2 = ps.mul(ps.power(eps, mu, terms), ps.compose(tau, w, terms), terms)
    return [r1[k] for k in range(1, terms + 1)], [tau[k] - r2[k] for k in range(1, terms + 1)]


def reversal_relations(terms, gamma=None, mu=None):
    """The even ``e_k`` and odd ``d_k`` that the reversal (R) fixes, in the others (sympy), for k <= terms.

    Parameters
    ----------
    terms : int
        Highest order, 1 to 40.
    gamma, mu : number or sympy expression, optional
        The law's exponents (:attr:`derivation.model.Model.velocity_exponent`, ``time_exponent``); symbols
        ``gamma``, ``mu`` by default.

    Returns
    -------
    dict
        ``{"e_2": expr, "d_1": expr, ...}`` in the symbols ``e_k`` (odd k) and ``d_k`` (even k).

    Examples
    --------
    The linear law (gamma = mu = 0), where eps(u) eps(-u) = 1:

    >>> reversal_relations(4, 0, 0)["e_4"]
    -e_1**4/8 + e_1*e_3
    """
    terms = integer(terms, "terms", 1, 40)
    sympy, e, d = _symbols(terms)
    gamma = sympy.Symbol("gamma") if gamma is None else sympy.sympify(gamma)
    mu = sympy.Symbol("mu") if mu is None else sympy.sympify(mu)
    solved = {}
    for k in range(1, terms + 1):
        sub_e = [x.subs(solved) for x in e[:k]]
        sub_d = [x.subs(solved) for x in d[:k]]
        r_e, r_d = _reversal_residuals(sub_e, sub_d, gamma, mu, k)
        if k % 2 == 0:
            (sol,) = sympy.solve(sympy.expand(r_e[k - 1]), e[k - 1])
            solved[e[k - 1]] = sympy.expand(sol)
        else:
            (sol,) = sympy.solve(sympy.expand(r_d[k - 1]), d[k - 1])
            solved[d[k - 1]] = sympy.expand(sol)
    return {str(s): v for s, v in solved.items()}


def general_proof(terms=2):
    """Both routes to the relations, for symbolic a and b: the reversal (R) and the stages' matching.

    Runs :mod:`derivation.stages.turning_point` and :mod:`derivation.stages.inverse_collision` on a table of
    symbols with the exponents of a law with symbolic a, b, and compares ``e_2 / e_1^2`` and ``d_1 / e_1`` with
    :func:`reversal_relations` at ``gamma = (2b - a + 1)/(a + 1)``, ``mu = (1 - a)/(a + 1)``.

    Returns
    -------
    dict
        ``{"e_2/e_1^2": expr, "d_1/e_1": expr, "agree": bool}``.

    Examples
    --------
    >>> general_proof()
    {'e_2/e_1^2': (b + 1)/(a + 1), 'd_1/e_1': -(a - 1)/(2*(a + 1)), 'agree': True}
    """
    import sympy  # heavy: only the exact forms need it

    a, b = sympy.symbols("a b", positive=True)
    gamma, mu = (2 * b - a + 1) / (a + 1), (1 - a) / (a + 1)
    law = SimpleNamespace(length_exponent=2 / (a + 1), velocity_exponent=gamma, time_exponent=mu)
    h = sympy.Symbol("h", positive=True)
    eps, tau = _pipeline(symbolic_table(terms), terms, h, law)
    ratio_e = sympy.factor(sympy.simplify(eps[2] / eps[1] ** 2))
    ratio_d = sympy.factor(sympy.simplify(tau[1] / tau[0] / eps[1]))
    rel = reversal_relations(2, gamma, mu)
    e1 = sympy.Symbol("e_1")
    agree = (sympy.simplify(rel["e_2"] / e1**2 - ratio_e) == 0 and sympy.simplify(rel["d_1"] / e1 - ratio_d) == 0)
    return {"e_2/e_1^2": ratio_e, "d_1/e_1": ratio_d, "agree": bool(agree)}


def vanishing_orders(model, up_to=60):
    """The orders K <= up_to at which (R) forces ``e_K = 0``: ``K = -2/gamma`` where that is an even integer.

    Only this one order: ``e_20`` of hertz-dashpot (``-4/gamma``) is ``-7.88e-6``, not zero.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> vanishing_orders(model_from("a=2,b=0")), vanishing_orders(model_from("viscoelastic")), vanishing_orders(model_from("a=3,b=1/2"))
    ([6], [], [8])
    >>> vanishing_orders(model_from("a=5/2,b=0"))  # K = 14/3: no coefficient is forced to vanish
    []
    """
    up_to = integer(up_to, "up_to", 1, 10**4)
    gamma = model.velocity_exponent
    if gamma >= 0:
        return []
    K = Fraction(-2) / gamma
    return [int(K)] if K.denominator == 1 and K.numerator % 2 == 0 and K <= up_to else []


def residue_relations(model, up_to=30):
    """The relations ``(-1)^K [u^K] eps^n + n e_K = 0`` at ``K = -(n + 1)/gamma`` (integers K <= up_to).

    Returns
    -------
    list of (int, int)
        ``(n, K)`` pairs; :func:`check_relations` evaluates them.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> residue_relations(model_from("hertz-dashpot"), 25)
    [(1, 10), (2, 15), (3, 20), (4, 25)]
    """
    up_to = integer(up_to, "up_to", 1, 10**4)
    gamma = model.velocity_exponent
    out = []
    if gamma >= 0:
        return out
    n = 1
    while Fraction(-(n + 1)) / gamma <= up_to:
        K = Fraction(-(n + 1)) / gamma
        if K.denominator == 1:
            out.append((n, int(K)))
        n += 1
    return out


def check_relations(model, terms, digits):
    """Evaluate every relation of this module for a law at ``digits`` digits against the computed series.

    Returns
    -------
    dict
        ``{name: residual}`` (mpmath numbers, relative to the size of the terms); all should be below
        ``10^-digits``.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> r = check_relations(model_from("hertz-dashpot"), 12, 30)
    >>> len(r), max(r.values()) < 1e-29
    (13, True)
    >>> [k for k in r if not k.startswith("reversal")]
    ['residue n=1, K=10']
    """
    import sympy  # heavy: only the exact forms need it

    r = expansion(terms, digits, "xi", model)
    e = {int(p): v for p, v in r.eps_terms.items()}
    d = {int(p): v for p, v in r.duration_terms.items()}
    out = {}
    with mpmath.workdps(digits + 10):
        eps = [e.get(k, mpmath.mpf(0)) for k in range(1, terms + 1)]
        tau = [d.get(k, mpmath.mpf(0)) for k in range(1, terms + 1)]
        r_e, r_d = _reversal_residuals(eps, tau, model.velocity_exponent, model.time_exponent, terms)
        for k in range(1, terms + 1):
            out[f"reversal u^{k}"] = max(abs(r_e[k - 1]), abs(r_d[k - 1]))
        for n, K in residue_relations(model, terms):
            power = ps.power([mpmath.mpf(1)] + [e.get(k, mpmath.mpf(0)) for k in range(1, K + 1)], n, K)[K]
            out[f"residue n={n}, K={K}"] = abs((-1) ** K * power + n * e.get(K, 0))
        T2 = t2_relation(model)
        if T2 is not None and terms >= 2:
            value = mpmath.mpf(sympy.N(T2, digits + 10))
            out["T_2 = C_1/((3a+1) T_0)"] = abs(value - d[2]) / abs(d[2])
    return out
