r"""Strong damping: which law has a critical damping, and how eps and the duration behave as u grows.

Scaled, every member of the family is ``X'' + u X^b X' + X^a = 0``, ``X(0) = 0``, ``X'(0) = 1``.  Three regimes,
decided by the sign of ``a - (1 + 2b)`` (:func:`regime`):

**Scale-free, a = 1 + 2b** (the linear spring b = 0, Tsuji's law b = 1/4).  With ``d tau = X^b d Theta`` and
``W = X^(1+b)`` the equation becomes the linear oscillator

    W'' + u W' + (1 + b) W = 0   (primes: d/d tau),

since ``dW/d tau = (1 + b) X^b dX/d tau`` and ``X^b (X_tautau + b X_tau^2 / X) = -u X_tau - X``.  ``X' = dX/dTheta``
is ``(dW/d tau)/(1 + b)``, so eps is the linear law's eps at ``u / sqrt(1 + b)``, for both criteria (the contact
force ``X^(2b) (X + u X_tau)`` vanishes where ``(1 + b) W + u W_tau`` does, the linear law's force, rescaled):

    eps_xi = exp(-pi u / sqrt(4 (1 + b) - u^2)),   critical damping  u_c = 2 sqrt(1 + b),

eps_xi = 0 for u >= u_c (the overdamped oscillator never returns to W = 0), and the force criterion's eps is the
linear law's closed form (:func:`scale_free_eps`), positive for every u, ``~ (1 + b) / u^2`` as u -> infinity.

**Trapping, a > 1 + 2b** (Hertz with a linear dashpot, a = 3/2, b = 0).  After the maximum the path relaxes onto the
line where the contact force vanishes, ``X' = -X^(a-b) / u``; near ``X = 0`` the damping (rate ``u X^b``) outpaces
the motion along the line (rate ``X^(a-b-1)/u``) ever more, since their ratio ``u^2 X^(1+2b-a)`` grows as X -> 0, and
with ``a - b >= 1`` the line reaches ``X = 0`` only as Theta -> infinity.  Strongly damped paths are caught on it:
a critical damping u_c exists (computed by integration, :mod:`derivation.arbiter.strong_damping`).  Near
``X = 0`` the spring is negligible and a path crosses zero at the speed ``u (X + X'/u)`` it has left: eps
vanishes linearly in ``u_c - u`` (for hertz-dashpot ``eps / (u_c - u) -> 0.207``), where the scale-free laws' eps
vanishes faster than any power, ``exp(-pi sqrt(u_c / (2 (u_c - u))))``.

**Escaping, a < 1 + 2b** (the paper's law, Hunt-Crossley).  The same ratio vanishes as X -> 0: the path leaves
the line at ``X* ~ u^(-2/(1+2b-a))`` and reaches ``X = 0`` at the speed it had there, ``X*^(a-b)/u``: no critical
damping, and

    eps_xi ~ K u^(-p),   p = 1 + 2 (a - b) / (1 + 2b - a)

(p = 5 for the paper's law, 1 for Hunt-Crossley, whose ``eps -> 1/u`` exactly: :func:`hunt_crossley_closed`).

**Criterion force, every law.**  The maximum compression is ``X_m ~ ((b+1)/u)^(1/(b+1))``; the spheres separate
when the outward speed reaches the force-free line, ``X_m^(a-b)/u``, a time ``~ X_m^(-b)/u`` after the maximum:

    eps_force ~ K u^(-q),  q = 1 + (a - b)/(b + 1);    duration ~ D u^(-1/(b+1)) ln u.

:func:`eps_exponent` and :func:`duration_exponent` give these exponents exactly; their constants are measured by
integration at large u (:mod:`derivation.arbiter.strong_damping`), which also checks every exponent.

Examples
--------
>>> from derivation.model import model_from
>>> [regime(model_from(n)) for n in ("viscoelastic", model_from("tsuji"), model_from("hertz-dashpot"))]
['escaping', 'scale-free', 'trapping']
>>> str(eps_exponent(model_from("viscoelastic"), "xi")), str(eps_exponent(model_from("viscoelastic"), "force"))
('5', '5/3')
>>> critical_damping_exact(model_from("tsuji"))
sqrt(5)
"""

