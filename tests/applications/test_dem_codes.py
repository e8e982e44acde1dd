"""The snippets run in the real DEM codes, and give the target eps to 1e-4 at the timestep they print.

The codes are installed by ``.ci/run`` (LAMMPS from the package index, ``pip install ".[dem]"``; LIGGGHTS and Yade
from the OS packages).  In CI (``CI=true``) a test whose code is missing fails; elsewhere it is skipped.
"""

import json
import os

import numpy as np
import pytest

from derivation.applications.calibration import predict
from derivation.applications.dem.lammps import lammps
from derivation.applications.dem.liggghts import liggghts
from derivation.applications.dem.yade import YADE_INSTALLED, yade_2023
from derivation.applications.runners import available, measure, version
from derivation.applications.timestep import measured_version
from tests.conftest import run_cli

#: Every test here runs a real DEM code (a process each, a second or more): the full suite runs them, the fast
#: subset (-m "not slow") leaves them out
pytestmark = pytest.mark.slow

TOL = 1e-4


def two_random_types(rng, lo, hi):
    """Targets of the three pairs, and radii, densities, moduli, Poisson ratios of two types and a speed.

    The types are drawn again until their Hertz contact times ``R (density / Y)^(2/5)`` lie within a factor 10:
    the snippet's timestep resolves the shortest contact, so a pair whose contact lasts a hundred times longer
    runs a hundred times the steps (318,000, 30 s of LIGGGHTS for one wall) and checks nothing more."""
    targets = [float(x) for x in rng.uniform(lo, hi, 3)]
    return (targets, *two_types(rng, (-3, -1.5), (8, 11.3)), float(rng.uniform(0.3, 5.0)))


def two_types(rng, radius_decades, modulus_decades):
    """Radii, densities, moduli and Poisson ratios of two types whose contact times are within a factor 10."""
    while True:
        radii = [float(x) for x in 10 ** rng.uniform(*radius_decades, 2)]
        dens = [float(x) for x in rng.uniform(900, 9000, 2)]
        Y = [float(x) for x in 10 ** rng.uniform(*modulus_decades, 2)]
        nu = [float(x) for x in rng.uniform(0.15, 0.45, 2)]
        times = [r * (d / y) ** 0.4 for r, d, y in zip(radii, dens, Y, strict=True)]
        if max(times) < 10 * min(times):
            return radii, dens, Y, nu


def need(code):
    if not available(code):
        if os.environ.get("CI") == "true":
            pytest.fail(f"{code} must be installed for CI (.ci/run installs it)")
        pytest.skip(f"{code} is not installed here")


def test_the_installed_lammps_is_the_measured_one():
    need("lammps")
    assert version("lammps") == measured_version("lammps") == "22 Jul 2025"


def test_one_material_snippet_gives_the_target():
    need("lammps")
    p = lammps(0.85, 2.0, 2e11, 0.3, [0.01], 7800.0)
    r = measure("lammps", p.text, 2.0, [0.01], [7800.0], phase=0.3)
    assert abs(r["eps"] - 0.85) < TOL, r
    assert r["version"] == "22 Jul 2025" and r["steps_per_collision"] >= 100
    assert abs(r["duration"] / p.parameters.collision_time_min - 1) < 0.01


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(4))
def test_random_materials_targets_and_phases(seed):
    # materials, speeds and targets the measurement of the error model did not use
    need("lammps")
    rng = np.random.default_rng(seed)
    eps = float(rng.uniform(0.12, 0.97))
    g = float(rng.uniform(0.2, 8.0))
    Y, nu = float(10 ** rng.uniform(8, 11.5)), float(rng.uniform(0.15, 0.45))
    R, D = float(10 ** rng.uniform(-3.5, -1.5)), float(rng.uniform(900, 9000))
    p = lammps(eps, g, Y, nu, [R], D)
    for phase in (0.0, float(rng.uniform(0.05, 0.95))):
        r = measure("lammps", p.text, g, [R], [D], phase=phase)
        assert abs(r["eps"] - eps) < TOL, (eps, g, Y, nu, R, D, phase, r)


