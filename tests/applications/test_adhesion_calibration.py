"""The adhesive calibration against the linear law's closed-form solution (a second route: no integration)."""

import mpmath
import pytest

from derivation.applications.adhesion import calibrate_dmt, calibrate_dmt_from_sticking
from derivation.arbiter.adhesion import sticking_velocity
from derivation.model import model_from
from tests.arbiter.test_adhesion import _linear_exact

LINEAR = model_from("linear")


def _exact_sticking(c, k, f):
    # xi = f/k + exp(-c t/2) (p cos w t + q sin w t), xi' = exp(-c t/2) (A cos w t + B sin w t): the spheres stick
    # when the minimum after the maximum (the second zero of xi') stays above 0; g_s is where it touches 0
    with mpmath.workdps(30):
        c, k, f = map(mpmath.mpf, (c, k, f))
        w = mpmath.sqrt(k - c * c / 4)

        def minimum(g):
            p, q = -f / k, (g - c * f / (2 * k)) / w
            A, B = q * w - c * p / 2, -p * w - c * q / 2
            t1 = mpmath.atan2(-A, B) / w          # a zero of A cos w t + B sin w t; the first positive one is the maximum
            while t1 <= 0:
                t1 += mpmath.pi / w
            t2 = t1 + mpmath.pi / w               # the next: the minimum
            return f / k + mpmath.exp(-c * t2 / 2) * (p * mpmath.cos(w * t2) + q * mpmath.sin(w * t2))

        return float(mpmath.findroot(minimum, mpmath.mpf(0.3)))


@pytest.mark.parametrize("eps, g, k, f", [(0.5, 2.0, 1.0, 0.3), (0.8, 1.0, 4.0, 0.5), (0.2, 3.0, 1.0, 0.1)])
def test_the_damping_gives_eps_by_the_closed_form(eps, g, k, f):
    c = calibrate_dmt(eps, g, k, f, LINEAR)
    assert _linear_exact(g, c, k, f)[0] == pytest.approx(eps, rel=1e-9)


@pytest.mark.parametrize("c, k, f", [(0.4, 1.0, 0.15), (0.2, 2.0, 0.3)])
def test_the_sticking_velocity_is_the_closed_forms(c, k, f):
    assert sticking_velocity(c, k, f, LINEAR) == pytest.approx(_exact_sticking(c, k, f), rel=1e-8)


@pytest.mark.slow
def test_damping_and_adhesion_from_eps_and_the_sticking_velocity():
    c, f = calibrate_dmt_from_sticking(0.5, 2.0, 0.4, 1.0, LINEAR, rel=1e-9)
    assert _linear_exact(2.0, c, 1.0, f)[0] == pytest.approx(0.5, rel=1e-8)
    assert _exact_sticking(c, 1.0, f) == pytest.approx(0.4, rel=1e-7)
    with pytest.raises(ValueError, match="g_sticking"):
        calibrate_dmt_from_sticking(0.5, 2.0, 3.0, 1.0, LINEAR)


@pytest.mark.slow
def test_the_fast_curve_is_the_integration_in_newtons():
    # the curve of a calibrated DMT contact against the integration in newtons written in
    # tests/arbiter/test_adhesive_laws.py, at random speeds from just above the sticking velocity to 1 m/s
    import numpy as np

    from derivation.applications.adhesion import calibrate_contact, eps_curve
    from tests.arbiter.test_adhesive_laws import _dmt_in_newtons

    r = calibrate_contact(0.8, 0.05, 7e10, 0.3, 5e-5, 2700.0, "dmt", 0.05)
    curve = eps_curve(r, 1.0)
    assert curve.error < 1e-8 and curve.near_error < 1e-6
    rng = np.random.default_rng(34)
    speeds = list(rng.uniform(r.g_sticking, 1.0, 4)) + list(r.g_sticking * (1 + 10 ** rng.uniform(-5, -1, 3)))
    for g in speeds:
        assert abs(curve(g) - _dmt_in_newtons(g, r.damping, 0.05)) < 2e-8, g
    assert curve(0.999 * r.g_sticking) == 0.0 == _dmt_in_newtons(0.999 * r.g_sticking, r.damping, 0.05)
    assert curve(np.array([0.0, 0.05])).tolist() == [0.0, pytest.approx(0.8, abs=1e-8)]
    for bad in (1.5, -0.1, float("nan")):
        with pytest.raises(ValueError, match="^g must"):
            curve(bad)


