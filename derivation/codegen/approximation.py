r"""The numeric approximants behind the generated modules, and their certificate.

``eps(u)`` and the duration factor ``f(u) = 1 + sum T_k u^k`` are represented on
``0 <= u <= u_max`` by two pieces:

* ``[0, u_low]`` (``u_low = min(u_max, 0.25)``): the Taylor series with
  ``terms``, *economized*: interpolated at Chebyshev points of the interval and
  rewritten as a polynomial in ``u`` of the lowest degree whose error against
  the full series is below ``tol`` (degree 9 instead of about 20 terms at
  ``u_low = 0.25``), which is what makes the generated code fast;
* ``(u_low, u_max]``, where the truncated series converges too slowly (its
  radius is about 1.39): the diagonal Padé approximant ``[m/m]`` of the series,
  with the smallest ``m`` for which ``[m/m]`` and ``[m+2/m+2]`` agree to
  ``tol`` on the piece.

:func:`certify` then compares the approximants with direct numerical
integration in physical units (:func:`derivation.arbiter.integration.collide`) on a
grid over the whole range; the generators write its result into the module
header and refuse to write a module whose certified error exceeds the claim.
"""

from __future__ import annotations

import math
from math import lcm

import mpmath
import numpy as np

from ..arbiter.integration import collide
from ..arbiter.strong_damping import critical_damping
from ..arbiter.taylor import collide_taylor
from ..checks import InputError
from ..model import VISCOELASTIC, entry
from ..progress import bar
from ..stages.coefficients import expansion
from ..stages.strong_damping import collision_closed, has_closed_collision, regime
from .pieces import Approximant, Piece
from .tails import H_CRIT, U_FAR, tails

__all__ = ["Approximant", "build", "certify", "u_max_limit", "terms_for", "U_MAX_LIMIT",
           "MODEL_U_MAX_LIMIT", "Piece", "strong_grid"]

#: The paper's law's limits (its :attr:`derivation.model.Entry.schedule`), and those of the other models.
U_MAX_LIMIT = {c: entry(VISCOELASTIC).schedule[c][0] for c in ("xi", "force")}
MODEL_U_MAX_LIMIT = 1.5
_U_LOW = 0.25


def _schedule(model, criterion):
    return entry(model).schedule[criterion]


def u_max_limit(model, criterion):
    """The largest ``u_max`` a module of ``model`` is built for, per criterion.

    Examples
    --------
    >>> from derivation.model import MODELS
    >>> u_max_limit(VISCOELASTIC, "force"), u_max_limit(MODELS["tsuji"], "xi")
    (4.0, 1.5)
    """
    return _schedule(model, criterion)[0]


def terms_for(model, criterion, u_max=None):
    """``(u_max, terms)``: the default range (``u_max=None``) or the series terms a range needs.

    Examples
    --------
    >>> terms_for(VISCOELASTIC, "xi"), terms_for(VISCOELASTIC, "xi", 1.2)
    ((2.0, 50), (1.2, 40))
    """
    rule = _schedule(model, criterion)[1]
    if u_max is None:
        return rule[-1]
    return u_max, next((terms for top, terms in rule if u_max <= top), rule[-1][1])


def _series(coeffs, u):
    return mpmath.polyval(list(reversed(coeffs)), u)


def _economize(coeffs, hi, tol):
    # Chebyshev interpolation on [0, hi] of (series - 1) / u, the lowest adequate degree; the polynomial
    # 1 + u * q(u) is exactly 1 at u = 0
    check = [mpmath.mpf(hi) * i / 400 for i in range(1, 401)]
    exact = [_series(coeffs, u) for u in check]
    tail = coeffs[1:]
    for degree in range(2, len(coeffs)):
        n = degree  # q has degree - 1
        nodes = [mpmath.mpf(hi) / 2 * (1 - mpmath.cos(mpmath.pi * (2 * i + 1) / (2 * n))) for i in range(n)]
        values = [_series(tail, u) for u in nodes]
        V = mpmath.matrix([[u**k for k in range(n)] for u in nodes])
        mono = mpmath.lu_solve(V, mpmath.matrix(values))
        poly = [1.0] + [float(mono[k]) for k in range(n)]
        err = max(abs(np.polyval(poly[::-1], float(u)) - float(e)) / abs(float(e)) for u, e in zip(check, exact, strict=True))
        if err < tol:
            return Piece(0.0, float(hi), tuple(poly[::-1]), (1.0,), f"economized series, degree {degree}")
    raise ArithmeticError("series economization did not reach the tolerance")  # pragma: no cover


