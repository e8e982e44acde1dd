r"""Exact coefficients of every contact law and criterion: the stages run on sympy numbers and symbols.

The numeric stages (:mod:`derivation.stages.coefficients`) run here on exact objects.  The table
``x_j^(n)(h)`` comes from the equation of motion as in the numeric stages
(:func:`derivation.stages.kernels.power_table`), on ``x_0(h) = m = ((a+1)/2)^(1/(a+1))``, ``x_0'(h) = 0`` (the
undamped collision, exact for every law; ``h = m B(1/(a+1), 1/2)/(a+1)``) and ``x_1(h)``, which is exact too: the first-order energy balance
(:func:`derivation.stages.closed_forms.first_order_loss`) gives
``C_1 = 2 m^(b+1) B((b+1)/(a+1), 3/2)/(a+1)`` and the matching gives ``C_1 = -(a+1) x_1(h)/m``.  The other values
``x_j(h)``, ``x_j'(h)`` (``j >= 1``) stay symbols, named ``x_j_0``, ``x_j_1`` (sympy-parsable); every higher
derivative is a polynomial in them.  Then

* ``e_1 = -C_1`` and ``e_2 = (1+b)/(1+a) C_1^2`` are closed forms (Gamma values at rationals) for every law, and
  so is ``d_1 = (a-1)/(2(a+1)) C_1`` (:mod:`derivation.stages.reversal` proves these for symbolic a, b);
* the laws with a closed form of eps (scale-free ``a = 1 + 2b``, both criteria; ``a = b``, both criteria) give every
  ``e_p`` as the Taylor coefficient of that closed form (:func:`derivation.stages.strong_damping.eps_closed_form`),
  and the scale-free laws' ``d_p`` of the criterion ``xi`` from the Gamma form of the duration
  (:func:`derivation.stages.strong_damping.duration_closed_form`): polygamma values at ``1 - b/(2(1+b))``;
* for ``a = b + 1`` (the paper's law among them) ``d_2 = C_1/((3a+1) T_0)``, identified by PSLQ and checked to
  twice the digits it was found with (:func:`t2_relation`); not proven;
* every other coefficient is exact in the symbols ``x_j_0``, ``x_j_1`` (as the paper's eqs. (Cdef), (Thetac)).

:func:`check_exact` evaluates every expression with the numeric values of the symbols and compares with the
numeric series (:func:`derivation.stages.coefficients.expansion`) to D digits.

Examples
--------
>>> from derivation.model import model_from
>>> e, d, T0 = exact_terms(model_from("tsuji"), "xi", 3)
>>> e["2"], d["1"]
(pi**2/10, sqrt(5)*pi/50)
>>> exact_terms(model_from("hunt-crossley"), "force", 3)[0]
{'1': -2/3, '2': 4/9, '3': -44/135}
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from fractions import Fraction

import mpmath

from ..checks import integer
from ..model import entry
from .closed_forms import c1_expr, hunt_crossley_eps, max_compression_expr, t2, theta_c0_expr
from .coefficients import (
    _C_T,
    MAX_EXACT_TERMS,
    _pipeline,
    check_digits,
    decimal,
    exact_coefficients,
    exact_expansion,
    expansion,
)
from .kernels import power_table, sympy_arithmetic
from .separation import departs, force_series
from .strong_damping import eps_closed_form, regime
from .values import values_at_half_time

__all__ = ["first_order", "t2_relation", "exact_terms", "exact_strings", "check_exact", "paper_exact_forms", "SYMBOLS",
           "ExactForms", "exact_forms"]

#: What the symbols of the exact expressions mean (the JSON ``"exact_symbols"`` of ``coefficients --exact``).
SYMBOLS = ("x_j_0 = x_j(h), x_j_1 = x_j'(h): the value and slope at h = T_0/2 of the u^j coefficient x_j(Theta) of the "
           "scaled solution X(Theta; u) = sum_j u^j x_j(Theta) (CONVENTIONS.md); u: the model's scaled damping")


def _R(x):
    import sympy  # heavy: only the exact forms need it

    return sympy.Rational(Fraction(x).numerator, Fraction(x).denominator)


@functools.lru_cache(maxsize=32)
def first_order(model):
    """``(m, h, C_1)`` as sympy numbers: the undamped maximum ``x_0(h)``, half the undamped duration, ``C_1``.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> m, h, C1 = first_order(model_from("linear"))
    >>> m, h, C1
    (1, pi/2, pi/2)
    """
    import sympy  # heavy: only the exact forms need it

    a1 = _R(model.a) + 1
    m = (a1 / 2) ** (1 / a1)
    h, C1 = _in_terms_of(model, m)
    return m, sympy.simplify(h), sympy.simplify(C1)


def _in_terms_of(model, m):
    """``(h, C_1)`` in terms of ``m = x_0(h)`` (a number, or the symbol the stages run on)."""
    import sympy  # heavy: only the exact forms need it

    a1, b1 = _R(model.a) + 1, _R(model.b) + 1
    beta = lambda p, q: sympy.gamma(p) * sympy.gamma(q) / sympy.gamma(p + q)  # noqa: E731
    return m * beta(1 / a1, sympy.Rational(1, 2)) / a1, 2 * m**b1 * beta(b1 / a1, sympy.Rational(3, 2)) / a1


def t2_relation(model):
    """``T_2 = C_1/((3a + 1) Theta_c0)`` for the laws with ``a = b + 1`` (sympy, exact C_1 and Theta_c0), else None.

    Identified, not proven (:mod:`derivation.stages.reversal`); :func:`derivation.stages.reversal.check_relations`
    checks it against the computed T_2.

    Examples
    --------
    >>> import sympy
    >>> from derivation.model import model_from
    >>> _, h, C1 = first_order(model_from("viscoelastic"))
    >>> sympy.simplify(t2_relation(model_from("viscoelastic")) - 2 * C1 / (11 * 2 * h))
    0
    >>> t2_relation(model_from("tsuji")) is None
    True
    """
    if model.a != model.b + 1:
        return None
    import sympy  # heavy: only the exact forms need it

    _, h, C1 = first_order(model)
    a = Fraction(model.a)
    return C1 / ((3 * sympy.Rational(a.numerator, a.denominator) + 1) * 2 * h)


def _table(model, terms):
    """The table ``V[j][n]`` of the stages, exact: ``x_0(h) = m``, ``x_0'(h) = 0``, ``x_1(h)`` from ``C_1``, the other
    ``x_j(h)``, ``x_j'(h)`` the symbols ``x_j_0``, ``x_j_1``; every higher derivative from the equation of motion
    (:func:`derivation.stages.kernels.power_table` on sympy numbers)."""
    import sympy  # heavy: only the exact forms need it

    # m stays the symbol M until the end: sympy does not always cancel m/m for m = ((a+1)/2)^(1/(a+1)) written out
    # (a = 35/12 gives two different radical forms), and the Taylor recurrence needs x/x = 1 exactly
    m = _M()
    _, C1 = _in_terms_of(model, m)
    number = sympy_arithmetic()
    X = [m, -C1 * m / (_R(model.a) + 1)] + [sympy.Symbol(f"x_{j}_0") for j in range(2, terms + 1)]
    dX = [number.zero] + [sympy.Symbol(f"x_{j}_1") for j in range(1, terms + 1)]
    V = power_table(X[: terms + 1], dX, terms, model, number)
    return [[sympy.powsimp(sympy.expand(v)) for v in row] for row in V]


def _M():
    import sympy  # heavy: only the exact forms need it

    return sympy.Symbol("M", positive=True)


def _clean(expr):
    import sympy  # heavy: only the exact forms need it

    expr = sympy.expand(expr)
    if not expr.free_symbols:
        return sympy.simplify(sympy.gammasimp(expr))
    num, den = sympy.fraction(sympy.together(expr))
    return sympy.expand(num) / sympy.factor(den)


def _series_coefficients(expr, u, terms):
    import sympy  # heavy: only the exact forms need it

    poly = sympy.series(expr, u, 0, terms + 1).removeO()
    return {k: _clean(poly.coeff(u, k)) for k in range(1, terms + 1)}


def _scale_free_eps(model, criterion, terms):
    """The Taylor coefficients of the scale-free laws' closed form of eps (below the critical damping)."""
    import sympy  # heavy: only the exact forms need it

    u = sympy.Symbol("u", positive=True)
    if criterion == "xi":  # the first branch of the closed form, below the critical damping
        return _series_coefficients(eps_closed_form(model, "xi").args[0][0], u, terms)
    v = u / sympy.sqrt(1 + _R(model.b))
    w = sympy.sqrt(1 - v**2 / 4)
    # the force criterion: the oscillator's speed -Y'(t*) at the first zero t* of Y + v Y' (not eps_closed_form's
    # exp(-v t*/2): a second route), atan2(v w, 1 - v^2/2) = atan(v w / (1 - v^2/2)) for small v
    t = (sympy.pi - sympy.atan(v * w / (1 - v**2 / 2))) / w
    expr = -sympy.exp(-v * t / 2) * (sympy.cos(w * t) - v / (2 * w) * sympy.sin(w * t))
    return _series_coefficients(expr, u, terms)