@pytest.mark.slow
def test_several_materials_every_pair_gives_its_own_target():
    need("lammps")
    targets = {(1, 1): 0.8, (1, 2): 0.6, (2, 2): 0.9}
    radii, dens = [0.01, 0.004], [7800.0, 2500.0]
    p = lammps(list(targets.values()), 1.5, [2e11, 6e10], [0.3, 0.22], radii, dens, friction=0.3)
    for pair, eps in targets.items():
        r = measure("lammps", p.text, 1.5, radii, dens, pair=pair)
        assert abs(r["eps"] - eps) < TOL, (pair, r)


@pytest.mark.slow
@pytest.mark.parametrize("friction", [None, 0.5])
def test_wall_snippet_gives_the_target(friction):
    need("lammps")
    p = lammps(0.7, 1.2, 2e11, 0.3, [0.01, 0.02], 7800.0, wall=True, friction=friction)
    for wall in (1, 2):
        r = measure("lammps", p.text, 1.2, [0.01, 0.02], [7800.0, 7800.0], wall=wall)
        c = [c for c in p.parameters.walls if c.i == wall][0]  # type 1 on the wall is the measurement: eps 0.7
        want = predict(c.A, c.rho, [1.2])[0].eps
        assert abs(r["eps"] - want) < TOL and (wall == 2 or abs(want - 0.7) < 1e-12), (wall, r)


@pytest.mark.slow
def test_other_velocities_keep_the_tolerance():
    # --at: the timestep is chosen for every velocity given, and the code's eps there is the prediction
    need("lammps")
    p = lammps(0.9, 1.0, 2e11, 0.3, [0.01], 7800.0, velocities=[20.0])
    want = predict(p.parameters.A, p.parameters.rho, [20.0])[0].eps
    r = measure("lammps", p.text, 20.0, [0.01], [7800.0])
    assert abs(r["eps"] - want) < TOL


