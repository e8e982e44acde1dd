"""The approximants as values: the pieces a module evaluates and the closed forms it takes instead.

:class:`Piece` and :class:`Approximant` are what :func:`derivation.codegen.approximation.build` makes and
:mod:`derivation.codegen.store` reads back from the shipped data; :func:`evaluate_tail` is the runtime's
evaluator of one strong-damping piece (:mod:`derivation.codegen.tails` fits them) and :func:`closed_eps` the exact
fast path of a law with a closed form.  Nothing here computes an approximant: this module is what evaluating one
needs, so that the shipped modules load without the code that builds them.

Examples
--------
>>> p = Piece(0.0, 1.0, (1.0, 0.0), (1.0,), "economized series")
>>> p.num, p.kind
((1.0, 0.0), 'economized series')
>>> evaluate_tail((1.0, 2.0, "const", (), (0.25,)), 1.5)
0.25
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..model import VISCOELASTIC
from ..stages.strong_damping import regime

__all__ = ["Piece", "Approximant", "evaluate_tail", "closed_eps", "clenshaw"]


@dataclass(frozen=True)
class Piece:
    """``u`` in ``[lo, hi]``: ``num(u) / den(u)`` (``den = (1,)`` for a polynomial).

    Coefficients are floats, highest power first (``numpy.polyval`` order).
    """
    lo: float
    hi: float
    num: tuple
    den: tuple
    kind: str  # "economized series" or "pade [m/m]"


@dataclass(frozen=True)
class Approximant:
    """Pieces for ``eps(u)`` and ``f(u)`` plus what produced them.

    ``power`` is the exponent of the variable the pieces are polynomials in:
    ``x = u`` (1.0) for the criterion ``xi``, ``x = u^(1/2)`` (0.5) for ``force``,
    whose series has half-integer powers.  ``lo`` and ``hi`` of a piece are in u.
    """
    u_max: float
    terms: int
    digits: int
    tol: float
    eps: tuple
    duration: tuple
    theta_c0: float
    C: tuple
    T: tuple
    criterion: str = "xi"
    power: float = 1.0
    model: object = VISCOELASTIC
    duration_power: float = None
    #: the strong-damping pieces beyond ``u_max`` (:mod:`derivation.codegen.tails`), and their fit error
    eps_tail: tuple = ()
    duration_tail: tuple = ()
    tail_error: float = float("nan")

    @property
    def power_of(self):
        """``{"eps": ..., "duration": ...}``: the variable of each quantity's pieces is ``u`` to this power."""
        return {"eps": self.power, "duration": self.power if self.duration_power is None else self.duration_power}

    def evaluate(self, which, u):
        """Evaluate ``"eps"`` or ``"duration"`` at ``u`` (floats, numpy)."""
        pieces = self.eps if which == "eps" else self.duration
        power = self.power_of["eps" if which == "eps" else "duration"]
        u = np.asarray(u, dtype=float)
        out = np.empty_like(u)
        for p in pieces:
            mask = (u >= p.lo) & (u <= p.hi)
            x = u[mask] ** power
            out[mask] = np.polyval(p.num, x) / np.polyval(p.den, x)
        tail = self.eps_tail if which == "eps" else self.duration_tail
        beyond = u > self.u_max
        if tail and beyond.any():
            out[beyond] = [next(evaluate_tail(p, x) for p in tail if p[0] < x <= p[1]) for x in u[beyond]]
        return out


def closed_eps(model, criterion):
    """``(kind, params)`` of the exact fast path of a module's eps where the law has a closed form, else None.

    ``"scale-free"`` (a = 1 + 2b, criterion xi: ``exp(-pi v/sqrt(4 - v^2))``, ``v = u/params[0]``),
    ``"oscillator-force"`` (a = 1 + 2b, criterion force: ``exp(-v t*/2)``) and ``"equal-exponents"`` (a = b, both
    criteria: ``u eps = q`` with ``(1 - q) e^q = (1 + u) e^(-u)``, Newton's method); the runtimes evaluate them
    for every u instead of the pieces (:func:`derivation.stages.strong_damping.eps_closed_form`).

    Examples
    --------
    >>> from derivation.model import model_from
    >>> closed_eps(model_from("tsuji"), "force"), closed_eps(model_from("viscoelastic"), "xi")
    (('oscillator-force', (1.118033988749895,)), None)
    """
    if model.a == model.b:
        return ("equal-exponents", ())
    if regime(model) != "scale-free":
        return None
    s = math.sqrt(1 + float(model.b))
    return ("scale-free", (s,)) if criterion == "xi" else ("oscillator-force", (s,))


def clenshaw(c, z):
    """The Chebyshev series ``sum_k c[k] T_k(z)`` at ``z`` (Clenshaw's recurrence)."""
    b1 = b2 = 0.0
    for a in c[:0:-1]:
        b1, b2 = 2 * z * b1 - b2 + a, b1
    return z * b1 - b2 + c[0]

def _exp(x):
    # exp that overflows to infinity, as numpy's and C's do (a near-critical duration beyond 1e308)
    try:
        return math.exp(x)
    except OverflowError:
        return math.inf

def evaluate_tail(piece, u):
    """One strong-damping piece at the float ``u`` (the runtime's evaluator, in plain Python)."""
    lo, hi, kind, params, coeffs = piece
    if kind == "const":
        return coeffs[0]
    if kind == "scale-free":  # the linear oscillator at v = u / sqrt(1 + b), criterion xi
        v = u / params[0]
        return _exp(-math.pi * v / math.sqrt(4 - v * v)) if v < 2 else 0.0
    if kind == "oscillator":  # the linear law's duration factor 1 / w, criterion xi; infinite past v = 2
        v = u / params[0]
        return 1 / math.sqrt((1 - v / 2) * (1 + v / 2)) if v < 2 else math.inf
    if kind == "cheb-log":
        t_lo, t_hi = params
        z = (2 * math.log(u) - t_lo - t_hi) / (t_hi - t_lo)
        return _exp(clenshaw(coeffs, z))
    if kind == "cheb-crit":
        y_lo, y_hi, u_c, u_c_lo = params
        z = (2 * math.log((u_c - u) + u_c_lo) - y_lo - y_hi) / (y_hi - y_lo)
        return _exp(clenshaw(coeffs, z))
    if kind == "crit-power":
        d = (params[0] - u) + params[1]
        if d <= 0:  # at u_c itself
            return 0.0 if coeffs[1] > 0 else math.inf
        return _exp(coeffs[0] + coeffs[1] * math.log(d))
    if kind == "crit-log":
        d = (params[0] - u) + params[1]
        return coeffs[0] + coeffs[1] * math.log(d) if d > 0 else math.inf
    if kind == "power":
        return _exp(coeffs[0] + coeffs[1] * math.log(u))
    if kind == "power-log":
        return _exp(coeffs[0] + coeffs[1] * math.log(u)) * math.log(u)
    raise ValueError(f"unknown piece kind {kind!r}")  # pragma: no cover
