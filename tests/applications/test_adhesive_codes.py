"""The adhesive snippets run in the real codes (LAMMPS dmt and jkr, Kratos DMT and JKR, LIGGGHTS cohesion sjkr and
sjkr2, Yade DMT, MercuryDPM's reversible adhesion where a build is named): eps within the
tolerance of the printed timestep at materials the snippets were not written for, sticking below the predicted
sticking velocity and not above it, and what each code does with its restitution input when adhesion is on."""


import numpy as np
import pytest

from derivation.adhesion import JKRContact, adhesive_term
from derivation.applications.dem.kratos import kratos_dmt, kratos_jkr
from derivation.applications.dem.lammps import lammps_dmt, lammps_jkr
from derivation.applications.dem.liggghts import liggghts_cohesion
from derivation.applications.dem.mercurydpm import far_eps, mercurydpm_dmt, mercurydpm_jkr
from derivation.applications.dem.yade import yade_dmt
from derivation.applications.materials import effective_modulus
from derivation.applications.runners import measure
from derivation.arbiter.adhesion import collide_adhesive, collide_jkr
from derivation.arbiter.integration import collide
from derivation.model import MODELS
from tests.applications.test_dem_codes import need, need_mercurydpm

pytestmark = pytest.mark.slow


def _materials(seed):
    # fine powders: 20-200 um, 1-100 GPa; adhesion strong enough to stick at centimetres per second
    rng = np.random.default_rng(seed)
    R = float(10 ** rng.uniform(-4.7, -3.7))
    D = float(rng.uniform(1000, 8000))
    Y = float(10 ** rng.uniform(9, 11))
    nu = float(rng.uniform(0.2, 0.4))
    return R, D, Y, nu


#: (code, adhesive law, seed of the material, a sphere on a wall): each code's pair and wall, each at its own powder
#: (Yade's pair runs in the adhesive audit's rows, its wall here)
CASES = [("lammps", "dmt", 0, False), ("lammps", "jkr", 7, True), ("kratos", "dmt", 5, True), ("kratos", "jkr", 6, False),
         ("liggghts", "sjkr", 2, False), ("liggghts", "sjkr2", 3, True), ("yade", "dmt", 4, True),
         ("mercurydpm", "dmt", 8, False), ("mercurydpm", "dmt", 9, True), ("mercurydpm", "jkr", 10, False),
         ("mercurydpm", "jkr", 11, True)]


def _snippet(code, law, eps, g, Y, nu, R, D, wall):
    if code in ("lammps", "kratos", "yade", "mercurydpm"):
        gamma = 0.02 * Y / 7e10 * (R / 5e-5) ** 0.2    # stickiness of the order of the material's stiffness
        write = {"dmt": lammps_dmt, "jkr": lammps_jkr}[law] if code == "lammps" else \
            {"kratos": {"dmt": kratos_dmt, "jkr": kratos_jkr}[law], "yade": yade_dmt,
             "mercurydpm": {"dmt": mercurydpm_dmt, "jkr": mercurydpm_jkr}[law]}[code]
        return write(eps, g, Y, nu, [R], D, gamma, wall=wall), gamma
    K = 3e8 * (Y / 7e10) ** 0.5
    return liggghts_cohesion(eps, g, Y, nu, [R], D, K, wall=wall, cohesion=law), K


@pytest.mark.parametrize("code, law, seed, wall", CASES,
                         ids=[f"{c}-{a}-{s}-{'wall' if w else 'pair'}" for c, a, s, w in CASES])
