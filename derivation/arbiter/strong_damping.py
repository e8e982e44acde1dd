r"""The constants of strong damping that need integration: the critical damping of the trapping laws.

For a law with ``a > 1 + 2b`` (:func:`derivation.stages.strong_damping.regime`) a path that has left the maximum
returns to ``X = 0`` for sure once ``(1 + b) X' + u X^(1+b) < 0``: with ``d tau = X^b d Theta`` and
``W = X^(1+b)``, ``d/d tau (W_tau + u W) = -(1 + b) X^(a-b) < 0`` while X > 0, so ``W_tau + u W`` stays negative
and W falls at least linearly in tau (and tau is finite where Theta is).  Paths that never meet that line are
caught on the force-free line ``X' = -X^(a-b)/u`` and reach ``X = 0`` only as Theta -> infinity.  The critical
damping u_c is where the path from the start just stops meeting it.  :func:`returns` decides that by
integration; :func:`critical_damping` bisects on it coarsely (to 1 %) and then shoots (:func:`shoot`): the
critical path is the one that enters ``X = 0`` along the origin's fast direction (:func:`fast_manifold`), so u_c
is the root of the path's speed minus the manifold's at a small ``X*``, by secant iterations with the Taylor
integrator of :mod:`derivation.arbiter.taylor` (about a second in all).
A path counts as caught once X is 150 decades below its maximum: for the trapping laws u_c does not depend on
that threshold (1e-60 to 1e-200 give the same 13 digits), since eps falls to 0 as a power of ``u_c - u``; for the
scale-free laws, whose eps ``exp(-pi v / sqrt(4 - v^2))`` vanishes faster than any power, bisection in double
precision gets only within 3e-3 of u_c (from below), and the exact ``2 sqrt(1 + b)`` is used.

Examples
--------
>>> from derivation.model import model_from
>>> round(critical_damping(model_from("hertz-dashpot")), 10)
1.1279881355
>>> critical_damping(model_from("viscoelastic")) is None, round(critical_damping(model_from("linear")), 12)
(True, 2.0)
"""

from __future__ import annotations

import functools
from fractions import Fraction

import mpmath

from ..checks import InputError
from ..model import entry, member
from ..stages.strong_damping import critical_damping_exact, regime
from .taylor import speeds_on_the_way_out

__all__ = ["critical_damping", "returns", "known_digits", "fast_manifold", "shoot"]


def returns(model, u, horizon=1e4, floor=1e-150, rtol=1e-12):
    """Whether the scaled path of ``model`` at damping ``u`` is certain to return to X = 0 (criterion xi): it
    meets ``(1 + b) X' + u X^(1+b) < 0`` after the maximum within ``horizon`` scaled times, before X falls
    below ``floor`` on the way out (then it counts as caught on the force-free line).  A coarse ``horizon``,
    ``floor`` and ``rtol`` (100, 1e-12, 1e-9) answer in about 0.02 s where the default takes up to seconds, and
    decide the same 1 % on either side of u_c for the trapping laws tried (``codegen`` checks its range so
    before the work; ``tests/interfaces/test_cli_errors.py``)."""
    from scipy.integrate import solve_ivp  # heavy

    a, b = float(model.a), float(model.b)

    def rhs(t, y):
        x = max(y[0], 0.0)
        return [y[1], -(x**a) - u * x**b * y[1]]

    def certain(t, y):
        return (1 + b) * y[1] + u * max(y[0], 0.0) ** (1 + b) if y[1] < 0 else 1.0

    def back(t, y):
        return y[0]

    def caught(t, y):  # on the force-free line, 150 decades below the maximum: it never returns
        return y[0] - floor if y[1] < 0 else 1.0

    certain.terminal = back.terminal = caught.terminal = True
    certain.direction = back.direction = caught.direction = -1
    sol = solve_ivp(rhs, (0.0, horizon), [1e-300, 1.0], method="DOP853", rtol=rtol, atol=1e-300,
                    events=[certain, back, caught], first_step=1e-6)
    return bool(len(sol.t_events[0]) or len(sol.t_events[1]))


