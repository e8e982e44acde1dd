"""DEM conversions: each code's documented force law, integrated with the exported numbers, gives our eps."""

import json
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from derivation.applications.calibration import calibrate
from derivation.applications.dem.lammps import lammps
from derivation.applications.dem.mercurydpm import mercurydpm
from derivation.applications.materials import sphere_mass

MAT = dict(Y=2.1e11, nu=0.3, radius=0.01, density=7800.0)


def _integrate(force, m_eff, g, t_end):
    """Independent time integration of m_eff delta'' = -force(delta, delta') from delta = 0, delta' = g."""
    def rhs(t, y):
        d = max(y[0], 0.0)
        return [y[1], -force(d, y[1]) / m_eff]

    def apart(t, y):
        return y[0] if t > 0 else 1.0

    apart.terminal, apart.direction = True, -1
    sol = solve_ivp(rhs, (0, t_end), [0.0, g], method="DOP853", rtol=1e-12, atol=[1e-18, 1e-14], events=apart)
    return -sol.y_events[0][0][1] / g


def _lammps_force(p, Y, nu):
    # doc/src/pair_granular.rst: hertz/material + damping viscoelastic
    E_eff = 1 / ((1 - nu**2) / Y + (1 - nu**2) / Y)   # LAMMPS mixing of E and nu for two atoms of one type
    R = p.parameters.R_eff

    def force(d, dd):
        a = math.sqrt(R * d)
        return 4 / 3 * E_eff * math.sqrt(R) * d**1.5 + p.parameters.eta_n0 * p.parameters.m_eff * a * dd
    return force


@pytest.mark.parametrize("eps,g,at", [(0.9, 1.0, 3.0), (0.7, 0.5, 2.0)])
def test_lammps_law_reproduces_eps(eps, g, at):
    p = lammps(eps, g, MAT["Y"], MAT["nu"], MAT["radius"], MAT["density"], [at])
    m = sphere_mass(MAT["radius"], MAT["density"])
    assert p.parameters.m_eff == pytest.approx(m / 2, rel=1e-15)
    force = _lammps_force(p, MAT["Y"], MAT["nu"])
    for v in (g, at):
        got = _integrate(force, p.parameters.m_eff, v, 10 * p.parameters.collision_time_min * (g / v) ** 0.2 + 1e-3)
        want = calibrate(eps, g, p.parameters.rho, at=[v]).predictions[0].eps
        assert abs(got - want) < 1e-8
    assert f"hertz/material {MAT['Y']!r} {p.parameters.eta_n0!r} {MAT['nu']!r}" in p.text
    assert "damping viscoelastic" in p.text


def test_mercurydpm_law_reproduces_eps():
    eps, g = 0.85, 2.0
    p = mercurydpm(eps, g, MAT["Y"], MAT["nu"], MAT["radius"], MAT["density"], [0.5])
    E, A, R = p.parameters.E_eff, p.parameters.A, p.parameters.R_eff

    def force(d, dd):  # HertzianBSHPViscoelasticInteraction::computeNormalForce, clipped at zero
        k = 4 / 3 * E * math.sqrt(R * d)
        return max(0.0, k * d + 1.5 * A * k * dd)

    got = _integrate(force, p.parameters.m_eff, g, 1e-2)
    assert abs(got - eps) < 1e-8
    # the clipped law is a different law: our A would give a larger eps there
    assert p.parameters.A > p.parameters.A_this_model
    assert f"setDissipation({A!r})" in p.text and f"setEffectiveElasticModulus({E!r})" in p.text


