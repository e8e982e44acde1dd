"""Chung and Ooi's normal tests: the exact values by two routes, the snippets of both variants, the committed run
in step with its table, and the codes run again here (skipped where a code is missing, failed in CI)."""

import json
import math
import os
from pathlib import Path

import numpy as np
import pytest

from derivation.applications import chung_ooi
from derivation.applications.contacts import Material, Wall
from derivation.applications.runners import available
from derivation.arbiter.integration import collide
from derivation.interfaces.tables import render_chung_ooi
from derivation.model import MODELS

ROOT = Path(__file__).resolve().parents[2]


def test_the_cases_are_the_benchmarks_conditions():
    labels = [c.label for c in chung_ooi.cases()]
    assert len(labels) == 4 + 2 * len(chung_ooi.E_VALUES)
    c1, c2, c3 = (chung_ooi.cases(tests=(t,))[0] for t in (1, 2, 3))
    assert (c1.speed, c1.radius, c1.wall, c1.material.young) == (20.0, 0.010, False, 4.8e10)   # 10 m/s each
    assert (c2.speed, c2.radius, c2.wall, c2.material.poisson) == (0.2, 0.10, True, 0.30)
    assert (c3.speed, c3.radius, c3.wall, c3.material.density) == (3.9, 0.0025, True, 4000.0)
    with pytest.raises(ValueError, match="e_values"):
        chung_ooi.cases(e_values=(0.0,))


def test_the_rigid_plane_is_a_wall_of_twice_the_modulus():
    # Hertz for a rigid plane, written out: k = 4/3 E/(1 - nu^2) sqrt(R) / m
    for case in chung_ooi.cases(tests=(2, 3), e_values=(1.0,)):
        m = case.material
        mass = 4.0 / 3.0 * math.pi * case.radius**3 * m.density
        rigid = 4.0 / 3.0 * m.young / (1 - m.poisson**2) * math.sqrt(case.radius) / mass
        assert case.contact.stiffness() == pytest.approx(rigid, rel=1e-14)
        assert Wall(Material(m.young, m.poisson, m.density), case.radius).stiffness() == pytest.approx(rigid / 2)


@pytest.mark.parametrize("case", chung_ooi.cases(tests=(1, 2)), ids=lambda c: c.label)
def test_the_elastic_closed_forms_agree_with_direct_integration(case):
    x = chung_ooi.exact(case)
    k = case.contact.stiffness()
    eps, duration, x_max = collide(case.speed, 0.0, k)
    assert eps == pytest.approx(1.0, abs=1e-12)
    # relative only (abs=0): durations of 1e-5 s and overlaps of 1e-4 m sit below pytest's default absolute slack
    assert x["duration"] == pytest.approx(duration, rel=1e-12, abs=0)
    assert x["max_overlap"] == pytest.approx(x_max, rel=1e-12, abs=0)
    assert x["max_force"] == pytest.approx(case.contact.mass * k * x_max**1.5, rel=1e-12)


def _brute_peak(model, g, c, k):
    # the largest force on a fine grid of a dense trajectory: a second route to the located maximum
    from scipy.integrate import solve_ivp

    a, b = float(model.a), float(model.b)

    def f(t, y):
        x = max(y[0], 0.0)
        return [y[1], -(k * x**a + c * x**b * y[1])]

    def apart(t, y):
        return y[0] if t > 0 else 1.0

    apart.terminal, apart.direction = True, -1
    T = (g * g / k) ** (1 / (a + 1)) / g
    sol = solve_ivp(f, (0, 50 * T), [0.0, g], method="DOP853", rtol=1e-12, atol=[1e-16 * g * T, 1e-16 * g],
                    dense_output=True, events=apart)
    t = np.linspace(0, sol.t[-1], 20001)
    for _ in range(2):   # a grid, then a finer one about its largest point
        x, v = sol.sol(t)
        force = k * np.maximum(x, 0) ** a + c * np.maximum(x, 0) ** b * v
        i = int(np.argmax(force))
        t = np.linspace(t[max(i - 1, 0)], t[min(i + 1, len(t) - 1)], 20001)
    return float(np.max(force))


