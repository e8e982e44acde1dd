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
from dataclasses import dataclass
from fractions import Fraction
from math import lcm

from ..checks import InputError, rational
from ..model import VISCOELASTIC
from ..progress import bar
from . import powerseries as ps
from .kernels import model_eta_coefficients
from .series import MAX_POWER, parse_power

__all__ = ["departure_series", "force_series", "force_powers", "departs", "energy_estimate", "ThetaSeries",
           "theta_series", "MAX_ORDER", "MAX_ORDER_FAST"]


@functools.lru_cache(maxsize=16)
def _departure(q_terms, model):
    a, b = model.a, model.b
    kappa = 1 / (a - b)
    c = model_eta_coefficients(model, max_order=q_terms)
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
            p = j * (b + 1) + n * (a + 1)
            if p not in powers:
                powers[p] = ps.power(phi[: top + 1], p, top - 1) if top > 1 else [one]
            sign = -1 if j % 2 else 1
            for i, v in enumerate(powers[p][: top + 1 - m]):
                eta[i + m] += sign * cjn * v
                slope[i + m] += sign * cjn * (p + 1) * v
        eta[0] += 1
        slope[0] += 1
        lifted = slope if kappa == 1 else ps.power(slope, kappa, top)
        phi = ps.mul(lifted, ps.inverse(eta, top), top) + phi[top + 1:]
    return tuple(phi), tuple(slope)


def departs(model):
    """Whether the force criterion differs from ``xi`` at small u: only when ``a > b``.

    With ``a <= b`` the force ``X^b (X^(a-b) + u X')`` keeps its sign up to
    ``X = 0`` while ``u |X'|`` stays below ``X^(a-b)`` (Hunt-Crossley: while
    ``u eps < 1``), so both criteria end the collision at the same moment.

    Examples
    --------
    >>> from derivation.model import MODELS
    >>> departs(MODELS["tsuji"]), departs(MODELS["hunt-crossley"])
    (True, False)
    """
    return model.a > model.b


def force_powers(model=VISCOELASTIC):
    """``(r, kappa, N)``: ``q = w^r``, ``theta* = w^kappa phi(q)`` and the powers of ``eps_force`` and of the
    duration, multiples of ``1/N`` (``r = (a+1)/(a-b)``, ``kappa = 1/(a-b)``).

    Examples
    --------
    >>> from derivation.model import MODELS
    >>> force_powers()
    (Fraction(5, 2), Fraction(1, 1), 2)
    >>> force_powers(MODELS["tsuji"])
    (Fraction(2, 1), Fraction(4, 5), 5)
    """
    if not departs(model):
        return None, None, 1
    kappa = 1 / (model.a - model.b)
    r = (model.a + 1) * kappa
    return r, kappa, lcm(r.denominator, kappa.denominator)


def departure_series(q_terms, model=VISCOELASTIC):
    """Exact ``phi(q)`` and ``F(q)`` to ``q**q_terms`` (constant terms 1).

    ``theta* = w^kappa phi(q)`` is where the force vanishes on the inverse
    collision with damping ``-w`` and ``F(q) = y'(theta*)`` the speed there
    (``q = w^r``, :func:`force_powers`; for the paper's law ``kappa = 1``,
    ``r = 5/2``).  For any model ``phi`` is the solution of
    ``phi = (1 + (theta eta)')^(1/(a-b)) / (1 + eta)`` at ``theta = w^kappa phi``.

    Parameters
    ----------
    q_terms : int
        Highest power of q.
    model : derivation.model.Model
        A model with ``a > b`` (default: viscoelastic).

    Returns
    -------
    (list of Fraction, list of Fraction)

    Examples
    --------
    >>> phi, F = departure_series(1)
    >>> phi, F
    ([Fraction(1, 1), Fraction(4, 35)], [Fraction(1, 1), Fraction(4, 15)])
    >>> from derivation.model import MODELS
    >>> departure_series(1, MODELS["linear"])[1]      # the linear spring: F = 1 + q/2 + ...
    [Fraction(1, 1), Fraction(1, 2)]
    """
    if isinstance(q_terms, bool) or not isinstance(q_terms, int) or q_terms < 0:
        raise InputError(f"q_terms must be a non-negative integer, got {q_terms!r}", name="q_terms")
    if not departs(model):
        raise InputError(f"model {model.name}: the force never vanishes before xi = 0 at small u (a <= b)", name="model")
    phi, F = _departure(q_terms, model)
    return list(phi), list(F)


def _spread(series_u, N, n):
    # a series in u as a series in s = u^(1/N), truncated after s**n
    out = [series_u[0] - series_u[0]] * (n + 1)
    for k, c in enumerate(series_u):
        if N * k <= n:
            out[N * k] = c
    return out


