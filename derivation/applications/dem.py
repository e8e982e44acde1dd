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
* **MercuryDPM**, ``HertzianBSHPViscoelasticSpecies`` (not run here: no package)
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
  the Padé fit.  Without ``vn`` (Yade 2023.02a, the OS package) ``en`` is a
  constant restitution (Thornton's fit): the Tsuji law with the force clipped,
  which :func:`yade_2023` writes.

* **LIGGGHTS** (:func:`liggghts`, :func:`liggghts_linear`) and LAMMPS's ``damping
  coeff_restitution`` (:func:`lammps_tsuji`, :func:`lammps_linear`): the Tsuji and the
  linear law, whose eps is the input e when the contact ends at zero overlap.
"""

from __future__ import annotations

import math

from ..arbiter.integration import collide
from ..checks import InputError, interval, positive
from ..codegen import model_module
from ..model import MODELS, VISCOELASTIC, scaled_velocity
from .calibration import calibrate, predict
from .conversions import CONVERSIONS, YADE_PADE_3_6, eps_of_u, exact_u, input_for, thornton_betan
from .materials import effective_modulus, rho_from_spheres, sphere_mass
from .timestep import expected_error, measured_version, steps_per_collision

__all__ = ["lammps", "lammps_linear", "lammps_tsuji", "liggghts", "liggghts_linear", "hooke_stiffness", "mercurydpm", "yade", "yade_2023", "yade_restitution", "SNIPPETS",
           "snippet_writer", "TIMESTEP_CODES"]


def _listed(value, name, n=None):
    items = list(value) if isinstance(value, (list, tuple)) else [value]
    if not items:
        raise InputError(f"{name} must list at least one value")
    if n is not None and len(items) not in (1, n):
        raise InputError(f"{name} must give one value or one per particle type ({n}), got {len(items)}")
    return items * n if (n is not None and len(items) == 1) else items


def _types(Y, nu, radii, density, wall, eps, g, criterion="xi"):
    """Particle types, every pair's (and wall contact's) ``m_eff``, ``R_eff``, ``E_eff``, ``rho`` and calibrated ``A``.

    ``Y``, ``nu``, ``radii``, ``density`` are one value or one per type (types = the longest list).  ``eps`` is
    one value, the measurement on the first pair (type 1 with itself, or with ``wall`` type 1 on the wall), when
    every type has the same material (A is a material constant); otherwise one value per pair in the order
    1-1, 1-2, ..., 1-n, 2-2, ... (then with ``wall`` 1-wall, 2-wall, ...), each measured at ``g``.
    """
    lists = [v for v in (Y, nu, radii, density) if isinstance(v, (list, tuple))]
    n = max([len(v) for v in lists] + [1])
    Ys, nus = _listed(Y, "young", n), _listed(nu, "poisson", n)
    radii, dens = [positive(r, "radius") for r in _listed(radii, "radius", n)], _listed(density, "density", n)
    masses = [sphere_mass(r, d) for r, d in zip(radii, dens, strict=True)]
    kinds = [(float(y), float(v), float(d)) for y, v, d in zip(Ys, nus, dens, strict=True)]
    pairs = []
    for i in range(n):
        for j in range(i, n):
            ri, rj, mi, mj = radii[i], radii[j], masses[i], masses[j]
            pairs.append({"i": i + 1, "j": j + 1, "R_eff": ri * rj / (ri + rj), "m_eff": mi * mj / (mi + mj),
                          "E_eff": effective_modulus(Ys[i], nus[i], Ys[j], nus[j]),
                          "nu": nus[i] if kinds[i] == kinds[j] else 0.5 * (nus[i] + nus[j]),
                          "Y": Ys[i] if kinds[i] == kinds[j] else None,
                          "rho": rho_from_spheres(Ys[i], nus[i], ri, mi, rj, mj, Ys[j], nus[j])})
    walls = [{"i": i + 1, "R_eff": r, "m_eff": mk, "E_eff": effective_modulus(Ys[i], nus[i]), "nu": nus[i], "Y": Ys[i],
              "rho": rho_from_spheres(Ys[i], nus[i], r, mk)}
             for i, (r, mk) in enumerate(zip(radii, masses, strict=True))] if wall else []
    contacts = pairs + walls
    measured = walls[0] if wall else pairs[0]
    eps_list = list(eps) if isinstance(eps, (list, tuple)) else [eps]
    if len(eps_list) == 1:
        if len(set(kinds)) > 1:
            order = ", ".join(f"{p['i']}-{p['j']}" for p in pairs) + "".join(f", {w['i']}-wall" for w in walls)
            raise InputError(f"eps: several materials need one measured eps per pair of types, in the order {order}")
        cal = calibrate(eps_list[0], g, measured["rho"], criterion=criterion)
        for c in contacts:
            c["A"], c["eps"] = cal.damping, None
        measured["eps"] = eps_list[0]
    elif len(eps_list) == len(contacts):
        for c, e in zip(contacts, eps_list, strict=True):
            c["A"], c["eps"] = calibrate(e, g, c["rho"], criterion=criterion).damping, e
    else:
        raise InputError(f"eps must give one value or one per pair ({len(contacts)}), got {len(eps_list)}")
    return {"n": n, "radii": radii, "masses": masses, "Y": Ys, "nu": nus, "density": dens, "kinds": kinds,
            "pairs": pairs, "walls": walls, "measured": measured, "single": len(eps_list) == 1}


def _type_lines(t, comment):
    return [f"{comment} type {k + 1}: R = {t['radii'][k]!r} m, Y = {t['Y'][k]!r} Pa, nu = {t['nu'][k]!r}, "
            f"density = {t['density'][k]!r} kg/m^3, m = {t['masses'][k]:.6g} kg" for k in range(t["n"])]


def _measurement_lines(t, eps, g, comment, criterion):
    what = "one sphere of type 1 on a wall" if t["walls"] and t["single"] else "two spheres of type 1"
    if t["single"]:
        return [f"{comment} derivation calibrate: eps = {eps} at g = {g} m/s ({what}); one material, so A is shared: "
                f"A = {t['measured']['A']!r} s (criterion {criterion})"]
    return [f"{comment} derivation calibrate: one measured eps per pair at g = {g} m/s, each pair its own A "
            f"(criterion {criterion}):"] + [
        f"{comment}   {c['i']}-{c.get('j', 'wall')}: eps = {c['eps']}, A = {c['A']!r} s" for c in t["pairs"] + t["walls"]]


def _durations(speeds, contacts, criterion):
    # the collision time of every contact at every speed, on the certified module (a speed beyond its range
    # is bad input, named "at")
    return [p.collision_time for c in contacts for p in predict(c["A"], c["rho"], speeds, criterion)]


def _measured_timestep(code, contacts, speeds, criterion, eps_tol):
    """``(shortest collision, timestep, expected error)``: the largest timestep (four significant digits, rounded
    down) that keeps the code's error in eps below ``eps_tol`` for every contact at every speed."""
    rows = [(p.collision_time, p.eps) for c in contacts for p in predict(c["A"], c["rho"], speeds, criterion)]
    dt = _round_down(min(t / steps_per_collision(code, e, eps_tol, criterion) for t, e in rows))
    return min(t for t, _ in rows), dt, max(expected_error(code, e, t / dt, criterion) for t, e in rows)