@pytest.mark.parametrize("model", ["tsuji", "viscoelastic"])
@pytest.mark.parametrize("e", [0.05, 0.5, 0.9])
def test_the_damped_values_agree_with_a_second_integration(model, e):
    case = chung_ooi.cases(tests=(3,), e_values=(e,))[0]
    x = chung_ooi.exact(case, model)
    law, k = MODELS[model], case.contact.stiffness(model)
    assert x["eps"] == pytest.approx(e, rel=1e-10)
    assert x["rebound_speed"] == pytest.approx(e * 3.9, rel=1e-10)
    c = law.damping(x["damping"], k)
    assert x["max_force"] / case.contact.mass == pytest.approx(_brute_peak(law, 3.9, c, k), rel=1e-8)
    eps, _, x_max = collide(3.9, x["damping"], k, criterion="force", model=law)
    assert x["max_overlap"] == pytest.approx(x_max, rel=1e-12, abs=0)


def test_own_sets_the_codes_input_to_e_and_calibrated_does_not():
    case = chung_ooi.cases(tests=(3,), e_values=(0.4,))[0]
    kratos_own = json.loads(chung_ooi.snippet(case, "kratos", "own"))
    kratos_mine = json.loads(chung_ooi.snippet(case, "kratos"))
    rel = kratos_own["MaterialsDEM.json"]["material_relations"]
    assert [r["Variables"]["COEFFICIENT_OF_RESTITUTION"] for r in rel] == [0.4, 0.4]
    assert kratos_mine["MaterialsDEM.json"]["material_relations"][1]["Variables"]["COEFFICIENT_OF_RESTITUTION"] != 0.4
    for code in ("lammps", "liggghts", "yade"):
        assert chung_ooi.snippet(case, code, "own") != chung_ooi.snippet(case, code)
    # the modulus given is 2E (the rigid plane), and an elastic case is one snippet
    assert "760000000000.0" in chung_ooi.snippet(case, "lammps")
    elastic = chung_ooi.cases(tests=(2,))[0]
    assert chung_ooi.snippet(elastic, "liggghts", "own") == chung_ooi.snippet(elastic, "liggghts")
    with pytest.raises(ValueError, match="variant"):
        chung_ooi.snippet(case, "lammps", "mine")


def test_the_committed_run_is_in_step_with_its_table():
    doc = json.loads((ROOT / "derivation" / "data" / "chung_ooi_measured.json").read_text(encoding="utf-8"))
    assert (ROOT / "docs" / "guides" / "chung-ooi-table.md").read_text(encoding="utf-8") == render_chung_ooi(doc)
    assert {r["code"] for r in doc["rows"]} == set(chung_ooi.CODES)
    # the exact values stored are the exact values computed now
    by_label = {c.label: c for c in chung_ooi.cases()}
    for r in [r for r in doc["rows"] if not r.get("note")][::7]:
        x = chung_ooi.exact(by_label[r["case"]], chung_ooi.LAWS[r["code"]])
        assert r["exact_max_force"] == pytest.approx(x["max_force"], rel=1e-9)


def need(code):
    if not available(code):
        if os.environ.get("CI") == "true" and code != "mercurydpm":
            pytest.fail(f"{code} must be installed for CI (.ci/run installs it)")
        pytest.skip(f"{code} is not installed here")


@pytest.mark.slow
@pytest.mark.parametrize("code", chung_ooi.CODES)
def test_each_code_meets_the_exact_values_with_the_calibrated_input(code):
    need(code)
    # the calibrated snippet: eps to its tolerance (1e-4); overlap and force to the sampling of a
    # step (a few 1e-4); the elastic contact time, interpolated, to 1e-4
    for case in (chung_ooi.cases(tests=(2,))[1], chung_ooi.cases(tests=(3,), e_values=(0.3,))[1]):
        r = chung_ooi.run(case, code)
        assert abs(r["rebound_speed"] - r["exact_rebound_speed"]) / case.speed < 1e-4, r   # eps to --eps-tol
        assert abs(r["max_overlap"] / r["exact_max_overlap"] - 1) < 5e-4, r
        assert abs(r["max_force"] / r["exact_max_force"] - 1) < 5e-4, r
        if case.e == 1:
            assert abs(r["contact_time"] / r["exact_contact_time"] - 1) < 1e-4, r


@pytest.mark.slow
def test_liggghts_own_conversion_misses_with_the_force_clipped():
    # LIGGGHTS's ln(e) conversion is exact for the criterion xi; with limitForce on the rebound is faster
    need("liggghts")
    r = chung_ooi.run(chung_ooi.cases(tests=(3,), e_values=(0.5,))[0], "liggghts", "own")
    assert r["rebound_speed"] / r["exact_rebound_speed"] - 1 > 0.05
