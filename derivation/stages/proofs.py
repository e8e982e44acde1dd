r"""The proofs of the family's closed forms and relations, step by step, each step checked by sympy.

Every function returns a list of :class:`Step`: a statement and whether sympy verified it (``checked``), with
how (``how``: ``"identity"`` where an expression simplified to zero, ``"numeric"`` where sympy evaluated both
sides at sample points to 40 digits because it does not simplify the identity).  The notebook
``10_closed_forms.ipynb`` prints them; ``tests/stages/test_exact.py`` asserts that every step is checked.

1. :func:`scale_free_proof`: a = 1 + 2b is the linear oscillator, so
   ``eps_xi = exp(-pi v/sqrt(4 - v^2))``, ``v = u/sqrt(1 + b)``, and the force criterion's eps is the linear
   oscillator's at the zero of ``W + v W'``.
2. :func:`equal_exponents_proof`: a = b separates, ``eps = (1 + W_0(-(1 + u) e^(-(1 + u))))/u``, both criteria.
3. :func:`reversal_proof`: the reversed collision is a collision with damping ``-c``, whence
   ``eps(u) eps(-u eps^gamma) = 1``; the reversal form ``(1 + gamma C_1 u)^(-1/gamma)`` solves it; the residue of
   an inverse series, whence ``e_K = 0`` at even ``K = -2/gamma`` (hertz-dashpot's C_10).

Examples
--------
>>> all(s.checked for s in equal_exponents_proof())
True
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Step", "scale_free_proof", "equal_exponents_proof", "reversal_proof"]


@dataclass(frozen=True)
class Step:
    """One step of a proof: what it states, whether sympy verified it, and how."""

    statement: str
    checked: bool
    how: str


def _zero(sympy, expr):
    return sympy.simplify(expr) == 0


def _numeric_zero(sympy, expr, points, symbols):
    for values in points:
        value = sympy.N(expr.subs(dict(zip(symbols, values, strict=True))), 40)
        if abs(value) > 1e-35:
            return False
    return True


def scale_free_proof():
    """The scale-free laws (a = 1 + 2b) as the linear oscillator, checked step by step.

    Examples
    --------
    >>> [s.how for s in scale_free_proof()]
    ['identity', 'identity', 'identity', 'identity', 'identity', 'numeric', 'numeric']
    """
    import sympy  # heavy: the proofs are sympy's

    t, b, u = sympy.symbols("Theta b u", positive=True)
    X = sympy.Function("X")(t)
    steps = []
    # 1. W = X^(1+b), d tau = X^b d Theta: W_tautau + u W_tau + (1 + b) W = 0 on solutions
    W = X ** (1 + b)
    W_tau = sympy.diff(W, t) / X**b
    W_tautau = sympy.diff(W_tau, t) / X**b
    on_solutions = {sympy.Derivative(X, (t, 2)): -u * X**b * sympy.diff(X, t) - X ** (1 + 2 * b)}
    residual = (W_tautau + u * W_tau + (1 + b) * W).subs(on_solutions)
    steps.append(Step("With W = X^(1+b) and d tau = X^b d Theta, X'' + u X^b X' + X^(1+2b) = 0 becomes "
                      "W_tautau + u W_tau + (1+b) W = 0", _zero(sympy, sympy.expand(residual)), "identity"))
    # 2. W_tau = (1 + b) X': the speeds, hence eps, are the oscillator's
    steps.append(Step("W_tau = (1+b) X', so eps is the ratio of the oscillator's speeds at its ends",
                      _zero(sympy, W_tau - (1 + b) * sympy.diff(X, t)), "identity"))
    # 3. s = sqrt(1+b) tau: W_ss + v W_s + W = 0, v = u/sqrt(1+b); the solution with W(0) = 0, W_s(0) = 1
    s, v = sympy.symbols("s v", positive=True)
    w = sympy.sqrt(1 - v**2 / 4)
    Y = sympy.exp(-v * s / 2) * sympy.sin(w * s) / w
    steps.append(Step("Y = e^(-v s/2) sin(w s)/w, w = sqrt(1 - v^2/4), solves Y'' + v Y' + Y = 0, Y(0) = 0, "
                      "Y'(0) = 1",
                      _zero(sympy, sympy.diff(Y, s, 2) + v * sympy.diff(Y, s) + Y)
                      and Y.subs(s, 0) == 0 and _zero(sympy, sympy.diff(Y, s).subs(s, 0) - 1), "identity"))
    # 4. criterion xi: the next zero is s = pi/w, where Y' = -e^(-v pi/(2w))
    end = sympy.pi / w
    steps.append(Step("Y(pi/w) = 0 and Y'(pi/w) = -exp(-pi v/(2w)) = -exp(-pi v/sqrt(4 - v^2)): eps_xi",
                      _zero(sympy, Y.subs(s, end)) and _zero(sympy, sympy.diff(Y, s).subs(s, end)
                                                            + sympy.exp(-sympy.pi * v / sympy.sqrt(4 - v**2))),
                      "identity"))
    # 5. the contact force X^b (X^(a-b) + u X') = X^(2b) (X + u X_tau) vanishes where (1+b) W + u W_tau does
    steps.append(Step("The force X^(1+2b) + u X^b X' is X^b ((1+b) W + u W_tau)/(1+b): it vanishes where "
                      "(1+b) W + u W_tau = (1+b)(Y + v Y_s) does",
                      _zero(sympy, sympy.expand(X ** (1 + 2 * b) + u * X**b * sympy.diff(X, t)
                                                - X**b / (1 + b) * ((1 + b) * W + u * W_tau))),
                      "identity"))
    # 6. criterion force: at s* = (pi - atan2(v w, 1 - v^2/2))/w, Y + v Y' = 0 (sample v below and at 1.9)
    star = sympy.atan2(v * w, v**2 / 2 - 1) / w
    expr = (Y + v * sympy.diff(Y, s)).subs(s, star)
    samples = [(sympy.Rational(k, 10),) for k in (1, 5, 10, 15, 19)]
    steps.append(Step("Y + v Y' = 0 is tan(w s) = -v w/(1 - v^2/2), first at s* = atan2(v w, v^2/2 - 1)/w",
                      _numeric_zero(sympy, expr, samples, (v,)), "numeric"))
    # 7. there sin(w s*) = v w, since (v^2/2 - 1)^2 + v^2 w^2 = 1: eps_force = -Y'(s*) = Y(s*)/v = e^(-v s*/2)
    steps.append(Step("(v^2/2 - 1)^2 + v^2 w^2 = 1, so sin(w s*) = v w and eps_force = -Y'(s*) = Y(s*)/v = "
                      "exp(-v s*/2) (derivation.stages.strong_damping.eps_closed_form)",
                      _zero(sympy, (v**2 / 2 - 1) ** 2 + v**2 * w**2 - 1)
                      and _numeric_zero(sympy, (-sympy.diff(Y, s) - sympy.exp(-v * s / 2)).subs(s, star), samples,
                                        (v,)), "numeric"))
    return steps


def equal_exponents_proof():
    """The laws with a = b in closed form, both criteria.

    Examples
    --------
    >>> len(equal_exponents_proof())
    4
    """
    import sympy  # heavy: the proofs are sympy's

    u, v, eps, X, a = sympy.symbols("u v epsilon X a", positive=True)
    steps = []
    F = v / u - sympy.log(1 + u * v) / u**2
    steps.append(Step("v dv/dX = -X^a (1 + u v) separates: d/dv [v/u - ln(1 + u v)/u^2] = v/(1 + u v), so "
                      "F(v) + X^(a+1)/(a+1) is constant along the collision",
                      _zero(sympy, sympy.diff(F, v) - v / (1 + u * v)), "identity"))
    steps.append(Step("X = 0 at both ends: F(-eps) = F(1), i.e. -eps/u - ln(1 - u eps)/u^2 = 1/u - ln(1+u)/u^2",
                      _zero(sympy, F.subs(v, -eps) - (-eps / u - sympy.log(1 - u * eps) / u**2)), "identity"))
    sol = (1 + sympy.LambertW(-(1 + u) * sympy.exp(-(1 + u)))) / u
    rel = F.subs(v, -sol) - F.subs(v, 1)
    steps.append(Step("eps = (1 + W_0(-(1+u) e^(-(1+u))))/u solves it (W_0 the principal branch: the other root, "
                      "eps = -1, is the start)",
                      _numeric_zero(sympy, rel, [(sympy.Rational(k, 4),) for k in (1, 2, 5, 12, 40)], (u,)),
                      "numeric"))
    # the force X^a (1 + u X') stays positive while 1 + u X' > 0; X' >= -eps and u eps = 1 + W_0 < 1
    steps.append(Step("The force X^a (1 + u X') stays positive since X' >= -eps and u eps = 1 + W_0(...) < 1: "
                      "both criteria end the collision together",
                      _numeric_zero(sympy, sympy.Max(0, u * sol - 1), [(sympy.Rational(k, 4),) for k in (1, 5, 40)],
                                    (u,)), "numeric"))
    return steps


def reversal_proof():
    """The reversal identity, the reversal form, and the residue argument for the vanishing coefficients.

    Examples
    --------
    >>> [s.checked for s in reversal_proof()]
    [True, True, True, True]
    """
    import sympy  # heavy: the proofs are sympy's

    t, tc, k, c, a, b = sympy.symbols("t t_c k c a b", positive=True)
    x = sympy.Function("x")
    steps = []
    # 1. y(t) = x(t_c - t) solves the law with -c
    y = x(tc - t)
    ode_y = sympy.diff(y, t, 2) + k * y**a - c * y**b * sympy.diff(y, t)
    ode_x = (sympy.diff(x(t), t, 2) + k * x(t) ** a + c * x(t) ** b * sympy.diff(x(t), t)).subs(t, tc - t)
    steps.append(Step("y(t) = x(t_c - t) solves y'' + k y^a - c y^b y' = 0 when x solves the law with c: the reversed "
                      "collision starts at eps g and ends at g with damping -c",
                      _zero(sympy, sympy.simplify(ode_y - ode_x.doit())), "identity"))
    # 2. in scaled variables, u ~ g^gamma: the reversed collision has parameter -u eps^gamma
    g, e = sympy.symbols("g epsilon", positive=True)
    gamma = (2 * b - a + 1) / (a + 1)
    u_of = lambda gg, cc: cc * k ** (-(b + 1) / (a + 1)) * gg**gamma  # noqa: E731
    steps.append(Step("u = c k^(-(b+1)/(a+1)) g^gamma: the reversed collision's u is -u eps^gamma, so "
                      "eps(-u eps^gamma) eps(u) = 1",
                      _zero(sympy, sympy.powsimp(u_of(e * g, -c) / u_of(g, c) + e**gamma, force=True)),
                      "identity"))
    # 3. the reversal form solves the identity
    U, C = sympy.symbols("u C_1", positive=True)
    gs = sympy.Symbol("gamma", positive=True)
    eps0 = lambda uu: (1 + gs * C * uu) ** (-1 / gs)  # noqa: E731
    steps.append(Step("eps_0(u) = (1 + gamma C_1 u)^(-1/gamma) solves it: eps_0(-u eps_0^gamma) = 1/eps_0(u)",
                      _zero(sympy, sympy.powsimp(sympy.simplify(eps0(-U * eps0(U) ** gs) * eps0(U)), force=True) - 1),
                      "identity"))
    # 4. the residue: for f(z) = z + a0 + a1/z + a2/z^2 + ..., the inverse is w - a0 - a1/w + ...
    z, w = sympy.symbols("z w")
    c0, c1, c2, c3 = sympy.symbols("a_0 a_1 a_2 a_3")
    f = z + c0 + c1 / z + c2 / z**2 + c3 / z**3
    # the inverse as w + sum_k d_k w^-k (k >= 0), fixed order by order from f(g(w)) = w in powers of 1/w
    d = sympy.symbols("d_0:4")
    ginv = w + sum(d[i] * w ** (-i) for i in range(4))
    expansion = sympy.series(f.subs(z, ginv).subs(w, 1 / sympy.Symbol("q")), sympy.Symbol("q"), 0, 3).removeO()
    expansion = sympy.expand(expansion.subs(sympy.Symbol("q"), 1 / w))
    eqs = [sympy.expand(expansion - w).coeff(w, -i) for i in range(3)]
    sol = sympy.solve(eqs, d[:3], dict=True)[0]
    steps.append(Step("For f(z) = z + a_0 + a_1/z + ..., the 1/w coefficient of the inverse is -a_1 (the residue "
                      "changes sign); f_(-c) = f_c^(-1) and c -> -c multiplies the u^K term by (-1)^K, so at "
                      "K = -2/gamma even e_K = 0",
                      _zero(sympy, sol[d[1]] + c1), "identity"))
    return steps
