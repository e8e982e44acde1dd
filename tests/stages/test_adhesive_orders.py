"""eps in powers of u with DMT's attraction, and JKR's eps in powers of the damping, to any order
(derivation.stages.adhesive_orders), by other routes: the exact coefficients without attraction, the linear law's
exact adhesive eps, the first two orders' own routes (JKR's: its elastic loss in closed form and a quadrature), and
the direct integration of the adhesive collision in physical units."""

import mpmath
import pytest

from derivation.arbiter.adhesion import adhesion_group, collide_adhesive
from derivation.model import MODELS, model_from
from derivation.stages.adhesive_orders import adhesive_eps_coefficients, adhesive_eps_double_series
from derivation.stages.closed_forms import adhesive_first_order_loss, adhesive_second_order
from derivation.stages.coefficients import expansion


def _against_exact(name, order, dps):
    C = adhesive_eps_coefficients(model_from(name), 0, order, dps)
    exact = expansion(order, dps + 5, "xi", model_from(name)).eps_terms
    with mpmath.workdps(dps + 10):
        return max(abs(C[n - 1] / ((-1) ** n * exact[n]) - 1) for n in range(1, order + 1))


def test_no_attraction_is_the_exact_series_of_the_linear_law():
    assert _against_exact("linear", 6, 25) < mpmath.mpf(10) ** -24


@pytest.mark.slow
@pytest.mark.parametrize("name", ["viscoelastic", "tsuji", "hertz-dashpot", "hunt-crossley", "a=2,b=1/3"])
def test_no_attraction_is_the_exact_series(name):
    # the engine's exact coefficients (series, turning point, inverse collision) against the series-valued
    # integration: 15 digits of C_1 ... C_4 (25 digits of C_1 ... C_6 in the release check below)
    assert _against_exact(name, 4, 15) < mpmath.mpf(10) ** -14


@pytest.mark.slow
@pytest.mark.release
@pytest.mark.parametrize("name", ["viscoelastic", "tsuji", "hertz-dashpot", "hunt-crossley", "a=2,b=1/3"])
def test_no_attraction_is_the_exact_series_to_25_digits(name):
    assert _against_exact(name, 6, 25) < mpmath.mpf(10) ** -24


def _linear_eps(u, w):
    """The linear law's adhesive eps exactly: X = w + exp(-u t/2) (-w cos(W t) + B sin(W t)), the end where X = 0
    again, from the undamped end time (findroot)."""
    W = mpmath.sqrt(1 - u * u / 4)
    B = (1 - w * u / 2) / W

    def X(t):
        return w + mpmath.exp(-u * t / 2) * (-w * mpmath.cos(W * t) + B * mpmath.sin(W * t))

    t0 = 2 * mpmath.pi - 2 * mpmath.atan(1 / w)   # the undamped X = w (1 - cos t) + sin t back at 0
    T = mpmath.findroot(X, t0)
    return -mpmath.diff(X, T)


def test_the_linear_law_with_attraction_against_its_exact_solution():
    # the Taylor coefficients of the exact eps(u) (mpmath's numerical differentiation at high precision)
    w = mpmath.mpf("0.4")
    C = adhesive_eps_coefficients(MODELS["linear"], w, 5, 30)
    with mpmath.workdps(40):
        assert abs(_linear_eps(mpmath.mpf(0), w) - 1) < mpmath.mpf(10) ** -35
        taylor = mpmath.taylor(lambda u: _linear_eps(u, w), 0, 5)
        for n in range(1, 6):
            assert abs(C[n - 1] / ((-1) ** n * taylor[n]) - 1) < mpmath.mpf(10) ** -20, n


@pytest.mark.parametrize("w", [pytest.param("0.3", marks=pytest.mark.slow), "1"])
def test_the_first_two_orders_by_their_own_routes(w):
    # C_1: the quadrature of the damping's work; C_2: the variational equation at double precision
    m = MODELS["viscoelastic"]
    C1, C2, _ = adhesive_eps_coefficients(m, w, 3, 25)
    with mpmath.workdps(25):
        assert abs(C1 - adhesive_first_order_loss(m, w, 25)) < mpmath.mpf(10) ** -22
    assert float(C2) == pytest.approx(adhesive_second_order(m, float(w))[1], rel=1e-11)


@pytest.mark.parametrize("name, w", [("viscoelastic", 0.3),
                                     pytest.param("tsuji", 1.0, marks=[pytest.mark.slow, pytest.mark.release])])
