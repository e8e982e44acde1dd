"""The public API of CONVENTIONS.md ("The public API"): any model and criterion, checked against direct integration.

The second route is the arbiter's integration of the collision in physical units
(:func:`derivation.arbiter.integration.collide`), and for the material helpers the Hertz formulas written out here.
"""

import math

import numpy as np
import pytest

import derivation
from derivation.arbiter.integration import collide
from derivation.arbiter.taylor import collide_taylor
from derivation.model import MODELS, model_from

GLASS = derivation.Material(63e9, 0.24, 2500.0)
STEEL = derivation.Material(2.1e11, 0.3, 7800.0)


def hertz_k(Y1, nu1, R1, D1, Y2, nu2, R2=None, D2=None):
    """k = 4 Y_eff sqrt(R_eff) / (3 m_eff), written out (R2 = None: a wall)."""
    m1 = 4 / 3 * math.pi * R1**3 * D1
    if R2 is None:
        R, m = R1, m1
    else:
        m2 = 4 / 3 * math.pi * R2**3 * D2
        R, m = R1 * R2 / (R1 + R2), m1 * m2 / (m1 + m2)
    Y = 1 / ((1 - nu1**2) / Y1 + (1 - nu2**2) / Y2)
    return 4 * Y * math.sqrt(R) / (3 * m)


def test_stiffness_of_identical_spheres_is_hertz_s():
    k = derivation.stiffness(63e9, 0.24, 1e-3, 2500.0)
    assert k == pytest.approx(hertz_k(63e9, 0.24, 1e-3, 2500.0, 63e9, 0.24, 1e-3, 2500.0), rel=1e-14)
    # the paper's form: rho = 2 Y sqrt(R_eff) / (3 m_eff (1 - nu^2))
    m_eff = 4 / 3 * math.pi * 1e-9 * 2500.0 / 2
    assert k == pytest.approx(2 * 63e9 * math.sqrt(5e-4) / (3 * m_eff * (1 - 0.24**2)), rel=1e-14)
    for name in ("viscoelastic", "tsuji", "hertz-dashpot", "hunt-crossley", model_from("a=3/2,b=1")):
        assert derivation.stiffness(63e9, 0.24, 1e-3, 2500.0, model=name) == k


def test_pairs_and_walls_of_two_materials():
    p = derivation.Pair(STEEL, 0.01, GLASS, 0.002)
    assert p.stiffness() == pytest.approx(hertz_k(2.1e11, 0.3, 0.01, 7800.0, 63e9, 0.24, 0.002, 2500.0), rel=1e-14)
    assert p.radius == pytest.approx(0.01 * 0.002 / 0.012, rel=1e-15)
    w = derivation.Wall(GLASS, 1e-3, STEEL)
    assert w.stiffness("tsuji") == pytest.approx(hertz_k(63e9, 0.24, 1e-3, 2500.0, 2.1e11, 0.3), rel=1e-14)
    same = derivation.Wall(GLASS, 1e-3)  # the wall of the sphere's own material
    assert same.stiffness() == pytest.approx(hertz_k(63e9, 0.24, 1e-3, 2500.0, 63e9, 0.24), rel=1e-14)
    assert derivation.Pair(GLASS, 1e-3) == derivation.Pair(GLASS, 1e-3, GLASS, 1e-3)


@pytest.mark.parametrize("bad, name", [
    (lambda: derivation.Material(-1.0, 0.3, 1.0), "young"),
    (lambda: derivation.Material(1.0, 0.5, 1.0), "poisson"),
    (lambda: derivation.Material(1.0, 0.3, math.nan), "density"),
    (lambda: derivation.Pair(GLASS, 0.0), "radius1"),
    (lambda: derivation.Pair("glass", 1.0), "material1"),
    (lambda: derivation.Wall(GLASS, 1e-3, wall=3.0), "wall"),
    (lambda: derivation.stiffness(63e9, 0.24, 1e-3, 2500.0, model=model_from("linear")), "model"),
    (lambda: derivation.stiffness(63e9, 0.24, 1e-3, 2500.0, model="kelvin"), "model"),
])
def test_bad_material_input_names_the_argument(bad, name):
    with pytest.raises(ValueError, match=f"^{name}"):
        bad()


