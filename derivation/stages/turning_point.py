r"""Stage 2: the shift ``delta`` of the maximum compression and ``x(Theta_m)``.

Write ``X = x / v^(4/5) = sum_j u^j x_j(Theta)`` (paper eq. (xkdef)) and
``h = Theta_c0 / 2``.  The maximum of the damped collision lies at
``Theta_m = h + delta(u)`` where ``X'(h + delta) = 0`` (paper eq. (tmp1)).  Taylor
expansion about ``h`` gives, with ``V[j][n] = x_j^(n)(h)``,

    0 = sum_j u^j sum_n V[j][n+1] delta^n / n!,

solved here for ``delta = sum_k delta_k u^k`` order by order: the ``u^k``
coefficient is linear in ``delta_k`` with factor ``V[0][2] = x_0''(h)``, because
``x_0'(h) = 0``.  Then

    X(Theta_m) = M(u) = sum_j u^j sum_n V[j][n] delta^n / n!

(paper eq. (sol1); ``M_2`` is the paper's ``beta``).  Both functions work on
any number domain: sympy symbols give the exact expressions in the values
``x_j^(n)(h)``, mpmath numbers give their values.
"""

from __future__ import annotations

from ..checks import InputError
from . import powerseries as ps

__all__ = ["shift_of_maximum", "value_at_maximum", "symbolic_table"]


def _check_table(V, terms, need):
    for j in range(terms + 1):
        for n in range(need - j + 1):
            try:
                V[j][n]
            except (IndexError, KeyError, TypeError):
                raise InputError(f"V must hold x_j^(n)(h) for j + n <= {need}; missing V[{j}][{n}]", name="V") from None
    if V[0][1] != 0:
        raise InputError("V[0][1] = x_0'(h) must be exactly zero")


def _taylor(rows, delta, terms):
    # sum_n rows[n](u) * delta(u)^n / n!, truncated after u^terms (delta = O(u))
    top = min(terms, len(rows) - 1)
    result = list(rows[top][: terms + 1])
    for n in range(top - 1, -1, -1):
        prod = ps.mul(result, delta, terms)
        result = [r + ps.divide(p, n + 1) for r, p in zip(rows[n][: terms + 1], prod, strict=True)]
    return result


def _rows(V, terms, offset):
    zero = V[0][0] - V[0][0]
    return [
        [V[j][n + offset] if j + n + offset <= terms + offset else zero for j in range(terms + 1)]
        for n in range(terms + 1)
    ]


def shift_of_maximum(V, terms):
    """The series ``delta(u) = sum_k delta_k u^k`` of the shift of the maximum.

    Parameters
    ----------
    V : table
        ``V[j][n] = x_j^(n)(Theta_c0/2)`` for ``j + n <= terms + 1``, with
        ``V[0][1] == 0``; sympy expressions or mpmath numbers.
    terms : int
        Highest power of u.

    Returns
    -------
    list
        ``[0, delta_1, ..., delta_order]``.

    Examples
    --------
    The paper's eq. (delta), ``delta_1 = -x_1'(h) / x_0''(h)``:

    >>> from derivation.stages.turning_point import symbolic_table
    >>> shift_of_maximum(symbolic_table(1), 1)[1]
    -x_1'(h)/x_0''(h)
    """
    _check_table(V, terms, terms + 1)
    zero = V[0][0] - V[0][0]
    rows = _rows(V, terms, 1)
    delta = [zero] * (terms + 1)
    for k in range(1, terms + 1):
        residual = _taylor(rows, delta, k)
        delta[k] = ps.divide(-residual[k], V[0][2])
    return delta


def value_at_maximum(V, delta, terms):
    """The series ``M(u) = X(Theta_m; u)`` of the maximum compression (paper eq. (sol1)).

    Parameters
    ----------
    V : table
        As for :func:`shift_of_maximum`.
    delta : list
        The result of :func:`shift_of_maximum`.
    terms : int
        Highest power of u.

    Returns
    -------
    list
        ``[M_0, ..., M_order]``; ``x(Theta_m) = v^(4/5) M(alpha v^(1/5))``.

    Examples
    --------
    The paper's ``beta`` is ``M_2``:

    >>> import sympy
    >>> from derivation.stages.turning_point import symbolic_table
    >>> V = symbolic_table(2)
    >>> sympy.simplify(value_at_maximum(V, shift_of_maximum(V, 2), 2)[2])
    x_2(h) - x_1'(h)**2/(2*x_0''(h))
    """
    _check_table(V, terms, terms)
    return _taylor(_rows(V, terms, 0), delta, terms)


def symbolic_table(terms):
    """Table of sympy symbols ``x_j^(n)(h)`` for ``j + n <= terms + 1``, ``x_0'(h) = 0``.

    Examples
    --------
    >>> symbolic_table(1)
    [[x_0(h), 0, x_0''(h)], [x_1(h), x_1'(h)]]
    """
    import sympy  # heavy: sympy's import costs about a second

    table = []
    for j in range(terms + 1):
        row = []
        for n in range(terms + 2 - j):
            if j == 0 and n == 1:
                row.append(sympy.Integer(0))
            else:
                row.append(sympy.Symbol(f"x_{j}{chr(39) * n}(h)" if n < 4 else f"x_{j}^({n})(h)"))
        table.append(row)
    return table
