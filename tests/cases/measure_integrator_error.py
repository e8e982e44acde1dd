"""Measure the error in eps that a real DEM code's integrator adds, against steps per collision and phase.

Writes ``derivation/data/integrator_error.json`` (read by :mod:`derivation.applications.timestep`):
``python tests/cases/measure_integrator_error.py [CODE ...]`` (a minute or two per code; needs the codes).

For each target eps the snippet that ``derivation calibrate --for CODE`` prints (exact damping for the target)
is run in the installed code at N = 100 ... 1600 timesteps per collision and four phases of the contact start
within a step.  The error ``eps_code - target`` is first order in the step, ``K(eps) / N`` with a
phase-dependent spread; the file records every measurement and ``K(eps) = max over N and phases of
|error| N``, the envelope the printed timestep is chosen from.
"""

import dataclasses
import json
import re
import sys
from pathlib import Path

from derivation.applications import timestep as timestep_module
from derivation.applications.dem import kratos as kratos_module
from derivation.applications.dem import mercurydpm as mercurydpm_module
from derivation.applications.dem.lammps import lammps, lammps_linear, lammps_tsuji
from derivation.applications.dem.liggghts import liggghts, liggghts_linear
from derivation.applications.dem.yade import yade_2023, yade_dmt
from derivation.applications.runners import measure, version