def test_measure_command(tmp_path):
    need("lammps")
    snippet = tmp_path / "in.lmp"
    out = run_cli("calibrate", "--eps", "0.9", "--g", "1", "--young", "2e11", "--poisson", "0.3", "--radius", "0.01",
                  "--density", "7800", "--for", "lammps")
    snippet.write_text(out.stdout, encoding="utf-8")
    r = run_cli("measure", "--for", "lammps", snippet, "--g", "1", "--radius", "0.01", "--density", "7800",
                "--format", "json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert set(doc) >= {"code", "version", "eps", "duration", "steps_per_collision"}
    assert doc["code"] == "lammps" and doc["version"] == "22 Jul 2025" and isinstance(doc["steps_per_collision"], int)
    assert abs(float(doc["eps"]) - 0.9) < TOL


@pytest.mark.parametrize("text, message", [("units si\ntimestep 1e-6\n", "placeholder"),
                                           ("units si\n# ... box ...\n", "timestep"),
                                           ("nonsense\n# ... box ...\ntimestep 1e-6\n", "lammps stopped with")])
def test_measure_refuses_a_snippet_that_cannot_run(tmp_path, text, message):
    if message == "lammps stopped with":
        need("lammps")
    snippet = tmp_path / "bad.lmp"
    snippet.write_text(text, encoding="utf-8")
    r = run_cli("measure", "--for", "lammps", snippet, "--g", "1", "--radius", "0.01", "--density", "7800")
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and message in r.stderr, r.stderr


def test_eps_tol_sets_the_timestep():
    loose = lammps(0.5, 1.0, 2e11, 0.3, [0.01], 7800.0, eps_tol=1e-3)
    tight = lammps(0.5, 1.0, 2e11, 0.3, [0.01], 7800.0, eps_tol=1e-5)
    loose, tight = loose.parameters, tight.parameters
    assert 90 < loose.timestep / tight.timestep < 110  # first order: N grows as 1/tol
    assert tight.expected_error <= 1e-5 < loose.expected_error <= 1e-3


def test_the_installed_liggghts_is_the_measured_one():
    need("liggghts")
    assert version("liggghts") == measured_version("liggghts") == "LIGGGHTS-PUBLIC 3.8.0"


@pytest.mark.parametrize("criterion", ["xi", "force"])
def test_liggghts_snippet_gives_the_target(criterion):
    # hertz is the Tsuji law: coefficientRestitution is the target with limitForce off, and with the force clipped
    # (limitForce on) the input e that derivation's force-criterion series gives
    need("liggghts")
    p = liggghts(0.5, 1.0, 2e11, 0.3, [0.01], 7800.0, criterion=criterion)
    r = measure("liggghts", p.text, 1.0, [0.01], [7800.0], phase=0.4)
    assert abs(r["eps"] - 0.5) < TOL, r
    assert r["version"] == "LIGGGHTS-PUBLIC 3.8.0"


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(3))
def test_liggghts_random_materials_pairs_and_targets(seed):
    need("liggghts")
    rng = np.random.default_rng(100 + seed)
    criterion = ("xi", "force")[seed % 2]
    targets = [float(x) for x in rng.uniform(0.15, 0.95, 3)]
    radii, dens, Y, nu = two_types(rng, (-3.5, -1.5), (8, 11.5))
    g = float(rng.uniform(0.2, 8.0))
    p = liggghts(targets, g, Y, nu, radii, dens, criterion=criterion)
    for pair, eps in zip(((1, 1), (1, 2), (2, 2)), targets, strict=True):
        r = measure("liggghts", p.text, g, radii, dens, pair=pair, phase=float(rng.uniform(0, 1)))
        assert abs(r["eps"] - eps) < TOL, (criterion, pair, eps, r)


def test_the_installed_yade_is_the_one_the_snippets_are_for():
    need("yade")
    assert version("yade") == YADE_INSTALLED == "2023.02a"


@pytest.mark.parametrize("wall", [False, True])
def test_yade_2023_snippet_gives_the_target(wall):
    need("yade")
    p = yade_2023(0.6, 1.5, 7e10, 0.25, [0.005], 2500.0, wall=wall)
    r = measure("yade", p.text, 1.5, [0.005], [2500.0], wall=1 if wall else None, phase=0.3)
    assert abs(r["eps"] - 0.6) < TOL, r
    assert r["version"] == "2023.02a"


@pytest.mark.parametrize("en", [0.3, 0.99])
def test_yade_en_gives_what_the_audit_predicts(en):
    # Yade 2023.02a reads en through Thornton's fit: the eps it gives is the Tsuji law's with the force clipped at
    # u = sqrt(6) betan(en) -- 0.97895 for en = 0.99, not 0.99
    need("yade")
    from derivation.applications.conversions import CONVERSIONS, audit_row

    row = audit_row([c for c in CONVERSIONS if "Thornton" in c.setting][0], en)
    snippet = "\n".join(["mat1 = O.materials.append(FrictMat(young=2e11, poisson=0.3, density=7800.0, frictionAngle=0))",
                         "geoms = [Ig2_Sphere_Sphere_ScGeom()]",
                         f"ip2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=MatchMaker(algo='val', val={en!r}))",
                         "law = Law2_ScGeom_MindlinPhys_Mindlin()", "# ... bodies ...", "O.dt = 2e-8"])
    r = measure("yade", snippet, 1.0, [0.01], [7800.0])
    assert abs(r["eps"] - row["eps_produced"]) < 2e-4, (r, row)
    if en == 0.99:
        assert abs(r["eps"] - 0.979) < 1e-3


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(2))
def test_yade_random_materials_pairs_and_targets(seed):
    need("yade")
    rng = np.random.default_rng(200 + seed)
    targets, radii, dens, Y, nu, g = two_random_types(rng, 0.3, 0.97)
    p = yade_2023(targets, g, Y, nu, radii, dens, friction=0.3)
    for pair, eps in zip(((1, 1), (1, 2), (2, 2)), targets, strict=True):
        r = measure("yade", p.text, g, radii, dens, pair=pair, phase=float(rng.uniform(0, 1)))
        assert abs(r["eps"] - eps) < TOL, (pair, eps, r)


