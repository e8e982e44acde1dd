r"""The constants of strong damping that need integration: the critical damping of the trapping laws.

For a law with ``a > 1 + 2b`` (:func:`derivation.stages.strong_damping.regime`) a path that has left the maximum
returns to ``X = 0`` for sure once ``(1 + b) X' + u X^(1+b) < 0``: with ``d tau = X^b d Theta`` and
``W = X^(1+b)``, ``d/d tau (W_tau + u W) = -(1 + b) X^(a-b) < 0`` while X > 0, so ``W_tau + u W`` stays negative
and W falls at least linearly in tau (and tau is finite where Theta is).  Paths that never meet that line are
caught on the force-free line ``X' = -X^(a-b)/u`` and reach ``X = 0`` only as Theta -> infinity.  The critical
damping u_c is where the path from the start just stops meeting it: :func:`critical_damping` bisects on that.
A path counts as caught once X is 150 decades below its maximum: for the trapping laws u_c does not depend on
that threshold (1e-60 to 1e-200 give the same 13 digits), since eps falls to 0 as a power of ``u_c - u``; for the
scale-free laws, whose eps ``exp(-pi v / sqrt(4 - v^2))`` vanishes faster than any power, bisection in double
precision gets only within 3e-3 of u_c (from below), and the exact ``2 sqrt(1 + b)`` is used.

Examples
--------
>>> round(critical_damping("hertz-dashpot"), 10)
1.1279881355
>>> critical_damping("viscoelastic") is None, round(critical_damping("linear"), 12)
(True, 2.0)
"""

from __future__ import annotations

import functools
from fractions import Fraction

import mpmath

from ..checks import InputError
from ..model import criterion_from, model_from
from ..stages.strong_damping import critical_damping_exact, regime

__all__ = ["critical_damping", "critical_damping_digits", "critical_damping_mp", "critical_damping_parts",
           "fast_manifold", "returns"]


def returns(model, u, horizon=1e4):
    """Whether the scaled path of ``model`` at damping ``u`` is certain to return to X = 0 (criterion xi): it
    meets ``(1 + b) X' + u X^(1+b) < 0`` after the maximum within ``horizon`` scaled times."""
    from scipy.integrate import solve_ivp  # heavy

    model = model_from(model)
    a, b = float(model.a), float(model.b)

    def rhs(t, y):
        x = max(y[0], 0.0)
        return [y[1], -(x**a) - u * x**b * y[1]]

    def certain(t, y):
        return (1 + b) * y[1] + u * max(y[0], 0.0) ** (1 + b) if y[1] < 0 else 1.0

    def back(t, y):
        return y[0]

    def caught(t, y):  # on the force-free line, 150 decades below the maximum: it never returns
        return y[0] - 1e-150 if y[1] < 0 else 1.0

    certain.terminal = back.terminal = caught.terminal = True
    certain.direction = back.direction = caught.direction = -1
    sol = solve_ivp(rhs, (0.0, horizon), [1e-300, 1.0], method="DOP853", rtol=1e-12, atol=1e-300,
                    events=[certain, back, caught], first_step=1e-6)
    return bool(len(sol.t_events[0]) or len(sol.t_events[1]))


#: u_c of the named trapping laws to 30 digits, from :func:`critical_damping_mp` (432 s here; its 13-digit
#: double-precision bisection :func:`_critical` agrees; the test suite shoots again at 16 digits)
KNOWN_DIGITS = {("3/2", "0"): "1.12798813552016921621316658002"}
KNOWN = {key: float(value) for key, value in KNOWN_DIGITS.items()}


