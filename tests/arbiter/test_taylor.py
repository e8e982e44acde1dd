"""The fixed-point Taylor integrator of the scaled law against closed forms and against mpmath's odefun."""

import mpmath
import pytest

from derivation.arbiter.integration import outward_state_mp
from derivation.arbiter.taylor import speeds_on_the_way_out
from derivation.model import model_from


@pytest.mark.parametrize("u", ["0", "0.7", "1.9"])
def test_damped_linear_spring_against_its_closed_form(u):
    # X'' + u X' + X = 0, X(0) = 0, X'(0) = 1: X = exp(-u t/2) sin(w t)/w with w = sqrt(1 - u^2/4); the time of
    # X = x on the way out by root finding on the closed form, X' there from its derivative
    with mpmath.workdps(45):
        damping = mpmath.mpf(u)
        w = mpmath.sqrt(1 - damping**2 / 4)
        X = lambda t: mpmath.exp(-damping * t / 2) * mpmath.sin(w * t) / w  # noqa: E731
        V = lambda t: mpmath.exp(-damping * t / 2) * (mpmath.cos(w * t) - damping / (2 * w) * mpmath.sin(w * t))  # noqa: E731
        t_max = mpmath.atan(2 * w / damping) / w if damping else mpmath.pi / 2
        targets = [X(t_max) / 3, X(t_max) / 30]
        expected = [V(mpmath.findroot(lambda t, x=x: X(t) - x, (t_max, mpmath.pi / w), solver="anderson"))
                    for x in targets]
        got = speeds_on_the_way_out(model_from("linear"), damping, targets, dps=35)
        for g, e in zip(got, expected, strict=True):
            assert abs(g - e) < mpmath.mpf(10) ** -33 * abs(e)


def test_hertz_dashpot_against_odefun():
    # a fractional power (z = sqrt(X) in the first phase) against mpmath's Taylor integrator through the phases
    model = model_from("hertz-dashpot")
    with mpmath.workdps(20):
        got = speeds_on_the_way_out(model, "1.1", ["0.001"], dps=20)[0]
        other = outward_state_mp("1.1", "0.001", 18, model)
        assert abs(got - other) < mpmath.mpf(10) ** -16 * abs(other)


@pytest.mark.parametrize("u", ["0", "0.5", "1.99"])
def test_a_whole_collision_of_the_damped_linear_spring(u):
    # eps = exp(-u pi / (2 w)) and tau = pi / w, w = sqrt(1 - u^2/4), through all three phases (1.99: next to u_c)
    from derivation.arbiter.taylor import collide_taylor

    with mpmath.workdps(40):
        damping = mpmath.mpf(u)
        w = mpmath.sqrt(1 - damping**2 / 4)
        eps, tau = collide_taylor(model_from("linear"), damping, dps=32)
        assert abs(eps / mpmath.exp(-damping * mpmath.pi / (2 * w)) - 1) < mpmath.mpf(10) ** -29
        assert abs(tau * w / mpmath.pi - 1) < mpmath.mpf(10) ** -29


@pytest.mark.slow
def test_a_whole_collision_of_a_fractional_law_against_odefun_s():
    from derivation.arbiter.integration import collide_scaled_mp
    from derivation.arbiter.taylor import collide_taylor

    model = model_from("a=5/2,b=1/3")  # m = 6: z = X^(1/6) at both ends
    with mpmath.workdps(25):
        got = collide_taylor(model, "0.9", dps=25)
        other = collide_scaled_mp("0.9", 17, "xi", model)   # 17 digits: beyond double precision, 7 s (14 s at 20)
        for g, o in zip(got, other, strict=True):
            assert abs(g / o - 1) < mpmath.mpf(10) ** -15


@pytest.mark.slow
def test_next_to_the_critical_damping_against_odefun_s():
    # h = 1 - u/u_c = 1e-8 for hertz-dashpot, where eps is 1e-8 and the path creeps into X = 0: the reference of
    # tests/codegen/test_near_critical.py, checked here by mpmath's odefun through the phases
    from derivation.arbiter.critical import critical_damping_digits
    from derivation.arbiter.integration import collide_scaled_mp
    from derivation.arbiter.taylor import collide_taylor

    model = model_from("hertz-dashpot")
    with mpmath.workdps(30):
        u = critical_damping_digits(model, 25) * (1 - mpmath.mpf("1e-8"))
        got = collide_taylor(model, u, dps=25)
        other = collide_scaled_mp(u, 12, "xi", model)  # the modules' bound there is 1e-7
        for g, o in zip(got, other, strict=True):
            assert abs(g / o - 1) < mpmath.mpf(10) ** -10


@pytest.mark.parametrize("name, g, c, k", [("viscoelastic", 1.0, 1.1725820536552238e-06, 6.3e11),
                                           ("hertz-dashpot", 0.5, 3000.0, 1e9), ("linear", 1.0, 50.0, 1e5)])
def test_physical_units_against_scipy(name, g, c, k):
    # calibrate's check (the Taylor series in the units of the undamped collision) against scipy's DOP853 in
    # the user's units: two integrators, two unit systems
    from derivation.arbiter.integration import collide
    from derivation.arbiter.taylor import collide_units

    model = model_from(name)
    eps, t = collide_units(g, c, k, model)
    eps_d, t_d, _ = collide(g, c, k, model=model)
    assert abs(float(eps) / eps_d - 1) < 2e-13 and abs(float(t) / t_d - 1) < 2e-13