def test_cli_for_codes(cli):
    args = ["calibrate", "--eps", "0.9", "--g", "1", "--young", "2.1e11", "--poisson", "0.3", "--radius", "0.01",
            "--density", "7800", "--at", "10"]
    r = cli(*args, "--for", "lammps")
    assert r.returncode == 0, r.stderr
    assert "pair_style granular" in r.stdout and "damping viscoelastic" in r.stdout
    r = cli(*args, "--for", "mercurydpm", "--format", "json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert float(doc["A"]) > 0 and "HertzianBSHPViscoelasticSpecies" in doc["snippet"]
    r = cli(*args, "--for", "yade@2024.02a")
    assert r.returncode == 0, r.stderr
    assert "Ip2_FrictMat_FrictMat_MindlinPhys" in r.stdout and "vn=MatchMaker" in r.stdout
    r = cli("calibrate", "--eps", "0.9", "--g", "1", "--rho", "1e9", "--for", "lammps")
    assert r.returncode == 2 and r.stderr.count("\n") == 1


def test_clipped_collision_is_slightly_more_elastic():
    from derivation.arbiter.integration import collide

    for u in (0.05, 0.2, 0.5):
        A = u / 1.5
        plain, clipped = collide(1.0, A, 1.0)[0], collide(1.0, A, 1.0, criterion="force")[0]
        assert clipped > plain
        assert np.isfinite(clipped)


def _yade_vstar(en):
    # Newton inversion of Yade's restitutionCoefficient(v*), written out as in pkg/dem/HertzMindlin.cpp
    a = [1.0, 1.07232, 0.574198, 0.141552]
    b = [1.0, 1.07232, 1.72765, 1.37842, 1.19449, 0.467273, 0.235585]
    f = lambda x: sum(c * x**k for k, c in enumerate(a)) / sum(c * x**k for k, c in enumerate(b))  # noqa: E731
    x = 0.5
    for _ in range(200):
        h = 1e-7
        d = (f(x + h) - f(x - h)) / (2 * h)
        x -= (f(x) - en) / d
    return x


def test_yade_law_reproduces_eps():
    from derivation.applications.dem.yade import yade

    eps, g = 0.8, 3.0
    Y, nu, R1, dens = MAT["Y"], MAT["nu"], MAT["radius"], MAT["density"]
    p = yade(eps, g, Y, nu, R1, dens, [0.3])
    m = sphere_mass(R1, dens)
    mbar = m / 2
    E = Y * Y / ((1 - nu**2) * Y + (1 - nu**2) * Y)          # Ip2_FrictMat_FrictMat_MindlinPhys
    R = R1 * R1 / (R1 + R1)
    kno = 4 / 3 * E * math.sqrt(R)
    vstar = _yade_vstar(p.parameters.en)
    beta = vstar**2 * p.parameters.vn ** -0.2
    A_y = 2 * beta * (kno / mbar) ** -0.4 / 3                 # Law2_ScGeom_MindlinPhys_Mindlin

    def force(d, dd):
        kn = 1.5 * kno * math.sqrt(d)
        return max(0.0, kno * d**1.5 + A_y * kn * dd)       # normal force clipped at zero

    got = _integrate(force, mbar, g, 1e-2)
    assert abs(got - eps) < 1e-8
    assert f"val={p.parameters.en!r}" in p.text and f"val={g!r}" in p.text


TWO = dict(Y=[2.1e11, 7e10], nu=[0.3, 0.33], radius=[0.01, 0.005], density=[7800.0, 2700.0])


def test_lammps_several_materials_every_pair_exact():
    # each pair's own measured eps, reproduced by LAMMPS's law with that pair's printed pair_coeff
    eps, g = [0.9, 0.85, 0.8], 1.0
    p = lammps(eps, g, TWO["Y"], TWO["nu"], TWO["radius"], TWO["density"])
    lines = [x.split() for x in p.text.splitlines() if x.startswith("pair_coeff")]
    assert [x[1:3] for x in lines] == [["1", "1"], ["1", "2"], ["2", "2"]]
    masses = [sphere_mass(r, d) for r, d in zip(TWO["radius"], TWO["density"], strict=True)]
    for (i, j), e, line in zip(((0, 0), (0, 1), (1, 1)), eps, lines, strict=True):
        E, eta, nu = float(line[4]), float(line[5]), float(line[6])
        E_lammps = E / (2 * (1 - nu**2))  # LAMMPS's E_eff of a pair_coeff with one E and nu
        R = TWO["radius"][i] * TWO["radius"][j] / (TWO["radius"][i] + TWO["radius"][j])
        m_eff = masses[i] * masses[j] / (masses[i] + masses[j])

        def force(d, dd, E_lammps=E_lammps, R=R, m_eff=m_eff, eta=eta):
            return 4 / 3 * E_lammps * math.sqrt(R) * d**1.5 + eta * m_eff * math.sqrt(R * d) * dd

        assert abs(_integrate(force, m_eff, g, 1e-2) - e) < 1e-8, (i, j)
    # the true effective modulus of the unlike pair
    E12 = 1 / ((1 - 0.3**2) / 2.1e11 + (1 - 0.33**2) / 7e10)
    assert float(lines[1][4]) / (2 * (1 - float(lines[1][6]) ** 2)) == pytest.approx(E12, rel=1e-14)


def test_mercurydpm_several_materials_mixed_species():
    eps, g = [0.9, 0.85, 0.8], 1.0
    p = mercurydpm(eps, g, TWO["Y"], TWO["nu"], TWO["radius"], TWO["density"])
    c = p.parameters.pairs[1]  # the unlike pair, through its mixed species, with the clipped law
    assert f"getMixedObject(s1, s2)->setDissipation({c.A!r})" in p.text

    def force(d, dd):
        k = 4 / 3 * c.E_eff * math.sqrt(c.R_eff * d)
        return max(0.0, k * d + 1.5 * c.A * k * dd)

    assert abs(_integrate(force, c.m_eff, g, 1e-2) - 0.85) < 1e-8


def test_several_materials_need_one_eps_per_pair(cli):
    r = cli("calibrate", "--eps", "0.9", "--g", "1", "--young", "2.1e11,7e10", "--poisson", "0.3", "--radius", "0.01",
            "--density", "7800", "--for", "lammps")
    assert r.returncode == 2 and "1-1, 1-2, 2-2" in r.stderr and r.stderr.count("\n") == 1
    r = cli("calibrate", "--eps", "0.9,0.8", "--g", "1", "--young", "2.1e11,7e10", "--poisson", "0.3", "--radius",
            "0.01", "--density", "7800", "--for", "yade")
    assert r.returncode == 2 and r.stderr.count("\n") == 1


def _writers():
    from derivation.applications.dem import kratos as K
    from derivation.applications.dem import lammps as L
    from derivation.applications.dem import liggghts as G
    from derivation.applications.dem import mercurydpm as M
    from derivation.applications.dem import yade as Y

    two = ([0.8, 0.85, 0.9], 2.0, [2e11, 7e10], [0.3, 0.33], [0.01, 0.02], [7800.0, 2700.0])
    return [(L.lammps, L.viscoelastic_text, two, {}), (L.lammps_tsuji, L.restitution_text, two, {"wall": False}),
            (L.lammps_linear, L.restitution_text, (0.6, 2.0, 2e11, 0.3, [0.01], 7800.0), {"wall": True}),
            (G.liggghts, G.text, (0.6, 2.0, 2e11, 0.3, [0.01, 0.02], 7800.0), {"wall": True, "criterion": "force"}),
            (M.mercurydpm, M.text, two, {}), (Y.yade, Y.vn_text, two, {}),
            (Y.yade_2023, Y.thornton_text, (0.6, 2.0, 2e11, 0.3, [0.01], 7800.0), {"wall": True}),
            (K.kratos, K.text, two, {"wall": False})]


@pytest.mark.parametrize("k", range(8))
def test_a_snippet_s_text_is_rendered_from_its_parameters_alone(k):
    # the physics (a frozen dataclass) apart from the text: the text is a function of the parameters, and a
    # change of a parameter shows in it
    import dataclasses

    write, render, args, kwargs = _writers()[k]
    s = write(*args, **kwargs)
    assert render(s.parameters) == s.text
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.parameters.timestep = 1.0
    other = render(dataclasses.replace(s.parameters, timestep=1.25e-9))
    assert other != s.text and ("1.25e-09" in other or "1.250e-09" in other)
    doc = s.as_dict()
    assert doc["code"] == s.code and doc["snippet"] == s.text
    json.dumps(doc)  # plain data: the contacts as dicts, no types or setup
    assert not any(isinstance(v, dict) and "radii" in v for v in doc.values())