from __future__ import annotations

from fractions import Fraction

import mpmath

from ..checks import InputError, nonnegative

__all__ = ["regime", "critical_damping_exact", "eps_exponent", "duration_exponent", "scale_free_eps",
           "hunt_crossley_closed", "eps_closed_form", "scale_free_duration", "hunt_crossley_duration",
           "collision_closed", "has_closed_collision", "duration_closed_form", "u_for_eps"]


def regime(model):
    """``"scale-free"`` (a = 1 + 2b), ``"trapping"`` (a > 1 + 2b) or ``"escaping"`` (a < 1 + 2b)."""
    d = Fraction(model.a) - 1 - 2 * Fraction(model.b)
    return "scale-free" if d == 0 else ("trapping" if d > 0 else "escaping")


def critical_damping_exact(model):
    """``u_c = 2 sqrt(1 + b)`` (sympy) for the scale-free laws, criterion xi; None for the others (escaping: none;
    trapping: computed by integration, :func:`derivation.arbiter.strong_damping.critical_damping`)."""
    import sympy  # heavy: only the exact form needs it

    if regime(model) != "scale-free":
        return None
    return 2 * sympy.sqrt(1 + sympy.Rational(str(model.b)))


def eps_exponent(model, criterion):
    """The exact p of ``eps ~ K u^(-p)`` as u -> infinity, or None where eps is 0 past a critical damping.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> str(eps_exponent(model_from("hunt-crossley"), "xi")), eps_exponent(model_from("linear"), "xi"), str(eps_exponent(model_from("linear"), "force"))
    ('1', None, '2')
    """
    a, b = Fraction(model.a), Fraction(model.b)
    if criterion == "force":
        return 1 + (a - b) / (b + 1)
    if regime(model) != "escaping":
        return None
    return 1 + 2 * (a - b) / (1 + 2 * b - a)


def duration_exponent(model, criterion):
    """``(r, log)``: the duration grows as ``u^r`` (times ``ln u`` where ``log``) as u -> infinity; None where it is
    infinite past a critical damping.

    Criterion force (a != b; with a = b it is the xi collision): ``r = -1/(b+1)`` with ``ln u``: the compression comes to rest only exponentially in the
    time ``X_m^(-b)/u`` (the linear law's closed form: ``4 ln u / u``).  Criterion xi, escaping laws: the time along the force-free line from
    ``X_m`` to ``X*``, ``u int dX / X^(a-b)``: ``r = a/(b+1)`` for ``a - b < 1``, ``u ln u`` for ``a - b = 1``,
    ``r = 1 + 2 (a-b-1)/(1+2b-a)`` for ``a - b > 1``.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> duration_exponent(model_from("viscoelastic"), "xi"), duration_exponent(model_from("hunt-crossley"), "xi")
    ((Fraction(1, 1), True), (Fraction(3, 5), False))
    """
    a, b = Fraction(model.a), Fraction(model.b)
    if criterion == "force" and a != b:  # a = b: the force criterion is the xi collision (hunt_crossley_closed)
        return (-1 / (b + 1), True)
    if regime(model) != "escaping":
        return None
    if a - b < 1:
        return (a / (b + 1), False)
    if a - b == 1:
        return (Fraction(1), True)
    return (1 + 2 * (a - b - 1) / (1 + 2 * b - a), False)


def _linear_force_eps(v):
    # the linear law X'' + v X' + X = 0 from X = 0, X' = 1; the spheres part at the first zero t of X + v X' (the
    # force), where eps = -X'(t) = X(t)/v.  Under-damped, X = e^(-v t/2) sin(w t)/w and X + v X' = 0 is
    # tan(w t) = -v w/(1 - v^2/2), so sin(w t) = v w exactly ((1 - v^2/2)^2 + v^2 w^2 = 1): eps = e^(-v t/2).  The
    # same holds over-damped (sinh(s t) = v s) and at v = 2 (t = 2): eps = exp(-v t/2), a product, every digit kept.
    if v == 0:
        return mpmath.mpf(1)
    disc = 1 - v * v / 4
    if disc > 0:
        w = mpmath.sqrt(disc)
        t = mpmath.atan2(v * w, v * v / 2 - 1) / w  # = (pi - atan2(v w, 1 - v^2/2))/w, without the cancellation
    elif disc == 0:
        t = mpmath.mpf(2)
    else:
        s = mpmath.sqrt(-disc)
        # tanh(s t) = r = v s / (v^2/2 - 1) tends to 1: with q = v^2/2 - 1, 1 - r = 1 / (q (q + v s)) exactly
        # (q^2 - v^2 s^2 = 1), so atanh(r) = ln((1 + r) q (q + v s)) / 2 keeps every digit
        q = v * v / 2 - 1
        t = mpmath.log((1 + v * s / q) * q * (q + v * s)) / (2 * s)
    return mpmath.exp(-v * t / 2)