OUT = Path(__file__).resolve().parents[2] / "derivation" / "data" / "integrator_error.json"
TARGETS = (0.1, 0.2, 0.3, 0.45, 0.6, 0.75, 0.9, 0.95, 0.99)
STEPS = (100, 200, 400, 800, 1600)
PHASES = (0.0, 0.25, 0.5, 0.75)
#: Yade's adhesive law: its error moves with the phase by more than the four above see (measured: 2e-4 at a
#: fifth phase where the four gave 1e-4), so eight
PHASES_DENSE = tuple(k / 8 for k in range(8))
#: Kratos starts a process of a few seconds for every collision: three step counts (its error is first order there)
STEPS_KRATOS = (100, 400, 1600)
G, R, DENSITY, Y, NU = 2.0, 0.01, 7800.0, 2e11, 0.3
#: code -> {criterion: (setting, snippet of a target)}
SETTINGS = {
    "lammps": {c: ("pair_style granular, hertz/material + damping viscoelastic"
                   + (" limit_damping" if c == "force" else "") + ", fix nve/sphere",
                   lambda e, c=c: lammps(e, G, Y, NU, [R], DENSITY, criterion=c).text) for c in ("xi", "force")},
    "liggghts": {c: (f"pair_style gran model hertz tangential history{' limitForce on' if c == 'force' else ''}, "
                     "fix nve/sphere (the Tsuji law)", lambda e, c=c: liggghts(e, G, Y, NU, [R], DENSITY, criterion=c).text)
                 for c in ("xi", "force")},
    "lammps/tsuji": {c: ("pair_style granular, hertz/material + damping coeff_restitution"
                         + (" limit_damping" if c == "force" else "") + ", fix nve/sphere (the Tsuji law)",
                         lambda e, c=c: lammps_tsuji(e, G, Y, NU, [R], DENSITY, criterion=c).text)
                     for c in ("xi", "force")},
    "lammps/hooke": {c: ("pair_style granular, hooke + damping coeff_restitution"
                         + (" limit_damping" if c == "force" else "") + ", fix nve/sphere (the linear law)",
                         lambda e, c=c: lammps_linear(e, G, Y, NU, [R], DENSITY, criterion=c).text)
                     for c in ("xi", "force")},
    "liggghts/hooke": {c: (f"pair_style gran model hooke tangential history{' limitForce on' if c == 'force' else ''}, "
                           "fix nve/sphere (the linear law)",
                           lambda e, c=c: liggghts_linear(e, G, Y, NU, [R], DENSITY, criterion=c).text)
                       for c in ("xi", "force")},
    "yade": {"force": ("Ip2_FrictMat_FrictMat_MindlinPhys(en) (Thornton's fit) + Law2_ScGeom_MindlinPhys_Mindlin, "
                       "NewtonIntegrator (the Tsuji law, force clipped)",
                       lambda e: yade_2023(e, G, Y, NU, [R], DENSITY).text)},
    # Kratos: a pair, and a sphere on a wall (a contact of another kind, measured apart); the time step is set
    # below for each N
    "kratos": {"force": (f"{kratos_module.KRATOS_LAW}, Symplectic_Euler (the Tsuji law, force clipped), a pair",
                         lambda e: kratos_module.parameters(e, G, Y, NU, [R], DENSITY, timestep=1e-9))},
    "kratos/wall": {"force": (f"{kratos_module.KRATOS_LAW}, Symplectic_Euler (the Tsuji law, force clipped), a sphere "
                              "on a wall (RigidFace3D3N)",
                              lambda e: kratos_module.parameters(e, G, Y, NU, [R], DENSITY, wall=True, timestep=1e-9))},
    # MercuryDPM (a source build, DERIVATION_MERCURYDPM): the driver file, compiled once per time step
    "mercurydpm": {"force": ("HertzianBSHPViscoelasticSpecies, velocity Verlet (the viscoelastic law, force clipped), "
                             "a pair", lambda e: mercurydpm_module.parameters(e, G, Y, NU, [R], DENSITY, timestep=1e-9))},
    "mercurydpm/wall": {"force": ("HertzianBSHPViscoelasticSpecies, velocity Verlet (the viscoelastic law, force "
                                  "clipped), a sphere on a wall (InfiniteWall)",
                                  lambda e: mercurydpm_module.parameters(e, G, Y, NU, [R], DENSITY, wall=True,
                                                                         timestep=1e-9))},
    # MercuryDPM's adhesive snippet (the Tsuji law with DMT's pull and the reversible tail): its own law, with the
    # attraction's kinks at contact and at the tail's end; at a sticky powder (ADHESIVE below)
    "mercurydpm/dmt": {"xi": ("HertzianViscoelasticReversibleAdhesiveSpecies, velocity Verlet (the Tsuji law with "
                              "DMT's pull and the reversible tail), a pair",
                              lambda e: mercurydpm_module.mercurydpm_dmt(e, *ADHESIVE_MATERIAL).parameters)},
    "mercurydpm/dmt-wall": {"xi": ("HertzianViscoelasticReversibleAdhesiveSpecies, velocity Verlet (the Tsuji law "
                                   "with DMT's pull and the reversible tail), a sphere on a wall (InfiniteWall)",
                                   lambda e: mercurydpm_module.mercurydpm_dmt(e, *ADHESIVE_MATERIAL,
                                                                              wall=True).parameters)},
    # Yade's DMT law (includeAdhesion: the Tsuji law not clipped, the viscous force capped at the attraction in
    # tension, the contact ending at zero overlap): its own error, three times the clipped law's at eps = 0.84
    "yade/dmt": {"xi": ("Ip2_FrictMat_FrictMat_MindlinPhys(en, gamma) + Law2_ScGeom_MindlinPhys_Mindlin("
                        "includeAdhesion=True), NewtonIntegrator, a pair",
                        lambda e: yade_dmt(e, *ADHESIVE_MATERIAL).text)},
    "yade/dmt-wall": {"xi": ("Ip2_FrictMat_FrictMat_MindlinPhys(en, gamma) + Law2_ScGeom_MindlinPhys_Mindlin("
                             "includeAdhesion=True), NewtonIntegrator, a sphere on a wall (Ig2_Wall_Sphere_ScGeom("
                             "hertzian=True))", lambda e: yade_dmt(e, *ADHESIVE_MATERIAL, wall=True).text)},
    # MercuryDPM's JKR species with the linear law, measured without its pull: the pull switches on and off within
    # a step, a first-order error the snippet bounds apart (mercurydpm_jkr)
    "mercurydpm/jkr": {"xi": ("LinearViscoelasticFrictionJKRAdhesiveSpecies, velocity Verlet (the linear law, its "
                              "pull off), a pair",
                              lambda e: mercurydpm_module.mercurydpm_jkr(e, *JKR_MATERIAL).parameters)},
    "mercurydpm/jkr-wall": {"xi": ("LinearViscoelasticFrictionJKRAdhesiveSpecies, velocity Verlet (the linear law, "
                                   "its pull off), a sphere on a wall (InfiniteWall)",
                                   lambda e: mercurydpm_module.mercurydpm_jkr(e, *JKR_MATERIAL,
                                                                              wall=True).parameters)},
}
#: The adhesive measurements' powder: g (m/s), Y, nu, [R], density, surface energy (J/m^2): 100 um aluminium
#: spheres sticking below about 1 cm/s
ADHESIVE_MATERIAL = (0.1, 7e10, 0.3, [5e-5], 2700.0, 0.05)
#: MercuryDPM's JKR species measured on the same powder without the pull
JKR_MATERIAL = ADHESIVE_MATERIAL[:5] + (0.0,)
#: The adhesive snippets' targets (with this attraction no damping reaches much lower at g)
ADHESIVE_TARGETS = (0.3, 0.45, 0.6, 0.75, 0.9, 0.95, 0.99)
#: The codes whose parameters are rendered by their module's ``text`` with the time step of each N
RENDERED = {"kratos": kratos_module, "mercurydpm": mercurydpm_module}