def fast_manifold(model, u, x, dps=30, terms=None):
    r"""``X'`` on the path that enters ``X = 0`` along the fast direction, at ``X = x`` (a trapping law, damping u).

    In ``W = X^(1+b)`` and ``d tau = X^b d Theta`` the law is ``W'' + u W' + (1+b) W^p = 0``, ``p = (a-b)/(1+b)``
    (> 1 for a trapping law).  Its origin has a fast direction ``W' = -u W`` and a slow one, the force-free line;
    the critical path (u = u_c) is the one that enters along the fast one.  That invariant curve is
    ``W' = W psi(y)``, ``y = W^(p-1)``, with ``psi(psi + (p-1) y psi') + u psi + (1+b) y = 0``: ``psi = -u + sum c_n y^n``,

        c_n = ([chi^2]_n + (p-1) [y chi chi']_n + (1+b) [n = 1]) / (u (1 + (p-1) n)),   chi = psi + u,

    (so ``c_1 = (1+b)/(u p)``).  ``X' = W'/(1+b)``.  The sum runs until its terms fall below ``10^(-dps)``.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> print(mpmath.nstr(fast_manifold(model_from("hertz-dashpot"), 1.12798813552, "0.001"), 12))
    -0.00110906055635
    """
    if regime(model) != "trapping":
        raise InputError(f"model must be a trapping law (a > 1 + 2b), got a = {model.a}, b = {model.b}", name="model")
    a, b = Fraction(model.a), Fraction(model.b)
    with mpmath.workdps(dps + 10):
        u, x = mpmath.mpf(u), mpmath.mpf(x)
        bb = mpmath.mpf(b.numerator) / b.denominator
        q = (a - b) / (1 + b)
        p = mpmath.mpf(q.numerator) / q.denominator
        W = x ** (1 + bb)
        y = W ** (p - 1)
        c = [mpmath.mpf(0)]
        total, n = -u, 0
        tiny = mpmath.mpf(10) ** (-dps - 5)
        while True:
            n += 1
            sq = sum(c[i] * c[n - i] for i in range(1, n))
            cross = sum(c[i] * (n - i) * c[n - i] for i in range(1, n))
            c.append((sq + (p - 1) * cross + ((1 + bb) if n == 1 else 0)) / (u * (1 + (p - 1) * n)))
            term = c[n] * y**n
            total += term
            if abs(term) < tiny * abs(total) and n > 2:
                break
            if terms is not None and n >= terms or n > 4000:
                break
        out = W * total / (1 + bb)
    return +out


def _star(model, u0, which):
    # X* = 1e-3 of the undamped maximum, or smaller where the series of the fast manifold in y = W^(p-1)
    # converges slowly (y* = W*^(p-1) about 0.03 u^2: it gains more than a digit a term); which = 1: X*/10
    a, b = float(model.a), float(model.b)
    p = (a - b) / (1 + b)
    x_m0 = ((a + 1) / 2) ** (1 / (a + 1))
    return mpmath.mpf(min(1e-3 * x_m0, (0.03 * u0 * u0) ** (1 / ((p - 1) * (1 + b))))) / 10**which