def test_the_printed_snippet_gives_the_target_and_sticks_below_g_sticking(code, law, seed, wall):
    need_mercurydpm() if code == "mercurydpm" else need(code)
    R, D, Y, nu = _materials(seed)
    eps, g = 0.75, 0.1
    snippet, value = _snippet(code, law, eps, g, Y, nu, R, D, wall)
    p = snippet.parameters
    where = {"wall": 1} if wall else {}
    r = measure(code, snippet.text, g, [R], [D], **where)
    assert not r["stuck"] and abs(r["eps"] - eps) < 1e-4, (r, p)
    # the sticking velocity: the contact lasts below it, ends above it with
    # the eps that the integration predicts there (the integrator's error grows where eps is steep in g)
    model = MODELS["viscoelastic" if code == "lammps" else "linear" if code == "mercurydpm" and law == "jkr" else
                   "tsuji"]
    damping, stiffness = (p.A, p.rho) if code == "lammps" else (p.c, p.k)
    if law == "jkr" and code == "lammps":
        contact = JKRContact(p.E_eff, p.R_eff, value, p.m_eff)

        def predict(v):
            return collide_jkr(v, damping, stiffness, contact, model).eps
    else:
        # Kratos's and MercuryDPM's JKR: their own laws
        kind = law if code == "liggghts" else f"jkr-{code}" if law == "jkr" else "dmt"
        term = adhesive_term(kind, value, R, None if wall else R, modulus=effective_modulus(Y, nu)).per_mass(p.m_eff)

        def predict(v):
            if code == "mercurydpm" and law == "dmt":   # eps outside MercuryDPM's tail, met at sqrt(v^2 + T)
                return far_eps(lambda w: collide_adhesive(w, damping, stiffness, term, model), v, p.tail_energy)
            return collide_adhesive(v, damping, stiffness, term, model, clip=code == "kratos", cap=code == "yade").eps
    # stuck: the contact still on after ten times the steps of the collision at g (and at least 5 000)
    below = measure(code, snippet.text, 0.95 * p.g_sticking, [R], [D],
                    max_steps=max(5000, 10 * r["steps_per_collision"]), **where)
    assert below["stuck"], below
    above = measure(code, snippet.text, 1.2 * p.g_sticking, [R], [D], max_steps=2000000, **where)
    predicted = predict(1.2 * p.g_sticking)
    assert not above["stuck"] and abs(above["eps"] - predicted) < 1e-3, (above, predicted)


def test_mercurydpm_without_adhesion_is_the_tsuji_law():
    # --surface-energy 0: the snippet's reversible adhesion pulls with 0 and reaches 0 (k_a = 1 N/m: MercuryDPM
    # stops at k_a = 0), so MercuryDPM runs the Tsuji law and gives the target
    need_mercurydpm()
    p = mercurydpm_dmt(0.8, 0.05, 7e10, 0.3, [5e-5], 2700.0, 0.0)
    assert p.parameters.reach == 0.0 and p.parameters.g_sticking == 0.0
    assert abs(measure("mercurydpm", p.text, 0.05, [5e-5], [2700.0])["eps"] - 0.8) < 1e-4


def test_mercurydpm_jkr_species_pulls_with_jkr_s_pull_off_force_and_no_tail():
    # JKRAdhesiveSpecies' pull is (3/2) pi surfaceEnergy R_eff while the spheres overlap (JKRAdhesiveInteraction.cc:
    # 97-100): with surfaceEnergy = gamma instead of 2 gamma eps misses the target; its tail beyond contact
    # (lines 101-102) is never reached (no interaction distance set): any adhesion stiffness gives the same eps
    need_mercurydpm()
    p = mercurydpm_jkr(0.8, 0.05, 7e10, 0.3, [5e-5], 2700.0, 0.05)
    base = measure("mercurydpm", p.text, 0.05, [5e-5], [2700.0])["eps"]
    assert abs(base - 0.8) < 1e-4
    line = f"s1->setSurfaceEnergy({p.parameters.mercury_surface_energy!r});"
    assert line in p.text
    for k_a in (1.0, 1e4):
        tail = p.text.replace(line, line + f" s1->setAdhesionStiffness({k_a!r});")
        assert measure("mercurydpm", tail, 0.05, [5e-5], [2700.0])["eps"] == base
    half = p.text.replace(line, f"s1->setSurfaceEnergy({p.parameters.surface_energy!r});")
    assert measure("mercurydpm", half, 0.05, [5e-5], [2700.0])["eps"] - 0.8 > 5e-3
    # JKRAdhesiveSpecies::mix leaves the mixed species' surface energy 0 (JKRAdhesiveSpecies.cc:93-97): two like
    # types of this species collide as the linear law without the pull (hence one type per snippet)
    species = [x.strip() for x in p.text.splitlines() if x.strip().startswith(("auto s1", "s1->"))]
    q = p.parameters
    mixed = p.text.replace(line, line + "\n" + "\n".join(x.replace("s1", "s2") for x in species)
                           + f"\nspeciesHandler.getMixedObject(s1, s2)->setStiffness({q.stiffness!r});"
                           + f"\nspeciesHandler.getMixedObject(s1, s2)->setDissipation({q.dissipation!r});")
    without = collide(0.05, q.c, q.k, model=MODELS["linear"])[0]
    pair = measure("mercurydpm", mixed, 0.05, [5e-5, 5e-5], [2700.0, 2700.0], pair=(1, 2))["eps"]
    assert abs(pair - without) < 1e-4 and without - 0.8 > 1e-2