def test_the_partial_sums_converge_to_the_integration_in_physical_units(name, w):
    # per unit effective mass: g = 0.2 m/s, k = 3e4, the attraction f that gives the group w;
    # the partial sums of the series approach eps of the adhesive collision's direct integration (scipy, 1e-13)
    # by a factor of about u each order, down to the integration's own error
    m = model_from(name)
    g, k = 0.2, 3e4
    f = w / adhesion_group(g, k, 1.0, m)
    C = [float(c) for c in adhesive_eps_coefficients(m, w, 8, 16)]
    for u in (0.01, 0.03):
        eps = collide_adhesive(g, m.damping_for(u, g, k), k, f, m, rtol=1e-13).eps
        sums, total = [], 1.0
        for n, c in enumerate(C, 1):
            total += (-1) ** n * c * u**n
            sums.append(abs(eps - total))
        assert sums[1] > 1e-7                      # the orders beyond the second matter
        assert sums[7] < 3e-11 + 0.01 * sums[1]    # and bring the series to the integration
        assert sums[4] < 0.05 * sums[1]


def test_bad_input():
    m = MODELS["viscoelastic"]
    for kwargs, name in (({"w": -0.1}, "w"), ({"w": float("inf")}, "w"), ({"w": "x"}, "w"),
                         ({"order": 0}, "order"), ({"order": 25}, "order"), ({"order": 2.0}, "order"),
                         ({"dps": 5}, "dps"), ({"power": 2}, "power"), ({"power": "x"}, "power"),
                         ({"power": -1}, "power"), ({"model": MODELS["linear"], "power": 1, "w": 1}, "w")):
        args = {"model": m, "w": 0.1, "order": 2, "dps": 15} | kwargs
        with pytest.raises(ValueError, match=f"^{name}"):
            adhesive_eps_coefficients(**args)


@pytest.mark.slow
@pytest.mark.release   # 5 s: the finding of the guide, checked before a release
def test_the_series_converges_up_to_the_sticking_damping():
    # eps(u) at fixed w vanishes as sqrt(u_s - u) where the spheres start to stick: the nearest singularity of the
    # series, so that C_n/C_(n-1) = (1/u_s)(1 - 3/(2n) + O(1/n^2)) (Domb-Sykes). Its u_s and exponent from the
    # ratios at orders 16 to 18 (a fit in 1/n: 4e-5 off; 1e-4 from 18 to 20) against the damping at which the
    # integration's collision sticks (bisection, g = k = 1, attraction w)
    m = MODELS["viscoelastic"]
    C = [1] + adhesive_eps_coefficients(m, "0.5", 18, 10)
    with mpmath.workdps(20):
        rows = mpmath.matrix([[1, mpmath.mpf(1) / n, mpmath.mpf(1) / n**2] for n in (16, 17, 18)])
        fit = mpmath.lu_solve(rows, mpmath.matrix([abs(C[n] / C[n - 1]) for n in (16, 17, 18)]))
        u_s, exponent = float(1 / fit[0]), float(-fit[1] / fit[0])
    lo, hi = 0.2, 0.5
    while hi - lo > 1e-7:
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if collide_adhesive(1.0, m.damping_for(mid, 1.0, 1.0), 1.0, 0.5, m).eps > 0 else (lo, mid)
    assert u_s == pytest.approx(lo, rel=3e-4)
    assert exponent == pytest.approx(1.5, abs=0.02)


def test_the_double_series_of_the_linear_law_against_its_closed_form():
    # row 0: eps = 1 undamped at every w; row 1: the Taylor series in w of the closed form of C_1(w)
    # (pi R^2/2 + w + R^2 asin(w/R), R^2 = 1 + w^2), by mpmath's differentiation
    c = adhesive_eps_double_series(MODELS["linear"], 2, 5, dps=25)
    with mpmath.workdps(40):
        def C1(w):
            R2 = 1 + w * w
            return mpmath.pi * R2 / 2 + w + R2 * mpmath.asin(w / mpmath.sqrt(R2))

        taylor = mpmath.taylor(C1, 0, 5)
        assert c[0] == [1, 0, 0, 0, 0, 0]
        for k in range(6):
            assert abs(c[1][k] - taylor[k]) < mpmath.mpf(10) ** -22, k
        # C_2's column 0 is the law's exact C_2 without adhesion
        exact = expansion(2, 30, "xi", MODELS["linear"]).eps_terms
        assert abs(c[2][0] - exact[2]) < mpmath.mpf(10) ** -22


@pytest.mark.slow
@pytest.mark.release   # 3 s; the linear law's closed form checks the double series in the suite
def test_the_double_series_of_the_paper_s_law():
    # row 1 against the numerical differentiation of C_1's quadrature (closed_forms.adhesive_loss_series); the
    # expansion about w_0 = 0.5 summed at 0.501 against the u-series there
    from derivation.stages.closed_forms import adhesive_loss_series

    m = MODELS["viscoelastic"]
    c = adhesive_eps_double_series(m, 1, 3, dps=14)
    series = adhesive_loss_series(m, 3, 20)
    with mpmath.workdps(20):
        for k in range(4):
            assert abs(c[1][k] - series[k]) < mpmath.mpf(10) ** -12, k
    about = adhesive_eps_double_series(m, 2, 2, w="0.5", dps=12)
    C = adhesive_eps_coefficients(m, "0.5001", 2, 12)
    with mpmath.workdps(20):
        d = mpmath.mpf("0.0001")
        for n in (1, 2):
            assert abs(sum(about[n][k] * d**k for k in range(3)) / C[n - 1] - 1) < 1e-10, n


