"""The adhesive (DMT) collision: the zero-adhesion limit is today's law, the linear law against its closed-form
solution, the scale invariance in u and the adhesion group, the sticking velocity and its energy certificate."""

import math

import mpmath
import pytest

from derivation.arbiter.adhesion import adhesion_group, collide_dmt, sticking_velocity
from derivation.arbiter.integration import collide
from derivation.model import MODELS, model_from


@pytest.mark.parametrize("name", ["viscoelastic", "tsuji", "hertz-dashpot", "linear"])
def test_without_adhesion_it_is_todays_law(name):
    model = MODELS[name]
    for g, damping in ((1.0, 0.05), (0.3, 0.4)):
        mine = collide_dmt(g, damping, 2.0, 0.0, model)
        eps, duration, x_max = collide(g, damping, 2.0, model=model)
        assert mine.eps == pytest.approx(eps, rel=1e-9) and mine.duration == pytest.approx(duration, rel=1e-9)
        assert mine.xi_max == pytest.approx(x_max, rel=1e-9) and not mine.stuck


def _linear_exact(g, c, k, f):
    # xi'' + c xi' + k xi = f, xi(0) = 0, xi'(0) = g: xi = f/k + exp(-c t/2) (p cos w t + q sin w t), at 40 digits
    with mpmath.workdps(40):
        g, c, k, f = map(mpmath.mpf, (g, c, k, f))
        w = mpmath.sqrt(k - c * c / 4)
        p = -f / k
        q = (g + c * p / 2) / w

        def xi(t):
            return f / k + mpmath.exp(-c * t / 2) * (p * mpmath.cos(w * t) + q * mpmath.sin(w * t))

        def v(t):
            return mpmath.diff(xi, t)

        # the first return to 0 lies within the first period
        ts = [mpmath.mpf(i) / 400 * 2 * mpmath.pi / w for i in range(1, 401)]
        for t0, t1 in zip(ts[:-1], ts[1:], strict=True):
            if xi(t0) > 0 >= xi(t1):
                t_end = mpmath.findroot(xi, (t0, t1), solver="anderson")
                return float(-v(t_end) / g), float(t_end)
        return 0.0, math.inf


@pytest.mark.parametrize("g, c, k, f", [(1.0, 0.3, 1.0, 0.2), (2.0, 0.1, 5.0, 1.5), (0.7, 0.5, 2.0, 0.05)])
def test_the_linear_law_against_its_closed_form(g, c, k, f):
    eps, duration = _linear_exact(g, c, k, f)
    r = collide_dmt(g, c, k, f, model_from("linear"))
    assert r.eps == pytest.approx(eps, rel=1e-9) and r.duration == pytest.approx(duration, rel=1e-9)


def test_undamped_the_attraction_gives_back_what_it_takes():
    for name in ("viscoelastic", "tsuji", "a=2,b=1/2"):
        r = collide_dmt(0.8, 0.0, 3.0, 2.0, model_from(name))
        assert r.eps == pytest.approx(1.0, abs=1e-9) and not r.stuck
    assert sticking_velocity(0.0, 1.0, 1.0) == 0.0 and sticking_velocity(0.5, 1.0, 0.0) == 0.0


def test_eps_depends_on_u_and_the_adhesion_group_alone():
    # two unit systems with the same u and w: the same eps
    tsuji = MODELS["tsuji"]
    g1, k1, c1, f1 = 1.0, 1.0, 0.3, 0.2
    w = adhesion_group(g1, k1, f1, tsuji)
    for scale, g2 in ((1e3, 3.0), (1e-2, 0.02)):
        k2, c2 = k1 * scale, c1 * scale**0.5            # Tsuji: u = c / sqrt(k)
        f2 = w * g2**2 / (g2 * g2 / k2) ** 0.4
        assert collide_dmt(g2, c2, k2, f2, tsuji).eps == pytest.approx(collide_dmt(g1, c1, k1, f1, tsuji).eps, rel=1e-9)


@pytest.mark.slow
def test_the_sticking_velocity_and_its_certificate():
    gs = sticking_velocity(0.5, 1.0, 0.3)
    below, above = collide_dmt(0.999 * gs, 0.5, 1.0, 0.3), collide_dmt(1.001 * gs, 0.5, 1.0, 0.3)
    assert below.stuck and below.certified_at is not None and below.eps == 0.0
    assert not above.stuck and 0 < above.eps < 0.05
    # eps vanishes like sqrt(g - g_s): the rebound energy is linear in the excess speed
    e1, e2 = (collide_dmt(gs * (1 + d), 0.5, 1.0, 0.3).eps for d in (1e-4, 2e-4))
    assert (e2 / e1) ** 2 == pytest.approx(2.0, rel=2e-2)
    # more adhesion or more damping: the spheres stick up to a higher speed
    assert sticking_velocity(0.5, 1.0, 0.6) > gs and sticking_velocity(0.6, 1.0, 0.3) > gs


@pytest.mark.slow
def test_the_papers_law_can_stick_at_every_speed():
    # at strong damping the rebound speed saturates (eps ~ 5.2 u^-5, u ~ g^(1/5)) while the work of adhesion grows
    # with the overlap: stuck at every speed up to u = 100, said in one line naming the adhesion
    with pytest.raises(ValueError, match="stick at every speed"):
        sticking_velocity(1.0, 1.0, 0.3)


def test_bad_adhesion_is_refused_by_name():
    with pytest.raises(ValueError, match="adhesion"):
        collide_dmt(1.0, 0.1, 1.0, -0.1)
    with pytest.raises(ValueError, match="adhesion"):
        sticking_velocity(0.1, 1.0, math.nan)
