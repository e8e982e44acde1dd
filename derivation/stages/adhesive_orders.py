r"""eps in powers of u with DMT's constant attraction, to any order: the coefficients ``C_n(w)`` at an adhesion group.

In the units of the undamped collision the adhesive collision is ``X'' = -X^a - u X^b X' + w`` while ``X > 0``,
``X(0) = 0``, ``X'(0) = 1`` (criterion xi, :func:`derivation.arbiter.adhesion.adhesion_group` for ``w``), and

    eps(u, w) = 1 - C_1(w) u + C_2(w) u^2 - C_3(w) u^3 + ...

The paper's route (series in sqrt(Theta), the turning point, the inverse collision) rests on the closed form of the
undamped path, which the attraction takes away.  Here the path itself is carried as a power series in u: every
number of an integration is a truncated series ``[x_0, x_1, ..., x_K]`` in u (``x_0`` the undamped adhesive path),
and the integration is a Taylor-series method whose arithmetic is that of such series
(:mod:`derivation.stages.powerseries`), in three phases as the arbiter's
(:mod:`derivation.arbiter.taylor`):

1. from ``X = 0`` to a quarter of the undamped maximum, in ``z = X^(1/m)`` (``m a``, ``m b`` integers) with
   ``P = X'^2``: ``dP/dz = 2 m z^(m-1) (w - z^(m a) - u z^(m b) sqrt(P))``, analytic at the start;
2. in time through the maximum, ``X' = V``, ``V' = w - X^a - u X^b V``, back down to the same compression: the
   time at which the undamped path gets there is found on the numbers, the shift of that time with u
   (a series without constant term) by Newton's method on the series;
3. back in ``z`` down to ``X = 0``, where ``eps = sqrt(P)`` (the damping's sign reversed: ``X' < 0``).

Each phase is exact in u to the order kept (a series in u times a number is one in u; no truncation in u but the
last), so the coefficients carry the integration's digits, not a numerical derivative's.  At ``w = 0`` they are
the exact coefficients of :mod:`derivation.stages.coefficients` (the tests: to 25 digits, four laws, order 6);
``C_1(w)``, ``C_2(w)`` are :func:`derivation.stages.closed_forms.adhesive_first_order_loss` and
:func:`derivation.stages.closed_forms.adhesive_second_order`; for the linear law, whose adhesive path is a damped
oscillation about ``X = w``, they are the Taylor coefficients of its exact eps.

JKR's contact has no such closed form in the overlap, but in the scaled contact radius ``sigma`` its overlap and
force are polynomials: :func:`jkr_eps_coefficients` integrates a JKR collision the same way, in time only, and
gives eps in powers of the damping at a fixed impact speed (:func:`jkr_units` for the scales).

Examples
--------
The paper's law without attraction: ``C_1 = 1.15345``, ``C_2 = (3/5) C_1^2``:

>>> from derivation.model import MODELS
>>> C = adhesive_eps_coefficients(MODELS["viscoelastic"], 0, 2, dps=20)
>>> mpmath.nstr(C[0], 12), mpmath.nstr(C[1] / C[0] ** 2, 12)
('1.1534488581', '0.6')
"""

from __future__ import annotations

import math
from fractions import Fraction

import mpmath

from ..checks import InputError, nonnegative, positive
from . import powerseries as ps

__all__ = ["adhesive_eps_coefficients", "adhesive_eps_double_series", "jkr_eps_coefficients", "jkr_units",
           "jkr_groups", "jkr_elastic_group", "MAX_ORDER"]

#: The largest order in u: the cost grows as its square (about 6 s at 12, 30 digits).
MAX_ORDER = 24


def _mp(q):
    q = Fraction(q)
    return mpmath.mpf(q.numerator) / q.denominator


