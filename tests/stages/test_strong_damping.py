"""Strong damping: the regimes, the closed forms of the scale-free laws and of a = b, the critical
dampings and the asymptotic exponents, each against direct integration in physical units."""

import math

import numpy as np
import pytest

from derivation.arbiter.integration import collide
from derivation.arbiter.strong_damping import _bracket, _critical, critical_damping, known_digits, returns
from derivation.model import model_from
from derivation.stages.strong_damping import (
    collision_closed,
    critical_damping_exact,
    duration_closed_form,
    duration_exponent,
    eps_exponent,
    hunt_crossley_closed,
    hunt_crossley_duration,
    regime,
    scale_free_duration,
    scale_free_eps,
)


def integrated(model, u, criterion, g=1.0, k=1.0, rtol=1e-13):
    m = model_from(model)
    return collide(g, m.damping_for(u, g, k), k, rtol=rtol, criterion=criterion, model=m)


@pytest.mark.parametrize("model", ["linear", "tsuji", "a=2,b=1/2", "a=5/2,b=3/4"])
@pytest.mark.parametrize("criterion", ["xi", "force"])
def test_scale_free_closed_form_is_the_integration(model, criterion):
    # W = X^(1+b) in the time d tau = X^b d Theta obeys the linear oscillator: eps at every u, both criteria,
    # under- and overdamped, from the closed form and from the integration of the law as it stands
    model = model_from(model)
    u_c = float(critical_damping_exact(model))
    for u in (0.3, 0.9 * u_c, 0.999 * u_c, 1.5 * u_c, 6.0, 40.0):
        closed = float(scale_free_eps(model, u, criterion))
        eps = integrated(model, u, criterion)[0]
        if criterion == "xi" and u >= u_c:
            assert closed == eps == 0.0
        else:
            # relative 1e-11, or absolute 1e-15 where eps < 1e-3 (the near-critical eps of 1e-31)
            assert abs(eps - closed) <= max(1e-11 * closed, 1e-15 if closed < 1e-3 else 0.0), (u, eps, closed)


@pytest.mark.parametrize("model", ["linear", "tsuji", "a=2,b=1/2"])
@pytest.mark.parametrize("criterion", ["xi", "force"])
def test_scale_free_duration_quadrature_is_the_integration(model, criterion):
    # the duration through the linear oscillator (a quadrature of W^(-b/(1+b)) in tau) against the law integrated
    # as it stands in physical units, to u = 900 for the force criterion (its separation tracked as a state)
    model = model_from(model)
    m = model_from(model)
    u_c = float(critical_damping_exact(model))
    us = (0.3, 0.7 * u_c, 0.95 * u_c) if criterion == "xi" else (0.3, 0.95 * u_c, 1.5 * u_c, 6.0, 40.0, 300.0, 900.0)
    for u in us:
        t = integrated(model, u, criterion, g=1.3, k=2.0)[1] / m.time_unit(1.3, 2.0)
        # near u_c the integration itself is less accurate (its end speed is eps = 1e-6 there): 1e-12
        bound = 1e-12 if criterion == "xi" and u > 0.9 * u_c else 2e-13
        assert abs(t / float(scale_free_duration(model, u, criterion)) - 1) < bound, (u, t)
    if criterion == "xi":
        assert scale_free_duration(model, 1.01 * u_c) == float("inf")


@pytest.mark.parametrize("model", ["hunt-crossley", "a=2,b=2"])
@pytest.mark.slow
def test_hunt_crossley_duration_quadrature_is_the_integration(model):
    model = model_from(model)
    m = model_from(model)
    for u in (0.1, 1.0, 5.0, 30.0, 300.0):
        t = integrated(model, u, "xi", g=1.3, k=2.0)[1] / m.time_unit(1.3, 2.0)
        assert abs(t / float(hunt_crossley_duration(model, u)) - 1) < 2e-13, (u, t)
    # two precisions of the quadrature agree to their digits
    a, b = hunt_crossley_duration(model, 7.0, dps=30), hunt_crossley_duration(model, 7.0, dps=45)
    assert abs(a / b - 1) < 1e-29