@pytest.mark.parametrize("args, words", [
    (["--for", "yade"], "has no vn"),
    (["--for", "yade", "--model", "tsuji", "--criterion", "force", "--eps", "0.99"], "at most eps = 0.98454"),
    (["--for", "liggghts"], "Tsuji law"),
    (["--for", "yade@2019"], "yade@2023.02a, yade@2024.02a")])
def test_what_a_code_cannot_run_is_one_line(args, words):
    base = ["calibrate", "--g", "2", "--young", "2e11", "--poisson", "0.3", "--radius", "0.01", "--density", "7800"]
    if "--eps" not in args:
        base += ["--eps", "0.85"]
    r = run_cli(*base, *args)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and words in r.stderr, r.stderr


def _installed_rows(targets):
    from derivation.applications.conversions import audit

    for code in ("lammps", "liggghts", "yade", "kratos"):
        need(code)
    return [r for r in audit(targets=targets, run=True) if r["measured"] is not None]


@pytest.mark.slow
def test_audit_rows_of_the_installed_releases_are_measured_and_agree():
    rows = _installed_rows((0.5,))
    versions = {(r["code"], r["version"]) for r in rows}
    # MercuryDPM's row is measured where a source build is named (DERIVATION_MERCURYDPM), as here
    mercury = {("mercurydpm", "revision fb0ebf1d")} if available("mercurydpm") else set()
    assert versions == {("lammps", "22 Jul 2025"), ("liggghts", "LIGGGHTS-PUBLIC 3.8.0"), ("yade", "2023.02a"),
                        ("kratos", "10.4.4")} | mercury
    assert len(rows) == 12 + len(mercury)
    for r in rows:
        assert abs(r["predicted"] - r["measured"]) < 2e-3, r
    # Kratos's own conversion of e = 0.5 (Thornton's fit): the Tsuji law with the force clipped at u = sqrt(6)
    # gamma(e), 0.5000114, not 0.5; Kratos gives it to its integrator's error (8e-6 at this step)
    kratos = next(r for r in rows if r["code"] == "kratos")
    assert abs(kratos["predicted"] - 0.5000114) < 1e-7 and abs(kratos["measured"] - kratos["predicted"]) < 2e-5, kratos
    # the 2026 sources multiply Marshall's polynomial by sqrt 2; the installed 22 Jul 2025 release does not
    tsuji = {(r["version"], r["setting"]): r for r in rows if r["code"] == "lammps"}["22 Jul 2025", "hertz + damping tsuji"]
    assert abs(tsuji["measured"] - 0.616) < 1e-3  # not the 0.4999 the 2026 formula gives


