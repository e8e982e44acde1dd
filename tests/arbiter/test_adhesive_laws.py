"""The adhesive laws as data (derivation.adhesion) against the geometry and their own integrals, and the
collisions they give against closed forms and an integration in physical units written here."""

import math

import mpmath
import pytest

from derivation.adhesion import TERMS, adhesive_term
from derivation.arbiter.adhesion import collide_adhesive, sticking_velocity
from derivation.model import model_from

GEOMETRIES = [(1e-2, 1e-2), (1e-2, 3e-3), (2e-5, 7e-5), (1e-2, None)]


@pytest.mark.parametrize("r1, r2", GEOMETRIES)
@pytest.mark.parametrize("kind", TERMS)
def test_the_work_is_the_integral_of_the_force(kind, r1, r2):
    from scipy.integrate import quad

    term = adhesive_term(kind, 2.5e4, r1, r2)
    for fraction in (1e-9, 1e-4, 0.05):
        d = fraction * min(r1, r2 or r1)
        integral = quad(term.force, 0.0, d, epsabs=0, epsrel=1e-13)[0]
        assert term.work(d) == pytest.approx(integral, rel=1e-11, abs=0), (kind, d)


@pytest.mark.parametrize("r1, r2", GEOMETRIES)
def test_sjkr_area_is_the_circle_in_which_the_spheres_intersect(r1, r2):
    # the geometry, in 50 digits: the plane of the circle lies x = (r^2 + r1^2 - r2^2) / (2 r) from the first centre
    # (a wall: the plane at the wall, x = R - delta), and a^2 = r1^2 - x^2
    K = 3.0e5
    term = adhesive_term("sjkr", K, r1, r2)
    with mpmath.workdps(50):
        for fraction in (1e-10, 1e-6, 1e-2, 0.2):
            d = mpmath.mpf(fraction) * min(r1, r2 or r1)
            R1 = mpmath.mpf(r1)
            if r2 is None:
                x = R1 - d
            else:
                R2 = mpmath.mpf(r2)
                r = R1 + R2 - d
                x = (r * r + R1 * R1 - R2 * R2) / (2 * r)
            area = mpmath.pi * (R1 * R1 - x * x)
            assert term.force(float(d)) == pytest.approx(float(K * area), rel=1e-12, abs=0)


def test_sjkr2_is_linear_and_twice_the_geometric_area_for_a_pair():
    # LIGGGHTS's sjkr2: 2 pi (2 r1 r2/(r1 + r2)) delta for a pair, 2 pi R delta on a wall; for small overlaps sjkr's
    # geometric area is 2 pi R_eff delta: sjkr2 doubles it for a pair and not for a wall
    K, d = 1e5, 1e-9
    pair2, pair = adhesive_term("sjkr2", K, 1e-2, 3e-3), adhesive_term("sjkr", K, 1e-2, 3e-3)
    wall2, wall = adhesive_term("sjkr2", K, 1e-2), adhesive_term("sjkr", K, 1e-2)
    R_eff = 1e-2 * 3e-3 / 13e-3
    assert pair2.force(d) == pytest.approx(K * 4 * math.pi * R_eff * d, rel=1e-14)
    assert pair2.force(d) / pair.force(d) == pytest.approx(2.0, rel=1e-6)
    assert wall2.force(d) / wall.force(d) == pytest.approx(1.0, rel=1e-6)


def test_bad_adhesion_is_refused_by_name():
    with pytest.raises(ValueError, match="surface_energy"):
        adhesive_term("dmt", -1.0, 1e-2)
    with pytest.raises(ValueError, match="cohesion_energy_density"):
        adhesive_term("sjkr", float("nan"), 1e-2)
    with pytest.raises(ValueError, match="an added attraction is one of"):
        adhesive_term("jkr", 1.0, 1e-2)


@pytest.mark.parametrize("u", [0.2, 0.8])
def test_linear_law_with_linear_cohesion_is_a_softer_spring(u):
    # xi'' + k xi + c xi' = kappa xi is the linear law with k - kappa: eps = exp(-pi u' / sqrt(4 - u'^2)),
    # u' = c / sqrt(k - kappa), exactly (criterion xi)
    linear = model_from("linear")
    k, R = 1.0, 1.0
    term = adhesive_term("sjkr2", 0.02, R)             # a wall: kappa = 2 pi R K = 0.04 pi
    kappa = term.force(1.0)
    c = u * math.sqrt(k)
    up = c / math.sqrt(k - kappa)
    exact = math.exp(-math.pi * up / math.sqrt(4 - up * up))
    assert collide_adhesive(0.7, c, k, term, linear).eps == pytest.approx(exact, rel=1e-10)
    assert collide_adhesive(0.7, c, k, adhesive_term("sjkr2", 0.0, R), linear).eps == pytest.approx(
        math.exp(-math.pi * u / math.sqrt(4 - u * u)), rel=1e-10)


