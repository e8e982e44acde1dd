r"""The critical damping of a trapping law to any digits: the shot onto the fast manifold of the origin.

:mod:`derivation.arbiter.strong_damping` finds u_c in double precision (bisection on a return certificate, 13
digits); here the critical path is characterised exactly, as the one that enters ``X = 0`` along the origin's fast
direction, and u_c is found to any digits by shooting the path, integrated by the fixed-point Taylor integrator
of :mod:`derivation.arbiter.taylor`, onto the series of that curve (:func:`critical_damping_mp`).  :func:`critical_damping_digits` and :func:`critical_damping_parts` give u_c at
the digits a caller needs, from the stored 30 digits of the named laws where they suffice.
"""

from __future__ import annotations

import math
from fractions import Fraction

import mpmath

from ..checks import InputError
from ..stages.strong_damping import critical_damping_exact, regime
from .strong_damping import critical_damping, known_digits
from .taylor import speeds_on_the_way_out

__all__ = ["critical_damping_digits", "critical_damping_minutes", "critical_damping_mp", "critical_damping_parts", "fast_manifold", "u_critical"]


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


def critical_damping_mp(model, dps=30):
    r"""u_c of a trapping law to ``dps`` digits: the damping whose path enters ``X = 0`` along the fast direction.

    The shot: integrate the path at u (the Taylor integrator of :mod:`derivation.arbiter.taylor`, at ``dps + 10``
    digits) down to ``X*`` after its maximum and compare its speed with :func:`fast_manifold` there; the
    difference vanishes at u_c, with a sign change (below u_c the path is faster and crosses ``X = 0``, above it is
    slower and is caught on the force-free line).  Secant iterations from the double-precision bisection
    (:func:`critical_damping`), to ``dps + 5`` digits.  ``X*`` is 1e-3 of the undamped maximum, or smaller where
    the series in ``y = W^(p-1)`` converges slowly; the shots at two ``X*`` (a factor 10 apart), two different
    matches of path and manifold, must give the same root to ``dps + 3`` digits.  About a second at 30 digits,
    twenty at 100 (after the bisection's ten or twenty, once per law and process).

    Examples
    --------
    >>> from derivation.model import model_from
    >>> print(mpmath.nstr(critical_damping_mp(model_from("hertz-dashpot"), 25), 25))
    1.127988135520169216213167
    """
    if regime(model) != "trapping":
        raise InputError(f"model must be a trapping law (a > 1 + 2b), got a = {model.a}, b = {model.b}", name="model")
    u0 = critical_damping(model)
    a, b = float(model.a), float(model.b)
    p = (a - b) / (1 + b)
    x_m0 = ((a + 1) / 2) ** (1 / (a + 1))
    # y* = W*^(p-1) about 0.03 u^2: the series gains more than a digit a term
    x_star = min(1e-3 * x_m0, (0.03 * u0 * u0) ** (1 / ((p - 1) * (1 + b))))
    work = dps + 10
    with mpmath.workdps(work):
        stars = [mpmath.mpf(x_star), mpmath.mpf(x_star) / 10]

        def shots(u):  # path minus manifold at both X*, from one integration
            speeds = speeds_on_the_way_out(model, u, stars, work)
            return [v - fast_manifold(model, u, xs, work) for v, xs in zip(speeds, stars, strict=True)]

        roots = []
        for i in range(2):
            u_1, u_2 = mpmath.mpf(u0) * (1 - 1e-10), mpmath.mpf(u0) * (1 + 1e-10)
            f_1, f_2 = shots(u_1)[i], shots(u_2)[i]
            for _ in range(40):
                if f_2 == f_1:
                    break
                u_1, u_2 = u_2, u_2 - f_2 * (u_2 - u_1) / (f_2 - f_1)
                if abs(u_2 - u_1) <= abs(u_2) * mpmath.mpf(10) ** (-dps - 5):
                    break
                f_1, f_2 = f_2, shots(u_2)[i]
            else:  # pragma: no cover - the secant converges in about six steps from 13 digits
                raise ArithmeticError(f"u_c of {model.name}: the secant did not converge")
            roots.append(u_2)
        if abs(roots[0] - roots[1]) > abs(roots[1]) * mpmath.mpf(10) ** (-dps - 3):
            raise ArithmeticError(f"u_c of {model.name}: the shots at two X* disagree ({roots[0]}, {roots[1]})")
    with mpmath.workdps(dps):
        return +roots[1]