def test_audit_command_json():
    r = run_cli("audit", "--code", "liggghts", "--targets", "0.5", "--format", "json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert {"code", "version", "setting", "law", "criterion", "target", "predicted", "measured"} <= set(doc["rows"][0])
    assert all(row["measured"] is None for row in doc["rows"]) and doc["rows"][0]["version"] == "LIGGGHTS-PUBLIC 3.8.0"


def test_committed_measurements_agree_with_the_predictions_of_today():
    # figure 10 draws derivation/data/audit_measured.json: every row measured in the installed codes must still be
    # what the library predicts now (a second route: the prediction is recomputed, the measurement is the code's)
    from derivation.applications.conversions import audit
    from derivation.interfaces.figures import AUDIT_MEASURED

    doc = json.loads(AUDIT_MEASURED.read_text(encoding="utf-8"))
    assert doc["versions"] == {"lammps": "22 Jul 2025", "liggghts": "LIGGGHTS-PUBLIC 3.8.0", "yade": "2023.02a",
                               "kratos": "10.4.4", "mercurydpm": "revision fb0ebf1d"}
    now = {(r["code"], r["version"], r["setting"], r["target"]): r["predicted"]
           for r in audit(targets=sorted({r["target"] for r in doc["rows"]}))}
    assert len(doc["rows"]) == 130
    for r in doc["rows"]:
        assert abs(now[r["code"], r["version"], r["setting"], r["target"]] - r["measured"]) < 2e-3, r


@pytest.mark.parametrize("wall", [False, True])
def test_lammps_limit_damping_snippet_gives_the_target(wall):
    # criterion force: limit_damping clips the normal force, A is calibrated for that end of contact
    need("lammps")
    p = lammps(0.6, 1.3, 7e10, 0.25, [0.004], 2600.0, wall=wall, criterion="force")
    assert "limit_damping" in p.text
    r = measure("lammps", p.text, 1.3, [0.004], [2600.0], wall=1 if wall else None, phase=0.6)
    assert abs(r["eps"] - 0.6) < TOL, r


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(2))
def test_lammps_limit_damping_random_materials_and_pairs(seed):
    need("lammps")
    rng = np.random.default_rng(300 + seed)
    targets, radii, dens, Y, nu, g = two_random_types(rng, 0.3, 0.95)
    p = lammps(targets, g, Y, nu, radii, dens, criterion="force")
    for pair, eps in zip(((1, 1), (1, 2), (2, 2)), targets, strict=True):
        r = measure("lammps", p.text, g, radii, dens, pair=pair, phase=float(rng.uniform(0, 1)))
        assert abs(r["eps"] - eps) < TOL, (pair, eps, r)


@pytest.mark.parametrize("criterion, wall", [("xi", False), ("force", False), ("force", True)])
def test_lammps_tsuji_snippet_gives_the_target(criterion, wall):
    # hertz/material + damping coeff_restitution is the Tsuji law: e = target without limit_damping, the input
    # from derivation's force series with it
    need("lammps")
    from derivation.applications.dem.lammps import lammps_tsuji

    p = lammps_tsuji(0.45, 2.5, 2e11, 0.3, [0.01], 7800.0, wall=wall, criterion=criterion)
    r = measure("lammps", p.text, 2.5, [0.01], [7800.0], wall=1 if wall else None, phase=0.2)
    assert abs(r["eps"] - 0.45) < TOL, r


@pytest.mark.slow
def test_lammps_tsuji_random_pairs():
    need("lammps")
    from derivation.applications.dem.lammps import lammps_tsuji

    rng = np.random.default_rng(400)
    targets, radii, dens, Y, nu, g = two_random_types(rng, 0.35, 0.95)
    for criterion in ("xi", "force"):
        p = lammps_tsuji(targets, g, Y, nu, radii, dens, criterion=criterion, friction=0.2)
        for pair, eps in zip(((1, 1), (1, 2), (2, 2)), targets, strict=True):
            r = measure("lammps", p.text, g, radii, dens, pair=pair, phase=float(rng.uniform(0, 1)))
            assert abs(r["eps"] - eps) < TOL, (criterion, pair, eps, r)


@pytest.mark.parametrize("code, criterion", [("lammps", "xi"), ("lammps", "force"), ("liggghts", "xi"),
                                             ("liggghts", "force")])