@pytest.mark.slow
@pytest.mark.parametrize("kind, value", [("sjkr", 3e5), ("sjkr2", 3e5), ("dmt", 0.05)])
def test_sticking_velocity_of_each_law_separates_stuck_from_free(kind, value):
    from derivation.applications.materials import rho_identical, sphere_mass

    R, D = 5e-5, 2700.0
    m_eff = sphere_mass(R, D) / 2
    k = rho_identical(7e10, 0.3, R, D)
    term = adhesive_term(kind, value, R, R).per_mass(m_eff)
    A = 2e-7
    gs = sticking_velocity(A, k, term, rel=1e-9)
    below, above = collide_adhesive(0.999 * gs, A, k, term), collide_adhesive(1.001 * gs, A, k, term)
    assert below.stuck and below.certified_at is not None
    assert not above.stuck and 0 < above.eps < 0.2


def _dmt_in_newtons(g, A, gamma, Y=7e10, nu=0.3, R=5e-5, D=2700.0):
    """eps of two like spheres under the paper's law plus DMT's attraction, integrated here in newtons:
    m_eff x'' = -K_n (x^(3/2) + (3/2) A sqrt(x) x') + 4 pi gamma R_eff, K_n = (4/3) E_eff sqrt(R_eff),
    E_eff = E / (2 (1 - nu^2)), until x = 0; 0.0 where the energy left, m v^2/2 + (2/5) K_n x^(5/2) - F0 x, is
    negative after the turning point (the spheres can no longer part)."""
    from scipy.integrate import solve_ivp

    m = 4 / 3 * math.pi * R**3 * D
    m_eff, R_eff, E_eff = m / 2, R / 2, Y / (2 * (1 - nu * nu))
    Kn = 4 / 3 * E_eff * math.sqrt(R_eff)
    F0 = 4 * math.pi * gamma * R_eff

    def motion(t, y):
        x = max(y[0], 0.0)
        return [y[1], (F0 - Kn * (x**1.5 + 1.5 * A * math.sqrt(x) * y[1])) / m_eff]

    def apart(t, y):
        return y[0] if t > 0 else 1.0

    def trapped(t, y):
        x = max(y[0], 0.0)
        return 1.0 if y[1] > 0 else m_eff * y[1] ** 2 / 2 + 0.4 * Kn * x**2.5 - F0 * x

    apart.terminal, apart.direction = True, -1
    trapped.terminal, trapped.direction = True, -1
    X = (m_eff * g * g / Kn) ** 0.4
    sol = solve_ivp(motion, (0, 1e3 * X / g), [0.0, g], method="LSODA", rtol=1e-11, atol=[1e-14 * X, 1e-14 * g],
                    events=(apart, trapped))
    if len(sol.t_events[1]):
        return 0.0
    return -sol.y_events[0][0][1] / g


def test_a_dmt_calibration_in_physical_units():
    from derivation.applications.adhesion import calibrate_contact

    r = calibrate_contact(0.7, 0.05, 7e10, 0.3, 5e-5, 2700.0, "dmt", 0.05)
    assert _dmt_in_newtons(0.05, r.damping, 0.05) == pytest.approx(0.7, rel=1e-7)
    assert 0 < r.g_sticking < 0.05


# --- JKR: the contact radius, the force, its potential, and whole collisions ---------------------------------------

JKR_CASES = [(3.8e10, 2.5e-5, 0.05), (1e9, 1e-4, 0.5), (2e11, 5e-6, 0.01)]


def _radius_by_roots(c, delta):
    # a second route to a(delta): the largest real root s of s^4 / R - sqrt(4 pi gamma / E) s - delta = 0, a = s^2
    import numpy as np

    C = math.sqrt(4 * math.pi * c.gamma / c.E)
    roots = np.roots([1.0 / c.R, 0.0, 0.0, -C, -delta])
    return max(r.real for r in roots if abs(r.imag) < 1e-9 * abs(r)) ** 2