def _timestep(times):
    tmin = min(times)
    return tmin, tmin / 50


def _friction_text(friction, comment):
    if friction is None:
        return f"{comment} friction: none given (--friction MU), so the contacts are frictionless (mu = 0)"
    return f"{comment} friction coefficient mu = {friction!r} (--friction)"


def lammps(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None, eps_tol=1e-4, criterion="xi"):
    """LAMMPS ``pair_style granular`` input, one atom type per entry of the material lists.

    Every type pair gets its own ``pair_coeff i j`` with ``eta_n0 = 2 A E_eff / m_eff`` from that pair's
    effective mass, modulus and A (LAMMPS's default mixing of ``eta_n0`` between types is a geometric mean,
    which is wrong when the masses differ).  For a pair of unlike materials the ``E`` given to
    ``hertz/material`` is ``2 (1 - nu^2) E_eff`` with the pair's mean ``nu``, so that LAMMPS's
    ``E / (2 (1 - nu^2))`` is the pair's true ``E_eff`` (an explicit ``pair_coeff i j`` overrides LAMMPS's
    mixing).  With ``wall`` one ``fix wall/gran`` per type, ``m_eff`` = the sphere's mass.  ``eps``: see
    :func:`_types`.  The timestep keeps the error that LAMMPS's integrator adds to eps below ``eps_tol`` for
    every contact at every velocity given (:mod:`derivation.applications.timestep`, measured in the installed
    LAMMPS).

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
    t = _types(Y, nu, radii, density, wall, eps, g, criterion=criterion)
    pairs, walls, measured = t["pairs"], t["walls"], t["measured"]
    speeds = [g] + [positive(v, "at") for v in velocities]
    tangential = ("tangential linear_nohistory 0.0 0.0" if friction is None
                  else f"tangential mindlin NULL 1.0 {friction!r}")
    # limit_damping clips the normal force at zero: the criterion force (LAMMPS's default: the contact ends at zero
    # overlap, the criterion xi)
    limit = " limit_damping" if criterion == "force" else ""
    for c in pairs + walls:
        c["eta_n0"] = 2 * c["A"] * c["E_eff"] / c["m_eff"]
        c["E_lammps"] = c["Y"] if c["Y"] is not None else 2 * (1 - c["nu"] ** 2) * c["E_eff"]
    tmin, dt, worst = _measured_timestep("lammps", pairs + walls, speeds, criterion, eps_tol)
    lines = _measurement_lines(t, eps, g, "#", criterion) + _type_lines(t, "#") + [
        "# eta_n0 = 2 A E_eff / m_eff for each pair of types.  LAMMPS mixes eta_n0 between types geometrically,",
        "# which is wrong when the masses differ: every pair is therefore given explicitly."
        + ("  Keep the default (no" if criterion == "xi" else ""),
        ("# limit_damping): the contact then ends at zero overlap, as in this model (criterion xi)." if criterion == "xi"
         else "# limit_damping clips the normal force at zero: the contact ends when it vanishes (criterion force)."),
        _friction_text(friction, "#"),
        f"# shortest collision at the velocities given: {tmin:.4e} s -> timestep {dt!r} s: every contact gets at "
        "least 1.5 K(eps)/tol steps,",
        f"# the error of the integrator of LAMMPS {measured_version('lammps')} in eps measured as K(eps)/N (N steps "
        "per collision); expected",
        f"# error in eps at most {worst:.1e} (tolerance {eps_tol:g}, --eps-tol; derivation.applications.timestep)",
        f"# run as printed in LAMMPS {measured_version('lammps')} (pip install \"lammps[mpi]\"); needs the GRANULAR "
        "package: pair_style granular, damping viscoelastic",
        "units si               # before the box is created",
        "atom_style sphere",
        "comm_modify vel yes    # ghost atoms carry velocities (needed by granular pair styles)",
    ] + (["boundary p p f        # the wall z = 0 needs a non-periodic z (fix wall/gran refuses a periodic one)"]
         if walls else []) + [
        "# ... create the box and the atoms here (one atom type per entry above) ...",
        "pair_style granular",
    ]
    for c in pairs:
        lines.append(f"pair_coeff {c['i']} {c['j']} hertz/material {c['E_lammps']!r} {c['eta_n0']!r} {c['nu']!r} "
                     f"{tangential} damping viscoelastic{limit}")
    for w in walls:
        lines += [f"group type{w['i']} type {w['i']}",
                  f"fix wall{w['i']} type{w['i']} wall/gran granular hertz/material {w['E_lammps']!r} {w['eta_n0']!r} "
                  f"{w['nu']!r} {tangential} damping viscoelastic{limit} zplane 0.0 NULL   # the wall's plane: adapt"]
    if walls:
        lines.append("# the wall has the material of each sphere type; see LAMMPS issue 4141 on moduli in fix wall/gran")
    lines.append(f"timestep {dt!r}")
    return {"code": "lammps", "timestep": dt, "expected_error": worst, "A": measured["A"], "rho": measured["rho"], "eta_n0": measured["eta_n0"],
            "E_eff": measured["E_eff"], "m_eff": measured["m_eff"], "R_eff": measured["R_eff"],
            "pairs": pairs, "walls": walls, "collision_time_min": tmin, "snippet": "\n".join(lines)}


def mercurydpm(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None):
    """MercuryDPM ``HertzianBSHPViscoelasticSpecies`` parameters (force criterion, see module doc; not run here).

    With one material (one ``eps``) a single species serves every size and the walls: MercuryDPM forms
    each pair's effective mass itself.  With several materials (one ``eps`` per pair) each type gets a
    species and each unlike pair its mixed species (``speciesHandler.getMixedObject``) with that pair's
    ``E*`` and A.

    Examples
    --------
    >>> p = mercurydpm(0.9, 1.0, 2.1e11, 0.3, 0.01, 7800)
    >>> p["A"] > p["A_this_model"]
    True
    """
    t = _types(Y, nu, radii, density, wall, eps, g, criterion="force")
    pairs, walls, measured = t["pairs"], t["walls"], t["measured"]
    rho = measured["rho"]
    A = measured["A"]
    A_model = calibrate(measured["eps"] if measured["eps"] is not None else eps, g, rho).damping
    rows = []
    for v in velocities:
        v = positive(v, "at")
        e_clip, t_clip, _ = collide(v, A, rho, criterion="force")
        rows.append({"g": v, "eps": e_clip, "collision_time": t_clip})
    tmin, dt = _timestep(_durations([g] + [r["g"] for r in rows], pairs + walls, "force"))
    # the species classes that exist (Kernel/Species/HertzianBSHPViscoelasticSpecies.h and ...MindlinSpecies.h of
    # kuwt/MercuryDPM_fork @af75c633; the self-test Drivers/SelfTests/Interactions/
    # HertzianBSHPInteractionTwoParticleElasticCollisionSelfTest.cpp uses the first): a species has a density; a
    # bare normal-force species has none and cannot be added to the species handler
    species = "HertzianBSHPViscoelasticMindlinSpecies" if friction is not None else "HertzianBSHPViscoelasticSpecies"
    lines = _measurement_lines(t, eps, g, "//", "force") + _type_lines(t, "//") + [
        "// MercuryDPM clips the normal force at zero: the particles part when the force vanishes (criterion force,",
        "// delayed recovery), so A is calibrated for that criterion on derivation's certified evaluator",
        f"// (with the paper's criterion, contact ending at zero overlap, the first pair would have A = {A_model!r} s)",
        _friction_text(friction, "//"),
        f"// shortest collision at the velocities given: {tmin:.4e} s -> time step {dt:.3e} s (1/50 of it; the error of",
        "// MercuryDPM's integrator is not measured here: at 1/50 LAMMPS's adds 4e-4 to 4e-3, see derivation audit)",
        f"// written from MercuryDPM's source (kuwt/MercuryDPM_fork @af75c633, Kernel/Species/{species}.h); not run here",
        "// (MercuryDPM has no package): compile it in a driver as the self-test HertzianBSHPInteractionTwoParticle-",
        "// ElasticCollisionSelfTest.cpp does, the lines below inside setupInitialConditions()",
        "#include \"Mercury3D.h\"",
        f"#include \"Species/{species}.h\"",
    ]
    n_species = 1 if t["single"] else t["n"]
    for k in range(n_species):
        own = next(c for c in pairs if c["i"] == k + 1 and c["j"] == k + 1)
        lines += [f"auto s{k + 1} = speciesHandler.copyAndAddObject({species}());"
                  + ("  // every type and the walls" if t["single"] else f"  // type {k + 1}"),
                  f"s{k + 1}->setDensity({t['density'][k]!r});",
                  f"s{k + 1}->setEffectiveElasticModulus({own['E_eff']!r});  // E* of like pairs: Y / (2 (1 - nu^2))",
                  f"s{k + 1}->setDissipation({own['A']!r});"]
        if friction is not None:
            lines.append(f"s{k + 1}->setSlidingFrictionCoefficient({friction!r});  // set a sliding stiffness too")
    if not t["single"]:
        for c in pairs:
            if c["i"] != c["j"]:
                lines += [f"speciesHandler.getMixedObject(s{c['i']}, s{c['j']})->setEffectiveElasticModulus({c['E_eff']!r});",
                          f"speciesHandler.getMixedObject(s{c['i']}, s{c['j']})->setDissipation({c['A']!r});"]
        if walls:
            lines.append("// walls: give each wall the species of the type whose wall contact was measured")
    lines.append(f"setTimeStep({dt:.3e});")
    return {"code": "mercurydpm", "A": A, "A_this_model": A_model, "rho": rho, "E_eff": measured["E_eff"],
            "m_eff": measured["m_eff"], "R_eff": measured["R_eff"], "predictions": rows, "pairs": pairs,
            "snippet": "\n".join(lines)}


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


#: The Yade release the tests run (the OS package ``yade``); ``yade@2024.02a`` is the first with ``vn``.
YADE_INSTALLED = "2023.02a"
YADE_VN = "2024.02a"


def yade(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None):
    """Yade ``Ip2_FrictMat_FrictMat_MindlinPhys(en, vn)`` parameters (force criterion, see module doc).

    Yade's damping ``beta`` comes from one ``en`` and ``vn`` per material pair (``MatchMaker``), so each
    pair of materials is exact; sizes of one material share ``beta`` and hence get another A (the snippet
    says by how much).  Several materials: one ``FrictMat`` per type, ``en`` per pair.

    Examples
    --------
    >>> p = yade(0.9, 1.0, 2.1e11, 0.3, 0.01, 7800)
    >>> abs(p["en"] - 0.9) < 0.01, p["vn"]
    (True, 1.0)
    """
    t = _types(Y, nu, radii, density, wall, eps, g, criterion="force")
    pairs, walls, measured = t["pairs"], t["walls"], t["measured"]
    rho, A = measured["rho"], measured["A"]
    for c in pairs + walls:
        c["beta"] = scaled_velocity(1.0, c["A"], c["rho"])  # Yade's beta: u = beta vn^(1/5)
        c["en"] = yade_restitution((c["beta"] * g**0.2) ** 0.5)
    beta, en = measured["beta"], measured["en"]
    velocities = [positive(v, "at") for v in velocities]
    rows = [{"g": v, "eps": collide(v, A, rho, criterion="force")[0]} for v in velocities]
    tmin, dt = _timestep([collide(v, VISCOELASTIC.damping_for(beta, 1.0, c["rho"]), c["rho"], criterion="force")[1]
                          for v in [g] + velocities for c in pairs + walls])
    mu = 0.0 if friction is None else friction
    angle = math.atan(mu)
    lines = _measurement_lines(t, eps, g, "#", "force") + _type_lines(t, "#") + [
        "# Yade clips the normal force at zero: A is calibrated for the criterion force (the spheres part when the",
        "# contact force vanishes) on derivation's certified evaluator, checked by direct integration.",
        "# en below is not the measured eps: it is the value whose inversion by Yade's Pade fit (getVstar) gives",
        "# exactly the calibrated beta = (3/2) A rho^(2/5), so the collisions are exact.",
        "# Keep vn: without it Yade reads en as a constant restitution (Thornton's fit), a different law.",
    ]
    if t["single"] and len(pairs) + len(walls) > 1:
        others = [c for c in pairs + walls if c is not measured]
        ratio = [(measured["rho"] / c["rho"]) ** 0.4 for c in others]
        lines.append(f"# the other pairs (sizes, walls) share beta, so their A differs from the measured pair's by a "
                     f"factor {min(ratio):.4g} to {max(ratio):.4g} (A ~ rho^(-2/5))")
    lines += [
        _friction_text(friction, "#") + (f": frictionAngle = atan(mu) = {angle!r}" if friction is not None else ""),
        f"# shortest collision at the velocities given: {tmin:.4e} s -> O.dt = {dt:.3e} s (1/50 of it)",
        "# needs Yade 2024.02a or later (vn of Ip2_FrictMat_FrictMat_MindlinPhys); not run here (the Yade the tests",
        f"# run is {YADE_INSTALLED}, without vn): written from pkg/dem/HertzMindlin.cpp (c61292558/yade4deepin @d99fdd05)",
    ]
    n_mat = 1 if t["single"] else t["n"]
    for k in range(n_mat):
        lines.append(f"mat{k + 1} = O.materials.append(FrictMat(young={t['Y'][k]!r}, poisson={t['nu'][k]!r}, "
                     f"density={t['density'][k]!r}, frictionAngle={angle!r}))")
    if t["single"]:
        lines.append(f"ip2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=MatchMaker(algo='val', val={en!r}), "
                     f"vn=MatchMaker(algo='val', val={g!r}))")
    else:
        matches = ", ".join(f"(mat{c['i']}, mat{c['j']}, {c['en']!r})" for c in pairs)
        lines.append(f"ip2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=MatchMaker(matches=({matches},)), "
                     f"vn=MatchMaker(algo='val', val={g!r}))")
        if walls:
            lines.append("# walls: give each wall its own FrictMat and add (wall material, mat_i, en) with the en of the "
                         "i-wall contact: " + ", ".join(f"{w['i']}-wall {w['en']!r}" for w in walls))
    lines += ["law = Law2_ScGeom_MindlinPhys_Mindlin()",
              "geoms = [Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(hertzian=True)]  # hertzian: the wall's R_eff",
              "# ... create the bodies here; O.engines = [..., InteractionLoop(geoms, [ip2], [law]), ...] ...",
              f"O.dt = {dt:.3e}"]
    return {"code": "yade", "A": A, "beta": beta, "en": en, "vn": g, "rho": rho, "E_eff": measured["E_eff"],
            "m_eff": measured["m_eff"], "R_eff": measured["R_eff"], "predictions": rows, "pairs": pairs,
            "snippet": "\n".join(lines)}


#: The codes whose snippets choose their timestep from the integrator error measured in the code (``eps_tol``).
TIMESTEP_CODES = ("lammps", "liggghts", "yade")


#: The LIGGGHTS release whose input syntax the snippets use (the OS package ``liggghts``).
LIGGGHTS_VERSION = "LIGGGHTS-PUBLIC 3.8.0"


def liggghts(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None, criterion="xi", eps_tol=1e-4):
    """LIGGGHTS input for the Tsuji law, ``pair_style gran model hertz``, one atom type per material entry.

    LIGGGHTS's ``hertz`` model damps with ``gamma_n = -2 sqrt(5/6) beta sqrt(S_n m_eff)``,
    ``beta = ln e / sqrt(ln^2 e + pi^2)``, ``S_n = 2 E_eff sqrt(R_eff xi)`` (LIGGGHTS-PUBLIC 3.8.0,
    src/normal_model_hertz.h:237): the Tsuji law (b = 1/4) with ``u = c / sqrt(k) = sqrt(5) |beta|`` whatever
    the material and the speed.  With criterion ``xi`` (the default, LIGGGHTS's ``limitForce off``) its eps is
    ``exp(-pi u / sqrt(5 - u^2)) = e`` exactly, so ``coefficientRestitution`` is the target; with ``force``
    (``limitForce on``: the normal force is clipped at zero, line 258) the input ``e`` is the one whose u
    gives the target with the force criterion (:func:`derivation.applications.conversions.exact_u`).
    ``eps``: one value for every pair, or one per pair of types in the order 1-1, 1-2, ..., 2-2, ... (then
    1-wall, 2-wall, ... with ``wall``).  The timestep keeps the error LIGGGHTS's integrator adds to eps below
    ``eps_tol`` at every velocity given (:mod:`derivation.applications.timestep`).

    Examples
    --------
    >>> p = liggghts(0.5, 1.0, 2e11, 0.3, [0.01], 7800.0)
    >>> [line for line in p["snippet"].splitlines() if line.startswith("fix m3")]
    ['fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5']
    """
    return _liggghts(eps, g, Y, nu, radii, density, velocities, wall, friction, criterion, eps_tol, "tsuji")


def liggghts_linear(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None, criterion="xi",
                    eps_tol=1e-4):
    """LIGGGHTS input for the linear law, ``pair_style gran model hooke``, one atom type per material entry.

    LIGGGHTS's ``hooke`` model (LIGGGHTS-PUBLIC 3.8.0, src/normal_model_hooke.h:269-289) has the spring
    :func:`hooke_stiffness` at its ``characteristicVelocity`` (printed as the ``g`` given) and the dashpot
    ``gamma_n = sqrt(4 m_eff k_n ln^2 e / (ln^2 e + pi^2))``: the linear law with
    ``u = c / sqrt(k) = 2 |ln e| / sqrt(ln^2 e + pi^2)``, whose eps ``exp(-pi u / sqrt(4 - u^2)) = e`` is exact
    when the contact ends at zero overlap (``limitForce off``).  With ``limitForce on`` (criterion force) the
    input e is the one whose u gives the target with the force clipped.  The rest as :func:`liggghts`.

    Examples
    --------
    With the force clipped the input for eps = 0.5 is the Tsuji law's (the two laws' eps are the same function
    of e for both criteria):

    >>> p = liggghts_linear(0.5, 1.0, 2e11, 0.3, [0.01], 7800.0, criterion="force")
    >>> [round(float(line.split()[-1]), 12) for line in p["snippet"].splitlines() if line.startswith(("fix m3", "fix m5"))]
    [0.436287762687, 1.0]
    """
    return _liggghts(eps, g, Y, nu, radii, density, velocities, wall, friction, criterion, eps_tol, "linear")


def _liggghts(eps, g, Y, nu, radii, density, velocities, wall, friction, criterion, eps_tol, law):
    style = {"tsuji": "hertz", "linear": "hooke"}[law]
    key = "liggghts" if law == "tsuji" else "liggghts/hooke"
    conversion = LIGGGHTS_LOG[style, criterion]
    n, Ys, nus, rs, ds, pairs, targets, inputs, contacts, springs = _log_setup(
        eps, g, Y, nu, radii, density, velocities, wall, criterion, conversion, law=law)
    low = min(inputs.values())
    if low <= conversion.e_min:  # run: "0.05 < coefficientRestitution <= 1 required"
        lowest = conversion.e_min if criterion == "xi" else eps_of_u(conversion.law, conversion.formula(conversion.e_min), criterion)
        raise InputError(f"eps: {LIGGGHTS_VERSION} requires 0.05 < coefficientRestitution <= 1 "
                         f"(src/global_properties.cpp:488): {style}, criterion {criterion}, reaches eps > {lowest:.5f} "
                         f"only (this target needs coefficientRestitution = {low:.4g})")
    dt = _round_down(min(t / steps_per_collision(key, e, eps_tol, criterion) for t, e in contacts))
    worst = max(expected_error(key, e, t / dt, criterion) for t, e in contacts)
    # a wall is a material of its own in LIGGGHTS: type n + i is the wall that the spheres of type i meet, of
    # their material, its coefficientRestitution with type i the i-wall input (the other entries never meet)
    types = n + (n if wall else 0)
    mat = list(range(n)) + (list(range(n)) if wall else [])

    def entry(a, b):
        i, j = min(a, b), max(a, b)
        return inputs[i, j] if j < n else inputs[j - n, None]  # j: a wall type

    matrix = " ".join(repr(entry(a, b)) for a in range(types) for b in range(types))
    mu = 0.0 if friction is None else interval(friction, "friction", 0, 10)
    limit = " limitForce on" if criterion == "force" else ""
    name = {"tsuji": "the Tsuji law", "linear": "the linear law"}[law]
    formula = {"tsuji": "u = sqrt(5) |ln e| / sqrt(ln^2 e + pi^2)", "linear": "u = 2 |ln e| / sqrt(ln^2 e + pi^2)"}
    exact = {"tsuji": "eps = exp(-pi u/sqrt(5 - u^2))", "linear": "eps = exp(-pi u/sqrt(4 - u^2))"}
    lines = [
        f"# derivation calibrate --for liggghts: {name} (pair_style gran model {style}), criterion {criterion}"
        + (" (limitForce on: the normal force is clipped at zero)" if limit else " (limitForce off)"),
        f"# its eps does not depend on the speed or the material: {formula[law]} for the input e",
        (f"# coefficientRestitution = the target: exact for this law when the contact ends at zero overlap "
         f"({exact[law]})" if criterion == "xi" else
         "# coefficientRestitution = the input e whose u gives the target with the force clipped (not the target)"),
    ] + [f"# type {k + 1}: R = {rs[k]!r} m, Y = {Ys[k]!r} Pa, nu = {nus[k]!r}, density = {ds[k]!r} kg/m^3"
         for k in range(n)] + [
        f"# type {n + k + 1}: the wall z = 0 that type {k + 1} meets (its material)" for k in range(n) if wall] + [
        f"# pair {i + 1}-{'wall' if j is None else j + 1}: target eps = {e}, coefficientRestitution = {inputs[i, j]!r}"
        for (i, j), e in zip(pairs, targets, strict=True)]
    if springs:
        lines.append(f"# characteristicVelocity = g = {g!r} m/s: LIGGGHTS's k_n then gives Hertz's maximum overlap at g "
                     "(eps does not depend on it); k_n per pair: " + ", ".join(
                         f"{i + 1}-{'wall' if j is None else j + 1} {k:.6g} N/m" for (i, j), k in springs.items()))
    lines += [
        _friction_text(friction, "#"),
        f"# shortest collision at the velocities given: {min(t for t, _ in contacts):.4e} s -> timestep {dt!r} s: "
        "every contact gets at least 1.5 K(eps)/tol steps,",
        f"# the error of the integrator of {measured_version(key)} in eps measured as K(eps)/N; expected error "
        f"in eps at most {worst:.1e} (tolerance {eps_tol:g}, --eps-tol)",
        f"# run as printed in {LIGGGHTS_VERSION} (apt-get install liggghts)",
        "atom_style granular",
        "atom_modify map array",
        "communicate single vel yes",
        "newton off",
        "units si",
        "hard_particles yes    # LIGGGHTS refuses Young's moduli above 1e9 Pa in SI units without it",
        "# ... create the box and the atoms here (one atom type per entry above) ...",
        f"neighbor {0.1 * min(rs)!r} bin",
        "neigh_modify delay 0",
        "fix m1 all property/global youngsModulus peratomtype " + " ".join(repr(Ys[k]) for k in mat),
        "fix m2 all property/global poissonsRatio peratomtype " + " ".join(repr(nus[k]) for k in mat),
        f"fix m3 all property/global coefficientRestitution peratomtypepair {types} {matrix}",
        f"fix m4 all property/global coefficientFriction peratomtypepair {types} " + " ".join([repr(mu)] * types**2),
    ] + ([f"fix m5 all property/global characteristicVelocity scalar {g!r}"] if springs else []) + [
        f"pair_style gran model {style} tangential history{limit}",
        "pair_coeff * *",
    ]
    for k in range(n if wall else 0):
        lines += [f"group type{k + 1} type {k + 1}",
                  f"fix wall{k + 1} type{k + 1} wall/gran model {style} tangential history primitive "
                  f"type {n + k + 1} zplane 0.0{limit}   # the wall's plane: adapt"
                  + (" (limitForce after it: LIGGGHTS reads it there)" if limit else "")]
    lines.append(f"timestep {dt!r}")
    return {"code": "liggghts", "model": law, "criterion": criterion,
            "inputs": {f"{i + 1}-{'wall' if j is None else j + 1}": e for (i, j), e in inputs.items()},
            "timestep": dt, "expected_error": worst, "snippet": "\n".join(lines)}


def hooke_stiffness(Y1, nu1, R1, m1, V, R2=math.inf, m2=math.inf, Y2=None, nu2=None):
    """The linear spring ``k_n`` (N/m) whose maximum overlap at the speed ``V`` is Hertz's:
    ``k_n = (16/15) sqrt(R_eff) Y_eff (15 m_eff V^2 / (16 sqrt(R_eff) Y_eff))^(1/5)``.

    It is LIGGGHTS's rule for its ``hooke`` model with ``characteristicVelocity V`` (LIGGGHTS-PUBLIC 3.8.0,
    src/normal_model_hooke.h:269); the LAMMPS snippets of the linear law print it as ``hooke``'s ``k_n``.
    The linear law's eps does not depend on ``k_n`` (only its duration does).  Without a second sphere: a
    wall of the first sphere's material.

    Examples
    --------
    >>> round(hooke_stiffness(2e11, 0.3, 0.01, 0.0327, 1.0) / 1e7, 4)
    5.7293
    """
    R_eff = R1 if math.isinf(R2) else R1 * R2 / (R1 + R2)
    m_eff = m1 if math.isinf(m2) else m1 * m2 / (m1 + m2)
    Y_eff = effective_modulus(Y1, nu1, Y2, nu2)
    V = positive(V, "V")
    return 16.0 / 15.0 * math.sqrt(R_eff) * Y_eff * (15.0 * m_eff * V * V / (16.0 * math.sqrt(R_eff) * Y_eff)) ** 0.2


def _log_setup(eps, g, Y, nu, radii, density, velocities, wall, criterion, conversion, invert=None, law="tsuji"):
    """Types, pairs (``(i, None)``: type i on the wall), targets, the code's input e per pair, every contact's
    ``(duration, eps)`` at every speed, and each pair's linear ``k_n`` (``law="linear"``; else None), for a code
    whose conversion of e gives the Tsuji law (``hertz``) or the linear one (``hooke``).

    ``invert(target)`` is the code's input for a target (default: the target itself with the contact ending at
    zero overlap, else the input whose u gives the target with the force criterion).  The linear spring is
    :func:`hooke_stiffness` at the speed ``g``."""
    model = MODELS[law]
    n = max([len(v) for v in (Y, nu, radii, density) if isinstance(v, (list, tuple))] + [1])
    Ys, nus = [positive(y, "young") for y in _listed(Y, "young", n)], _listed(nu, "poisson", n)
    rs = [positive(r, "radius") for r in _listed(radii, "radius", n)]
    ds = [positive(d, "density") for d in _listed(density, "density", n)]
    pairs = [(i, j) for i in range(n) for j in range(i, n)] + ([(i, None) for i in range(n)] if wall else [])
    targets = list(eps) if isinstance(eps, (list, tuple)) else [eps] * len(pairs)
    if len(targets) != len(pairs):
        raise InputError(f"eps must give one value or one per pair of types ({len(pairs)}), got {len(targets)}")
    targets = [interval(e, "eps", 0, 1, lo_open=True) for e in targets]
    inputs = {}
    for (i, j), e in zip(pairs, targets, strict=True):
        # with the contact ending at zero overlap the target is exact; with the force clipped, the input whose u
        # gives the target with the force criterion
        if invert is not None:
            inputs[i, j] = invert(e)
        else:
            inputs[i, j] = e if criterion == "xi" else input_for(conversion, exact_u(model, e, criterion))
    speeds = ([positive(g, "g")] if g is not None else []) + [positive(v, "at") for v in velocities]
    if not speeds:
        raise InputError(f"g is needed for the timestep (the {law} law's eps does not depend on it, "
                         + ("its duration does)" if law == "tsuji" else "its spring is chosen at g)"))
    contacts, springs = [], {}
    m = model_module(model)
    for i, j in pairs:
        mi = sphere_mass(rs[i], ds[i])
        other = () if j is None else (rs[j], sphere_mass(rs[j], ds[j]), Ys[j], nus[j])
        if law == "linear":
            springs[i, j] = hooke_stiffness(Ys[i], nus[i], rs[i], mi, speeds[0], *other)
            m_eff = mi if j is None else mi * other[1] / (mi + other[1])
            k = springs[i, j] / m_eff
        else:
            k = rho_from_spheres(Ys[i], nus[i], rs[i], mi, *other)
        c = conversion.formula(inputs[i, j]) * math.sqrt(k)
        for v in speeds:
            if model.u(v, c, k) <= m.RANGES[criterion]:  # the certified module, else direct integration
                contacts.append((float(m.collision_time(v, c, k, criterion)), float(m.epsilon(v, c, k, criterion))))
            else:
                e_v, t_v, _ = collide(v, c, k, criterion=criterion, model=model)
                contacts.append((t_v, e_v))
    return n, Ys, nus, rs, ds, pairs, targets, inputs, contacts, (springs or None)


def lammps_tsuji(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None, criterion="xi",
                 eps_tol=1e-4):
    """LAMMPS input for the Tsuji law: ``hertz/material`` with ``damping coeff_restitution`` (and ``limit_damping``
    for the criterion force), one ``pair_coeff i j`` per pair of types.

    LAMMPS 22 Jul 2025's coeff_restitution with hertz/material is the Tsuji law with ``u = sqrt(5) |beta|`` (the
    audit measures it): with the contact ending at zero overlap the target is exact; with ``limit_damping`` the
    input e is the one whose u gives the target with the force criterion.

    Examples
    --------
    >>> p = lammps_tsuji(0.5, 1.0, 2e11, 0.3, [0.01], 7800.0, criterion="force")
    >>> [line.split()[:5] for line in p["snippet"].splitlines() if line.startswith("pair_coeff")]
    [['pair_coeff', '1', '1', 'hertz/material', '200000000000.0']]
    >>> [round(float(line.split()[5]), 12) for line in p["snippet"].splitlines() if line.startswith("pair_coeff")]
    [0.436287762687]
    """
    return _lammps_log(eps, g, Y, nu, radii, density, velocities, wall, friction, criterion, eps_tol, "tsuji")


def lammps_linear(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None, criterion="xi",
                  eps_tol=1e-4):
    """LAMMPS input for the linear law: ``hooke k_n e`` with ``damping coeff_restitution`` (and ``limit_damping``
    for the criterion force), one ``pair_coeff i j`` per pair of types.

    LAMMPS 22 Jul 2025's coeff_restitution with hooke damps with ``2 |ln e| / sqrt(ln^2 e + pi^2) sqrt(m_eff
    k_n)`` (src/GRANULAR/gran_sub_mod_damping.cpp:175-183): the linear law with that u, whose eps is e exactly
    when the contact ends at zero overlap.  ``k_n`` is :func:`hooke_stiffness` at the speed ``g`` (LIGGGHTS's
    rule: Hertz's maximum overlap at g); eps does not depend on it.  With ``limit_damping`` the input e is the
    one whose u gives the target with the force clipped.

    Examples
    --------
    >>> p = lammps_linear(0.5, 1.0, 2e11, 0.3, [0.01], 7800.0)
    >>> [line.split()[:6] for line in p["snippet"].splitlines() if line.startswith("pair_coeff")]
    [['pair_coeff', '1', '1', 'hooke', '37792751.339908645', '0.5']]
    """
    return _lammps_log(eps, g, Y, nu, radii, density, velocities, wall, friction, criterion, eps_tol, "linear")


def _lammps_log(eps, g, Y, nu, radii, density, velocities, wall, friction, criterion, eps_tol, law):
    style = {"tsuji": "hertz", "linear": "hooke"}[law]
    key = f"lammps/{'tsuji' if law == 'tsuji' else 'hooke'}"
    n, Ys, nus, rs, ds, pairs, targets, inputs, contacts, springs = _log_setup(
        eps, g, Y, nu, radii, density, velocities, wall, criterion, LAMMPS_LOG[style, criterion], law=law)
    dt = _round_down(min(t / steps_per_collision(key, e, eps_tol, criterion) for t, e in contacts))
    worst = max(expected_error(key, e, t / dt, criterion) for t, e in contacts)
    limit = " limit_damping" if criterion == "force" else ""
    tangential = ("tangential linear_nohistory 0.0 0.0" if friction is None
                  else f"tangential mindlin NULL 1.0 {interval(friction, 'friction', 0, 10)!r}")

    def modulus(i, j):
        # the E for which LAMMPS's E / (2 (1 - nu^2)) is the pair's E_eff (nu: the mean of the two)
        if j is None or (Ys[i], nus[i]) == (Ys[j], nus[j]):
            return Ys[i], nus[i]
        v = 0.5 * (nus[i] + nus[j])
        return 2 * (1 - v * v) * effective_modulus(Ys[i], nus[i], Ys[j], nus[j]), v

    def normal(i, j):
        if springs:  # mindlin's NULL stiffness needs hertz/material's E and nu: linear_history, k_t = 2/7 k_n
            friction_model = ("" if friction is None else
                              f" tangential linear_history {2.0 / 7.0 * springs[i, j]!r} 0.0 {float(friction)!r}")
            return f"hooke {springs[i, j]!r} {inputs[i, j]!r}" + (friction_model or f" {tangential}")
        E, v = modulus(i, j)
        return f"hertz/material {E!r} {inputs[i, j]!r} {v!r} {tangential}"

    name = {"tsuji": "the Tsuji law (hertz/material", "linear": "the linear law (hooke"}[law]
    lines = [
        f"# derivation calibrate --for lammps: {name} + damping coeff_restitution), criterion "
        f"{criterion}" + (" (limit_damping: the normal force is clipped at zero)" if limit else " (no limit_damping)"),
        ("# damping coeff_restitution e = the target: exact for this law when the contact ends at zero overlap"
         if criterion == "xi" else "# the e below is the input whose u gives the target with the force clipped"),
    ] + [f"# type {k + 1}: R = {rs[k]!r} m, Y = {Ys[k]!r} Pa, nu = {nus[k]!r}, density = {ds[k]!r} kg/m^3"
         for k in range(n)] + [
        f"# {i + 1}-{'wall' if j is None else j + 1}: target eps = {e}, e = {inputs[i, j]!r}"
        for (i, j), e in zip(pairs, targets, strict=True)]
    if springs:
        lines.append(f"# k_n (N/m) of each pair: Hertz's maximum overlap at g = {g!r} m/s (LIGGGHTS's characteristic "
                     "velocity rule; eps does not depend on k_n, the duration does)")
    if springs and friction is not None:
        lines.append("# tangential linear_history: k_t = 2/7 k_n, no tangential damping (a head-on eps does not "
                     "depend on them)")
    lines += [
        _friction_text(friction, "#"),
        f"# shortest collision at the velocities given: {min(t for t, _ in contacts):.4e} s -> timestep {dt!r} s: every "
        "contact gets at least 1.5 K(eps)/tol steps,",
        f"# the error of the integrator of LAMMPS {measured_version(key)} in eps measured as K(eps)/N; "
        f"expected error in eps at most {worst:.1e} (tolerance {eps_tol:g}, --eps-tol)",
        f"# run as printed in LAMMPS {measured_version(key)} (pip install \"lammps[mpi]\")",
        "units si               # before the box is created",
        "atom_style sphere",
        "comm_modify vel yes    # ghost atoms carry velocities (needed by granular pair styles)",
    ] + (["boundary p p f        # the wall z = 0 needs a non-periodic z (fix wall/gran refuses a periodic one)"]
         if wall else []) + [
        "# ... create the box and the atoms here (one atom type per entry above) ...",
        "pair_style granular",
    ]
    for i, j in pairs:
        if j is not None:
            lines.append(f"pair_coeff {i + 1} {j + 1} {normal(i, j)} damping coeff_restitution{limit}")
        else:
            lines += [f"group type{i + 1} type {i + 1}",
                      f"fix wall{i + 1} type{i + 1} wall/gran granular {normal(i, j)} damping "
                      f"coeff_restitution{limit} zplane 0.0 NULL   # the wall's plane: adapt"]
    lines.append(f"timestep {dt!r}")
    return {"code": "lammps", "model": law, "criterion": criterion, "timestep": dt, "expected_error": worst,
            "inputs": {f"{i + 1}-{'wall' if j is None else j + 1}": e for (i, j), e in inputs.items()},
            **({"k_n": {f"{i + 1}-{'wall' if j is None else j + 1}": k for (i, j), k in springs.items()}}
               if springs else {}),
            "snippet": "\n".join(lines)}


def _round_down(dt):
    scale = 10.0 ** (math.floor(math.log10(dt)) - 3)
    return float(f"{math.floor(dt / scale) * scale:.4g}")


#: LIGGGHTS's own conversion of e, by its model (hertz: the Tsuji law, hooke: linear) and criterion (limitForce
#: off, on)
LIGGGHTS_LOG = {(style, c.criterion): c for c in CONVERSIONS for style in ("hertz", "hooke")
                if c.code == "LIGGGHTS" and style in c.setting}
#: LAMMPS 22 Jul 2025's damping coeff_restitution (without, with limit_damping), by normal model and criterion
LAMMPS_LOG = {(style, c.criterion): c for c in CONVERSIONS for style in ("hertz", "hooke")
              if c.code == "LAMMPS" and "coeff_restitution" in c.setting and style in c.setting}




def _thornton_en(u):
    # the en whose Thornton betan gives u = sqrt(6) betan, on the branch where betan decreases (en up to 0.9999)
    lo, hi = 1e-6, 0.9999
    if math.sqrt(6.0) * thornton_betan(hi) > u:
        return None
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if math.sqrt(6.0) * thornton_betan(mid) > u:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def yade_2023(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None, criterion="force",
              eps_tol=1e-4):
    """Yade 2023.02a input for the Tsuji law: ``Ip2_FrictMat_FrictMat_MindlinPhys(en=...)``, force clipped.

    Yade 2023.02a has no ``vn``: its ``en`` is a constant restitution whose ``betan`` comes from Thornton et al.'s
    (2013) fit (:func:`derivation.applications.conversions.thornton_betan`), with the normal damping ``betan``
    times the critical one of the tangent Hertz stiffness and the normal force clipped at zero: the Tsuji law
    with ``u = sqrt(6) betan``, criterion force.  The printed ``en`` of each pair is the one for which that law
    gives the target (not the target itself: Thornton's fit is off by up to 1.1 % at en = 0.99, and no en
    below 1 gives eps above 0.98454).  One ``FrictMat`` per type, ``en`` per pair; ``geoms`` with the wall's
    functor.

    Examples
    --------
    >>> p = yade_2023(0.5, 1.0, 2e11, 0.3, [0.01], 7800.0)
    >>> round(p["en"]["1-1"], 6)
    0.499989
    """
    if criterion != "force":
        raise InputError(f"Yade {YADE_INSTALLED} clips the normal force at zero: it runs the criterion force only "
                         "(give --criterion force)")
    tsuji = MODELS["tsuji"]

    def invert(e):
        en = 1.0 if e == 1 else _thornton_en(exact_u(tsuji, e, "force"))
        if en is None:
            raise InputError(f"eps = {e} is out of reach in Yade {YADE_INSTALLED}: its en (Thornton's fit) gives at "
                             f"most eps = {eps_of_u(tsuji, math.sqrt(6.0) * thornton_betan(0.9999), 'force'):.5f} "
                             "below en = 1 (no damping)")
        return en

    thornton = next(c for c in CONVERSIONS if c.code == "Yade" and c.version == YADE_INSTALLED)
    n, Ys, nus, rs, ds, pairs, targets, ens, contacts, _ = _log_setup(eps, g, Y, nu, radii, density, velocities,
                                                                    wall, "force", thornton, invert)
    dt = _round_down(min(t / steps_per_collision("yade", e, eps_tol, "force") for t, e in contacts))
    worst = max(expected_error("yade", e, t / dt, "force") for t, e in contacts)
    mu = 0.0 if friction is None else interval(friction, "friction", 0, 10)
    angle = math.atan(mu)
    lines = [
        f"# derivation calibrate --for yade (Yade {YADE_INSTALLED}): the Tsuji law, criterion force (Yade clips the "
        "normal force at zero)",
        f"# Yade {YADE_INSTALLED}'s en is a constant restitution through Thornton et al.'s (2013) fit of betan; the en "
        "below is the one whose",
        "# betan gives the target (u = sqrt(6) betan), not the target itself",
    ] + [f"# type {k + 1}: R = {rs[k]!r} m, Y = {Ys[k]!r} Pa, nu = {nus[k]!r}, density = {ds[k]!r} kg/m^3"
         for k in range(n)] + [
        f"# {i + 1}-{'wall' if j is None else j + 1}: target eps = {e}, en = {ens[i, j]!r}"
        for (i, j), e in zip(pairs, targets, strict=True)] + [
        _friction_text(friction, "#") + (f": frictionAngle = atan(mu) = {angle!r}" if friction is not None else ""),
        f"# shortest collision at the velocities given: {min(t for t, _ in contacts):.4e} s -> O.dt = {dt!r} s: every "
        "contact gets at least 1.5 K(eps)/tol steps,",
        f"# the error of Yade {measured_version('yade')}'s integrator in eps measured as K(eps)/N; expected error in "
        f"eps at most {worst:.1e} (tolerance {eps_tol:g}, --eps-tol)",
        f"# run as printed in Yade {YADE_INSTALLED} (apt-get install yade); for the viscoelastic law see --for "
        f"yade@{YADE_VN} (vn)",
    ] + [f"mat{k + 1} = O.materials.append(FrictMat(young={Ys[k]!r}, poisson={nus[k]!r}, density={ds[k]!r}, "
         f"frictionAngle={angle!r}))" for k in range(n)]
    matches = ", ".join(f"(mat{i + 1}, mat{j + 1}, {ens[i, j]!r})" for i, j in pairs if j is not None)
    lines += [
        "geoms = [Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()]",
        (f"ip2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=MatchMaker(algo='val', val={ens[0, 0]!r}))" if n == 1 and not wall
         else f"ip2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=MatchMaker(matches=({matches},), algo='val', "
              f"val={ens[0, 0]!r}))"),
        "law = Law2_ScGeom_MindlinPhys_Mindlin()",
        "# ... create the bodies here (a wall is a body with one of the materials above) ...",
        f"O.dt = {dt!r}",
    ]
    if wall:
        lines.insert(-2, "# sphere-wall contacts: the wall's material is that of the sphere type it meets here; en per "
                         "i-wall contact: " + ", ".join(f"{i + 1}-wall {ens[i, None]!r}" for i in range(n)))
    return {"code": "yade", "version": YADE_INSTALLED, "model": "tsuji", "criterion": "force", "timestep": dt,
            "expected_error": worst, "en": {f"{i + 1}-{'wall' if j is None else j + 1}": v for (i, j), v in ens.items()},
            "snippet": "\n".join(lines)}


#: Snippet writers by code and version: ``(writer, the models it writes, whether it takes the criterion, note)``.
#: ``None`` is the code's default version (the one the tests run, or the only one written).
SNIPPETS = {
    ("lammps", None): (lammps, ("viscoelastic",), True, None),
    ("liggghts", None): (liggghts, ("tsuji",), True,
                         "its hertz model is the Tsuji law, its hooke the linear one; LIGGGHTS-PUBLIC 3.8.0 has no "
                         "viscoelastic damping"),
    ("mercurydpm", None): (mercurydpm, ("viscoelastic",), False, None),
    ("yade", YADE_INSTALLED): (yade_2023, ("tsuji",), True,
                               f"Yade {YADE_INSTALLED} has no vn: its en is a constant restitution (Thornton's fit), the "
                               "Tsuji law with the force clipped; the viscoelastic law needs --for yade@" + YADE_VN),
    ("yade", YADE_VN): (yade, ("viscoelastic",), False, None),
}
#: Further laws a code's version writes snippets for (the first entry of :data:`SNIPPETS` is its default law).
MORE_SNIPPETS = {("lammps", None): ((lammps_tsuji, ("tsuji",), True, None), (lammps_linear, ("linear",), True, None)),
                 ("liggghts", None): ((liggghts_linear, ("linear",), True, None),)}
#: The version ``--for CODE`` means without ``@VERSION``.
DEFAULT_VERSIONS = {"yade": YADE_INSTALLED}


def snippet_writer(spec, model=None):
    """``(code, version, writer, models, takes_criterion, note)`` for ``"CODE"`` or ``"CODE@VERSION"`` (and the
    writer for the model named, where the code's version has one for it).

    Examples
    --------
    >>> snippet_writer("yade")[:2], snippet_writer("yade@2024.02a")[3]
    (('yade', '2023.02a'), ('viscoelastic',))
    """
    code, _, version = str(spec).partition("@")
    codes = sorted({c for c, _ in SNIPPETS})
    if code not in codes:
        raise InputError(f"for must be one of {', '.join(codes)} (yade@{YADE_VN} for the vn of later Yade), got {spec!r}")
    version = version or DEFAULT_VERSIONS.get(code)
    if (code, version) not in SNIPPETS:
        known = [v for c, v in SNIPPETS if c == code and v]
        raise InputError(f"for: {code} snippets are written for " + (", ".join(f"{code}@{v}" for v in known) if known
                                                                       else "its one version") + f", got {spec!r}")
    entries = (SNIPPETS[code, version],) + MORE_SNIPPETS.get((code, version), ())
    for entry in entries:
        if model in entry[1]:
            return (code, version, *entry)
    default = SNIPPETS[code, version]
    # the models of every writer of this version, the default's first
    return (code, version, default[0], tuple(m for e in entries for m in e[1]), *default[2:])
