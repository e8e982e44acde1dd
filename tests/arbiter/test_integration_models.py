"""The direct integrator on other members of the family, against closed forms derived here.

Linear spring-dashpot, scaled: X'' + u X' + X = 0, X(0) = 0, X'(0) = 1, so X = exp(-u t/2) sin(w t)/w with
w = sqrt(1 - u^2/4) (u < 2).  Criterion xi: X returns to 0 at w t = pi, eps = exp(-u pi / (2 w)).
Criterion force: X + u X' = 0 where tan(w t) = -u w / (1 - u^2/2), the root after the maximum, and
eps = |X'(t)| there.  (Schwager and Poeschel, Granular Matter 9, 465 (2007), give these; derived again here.)
Hunt-Crossley, X'' + X^(3/2) + u X^(3/2) X' = 0: the equation separates in X,
  v dv/dX = -X^(3/2) (1 + u v)  =>  v - ln(1 + u v)/u = -(2/5) X^(5/2) + const,
so with X = 0 at both ends (the force never turns attractive: it is X^(3/2)(1 + u X') > 0 for X' > -1/u)
eps solves  -eps - ln(1 - u eps)/u = 1 - ln(1 + u)/u  (a second route, implicit and exact).
"""

import math

import mpmath
import pytest

from derivation.arbiter.integration import collide, collide_scaled_mp
from derivation.model import model_from


def linear_closed_form(u, criterion):
    w = math.sqrt(1 - u * u / 4)
    if criterion == "xi":
        return math.exp(-u * math.pi / (2 * w)), math.pi / w
    phase = math.atan2(u * w, 1 - u * u / 2)  # in (0, pi) for u < 2
    t = (math.pi - phase) / w
    x_dot = math.exp(-u * t / 2) * (math.cos(w * t) - u / (2 * w) * math.sin(w * t))
    return -x_dot, t


@pytest.mark.parametrize("u", [0.05, 0.3, 0.8, 1.5])
@pytest.mark.parametrize("criterion", ["xi", "force"])
def test_linear_spring_dashpot(u, criterion):
    eps, t = linear_closed_form(u, criterion)
    # in physical units: k = 3e5 /s^2, c = u sqrt(k), g = 0.7 m/s (u does not depend on g for this model)
    k = 3e5
    e_d, t_d, _ = collide(0.7, u * math.sqrt(k), k, criterion=criterion, model=model_from("linear"))
    assert abs(e_d / eps - 1) < 1e-11 and abs(t_d * math.sqrt(k) / t - 1) < 1e-11


@pytest.mark.parametrize("u", [0.1, 0.5, 0.9])
def test_hunt_crossley_implicit_relation(u):
    with mpmath.workdps(30):
        uu = mpmath.mpf(u)
        rhs = 1 - mpmath.log(1 + uu) / uu
        exact = mpmath.findroot(lambda e: -e - mpmath.log(1 - uu * e) / uu - rhs, 0.9 - uu / 4)
    for criterion in ("xi", "force"):  # the force stays repulsive, so both criteria agree
        e_d, _, _ = collide(2.0, u * 5e4 / 2.0, 5e4, criterion=criterion, model=model_from("hunt-crossley"))  # u = (c/k) g
        assert abs(e_d / float(exact) - 1) < 1e-11


@pytest.mark.slow
def test_hunt_crossley_at_high_precision():
    # the mpmath integrator (which confirms itself by a second run) against the implicit relation, 17 digits
    # (beyond double precision, where the other routes stop; at 20 digits the integration took 7-10 s, here 2)
    with mpmath.workdps(30):
        u = mpmath.mpf("0.5")
        rhs = 1 - mpmath.log(1 + u) / u
        exact = mpmath.findroot(lambda e: -e - mpmath.log(1 - u * e) / u - rhs, 0.75)
        e_mp, _ = collide_scaled_mp("0.5", 17, model=model_from("hunt-crossley"))
        assert abs(e_mp - exact) < mpmath.mpf(10) ** -15


@pytest.mark.parametrize("g", [3.7037037037037037e-05, 0.0002962962962962963, 0.004629629629629629])
@pytest.mark.slow
@pytest.mark.xdist_group("a=2,b=1 force series")   # one worker: the 30-term series (10 s) is computed once, kept
def test_force_criterion_of_a_law_whose_force_vanishes_with_xi(g):
    # a=2, b=1: the force xi (k xi + c xi') also vanishes at xi = 0, so a step of phase 3 may span both zeros; the
    # separation must still be found (not the end at xi = 0, the xi criterion's eps, 1e-6 away at u = 0.02).
    # Against the series, a second route (the rows of verify --model a=2,b=1 --criterion force --c 0.3 --k 1).
    from derivation.arbiter.verification import compare

    model = model_from("a=2,b=1")
    row = compare(0.3, 1.0, [g], 16, "force", model)[0]   # u = 0.3 g^(1/3) <= 0.05: 16 terms reach 1e-20
    assert abs(row.eps_rel_error) < 1e-13 and abs(row.tc_relative_error) < 1e-12, row
    assert row.eps_direct > collide(g, 0.3, 1.0, criterion="xi", model=model)[0] + 1e-8  # the two criteria differ