def scale_free_eps(model, u, criterion="xi", dps=15):
    """eps of a scale-free law (a = 1 + 2b) in closed form, every u >= 0: the linear law's at ``u / sqrt(1+b)``.

    Criterion xi: ``exp(-pi v / sqrt(4 - v^2))``, 0 for ``v >= 2``; criterion force: the linear oscillator's
    speed where ``X + v X'`` first vanishes, which is ``exp(-v t*/2)`` at that time t* (``v = u / sqrt(1 + b)``):
    ``t* = atan2(v w, v^2/2 - 1)/w`` below ``v = 2``, 2 at it, ``atanh(v r/(v^2/2 - 1))/r`` above
    (``w = sqrt(1 - v^2/4)``, ``r = sqrt(v^2/4 - 1)``).

    Examples
    --------
    >>> from derivation.model import model_from
    >>> print(scale_free_eps(model_from("tsuji"), 1.0))   # exp(-pi / 2)
    0.207879576350762
    >>> print(scale_free_eps(model_from("linear"), 3.0))   # overdamped: never back at X = 0
    0.0
    >>> print(scale_free_eps(model_from("linear"), 3.0, "force"))
    0.0755883093649561
    """
    if regime(model) != "scale-free":
        raise InputError(f"model must be scale-free (a = 1 + 2b), got a = {model.a}, b = {model.b}", name="model")
    u = _u_value(u)
    with mpmath.workdps(dps + 10):
        v = mpmath.mpf(u) / mpmath.sqrt(1 + mpmath.mpf(Fraction(model.b).numerator) / Fraction(model.b).denominator)
        if criterion == "force":
            out = _linear_force_eps(v)
        elif v >= 2:
            out = mpmath.mpf(0)
        else:
            out = mpmath.exp(-mpmath.pi * v / mpmath.sqrt(4 - v * v))
    return +out if dps <= 15 else mpmath.mpf(out)


def _u_value(u):
    # u as a checked float, or an mpf kept with all its digits (the near-critical references: u_c - h exactly)
    if isinstance(u, mpmath.mpf):
        if not (mpmath.isfinite(u) and u >= 0):
            raise InputError(f"u must be non-negative and finite, got {u}", name="u")
        return u
    return nonnegative(u, "u")


def _unit_oscillator_end(v, criterion):
    """``(s_end, Y(s), kind)`` of ``Y'' + v Y' + Y = 0``, ``Y(0) = 0``, ``Y'(0) = 1``: where the collision ends
    (``Y = 0`` for xi, ``Y + v Y' = 0`` for force; None where it never does) and the path (mpmath)."""
    disc = 1 - v * v / 4
    if disc > 0:
        w = mpmath.sqrt(disc)
        end = mpmath.pi if criterion == "xi" else mpmath.pi - mpmath.atan2(v * w, 1 - v * v / 2)
        return end / w, (lambda s: mpmath.exp(-v * s / 2) * mpmath.sin(w * s) / w), w
    if criterion == "xi":
        return None, None, None
    if disc == 0:
        return mpmath.mpf(2), (lambda s: s * mpmath.exp(-s)), None
    r = mpmath.sqrt(-disc)
    q = v * v / 2 - 1
    end = mpmath.log((1 + v * r / q) * q * (q + v * r)) / (2 * r)  # atanh(v r / q), every digit (_linear_force_eps)
    return end, (lambda s: mpmath.exp(-v * s / 2) * mpmath.sinh(r * s) / r), None