def critical_damping_digits(model, digits=15):
    """u_c to ``digits`` digits as an mpf (None where there is none): exact for the scale-free laws, the
    30 digits stored for the named trapping laws up to 27 digits (:func:`derivation.arbiter.strong_damping.known_digits`),
    else :func:`critical_damping_mp` (a second at 30 digits, plus the double-precision bisection for its start).

    Examples
    --------
    >>> from derivation.model import model_from
    >>> print(mpmath.nstr(critical_damping_digits(model_from("hertz-dashpot"), 20), 20))
    1.1279881355201692162
    >>> print(mpmath.nstr(critical_damping_digits(model_from("tsuji"), 20), 20))
    2.2360679774997896964
    """
    kind = regime(model)
    if kind == "escaping":
        return None
    with mpmath.workdps(digits):
        if kind == "scale-free":
            b = Fraction(model.b)
            return 2 * mpmath.sqrt(1 + mpmath.mpf(b.numerator) / b.denominator)
        if known_digits(model) is not None and digits <= 27:
            return +mpmath.mpf(known_digits(model))
    return critical_damping_mp(model, digits + 3)


def critical_damping_parts(model):
    """u_c as a pair of floats ``(hi, lo)``, ``hi + lo`` good to 32 digits (the generated modules compute
    ``u_c - u`` as ``(hi - u) + lo``); None where there is none.  Exact for the scale-free laws, shot for the
    trapping laws (:func:`critical_damping_mp`, a few seconds).

    Examples
    --------
    >>> from derivation.model import model_from
    >>> critical_damping_parts(model_from("linear")), critical_damping_parts(model_from("viscoelastic"))
    ((2.0, 0.0), None)
    """
    if regime(model) == "escaping":
        return None
    with mpmath.workdps(40):
        exact = critical_damping_digits(model, 37)  # hi + lo is about 107 bits: 32 digits, and rounded from more
        hi = float(exact)
        return hi, float(exact - hi)


def critical_damping_minutes(model, digits):
    """Predicted minutes of :func:`u_critical` at ``digits`` (0 where u_c is exact, stored or absent), made before
    the work: the shot's cost grows about as the cube of the digits and the square root of the denominator of a, b
    (measured: hertz-dashpot 1.4 s at 30 digits, 37 s at 150; a=5/2,b=1/3 2.5 s and 120 s), plus the bisection.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> critical_damping_minutes(model_from("hertz-dashpot"), 20), critical_damping_minutes(model_from("tsuji"), 900)
    (0.0, 0.0)
    >>> 1 < critical_damping_minutes(model_from("a=3,b=0"), 200) < 60
    True
    """
    if regime(model) != "trapping" or (known_digits(model) is not None and digits + 5 <= 27):
        return 0.0
    m = math.lcm(Fraction(model.a).denominator, Fraction(model.b).denominator)
    return (20 + 1.5 * math.sqrt(m) * ((digits + 8) / 30) ** 3) / 60


def u_critical(model, criterion, digits=15):
    """The critical damping u_c of ``model`` (criterion xi) as a decimal string of ``digits`` significant digits,
    correctly rounded from five more, None where there is none (the ``"u_critical"`` of the JSON of ``verify`` and
    ``coefficients``): exact for the scale-free laws, from the stored 30 digits or by shooting
    (:func:`critical_damping_digits`) for the trapping laws.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> u_critical(model_from("tsuji"), "xi", 20), u_critical(model_from("tsuji"), "force")
    ('2.2360679774997896964', None)
    >>> u_critical(model_from("hertz-dashpot"), "xi", 12)
    '1.12798813552'
    """
    if criterion == "force":
        return None
    exact = critical_damping_exact(model)
    if exact is not None:
        return str(exact.evalf(digits))
    value = critical_damping_digits(model, digits + 5)
    if value is None:
        return None
    with mpmath.workdps(digits + 5):
        return mpmath.nstr(value, digits, strip_zeros=False)