@pytest.mark.slow
def test_linear_snippets_give_the_target_for_pairs_and_walls(code, criterion):
    # hooke + coeff_restitution (LAMMPS) and gran model hooke (LIGGGHTS) are the linear law: e = target with the
    # contact ending at zero overlap, the input from derivation's force series with the force clipped; two
    # materials, one eps per pair and per wall, friction on.  Three of the five contacts are run, a different
    # three in each case (the mixed pair always): one run of the longest contact costs up to 3 s
    from derivation.applications.dem.lammps import lammps_linear
    from derivation.applications.dem.liggghts import liggghts_linear

    need(code)
    rng = np.random.default_rng(500 + 2 * (code == "liggghts") + (criterion == "force"))
    targets, radii, dens, Y, nu, g = two_random_types(rng, 0.3, 0.95)
    targets += [float(x) for x in rng.uniform(0.3, 0.95, 2)]  # 1-wall, 2-wall
    write = {"lammps": lammps_linear, "liggghts": liggghts_linear}[code]
    p = write(targets, g, Y, nu, radii, dens, wall=True, friction=0.4, criterion=criterion)
    contacts = list(zip(({"pair": (1, 1)}, {"pair": (1, 2)}, {"pair": (2, 2)}, {"wall": 1}, {"wall": 2}), targets,
                        strict=True))
    others = [contacts[i] for i in (0, 2, 3, 4)]
    chosen = [contacts[1]] + [others[i] for i in sorted(rng.choice(4, 2, replace=False))]
    for where, eps in chosen:
        r = measure(code, p.text, g, radii, dens, phase=float(rng.uniform(0, 1)), **where)
        assert abs(r["eps"] - eps) < TOL, (where, eps, r)


def test_the_lammps_spring_is_liggghts_s():
    # LIGGGHTS computes k_n from its characteristicVelocity itself; LAMMPS is given derivation's hooke_stiffness:
    # the same k_n gives the same contact duration (to the step), and both the one of the linear law at that k_n
    need("lammps")
    need("liggghts")
    from derivation.applications.dem.lammps import lammps_linear
    from derivation.applications.dem.liggghts import liggghts_linear

    args = (0.7, 1.7, [7e10, 2e11], [0.25, 0.3], [0.004, 0.007], [2500.0, 7800.0])
    durations = []
    for code, write in (("lammps", lammps_linear), ("liggghts", liggghts_linear)):
        p = write(*args)
        durations.append(measure(code, p.text, 1.7, args[4], args[5], pair=(1, 2))["duration"])
    k_n = lammps_linear(*args).parameters.k_n["1-2"]
    m1, m2 = (4 / 3 * np.pi * r**3 * d for r, d in zip(args[4], args[5], strict=True))
    u = 2 * abs(np.log(0.7)) / np.sqrt(np.log(0.7) ** 2 + np.pi**2)
    t = np.pi / np.sqrt(k_n * (1 / m1 + 1 / m2) * (1 - u * u / 4))  # the damped half period
    assert abs(durations[0] / durations[1] - 1) < 2e-3 and abs(durations[0] / t - 1) < 2e-3, (durations, t)


@pytest.mark.parametrize("criterion", ["xi", "force"])
@pytest.mark.slow
def test_liggghts_walls_give_their_targets(criterion):
    need("liggghts")
    rng = np.random.default_rng(510 + (criterion == "force"))
    targets, radii, dens, Y, nu, g = two_random_types(rng, 0.3, 0.95)
    targets += [float(x) for x in rng.uniform(0.3, 0.95, 2)]
    p = liggghts(targets, g, Y, nu, radii, dens, wall=True, criterion=criterion)
    for wall, eps in ((1, targets[3]), (2, targets[4])):
        r = measure("liggghts", p.text, g, radii, dens, wall=wall, phase=float(rng.uniform(0, 1)))
        assert abs(r["eps"] - eps) < TOL, (wall, eps, r)


@pytest.mark.parametrize("law, criterion, target", [("tsuji", "force", 0.215), ("linear", "force", 0.215),
                                                    ("linear", "xi", 0.051)])