def scale_free_duration(model, u, criterion="xi", dps=15):
    r"""The scaled duration Theta of a scale-free law (a = 1 + 2b) at damping u, as a quadrature: every u >= 0.

    With ``d tau = X^b d Theta`` and ``W = X^(1+b)`` the collision is the linear oscillator of the module docstring;
    in ``s = sqrt(1 + b) tau`` it is ``W = sqrt(1 + b) Y(s)``, ``Y'' + v Y' + Y = 0``, ``Y(0) = 0``, ``Y'(0) = 1``,
    ``v = u / sqrt(1 + b)``.  So ``d Theta = X^(-b) d tau = W^(-beta) d tau`` with ``beta = b / (1 + b)``:

        Theta = (1 + b)^(-(1 + beta)/2) int_0^s_end Y(s)^(-beta) ds,

    ``s_end = pi / w`` for the criterion xi (``w = sqrt(1 - v^2/4)``; infinite for ``v >= 2``), and the first zero of
    ``Y + v Y'`` for the criterion force (:func:`scale_free_eps`).  Near the critical damping (xi) the integrand
    grows as ``exp(beta v s / 2)``: written as ``e^(beta v pi / (2 w))`` times an integral of a decaying exponential
    in ``pi - w s``, every digit is kept.  The endpoints' singularities ``s^(-beta)`` are integrable and mpmath's
    tanh-sinh rule takes them.  The linear law (b = 0) gives ``s_end`` itself.

    Returns
    -------
    mpf
        Theta (``mpmath.inf`` past the critical damping, criterion xi).

    Examples
    --------
    >>> from derivation.model import model_from
    >>> print(scale_free_duration(model_from("linear"), 0.0))   # pi, the undamped half period
    3.14159265358979
    >>> print(scale_free_duration(model_from("tsuji"), 0.0))   # Hertz's undamped Theta_c0
    3.21806545971904
    >>> scale_free_duration(model_from("tsuji"), 3.0)
    mpf('+inf')
    """
    if regime(model) != "scale-free":
        raise InputError(f"model must be scale-free (a = 1 + 2b), got a = {model.a}, b = {model.b}", name="model")
    u = _u_value(u)
    with mpmath.workdps(dps + 10):
        b = mpmath.mpf(Fraction(model.b).numerator) / Fraction(model.b).denominator
        beta = b / (1 + b)
        v = mpmath.mpf(u) / mpmath.sqrt(1 + b)
        end, Y, w = _unit_oscillator_end(v, criterion)
        if end is None:
            return mpmath.inf
        if b == 0:
            integral = end
        elif criterion == "xi":
            # s = (pi - phi) / w: Y^(-beta) = w^beta e^(beta v (pi - phi) / (2 w)) sin(phi)^(-beta)
            rate = beta * v / (2 * w)
            cuts = [mpmath.mpf(0)] + [c / rate for c in (1, 4, 16, 64) if c < rate * mpmath.pi / 2]
            cuts += [mpmath.pi / 2, mpmath.pi]
            tail = mpmath.quad(lambda phi: mpmath.exp(-rate * phi) * mpmath.sin(phi) ** -beta, cuts)
            integral = w ** (beta - 1) * mpmath.exp(rate * mpmath.pi) * tail
        else:
            fast = 1 / (1 + v)  # the initial rise of an overdamped Y takes ~ 1/v
            cuts = [mpmath.mpf(0)] + [c for c in (fast, 8 * fast) if c < end / 2] + [end / 2, end]
            integral = mpmath.quad(lambda s: Y(s) ** -beta, cuts)
        out = (1 + b) ** (-(1 + beta) / 2) * integral
    return +out if dps <= 15 else mpmath.mpf(out)