def test_bad_input_of_the_double_series():
    m = MODELS["linear"]
    for kwargs, name in (({"order_w": 0}, "order_w"), ({"order_w": 9}, "order_w"), ({"order": 13}, "order"),
                         ({"w": -1}, "w"), ({"dps": 61}, "dps")):
        args = {"model": m, "order": 1, "order_w": 1, "w": 0, "dps": 15} | kwargs
        with pytest.raises(ValueError, match=f"^{name}"):
            adhesive_eps_double_series(**args)


def test_a_linear_pull_on_the_linear_law_against_its_exact_solution():
    # X'' = -X + w X - u X': the damped oscillator of stiffness 1 - w, eps = exp(-u pi / (2 W)),
    # W = sqrt(1 - w - u^2/4); its Taylor coefficients in u by mpmath's differentiation
    w = mpmath.mpf("0.3")
    C = adhesive_eps_coefficients(MODELS["linear"], w, 5, 25, power=1)
    with mpmath.workdps(40):
        taylor = mpmath.taylor(lambda u: mpmath.exp(-u * mpmath.pi / (2 * mpmath.sqrt(1 - w - u * u / 4))), 0, 5)
        for n in range(1, 6):
            assert abs(C[n - 1] / ((-1) ** n * taylor[n]) - 1) < mpmath.mpf(10) ** -20, n


@pytest.mark.slow
@pytest.mark.release   # 3 s; the linear law's exact solution with a linear pull checks power in the suite
@pytest.mark.parametrize("kind, power", [("sjkr2", 1), ("jkr-kratos", "3/4")])
def test_the_codes_attractions_against_the_integration(kind, power):
    # LIGGGHTS's sjkr2 (K 4 pi R_eff delta) and Kratos's JKR term (sqrt(8 pi w E (R_eff delta)^3)) on the Tsuji law,
    # 100 um spheres at 5 cm/s: the group w = f X^(p+1)/g^2 from the term's force, the partial sums of the series
    # against the adhesive collision's integration in physical units
    from fractions import Fraction

    from derivation.adhesion import adhesive_term
    from derivation.applications.materials import rho_identical, sphere_mass

    m, R, D, g = MODELS["tsuji"], 5e-5, 2700.0, 0.05
    value = 2e7 if kind == "sjkr2" else 0.05   # w = 0.26 and 0.17
    term = adhesive_term(kind, value, R, R, modulus=3.846e10).per_mass(sphere_mass(R, D) / 2)
    k = rho_identical(7e10, 0.3, R, D)
    p = float(Fraction(power))
    X = (g * g / k) ** 0.4
    w = term.force(1e-9) / 1e-9**p * X ** (p + 1) / g**2
    assert term.force(2e-9) / term.force(1e-9) == pytest.approx(2**p, rel=1e-9)   # the term is f delta^p
    C = [float(c) for c in adhesive_eps_coefficients(m, w, 6, 15, power=power)]
    u = 0.03
    eps = collide_adhesive(g, m.damping_for(u, g, k), k, term, m, rtol=1e-13).eps
    sums, total = [], 1.0
    for n, c in enumerate(C, 1):
        total += (-1) ** n * c * u**n
        sums.append(abs(eps - total))
    assert sums[1] > 1e-7 and sums[5] < 1e-3 * sums[1] and sums[3] < 0.05 * sums[1], (w, sums)


# JKR: eps in powers of the damping at a fixed impact speed (jkr_eps_coefficients)

from derivation.adhesion import JKRContact  # noqa: E402
from derivation.arbiter.adhesion import collide_jkr  # noqa: E402
from derivation.stages.adhesive_orders import jkr_elastic_group, jkr_eps_coefficients, jkr_units  # noqa: E402
from derivation.stages.sticking import _jkr_damping_work, jkr_kappa  # noqa: E402

_JKR = JKRContact(1e9, 1e-5, 0.05, 4e-12)   # 10 um spheres of 1 GPa at 0.05 J/m^2


def _beta_to_damping(beta, m, rho=1e10):
    """The model's damping parameter for the damping group ``beta`` of the contact ``_JKR``."""
    L, T, _ = jkr_units(_JKR)
    return beta / (T * L ** float(m.b)) / m.damping(1.0, rho), rho


