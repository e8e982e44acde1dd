"""The shipped module of a trapping law next to its critical damping, against mpmath's odefun.

With ``h = 1 - u/u_c`` eps vanishes linearly in h (:mod:`derivation.stages.strong_damping`) and the duration
grows as ``ln(1/h)``: the condition numbers ``|d ln eps / d ln u|`` and ``|d ln t / d ln u|`` are about ``1/h``
and below it, so a double u fixes eps and the duration to about ``1e-16/h`` (docs/guides/strong-damping.md).
Each module must stay within ``max(1e-12, 10 * 1e-16 / h)`` of the collision at the exact double u, down to
``h = 1e-8``.  The reference is mpmath's Taylor integrator through the phases of the direct integration
(:func:`derivation.arbiter.integration.collide_scaled_mp`, 25 digits, confirmed at 33), not the fixed-point
integrator the near-critical pieces were built from.
"""

import mpmath
import pytest

from derivation.arbiter.critical import critical_damping_digits
from derivation.arbiter.integration import collide_scaled_mp
from derivation.codegen import model_module
from derivation.model import model_from


@pytest.mark.slow
@pytest.mark.parametrize("h", ["1e-3", "1e-5", "3e-7", "1e-8"])
def test_hertz_dashpot_next_to_its_critical_damping_s(h):
    model = model_from("hertz-dashpot")
    module = model_module(model)
    with mpmath.workdps(40):
        u = float(critical_damping_digits(model, 35) * (1 - mpmath.mpf(h)))
        eps, tau = collide_scaled_mp(mpmath.mpf(u), 25, "xi", model)
        tau_0 = collide_scaled_mp(0, 25, "xi", model)[1]
        bound = max(1e-12, 10 * 1e-16 / float(h))
        assert abs(module.epsilon_u(u) / eps - 1) < bound
        assert abs(module.collision_time_u(u) / (tau / tau_0) - 1) < bound
