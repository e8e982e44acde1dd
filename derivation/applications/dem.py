r"""Parameters for DEM codes that implement the viscoelastic Hertz law.

This model's force on each sphere, ``F = m_eff rho (xi^(3/2) + (3/2) A sqrt(xi) xi')``
with ``m_eff rho = (4/3) E_eff sqrt(R_eff)`` (:mod:`derivation.applications.materials`),
is written in the form each code documents:

* **LAMMPS**, ``pair_style granular`` with normal model ``hertz/material E eta_n0 nu``
  and ``damping viscoelastic`` (doc/src/pair_granular.rst): elastic force
  ``(4/3) E_eff R^(1/2) delta^(3/2)`` with ``E_eff`` mixed from ``E`` and ``nu`` as in
  :func:`derivation.applications.materials.effective_modulus`, damping force
  ``eta_n0 m_eff a delta'`` with contact radius ``a = sqrt(R delta)``.  Equal
  forces need ``eta_n0 = (3/2) A rho / sqrt(R_eff) = 2 A E_eff / m_eff``, in
  1/(time distance).  ``eta_n0`` depends on ``m_eff``: one value per pair of
  atom types, exact for spheres of one size per type.  LAMMPS lets the
  normal force become attractive at the end of the contact unless
  ``limit_damping`` is given, which is this model's criterion (contact ends
  at ``delta = 0``); do not add ``limit_damping``.
* **MercuryDPM**, ``HertzianBSHPViscoelasticNormalSpecies``
  (Kernel/Interactions/NormalForceInteractions/HertzianBSHPViscoelasticInteraction.cc):
  ``k = (4/3) E* sqrt(R* delta)``, ``F = max(0, k delta + (3/2) A k delta')``,
  i.e. the same law with ``E* = E_eff`` and dissipation ``A``, except that the
  force is clipped at zero: the particles separate when the force vanishes,
  before ``delta = 0`` (delayed recovery, the criterion ``force``).  That
  changes eps from the term ``u^(5/2)`` on, so :func:`mercurydpm` calibrates A
  for the force criterion, on its certified evaluator (the shipped module),
  and checks it by direct integration; the A it prints differs from this
  model's (criterion ``xi``) A, which it prints beside it.

* **Yade**, ``Ip2_FrictMat_FrictMat_MindlinPhys`` with ``en`` and ``vn`` and
  ``Law2_ScGeom_MindlinPhys_Mindlin`` (pkg/dem/HertzMindlin.cpp): normal force
  ``kno delta^(3/2) + cn delta'`` with ``kno = (4/3) E_eff sqrt(R)``,
  ``cn = (2/3) beta (kno/m_eff)^(-2/5) (3/2) kno sqrt(delta)``, so
  ``(3/2) A = beta rho^(-2/5)`` with ``rho = kno / m_eff``: ``beta = (3/2) A rho^(2/5)``.
  Yade sets ``beta = v*^2 vn^(-1/5)`` where ``v*`` solves ``R(v*) = en`` for its
  Padé fit ``R`` of the restitution function (Müller and Pöschel 2011), and it
  clips the normal force at zero like MercuryDPM.  :func:`yade` therefore
  calibrates A for the force criterion and prints the ``en`` for which Yade's own
  inversion returns exactly that A (``en = R(sqrt(u))``, ``u = beta vn^(1/5)``), with
  ``vn = g``: pasted into Yade it gives this collision, not the small error of
  the Padé fit.  Without ``vn`` Yade uses a constant restitution (Thornton's
  fit): a different law, not offered here.
"""

from __future__ import annotations

import math

from ..arbiter.integration import collide
from ..arbiter.verification import YADE_PADE_3_6
from ..checks import positive
from ..codegen import default_module
from ..model import scaled_velocity
from .calibration import calibrate
from .materials import effective_modulus, rho_from_spheres, sphere_mass

__all__ = ["lammps", "mercurydpm", "yade", "yade_restitution", "CODES"]


