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
>>> from derivation.model import model_from
>>> round(critical_damping(model_from("hertz-dashpot")), 10)
1.1279881355
>>> critical_damping(model_from("viscoelastic")) is None, round(critical_damping(model_from("linear")), 12)
(True, 2.0)
"""

from __future__ import annotations

import functools
from fractions import Fraction

from ..model import entry, member
from ..stages.strong_damping import critical_damping_exact, regime

__all__ = ["critical_damping", "returns", "known_digits"]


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


def known_digits(model):
    """u_c of a named trapping law to 30 digits as its registry entry stores it
    (:attr:`derivation.model.Entry.critical_digits`; the double-precision bisection of :func:`critical_damping`
    agrees to its 13 digits, and the test suite shoots again with :func:`derivation.arbiter.critical.critical_damping_mp`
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


def critical_damping(model, criterion="xi"):
    """u_c beyond which the spheres never return to X = 0 (criterion xi), as a float; None where there is none.

    Scale-free laws: ``2 sqrt(1 + b)`` exactly; trapping laws: by bisection on :func:`returns` (about 12 digits);
    escaping laws and the criterion force: None (eps > 0 for every u).
    """
    if criterion == "force":
        return None
    kind = regime(model)
    if kind == "scale-free":
        return float(critical_damping_exact(model))
    if kind == "escaping":
        return None
    return _critical(str(Fraction(model.a)), str(Fraction(model.b)))
