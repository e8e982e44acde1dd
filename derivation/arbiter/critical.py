r"""The critical damping of a trapping law to any digits: the shot onto the fast manifold of the origin.

:mod:`derivation.arbiter.strong_damping` finds u_c in double precision (a coarse bisection on a return
certificate, then the shot below); here the critical path is characterised exactly, as the one that enters ``X = 0`` along the origin's fast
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
from .strong_damping import critical_damping, known_digits, shoot

__all__ = ["critical_damping_digits", "critical_damping_minutes", "critical_damping_mp", "critical_damping_parts", "u_critical"]


def critical_damping_mp(model, dps=30):
    r"""u_c of a trapping law to ``dps`` digits: the damping whose path enters ``X = 0`` along the fast direction.

    The shot (:func:`derivation.arbiter.strong_damping.shoot`): integrate the path at u (the Taylor integrator
    of :mod:`derivation.arbiter.taylor`, at ``dps + 10`` digits) down to ``X*`` after its maximum and compare its
    speed with :func:`derivation.arbiter.strong_damping.fast_manifold` there; the difference vanishes at u_c,
    with a sign change (below u_c the path is faster and crosses ``X = 0``, above it is slower and is caught on
    the force-free line).  Secant iterations from the double-precision u_c (:func:`critical_damping`), to
    ``dps + 5`` digits.  ``X*`` is 1e-3 of the undamped maximum, or smaller where the series in
    ``y = W^(p-1)`` converges slowly; the shots at two ``X*`` (a factor 10 apart), two different matches of
    path and manifold, must give the same root to ``dps + 3`` digits.  About a second at 30 digits, twenty at
    100.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> print(mpmath.nstr(critical_damping_mp(model_from("hertz-dashpot"), 25), 25))
    1.127988135520169216213167
    """
    if regime(model) != "trapping":
        raise InputError(f"model must be a trapping law (a > 1 + 2b), got a = {model.a}, b = {model.b}", name="model")
    u0 = critical_damping(model)
    with mpmath.workdps(dps + 10):
        start = mpmath.mpf(u0) * (1 - 1e-10), mpmath.mpf(u0) * (1 + 1e-10)
        roots = [shoot(model, *start, dps, which=i, u0=u0) for i in range(2)]
        if abs(roots[0] - roots[1]) > abs(roots[1]) * mpmath.mpf(10) ** (-dps - 3):
            raise ArithmeticError(f"u_c of {model.name}: the shots at two X* disagree ({roots[0]}, {roots[1]})")
    with mpmath.workdps(dps):
        return +roots[1]


def critical_damping_digits(model, digits=15):
    """u_c to ``digits`` digits as an mpf (None where there is none): exact for the scale-free laws, the
    30 digits stored for the named trapping laws up to 27 digits (:func:`derivation.arbiter.strong_damping.known_digits`),
    else :func:`critical_damping_mp` (a second at 30 digits, plus the double-precision u_c for its start).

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
    (measured: hertz-dashpot 1.4 s at 30 digits, 37 s at 150; a=5/2,b=1/3 2.5 s and 120 s), plus the double-precision u_c.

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
    return (3 + 1.5 * math.sqrt(m) * ((digits + 8) / 30) ** 3) / 60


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