@pytest.mark.parametrize("name", ["viscoelastic", pytest.param("tsuji", marks=pytest.mark.slow),
                                  pytest.param("linear", marks=pytest.mark.slow)])
def test_jkr_first_two_coefficients_by_their_own_routes(name):
    # e_0: JKR's elastic loss in closed form, G_0 = 2^(-1/3) sqrt(kappa) (kappa from sympy's integral); e_1: the
    # damping work along the undamped orbit by quadrature in the contact radius (sticking._jkr_damping_work)
    m, G = MODELS[name], mpmath.mpf(2)
    e = jkr_eps_coefficients(G, 2, m, dps=20)
    e0, e1 = _jkr_first_two(G, m)
    assert abs(e[0] - e0) < mpmath.mpf(10) ** -19
    assert abs(e[1] / e1 - 1) < 1e-13     # the contact's float constants (L, T, V) bound the agreement


def _jkr_first_two(G, m):
    """e_0 in closed form (kappa from sympy's integral) and e_1 by quadrature, at the impact speed G."""
    L, T, V = (mpmath.mpf(x) for x in jkr_units(_JKR))
    with mpmath.workdps(25):
        G0 = mpmath.sqrt(jkr_kappa(25)) / mpmath.cbrt(2)
        assert abs(G0 - jkr_elastic_group()) < 1e-15
        e0 = mpmath.sqrt(1 - (G0 / G) ** 2)
        g = G * V
        work, _ = _jkr_damping_work(_JKR, m, g * g / 2 + mpmath.mpf(_JKR.potential(0.0)), 25)
        return e0, -work / (g * g * e0) / (T * L ** mpmath.mpf(float(m.b)))


@pytest.mark.slow
@pytest.mark.parametrize("name", ["viscoelastic", "linear"])
def test_jkr_partial_sums_approach_the_integration(name):
    # the physical collision (collide_jkr, scipy's DOP853 at rtol 1e-12, whose eps scatters by some 5e-10 with
    # rtol): each further order takes a factor of about beta / beta_s off the error (beta_s = 0.317 and 0.427 at
    # G = 2, the test below)
    m = MODELS[name]
    e = [float(x) for x in jkr_eps_coefficients(2, 6, m, dps=15)]
    V = jkr_units(_JKR)[2]
    beta = 0.03
    eps = collide_jkr(2 * V, *_beta_to_damping(beta, m), _JKR, m).eps
    errors = [abs(sum(e[k] * beta**k for k in range(n + 1)) - eps) for n in range(7)]
    assert errors[6] < 2e-9
    assert all(errors[n + 2] < 0.1 * errors[n] for n in range(5))


@pytest.mark.slow
@pytest.mark.release
def test_jkr_series_converges_up_to_the_sticking_damping():
    # eps vanishes as sqrt(beta_s - beta) at the damping beta_s at which G = 2 sticks, so e_n / e_(n+1) tends to
    # beta_s (n + 1)/(n - 1/2): at n = 12 against bisection on the integration (the next terms: 1/n^2, 0.5 %)
    m = MODELS["viscoelastic"]
    e = jkr_eps_coefficients(2, 13, m, dps=15)
    n = 12
    estimate = float(e[n] / e[n + 1]) * (n - 0.5) / (n + 1)
    lo, hi = 0.0, 1.0
    for _ in range(30):
        mid = (lo + hi) / 2
        lo, hi = (lo, mid) if collide_jkr(2 * jkr_units(_JKR)[2], *_beta_to_damping(mid, m), _JKR, m).stuck else (mid, hi)
    assert abs(estimate / lo - 1) < 1e-2


def test_jkr_next_to_the_elastic_sticking_speed():
    # at 1.001 G_0 the undamped path leaves the pull-off point at a twentieth of G: the steps that went down through
    # it and back up within one step (taken for sticking) are shortened; e_0 is the elastic loss there
    G = mpmath.mpf(jkr_elastic_group()) * mpmath.mpf("1.001")
    e = jkr_eps_coefficients(G, 1, MODELS["viscoelastic"], dps=15)
    e0, e1 = _jkr_first_two(G, MODELS["viscoelastic"])
    assert abs(e[0] / e0 - 1) < 1e-12 and abs(e[1] / e1 - 1) < 1e-9


@pytest.mark.parametrize("args, name", [
    ({"G": 0.5, "order": 2}, "G"),          # below G_0 = 0.572: stuck without damping
    ({"G": "nan", "order": 2}, "G"),
    ({"G": "x", "order": 2}, "G"),
    ({"G": 2, "order": 17}, "order"),
    ({"G": 2, "order": 2, "dps": 5}, "dps"),
])
def test_jkr_bad_input_is_named(args, name):
    with pytest.raises(ValueError, match=name):
        jkr_eps_coefficients(model=MODELS["viscoelastic"], **args)
