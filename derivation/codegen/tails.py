r"""The strong-damping pieces of the generated modules: eps and the duration factor beyond the series' range.

Past ``u_max`` of the series pieces (:mod:`derivation.codegen.approximation`) a module continues with pieces built
from direct integration (:func:`derivation.arbiter.integration.collide`, in physical units; for the scale-free laws
and a = b from their closed forms, :func:`derivation.stages.strong_damping.collision_closed`), in the variables in
which :mod:`derivation.stages.strong_damping` shows the quantities to be smooth:

* ``"cheb-log"``: ``ln(value)`` as a Chebyshev series in ``t = ln u`` on ``[lo, hi]`` (doubling intervals of u,
  the degree the smallest whose interpolant meets the tolerance at the midpoints between the nodes);
* ``"cheb-crit"``: near a critical damping u_c (criterion xi), ``ln(value)`` in ``y = ln(u_c - u)``: eps vanishes
  there as a power of ``u_c - u`` (trapping laws) and the duration diverges as a power or a logarithm of it;
* ``"power"``: beyond the last integrated u (:data:`U_FAR`), ``value = exp(c0 + c1 ln u)``, the asymptotic power
  law with the exponent derived exactly (:func:`derivation.stages.strong_damping.eps_exponent`) and ``c0`` matched
  to the last piece; below ``u_c - u = H_MIN u_c`` the same in ``ln(u_c - u)`` (``"crit-power"``), its slope that
  of the last near-critical piece;
* ``"crit-log"``: the trapping laws' duration below ``H_MIN``, ``c0 + c1 ln(u_c - u)`` (it diverges logarithmically);
* ``"const"``: past u_c, eps = 0 and the duration infinite (CONVENTIONS.md, "Strong damping");
* ``"scale-free"``: for a = 1 + 2b, eps in closed form (the linear oscillator at ``u / sqrt(1 + b)``), exact;
* ``"oscillator"``: the linear law's duration factor ``1 / sqrt(1 - u^2/4)`` (criterion xi), exact.

A piece is ``(lo, hi, kind, params, coeffs)``; the runtime evaluates them (:mod:`derivation.codegen.runtime`).
"""

from __future__ import annotations

import math

import mpmath
import numpy as np

from ..arbiter.critical import critical_damping_digits, critical_damping_parts
from ..arbiter.integration import collide
from ..arbiter.strong_damping import critical_damping
from ..arbiter.taylor import collide_taylor
from ..progress import bar
from ..stages.strong_damping import collision_closed, duration_exponent, eps_exponent, has_closed_collision, regime
from .pieces import clenshaw, closed_eps, evaluate_tail

__all__ = ["tails", "evaluate_tail", "closed_eps", "U_FAR", "H_MIN", "H_MIN_TRAPPING"]

#: The largest u the strong-damping pieces are integrated to; beyond it the asymptotic power law.
U_FAR = 1000.0
#: Near a critical damping: the near-critical pieces reach down to ``u_c - u = H_MIN u_c`` (the laws with closed
#: forms; the trapping laws down to :data:`H_MIN_TRAPPING`).
H_MIN = 1e-7
#: The trapping laws' near-critical pieces reach down to ``u_c - u = H_MIN_TRAPPING u_c``: their references there
#: are high-precision integrations (:func:`derivation.arbiter.taylor.collide_taylor`), and below it the linear
#: vanishing of eps continued in ``ln(u_c - u)`` is off by a power of ``u_c - u`` (``~ eps^(a-1)``: 1e-6 for
#: hertz-dashpot), under what a double u fixes there (1e-16/h).
H_MIN_TRAPPING = 1e-12
#: Where the near-critical variable takes over: ``u_c - u <= H_CRIT u_c``.
H_CRIT = 0.05
_MAX_DEGREE = 40



def _reference(model, g=1.0, k=1.0):
    # eps and the duration factor t / (Theta_c0 unit): from the closed forms where the law has them (the scale-free
    # laws and a = b: exact at every u, where the integration near a critical damping is not, 4e-10 of the
    # duration at u_c - u = 1e-4 u_c), else by direct integration in physical units
    unit = model.time_unit(g, k)

    def ref(u, theta_c0, criterion):
        closed = collision_closed(model, u, criterion)
        if closed is not None:
            return float(closed[0]), float(closed[1] / theta_c0)
        eps, t, _ = collide(g, model.damping_for(u, g, k), k, rtol=100 * np.finfo(float).eps, criterion=criterion, model=model)
        return eps, t / (theta_c0 * unit)
    return ref