def hunt_crossley_duration(model, u, dps=15):
    r"""The scaled duration Theta of a law with a = b (Hunt-Crossley), both criteria, as a quadrature.

    ``X'' = -X^a (1 + u X')`` gives ``X' dX'/(1 + u X') = -X^a dX``: along the path, with ``w = 1 + u X'`` (from
    ``1 + u`` at the start down to ``w_end = 1 - u eps``, :func:`hunt_crossley_closed`),

        u^2 X^(a+1) / (a + 1) = (1 + u - w) - ln((1 + u) / w) = d - w_end expm1(d),    d = ln(w / w_end),

    the last form by ``w_end - ln w_end = 1 + u - ln(1 + u)``.  ``d Theta = dX'/X'' = -dw / (u w X^a (1 + ...))``
    ``= dd / (u X^a)`` in ``d`` from 0 to ``D = ln((1 + u)/w_end)``:

        Theta = int_0^D dd / (u X(d)^a).

    ``d`` keeps every digit where ``w_end ~ e^(-(1 + u))`` is far below ``1 + u`` (u of hundreds); near ``d = D``
    the height is summed as ``(1 + u)(-expm1(-e)) - e``, ``e = D - d``.  The endpoints' singularities
    ``d^(-a/(a+1))`` are integrable (tanh-sinh).  u = 0 is Hertz's collision, ``Theta_c0``.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> print(hunt_crossley_duration(model_from("hunt-crossley"), 0.0))   # the undamped Hertz collision, Theta_c0
    3.21806545971904
    >>> print(hunt_crossley_duration(model_from("hunt-crossley"), 1.0))
    3.47568352706797
    """
    if model.a != model.b:
        raise InputError(f"model must have a = b, got a = {model.a}, b = {model.b}", name="model")
    u = _u_value(u)
    extra = 20 + (max(0, int(-mpmath.log10(u))) if u > 0 else 0)  # the height is u^2 small where u is
    with mpmath.workdps(dps + extra):
        a = mpmath.mpf(Fraction(model.a).numerator) / Fraction(model.a).denominator
        p = a / (a + 1)
        if u == 0:  # X^(a+1)/(a+1) = (1 - v^2)/2, d Theta = -dv / X^a
            out = mpmath.quad(lambda v: ((a + 1) * (1 - v * v) / 2) ** -p, [-1, 0, 1])
        else:
            u_ = mpmath.mpf(u)
            w_end = -mpmath.lambertw(-(1 + u_) * mpmath.exp(-(1 + u_)), 0).real
            D = mpmath.log((1 + u_) / w_end)

            def height(d):  # u^2 X^(a+1) / (a + 1)
                if d < D / 2:
                    return d - w_end * mpmath.expm1(d)
                e = D - d
                return (1 + u_) * -mpmath.expm1(-e) - e

            out = mpmath.quad(lambda d: ((a + 1) * height(d) / u_**2) ** -p / u_, [0, D / 2, D])
    return +out if dps <= 15 else mpmath.mpf(out)


def has_closed_collision(model):
    """Whether :func:`collision_closed` knows the law: the scale-free laws (a = 1 + 2b) and a = b.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> has_closed_collision(model_from("tsuji")), has_closed_collision(model_from("hunt-crossley")), has_closed_collision(model_from("viscoelastic"))
    (True, True, False)
    """
    return model.a == model.b or regime(model) == "scale-free"


def collision_closed(model, u, criterion="xi", dps=15):
    """``(eps, Theta)`` of the scaled collision from the closed forms where the law has them, else None: the
    scale-free laws (:func:`scale_free_eps`, :func:`scale_free_duration`) and a = b (:func:`hunt_crossley_closed`,
    :func:`hunt_crossley_duration`, both criteria).  A route independent of the direct integration, at any u and
    to any digits (``mpmath.inf`` for the duration past a critical damping).

    Examples
    --------
    >>> from derivation.model import model_from
    >>> e, t = collision_closed(model_from("linear"), 1.0)
    >>> print(e, t)   # exp(-pi / sqrt 3), pi / sqrt(3/4)
    0.16303353482158 3.62759872846844
    >>> collision_closed(model_from("viscoelastic"), 1.0) is None
    True
    """
    if not has_closed_collision(model):
        return None
    if model.a == model.b:
        return hunt_crossley_closed(u, dps), hunt_crossley_duration(model, u, dps)
    return scale_free_eps(model, u, criterion, dps), scale_free_duration(model, u, criterion, dps)