@pytest.mark.parametrize("model", ["hertz-dashpot", "viscoelastic", "a=2,b=1/3"])
def test_force_separation_is_well_conditioned_at_strong_damping(model):
    # the separation time at u of hundreds: three unit systems and two tolerances agree to 3e-13 (with F computed
    # from (xi, xi') they spread by 2.6e-7 for hertz-dashpot at u = 300, the grazing crossing of the force-free line)
    model = model_from(model)
    m = model_from(model)
    for u in (100.0, 900.0):
        runs = [collide(g, m.damping_for(u, g, k), k, rtol=rtol, criterion="force", model=m)
                for g, k in ((1.0, 1.0), (1.3, 2.0), (0.7, 5.0)) for rtol in (3e-14, 1e-12)]
        scaled = [(e, t / m.time_unit(g, k)) for (e, t, _), (g, k) in
                  zip(runs, [(1.0, 1.0)] * 2 + [(1.3, 2.0)] * 2 + [(0.7, 5.0)] * 2, strict=True)]
        e0, t0 = scaled[0]
        assert max(abs(e / e0 - 1) for e, _ in scaled) < 2e-13, u
        assert max(abs(t / t0 - 1) for _, t in scaled) < 3e-13, u


@pytest.mark.slow
def test_scale_free_critical_damping_is_two_sqrt_one_plus_b():
    assert str(critical_damping_exact(model_from("tsuji"))) == "sqrt(5)" and critical_damping_exact(model_from("linear")) == 2
    assert critical_damping_exact(model_from("viscoelastic")) is None
    # the bisection on the return certificate, a second route to the exact value: from below, and only within
    # 5e-3 (eps vanishes faster than any power of u_c - u: the paths that still return do so 1e-150 below X_m);
    # bracketed to 1e-4 (the library's bisection goes on to 1e-13, three times the work, for the same check)
    for model, exact in ((model_from("linear"), 2.0), (model_from("tsuji"), math.sqrt(5.0))):
        lo, hi = _bracket(model, 1e-4)
        assert 0 < exact - lo < 5e-3 * exact and hi <= exact


@pytest.mark.slow
def test_trapping_critical_damping_is_found_again():
    # the coarse bisection and the shot of critical_damping against the 30 digits stored from the odefun route
    from derivation.model import REGISTRY

    for e in REGISTRY.values():
        if e.critical_digits is not None:
            found = _critical(str(e.model.a), str(e.model.b), known=False)
            assert abs(found / float(e.critical_digits) - 1) < 1e-15, (e.model.name, found)
    u_c = critical_damping(model_from("hertz-dashpot"))
    # just below: the spheres come back, slowly; just above: never (eps = 0, infinite duration)
    eps, t, _ = integrated("hertz-dashpot", 0.98 * u_c, "xi")
    assert 0 < eps < 0.01 and t > 5
    assert integrated("hertz-dashpot", 1.02 * u_c, "xi")[:2] == (0.0, math.inf)
    assert returns(model_from("hertz-dashpot"), 0.999 * u_c) and not returns(model_from("hertz-dashpot"), 1.001 * u_c)


def test_regimes():
    kinds = {n: regime(model_from(n)) for n in ("viscoelastic", "tsuji", "linear", "hertz-dashpot", "hunt-crossley")}
    assert kinds == {"viscoelastic": "escaping", "tsuji": "scale-free", "linear": "scale-free",
                     "hertz-dashpot": "trapping", "hunt-crossley": "escaping"}
    assert critical_damping(model_from("viscoelastic")) is None and critical_damping(model_from("tsuji"), "force") is None


@pytest.mark.parametrize("u", [0.5, 1.0, 4.0, 16.0, 60.0])
def test_hunt_crossley_lambert_w_is_the_integration(u):
    closed = float(hunt_crossley_closed(u))
    for criterion in ("xi", "force"):
        assert abs(integrated("hunt-crossley", u, criterion)[0] / closed - 1) < 1e-11


@pytest.mark.parametrize("model, criterion", [
    ("viscoelastic", "xi"), ("viscoelastic", "force"), ("hunt-crossley", "xi"), ("tsuji", "force"),
    ("linear", "force"), ("hertz-dashpot", "force"), ("a=2,b=3/4", "xi"), ("a=2,b=3/4", "force")])
