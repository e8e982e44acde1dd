"""The general engine (every power-law contact model, both criteria) against independent routes.

- the general Theta-series kernel (Miller powers) against the square-root kernel of the paper's law, exactly;
- the linear spring-dashpot's series against the Taylor expansion of its closed-form solution, exactly;
- eps(u) of the linear spring-dashpot (both criteria) and of Hunt-Crossley against closed forms, 30 digits;
- e_1 of every model against the energy lost along the undamped path, 30 digits;
- the series of every model and criterion against direct integration in physical units.
"""

import math
from fractions import Fraction

import mpmath
import pytest
import sympy

from derivation.arbiter.integration import collide
from derivation.model import MODELS, VISCOELASTIC, model_from
from derivation.stages.closed_forms import first_order_loss, half_duration, hunt_crossley_eps
from derivation.stages.coefficients import expansion
from derivation.stages.kernels import model_eta_coefficients
from derivation.stages.series import eta_recurrence, model_recurrence

NAMES = list(MODELS)


def test_general_kernel_is_the_square_root_kernel_for_the_paper():
    nmax = [14 - j for j in range(15)]
    Q, R = model_recurrence(VISCOELASTIC, nmax), eta_recurrence(nmax)
    assert Q == R


def test_linear_series_is_the_closed_form_solution():
    # X = exp(-u t/2) sin(w t)/w, w^2 = 1 - u^2/4: eta = X/t - 1 as an exact double series in u and t
    u, t = sympy.symbols("u t")
    w2 = 1 - u**2 / 4
    # sin(w t)/(w t) = sum (-1)^m (w^2 t^2)^m / (2m+1)!, even in w
    N = 9
    sinc = sum((-1) ** m * (w2 * t**2) ** m / sympy.factorial(2 * m + 1) for m in range(N))
    expo = sum((-u * t / 2) ** i / sympy.factorial(i) for i in range(N))
    poly = sympy.Poly(sympy.expand(expo * sinc), u, t)
    c = model_eta_coefficients(MODELS["linear"], max_power=6)
    for (j, n), value in c.items():
        # eta term u^j Theta^(j + 2n)
        assert sympy.Rational(value.numerator, value.denominator) == poly.coeff_monomial(u**j * t ** (j + 2 * n))


def _mp_terms(e, top):
    return [e.eps_terms.get(Fraction(k), mpmath.mpf(0)) for k in range(1, top + 1)]


def test_hunt_crossley_rational_coefficients_to_30_digits():
    exact = hunt_crossley_eps(12)
    for criterion in ("xi", "force"):
        got = _mp_terms(expansion(12, 32, criterion, model_from("hunt-crossley")), 12)
        with mpmath.workdps(40):
            for g, x in zip(got, exact, strict=True):
                assert abs(g - mpmath.mpf(x.numerator) / x.denominator) < mpmath.mpf(10) ** -30


def _taylor(f, n):
    with mpmath.workdps(90):
        return mpmath.taylor(f, mpmath.mpf(0), n)


def test_linear_spring_dashpot_closed_forms_to_30_digits():
    # criterion xi: eps = exp(-pi u / sqrt(4 - u^2)), duration pi / w
    n = 10
    eps_xi = _taylor(lambda u: mpmath.exp(-mpmath.pi * u / mpmath.sqrt(4 - u * u)), n)
    dur_xi = _taylor(lambda u: 1 / mpmath.sqrt(1 - u * u / 4), n)

    # criterion force: X + u X' = 0 at tan(w t) = -u w / (1 - u^2/2), after the maximum; eps = -X'(t)
    def force_end(u):
        w = mpmath.sqrt(1 - u * u / 4)
        t = (mpmath.pi - mpmath.atan2(u * w, 1 - u * u / 2)) / w
        return t, -mpmath.exp(-u * t / 2) * (mpmath.cos(w * t) - u / (2 * w) * mpmath.sin(w * t))

    eps_f = _taylor(lambda u: force_end(u)[1], n)
    dur_f = _taylor(lambda u: force_end(u)[0] / mpmath.pi, n)
    for criterion, e_ref, d_ref in (("xi", eps_xi, dur_xi), ("force", eps_f, dur_f)):
        r = expansion(n, 32, criterion, model_from("linear"))
        with mpmath.workdps(40):
            assert abs(r.T_0 - mpmath.pi) < mpmath.mpf(10) ** -30
            for k in range(1, n + 1):
                assert abs(r.eps_terms.get(Fraction(k), 0) - e_ref[k]) < mpmath.mpf(10) ** -30, (criterion, k)
                assert abs(r.duration_terms.get(Fraction(k), 0) - d_ref[k]) < mpmath.mpf(10) ** -30, (criterion, k)


