"""``derivation calibrate --adhesion``: the damping and the sticking velocity of an adhesive contact, its JSON, its
snippets, and one clear line for every bad input, before any work."""

import json

import pytest

from tests.conftest import run_cli

MATERIAL = ["--young", "7e10", "--poisson", "0.3", "--radius", "5e-5", "--density", "2700"]


def _json(*args):
    r = run_cli("calibrate", "--eps", "0.8", "--g", "0.05", *MATERIAL, *args, "--format", "json")
    assert r.returncode == 0 and r.stderr == "", r.stderr
    return json.loads(r.stdout)


def test_json_names_the_adhesion_and_the_sticking_velocity():
    d = _json("--adhesion", "dmt", "--surface-energy", "0.05", "--at", "0.001,1")
    assert d["adhesion"] == {"name": "dmt", "surface_energy": "0.05"} and d["criterion"] == "xi"
    assert 0 < float(d["g_sticking"]) < 0.05 and isinstance(d["g_sticking"], str)
    assert [p["stuck"] for p in d["predictions"]] == [True, False]
    assert abs(float(d["eps_direct_integration"]) - 0.8) < 1e-9


def test_jkr_json():
    d = _json("--adhesion", "jkr", "--surface-energy", "0.05")
    assert d["adhesion"] == {"name": "jkr", "surface_energy": "0.05"} and 0 < float(d["g_sticking"]) < 0.05
    assert abs(float(d["eps_direct_integration"]) - 0.8) < 1e-9


def test_zero_surface_energy_is_the_law_without_adhesion():
    # a second route: the calibration of the law without adhesion (the certified module, not an integration)
    d = _json("--adhesion", "dmt", "--surface-energy", "0")
    plain = json.loads(run_cli("calibrate", "--eps", "0.8", "--g", "0.05", *MATERIAL, "--format", "json").stdout)
    assert d["g_sticking"] == "0.0"
    assert float(d["A"]) == pytest.approx(float(plain["A"]), rel=1e-9)
    assert float(d["rho"]) == pytest.approx(float(plain["rho"]), rel=1e-14)


@pytest.mark.slow
def test_the_cohesion_laws_and_the_tsuji_model():
    a = _json("--adhesion", "sjkr", "--cohesion-energy-density", "3e8", "--model", "tsuji")
    b = _json("--adhesion", "sjkr2", "--cohesion-energy-density", "3e8", "--model", "tsuji")
    assert a["parameter"] == "c" and 0 < float(a["g_sticking"]) < float(b["g_sticking"]) < 0.05  # sjkr2: twice the area


@pytest.mark.slow
@pytest.mark.parametrize("code, law, flag, model", [("lammps", "dmt", "--surface-energy", "viscoelastic"),
                                                    ("liggghts", "sjkr", "--cohesion-energy-density", "tsuji"),
                                                    ("kratos", "dmt", "--surface-energy", "tsuji"),
                                                    ("yade", "dmt", "--surface-energy", "tsuji"),
                                                    ("mercurydpm", "dmt", "--surface-energy", "tsuji"),
                                                    ("mercurydpm", "jkr", "--surface-energy", "linear")])
def test_snippets_for_the_codes(code, law, flag, model):
    value = "3e8" if law.startswith("sjkr") else "0.05"
    d = _json("--adhesion", law, flag, value, "--model", model, "--for", code)
    assert d["adhesion"]["name"] == law and float(d["g_sticking"]) > 0 and "snippet" in d
    assert {"lammps": "dmt 70000000000.0", "liggghts": f"cohesion {law}", "kratos": "_DMT",
            "yade": "includeAdhesion=True",
            "mercurydpm": "setAdhesionForceMax" if law == "dmt" else "setSurfaceEnergy(0.1)"}[code] in d["snippet"]
    if code == "lammps":   # the text output prints the same snippet
        text = run_cli("calibrate", "--eps", "0.8", "--g", "0.05", *MATERIAL, "--adhesion", law, flag, value,
                       "--model", model, "--for", code).stdout
        assert d["snippet"].splitlines()[-1] in text and "dmt 70000000000.0" in text