class _Series:
    """Truncated series in u (to ``u^K``) and, with ``L > 0``, in the adhesion group's offset ``w - w_0`` (to
    ``(w - w_0)^L``), their coefficients fixed-point integers ``round(x 2^bits)`` (Python integers: a product is one
    multiplication and a shift, some ten times faster than mpf arithmetic).  A series is the flat list of the
    coefficients of ``u^i (w - w_0)^j``, index ``i (L + 1) + j``."""

    def __init__(self, K, bits, L=0):
        self.K, self.L, self.bits, self.one = K, L, bits, 1 << bits
        self.fixed = ps.Fixed(bits)
        self.n = (K + 1) * (L + 1)
        if L:   # the pairs of indices that multiply into each coefficient of a product
            self.pairs = [[(a * (L + 1) + b, (i - a) * (L + 1) + j - b) for a in range(i + 1) for b in range(j + 1)]
                          for i in range(K + 1) for j in range(L + 1)]

    def of(self, x):
        """An mpf (or anything mpmath takes) in fixed point."""
        return self.fixed.of(x)

    def mpf(self, n):
        return self.fixed.mpf(n)

    def const(self, x):
        return [x] + [0] * (self.n - 1)

    def offset(self):
        """The series of ``w - w_0`` (zero without it)."""
        out = self.const(0)
        if self.L:
            out[1] = self.one
        return out

    def add(self, *terms):
        return [sum(t[k] for t in terms) for k in range(self.n)]

    def sub(self, x, y):
        return [p - q for p, q in zip(x, y, strict=True)]

    def scale(self, x, c):
        """``c x`` for a fixed-point number ``c``."""
        return [(c * p) >> self.bits for p in x]

    def ratio(self, x, q):
        """``q x`` for a rational ``q``."""
        q = Fraction(q)
        return [(p * q.numerator) // q.denominator for p in x]

    def mul(self, x, y):
        if self.L:
            return [sum(x[p] * y[q] for p, q in pairs) >> self.bits for pairs in self.pairs]
        return [sum(x[i] * y[k - i] for i in range(k + 1)) >> self.bits for k in range(self.K + 1)]

    def dot(self, xs, ys):
        """``sum_j xs[j] ys[j]`` of series, rounded once."""
        both = list(zip(xs, ys, strict=True))
        if self.L:
            return [sum(x[p] * y[q] for x, y in both for p, q in pairs) >> self.bits for pairs in self.pairs]
        return [sum(x[i] * y[k - i] for x, y in both for i in range(k + 1)) >> self.bits for k in range(self.K + 1)]

    def shift(self, x):
        """``u x``."""
        return [0] * (self.L + 1) + x[:-(self.L + 1)]

    def inv(self, x):
        if self.L:
            return self.pow(x, -1)
        out = [(self.one << self.bits) // x[0]]
        for k in range(1, self.K + 1):
            total = sum(x[i] * out[k - i] for i in range(1, k + 1)) >> self.bits
            out.append(-((total << self.bits) // x[0]))
        return out

    def pow(self, x, q):
        """``x^q`` for ``x_0 > 0`` and a rational ``q``: J. C. P. Miller's recurrence on ``x / x_0`` in one variable,
        the binomial series of ``(1 + r)^q`` in two."""
        q = Fraction(q)
        c = [(p << self.bits) // x[0] for p in x]
        if self.L:
            r = c[:]
            r[0] = 0
            out, term, binomial = self.const(self.one), self.const(self.one), Fraction(1)
            for k in range(1, self.K + self.L + 1):
                term, binomial = self.mul(term, r), binomial * (q - k + 1) / k
                out = self.add(out, self.ratio(term, binomial))
        else:
            p_, q_ = q.numerator, q.denominator
            out = [self.one]
            for k in range(1, self.K + 1):
                total = sum(c[i] * out[k - i] * ((p_ + q_) * i - q_ * k) for i in range(1, k + 1)) >> self.bits
                out.append(total // (q_ * k))
        return self.scale(out, self.of(self.mpf(x[0]) ** _mp(q)))

    def horner(self, cs, s):
        """``sum_n cs[n] s^n`` for a series ``s``."""
        out = cs[-1]
        for c in reversed(cs[:-1]):
            out = self.add(self.mul(out, s), c)
        return out


class _Collision:
    """The adhesive collision's phases at one ``w``, order ``K`` in u and ``dps`` digits."""

    def __init__(self, model, w, K, dps, guard=0, L=0, power=0):
        self.a, self.b, self.p = Fraction(model.a), Fraction(model.b), Fraction(power)
        self.m = math.lcm(self.a.denominator, self.b.denominator, self.p.denominator)
        self.S = S = _Series(K, int((dps + 10) * 3.33) + 8 + guard, L)
        self.w = S.add(S.const(S.of(w)), S.offset())   # w_0, and w - w_0 as a variable with L > 0
        self.order = max(16, int(1.1 * dps) + 8)
        self.tol = 10.0 ** (-dps - 2)
        a1, p1 = _mp(self.a + 1), _mp(self.p + 1)

        def energy(x):   # 2 (E - potential) of the undamped adhesive path: its root is the maximum compression
            return 1 + 2 * w * x**p1 / p1 - 2 * x**a1 / a1

        x0 = (a1 / 2) ** (1 / a1)
        x_max = x0
        if w:
            hi = 2 * x0
            while energy(hi) > 0:
                hi *= 2
            x_max = mpmath.findroot(energy, (x0, hi), solver="anderson")
        z_s = mpmath.root(x_max / 4, self.m)
        self.z_s, self.x_s = S.of(z_s), S.of(z_s**self.m)

    def _accept(self, series, tail):
        """The factor ``<= 1`` by which the step must shrink for the last ``tail`` scaled coefficients of every
        u-order of every series to fall below the tolerance (relative to that u-order's size)."""
        factor, N = 1.0, self.order
        for c in series:
            for k in range(self.S.n):
                size = max(self.S.one, max(abs(c[n][k]) for n in range(N + 1)))
                for n in range(N + 1 - tail, N + 1):
                    size_n = abs(c[n][k]) / size
                    if size_n > self.tol:
                        factor = min(factor, (self.tol / size_n) ** (1.0 / n))
        return factor

    def _shrunk(self, series, h, factor):
        """The series and the step rescaled by ``factor`` (``c_n (f h)^n``)."""
        S = self.S
        f = S.of(0.9 * factor)
        powers = [S.one]
        for _ in range(self.order):
            powers.append((powers[-1] * f) >> S.bits)
        return [[S.scale(c, powers[n]) for n, c in enumerate(cs)] for cs in series], (h * f) >> S.bits

    def z_phase(self, z, P, z_end, sign):
        """Steps in z from ``z`` to ``z_end`` of ``P = X'^2`` (a series), on the way in (``sign = 1``) or out."""
        S, m, N = self.S, self.m, self.order
        e_spring, e_damp = m - 1 + int(m * self.a), m - 1 + int(m * self.b)
        e_pull = m - 1 + int(m * self.p)
        h = z_end - z
        while True:
            final = abs(h) >= abs(z_end - z)
            if final:
                h = z_end - z
            q_spring, q_damp, q_w = (ps.scaled_binomial(S.bits, z, h, e, N) for e in (e_spring, e_damp, e_pull))
            p, r = [P], [S.pow(P, Fraction(1, 2))]
            half_inv = S.ratio(S.inv(r[0]), Fraction(1, 2))
            for n in range(N):
                if n:
                    r.append(S.mul(S.sub(p[n], S.dot(r[1:n], r[n - 1:0:-1])), half_inv))
                damp = [sum(q_damp[j] * r[n - j][k] for j in range(n + 1)) >> S.bits for k in range(S.n)]
                force = S.sub(S.scale(self.w, q_w[n]), S.const(q_spring[n]))
                rhs = S.sub(force, S.shift(damp) if sign > 0 else [-d for d in S.shift(damp)])
                p.append([(2 * m * v) // (n + 1) for v in S.scale(rhs, h)])
            # the series in z have runs of small coefficients (powers of z^m and of the exponents), at z = 0 and
            # near it: the upper half is tested (the last m + 1 alone, as the arbiter's, left 1e-23 of Tsuji's
            # coefficients at 30 digits, the more the higher the order)
            factor = self._accept([p], N // 2)
            if factor < 1:
                [p], h = self._shrunk([p], h, factor)
                final = False
            P = S.add(*p)
            if final:
                return P
            z, h = z + h, 2 * h

    def _time_step(self, X, V, h):
        S, N, a, b = self.S, self.order, self.a, self.b
        xs, vs = [X], [V]
        x_inv = S.inv(X)

        def powers(e):   # the Taylor coefficients of X^e from X (X^e)' = e X' X^e, as those of X come
            return [S.pow(X, e) if e else S.const(S.one)]

        def next_power(out, e, n):
            if not e:
                return S.const(0)
            # ((e + 1) j - n) / n = ((p + q) j - q n) / (q n) for e = p / q: integer weights, one division
            p_, q_ = e.numerator, e.denominator
            weighted = [[x * ((p_ + q_) * j - q_ * n) for x in xs[j]] for j in range(1, n + 1)]
            return S.mul([v // (q_ * n) for v in S.dot(weighted, out[n - 1::-1])], x_inv)

        pa, pb, pp = powers(a), powers(b), powers(self.p)
        for n in range(N):
            if n:
                pa.append(next_power(pa, a, n))
                pb.append(next_power(pb, b, n))
                pp.append(next_power(pp, self.p, n))
            damp = S.dot(pb[:n + 1], vs[n::-1])
            xs.append([v // (n + 1) for v in S.scale(vs[n], h)])
            if self.p:
                force = S.sub(S.mul(self.w, pp[n]), pa[n])
            else:   # a constant pull: in the first coefficient only
                force = S.sub(self.w, pa[n]) if n == 0 else [-x for x in pa[n]]
            vs.append([v // (n + 1) for v in S.scale(S.sub(force, S.shift(damp)), h)])
        return xs, vs

    def time_phase(self, V):
        """From ``X = x_s`` with speed ``V`` through the maximum back down to ``x_s``: the speed there (a series)."""
        S = self.S
        speed = self._to_x_s(S.const(self.x_s), V, (self.x_s << S.bits) // (4 * V[0]))
        if speed is None:   # pragma: no cover - the undamped adhesive path conserves its energy and comes back
            raise ArithmeticError("the path turned back before it came down to x_s")
        return speed

    def _to_x_s(self, X, V, h):
        """Taylor steps in time from ``(X, V)`` (the first of length ``h``) through the maximum and down to
        ``x_s``: the speed there (a series), or None where the path turns back up before it gets there."""
        S, after = self.S, False
        for _ in range(10000):
            xs, vs = self._time_step(X, V, h)
            factor = self._accept([xs, vs], 3)
            if factor < 1:
                (xs, vs), h = self._shrunk([xs, vs], h, factor)
            X_end, V_end = S.add(*xs), S.add(*vs)
            after = after or V_end[0] < 0
            if after and X_end[0] <= self.x_s:
                return self._speed_at_x_s(xs, vs)
            if after and V_end[0] > 0:   # turned back up within the step: above x_s, or through it and back?
                lead = [S.mpf(c[0]) for c in xs][::-1]
                if min(mpmath.polyval(lead, mpmath.mpf(j) / 64) for j in range(65)) > S.mpf(self.x_s):
                    return None
                h //= 2   # it went down through x_s and came back within the step: a shorter one
                continue
            X, V, h = X_end, V_end, 2 * h
        raise ArithmeticError("the path did not come back within 10000 steps")

    def _speed_at_x_s(self, xs, vs):
        """The speed where the step's series come down to ``x_s``: the undamped path's time there (findroot on
        the numbers), then its shift with u, ``X(s) = x_s`` for a series ``s`` (Newton's method on the series)."""
        S = self.S
        lead, goal = [S.mpf(c[0]) for c in xs], S.mpf(self.x_s)
        s = S.const(S.of(mpmath.findroot(lambda s: mpmath.polyval(lead[::-1], s) - goal, (0, 1), solver="anderson")))
        dxs = [[n * p for p in c] for n, c in enumerate(xs)][1:]
        for _ in range(S.K + S.L + 2):
            s = S.sub(s, S.mul(S.sub(S.horner(xs, s), S.const(self.x_s)), S.inv(S.horner(dxs, s))))
        return S.horner(vs, s)

    def eps(self):
        """The series of eps in u, as mpf."""
        S = self.S
        P = self.z_phase(0, S.const(S.one), self.z_s, 1)
        V = self.time_phase(S.pow(P, Fraction(1, 2)))
        P = self.z_phase(self.z_s, S.mul(V, V), 0, -1)
        return [S.mpf(c) for c in S.pow(P, Fraction(1, 2))]


def adhesive_eps_coefficients(model, w, order, dps=30, power=0):
    r"""``[C_1(w), ..., C_order(w)]`` of ``eps = 1 - C_1 u + C_2 u^2 - ...`` with DMT's constant attraction (or the
    attraction ``w X^power``) at the adhesion group ``w`` (criterion xi), to about ``dps`` digits.

    The integration of the adhesive collision with every number a truncated power series in u (the module's
    docstring), so that the coefficients carry the integration's digits.  Where ``w`` is large the coefficients grow
    fast (``C_2`` changes sign at ``w = 0.766`` for the paper's law and is -52.6 at ``w = 2``): the series in u then
    holds on a short range, and next to the sticking velocity :mod:`derivation.stages.sticking` takes over.

    Parameters
    ----------
    model : derivation.model.Model
        A member ``(a, b)`` of the family (the damping enters through u).
    w : number
        The adhesion group ``f X / g^2``, at least 0 (mpmath numbers and strings are taken as they are).
    order : int
        The last power of u, 1 to ``MAX_ORDER``.
    dps : int
        Digits, 10 to 60.
    power : rational, optional
        The attraction ``F_a / m_eff = f delta^power`` in the scaled law ``X'' = -X^a - u X^b X' + w X^power``,
        ``w = f X^(power+1) / g^2``: 0 for DMT (the default), 1 for LIGGGHTS's ``sjkr2``, 3/4 for Kratos's JKR term
        (``jkr-kratos``); from 0 to the law's ``a`` (at ``a``, ``w < 1``).

    Returns
    -------
    list of mpmath.mpf
        ``C_1 ... C_order``, signed as the paper's (``eps = sum_n (-1)^n C_n u^n``, ``C_0 = 1``).

    Examples
    --------
    The linear law: ``C_1(w) = pi R^2/2 + w + R^2 asin(w/R)``, ``R^2 = 1 + w^2``
    (:func:`derivation.stages.closed_forms.adhesive_first_order_loss`):

    >>> from derivation.model import MODELS
    >>> C1, C2, C3 = adhesive_eps_coefficients(MODELS["linear"], "0.5", 3, dps=20)
    >>> with mpmath.workdps(20):
    ...     w = mpmath.mpf("0.5"); R2 = 1 + w * w
    ...     abs(C1 - (mpmath.pi * R2 / 2 + w + R2 * mpmath.asin(w / mpmath.sqrt(R2)))) < 1e-18
    True
    >>> [mpmath.nstr(c, 10) for c in (C1, C2, C3)]
    ['3.04305492', '1.560833005', '2.765197725']
    """
    _check_order(order, "order", MAX_ORDER)
    _check_order(dps, "dps", 60, 10)
    power = _check_power(power, model)
    with mpmath.workdps(dps + 10):
        w = _check_w(w, power, model)
        eps = _checked(model, w, order, dps, power=power)
    with mpmath.workdps(dps):
        return [+((-1) ** n * eps[n]) for n in range(1, order + 1)]


def _checked(model, w, order, dps, L=0, power=0):
    """eps's series, its digits confirmed by a second run with more fixed-point bits.

    The upper orders lose digits to cancellation in the series' arithmetic, and how many depends on w and the
    order (3 at order 16, 33 at order 24 for the paper's law at w = 0.5): the integration runs with
    ``16 + 3.33 (order + L)`` guard bits, then again with the guard doubled (the same truncation, other rounding)
    until two runs agree to ``10^-(dps+2)`` in every coefficient (relative, or absolute below 1: some coefficients
    are 0)."""
    guard = int(3.33 * (order + L)) + 16
    lower = _Collision(model, w, order, dps + 5, guard, L, power).eps()
    for _ in range(5):
        guard = 2 * guard
        upper = _Collision(model, w, order, dps + 5, guard, L, power).eps()
        if all(abs(x - y) <= mpmath.mpf(10) ** (-dps - 2) * max(1, abs(y)) for x, y in zip(lower, upper, strict=True)):
            return upper
        lower = upper
    raise ArithmeticError(f"the coefficients did not settle with {guard} guard bits")


def _check_order(value, name, hi, lo=1):
    if not (isinstance(value, int) and not isinstance(value, bool) and lo <= value <= hi):
        raise InputError(f"{name} must be an integer from {lo} to {hi}, got {value!r}", name=name)
    return value


def _check_power(power, model):
    try:
        p = Fraction(power)
    except (TypeError, ValueError):
        raise InputError(f"power must be a rational number, got {power!r}", name="power") from None
    if not 0 <= p <= Fraction(model.a) or p.denominator > 12:
        raise InputError(f"power must be a rational from 0 to the law's a = {model.a}, with a denominator of at most "
                         f"12, got {power!r}", name="power")
    return p


def _check_w(w, power=0, model=None):
    try:
        w = mpmath.mpf(w)
    except (TypeError, ValueError):
        raise InputError(f"w must be a number, got {w!r}", name="w") from None
    if not (w >= 0 and mpmath.isfinite(w)):
        raise InputError(f"w must be non-negative and finite (an attraction), got {mpmath.nstr(w, 8)}", name="w")
    if model is not None and power == Fraction(model.a) and not w < 1:
        raise InputError(f"w must be below 1 where the pull grows as the spring does (power = a): at "
                         f"{mpmath.nstr(w, 8)} it overcomes it and the spheres never turn back", name="w")
    return w


def adhesive_eps_double_series(model, order, order_w, w=0, dps=30, power=0):
    r"""``c[n][k]`` of eps in u and in the adhesion group: ``C_n(w_0 + d) = sum_k c[n][k] d^k`` with DMT's constant
    attraction (``eps = 1 + sum_n (-1)^n C_n u^n``, criterion xi), for ``0 <= n <= order`` and
    ``0 <= k <= order_w``, about ``w_0 = w`` (by default 0: large impact speeds, the attraction a small perturbation).

    The same integration as :func:`adhesive_eps_coefficients` with the offset ``d = w - w_0`` a second variable of
    the series.  Row 0 is ``[1, 0, 0, ...]`` (undamped, the attraction gives back what it takes); row 1 is the Taylor
    series of ``C_1(w)`` (:func:`derivation.stages.closed_forms.adhesive_loss_series`, by numerical differentiation
    of a quadrature); column 0 the law's coefficients at ``w_0``.  For the paper's law about 0, ``c[1][1] = 2``
    exactly (as for every law with ``b = a - 1``), ``c[2][1] = (6/5) C_1`` and ``c[2][2] = 0`` (to 30 digits).

    Parameters
    ----------
    model : derivation.model.Model
    order, order_w : int
        The last powers of u (1 to 12) and of ``w - w_0`` (1 to 8); the cost grows as the square of
        ``(order + 1)(order_w + 1)`` (about 3 s for 3 and 4 at 25 digits).
    w : number
        The point ``w_0 >= 0`` expanded about.
    dps : int
        Digits, 10 to 60 (relative, or absolute where a coefficient is below 1).
    power : rational, optional
        The attraction ``w X^power`` (:func:`adhesive_eps_coefficients`).

    Returns
    -------
    list of list of mpmath.mpf

    Examples
    --------
    The linear law: ``C_1 = pi/2 + 2 w + (pi/2) w^2 + ...``, ``C_2 = pi^2/8 + (pi/2) w + 0 w^2 + ...``:

    >>> from derivation.model import MODELS
    >>> c = adhesive_eps_double_series(MODELS["linear"], 2, 2, dps=20)
    >>> [[mpmath.nstr(x, 8) for x in row] for row in c]
    [['1.0', '0.0', '0.0'], ['1.5707963', '2.0', '1.5707963'], ['1.2337006', '1.5707963', '0.0']]
    """
    _check_order(order, "order", 12)
    _check_order(order_w, "order_w", 8)
    _check_order(dps, "dps", 60, 10)
    power = _check_power(power, model)
    with mpmath.workdps(dps + 10):
        w = _check_w(w, power, model)
        flat = _checked(model, w, order, dps, order_w, power)
    with mpmath.workdps(dps):
        rows = [[(-1) ** n * flat[n * (order_w + 1) + k] for k in range(order_w + 1)] for n in range(order + 1)]
        return [[+x if abs(x) > mpmath.mpf(10) ** (-dps) * 100 else mpmath.mpf(0) for x in row] for row in rows]


# ----------------------------------------------------------------------------------------------------------------
# JKR: eps in powers of the damping at a fixed impact speed


def jkr_units(contact):
    r"""The units of a JKR collision (:class:`derivation.adhesion.JKRContact`, per unit effective mass): the
    length ``L = a_0^2 / R`` (``a_0 = (2 pi w R^2 / E)^(1/3)`` the contact radius at the snap-in, ``w = 2 gamma``),
    the acceleration ``F_0 = E C^2 R / m`` (``C = sqrt(2 pi w / E)``), the time ``T = sqrt(L / F_0)`` and the speed
    ``V = L / T``.

    In them, with ``sigma = sqrt(a / a_0)``, the overlap is ``Delta = sigma^4 - sigma``, the force
    ``4 sigma^6/3 - 2 sigma^3``, and the collision is ``Delta'' = -(4/3 sigma^6 - 2 sigma^3) - beta sigma^(4b) Delta'``
    from ``sigma = 1`` (the snap-in: ``Delta = 0``, ``Delta' = G``) to ``sigma^3 = 3/4`` (the pull-off point,
    ``Delta = -sigma/4``).  The impact speed ``G = g / V`` and the damping group ``beta = c T L^b``
    (:func:`jkr_groups`) are all there is.

    Returns
    -------
    tuple of float
        ``(L, T, V)``.

    Examples
    --------
    >>> from derivation.adhesion import JKRContact
    >>> c = JKRContact(1e9, 1e-5, 0.05, 4e-12)
    >>> L, T, V = jkr_units(c)
    >>> round(-c.pull_off / L / (-(0.75 ** (1 / 3)) / 4), 12)         # the pull-off point in these units
    1.0
    """
    C = math.sqrt(4.0 * math.pi * contact.gamma / contact.E)
    s0 = (C * contact.R) ** (1.0 / 3.0)
    L = s0**4 / contact.R
    F0 = contact.E * C * C * contact.R / contact.mass
    T = math.sqrt(L / F0)
    return L, T, L / T


def jkr_groups(g, damping, stiffness, contact, model):
    """``(G, beta)``: the impact speed and the damping of a JKR collision in :func:`jkr_units` (the damping
    :func:`derivation.arbiter.adhesion.collide_jkr` applies, ``c (a^2/R)^b delta'``, ``c`` from the model's two
    parameters).

    Examples
    --------
    >>> from derivation.adhesion import JKRContact
    >>> from derivation.model import VISCOELASTIC
    >>> G, beta = jkr_groups(0.1, 0.0, 1e10, JKRContact(1e9, 1e-5, 0.05, 4e-12), VISCOELASTIC)
    >>> beta
    0.0
    """
    p0, p1 = model.parameters
    g = positive(g, "g")
    c = model.damping(nonnegative(damping, p0), positive(stiffness, p1))
    L, T, V = jkr_units(contact)
    return g / V, c * T * L ** float(model.b)


def jkr_elastic_group():
    r"""``G_0 = 2^(-1/3) sqrt(kappa) = 0.5722``: the impact speed (in :func:`jkr_units`) below which an undamped JKR
    collision sticks, ``G_0^2 = 2 (U(sigma_e) - U(1))`` with ``U(sigma) = 8 sigma^10/15 - 4 sigma^7/3 + sigma^4/2``
    the potential in these units, ``sigma_e^3 = 3/4`` (``kappa``: :func:`derivation.stages.sticking.jkr_kappa`;
    ``V^2 = 2^(5/3) (pi w)^(5/3) R^(4/3) E^(-2/3) / m``).

    Examples
    --------
    >>> from derivation.adhesion import JKRContact
    >>> from derivation.stages.sticking import jkr_elastic_sticking_velocity
    >>> c = JKRContact(1e9, 1e-5, 0.05, 4e-12)
    >>> round(jkr_elastic_group() * jkr_units(c)[2] / jkr_elastic_sticking_velocity(c), 10)
    1.0
    """
    return float(mpmath.sqrt(2 * (_jkr_potential(mpmath.cbrt(mpmath.mpf(3) / 4)) - _jkr_potential(1))))


def _jkr_potential(s):
    """The work of the scaled JKR force along the overlap ``s^4 - s``, up to a constant."""
    return 8 * s**10 / 15 - 4 * s**7 / 3 + s**4 / 2


class _JKRCollision(_Collision):
    """The scaled JKR collision (:func:`jkr_units`) at the impact speed ``G``, order ``K`` in ``beta``: a
    Taylor method in time on ``sigma`` (the overlap's and the force's polynomials in it, the division by
    ``d Delta / d sigma = 4 sigma^3 - 1``, which stays above 2 on the path) from the snap-in to the pull-off point,
    where the time's shift with ``beta`` is found as :meth:`_speed_at_x_s` finds it."""

    def __init__(self, model, G, K, dps, guard=0):
        self.b4 = 4 * Fraction(model.b)
        self.S = S = _Series(K, int((dps + 10) * 3.33) + 8 + guard)
        self.order = max(16, int(1.1 * dps) + 8)
        self.tol = 10.0 ** (-dps - 2)
        self.G = S.of(G)
        self.x_s = S.of(mpmath.cbrt(mpmath.mpf(3) / 4))   # the pull-off point's sigma

    def _time_step(self, X, V, h):
        S, N = self.S, self.order
        xs, vs = [X], [V]
        s2, s3, s6, d, k, kd, v2, q = [], [], [], [], [], [], [], []
        x_inv = S.inv(X)
        p_, q_ = self.b4.numerator, self.b4.denominator
        for n in range(N):
            s2.append(S.dot(xs[:n + 1], xs[n::-1]))
            s3.append(S.dot(s2[:n + 1], xs[n::-1]))
            s6.append(S.dot(s3[:n + 1], s3[n::-1]))
            d.append(S.sub(S.ratio(s3[n], 4), S.const(S.one)) if n == 0 else S.ratio(s3[n], 4))
            if not self.b4:
                k.append(S.const(S.one) if n == 0 else S.const(0))
            elif n == 0:
                k.append(S.pow(X, self.b4))
            else:   # (X^e)' = e X' X^e, as in _Collision._time_step
                weighted = [[x * ((p_ + q_) * j - q_ * n) for x in xs[j]] for j in range(1, n + 1)]
                k.append(S.mul([v // (q_ * n) for v in S.dot(weighted, k[n - 1::-1])], x_inv))
            kd.append(S.dot(k[:n + 1], d[n::-1]))
            kdv = S.dot(kd[:n + 1], vs[n::-1])
            v2.append(S.dot(vs[:n + 1], vs[n::-1]))
            s2v2 = S.dot(s2[:n + 1], v2[n::-1])
            numerator = S.sub(S.sub(S.ratio(s3[n], 2), S.ratio(s6[n], Fraction(4, 3))),
                              S.add(S.shift(kdv), S.ratio(s2v2, 12)))
            if n:
                numerator = S.sub(numerator, S.dot(d[1:n + 1], q[n - 1::-1]))
            if n == 0:
                d_inv = S.inv(d[0])
            q.append(S.mul(numerator, d_inv))
            xs.append([v // (n + 1) for v in S.scale(vs[n], h)])
            vs.append([v // (n + 1) for v in S.scale(q[n], h)])
        return xs, vs

    def eps(self):
        """The series of eps in beta, as mpf: ``-Delta'`` at the pull-off point (``2 sigma'`` there) over ``G``."""
        S = self.S
        V = S.const(self.G // 3)
        speed = self._to_x_s(S.const(S.one), V, (S.one << S.bits) // (8 * V[0]))
        if speed is None:
            raise InputError("G must exceed the elastic sticking speed jkr_elastic_group(): the undamped "
                             "collision turns back before the pull-off point", name="G")
        return [S.mpf(-2 * (v << S.bits) // self.G) for v in speed]


def jkr_eps_coefficients(G, order, model, dps=30):
    r"""``[e_0, e_1, ..., e_order]`` of a JKR collision's ``eps = e_0 + e_1 beta + e_2 beta^2 + ...`` in the
    damping group ``beta`` at the impact speed ``G`` (both in :func:`jkr_units`; :func:`jkr_groups` from a
    contact), to about ``dps`` digits.

    The collision is integrated in time with every number a truncated series in ``beta`` (as
    :func:`adhesive_eps_coefficients` does in u), from the snap-in to the pull-off point; its rounding is confirmed
    by a second run with more bits.  ``e_0 = sqrt(1 - (G_0/G)^2)`` (:func:`jkr_elastic_group`, JKR's elastic
    loss), ``e_1`` is :func:`derivation.stages.sticking.jkr_eps_first_order`'s slope (a quadrature along the
    undamped path): the tests check these two to 1e-19 and 1e-13, the higher ones by the partial sums against the
    direct integration (to its 1e-9) and through the same integrator, which gives the exact coefficients of the
    laws without adhesion to 25 digits.  The series holds up to the damping at which the spheres stick at ``G``.

    Parameters
    ----------
    G : number
        The impact speed over :func:`jkr_units`'s ``V``, above :func:`jkr_elastic_group` (0.5722): below it the
        spheres stick without damping.
    order : int
        The last power of beta, 1 to 16.
    model : derivation.model.Model
        Gives the damping's exponent ``b`` (``c (a^2/R)^b delta'``).
    dps : int
        Digits, 10 to 60.

    Returns
    -------
    list of mpmath.mpf

    Examples
    --------
    >>> from derivation.model import VISCOELASTIC
    >>> e = jkr_eps_coefficients(3, 2, VISCOELASTIC, dps=15)
    >>> abs(e[0] - mpmath.sqrt(1 - (jkr_elastic_group() / 3) ** 2)) < 1e-14
    True
    >>> [mpmath.nstr(x, 8) for x in e]
    ['0.98164081', '-2.4098791', '1.9515749']
    """
    _check_order(order, "order", 16)
    _check_order(dps, "dps", 60, 10)
    try:
        G = mpmath.mpf(G)
    except (TypeError, ValueError):
        raise InputError(f"G must be a number, got {G!r}", name="G") from None
    G0 = jkr_elastic_group()
    if not (mpmath.isfinite(G) and G > G0 * (1 + 1e-6)):
        raise InputError(f"G must be finite and above the elastic sticking speed {G0:.6g} (below it the undamped "
                         f"JKR collision sticks), got {mpmath.nstr(G, 8)}", name="G")
    with mpmath.workdps(dps + 10):
        guard = int(3.33 * order) + 16
        lower = _JKRCollision(model, G, order, dps + 5, guard).eps()
        for _ in range(5):
            guard = 2 * guard
            upper = _JKRCollision(model, G, order, dps + 5, guard).eps()
            if all(abs(x - y) <= mpmath.mpf(10) ** (-dps - 2) * max(1, abs(y)) for x, y in zip(lower, upper,
                                                                                            strict=True)):
                break
            lower = upper
        else:
            raise ArithmeticError(f"the coefficients did not settle with {guard} guard bits")
    with mpmath.workdps(dps):
        return [+x for x in upper]