@functools.cache
def _critical(a, b, known=True):
    if known and (a, b) in KNOWN:
        return KNOWN[a, b]
    model = model_from(f"a={a},b={b}")
    lo, hi = 0.0, 1.0
    while returns(model, hi):
        lo, hi = hi, 2 * hi
        if hi > 1e6:  # pragma: no cover - every trapping law tried traps well before
            raise ArithmeticError(f"no critical damping found below 1e6 for a = {a}, b = {b}")
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if returns(model, mid):
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-13 * hi:
            break
    return 0.5 * (lo + hi)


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
    >>> print(mpmath.nstr(fast_manifold("hertz-dashpot", 1.12798813552, "0.001"), 12))
    -0.00110906055635
    """
    model = model_from(model)
    if regime(model) != "trapping":
        raise InputError(f"model must be a trapping law (a > 1 + 2b), got a = {model.a}, b = {model.b}")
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


def critical_damping_mp(model, dps=30):
    r"""u_c of a trapping law to ``dps`` digits: the damping whose path enters ``X = 0`` along the fast direction.

    The shot: integrate the path at u (mpmath's Taylor integrator, :func:`derivation.arbiter.integration.outward_state_mp`)
    down to ``X*`` after its maximum and compare its speed with :func:`fast_manifold` there; the difference
    vanishes at u_c, with a sign change (below u_c the path is faster and crosses ``X = 0``, above it is slower and
    is caught on the force-free line).  Secant iterations from the double-precision bisection
    (:func:`critical_damping`).  ``X*`` is 1e-3 of the undamped maximum, or smaller where the series in
    ``y = W^(p-1)`` converges slowly; two ``X*`` (a factor 10 apart) must give the same root to ``dps - 3`` digits.

    Examples
    --------
    >>> print(mpmath.nstr(critical_damping_mp("hertz-dashpot", 20), 18))   # doctest: +SKIP
    1.12798813552...
    """
    from .integration import outward_state_mp  # the integration imports this module's critical_damping

    model = model_from(model)
    if regime(model) != "trapping":
        raise InputError(f"model must be a trapping law (a > 1 + 2b), got a = {model.a}, b = {model.b}")
    u0 = critical_damping(model)
    a, b = float(model.a), float(model.b)
    p = (a - b) / (1 + b)
    x_m0 = ((a + 1) / 2) ** (1 / (a + 1))
    # y* = W*^(p-1) about 0.03 u^2: the series gains more than a digit a term
    x_star = min(1e-3 * x_m0, (0.03 * u0 * u0) ** (1 / ((p - 1) * (1 + b))))
    roots = []
    def shot_at(xs):  # one argument only: findroot takes a function of several as a system
        return lambda u: outward_state_mp(u, xs, dps + 10, model) - fast_manifold(model, u, xs, dps + 10)

    for xs in (x_star, x_star / 10):
        shot = shot_at(xs)
        with mpmath.workdps(dps + 10):
            root = mpmath.findroot(shot, (mpmath.mpf(u0) * (1 - 1e-10), mpmath.mpf(u0) * (1 + 1e-10)),
                                   solver="secant", tol=mpmath.mpf(10) ** (-2 * dps - 4), maxsteps=30)
        roots.append(root)
    with mpmath.workdps(dps):
        if abs(roots[0] - roots[1]) > abs(roots[1]) * mpmath.mpf(10) ** (3 - dps):
            raise ArithmeticError(f"u_c of {model.name}: the shots at two X* disagree ({roots[0]}, {roots[1]})")
        return +roots[1]


def critical_damping_digits(model, digits=15):
    """u_c to ``digits`` digits as an mpf (None where there is none): exact for the scale-free laws, the
    30-digit :data:`KNOWN_DIGITS` of the named trapping laws, else :func:`critical_damping_mp` (minutes).

    Examples
    --------
    >>> print(mpmath.nstr(critical_damping_digits("hertz-dashpot", 20), 20))
    1.1279881355201692162
    >>> print(mpmath.nstr(critical_damping_digits("tsuji", 20), 20))
    2.2360679774997896964
    """
    model = model_from(model)
    kind = regime(model)
    if kind == "escaping":
        return None
    with mpmath.workdps(digits):
        if kind == "scale-free":
            b = Fraction(model.b)
            return 2 * mpmath.sqrt(1 + mpmath.mpf(b.numerator) / b.denominator)
        key = (str(Fraction(model.a)), str(Fraction(model.b)))
        if key in KNOWN_DIGITS and digits <= 30:
            return +mpmath.mpf(KNOWN_DIGITS[key])
    return critical_damping_mp(model, digits)


def critical_damping_parts(model):
    """u_c as a pair of floats ``(hi, lo)``, ``hi + lo`` good to 30 digits where known (the generated modules
    compute ``u_c - u`` as ``(hi - u) + lo``); None where there is none or it is known to 13 digits only."""
    model = model_from(model)
    kind = regime(model)
    key = (str(Fraction(model.a)), str(Fraction(model.b)))
    if kind == "escaping" or (kind == "trapping" and key not in KNOWN_DIGITS):
        return None
    with mpmath.workdps(40):
        exact = critical_damping_digits(model, 35)
        hi = float(exact)
        return hi, float(exact - hi)


def critical_damping(model, criterion="xi"):
    """u_c beyond which the spheres never return to X = 0 (criterion xi), as a float; None where there is none.

    Scale-free laws: ``2 sqrt(1 + b)`` exactly; trapping laws: by bisection on :func:`returns` (about 12 digits);
    escaping laws and the criterion force: None (eps > 0 for every u).
    """
    model, criterion = model_from(model), criterion_from(criterion)
    if criterion == "force":
        return None
    kind = regime(model)
    if kind == "scale-free":
        return float(critical_damping_exact(model))
    if kind == "escaping":
        return None
    return _critical(str(Fraction(model.a)), str(Fraction(model.b)))