BAD = [
    (["--adhesion", "bradley", "--surface-energy", "1"], "--adhesion"),
    (["--adhesion", "jkr", "--surface-energy", "0.05", "--for", "liggghts", "--model", "tsuji"], "--for"),
    (["--adhesion", "dmt"], "--surface-energy"),
    (["--surface-energy", "1"], "--surface-energy"),
    (["--cohesion-energy-density", "1"], "--cohesion-energy-density"),
    (["--adhesion", "dmt", "--surface-energy", "-1"], "--surface-energy"),
    (["--adhesion", "dmt", "--surface-energy", "nan"], "--surface-energy"),
    (["--adhesion", "dmt", "--surface-energy", "inf"], "--surface-energy"),
    (["--adhesion", "sjkr", "--surface-energy", "1"], "--surface-energy"),
    (["--adhesion", "dmt", "--surface-energy", "0.05", "--criterion", "force"], "--criterion"),
    (["--adhesion", "dmt", "--surface-energy", "0.05", "--for", "yade"], "--model"),
    (["--adhesion", "jkr", "--surface-energy", "0.05", "--for", "mercurydpm", "--model", "tsuji"], "--model"),
    (["--adhesion", "jkr", "--surface-energy", "0.05", "--for", "yade", "--model", "tsuji"], "--for"),
    (["--adhesion", "jkr", "--g-sticking", "0.06", "--for", "mercurydpm", "--model", "linear"], "--g-sticking"),
    (["--adhesion", "jkr", "--g-sticking", "0.01", "--for", "mercurydpm", "--model", "tsuji"], "--model"),
    (["--adhesion", "jkr", "--surface-energy", "0.05", "--for", "mercurydpm", "--model", "linear", "--friction",
      "0.3"], "--friction"),
    (["--adhesion", "dmt", "--surface-energy", "0.05", "--for", "mercurydpm"], "--model"),
    (["--adhesion", "dmt", "--surface-energy", "0.05", "--for", "mercurydpm", "--model", "tsuji", "--friction",
      "0.3"], "--friction"),
    (["--adhesion", "dmt", "--surface-energy", "0.05", "--for", "kratos"], "--model"),
    (["--adhesion", "dmt", "--surface-energy", "0.05", "--for", "liggghts"], "--for"),
    (["--adhesion", "sjkr", "--cohesion-energy-density", "1", "--for", "liggghts"], "--model"),
    (["--adhesion", "dmt", "--surface-energy", "0.05", "--model", "linear"], "--model"),
    (["--adhesion", "dmt", "--surface-energy", "0.05", "--eps-tol", "1e-3"], "--eps-tol"),
    (["--adhesion", "dmt", "--surface-energy", "0.05", "--data", "x.csv"], "--data"),
    (["--g-sticking", "0.01"], "--g-sticking"),
    (["--adhesion", "dmt", "--g-sticking", "0.01", "--surface-energy", "0.05"], "--g-sticking"),
    (["--adhesion", "dmt", "--g-sticking", "-0.01"], "--g-sticking"),
    (["--adhesion", "dmt", "--g-sticking", "0.06"], "--g-sticking"),   # above --g: nothing to match
    (["--adhesion", "dmt", "--g-sticking", "0.01", "--radius", "5e-5,6e-5", "--for", "lammps"], "--g-sticking"),
]


@pytest.mark.parametrize("args, flag", BAD, ids=[" ".join(a) for a, _ in BAD])
def test_bad_adhesion_input_is_one_line_naming_the_flag(args, flag):
    r = run_cli("calibrate", "--eps", "0.8", "--g", "0.05", *MATERIAL, *args)
    assert r.returncode == 2 and r.stdout == "" and r.stderr.count("\n") == 1 and flag in r.stderr, r.stderr


def test_the_material_data_are_needed():
    r = run_cli("calibrate", "--eps", "0.8", "--g", "0.05", "--rho", "1e10", "--adhesion", "dmt", "--surface-energy", "1")
    assert r.returncode == 2 and "--rho" in r.stderr and "material" in r.stderr


@pytest.mark.parametrize("args, flag", [
    (["--eps", "0.8", "--adhesion", "dmt", "--surface-energy", "1e6"], "--surface-energy"),   # w far above 1
    (["--eps", "1e-9", "--adhesion", "dmt", "--surface-energy", "0.05"], "--eps"),   # eps steeper than resolved
])
def test_an_eps_the_integration_does_not_resolve_is_refused(args, flag):
    # two routes must agree (the undamped eps 1 of a conservative attraction; the damping found at ten times the
    # tolerance): where they do not, one line naming the flag instead of a number that is not what it says
    r = run_cli("calibrate", "--g", "0.05", *MATERIAL, *args)
    assert r.returncode == 2 and r.stdout == "" and r.stderr.count("\n") == 1 and flag in r.stderr, r.stderr


@pytest.mark.slow
def test_damping_and_surface_energy_from_eps_and_the_sticking_velocity():
    # two measurements (eps 0.7 at 5 cm/s, sticking below 1 cm/s) give A and gamma; the integration in newtons
    # written in tests/arbiter/test_adhesive_laws.py, with both: eps at g, stuck just below g_s, parting above
    import re

    from tests.arbiter.test_adhesive_laws import _dmt_in_newtons

    r = run_cli("calibrate", "--eps", "0.7", "--g", "0.05", *MATERIAL, "--adhesion", "dmt", "--g-sticking", "0.01")
    assert r.returncode == 0, r.stderr
    value = {k: float(v) for k, v in re.findall(r"^(A|g_sticking|surface energy) = (\S+)", r.stdout, re.M)}
    A, gamma = value["A"], value["surface energy"]
    assert "found with the damping" in r.stdout
    assert value["g_sticking"] == pytest.approx(0.01, rel=1e-6)
    assert _dmt_in_newtons(0.05, A, gamma) == pytest.approx(0.7, rel=1e-7)
    assert _dmt_in_newtons(0.01 * (1 - 1e-4), A, gamma) == 0.0 < _dmt_in_newtons(0.01 * (1 + 1e-4), A, gamma)