#: (model, criterion, g, damping, stiffness): several laws, both criteria, strong damping, a member without a module
CASES = [
    ("viscoelastic", "xi", 0.5, 4e-7, 1.9e14),
    ("viscoelastic", "force", 3.0, 4e-7, 1.9e14),
    ("tsuji", "xi", 0.5, 2.0e6, 1.9e14),
    ("tsuji", "force", 2.0, 2.0e6, 1.9e14),
    ("hertz-dashpot", "xi", 1.0, 3.0e3, 1.9e14),
    ("hertz-dashpot", "force", 0.1, 3.0e3, 1.9e14),
    ("linear", "xi", 1.0, 300.0, 1e6),
    ("linear", "force", 1.0, 300.0, 1e6),
    ("hunt-crossley", "xi", 2.0, 0.2, 1.9e14),
    ("hunt-crossley", "force", 2.0, 0.2, 1.9e14),
    ("a=2,b=1/3", "xi", 1.0, 0.3, 1.0),
    ("a=2,b=1/3", "force", 1.0, 0.3, 1.0),
    ("tsuji", "xi", 1.0, 4.0e7, 1.9e14),             # u = 2.9: strong damping
]


@pytest.mark.parametrize("model, criterion, g, c, k", CASES)
def test_epsilon_and_collision_time_against_direct_integration(model, criterion, g, c, k):
    model = model_from(model)
    eps, duration, _ = collide(g, c, k, criterion=criterion, model=model, rtol=1e-13)
    assert derivation.epsilon(g, c, k, criterion=criterion, model=model) == pytest.approx(eps, rel=1e-11)
    assert derivation.collision_time(g, c, k, criterion, model) == pytest.approx(duration, rel=1e-11)
    # a name is taken as its Model value is
    assert derivation.epsilon(g, c, k, criterion, model.name) == derivation.epsilon(g, c, k, criterion, model)


@pytest.mark.slow
def test_a_member_without_a_module_against_the_high_precision_integrator():
    # derivation.epsilon integrates such a member with scipy in double precision; the reference is the Taylor
    # integrator at 20 digits (itself checked against mpmath's odefun for a=5/2,b=1/3, tests/arbiter/test_taylor.py)
    model = model_from("a=2,b=1/3")
    for u in (0.3,):
        c = model.damping_for(u, 1.0, 1.0)
        e_mp, t_mp = collide_taylor(model, u, 20)
        assert derivation.epsilon(1.0, c, 1.0, model=model) == pytest.approx(float(e_mp), rel=1e-11)
        assert derivation.collision_time(1.0, c, 1.0, model=model) == pytest.approx(float(t_mp), rel=1e-11)


def test_arrays_broadcast_and_keep_their_shape():
    g = np.array([[0.1, 1.0, 3.0], [0.2, 0.5, 2.0]])
    c = np.array([[3e-7], [5e-7]])
    for model in ("viscoelastic", model_from("a=2,b=1/3")):
        k = 1.9e14 if model == "viscoelastic" else 1.0
        out = derivation.epsilon(g, c, k, model=model)
        assert out.shape == (2, 3)
        for i in range(2):
            for j in range(3):
                assert out[i, j] == pytest.approx(derivation.epsilon(g[i, j], c[i, 0], k, model=model), rel=1e-15)


def test_calibration_round_trips_through_direct_integration():
    k = derivation.stiffness(63e9, 0.24, 1e-3, 2500.0)
    for model, criterion in [("viscoelastic", "xi"), ("viscoelastic", "force"), ("tsuji", "xi"),
                             ("hertz-dashpot", "force"), ("hunt-crossley", "xi")]:
        c = derivation.calibrate(0.7, 0.5, k, model=model, criterion=criterion)
        assert isinstance(c, float)
        assert collide(0.5, c, k, criterion=criterion, model=model_from(model))[0] == pytest.approx(0.7, abs=1e-11)
    c = derivation.calibrate(0.4, None, 1e6, model=model_from("linear"))   # eps does not depend on g: no speed needed
    assert collide(1.0, c, 1e6, model=model_from("linear"))[0] == pytest.approx(0.4, abs=1e-11)


def test_the_paper_s_calls_keep_their_meaning():
    assert derivation.epsilon(1.0, 1e-6, 6.3e11) == derivation.epsilon(1.0, 1e-6, 6.3e11, "xi", model_from("viscoelastic"))
    assert derivation.epsilon(1.0, 1e-6, 6.3e11, "force") == pytest.approx(0.914358011936433, rel=1e-12)
    assert derivation.epsilon(1.0, A=1e-6, rho=6.3e11) == derivation.epsilon(1.0, 1e-6, 6.3e11)
    assert derivation.collision_time(g=1.0, A=1e-6, rho=6.3e11) == derivation.collision_time(1.0, 1e-6, 6.3e11)