def u_for_eps(model, eps, criterion="xi", dps=15):
    """The u with ``eps(u) = eps`` from the closed forms (the laws of :func:`has_closed_collision`), else None.

    The scale-free laws with the criterion xi invert exactly, ``u = -2 sqrt(1+b) ln(eps)/sqrt(pi^2 + ln^2 eps)``
    (for Tsuji's law the DEM codes' ``-sqrt 5 ln e/sqrt(pi^2 + ln^2 e)``); the other closed forms are decreasing
    in u and are solved by bisection on them to ``dps`` digits.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> print(u_for_eps(model_from("tsuji"), 0.5))
    0.481769257764587
    >>> print(scale_free_eps(model_from("linear"), u_for_eps(model_from("linear"), 0.5, "force"), "force"))
    0.5
    >>> print(hunt_crossley_closed(u_for_eps(model_from("hunt-crossley"), 0.25)))
    0.25
    >>> u_for_eps(model_from("viscoelastic"), 0.5) is None
    True
    """
    eps = nonnegative(eps, "eps")
    if not 0 < eps <= 1:
        raise InputError(f"eps must be in (0, 1], got {eps}", name="eps")
    if not has_closed_collision(model):
        return None
    with mpmath.workdps(dps + 10):
        if eps == 1:
            return mpmath.mpf(0)
        if regime(model) == "scale-free" and model.a != model.b and criterion == "xi":
            L = mpmath.log(eps)
            s = mpmath.sqrt(1 + mpmath.mpf(Fraction(model.b).numerator) / Fraction(model.b).denominator)
            return +(-2 * s * L / mpmath.sqrt(mpmath.pi**2 + L**2))

        def f(x):
            if model.a == model.b:
                return hunt_crossley_closed(x, dps + 10)
            return scale_free_eps(model, x, criterion, dps + 10)

        lo, hi = mpmath.mpf(0), mpmath.mpf(1)
        while f(hi) > eps:
            lo, hi = hi, 2 * hi
        for _ in range(int((dps + 12) * 3.33) + 8):  # bisection: every step a bit
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if f(mid) > eps else (lo, mid)
        out = (lo + hi) / 2
    return +out


def hunt_crossley_closed(u, dps=15):
    r"""eps of every law with a = b (Hunt-Crossley), both criteria, in closed form through Lambert's W.

    The first integral ``v - ln(1 + u v)/u = -X^(a+1)/(a+1) + const`` with X = 0 at both ends gives
    ``1 - u eps = (1 + u) e^(-u (1 + eps))``; with ``w = 1 - u eps``: ``-w e^(-w) = -(1 + u) e^(-(1+u))``, whose
    root other than ``w = 1 + u`` (the start) is the principal branch:

        eps = (1 + W_0(-(1 + u) e^(-(1 + u)))) / u,

    so ``1 - u eps ~ (1 + u) e^(-(1 + u))``: eps tends to 1/u exponentially fast.

    Examples
    --------
    >>> print(hunt_crossley_closed(1.0))
    0.59362426004004
    >>> print(1 - hunt_crossley_closed(16.0) * 16)   # (1 + u) e^(-(1 + u)) to leading order
    7.03789907463559e-7
    """
    u = nonnegative(u, "u")
    with mpmath.workdps(dps + 10):
        if u == 0:
            return mpmath.mpf(1)
        u = mpmath.mpf(u)
        z = -(1 + u) * mpmath.exp(-(1 + u))
        out = (1 + mpmath.lambertw(z, 0).real) / u
    return +out