def _types(Y, nu, radii, density, wall):
    """Particle types (one per radius), the measured pair and every pair's ``m_eff``, ``R_eff``, ``rho``."""
    radii = [positive(r, "radius") for r in (radii if isinstance(radii, (list, tuple)) else [radii])]
    if not radii:
        raise ValueError("radius must list at least one radius")
    E_eff = effective_modulus(Y, nu)
    masses = [sphere_mass(r, density) for r in radii]
    pairs = []
    for i in range(len(radii)):
        for j in range(i, len(radii)):
            ri, rj, mi, mj = radii[i], radii[j], masses[i], masses[j]
            pairs.append({"i": i + 1, "j": j + 1, "R_eff": ri * rj / (ri + rj), "m_eff": mi * mj / (mi + mj),
                          "rho": rho_from_spheres(Y, nu, ri, mi, rj, mj)})
    walls = [{"i": i + 1, "R_eff": r, "m_eff": m, "rho": rho_from_spheres(Y, nu, r, m)}
             for i, (r, m) in enumerate(zip(radii, masses, strict=True))] if wall else []
    measured = walls[0] if wall else pairs[0]
    return radii, masses, E_eff, pairs, walls, measured


def _timestep(times):
    tmin = min(times)
    return tmin, tmin / 50


def _friction_text(friction, comment):
    if friction is None:
        return f"{comment} friction: none given (--friction MU), so the contacts are frictionless (mu = 0)"
    return f"{comment} friction coefficient mu = {friction!r} (--friction)"


def lammps(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None):
    """LAMMPS ``pair_style granular`` input for spheres of one material, one atom type per radius.

    A is calibrated from ``eps`` at ``g`` for the measured pair: two spheres of
    the first radius, or with ``wall`` one sphere of the first radius on a
    wall.  Every type pair gets its own ``pair_coeff i j`` with
    ``eta_n0 = 2 A E_eff / m_eff`` from that pair's effective mass (LAMMPS's
    default mixing of ``eta_n0`` between types is a geometric mean, which is
    wrong when the masses differ); with ``wall`` one ``fix wall/gran`` per
    type, ``m_eff`` = the sphere's mass.

    Returns
    -------
    dict
        ``A``, ``rho`` (measured pair), ``pairs`` (``eta_n0`` per pair), ``snippet``.

    Examples
    --------
    >>> p = lammps(0.9, 1.0, 2.1e11, 0.3, [0.01, 0.02], 7800)
    >>> [line.split()[:3] for line in p["snippet"].splitlines() if line.startswith("pair_coeff")]
    [['pair_coeff', '1', '1'], ['pair_coeff', '1', '2'], ['pair_coeff', '2', '2']]
    """
    radii, masses, E_eff, pairs, walls, measured = _types(Y, nu, radii, density, wall)
    cal = calibrate(eps, g, measured["rho"], velocities)
    A = cal["A"]
    m = default_module()
    speeds = [g] + [p["g"] for p in cal["predictions"]]
    tangential = ("tangential linear_nohistory 0.0 0.0" if friction is None
                  else f"tangential mindlin NULL 1.0 {friction!r}")
    for p in pairs + walls:
        p["eta_n0"] = 2 * A * E_eff / p["m_eff"]
    tmin, dt = _timestep([m.collision_time(v, A, p["rho"]) for v in speeds for p in pairs + walls])
    what = "one sphere of radius" if wall else "two spheres of radius"
    lines = [
        f"# derivation calibrate: eps = {eps} at g = {g} m/s for {what} {radii[0]} m; Y = {Y}, nu = {nu}, "
        f"density = {density}",
        f"# dissipative constant A = {A!r} s (measured pair: rho = {measured['rho']!r}); eta_n0 = 2 A E_eff / m_eff "
        "for each pair of types",
        f"# E_eff = Y / (2 (1 - nu^2)) = {E_eff!r} Pa; types: " +
        ", ".join(f"{k + 1}: R = {r!r} m, m = {mk:.6g} kg" for k, (r, mk) in enumerate(zip(radii, masses, strict=True))),
        "# LAMMPS mixes eta_n0 between types geometrically, which is wrong when the masses differ: every pair is",
        "# therefore given explicitly.  Keep the default (no limit_damping): the contact then ends at zero overlap,",
        "# as in this model, and eps(g) is the one derivation predicts at every impact velocity.",
        _friction_text(friction, "#"),
        f"# shortest collision at the velocities given: {tmin:.4e} s -> timestep {dt:.3e} s (1/50 of it)",
        "# needs LAMMPS with the GRANULAR package: pair_style granular (since 2019), damping viscoelastic",
        "units si               # before the box is created",
        "atom_style sphere",
        "comm_modify vel yes    # ghost atoms carry velocities (needed by granular pair styles)",
        "# ... create the box and the atoms here (one atom type per radius) ...",
        "pair_style granular",
    ]
    for p in pairs:
        lines.append(f"pair_coeff {p['i']} {p['j']} hertz/material {Y!r} {p['eta_n0']!r} {nu!r} {tangential} "
                     "damping viscoelastic")
    for w in walls:
        lines += [f"group type{w['i']} type {w['i']}",
                  f"fix wall{w['i']} type{w['i']} wall/gran granular hertz/material {Y!r} {w['eta_n0']!r} {nu!r} "
                  f"{tangential} damping viscoelastic zplane 0.0 NULL   # the wall's plane: adapt"]
    if walls:
        lines.append("# the wall has the spheres' material (E_eff as above); see LAMMPS issue 4141 on moduli in fix "
                     "wall/gran")
    lines.append(f"timestep {dt:.3e}")
    return {"code": "lammps", "A": A, "rho": measured["rho"], "eta_n0": measured["eta_n0"], "E_eff": E_eff,
            "m_eff": measured["m_eff"], "R_eff": measured["R_eff"],
            "pairs": pairs, "walls": walls, "collision_time_min": tmin, "snippet": "\n".join(lines)}


