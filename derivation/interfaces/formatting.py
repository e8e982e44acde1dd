"""Text, LaTeX and JSON renderings of series terms (used by the CLI and notebooks)."""

from __future__ import annotations

import re
from fractions import Fraction

__all__ = ["term_text", "terms_text", "terms_latex", "expr_latex", "frac_latex", "fraction_key"]


def _power_text(name, p):
    if p == 0:
        return ""
    if p == 1:
        return name
    return f"{name}^{p}" if p.denominator == 1 else f"{name}^({p})"


def _power_latex(name, p):
    if p == 0:
        return ""
    if p == 1:
        return name
    if p.denominator == 1:
        return f"{name}^{{{p}}}"
    return f"{name}^{{\\frac{{{p.numerator}}}{{{p.denominator}}}}}"


def term_text(t, first=False):
    """One term as text, e.g. ``- 4/15 alpha v Theta^(5/2)``.

    Examples
    --------
    >>> from derivation.stages.series import Term
    >>> term_text(Term(Fraction(5, 2), 1, Fraction(1), Fraction(-4, 15)))
    '- 4/15 alpha v Theta^(5/2)'
    """
    c = t.coefficient
    sign = "-" if c < 0 else ("" if first else "+")
    mag = abs(c)
    factors = [_power_text("alpha", Fraction(t.alpha)), _power_text("v", t.v), _power_text("Theta", t.theta)]
    factors = [f for f in factors if f]
    body = " ".join(([str(mag)] if mag != 1 or not factors else []) + factors)
    return f"{sign} {body}".strip() if sign else body


def terms_text(name, terms, per_line=4):
    """A sum of terms laid out like the paper's equations, a few terms a line.

    Examples
    --------
    >>> from derivation.stages.series import x_terms
    >>> print(terms_text("x", x_terms(4)))
    x = v^(4/5) Theta - 4/15 alpha v Theta^(5/2) - 4/35 v^(4/5) Theta^(7/2) + 1/15 alpha^2 v^(6/5) Theta^4
    """
    if not terms:
        return f"{name} = 0"
    parts = [term_text(t, first=(i == 0)) for i, t in enumerate(terms)]
    lines = []
    for i in range(0, len(parts), per_line):
        lines.append(" ".join(parts[i : i + per_line]))
    pad = " " * (len(name) + 3)
    return f"{name} = " + ("\n" + pad).join(lines)


def terms_latex(name, terms):
    r"""A sum of terms as LaTeX ready to paste.

    Examples
    --------
    >>> from derivation.stages.series import eta_terms
    >>> print(terms_latex(r"\eta", eta_terms(2.5)))
    \eta = -\frac{4}{15} \alpha v^{\frac{1}{5}} \Theta^{\frac{3}{2}} - \frac{4}{35} \Theta^{\frac{5}{2}}
    """
    out = []
    for i, t in enumerate(terms):
        c = t.coefficient
        sign = "-" if c < 0 else "+"
        mag = abs(c)
        factors = [_power_latex("\\alpha", Fraction(t.alpha)), _power_latex("v", t.v), _power_latex("\\Theta", t.theta)]
        factors = [f for f in factors if f]
        if mag.denominator != 1:
            coef = f"\\frac{{{mag.numerator}}}{{{mag.denominator}}}"
        else:
            coef = "" if (mag == 1 and factors) else str(mag)
        body = " ".join(([coef] if coef else []) + factors)
        if i == 0:
            out.append(("-" if sign == "-" else "") + body)
        else:
            out.append(f"{sign} {body}")
    return f"{name} = " + (" ".join(out) if out else "0")


def _symbol_latex(name):
    # "x_1''(h)" -> "x_{1}^{\prime\prime}(h)", "x_0^(5)(h)" -> "x_{0}^{(5)}(h)"; other names unchanged
    m = re.fullmatch(r"x_(\d+)('*)(?:\^\((\d+)\))?\(h\)", name)
    if not m:
        return None
    j, primes, n = m.groups()
    sup = "\\prime" * len(primes) if primes else (f"({n})" if n else "")
    return f"x_{{{j}}}" + (f"^{{{sup}}}" if sup else "") + "(h)"


def expr_latex(expr):
    r"""LaTeX of an exact expression in the values ``x_j^(n)(h)``, with the derivatives as superscripts.

    The result parses in matplotlib's mathtext (so in TeX too).

    Examples
    --------
    >>> import sympy
    >>> print(expr_latex(sympy.Symbol("x_0'''(h)") / sympy.Symbol("x_1(h)")))
    \frac{x_{0}^{\prime\prime\prime}(h)}{x_{1}(h)}
    """
    import sympy  # heavy: only the exact expressions need it

    names = {s: _symbol_latex(s.name) for s in expr.free_symbols}
    return sympy.latex(expr, symbol_names={s: n for s, n in names.items() if n})


def frac_latex(text):
    r"""A rational given as text in LaTeX, integers as they are.

    Examples
    --------
    >>> print(frac_latex("-4/15"), frac_latex("3"))
    \frac{-4}{15} 3
    """
    q = Fraction(text)
    return str(q) if q.denominator == 1 else f"\\frac{{{q.numerator}}}{{{q.denominator}}}"


def fraction_key(text):
    """Sort key of a rational power given as text (``"5/2"``)."""
    return Fraction(text)