@pytest.mark.slow
def test_asymptotic_exponents_are_the_integration_s(model, criterion):
    # the local slope d ln eps / d ln u between u = 300 and 600 against the derived exponent
    model = model_from(model)
    p = float(eps_exponent(model, criterion))
    # slopes to 3 % need no 13 digits: at 1e-9 the slopes are still right to 1e-10 (a=2,b=3/4: 4.7 s, 8.8 at 1e-11)
    e1, t1, _ = integrated(model, 300.0, criterion, rtol=1e-9)
    e2, t2, _ = integrated(model, 600.0, criterion, rtol=1e-9)
    slope = math.log(e1 / e2) / math.log(2.0)
    assert abs(slope - p) < 0.03 * p, (slope, p)
    r, log = duration_exponent(model, criterion)
    tslope = math.log(t2 / t1) / math.log(2.0) - (math.log(math.log(600) / math.log(300)) / math.log(2) if log else 0)
    assert abs(tslope - float(r)) < 0.08, (tslope, r)


@pytest.mark.slow
def test_the_paper_law_constant():
    # eps u^5 of the paper's law with the criterion xi is constant to 12 digits from u = 50 on
    ks = [integrated("viscoelastic", u, "xi")[0] * u**5 for u in (50.0, 100.0, 400.0)]
    assert max(ks) - min(ks) < 1e-10 and abs(ks[0] - 5.1583817043) < 1e-9


# --- the shipped modules at strong damping (every u >= 0), against direct integration -------------------------

MODULE_CASES = [(name, criterion) for name in ("viscoelastic", "tsuji", "hertz-dashpot", "linear", "hunt-crossley")
                for criterion in ("xi", "force")]


@pytest.mark.parametrize("name, criterion", MODULE_CASES)
@pytest.mark.slow
def test_modules_at_strong_damping_against_integration(name, criterion):
    from derivation.codegen import model_module

    m = model_module(model_from(name))
    rng = np.random.default_rng(sum(map(ord, name + criterion)))
    top = m.SERIES_RANGES[criterion]
    us = sorted(float(x) for x in np.exp(rng.uniform(np.log(top), np.log(900.0), 6)))
    u_c = critical_damping(model_from(name), criterion)
    if u_c is not None:
        us = [x for x in us if x < 0.97 * u_c] + [u_c * (1 - float(h)) for h in rng.uniform(0.001, 0.2, 3)]
        us += [u_c * 1.001, 12.0, 50.0]
    closed = regime(model_from(name)) == "scale-free" or name == "hunt-crossley"
    unit = model_from(name).time_unit(1.3, 2.0)
    for u in us:
        if closed:  # the closed forms, exact (checked against the integration above, where it is accurate)
            e_c, th = collision_closed(model_from(name), u, criterion)
            eps, t = float(e_c), float(th) * unit
        else:
            eps, t, _ = integrated(name, u, criterion, g=1.3, k=2.0)
        e_m = float(m.epsilon_u(u, criterion))
        t_m = float(m.collision_time(1.3, _damping(m, u), 2.0, criterion))
        if eps == 0:
            assert e_m == 0.0 and math.isinf(t_m), (u, e_m, t_m)
            continue
        # relative 1e-12, absolute 1e-15 below eps = 1e-3 (CONVENTIONS.md, "Strong damping")
        assert abs(e_m - eps) <= max(1e-12 * eps, 1e-15 if eps < 1e-3 else 0.0), (u, e_m, eps)
        assert abs(t_m / t - 1) <= 1e-12, (u, t_m, t)


def _damping(m, u):
    # the damping parameter for u at g = 1.3, stiffness 2 (u = U_SCALE[0] p0 p1^U_SCALE[1] g^U_SCALE[2])
    return u / (m.U_SCALE[0] * 2.0 ** m.U_SCALE[1] * 1.3 ** m.U_SCALE[2])


def test_every_u_is_accepted_and_past_u_c_is_zero():
    from derivation.codegen import model_module

    for name in ("linear", "tsuji", model_from("hertz-dashpot")):
        m = model_module(model_from(name))
        u_c = critical_damping(model_from(name))
        e = m.epsilon_u(np.array([1.0001 * u_c, 10 * u_c, 1e300]))
        t = m.duration_u(np.array([1.0001 * u_c, 1e300]))
        assert (e == 0).all() and np.isinf(t).all()
    m = model_module(model_from("viscoelastic"))
    assert 0 < m.epsilon_u(1e6) < 1e-29 and 0 < m.epsilon_u(1e6, "force") < 1e-9