def _fit(values_at, lo, hi, tol, what):
    """Chebyshev coefficients of ``values_at(x)`` on ``[lo, hi]`` (x the piece's variable), the lowest degree
    whose interpolant meets ``tol`` (absolute, on the log of the value) at the points between the nodes."""
    cache = {}

    def f(x):
        if x not in cache:
            cache[x] = values_at(x)
        return cache[x]

    best = None
    for n in (8, 12, 16, 20, 24, 32, _MAX_DEGREE):
        nodes = [math.cos(math.pi * (j + 0.5) / (n + 1)) for j in range(n + 1)]
        xs = [0.5 * (hi + lo) + 0.5 * (hi - lo) * z for z in nodes]
        vals = [f(x) for x in xs]
        coeffs = np.polynomial.chebyshev.chebfit(nodes, [v[what] for v in vals], n)
        mids = [math.cos(math.pi * (j + 1) / (n + 1)) for j in range(n)]
        err = max(abs(clenshaw(coeffs, z) - f(0.5 * (hi + lo) + 0.5 * (hi - lo) * z)[what]) for z in mids)
        if err < tol:
            return tuple(float(c) for c in coeffs), err
        if best is None or err < best[1]:
            best = (tuple(float(c) for c in coeffs), err)
    # the reference itself is not better than this here (the strongly damped force criterion's separation time
    # is ill-conditioned: the path crosses the force-free line at a grazing angle); the error is reported
    return best