def duration_closed_form(model, criterion="xi"):
    r"""The scaled duration Theta(u) of a scale-free law (a = 1 + 2b) with the criterion xi, in closed form (sympy, in
    the symbol ``u``, valid for u < u_c; infinite beyond), or None for other laws and criteria.

    From :func:`scale_free_duration`, ``Theta = (1+b)^(-(1+beta)/2) w^(beta-1) e^(R pi) int_0^pi e^(-R phi)
    sin(phi)^(-beta) d phi`` with ``beta = b/(1+b)``, ``v = u/sqrt(1+b)``, ``w = sqrt(1 - v^2/4)``,
    ``R = beta v/(2 w)``.  The integral is the classical
    ``int_0^pi sin^(nu-1) phi e^(i a phi) d phi = pi e^(i a pi/2) / (2^(nu-1) nu B((nu+1+a)/2, (nu+1-a)/2))`` at
    ``a = i R``, ``nu = 1 - beta`` (``B(p, conj p) = |Gamma(p)|^2 / Gamma(nu + 1)``), which gives::

        Theta = (1+b)^(-(1+beta)/2) pi 2^beta Gamma(1-beta) w^(beta-1) e^(pi R/2) / |Gamma(1 - beta/2 + i R/2)|^2.

    At u = 0 it is ``Theta_c0 = (1+b)^(-(1+beta)/2) pi 2^beta Gamma(1-beta) / Gamma(1-beta/2)^2`` (Hertz's 3.21806...
    for Tsuji's b = 1/4); the linear law (b = 0) gives pi / w.  Checked against the quadrature to 26 digits and
    against direct integration in ``tests/stages/test_strong_damping.py``.

    Examples
    --------
    >>> import sympy
    >>> from derivation.model import model_from
    >>> expr = duration_closed_form(model_from("tsuji"))
    >>> print(sympy.N(expr.subs(sympy.Symbol("u", positive=True), 0), 15))
    3.21806545971904
    >>> duration_closed_form(model_from("viscoelastic")) is None, duration_closed_form(model_from("tsuji"), "force") is None
    (True, True)
    """
    import sympy  # heavy: only the closed forms need it

    if regime(model) != "scale-free" or criterion != "xi":
        return None
    u = sympy.Symbol("u", positive=True)
    b = sympy.Rational(str(model.b))
    beta = b / (1 + b)
    v = u / sympy.sqrt(1 + b)
    w = sympy.sqrt(1 - v**2 / 4)
    R = beta * v / (2 * w)
    z = 1 - beta / 2 + sympy.I * R / 2
    gamma_sq = sympy.gamma(z) * sympy.gamma(sympy.conjugate(z))
    return ((1 + b) ** (-(1 + beta) / 2) * sympy.pi * 2**beta * sympy.gamma(1 - beta) * w ** (beta - 1)
            * sympy.exp(sympy.pi * R / 2) / gamma_sq)


def eps_closed_form(model, criterion):
    """eps(u) in closed form as a sympy expression in the symbol ``u``, or None where none is known.

    The scale-free laws (a = 1 + 2b), both criteria: the linear oscillator at ``v = u / sqrt(1 + b)`` (see the
    module docstring), xi: ``exp(-pi v / sqrt(4 - v^2))`` below the critical damping and 0 beyond; force: the
    speed where ``X + v X'`` first vanishes, ``exp(-v t*/2)`` at that time t*, under- and overdamped.  The laws with a = b (Hunt-Crossley), both
    criteria: ``(1 + W_0(-(1 + u) e^(-(1 + u)))) / u`` (:func:`hunt_crossley_closed`).  Valid for every u > 0.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> eps_closed_form(model_from("tsuji"), "xi")
    Piecewise((exp(-2*sqrt(5)*pi*u/(5*sqrt(4 - 4*u**2/5))), u < sqrt(5)), (0, True))
    >>> eps_closed_form(model_from("hunt-crossley"), "force")
    (LambertW((-u - 1)*exp(-u - 1)) + 1)/u
    >>> eps_closed_form(model_from("viscoelastic"), "xi") is None
    True
    """
    if model.a != model.b and regime(model) != "scale-free":  # no closed form: none of sympy's import time
        return None
    import sympy  # heavy: only the closed forms need it

    u = sympy.Symbol("u", positive=True)
    if model.a == model.b:
        return (1 + sympy.LambertW(-(1 + u) * sympy.exp(-(1 + u)))) / u
    s = sympy.sqrt(1 + sympy.Rational(str(model.b)))
    v = u / s
    if criterion == "xi":
        return sympy.Piecewise((sympy.exp(-sympy.pi * v / sympy.sqrt(4 - v**2)), u < 2 * s), (0, True))
    # the force criterion: eps = exp(-v t*/2) at the first zero t* of X + v X' (see _linear_force_eps)
    w = sympy.sqrt(1 - v**2 / 4)
    under = sympy.exp(-v * sympy.atan2(v * w, v**2 / 2 - 1) / (2 * w))
    r = sympy.sqrt(v**2 / 4 - 1)
    over = sympy.exp(-v * sympy.atanh(v * r / (v**2 / 2 - 1)) / (2 * r))
    return sympy.Piecewise((under, u < 2 * s), (sympy.exp(-2), sympy.Eq(u, 2 * s)), (over, True))