@pytest.mark.parametrize("name, criterion", MODULE_CASES)
def test_calibration_reaches_low_eps(name, criterion):
    # every eps in (0, 1) that the law reaches: here 0.02 (xi) and 0.01 (force), checked by integration
    from derivation.applications.calibration import calibrate

    target = 0.02 if criterion == "xi" else 0.01
    r = calibrate(target, 1.0, 1e6, model_from(name), criterion)
    assert abs(r.check / target - 1) < 1e-10, r


@pytest.mark.parametrize("code, model, lowest", [("lammps", "tsuji", "0.13534"), ("lammps", "linear", "0.13534"),
                                                 ("liggghts", "linear", "0.21370"), ("liggghts", "tsuji", "0.21370")])
def test_what_a_clipped_code_cannot_reach_is_one_line(code, model, lowest):
    # with the force clipped at zero the codes' log formula damps at most u = sqrt(1 + b) 2 (e -> 0): the
    # scale-free map's linear oscillator at critical damping, whose force criterion gives eps = e^-2; LIGGGHTS
    # refuses coefficientRestitution <= 0.05 (its sanity check), which gives eps 0.21370 at most damping
    model = model_from(model)
    from tests.conftest import run_cli

    r = run_cli("calibrate", "--model", model, "--eps", "0.1", "--g", "1", "--young", "2e11", "--poisson", "0.3",
                "--radius", "0.01", "--density", "7800", "--criterion", "force", "--for", code)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and lowest in r.stderr, r.stderr
    assert abs(float(scale_free_eps(model_from("linear"), 2.0, "force")) - math.exp(-2)) < 1e-15


def test_trapping_eps_vanishes_linearly_at_u_c():
    # near X = 0 the spring is negligible: a path crosses zero at the speed u (X' + u X), linear in u_c - u
    u_c = critical_damping(model_from("hertz-dashpot"))
    ratios = [integrated("hertz-dashpot", u_c * (1 - h), "xi")[0] / (u_c * h) for h in (1e-3, 1e-4, 1e-5)]
    assert abs(ratios[2] / ratios[1] - 1) < 0.02 and abs(ratios[1] / ratios[0] - 1) < 0.05, ratios


@pytest.mark.parametrize("name", ["tsuji", "linear", "a=2,b=1/2", "hunt-crossley", "a=2,b=2"])
@pytest.mark.parametrize("criterion", ["xi", "force"])
def test_coefficients_closed_form_is_the_integration(name, criterion):
    # the JSON's "closed_form", parsed back by sympy, against direct integration of the law as it stands
    import json

    import sympy

    from tests.conftest import run_cli

    r = run_cli("coefficients", "--order", "2", "--model", name, "--criterion", criterion, "--format", "json")
    text = json.loads(r.stdout)["closed_form"]
    u = sympy.Symbol("u", positive=True)
    expr = sympy.sympify(text, locals={"u": u})
    for x in (0.3, 1.3, 2.1, 3.0, 25.0):
        closed = float(sympy.N(expr.subs(u, sympy.Float(x, 30)), 25))
        eps = integrated(name, x, criterion)[0]
        # 5e-15 absolute: the integration's own error near a critical damping (3e-15 at u = 2.1 for Tsuji's law)
        assert abs(closed - eps) <= max(1e-11 * eps, 5e-15), (name, criterion, x, closed, eps)


def test_no_closed_form_is_claimed_where_none_is_known():
    import json

    from tests.conftest import run_cli

    for name in ("viscoelastic", "hertz-dashpot", model_from("a=2,b=1/3")):
        r = run_cli("coefficients", "--order", "2", "--model", name, "--format", "json")
        assert json.loads(r.stdout)["closed_form"] is None


def test_hunt_crossley_force_is_xi_at_every_u():
    # a = b: the force stays repulsive until X = 0, so both criteria are one collision, asymptotic pieces included
    from derivation.codegen import model_module

    m = model_module(model_from("hunt-crossley"))
    us = np.array([0.5, 3.0, 40.0, 900.0, 5000.0, 1e6])
    for f in (m.epsilon_u, m.duration_u):
        assert np.allclose(f(us, "force"), f(us, "xi"), rtol=1e-12, atol=0)
    assert duration_exponent(model_from("hunt-crossley"), "force") == duration_exponent(model_from("hunt-crossley"), "xi")


