"""The shipped modules next to a critical damping: hertz-dashpot against the high-precision Taylor integrator,
Tsuji and the linear law against their closed forms.

With ``h = 1 - u/u_c`` eps vanishes linearly in h (:mod:`derivation.stages.strong_damping`) and the duration
grows as ``ln(1/h)``: the condition numbers ``|d ln eps / d ln u|`` and ``|d ln t / d ln u|`` are about ``1/h``
and below it, so a double u fixes eps and the duration to about ``1e-16/h`` (docs/guides/strong-damping.md).
Each module must stay within ``max(1e-12, 10 * 1e-16 / h)`` of the collision at the exact double u, down to
``h = 1e-8``.  The reference is the fixed-point Taylor integrator (:func:`derivation.arbiter.taylor.collide_taylor`, 30 digits)
at the exact double u, between the u the near-critical pieces were fitted at; that integrator is checked in turn
against mpmath's odefun at h = 1e-8 (``tests/arbiter/test_taylor.py``), closed forms and scipy.
"""

import mpmath
import pytest

from derivation.arbiter.critical import critical_damping_digits
from derivation.arbiter.taylor import collide_taylor
from derivation.codegen import model_module
from derivation.model import model_from
from derivation.stages.strong_damping import collision_closed


@pytest.mark.parametrize("h", ["1e-3", "1e-5", "3e-7", "1e-8"])
def test_hertz_dashpot_next_to_its_critical_damping_s(h):
    model = model_from("hertz-dashpot")
    module = model_module(model)
    with mpmath.workdps(40):
        u = float(critical_damping_digits(model, 35) * (1 - mpmath.mpf(h)))
        eps, tau = collide_taylor(model, mpmath.mpf(u), 30)
        tau_0 = collide_taylor(model, 0, 30)[1]
        bound = max(1e-12, 10 * 1e-16 / float(h))
        assert abs(module.epsilon_u(u) / eps - 1) < bound
        assert abs(module.collision_time_u(u) / (tau / tau_0) - 1) < bound


@pytest.mark.parametrize("name", ["tsuji", "linear"])
@pytest.mark.parametrize("h", ["1e-3", "1e-4", "1e-5"])
def test_scale_free_laws_next_to_their_critical_damping(name, h):
    # eps = exp(-pi v / sqrt(4 - v^2)), v = u / sqrt(1 + b): kappa = 4 pi v / (4 - v^2)^(3/2), about 1.1 h^(-3/2)
    model = model_from(name)
    module = model_module(model)
    with mpmath.workdps(40):
        u = float(critical_damping_digits(model, 35) * (1 - mpmath.mpf(h)))
        eps, theta = collision_closed(model, mpmath.mpf(u), "xi", dps=30)
        theta_0 = collision_closed(model, mpmath.mpf(0), "xi", dps=30)[1]
        v = mpmath.mpf(u) / mpmath.sqrt(1 + mpmath.mpf(model.b.numerator) / model.b.denominator)
        kappa = float(4 * mpmath.pi * v / (4 - v * v) ** 1.5)
        bound = max(1e-12, 10 * kappa * 1e-16)
        assert abs(module.epsilon_u(u) / eps - 1) < bound
        assert abs(module.collision_time_u(u) / (theta / theta_0) - 1) < bound