def mercurydpm(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None):
    """MercuryDPM ``HertzianBSHPViscoelasticNormalSpecies`` parameters (clipped law, see module doc).

    The species holds the material (``E*`` and the dissipation ``A``); MercuryDPM
    forms each pair's effective mass itself, so one species serves every size
    and the walls (infinite mass) exactly.

    Examples
    --------
    >>> p = mercurydpm(0.9, 1.0, 2.1e11, 0.3, 0.01, 7800)
    >>> p["A"] > p["A_this_model"]
    True
    """
    radii, masses, E_eff, pairs, walls, measured = _types(Y, nu, radii, density, wall)
    rho = measured["rho"]
    A_model = calibrate(eps, g, rho)["A"]
    A = calibrate(eps, g, rho, criterion="force")["A"]
    rows = []
    for v in velocities:
        v = positive(v, "at")
        e_clip, t_clip, _ = collide(v, A, rho, criterion="force")
        rows.append({"g": v, "eps": e_clip, "collision_time": t_clip})
    m = default_module()
    tmin, dt = _timestep([m.collision_time(v, A, p["rho"]) for v in [g] + [r["g"] for r in rows]
                          for p in pairs + walls])
    what = "one sphere on a wall" if wall else "two spheres"
    lines = [
        f"// derivation calibrate: eps = {eps} at g = {g} m/s ({what}, R = {radii[0]} m); Y = {Y}, nu = {nu}, "
        f"density = {density}",
        "// MercuryDPM clips the normal force at zero: the particles part when the force vanishes (criterion force,",
        "// delayed recovery), so A is calibrated for that criterion on derivation's certified evaluator:",
        f"// A = {A!r} s (with the paper's criterion, contact ending at zero overlap: A = {A_model!r} s)",
        "// one species for every size and for walls: MercuryDPM forms each pair's effective mass itself",
        _friction_text(friction, "//"),
        f"// shortest collision at the velocities given: {tmin:.4e} s -> time step {dt:.3e} s (1/50 of it)",
        "// needs MercuryDPM with HertzianBSHPViscoelasticNormalSpecies (Kernel/Species/NormalForceSpecies)",
        "#include \"Mercury3D.h\"",
        "#include \"Species/HertzianBSHPViscoelasticSlidingFrictionSpecies.h\"" if friction is not None
        else "#include \"Species/HertzianBSHPViscoelasticNormalSpecies.h\"",
        ("auto species = speciesHandler.copyAndAddObject(HertzianBSHPViscoelasticSlidingFrictionSpecies());"
         if friction is not None else
         "auto species = speciesHandler.copyAndAddObject(Species<HertzianBSHPViscoelasticNormalSpecies>());"),
        f"species->setDensity({density!r});",
        f"species->setEffectiveElasticModulus({E_eff!r});  // E* = Y / (2 (1 - nu^2)) for one material",
        f"species->setDissipation({A!r});",
    ]
    if friction is not None:
        lines.append(f"species->setSlidingFrictionCoefficient({friction!r});  // set a sliding stiffness too")
    lines.append(f"setTimeStep({dt:.3e});")
    return {"code": "mercurydpm", "A": A, "A_this_model": A_model, "rho": rho, "E_eff": E_eff,
            "m_eff": measured["m_eff"], "R_eff": measured["R_eff"],
            "predictions": rows, "snippet": "\n".join(lines)}


