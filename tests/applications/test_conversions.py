"""The audit of the DEM codes' conversions: each formula as read in the source, and what it produces.

Second routes: the produced eps is recomputed by direct integration in physical units of the code's own force
law with the code's own parameters (not the scaled member), for a few entries.
"""

import math

import pytest

from derivation.applications.conversions import CONVERSIONS, audit_row, eps_of_u, marshall_tsuji
from derivation.arbiter.integration import collide
from derivation.model import model_from


def _conversion(setting, version=None):
    # the rows read from the 2026 LAMMPS sources (sqrt 2 in damping tsuji) unless a version is named
    return next(c for c in CONVERSIONS if c.setting == setting and (version is None or c.version == version)
                and (version is not None or c.code != "LAMMPS" or "tsuji" not in c.setting or "2026" in c.version))


def test_lammps_hertz_coeff_restitution_in_physical_units():
    # LAMMPS: F = k a delta + damp sqrt(m_eff F_n/delta) v,  a = sqrt(R delta),  m_eff = 2e-3 kg, R = 5e-3 m
    e = 0.5
    L = math.log(e)
    damp = -math.sqrt(1.5) * 2 * math.sqrt(5 / 6) * L / math.sqrt(math.pi**2 + L * L)  # gran_sub_mod_damping.cpp:181
    k_lammps, R, m = 2.0e9, 5e-3, 2e-3
    K = k_lammps * math.sqrt(R) / m  # per unit mass: xi'' + K xi^(3/2) + damp sqrt(K) xi^(1/4) xi' = 0
    eps, _, _ = collide(0.8, damp * math.sqrt(K), K, criterion="xi", model=model_from("tsuji"))
    assert abs(eps - e) < 1e-10  # exact for the Tsuji law with criterion xi (Antypov and Elliott 2011)
    eps_f, _, _ = collide(0.8, damp * math.sqrt(K), K, criterion="force", model=model_from("tsuji"))
    assert abs(eps_f - audit_row(_conversion("hertz + coeff_restitution + limit_damping"), e)["eps_produced"]) < 1e-10
    assert eps_f > 0.55


def test_lammps_tsuji_polynomial_with_hooke_is_off():
    row = audit_row(_conversion("hooke + damping tsuji"), 0.5)
    w = math.sqrt(1 - marshall_tsuji(0.5) ** 2 / 4)
    assert abs(row["eps_produced"] - math.exp(-marshall_tsuji(0.5) * math.pi / (2 * w))) < 1e-12
    assert abs(row["eps_produced"] - 0.5) > 0.04


@pytest.mark.parametrize("setting", ["hertz + damping tsuji", "HertzMindlin en + vn (Pade [3/6])"])
def test_input_that_gives_the_target(setting):
    c = _conversion(setting)
    row = audit_row(c, 0.7)
    assert abs(eps_of_u(model_from(c.model), c.formula(row["input_for_target"]), c.criterion) - 0.7) < 1e-9


def test_cli_for_code_with_model(cli):
    # the Yade whose snippets are for the viscoelastic law (vn): the Tsuji law's rows are its conversions' audit
    r = cli("calibrate", "--for", "yade@2024.02a", "--model", "tsuji", "--eps", "0.5", "--k", "1e5", "--criterion",
            "force")
    assert r.returncode == 0
    assert "produces eps = 0.5502831" in r.stdout and "exact scaled damping u = 0.5708136" in r.stdout