def test_the_curve_needs_a_sticking_velocity():
    from derivation.applications.adhesion import calibrate_contact, eps_curve

    r = calibrate_contact(0.8, 0.05, 7e10, 0.3, 5e-5, 2700.0, "dmt", 0.0)
    with pytest.raises(ValueError, match="^calibration"):
        eps_curve(r, 1.0)


@pytest.mark.parametrize("gamma, wall", [(0.05, False), pytest.param(0.2, True, marks=pytest.mark.slow), (0.0, False)])
def test_mercurydpm_jkr_snippet_against_the_closed_form(gamma, wall):
    # MercuryDPM's JKR species is the linear law with the constant pull 3 pi gamma R_eff while the spheres overlap
    # (JKRAdhesiveInteraction.cc:97-100; its tail never reached): the printed stiffness, dissipation and pull per
    # unit effective mass give the target and the sticking velocity by the linear law's closed forms (scaled to
    # k = 1, g = 1: the law has no other scale); without adhesion the dissipation is the linear law's exact one
    import math

    from derivation.applications.dem.mercurydpm import mercurydpm_jkr

    g = 0.05
    p = mercurydpm_jkr(0.7, g, 7e10, 0.3, [5e-5], 2700.0, gamma, wall=wall).parameters
    assert p.pull == pytest.approx(3 * math.pi * gamma * p.R_eff, rel=1e-15)
    k, c, f = p.stiffness / p.m_eff, p.dissipation / p.m_eff, p.pull / p.m_eff
    C, F = c / math.sqrt(k), f / (math.sqrt(k) * g)
    assert _linear_exact(1.0, C, 1.0, F)[0] == pytest.approx(0.7, rel=1e-9)
    if gamma:
        assert _exact_sticking(C, 1.0, F) == pytest.approx(p.g_sticking / g, rel=1e-7)
    else:
        L = math.log(0.7)
        assert p.g_sticking == 0 and C == pytest.approx(-2 * L / math.sqrt(math.pi**2 + L * L), rel=1e-9)


@pytest.mark.slow
def test_mercurydpm_jkr_surface_energy_from_a_sticking_velocity_by_the_closed_form():
    # the surface energy found from eps at g and a measured g_s (Brent's method on calibrations by integration):
    # the snippet it writes sticks below that g_s by the linear law's closed form
    import math

    from derivation.applications.dem.mercurydpm import mercurydpm_jkr, surface_energy_from_sticking

    gamma = surface_energy_from_sticking("jkr", 0.6, 0.05, 0.01, 7e10, 0.3, [5e-5], 2700.0, wall=True)
    p = mercurydpm_jkr(0.6, 0.05, 7e10, 0.3, [5e-5], 2700.0, gamma, wall=True).parameters
    k, c, f = p.stiffness / p.m_eff, p.dissipation / p.m_eff, p.pull / p.m_eff
    C, F = c / math.sqrt(k), f / (math.sqrt(k) * 0.05)
    assert _linear_exact(1.0, C, 1.0, F)[0] == pytest.approx(0.6, rel=1e-9)
    assert _exact_sticking(C, 1.0, F) * 0.05 == pytest.approx(0.01, rel=1e-6)
    with pytest.raises(ValueError, match="g_sticking"):
        surface_energy_from_sticking("jkr", 0.6, 0.05, 0.06, 7e10, 0.3, [5e-5], 2700.0)