@pytest.mark.parametrize("law, model", [("dmt", "tsuji"), ("jkr", "linear")])
def test_mercurydpm_surface_energy_from_a_measured_sticking_velocity(law, model):
    # calibrate --g-sticking G --for mercurydpm: the snippet's spheres stick in the build just below G and part
    # just above it (for DMT G is the speed outside MercuryDPM's tail: the contact's own g_s would be 11 % off)
    import json

    from tests.conftest import run_cli

    need_mercurydpm()
    r = run_cli("calibrate", "--eps", "0.8", "--g", "0.05", "--young", "7e10", "--poisson", "0.3", "--radius", "5e-5",
                "--density", "2700", "--adhesion", law, "--g-sticking", "0.01", "--for", "mercurydpm", "--model", model,
                "--format", "json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert float(d["g_sticking"]) == pytest.approx(0.01, rel=1e-6)
    text = d["snippet"]
    assert measure("mercurydpm", text, 0.05, [5e-5], [2700.0])["eps"] == pytest.approx(0.8, abs=1e-4)
    assert measure("mercurydpm", text, 0.0098, [5e-5], [2700.0], max_steps=400000)["stuck"]
    assert not measure("mercurydpm", text, 0.0102, [5e-5], [2700.0])["stuck"]


def test_kratos_cohesion_is_twice_the_surface_energy():
    # Kratos 10.4.4's DMT force is 2 pi PARTICLE_COHESION R_eff (DEM_D_DMT_cohesive_law.cpp, whose comment calls
    # PARTICLE_COHESION the surface energy): with PARTICLE_COHESION = gamma the attraction is half LAMMPS's
    # 4 pi gamma R_eff and eps misses the target by 1e-2; the snippet's 2 gamma meets it
    import json

    need("kratos")
    p = kratos_dmt(0.8, 0.05, 7e10, 0.3, [5e-5], 2700.0, 0.05)
    doc = json.loads(p.text)
    doc["MaterialsDEM.json"]["material_relations"][0]["Variables"]["PARTICLE_COHESION"] = 0.05
    assert abs(measure("kratos", p.text, 0.05, [5e-5], [2700.0])["eps"] - 0.8) < 1e-4
    assert abs(measure("kratos", json.dumps(doc), 0.05, [5e-5], [2700.0])["eps"] - 0.8) > 5e-3


def test_the_adhesive_audit_rows_are_what_the_installed_codes_do():
    # each code's restitution input with adhesion on, at an input the committed file does not hold: LAMMPS refuses
    # (src/GRANULAR/granular_model.cpp:271), LIGGGHTS's damping ignores the cohesion (eps below e, as the
    # integration of the Tsuji law of e with the cohesion predicts), Kratos applies its non-adhesive conversion,
    # Yade too and caps the viscous force at the attraction in tension (without the cap: 0.10 lower at e = 0.5),
    # MercuryDPM (where a build is named) too, its reversible adhesion's tail beyond contact taking more;
    # within 1e-3: the snippets' steps are set for their own calibrated input, not for this one
    # one row of each code (the committed file holds every row at five inputs, checked in test_adhesive_audit.py)
    from derivation.applications.adhesive_audit import ADHESIVE_AUDIT, adhesive_audit

    for code in ("lammps", "liggghts", "kratos", "yade"):
        need(code)
    first = {}
    for row in ADHESIVE_AUDIT:
        first.setdefault(row.code, row.setting)
    rows = adhesive_audit(targets=(0.6,), run=True, settings=set(first.values()))
    assert {r["code"] for r in rows} == {"lammps", "liggghts", "kratos", "yade", "mercurydpm"} and len(rows) == 5
    for r in rows:
        if r["code"] == "mercurydpm" and r["measured"] is None:   # no build named here (DERIVATION_MERCURYDPM)
            continue
        if r["code"] == "lammps":
            assert r["predicted"] is None and r["measured"].startswith("refused: ") and "Cannot use" in r["measured"], r
        else:
            assert abs(r["measured"] - r["predicted"]) < 1e-3 and r["predicted"] < 0.6 - 0.01, r