def _real_root_in(q, lo, hi):
    # a root of the denominator near the real segment [lo, hi] (a Froissart doublet slips between grid points)
    roots = np.roots([float(c) for c in q[::-1]])
    span = float(hi) - float(lo)
    return any(abs(r.imag) < 1e-6 * span and float(lo) - 1e-9 <= r.real <= float(hi) + 1e-9 for r in roots)


def _pade(coeffs, lo, hi, tol):
    grid = [mpmath.mpf(lo) + (mpmath.mpf(hi) - lo) * i / 200 for i in range(201)]

    def approximant(m):
        p, q = mpmath.pade(coeffs[: 2 * m + 1], m, m)
        return p, q, [mpmath.polyval(p[::-1], u) / mpmath.polyval(q[::-1], u) for u in grid]

    for m in range(4, (len(coeffs) - 1) // 2 - 1):
        try:
            p, q, a = approximant(m)
            _, _, b = approximant(m + 2)
        except ZeroDivisionError:  # a degenerate block of the Pade table (an even series, say): the next m
            continue
        q_on_grid = [mpmath.polyval(q[::-1], u) for u in grid]
        if min(q_on_grid) <= 0 or _real_root_in(q, lo, hi):
            continue  # a pole (or sign change of the denominator) on the piece, or between grid points
        err = max(abs(x - y) / abs(y) for x, y in zip(a, b, strict=True))
        if err < tol:
            return Piece(float(lo), float(hi), tuple(float(c) for c in p[::-1]), tuple(float(c) for c in q[::-1]), f"pade [{m}/{m}]")
    raise ArithmeticError(f"no Pade approximant reaches {tol:g} on [{lo}, {hi}]")


def _in_variable(terms_dict, top):
    # {p: value} with rational p as a coefficient list in x = u^(1/N), N the common denominator
    N = 1
    for p in terms_dict:
        N = lcm(N, p.denominator)
    out = [mpmath.mpf(0)] * (N * top + 1)
    out[0] = mpmath.mpf(1)
    for p, v in terms_dict.items():
        out[int(p * N)] = v
    return out, 1.0 / N


def build(u_max=1.0, terms=50, tol=1e-13, criterion="xi", model=VISCOELASTIC, strong=True):
    """Build the approximants of ``eps`` and of the duration factor on ``[0, u_max]``.

    Parameters
    ----------
    u_max : float
        Upper end of the range of u, at most :func:`u_max_limit`.
    terms : int
        Number of series coefficients used.
    tol : float
        Design tolerance (relative) against the full series / higher Padé.
    criterion : {"xi", "force"}
        Separation criterion.
    model : derivation.model.Model
        The contact model (default the paper's law).  Each quantity is approximated in ``u^(1/N)``, ``N``
        the common denominator of the powers of its series (the paper's law: ``u`` for ``xi``,
        ``s = u^(1/2)`` for ``force``).
    strong : bool
        Also build the strong-damping pieces for every ``u > u_max`` (:func:`derivation.codegen.tails.tails`,
        from direct integration; a minute or so).

    Returns
    -------
    Approximant

    Examples
    --------
    >>> a = build(0.3, terms=20, strong=False)
    >>> a.eps[0].kind
    'economized series, degree 10'
    >>> abs(float(a.evaluate("eps", [0.1])[0]) - 0.8921475872902) < 1e-12
    True
    """
    u_max = float(u_max)
    limit = u_max_limit(model, criterion)
    if not (0 < u_max <= limit):
        raise InputError(f"u_max must be in (0, {limit}] for the model {model.name} and the criterion "
                         f"{criterion!r}, got {u_max}", name="u_max")
    digits = 30
    with mpmath.workdps(digits):
        x = expansion(terms, digits, criterion, model)
        # the coefficients at the working precision (the confirmed ones carry guard digits beyond it)
        e, pe = _in_variable(x.eps_terms, terms)
        f, pf = _in_variable(x.duration_terms, terms)
        e, f = [+c for c in e], [+c for c in f]
        xi = expansion(terms, digits, "xi", model)
        C = tuple(float(-v if p.numerator % 2 else v) for p, v in xi.eps_terms.items())
        T = tuple(float(v) for v in xi.duration_terms.values())
        eps, dur = _pieces(e, pe, u_max, tol), _pieces(f, pf, u_max, tol)
    e_tail, d_tail, tail_error = tails(model, criterion, u_max, float(x.T_0)) if strong else ((), (), float("nan"))
    return Approximant(u_max, terms, digits, tol, eps, dur, float(x.T_0), C, T, criterion, pe, model,
                       None if pf == pe else pf, e_tail, d_tail, tail_error)


def _pieces(coeffs, power, u_max, tol):
    # the economized series on [0, u_low] and, beyond, the Pade piece; built in x = u**power, bounds in u
    low = min(u_max, _U_LOW)
    x_low, x_max = mpmath.mpf(low) ** power, mpmath.mpf(u_max) ** power
    out = [_in_u(_economize(coeffs, x_low, tol), power, 0.0, low)]
    if u_max > low:
        out.append(_in_u(_pade(coeffs, x_low, x_max, tol), power, low, u_max))
    return tuple(out)


def _in_u(piece, power, lo, hi):
    # a piece built in x = u**power, with its interval [lo, hi] given back in u
    if power == 1.0:
        return piece
    return Piece(float(lo), float(hi), piece.num, piece.den, piece.kind + f" in s = u^(1/{round(1 / power)})")


def certify(approximant, points=24, at=None):
    """Maximum relative errors of ``eps`` and ``t_c`` against direct integration.

    The grid is uniform in u over ``(0, u_max]``; the integration is in physical units: for the paper's
    law ``rho = 1``, ``g = 1`` and ``A = u / (3/2)``, for the other models ``k = 2``, ``g = 1.3`` and the ``c``
    that gives u.

    Returns
    -------
    dict
        ``{"eps": float, "collision_time": float, "points": int, "u": [...]}``.
    """
    m, criterion = approximant.model, approximant.criterion
    # physical units, not the scaled ones
    g, stiffness = at or entry(m).certify_at
    unit = m.time_unit(g, stiffness)

    def reference(u):
        return collide(g, m.damping_for(u, g, stiffness), stiffness, criterion=criterion, model=m)[:2]

    us = np.linspace(approximant.u_max / points, approximant.u_max, points)
    e_err, t_err = 0.0, 0.0
    for u in bar(us, desc=f"certifying {m.name} ({criterion}) against direct integration"):
        eps_d, tc_d = reference(u)
        eps_a = float(approximant.evaluate("eps", [u])[0])
        tc_a = approximant.theta_c0 * unit * float(approximant.evaluate("duration", [u])[0])
        e_err = max(e_err, float(abs(eps_a / eps_d - 1)))
        t_err = max(t_err, float(abs(tc_a / tc_d - 1)))
    out = {"eps": e_err, "collision_time": t_err, "points": points}
    if approximant.eps_tail:
        out.update(_certify_strong(approximant, reference, unit))
    return out


def strong_grid(approximant):
    """The certification grid beyond ``u_max``: five points per doubling of u (between the fit nodes) up to
    :data:`derivation.codegen.tails.U_FAR`, or up to the critical damping and into it, then past it."""
    u_c = critical_damping(approximant.model, approximant.criterion)
    top = U_FAR if u_c is None else u_c
    us, u = [], approximant.u_max
    while u < top:
        us += [u * 2 ** (f / 5) for f in (0.37, 1.41, 2.29, 3.53, 4.61) if u * 2 ** (f / 5) < top]
        u *= 2
    if u_c is not None:
        # into the near-critical pieces, down to where they stop (u_c - u = H_MIN u_c, or
        # H_MIN_TRAPPING u_c), then past
        stop = next((p[0] for p in approximant.duration_tail + approximant.eps_tail
                     if p[2] in ("crit-power", "crit-log")), u_c)  # the linear law's exact pieces: no stop
        closer = (1e-7, 3e-8, 1e-8, 3e-9, 1e-9) if regime(approximant.model) == "trapping" else ()
        hs = [h for h in (0.03, 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7) + closer if u_c * (1 - h) < stop]
        hs += [0.5 * (a + b) for a, b in zip(hs, hs[1:], strict=False)]  # and between them
        # past it: not u_c itself, a double within an ulp of the true value (a u within 1e-12 of it still returns,
        # with eps of 1e-14)
        us = [x for x in us if x < u_c * 0.95] + [u_c * (1 - h) for h in hs] + [1.001 * u_c, 1.01 * u_c, 10 * u_c]
    return us + [2 * U_FAR, 1e6] if u_c is None else us


def _certify_strong(approximant, reference, unit):
    # eps: relative error, or absolute 1e-15 where eps < 1e-3 (CONVENTIONS.md); durations: relative; past u_c
    # eps must be exactly 0 and the duration infinite; beyond U_FAR (not integrated) only the finite check.
    # The laws with closed forms (scale-free, a = b) against those, exact where the integration near a critical
    # damping is not (tests/stages/test_strong_damping.py checks them against the integration where it is)
    m, criterion = approximant.model, approximant.criterion
    if has_closed_collision(m):
        def reference(u):
            eps, theta = collision_closed(m, u, criterion)
            return float(eps), float(theta) * unit
    u_c = critical_damping(m, criterion)
    if u_c is not None and regime(m) == "trapping":
        # next to a trapping law's u_c the double-precision integration is good to rtol / h only (2e-4 of eps at
        # h = 1e-7): there the reference is the high-precision one at the exact double u
        in_double = reference

        def reference(u):
            if u >= u_c or u < u_c * (1 - H_CRIT):
                return in_double(u)
            eps, tau = collide_taylor(m, mpmath.mpf(u), 30)
            return float(eps), float(tau) * unit
    e_err = t_err = 0.0
    us = strong_grid(approximant)
    checked = 0
    for u in bar(us, desc=f"certifying the strong damping of {approximant.model.name} ({approximant.criterion})"):
        eps_a = float(approximant.evaluate("eps", [u])[0])
        f_a = float(approximant.evaluate("duration", [u])[0])
        if u > U_FAR:
            if not (0 < eps_a < 1 and math.isfinite(f_a) and f_a > 0):
                raise ArithmeticError(f"the asymptotic piece gives eps = {eps_a}, f = {f_a} at u = {u}")
            continue
        eps_d, tc_d = reference(u)
        checked += 1
        tc_a = approximant.theta_c0 * unit * f_a
        if eps_d == 0 and math.isinf(tc_d):  # past u_c (an eps below 1e-308 next to it has a finite duration)
            if eps_a != 0 or not math.isinf(tc_a):
                e_err = math.inf
            continue
        e_err = max(e_err, abs(eps_a - eps_d) / max(eps_d, 1e-3))
        if math.isinf(tc_d) or math.isinf(tc_a):  # beyond 1e308 (Tsuji next to u_c): both must have overflowed
            if not (min(tc_a, tc_d) > 1e307):
                t_err = math.inf
            continue
        t_err = max(t_err, abs(tc_a / tc_d - 1))
    return {"strong_eps": float(e_err), "strong_collision_time": float(t_err), "strong_points": checked,
            "strong_u": [min(us), U_FAR]}