def test_liggghts_near_its_lowest_eps(law, criterion, target):
    # LIGGGHTS-PUBLIC 3.8.0 refuses coefficientRestitution <= 0.05 (run: "0.05 < coefficientRestitution <= 1
    # required"); just above it the snippets still give the target, below it calibrate refuses in one line
    from derivation.applications.dem.liggghts import liggghts_linear

    need("liggghts")
    write = liggghts if law == "tsuji" else liggghts_linear
    p = write(target, 1.0, 2e11, 0.3, [0.01], 7800.0, criterion=criterion)
    assert min(p.parameters.inputs.values()) > 0.05
    r = measure("liggghts", p.text, 1.0, [0.01], [7800.0], phase=0.3)
    assert abs(r["eps"] - target) < TOL, r



def test_the_installed_kratos_is_the_one_the_snippets_are_for():
    need("kratos")
    from derivation.applications.dem.kratos import KRATOS_VERSION

    assert version("kratos") == KRATOS_VERSION == measured_version("kratos") == "10.4.4"


@pytest.mark.parametrize("wall", [False, True])
def test_kratos_snippet_gives_the_target(wall):
    # DEM_D_Hertz_viscous_Coulomb: the Tsuji law, force clipped; the printed COEFFICIENT_OF_RESTITUTION is the input
    # whose Kratos gamma (Thornton's fit) gives the target, and the printed MaxTimeStep keeps the integrator's error
    # below 1e-4
    need("kratos")
    from derivation.applications.dem.kratos import kratos

    p = kratos(0.6, 1.5, 7e10, 0.25, [0.005], 2500.0, wall=wall)
    r = measure("kratos", p.text, 1.5, [0.005], [2500.0], wall=1 if wall else None, phase=0.3)
    assert abs(r["eps"] - 0.6) < TOL, r
    assert r["version"] == "10.4.4"


@pytest.mark.slow
def test_kratos_random_materials_pairs_and_targets():
    need("kratos")
    from derivation.applications.dem.kratos import kratos

    rng = np.random.default_rng(300)
    targets, radii, dens, Y, nu, g = two_random_types(rng, 0.3, 0.97)
    p = kratos(targets, g, Y, nu, radii, dens, friction=0.3)
    for pair, eps in zip(((1, 1), (1, 2), (2, 2)), targets, strict=True):
        r = measure("kratos", p.text, g, radii, dens, pair=pair, phase=float(rng.uniform(0, 1)))
        assert abs(r["eps"] - eps) < TOL, (pair, eps, r)


def test_kratos_wall_contacts_need_a_search_every_step():
    # with Kratos's default NeighbourSearchFrequency of 50 a sphere-wall contact starts up to 50 steps late and eps
    # comes out too high; the snippet's 1 gives the target
    need("kratos")
    from derivation.applications.dem.kratos import kratos

    p = kratos(0.5, 1.0, 2e11, 0.3, [0.01], 7800.0, wall=True)
    doc = json.loads(p.text)
    assert doc["ProjectParameters.json"]["NeighbourSearchFrequency"] == 1
    doc["ProjectParameters.json"]["NeighbourSearchFrequency"] = 50
    late = measure("kratos", json.dumps(doc), 1.0, [0.01], [7800.0], wall=1, phase=0.3)
    right = measure("kratos", p.text, 1.0, [0.01], [7800.0], wall=1, phase=0.3)
    assert abs(right["eps"] - 0.5) < TOL and late["eps"] - 0.5 > 1e-3, (late, right)


# --- MercuryDPM: no package; a source build named by DERIVATION_MERCURYDPM (README), else skipped, in CI too ---


def need_mercurydpm():
    if not available("mercurydpm"):
        pytest.skip("no MercuryDPM build here (set DERIVATION_MERCURYDPM to one, see the README)")


def test_the_mercurydpm_build_is_the_measured_one():
    need_mercurydpm()
    assert version("mercurydpm") == measured_version("mercurydpm") == measured_version("mercurydpm/wall")