def test_coefficients_of_every_model_are_one_type():
    paper = derivation.coefficients(3, 15)
    tsuji = derivation.coefficients(3, 15, model=model_from("tsuji"))
    force = derivation.coefficients(3, 15, criterion="force")
    assert type(paper) is type(tsuji) is type(force) is derivation.Expansion
    assert paper.paper_strings()[0][0] == "1.15344885809529"
    assert paper.C[0] + paper.eps_terms[1] == 0 and paper.T == (paper.duration_terms[1], paper.duration_terms[2],
                                                             paper.duration_terms[3])
    # the series against direct integration at small u
    u = 0.01
    e = 1 + sum(float(v) * u ** float(p) for p, v in tsuji.eps_terms.items())
    assert e == pytest.approx(collide(1.0, u, 1.0, model=model_from("tsuji"))[0], abs=1e-7)
    with pytest.raises(ValueError, match="^criterion"):
        _ = force.C


@pytest.mark.parametrize("call, name", [
    (lambda: derivation.epsilon(-1.0, 1e-6, 6.3e11), "g"),
    (lambda: derivation.epsilon(1.0, math.inf, 6.3e11), "A"),
    (lambda: derivation.epsilon(1.0, 1.0, 0.0, model=model_from("tsuji")), "k"),
    (lambda: derivation.epsilon(1.0, 1e-6, 6.3e11, criterion="clip"), "criterion"),
    (lambda: derivation.epsilon(1.0, 1e-6, 6.3e11, model="kelvin"), "model"),
    (lambda: derivation.epsilon(1.0, 0.3, "x", model=model_from("a=2,b=1/3")), "k"),
    (lambda: derivation.epsilon([1.0, 2.0], [0.3, 0.2, 0.1], 1.0, model=model_from("a=2,b=1/3")), "g, c and k"),
    (lambda: derivation.epsilon(1.0, 1e-6), "k"),
    (lambda: derivation.epsilon(1.0, 1e-6, 6.3e11, A=1e-6), "A"),
    (lambda: derivation.collision_time(0.0, 0.3, 1.0, model=model_from("a=2,b=1/3")), "g"),
    (lambda: derivation.calibrate(1.5, 1.0, 6.3e11), "eps"),
    (lambda: derivation.calibrate(0.5, None, 6.3e11), "g"),
    (lambda: derivation.coefficients(0, 10), "max_power"),
    # an element the scalar path refuses is refused in an array too, whatever the fast path takes
    (lambda: derivation.epsilon(np.array([np.inf]), 0.0, 1.0), "g"),
    (lambda: derivation.epsilon(np.array([1.0, np.nan]), 0.0, 1.0), "g"),
    (lambda: derivation.epsilon(np.ones(3), np.ones(2), 6.3e11), "g, A and rho"),
    (lambda: derivation.collision_time(np.ones(3), 1e-6, np.ones(2)), "g, A and rho"),
    (lambda: derivation.epsilon(np.ones(3), np.ones(2), 1e5, model="tsuji"), "g, c and k"),
    (lambda: derivation.epsilon(bytearray(b"\x01"), 1e-6, 6.3e11), "g"),
    (lambda: derivation.epsilon(1.0, memoryview(b"\x01"), 6.3e11), "A"),
])
def test_bad_input_raises_value_error_naming_the_argument(call, name):
    with pytest.raises(ValueError, match=f"^{name}"):
        call()


def test_every_named_model_is_served_by_its_module():
    from derivation.applications.evaluation import route

    assert {route(m) for m in MODELS.values()} == {"shipped module"}
    assert route(model_from("a=2,b=1/3")) == "direct integration"


@pytest.mark.parametrize("at", [5, "12", b"12", {1.0: 2.0}])
def test_the_speeds_to_predict_at_must_be_a_sequence(at):
    from derivation.applications.calibration import calibrate

    with pytest.raises(ValueError, match="^at must be a sequence"):
        calibrate(0.9, 1.0, 6.3e11, at=at)


@pytest.mark.parametrize("name", ["viscoelastic", "tsuji", "hertz-dashpot", "linear"])
def test_an_overflowing_u_is_the_strong_damping_limit_without_a_warning(name):
    # u overflows to inf for c = k = 1e308 (the suite turns warnings into errors): eps is its limit 0, the
    # duration its limit (inf for the criterion xi of these laws, which stop at a critical damping)
    model = model_from(name)
    assert derivation.epsilon(1.0, 1e308, 1e308, model=model) == 0.0
    assert derivation.epsilon(np.array([1.0, 2.0]), 1e308, 1e308, model=model).tolist() == [0.0, 0.0]
    assert derivation.collision_time(1.0, 1e308, 1e308, model=model) == math.inf
    assert not math.isnan(derivation.collision_time(1.0, 1e308, 1e308, "force", model=model))
