r"""Stage 3: the inverse collision, the matching at the maximum, and ``v'``.

The inverse collision (paper eqs. (reversal), (xinv)) is the forward one with
``alpha -> -alpha`` and ``v -> v'``; its scaled parameter is
``u' = alpha v'^(1/5) = u eps^(1/5)`` with ``eps = v'/v``.  Both collisions reach
the same maximum compression, so with ``M`` from
:func:`derivation.stages.turning_point.value_at_maximum` (paper eqs. (sol1), (sol2))

    v^(4/5) M(u) = v'^(4/5) M(-u')   <=>   eps^(4/5) M(-u eps^(1/5)) = M(u).

Writing ``eps = 1 + sum_k e_k u^k``, the ``u^k`` coefficient of the difference is
linear in ``e_k`` with factor ``(4/5) M_0``, which gives ``e_k`` order by order.
In the paper's sign convention ``C_k = (-1)^k e_k``.

The duration in scaled time is the time to the maximum plus the time of the
inverse collision to its maximum, measured in the forward scaling (paper
eq. (Thetac) and the line above it):

    tau(u) = v^(1/5) t_c = h + delta(u) + eps^(-1/5) (h + delta(-u eps^(1/5))),

and ``T_k = [u^k] tau / Theta_c0`` with ``Theta_c0 = 2 h``.
"""

from __future__ import annotations

from fractions import Fraction

from ..model import VISCOELASTIC
from . import powerseries as ps

__all__ = ["restitution_series", "duration_series"]


def _exponents(model):
    # (length, velocity, time) exponents of the inverse collision: 4/5, 1/5, -1/5 for the paper's law
    return model.length_exponent, model.velocity_exponent, model.time_exponent


def _minus_u_eps(eps, terms, gamma=Fraction(1, 5)):
    # -u eps^gamma, the parameter of the inverse collision
    root = ps.power(eps, gamma, terms)
    return [-c for c in ps.shift(root, terms)]


def restitution_series(M, terms, model=VISCOELASTIC):
    """``eps(u) = v'/v`` as a series in ``u`` from the matching condition.

    Parameters
    ----------
    M : list
        ``[M_0, ..., M_order]``, the maximum compression ``X(Theta_m; u)``.
    terms : int
        Highest power of u.
    model : derivation.model.Model
        For another member of the family the matching condition reads
        ``eps^(2/(a+1)) M(-u eps^gamma) = M(u)``, ``gamma = (2b-a+1)/(a+1)``
        (default: the paper's law, ``4/5`` and ``1/5``).

    Returns
    -------
    list
        ``[1, e_1, ..., e_order]``; ``C_k = (-1)**k * e_k``.

    Examples
    --------
    The paper's eqs. (solvs)-(Cdef) with its ``x_1/x_0`` written ``r``:
    ``e_1 = 5 r / 2`` and ``e_2 = 15 r^2 / 4`` (so ``C_2 = 3 C_1^2 / 5``).

    >>> import sympy
    >>> B0, r, beta = sympy.symbols("B0 r beta")
    >>> e = restitution_series([B0, r * B0, beta], 2)
    >>> e[1], sympy.factor(e[2])
    (5*r/2, 15*r**2/4)
    """
    one = ps.divide(M[0], M[0])
    zero = one - one
    eps = [one] + [zero] * terms
    lam, gamma, _ = _exponents(model)
    # exact for Fraction exponents; a symbolic one (the general proofs of derivation.stages.exact) multiplies
    denominator = ps.divide(M[0] * lam.numerator, lam.denominator) if isinstance(lam, Fraction) else M[0] * lam
    for k in range(1, terms + 1):
        w = _minus_u_eps(eps[: k + 1], k, gamma)
        lhs = ps.mul(ps.power(eps[: k + 1], lam, k), ps.compose(M[: k + 1], w, k), k)
        eps[k] = ps.divide(-(lhs[k] - M[k]), denominator)
    return eps


def duration_series(h, delta, eps, terms, model=VISCOELASTIC):
    """``tau(u) = v^(1/5) t_c`` as a series in ``u``.

    Parameters
    ----------
    h : number
        Half the undamped duration, ``Theta_c0 / 2``.
    delta : list
        Shift of the maximum, :func:`derivation.stages.turning_point.shift_of_maximum`.
    eps : list
        :func:`restitution_series`.
    terms : int
        Highest power of u.
    model : derivation.model.Model
        For another member of the family the inverse collision's time unit is
        ``eps^((1-a)/(a+1))`` times the forward one (default: ``eps^(-1/5)``).

    Returns
    -------
    list
        ``[2 h, tau_1, ..., tau_order]``; ``T_k = tau_k / (2 h)``.

    Examples
    --------
    First order, paper eq. (Thetac): ``tau_1 = -2 h e_1 / 10``.

    >>> import sympy
    >>> h, d1, e1 = sympy.symbols("h d1 e1")
    >>> duration_series(h, [0, d1], [1, e1], 1)
    [2*h, -e1*h/5]
    """
    _, gamma, mu = _exponents(model)
    w = _minus_u_eps(eps, terms, gamma)
    theta_m = [h + delta[0]] + list(delta[1 : terms + 1])
    back = ps.compose(theta_m, w, terms)
    back = ps.mul(ps.power(eps[: terms + 1], mu, terms), back, terms)
    return [a + b for a, b in zip(theta_m, back, strict=True)]