def test_fast_manifold_is_invariant():
    # W' = phi(W) with phi = (1 + b) X'(X) from the series: phi phi' + u phi + (1 + b) W^p = 0 to its digits
    import mpmath

    from derivation.arbiter.strong_damping import fast_manifold

    b, p, u = mpmath.mpf(0), mpmath.mpf(3) / 2, mpmath.mpf("1.13")
    with mpmath.workdps(40):
        def phi(W):
            return (1 + b) * fast_manifold(model_from("hertz-dashpot"), u, W ** (1 / (1 + b)), dps=40)

        for W in (mpmath.mpf("1e-4"), mpmath.mpf("1e-3")):
            # a central difference with a step of 1e-12 W: good to about 1e-24 relative
            slope = mpmath.diff(phi, W, h=W * mpmath.mpf("1e-12"))
            residual = phi(W) * slope + u * phi(W) + (1 + b) * W**p
            assert abs(residual) < mpmath.mpf(10) ** -20 * W, residual


def test_trapping_critical_damping_by_shooting_is_known():
    # the shot onto the fast manifold at 28 digits (the fixed-point Taylor integrator, two matching points inside)
    # against the 30 stored digits (shot with mpmath's odefun through the phases)
    import mpmath

    from derivation.arbiter.critical import critical_damping_mp
    value = critical_damping_mp(model_from("hertz-dashpot"), 28)
    with mpmath.workdps(35):
        known = mpmath.mpf(known_digits(model_from("hertz-dashpot")))
        assert abs(value - known) < mpmath.mpf("1e-27") * known


@pytest.mark.slow
def test_u_critical_of_an_unnamed_trapping_law_s():
    # a=3,b=0 to 25 digits, correctly rounded, against an independent 26-digit value (an arbitrary-precision Taylor
    # integrator written apart from this project: 0.70390496901133884180791339...) and the bisection; the stored
    # digits of hertz-dashpot against the double-precision bisection on the return certificate (13 digits)
    from derivation.arbiter.critical import u_critical

    model = model_from("a=3,b=0")
    assert u_critical(model, "xi", 25) == "0.7039049690113388418079134"
    assert u_critical(model, "xi", 13) == "0.7039049690113"
    assert abs(_critical("3", "0") - 0.70390496901133884) < 1e-12
    assert abs(_critical("3/2", "0", known=False) - float(known_digits(model_from("hertz-dashpot")))) < 1e-12


def test_u_critical_to_the_digits_asked():
    from derivation.arbiter.critical import u_critical

    hertz_dashpot = model_from("hertz-dashpot")
    assert u_critical(hertz_dashpot, "xi", 25) == "1.127988135520169216213167"
    assert u_critical(model_from("tsuji"), "xi", 20) == "2.2360679774997896964"
    assert u_critical(model_from("viscoelastic"), "xi", 20) is None and u_critical(hertz_dashpot, "force", 20) is None


@pytest.mark.parametrize("model", ["tsuji", "a=2,b=1/2", "linear"])
def test_scale_free_duration_gamma_form(model):
    # the Gamma-function closed form of the xi duration, parsed back from its string, against the quadrature (30
    # digits) and against direct integration in physical units
    model = model_from(model)
    import mpmath
    import sympy

    expr = sympy.sympify(str(duration_closed_form(model)), locals={"u": sympy.Symbol("u", positive=True)})
    f = sympy.lambdify(sympy.Symbol("u", positive=True), expr, "mpmath")
    m = model_from(model)
    u_c = float(critical_damping_exact(model))
    with mpmath.workdps(30):
        for u in ("0", "0.4", "1.3", str(0.98 * u_c)):
            q = scale_free_duration(model, mpmath.mpf(u), "xi", dps=30)
            assert abs(mpmath.re(f(mpmath.mpf(u))) / q - 1) < mpmath.mpf("1e-24"), u
    for u in (0.4, 1.3):
        t = integrated(model, u, "xi", g=1.3, k=2.0)[1] / m.time_unit(1.3, 2.0)
        assert abs(t / float(mpmath.re(f(mpmath.mpf(u)))) - 1) < 2e-13, u