def tails(model, criterion, u_lo, theta_c0, tol=(1e-13, 6e-13)):
    """The strong-damping pieces of ``eps`` and of the duration factor for ``u > u_lo``.

    Returns ``(eps_pieces, duration_pieces, worst)``, ``worst`` the largest interpolation error found (on the
    logs).  ``tol``: the interpolation tolerance on ``ln eps`` and on ``ln f``, above the noise of the direct
    integration (about 1e-15 in ``ln eps``, 2e-13 in ``ln f``).  Every piece's values come from direct integration; see the module docstring for the kinds.
    """
    ref = _reference(model)
    u_c = critical_damping(model, criterion)
    kind = regime(model)
    values = {}

    def at_u(u):
        if u not in values:
            e, f = ref(u, theta_c0, criterion)
            values[u] = (math.log(e), math.log(f))
        return values[u]

    eps_pieces, dur_pieces, worst = [], [], 0.0
    top = U_FAR if u_c is None else u_c * (1 - H_CRIT)
    edges = [u_lo]
    while edges[-1] < top:
        edges.append(min(2 * edges[-1], top))
    if len(edges) > 2 and top - edges[-2] < 0.25 * (edges[-2] - edges[-3]):  # no sliver at the end
        edges.pop(-2)
    spans = list(zip(edges, edges[1:], strict=False))
    for lo, hi in bar(spans, desc=f"strong damping, {model.name} ({criterion})"):
        t_lo, t_hi = math.log(lo), math.log(hi)
        for what, out in ((0, eps_pieces), (1, dur_pieces)):
            if what == 0 and kind == "scale-free" and criterion == "xi":
                continue
            coeffs, err = _fit(lambda t: at_u(math.exp(t)), t_lo, t_hi, tol[what], what)
            worst = max(worst, err)
            out.append((lo, hi, "cheb-log", (t_lo, t_hi), coeffs))
    if u_c is None:
        # the asymptotic power laws, continuous with the last piece at U_FAR
        p = float(eps_exponent(model, criterion))
        r, log = duration_exponent(model, criterion)
        le, lf = at_u(U_FAR)
        eps_pieces.append((U_FAR, math.inf, "power", (0.0, 1.0), (le + p * math.log(U_FAR), -p)))
        if log:  # f ~ D u^r ln u: ln f = ln D + r ln u + ln ln u, matched at U_FAR
            dur_pieces.append((U_FAR, math.inf, "power-log", (0.0, 1.0),
                               (lf - float(r) * math.log(U_FAR) - math.log(math.log(U_FAR)), float(r))))
        else:
            dur_pieces.append((U_FAR, math.inf, "power", (0.0, 1.0), (lf - float(r) * math.log(U_FAR), float(r))))
        return tuple(eps_pieces), tuple(dur_pieces), worst
    # near the critical damping (a scale-free law with its closed form, or a trapping law): y = ln(u_c - u) from
    # ln(H_CRIT u_c) down a decade at a time to ln(H_MIN u_c), the trapping laws' to ln(H_MIN_TRAPPING u_c); the
    # references at u = u_c - e^y exactly (mpmath): the closed forms, or high-precision integration (in double
    # precision eps there is only as good as rtol / h: 2e-4 off at h = 1e-7 for hertz-dashpot); u_c as hi + lo for
    # the modules, which compute u_c - u as (hi - u) + lo
    parts = critical_damping_parts(model)
    hi_c, lo_c = parts if parts is not None else (u_c, 0.0)
    closed_law = has_closed_collision(model)
    u_c_exact = critical_damping_digits(model, 40)
    h_min = H_MIN_TRAPPING if kind == "trapping" else H_MIN
    h = H_CRIT
    while h / 10 >= h_min * (1 - 1e-9):
        h /= 10
    y_hi, y_lo = math.log(H_CRIT * u_c), math.log(h * u_c)
    cuts = np.linspace(y_hi, y_lo, max(2, round(math.log10(H_CRIT / h)) + 1))
    near = {}

    def at_y(y):
        if y not in near:
            with mpmath.workdps(40):
                u = u_c_exact - mpmath.exp(y)
                e, theta = collision_closed(model, u, criterion, dps=30) if closed_law else collide_taylor(model, u, 30)
                # logs in mpmath: the duration outgrows double precision (e^900 at u_c - u = 1e-7 u_c for Tsuji)
                near[y] = (float(mpmath.log(e)) if e > 0 else -math.inf, float(mpmath.log(theta / theta_c0)))
        return near[y]

    for y1, y0 in zip(cuts, cuts[1:], strict=False):
        lo, hi = u_c - math.exp(y1), u_c - math.exp(y0)
        for what, out in ((0, eps_pieces), (1, dur_pieces)):
            if what == 0 and kind == "scale-free":
                continue
            coeffs, err = _fit(at_y, float(y0), float(y1), tol[what], what)
            worst = max(worst, err)
            out.append((lo, hi, "cheb-crit", (float(y0), float(y1), hi_c, lo_c), coeffs))
    # below H_MIN: continue each near-critical piece's last slope in y (eps -> 0, duration -> infinity)
    for what, out in ((0, eps_pieces), (1, dur_pieces)):
        if what == 0 and kind == "scale-free":
            continue
        h = 1e-4 * (cuts[-2] - cuts[-1])
        if what == 1 and kind == "trapping":
            # the trapping laws' duration diverges as ln(1 / (u_c - u)) (the time spent passing the origin's saddle,
            # 2.04 per decade for hertz-dashpot), not as a power: f = c0 + c1 y, continuous with the last piece
            f0, f1 = math.exp(at_y(y_lo)[1]), math.exp(at_y(y_lo + h)[1])
            slope = (f1 - f0) / h
            out.append((u_c - math.exp(y_lo), u_c, "crit-log", (hi_c, lo_c), (f0 - slope * y_lo, slope)))
        else:
            slope = (at_y(y_lo + h)[what] - at_y(y_lo)[what]) / h
            out.append((u_c - math.exp(y_lo), u_c, "crit-power", (hi_c, lo_c),
                        (at_y(y_lo)[what] - slope * y_lo, slope)))
        out.append((u_c, math.inf, "const", (), (0.0 if what == 0 else math.inf,)))
    if kind == "scale-free":
        s = math.sqrt(1 + float(model.b))
        eps_pieces[:] = [(u_lo, math.inf, "scale-free", (s, 0.0), ())]
        if model.b == 0:  # the linear law's duration, pi / w of pi: f = 1 / sqrt(1 - v^2/4), exact at every u
            dur_pieces[:] = [(u_lo, math.inf, "oscillator", (s,), ())]
    return tuple(eps_pieces), tuple(dur_pieces), worst