def rows_of(code, snippet_of, targets):
    rows = []
    for target in targets:
        module = RENDERED.get(code.split("/")[0])
        if module is not None:  # the parameters, rendered with the time step of each N
            p = snippet_of(target)
            if isinstance(p, mercurydpm_module.ReversibleAdhesive):   # one contact, its own text
                t_c, render = p.collision_time, mercurydpm_module.dmt_text
            elif isinstance(p, mercurydpm_module.JKRAdhesive):
                t_c, render = p.collision_time, mercurydpm_module.jkr_text
            else:   # the contact measured: a wall snippet also holds the (shorter) pair
                t_c = p.collision_time_min if module is kratos_module else max(
                    r["collision_time"] for r in p.predictions
                    if r["contact"].endswith("wall") == code.endswith("/wall"))
                render = module.text
            steps = STEPS_KRATOS if module is kratos_module else STEPS
            texts = {n: render(dataclasses.replace(p, timestep=t_c / n)) for n in steps}
        else:
            snippet = snippet_of(target)
            t_c = float(re.search(r"shortest collision at the (?:velocities|speeds) given: (\S+) s", snippet).group(1))
            texts = {n: re.sub(r"^O.dt = \S+", f"O.dt = {t_c / n!r}",
                               re.sub(r"^timestep \S+", f"timestep {t_c / n!r}", snippet, flags=re.M), flags=re.M)
                     for n in STEPS}
        for n in texts:
            text = texts[n]
            g, radius, density = (ADHESIVE_MATERIAL[0], ADHESIVE_MATERIAL[3][0], ADHESIVE_MATERIAL[4]) \
                if "/dmt" in code or "/jkr" in code else (G, R, DENSITY)
            for phase in PHASES_DENSE if code.startswith("yade/") else PHASES:
                r = measure(code.split("/")[0], text, g, [radius], [density], phase=phase,
                            wall=1 if code.endswith("wall") else None)
                rows.append({"target": target, "N": n, "phase": phase, "error": r["eps"] - target,
                             "steps": r["steps_per_collision"]})
                print(code, target, n, phase, f"{r['eps'] - target:+.3e}", flush=True)
    return rows


def envelope(rows, targets):
    return {str(t): max(abs(r["error"]) * r["N"] for r in rows if r["target"] == t) for t in targets}


if __name__ == "__main__":
    doc = json.loads(OUT.read_text(encoding="utf-8")) if OUT.exists() else {}
    for code in sys.argv[1:] or list(SETTINGS):
        entry = {"version": version(code.split("/")[0])}
        # a code measured for the first time: its snippets name the version measured
        timestep_module.MEASURED.setdefault(code.split("/")[0], {"version": entry["version"]})
        for criterion, (setting, snippet_of) in SETTINGS[code].items():
            # a setting measured for the first time: a provisional constant, so that its snippet can be written
            # (the time step is replaced for each N)
            timestep_module.MEASURED.setdefault(code, {"version": entry["version"],
                                                       criterion: {"K": {"0.01": 1.0, "1.0": 1.0}}})
            # the Tsuji law with the force clipped reaches eps down to about 0.2 only
            # (and in Yade 2023.02a up to 0.98454)
            targets = TARGETS if criterion == "xi" else tuple(t for t in TARGETS if t >= 0.25) + (0.25,)
            if code.startswith(("kratos", "mercurydpm")):  # snippets down to eps = 0.1: the envelope must reach
                targets = TARGETS
            if code == "yade" or code.startswith("kratos"):  # Thornton's fit: eps up to 0.98454 (Kratos 0.98407)
                targets = tuple(t for t in targets if t < 0.98) + (0.98,)
            if "/dmt" in code:   # (Yade's en reaches eps up to 0.98454 without adhesion)
                targets = tuple(t for t in ADHESIVE_TARGETS if t < 0.98 or not code.startswith("yade"))
            targets = tuple(sorted(set(targets)))
            rows = rows_of(code, snippet_of, targets)
            g, young, poisson, (radius,), density, gamma = ADHESIVE_MATERIAL if "/dmt" in code else \
                JKR_MATERIAL if "/jkr" in code else (G, Y, NU, (R,), DENSITY, None)
            material = {"g": g, "radius": radius, "density": density, "young": young, "poisson": poisson}
            if gamma is not None:
                material["surface_energy"] = gamma
            entry[criterion] = {"setting": setting, "material": material,
                                "K": envelope(rows, targets), "rows": rows}
        doc[code] = entry
    OUT.write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    print(OUT)