def test_the_mercurydpm_snippet_compiles_as_printed(tmp_path):
    # the printed driver file itself, its placeholder a comment line: no line moved, nothing added
    need_mercurydpm()
    import subprocess

    from derivation.applications.dem.mercurydpm import mercurydpm

    root = os.environ["DERIVATION_MERCURYDPM"]
    for wall, friction in ((False, None), (True, 0.4)):
        (tmp_path / "calibrated.cpp").write_text(mercurydpm([0.7, 0.8, 0.9] + [0.6, 0.5] * wall, 1.0, [2e11, 7e10],
                                                            [0.3, 0.33], [0.01, 0.02], [7800, 2700], wall=wall,
                                                            friction=friction).text)
        r = subprocess.run(["g++", "-std=c++17", "-fsyntax-only", "-DUNIX", f"-I{root}/src/Kernel",
                            f"-I{root}/build/Kernel", str(tmp_path / "calibrated.cpp")], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr[-2000:]


@pytest.mark.parametrize("wall", [False, True])
def test_mercurydpm_snippet_gives_the_target(wall):
    # HertzianBSHPViscoelasticSpecies clips the force: A calibrated for the criterion force, the time step from the
    # integrator error measured in the build; strong damping
    need_mercurydpm()
    from derivation.applications.dem.mercurydpm import mercurydpm

    p = mercurydpm(0.35, 1.5, 7e10, 0.25, [0.005], 2500.0, wall=wall)
    r = measure("mercurydpm", p.text, 1.5, [0.005], [2500.0], wall=1 if wall else None, phase=0.3)
    assert abs(r["eps"] - 0.35) < TOL, r
    assert r["version"] == measured_version("mercurydpm")


@pytest.mark.slow
def test_mercurydpm_random_materials_pairs_walls_and_speeds():
    need_mercurydpm()
    from derivation.applications.dem.mercurydpm import mercurydpm

    rng = np.random.default_rng(400)
    targets, radii, dens, Y, nu, g = two_random_types(rng, 0.15, 0.97)
    walls = [float(x) for x in rng.uniform(0.15, 0.97, 2)]
    faster = 3 * g
    p = mercurydpm(targets + walls, g, Y, nu, radii, dens, velocities=[faster], wall=True, friction=0.3)
    for pair, eps in zip(((1, 1), (1, 2), (2, 2)), targets, strict=True):
        r = measure("mercurydpm", p.text, g, radii, dens, pair=pair, phase=float(rng.uniform(0, 1)))
        assert abs(r["eps"] - eps) < TOL, (pair, eps, r)
    for k, eps in zip((1, 2), walls, strict=True):
        r = measure("mercurydpm", p.text, g, radii, dens, wall=k, phase=float(rng.uniform(0, 1)))
        assert abs(r["eps"] - eps) < TOL, (k, eps, r)
    # at the other speed the snippet covers: the eps the law gives there (predicted), within the tolerance
    row = next(q for q in p.parameters.predictions if q["contact"] == "1-2" and q["g"] == faster)
    r = measure("mercurydpm", p.text, faster, radii, dens, pair=(1, 2), phase=0.6)
    assert abs(r["eps"] - row["eps"]) < TOL, (row, r)


def test_mercurydpm_refuses_the_criterion_xi_in_one_line():
    args = ("calibrate", "--eps", "0.8", "--g", "1", "--young", "2e11", "--poisson", "0.3", "--radius", "0.01",
            "--density", "7800", "--for", "mercurydpm")
    r = run_cli(*args, "--criterion", "xi")
    assert r.returncode == 2 and r.stdout == "" and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert "--criterion" in r.stderr and "HertzianBSHPViscoelasticInteraction.cc:131" in r.stderr
    r = run_cli(*args)
    assert r.returncode == 0 and "criterion force" in r.stdout