#: Yade's Padé fit of the restitution function of v* (pkg/dem/HertzMindlin.cpp, after Müller and Pöschel 2011)
_YADE_NUM, _YADE_DEN = YADE_PADE_3_6


def yade_restitution(v_star):
    """Yade's ``restitutionCoefficient(v*)``, the fit it inverts to turn ``en`` into ``beta``.

    Examples
    --------
    >>> yade_restitution(0.0)
    1.0
    """
    num = sum(c * v_star**k for k, c in enumerate(_YADE_NUM))
    den = sum(c * v_star**k for k, c in enumerate(_YADE_DEN))
    return num / den


def yade(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None):
    """Yade ``Ip2_FrictMat_FrictMat_MindlinPhys(en, vn)`` parameters (clipped law, see module doc).

    Yade's damping ``beta`` comes from one ``en`` and ``vn`` per material pair,
    so it is exact for the measured pair; pairs of other sizes get the same
    ``beta`` and hence another A (the snippet says by how much).

    Examples
    --------
    >>> p = yade(0.9, 1.0, 2.1e11, 0.3, 0.01, 7800)
    >>> abs(p["en"] - 0.9) < 0.01, p["vn"]
    (True, 1.0)
    """
    radii, masses, E_eff, pairs, walls, measured = _types(Y, nu, radii, density, wall)
    rho = measured["rho"]
    A = calibrate(eps, g, rho, criterion="force")["A"]
    beta = scaled_velocity(1.0, A, rho)  # Yade's beta: u = beta vn^(1/5)
    u = beta * g**0.2
    en = yade_restitution(u**0.5)
    velocities = [positive(v, "at") for v in velocities]
    rows = [{"g": v, "eps": collide(v, A, rho, criterion="force")[0]} for v in velocities]
    tmin, dt = _timestep([collide(v, beta / (1.5 * p["rho"] ** 0.4), p["rho"], criterion="force")[1]
                          for v in [g] + velocities for p in pairs + walls])
    mu = 0.0 if friction is None else friction
    angle = math.atan(mu)
    lines = [
        f"# derivation calibrate: eps = {eps} at g = {g} m/s ({'one sphere on a wall' if wall else 'two spheres'},"
        f" R = {radii[0]} m); Y = {Y}, nu = {nu}, density = {density}",
        "# Yade clips the normal force at zero: A is calibrated for the criterion force (the spheres part when the",
        "# contact force vanishes) on derivation's certified evaluator, checked by direct integration:",
        f"# A = {A!r} s, beta = (3/2) A rho^(2/5) = {beta!r}.  en below is not the measured {eps}: it is the value",
        "# whose inversion by Yade's Pade fit (getVstar) gives exactly this beta, so the collisions are exact.",
        "# Keep vn: without it Yade reads en as a constant restitution (Thornton's fit), a different law.",
    ]
    if len(pairs) + len(walls) > 1:
        others = [p for p in pairs + walls if p is not measured]
        ratio = [(measured["rho"] / p["rho"]) ** 0.4 for p in others]
        lines.append(f"# the other pairs (sizes, walls) share beta, so their A differs from the measured pair's by a factor "
                     f"{min(ratio):.4g} to {max(ratio):.4g} (A ~ rho^(-2/5))")
    lines += [
        _friction_text(friction, "#") + (f": frictionAngle = atan(mu) = {angle!r}" if friction is not None else ""),
        f"# shortest collision at the velocities given: {tmin:.4e} s -> O.dt = {dt:.3e} s (1/50 of it)",
        "# needs Yade 2024.02a or later (vn of Ip2_FrictMat_FrictMat_MindlinPhys)",
        f"mat = O.materials.append(FrictMat(young={Y!r}, poisson={nu!r}, density={density!r}, frictionAngle={angle!r}))",
        f"ip2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=MatchMaker(algo='val', val={en!r}), vn=MatchMaker(algo='val', "
        f"val={g!r}))",
        "law = Law2_ScGeom_MindlinPhys_Mindlin()",
        "# O.engines = [..., InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()], [ip2], [law]), ...]",
        f"O.dt = {dt:.3e}",
    ]
    return {"code": "yade", "A": A, "beta": beta, "en": en, "vn": g, "rho": rho, "E_eff": E_eff,
            "m_eff": measured["m_eff"], "R_eff": measured["R_eff"],
            "predictions": rows, "snippet": "\n".join(lines)}


CODES = {"lammps": lammps, "mercurydpm": mercurydpm, "yade": yade}