def shoot(model, u_1, u_2, dps, which=0, u0=None):
    """u_c of a trapping law by secant iterations, from ``u_1`` and ``u_2``, on the shot: the speed of the path at
    ``X*`` after its maximum (:func:`derivation.arbiter.taylor.speeds_on_the_way_out`, ``dps + 10`` digits) minus
    :func:`fast_manifold`'s there, which vanishes at u_c with a sign change; to ``dps + 5`` digits, as an mpf at
    the caller's precision.  ``X*`` is chosen at ``u0`` (default ``u_1``); ``which = 1`` takes a tenth of it.
    Start below u_c, or at most about 1e-4 above it (measured for a=3,b=0 and a=5,b=0): from about 0.5 % above,
    the path creeps down the force-free line to ``X*`` (seconds a shot, or never).

    Examples
    --------
    >>> from derivation.model import model_from
    >>> print(mpmath.nstr(shoot(model_from("hertz-dashpot"), 1.1, 1.11, 15), 15))
    1.12798813552017
    """
    work = dps + 10
    with mpmath.workdps(work):
        x = _star(model, float(u_1 if u0 is None else u0), which)

        def shot(u):
            return speeds_on_the_way_out(model, u, [x], work)[0] - fast_manifold(model, u, x, work)

        u_1, u_2 = mpmath.mpf(u_1), mpmath.mpf(u_2)
        f_1, f_2 = shot(u_1), shot(u_2)
        for _ in range(60):
            if f_2 == f_1:
                break
            u_1, u_2 = u_2, u_2 - f_2 * (u_2 - u_1) / (f_2 - f_1)
            if abs(u_2 - u_1) <= abs(u_2) * mpmath.mpf(10) ** (-dps - 5):
                break
            f_1, f_2 = f_2, shot(u_2)
        else:  # pragma: no cover - the secant converges in about six steps from 13 digits, ten from 1 %
            raise ArithmeticError(f"u_c of {model.name}: the secant did not converge")
    return +u_2


def known_digits(model):
    """u_c of a named trapping law to 30 digits as its registry entry stores it
    (:attr:`derivation.model.Entry.critical_digits`; the double-precision route of :func:`critical_damping`
    agrees to the last bit, and the test suite shoots again with :func:`derivation.arbiter.critical.critical_damping_mp`
    to 28), else None.

    Examples
    --------
    >>> from derivation.model import MODELS
    >>> known_digits(MODELS["hertz-dashpot"]), known_digits(MODELS["tsuji"])
    ('1.12798813552016921621316658002', None)
    """
    return entry(member(model.a, model.b)).critical_digits


@functools.cache
def _critical(a, b, known=True):
    model = member(Fraction(a), Fraction(b))
    if known and known_digits(model) is not None:
        return float(known_digits(model))
    if regime(model) != "trapping":  # the scale-free laws (tests only: theirs is exact): the fine certificate
        return sum(_bracket(model, 1e-13)) / 2
    # the coarse certificate (a hundredth of a second a call) to 1 %, where it still decides as the fine one
    # does; the secant from two shots below it, where the path comes down fast (above u_c it creeps down the
    # force-free line: seconds a shot, or never, from 1 % over); the shot is nearly linear in u there
    lo = _bracket(model, 1e-2, horizon=100, floor=1e-12, rtol=1e-9)[0]
    try:
        return float(shoot(model, 0.98 * lo, 0.99 * lo, 17))
    except ArithmeticError:  # pragma: no cover - a secant step far above u_c (none seen): the fine bisection
        return sum(_bracket(model, 1e-13)) / 2


def _bracket(model, tol, lo=0.0, hi=1.0, **coarse):
    while returns(model, hi, **coarse):
        lo, hi = hi, 2 * hi
        if hi > 1e6:  # pragma: no cover - every trapping law tried traps well before
            raise ArithmeticError(f"no critical damping found below 1e6 for {model.name}")
    while hi - lo > tol * hi:
        mid = 0.5 * (lo + hi)
        if returns(model, mid, **coarse):
            lo = mid
        else:
            hi = mid
    return lo, hi


def critical_damping(model, criterion="xi"):
    """u_c beyond which the spheres never return to X = 0 (criterion xi), as a float; None where there is none.

    Scale-free laws: ``2 sqrt(1 + b)`` exactly; trapping laws: the stored digits of the named ones, else a coarse
    bisection on :func:`returns` to 1 %, then :func:`shoot` (about a second); escaping laws and the criterion
    force: None (eps > 0 for every u).
    """
    if criterion == "force":
        return None
    kind = regime(model)
    if kind == "scale-free":
        return float(critical_damping_exact(model))
    if kind == "escaping":
        return None
    return _critical(str(Fraction(model.a)), str(Fraction(model.b)))