@pytest.mark.parametrize("E, R, gamma", JKR_CASES)
def test_jkr_radius_force_and_potential(E, R, gamma):
    from scipy.integrate import quad

    from derivation.adhesion import JKRContact

    c = JKRContact(E, R, gamma)
    for delta in (-c.pull_off, -0.5 * c.pull_off, 0.0, c.pull_off, 30 * c.pull_off):
        assert c.radius(delta) == pytest.approx(_radius_by_roots(c, delta), rel=1e-9)
    # the pull-off force 3 pi gamma R (LAMMPS's F_pulloff) at the pull-off distance, the snap-in force at contact
    assert c.force(-c.pull_off) == pytest.approx(-3 * math.pi * gamma * R, rel=1e-9)
    assert c.force(0.0) == pytest.approx(-8 / 3 * math.pi * gamma * R, rel=1e-9)
    # the pull-off point is the largest pull of the curve (dF/d delta = 0 there)
    h = 1e-4 * c.pull_off
    assert abs(c.force(-c.pull_off + h) - c.force(-c.pull_off)) < 1e-6 * abs(c.force(-c.pull_off))
    for delta in (0.0, 5 * c.pull_off):
        integral = quad(c.force, -c.pull_off, delta, epsabs=0, epsrel=1e-12, limit=200)[0]
        assert c.potential(delta) == pytest.approx(integral, rel=1e-9)


@pytest.mark.parametrize("g", [0.3, 1.0, 3.0])
def test_undamped_jkr_loses_the_snap_in_energy(g):
    # no damping: eps^2 = 1 + 2 U(0) / g^2 (the energy gained at the snap-in is lost beyond it at the snap-off), and
    # below sqrt(-2 U(0)) the spheres stick: the elastic JKR limit
    from derivation.adhesion import JKRContact
    from derivation.arbiter.adhesion import collide_jkr, jkr_sticking_velocity

    c = JKRContact(0.75, 1.0, 0.01)
    U0 = c.potential(0.0)
    assert collide_jkr(g, 0.0, 1.0, c).eps == pytest.approx(math.sqrt(1 + 2 * U0 / g**2), rel=1e-10)
    if g == 1.0:
        assert jkr_sticking_velocity(0.0, 1.0, c, rel=1e-10) == pytest.approx(math.sqrt(-2 * U0), rel=1e-8)


def test_a_jkr_calibration_in_physical_units():
    # the calibrated A in LAMMPS's JKR law in newtons, integrated here with a(delta) from the quartic's roots:
    # m x'' = -(4 E a^3 / (3 R) - 4 sqrt(pi gamma E) a^(3/2)) - 2 A E a x', from contact to the pull-off distance
    from scipy.integrate import solve_ivp

    from derivation.adhesion import JKRContact
    from derivation.applications.adhesion import calibrate_contact

    Y, nu, R, D, gamma, g, eps = 7e10, 0.3, 5e-5, 2700.0, 0.05, 0.05, 0.7
    r = calibrate_contact(eps, g, Y, nu, R, D, "jkr", gamma)
    m_eff, R_eff, E = 4 / 3 * math.pi * R**3 * D / 2, R / 2, Y / (2 * (1 - nu * nu))
    c = JKRContact(E, R_eff, gamma)
    end = (3 * math.pi**2 * gamma**2 * R_eff / (16 * E**2)) ** (1 / 3)

    def motion(t, y):
        a = _radius_by_roots(c, max(y[0], -end))
        F = 4 * E * a**3 / (3 * R_eff) - 4 * math.sqrt(math.pi * gamma * E) * a**1.5
        return [y[1], (-F - 2 * r.damping * E * a * y[1]) / m_eff]

    def apart(t, y):
        return y[0] + end if t > 0 else 1.0

    apart.terminal, apart.direction = True, -1
    X = (m_eff * g * g / (4 / 3 * E * math.sqrt(R_eff))) ** 0.4
    sol = solve_ivp(motion, (0, 1e3 * X / g), [0.0, g], method="LSODA", rtol=1e-11, atol=[1e-15 * X, 1e-14 * g],
                    events=apart)
    assert -sol.y_events[0][0][1] / g == pytest.approx(eps, rel=1e-7)
    assert 0 < r.g_sticking < g