def _scale_free_duration(model, terms):
    """``d_p`` of a scale-free law, criterion xi, from the Gamma form of the duration (polygamma values)."""
    import sympy  # heavy: only the exact forms need it

    u = sympy.Symbol("u", positive=True)
    b = _R(model.b)
    beta = b / (1 + b)
    v = u / sympy.sqrt(1 + b)
    w = sympy.sqrt(1 - v**2 / 4)
    y = beta * v / (4 * w)  # R/2
    c = 1 - beta / 2
    # log|Gamma(c + i y)|^2 = 2 log Gamma(c) + 2 sum_m (-1)^m psi^(2m-1)(c) y^(2m)/(2m)!
    log_ratio = 2 * sum((-1) ** k * sympy.polygamma(2 * k - 1, c) * y ** (2 * k) / sympy.factorial(2 * k)
                        for k in range(1, terms // 2 + 1))
    expr = w ** (beta - 1) * sympy.exp(sympy.pi * beta * v / (4 * w) - log_ratio)
    return _series_coefficients(expr, u, terms)


def _equal_exponents_duration(model, terms):
    r"""``d_p`` of a law with ``a = b`` (both criteria): rationals, from the first integral.

    With ``z = X^(a+1)/(a+1)`` the equation gives ``dz/dv = -v/(1 + u v)`` (``v = X'``), so
    ``z(v) = int_v^1 s/(1 + u s) ds = sum_k (-u)^k (1 - v^(k+2))/(k+2)``, and
    ``dTheta = -dv/(X^a (1 + u v))``: ``Theta = (a+1)^(-alpha) int_(-eps)^1 z^(-alpha) dv/(1 + u v)``,
    ``alpha = a/(a+1)``.  Put ``v = 1 - (1 + eps) s``: z vanishes at both ends, ``z = (1+eps)^2 s (1-s) K(s)/2``
    with K a series in u whose coefficients are polynomials in s (K = 1 at u = 0), and

        Theta / Theta_c0 = ((1 + eps)/2)^(1 - 2 alpha) int_0^1 (s(1-s))^(-alpha) K^(-alpha)/(1 + u v) ds / B,

    ``B = B(1-alpha, 1-alpha)``: every power of s integrates to ``(1-alpha)_j/(2-2alpha)_j`` times B, a
    rational number.
    """
    import sympy  # heavy: only the exact forms need it

    u, s = sympy.symbols("u s")
    alpha = _R(model.a) / (_R(model.a) + 1)
    eps = 1 + sum(_R(e) * u**k for k, e in enumerate(hunt_crossley_eps(terms), 1))
    v = 1 - (1 + eps) * s

    def cut(expr):  # truncate after u^terms
        return sum(sympy.expand(expr).coeff(u, k) * u**k for k in range(terms + 1))

    z = cut(sum((-u) ** k * (1 - v ** (k + 2)) / (k + 2) for k in range(terms + 1)))
    inv = cut(sympy.series(4 / (1 + eps) ** 2, u, 0, terms + 1).removeO())
    K = cut(sum(sympy.cancel(z.coeff(u, k) / (s * (1 - s))) * u**k for k in range(terms + 1)) * inv / 2)
    integrand = cut(sum(sympy.binomial(-alpha, j) * cut((K - 1) ** j) for j in range(terms + 1))
                    * cut(sum((-u * v) ** k for k in range(terms + 1))))
    pref = cut(sympy.series(((1 + eps) / 2) ** (1 - 2 * alpha), u, 0, terms + 1).removeO())
    moments = {j: sympy.rf(1 - alpha, j) / sympy.rf(2 - 2 * alpha, j) for j in range(3 * terms + 3)}
    series = cut(pref * sum(sum(c * moments[j] for (j,), c in sympy.Poly(integrand.coeff(u, k), s).terms())
                            * u**k for k in range(terms + 1)))
    return {k: series.coeff(u, k) for k in range(1, terms + 1)}


def _xi_series(model, terms):
    """The criterion xi, exact: ``({k: e_k}, {k: d_k}, T_0)``, the stages on the exact table, then the closed forms."""
    _, h, _ = first_order(model)
    if model.a == model.b:
        e = {k: _R(v) for k, v in enumerate(hunt_crossley_eps(terms), 1)}
        return e, _equal_exponents_duration(model, terms), 2 * h
    if regime(model) == "scale-free":
        return _scale_free_eps(model, "xi", terms), _scale_free_duration(model, terms), 2 * h
    h = _in_terms_of(model, _M())[0]  # in the symbol M, as the table (replaced by m in _exact)
    eps, tau = _pipeline(_table(model, terms), terms, h, model)
    C, T = _C_T(eps, tau, h, terms)
    e = {k: (-1) ** k * c for k, c in enumerate(C, 1)}
    d = dict(enumerate(T, 1))
    if terms >= 2 and t2_relation(model) is not None:
        d[2] = t2_relation(model)
    return e, d, 2 * h


@functools.lru_cache(maxsize=64)
def _exact(model, criterion, terms):
    import sympy  # heavy: only the exact forms need it

    e, d, T0 = _xi_series(model, terms)
    if criterion == "force" and departs(model):
        # the separation stage on the exact series of xi (for the scale-free laws a second route to the
        # closed form of eps, which the tests compare)
        one = sympy.Integer(1)
        eps = [one] + [e[k] for k in range(1, terms + 1)]
        tau = [T0] + [T0 * d.get(k, 0) for k in range(1, terms + 1)]
        e, d = force_series(eps, tau, terms, convert=lambda f: sympy.Rational(f.numerator, f.denominator),
                            model=model)
        e = {p: v for p, v in e.items() if p <= terms}
        d = {p: v / T0 for p, v in d.items() if p <= terms}
    m = {_M(): first_order(model)[0]}
    e = {Fraction(p): _clean(sympy.sympify(v).subs(m)) for p, v in e.items()}
    d = {Fraction(p): _clean(sympy.sympify(v).subs(m)) for p, v in d.items()}
    return ({str(p): v for p, v in sorted(e.items()) if v != 0},
            {str(p): v for p, v in sorted(d.items()) if v != 0}, _clean(sympy.sympify(T0).subs(m)))


def exact_terms(model, criterion="xi", terms=3):
    """Every ``e_p`` and ``d_p`` (``p <= terms``) of a law and criterion as exact sympy expressions.

    Parameters
    ----------
    model : str or derivation.model.Model
    criterion : {"xi", "force"}
    terms : int
        The highest power K of u, 1 to :data:`derivation.stages.coefficients.MAX_EXACT_TERMS`.

    Returns
    -------
    (dict, dict, sympy.Expr)
        ``eps_exact`` and ``duration_exact`` keyed like ``eps_terms`` ("1", "5/2", ...), and ``T_0``:
        ``eps(u) = 1 + sum_p e_p u^p``, ``duration = T_0 (1 + sum_p d_p u^p)``.  Closed forms where the law
        has them, else expressions in the symbols ``x_j_0``, ``x_j_1`` (:data:`SYMBOLS`).

    Examples
    --------
    Every law: ``e_2 = (1+b)/(1+a) e_1^2`` (the paper's ``C_2 = 3 C_1^2/5``):

    >>> from derivation.model import model_from
    >>> e, d, T0 = exact_terms(model_from("viscoelastic"), "xi", 2)
    >>> e["1"]
    -10*2**(4/5)*5**(3/5)*sqrt(pi)*gamma(3/5)/(11*gamma(1/10))
    >>> import sympy
    >>> sympy.simplify(e["2"] / e["1"] ** 2), sympy.simplify(d["1"] / e["1"])
    (3/5, -1/10)

    The linear spring, both criteria (the force criterion's ``e_2 = pi^2/8 + 1/2``):

    >>> e, d, T0 = exact_terms(model_from("linear"), "xi", 2)
    >>> e, d, T0
    ({'1': -pi/2, '2': pi**2/8}, {'2': 1/8}, pi)
    >>> exact_terms(model_from("linear"), "force", 2)[0]
    {'1': -pi/2, '2': 1/2 + pi**2/8}
    """
    terms = integer(terms, "terms", 1, MAX_EXACT_TERMS)
    return _exact(model, criterion, terms)


def exact_strings(model, criterion="xi", terms=3):
    """:func:`exact_terms` as sympy-parsable strings (the JSON of ``coefficients --exact``).

    Examples
    --------
    Hunt-Crossley's duration is rational too (the first integral, :func:`_equal_exponents_duration`):

    >>> from derivation.model import model_from
    >>> exact_strings(model_from("hunt-crossley"), "xi", 2)[:2]
    ({'1': '-2/3', '2': '4/9'}, {'1': '1/15', '2': '14/675'})
    """
    e, d, T0 = exact_terms(model, criterion, terms)
    return {p: str(v) for p, v in e.items()}, {p: str(v) for p, v in d.items()}, str(T0)


def check_exact(model, criterion="xi", terms=3, digits=20):
    """Evaluate every exact expression and compare it with the numeric series to ``digits`` digits.

    The symbols ``x_j_0``, ``x_j_1`` take the values of :mod:`derivation.stages.values` at ``digits + 20`` digits; the
    numeric side is :func:`derivation.stages.coefficients.expansion` (its own two-run check).

    Returns
    -------
    dict
        ``{"eps": {p: (exact value, numeric value)}, "duration": {...}, "T_0": (...)}`` as decimal strings;
        raises ArithmeticError if any pair differs beyond the last digit.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> r = check_exact(model_from("tsuji"), "xi", 2, 15)
    >>> r["eps"]["2"]
    ('0.986960440108936', '0.986960440108936')
    """
    import sympy  # heavy: only the exact forms need it

    terms = integer(terms, "terms", 1, MAX_EXACT_TERMS)
    digits = check_digits(digits)
    e, d, T0 = exact_terms(model, criterion, terms)
    r = expansion(terms, digits, criterion, model)
    dps = digits + 20
    X, dX, _ = values_at_half_time(terms, dps, model=model)
    values = {sympy.Symbol(f"x_{j}_{n}"): sympy.Float(V[j], dps) for j in range(1, terms + 1)
              for n, V in ((0, X), (1, dX))}
    tol = mpmath.mpf(10) ** (1 - digits)

    def pair(expr, ref, where):
        with mpmath.workdps(dps):
            value = mpmath.mpf(sympy.N(expr.xreplace(values), dps))
            ref = mpmath.mpf(ref)
            if abs(value - ref) > tol * max(abs(ref), mpmath.mpf(10) ** -dps):
                raise ArithmeticError(f"{where}: exact {mpmath.nstr(value, digits)} != numeric "
                                      f"{mpmath.nstr(ref, digits)}")
            return decimal(value, digits), decimal(ref, digits)

    out = {"eps": {}, "duration": {}}
    for key, exact, numeric in (("eps", e, r.eps_terms), ("duration", d, r.duration_terms)):
        numeric = {str(p): v for p, v in numeric.items()}
        for p in sorted(set(exact) | set(numeric), key=Fraction):
            zero = sympy.Integer(0)
            out[key][p] = pair(exact.get(p, zero), numeric.get(p, 0), f"{key} term u^{p} of {model.name}")
    out["T_0"] = pair(T0, r.T_0, "T_0")
    return out


def paper_exact_forms(terms, digits, expansion_xi):
    """The paper's law in its own notation, exactly: Theta_c0, x_0(h), C_1 in closed form, the relations of C_2
    and T_2 found, and every C_k and T_k as an exact expression.

    Parameters
    ----------
    terms, digits : int
        K and the digits the T_2 relation is checked to.
    expansion_xi : derivation.stages.coefficients.Expansion
        The paper's law's coefficients to ``digits`` digits (:func:`derivation.stages.coefficients.coefficients`),
        against which the T_2 relation (found by PSLQ, :func:`derivation.stages.closed_forms.search_closed_form`)
        is checked.

    Returns
    -------
    tuple
        ``(forms, (C, T))``: ``forms`` the strings of ``derivation coefficients --exact --format json``'s
        ``"exact"`` (``h``, ``Theta_c0``, ``x_0(h)``, ``x_0''(h)``, ``C_1_closed_form``, ``C_2_relation``,
        ``T_2_relation``, ``C`` and ``T`` by k), and the sympy expressions of the C_k and T_k.

    Examples
    --------
    >>> from derivation.stages.coefficients import coefficients
    >>> forms, _ = paper_exact_forms(2, 20, coefficients(2, 20))
    >>> forms["C_2_relation"], forms["T_2_relation"][:27]
    ('C_2 = 3/5 * C_1**2', 'T_2 = 2/11 * C_1 / Theta_c0')
    """
    import sympy  # heavy: only the exact forms need it

    Ce, Te = exact_coefficients(terms)[:2]
    t2_closed = t2(digits + 10)
    forms = {
        "h": "Theta_c0/2",
        "Theta_c0": str(theta_c0_expr()),
        "x_0(h)": str(max_compression_expr()),
        "x_0''(h)": "-x_0(h)**(3/2)",
        "C_1_closed_form": str(c1_expr()),
        "C_2_relation": f"C_2 = {sympy.simplify(Ce[1] / Ce[0] ** 2)} * C_1**2" if terms >= 2 else "",
        # found by PSLQ, checked here to the digits asked for
        "T_2_relation": (f"T_2 = 2/11 * C_1 / Theta_c0 (PSLQ; agrees to {digits} digits here, not proven)"
                         if terms >= 2 and decimal(expansion_xi.T[1], digits) == decimal(t2_closed, digits) else ""),
        "C": {str(k + 1): str(e) for k, e in enumerate(Ce)},
        "T": {str(k + 1): str(e) for k, e in enumerate(Te)},
    }
    return forms, (Ce, Te)


@dataclass(frozen=True)
class ExactForms:
    """The exact forms of an expansion, each checked against its value (:func:`exact_forms`).

    Attributes
    ----------
    eps_terms, duration_terms : dict
        ``{"p": sympy expression}`` of every ``e_p`` and ``d_p``, keyed by the power as text (:func:`exact_terms`).
    T_0 : sympy.Expr
    symbols : str
        What the symbols of the expressions mean (:data:`SYMBOLS`).
    paper : dict or None
        The paper's law, criterion xi: its closed forms and every C_k, T_k as strings (:func:`paper_exact_forms`).
    paper_C, paper_T : tuple or None
        The sympy expressions of those C_k and T_k.
    in_C_T : tuple or None
        The paper's law, criterion force: ``(e_p, d_p)`` exactly in the C_k, T_k of the criterion xi and Theta_c0
        (:func:`derivation.stages.coefficients.exact_expansion`).
    """
    eps_terms: dict
    duration_terms: dict
    T_0: object
    symbols: str = SYMBOLS
    paper: dict | None = None
    paper_C: tuple | None = None
    paper_T: tuple | None = None
    in_C_T: tuple | None = None


def exact_forms(r):
    """Every coefficient of the expansion ``r`` as an exact expression, each checked against its value to
    ``r.digits`` digits, and for the paper's law its forms in its own notation.

    Parameters
    ----------
    r : derivation.stages.coefficients.Expansion
        The numbers to check against (its model, criterion, K and digits).

    Returns
    -------
    ExactForms

    Raises
    ------
    ArithmeticError
        If an expression disagrees with its value (an internal error).

    Examples
    --------
    >>> from derivation.model import model_from
    >>> f = exact_forms(expansion(2, 15, "xi", model_from("hunt-crossley")))
    >>> f.eps_terms, f.paper is None
    ({'1': -2/3, '2': 4/9}, True)
    """
    K, digits = r.terms, r.digits
    e, d, T_0 = exact_terms(r.model, r.criterion, K)
    check_exact(r.model, r.criterion, K, digits)  # ArithmeticError if any expression is off
    if entry(r.model).notation != "paper":
        return ExactForms(e, d, T_0)
    if r.criterion == "xi":
        forms, (Ce, Te) = paper_exact_forms(K, digits, r)
        return ExactForms(e, d, T_0, paper=forms, paper_C=tuple(Ce), paper_T=tuple(Te))
    return ExactForms(e, d, T_0, in_C_T=exact_expansion(K, "force"))