@pytest.mark.parametrize("name", NAMES + ["a=2,b=1/3", "a=1,b=1/2"])
def test_first_coefficient_is_the_energy_loss(name):
    model = model_from(name)
    r = expansion(2, 30, "xi", model)
    with mpmath.workdps(40):
        assert abs(r.eps_terms[Fraction(1)] + first_order_loss(model, 40)) < mpmath.mpf(10) ** -29
        assert abs(r.T_0 - 2 * half_duration(model, 40)) < mpmath.mpf(10) ** -29


def _series(terms, u):
    with mpmath.workdps(30):
        uu = mpmath.mpf(u)
        return 1 + sum(v * uu ** (mpmath.mpf(p.numerator) / p.denominator) for p, v in terms.items())


# 1 to 3 s each (the series to order 16 at 20 digits, the integration): in the slow set.  At u = 0.2 order 16
# is within 1e-12 of the integration for every member (15 the highest power needed), at u = 0.3 order 20 would be
@pytest.mark.slow
@pytest.mark.parametrize("name", [n for n in NAMES if n != "hunt-crossley"] + ["hunt-crossley", model_from("a=2,b=1/3")])
@pytest.mark.parametrize("criterion", ["xi", "force"])
def test_series_against_direct_integration(name, criterion):
    model = model_from(name)
    r = expansion(16, 20, criterion, model)
    a, b = float(model.a), float(model.b)
    k, g = 4.0e3, 0.7  # physical units: u = c k^(-(b+1)/(a+1)) g^gamma
    for u in (0.05, 0.2):
        c = u * k ** ((b + 1) / (a + 1)) * g ** -float(model.velocity_exponent)
        e_d, t_d, _ = collide(g, c, k, criterion=criterion, model=model.family)
        scale = k ** (-1 / (a + 1)) * g ** float(model.time_exponent)
        assert abs(float(_series(r.eps_terms, u)) / e_d - 1) < 1e-11
        assert abs(float(r.T_0 * _series(r.duration_terms, u)) * scale / t_d - 1) < 1e-11


def test_force_powers_of_the_models():
    got = {name: [str(p) for p in list(expansion(3, 10, "force", model_from(name)).eps_terms)[:4]] for name in NAMES}
    assert got["viscoelastic"] == ["1", "2", "5/2", "3"]
    assert got["hertz-dashpot"] == ["1", "5/3", "2", "8/3"]
    assert got["tsuji"] == ["1", "2", "3"]  # q = u^2: eps_force has integer powers, its duration u^(4/5)
    assert got["hunt-crossley"] == ["1", "2", "3"]  # a = b: the force never vanishes first
    d = expansion(3, 10, "force", model_from("tsuji")).duration_terms
    assert Fraction(4, 5) in d


@pytest.mark.parametrize("spec, message", [
    ("a=0,b=1", "a must be > 0"), ("a=3/2,b=-1", "b must be >= 0"), ("a=3/2", "a=P,b=Q"),
    ("a=7,b=0", "at most 6"), ("a=1/13,b=0", "denominators"), ("a=x,b=1", "model: a"), ("", "a=P,b=Q"),
])
def test_refused_members(spec, message):
    with pytest.raises(ValueError, match=message):
        model_from(spec)


def test_no_g_dependence_flag():
    assert MODELS["tsuji"].velocity_exponent == 0 and MODELS["linear"].velocity_exponent == 0
    assert math.isclose(float(MODELS["hunt-crossley"].velocity_exponent), 1.0)


@pytest.mark.slow
def test_tsuji_closed_form_found_here():
    # Found by the conversion audit: with criterion xi the Tsuji law has eps = exp(-pi u / sqrt(5 - u^2)), the
    # linear spring's exp(-pi w / sqrt(4 - w^2)) at w = 2u/sqrt(5) (Antypov and Elliott, EPL 94, 50004 (2011),
    # derived it; the DEM codes' sqrt(5) log formula rests on it).  With criterion force eps is the linear spring's
    # at the same w.  Checked here on the engine's coefficients to 30 digits.
    n = 10
    t = _taylor(lambda u: mpmath.exp(-mpmath.pi * u / mpmath.sqrt(5 - u * u)), n)
    xi = expansion(n, 32, "xi", model_from("tsuji"))
    force, linear = expansion(n, 32, "force", model_from("tsuji")), expansion(n, 32, "force", model_from("linear"))
    with mpmath.workdps(40):
        w = 2 / mpmath.sqrt(5)
        for k in range(1, n + 1):
            assert abs(xi.eps_terms[Fraction(k)] - t[k]) < mpmath.mpf(10) ** -30
            e_f = force.eps_terms.get(Fraction(k), 0)
            assert abs(e_f - linear.eps_terms.get(Fraction(k), 0) * w**k) < mpmath.mpf(10) ** -30