def force_series(eps, tau, terms, convert=None, model=VISCOELASTIC):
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
    model : derivation.model.Model
        Default: viscoelastic.  In general ``eps_force = eps F(q)`` and
        ``tau_force = tau - u^kappa eps^((1-a+b)/(a-b)) phi(q)``,
        ``q = (u eps^gamma)^r``; for ``a <= b`` the series of ``xi`` are returned.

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
    if not departs(model):
        keep_e = {Fraction(k): eps[k] for k in range(1, terms + 1) if not _is_zero(eps[k])}
        keep_t = {Fraction(k): tau[k] for k in range(1, terms + 1) if not _is_zero(tau[k])}
        return keep_e, keep_t
    r, kappa, N = force_powers(model)
    gamma = model.velocity_exponent
    n = N * terms
    q_terms = int(Fraction(terms) / r)
    phi, F = departure_series(q_terms, model)
    one = eps[0] / eps[0] if not isinstance(eps[0], int) else 1
    zero = one - one
    E = _spread(list(eps[: terms + 1]), N, n)
    Tau = _spread(list(tau[: terms + 1]), N, n)
    rN, kN = int(r * N), int(kappa * N)
    q = ([zero] * rN + ps.power(E, gamma * r, n))[: n + 1]  # s^(rN) eps^(gamma r)
    Fq = ps.compose([one * convert(f) for f in F], q, n)
    phiq = ps.mul(ps.compose([one * convert(f) for f in phi], q, n),
                  ps.power(E, (1 - model.a + model.b) * kappa, n), n)
    eps_f = ps.mul(E, Fq, n)
    tau_f = [x - y for x, y in zip(Tau, ([zero] * kN + phiq)[: n + 1], strict=True)]
    keep_e = {Fraction(i, N): eps_f[i] for i in range(1, n + 1) if not _is_zero(eps_f[i])}
    keep_t = {Fraction(i, N): tau_f[i] for i in range(1, n + 1) if not _is_zero(tau_f[i])}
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


#: The highest power of Theta of :func:`theta_series` (the general kernels), and with the fast square-root kernels
#: of the paper's law (:attr:`derivation.model.Model.fast_kernels`; Theta^150 in about a minute).
MAX_ORDER = Fraction(40)
MAX_ORDER_FAST = MAX_POWER


@dataclass(frozen=True)
class ThetaSeries:
    """The exact Theta-series of the scaled compression of a model and, for the criterion force, where the
    collision ends (:func:`theta_series`).

    Attributes
    ----------
    model : Model
    criterion : Criterion
    order : Fraction
        Every power of Theta up to it is present.
    eta, x : tuple of (Fraction, int, Fraction)
        ``(power of Theta, power of u, coefficient)`` of ``eta`` and of ``X = Theta (1 + eta)``, sorted, the zero
        coefficients left out.
    departure : dict or None
        The criterion force with ``a > b``: ``phi`` and ``F`` (tuples of Fractions, ``q^0`` first), the powers
        ``r`` (``q = (u eps^gamma)^r``), ``kappa`` (``theta* = (u eps^gamma)^kappa phi(q)``) and ``gamma``.
    """
    model: object
    criterion: str
    order: Fraction
    eta: tuple
    x: tuple
    departure: dict | None

    @property
    def same_as_xi(self):
        """The criterion force of a law with ``a <= b``: the force does not vanish before ``xi = 0``."""
        return self.criterion == "force" and self.departure is None


def theta_series(model, order, criterion="xi"):
    """The exact series of ``eta`` and ``X = Theta (1 + eta)`` to ``Theta^order``, and for the criterion force
    ``phi(q)`` and ``F(q)`` of where the collision ends (:func:`departure_series`, to ``q^(floor(order/(a+1)) + 1)``).

    Parameters
    ----------
    model : Model
    order : int, Fraction or str
        The highest power of Theta, positive, at most :data:`MAX_ORDER` (:data:`MAX_ORDER_FAST` for the law with the
        fast kernels, where it is a multiple of 1/2: the powers that occur).
    criterion : {"xi", "force"}

    Returns
    -------
    ThetaSeries

    Examples
    --------
    >>> s = theta_series(VISCOELASTIC, 3)
    >>> s.eta
    ((Fraction(3, 2), 1, Fraction(-4, 15)), (Fraction(5, 2), 0, Fraction(-4, 35)), (Fraction(3, 1), 2, Fraction(1, 15)))
    >>> theta_series(VISCOELASTIC, 2, "force").departure["phi"]
    (Fraction(1, 1), Fraction(4, 35))
    """
    if model.fast_kernels:  # the powers of Theta are multiples of 1/2 (parse_power's rule and limit)
        order = parse_power(order, "order")
    else:
        order = rational(order, "order")
        if not 0 < order <= MAX_ORDER:
            raise InputError(f"order must be in (0, {MAX_ORDER}] for the model {model.name}, got {order}", name="order")
    wb, wa = model.weights
    c = model_eta_coefficients(model, max_power=order)
    eta = tuple(sorted((j * wb + n * wa, j, v) for (j, n), v in c.items() if v != 0))
    x = ((Fraction(1), 0, Fraction(1)),) * (order >= 1) + tuple((p + 1, j, v) for p, j, v in eta if p + 1 <= order)
    departure = None
    if criterion == "force" and departs(model):
        r, kappa, _ = force_powers(model)
        phi, F = departure_series(int(order / (model.a + 1)) + 1, model)
        departure = {"phi": tuple(phi), "F": tuple(F), "r": r, "kappa": kappa, "gamma": model.velocity_exponent}
    return ThetaSeries(model, criterion, order, eta, x, departure)
