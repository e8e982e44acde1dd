"""Yade: ``Ip2_FrictMat_FrictMat_MindlinPhys`` with ``en`` and ``vn`` (2024.02a and later: the viscoelastic law)
or ``en`` alone (2023.02a, the OS package: the Tsuji law through Thornton's fit), the normal force clipped at zero.

``Law2_ScGeom_MindlinPhys_Mindlin`` (pkg/dem/HertzMindlin.cpp): normal force ``kno delta^(3/2) + cn delta'`` with
``kno = (4/3) E_eff sqrt(R)``, ``cn = (2/3) beta (kno/m_eff)^(-2/5) (3/2) kno sqrt(delta)``, so ``(3/2) A = beta
rho^(-2/5)`` with ``rho = kno / m_eff``: ``beta = (3/2) A rho^(2/5)``.  With ``vn`` Yade sets ``beta = v*^2
vn^(-1/5)`` where ``v*`` solves ``R(v*) = en`` for its Pade fit ``R`` of the restitution function (Mueller and
Poeschel 2011): :func:`yade` calibrates A for the force criterion and prints the ``en`` whose inversion returns
exactly that A.  Without ``vn`` ``en`` is a constant restitution (Thornton's fit): the Tsuji law with the force
clipped, which :func:`yade_2023` writes.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import ClassVar

from ...adhesion import adhesive_term
from ...arbiter.adhesion import collide_adhesive
from ...arbiter.integration import collide
from ...checks import InputError, interval, positive
from ...model import MODELS, VISCOELASTIC, scaled_velocity
from ..adhesion import calibrate_contact
from ..conversions import CONVERSIONS, YADE_PADE_3_6, eps_of_u, exact_u, thornton_betan, thornton_input
from ..timestep import expected_error, measured_version, steps_per_collision
from .common import (
    HIDDEN,
    AdhesiveStep,
    LogSetup,
    Snippet,
    TypeContact,
    Types,
    adhesive_step,
    cost_lines,
    friction_text,
    label,
    log_setup,
    measurement_lines,
    one_radius,
    round_down,
    timestep_of,
    type_lines,
    types_of,
)

__all__ = ["yade", "yade_2023", "yade_restitution", "YADE_INSTALLED", "YADE_VN", "TARGETS", "YadeContact", "Vn",
           "Thornton", "vn_parameters", "vn_text", "thornton_parameters", "thornton_text", "YadeAdhesive", "yade_dmt",
           "yade_dmt_text", "ADHESIVE"]



@dataclass(frozen=True)
class YadeContact(TypeContact):
    """A contact with Yade's ``beta`` (``u = beta vn^(1/5)``) and the ``en`` whose inversion gives it."""
    beta: float = math.nan
    en: float = math.nan


@dataclass(frozen=True)
class Vn:
    """The parameters of a Yade ``en``/``vn`` snippet (:func:`yade`): the measured contact's ``A``, ``beta``, ``en``,
    ``vn``, ``rho`` and effective values, the eps at each speed of ``at`` (``predictions``), every pair of types
    (:class:`YadeContact`) and ``O.dt``."""
    A: float
    beta: float
    en: float
    vn: float
    rho: float
    E_eff: float
    m_eff: float
    R_eff: float
    predictions: tuple
    pairs: tuple
    walls: tuple = field(metadata=HIDDEN)
    types: Types = field(metadata=HIDDEN)
    eps: object = field(metadata=HIDDEN)
    friction: float | None = field(metadata=HIDDEN)
    collision_time_min: float = field(metadata=HIDDEN)
    timestep: float = field(metadata=HIDDEN)
    runs: tuple = field(default=(), metadata=HIDDEN)
    code: ClassVar[str] = "yade"


@dataclass(frozen=True)
class Thornton:
    """The parameters of a Yade 2023.02a snippet (:func:`yade_2023`): the ``en`` of every contact (keyed ``"1-1"``,
    ``"1-wall"``), ``O.dt`` and the error Yade's integrator is expected to add to eps there."""
    version: str
    timestep: float
    expected_error: float
    en: dict
    setup: LogSetup = field(metadata=HIDDEN)
    friction: float | None = field(metadata=HIDDEN)
    eps_tol: float = field(metadata=HIDDEN)
    code: ClassVar[str] = "yade"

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
    >>> abs(p.parameters.en - 0.9) < 0.01, p.parameters.vn
    (True, 1.0)
    """
    p = vn_parameters(eps, g, Y, nu, radii, density, velocities, wall, friction)
    return Snippet(p, vn_text(p))


def vn_parameters(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None):
    """The :class:`Vn` parameters of :func:`yade` (same arguments)."""
    t = types_of(Y, nu, radii, density, wall, eps, g, criterion="force")

    def yade_contact(c):
        beta = scaled_velocity(1.0, c.A, c.rho)  # Yade's beta: u = beta vn^(1/5)
        return YadeContact(**dataclasses.asdict(c), beta=beta, en=yade_restitution((beta * g**0.2) ** 0.5))

    pairs, walls = tuple(map(yade_contact, t.pairs)), tuple(map(yade_contact, t.walls))
    measured = walls[0] if walls else pairs[0]
    velocities = [positive(v, "at") for v in velocities]
    rows = [{"g": v, "eps": collide(v, measured.A, measured.rho, criterion="force")[0]} for v in velocities]
    # the contacts as Yade runs them: one material shares the measured beta (one en and vn), several have their own
    runs = [(c.label, v, *collide(v, VISCOELASTIC.damping_for(measured.beta if t.single else c.beta, 1.0, c.rho), c.rho,
                                  criterion="force")[1::-1])
            for c in pairs + walls for v in [g] + velocities]
    tmin, dt = timestep_of([r[2] for r in runs])
    return Vn(measured.A, measured.beta, measured.en, g, measured.rho, measured.E_eff, measured.m_eff, measured.R_eff,
              tuple(rows), pairs, walls, t, eps, friction, tmin, dt, tuple(runs))


def vn_text(p):
    """The Python lines of the :class:`Vn` parameters ``p``."""
    t, friction, g = p.types, p.friction, p.vn
    mu = 0.0 if friction is None else friction
    angle = math.atan(mu)
    lines = measurement_lines(t, p.eps, g, "#", "force") + type_lines(t, "#") + [
        "# Yade clips the normal force at zero: A is calibrated for the criterion force (the spheres part when the",
        "# contact force vanishes) on derivation's certified evaluator, checked by direct integration.",
        "# en below is not the measured eps: it is the value whose inversion by Yade's Pade fit (getVstar) gives",
        "# exactly the calibrated beta = (3/2) A rho^(2/5), so the collisions are exact.",
        "# Keep vn: without it Yade reads en as a constant restitution (Thornton's fit), a different law.",
    ]
    contacts = p.pairs + p.walls
    measured = p.walls[0] if p.walls else p.pairs[0]
    if t.single and len(contacts) > 1:
        others = [c for c in contacts if c is not measured]
        ratio = [(measured.rho / c.rho) ** 0.4 for c in others]
        lines.append(f"# the other pairs (sizes, walls) share beta, so their A differs from the measured pair's by a "
                     f"factor {min(ratio):.4g} to {max(ratio):.4g} (A ~ rho^(-2/5))")
    lines += [
        friction_text(friction, "#") + (f": frictionAngle = atan(mu) = {angle!r}" if friction is not None else ""),
        f"# shortest collision at the velocities given: {p.collision_time_min:.4e} s -> O.dt = {p.timestep:.3e} s "
        "(1/50 of it; the error of Yade's integrator is not measured for this version)",
    ] + cost_lines("#", p.runs, p.timestep, tolerance=False) + [
        "# needs Yade 2024.02a or later (vn of Ip2_FrictMat_FrictMat_MindlinPhys); not run here (the Yade the tests",
        f"# run is {YADE_INSTALLED}, without vn): written from pkg/dem/HertzMindlin.cpp (c61292558/yade4deepin @d99fdd05)",
    ]
    n_mat = 1 if t.single else t.n
    for k in range(n_mat):
        lines.append(f"mat{k + 1} = O.materials.append(FrictMat(young={t.Y[k]!r}, poisson={t.nu[k]!r}, "
                     f"density={t.density[k]!r}, frictionAngle={angle!r}))")
    if t.single:
        lines.append(f"ip2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=MatchMaker(algo='val', val={p.en!r}), "
                     f"vn=MatchMaker(algo='val', val={g!r}))")
    else:
        matches = ", ".join(f"(mat{c.i}, mat{c.j}, {c.en!r})" for c in p.pairs)
        lines.append(f"ip2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=MatchMaker(matches=({matches},)), "
                     f"vn=MatchMaker(algo='val', val={g!r}))")
        if p.walls:
            lines.append("# walls: give each wall its own FrictMat and add (wall material, mat_i, en) with the en of the "
                         "i-wall contact: " + ", ".join(f"{w.i}-wall {w.en!r}" for w in p.walls))
    lines += ["law = Law2_ScGeom_MindlinPhys_Mindlin()",
              "geoms = [Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(hertzian=True)]  # hertzian: the wall's R_eff",
              "# ... create the bodies here; O.engines = [..., InteractionLoop(geoms, [ip2], [law]), ...] ...",
              f"O.dt = {p.timestep:.3e}"]
    return "\n".join(lines)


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
    >>> round(p.parameters.en["1-1"], 6)
    0.499989
    """
    p = thornton_parameters(eps, g, Y, nu, radii, density, velocities, wall, friction, criterion, eps_tol)
    return Snippet(p, thornton_text(p))


def thornton_parameters(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None, criterion="force",
                        eps_tol=1e-4):
    """The :class:`Thornton` parameters of :func:`yade_2023` (same arguments)."""
    if criterion != "force":
        raise InputError(f"Yade {YADE_INSTALLED} clips the normal force at zero: it runs the criterion force only "
                         "(give --criterion force)")
    tsuji = MODELS["tsuji"]

    def invert(e):
        en = 1.0 if e == 1 else thornton_input(exact_u(tsuji, e, "force"))
        if en is None:
            raise InputError(f"eps = {e} is out of reach in Yade {YADE_INSTALLED}: its en (Thornton's fit) gives at "
                             f"most eps = {eps_of_u(tsuji, math.sqrt(6.0) * thornton_betan(0.9999), 'force'):.5f} "
                             "below en = 1 (no damping)", name="eps")
        return en

    thornton = next(c for c in CONVERSIONS if c.code == "Yade" and c.version == YADE_INSTALLED)
    s = log_setup(eps, g, Y, nu, radii, density, velocities, wall, "force", thornton, invert)
    dt = round_down(min(t / steps_per_collision("yade", e, eps_tol, "force") for t, e in s.collisions))
    worst = max(expected_error("yade", e, t / dt, "force") for t, e in s.collisions)
    friction = None if friction is None else interval(friction, "friction", 0, 10)
    return Thornton(YADE_INSTALLED, dt, worst, s.labelled(s.inputs), s, friction, eps_tol)


def thornton_text(p):
    """The Python lines of the :class:`Thornton` parameters ``p``."""
    s, friction = p.setup, p.friction
    n, Ys, nus, ds, ens = s.n, s.Y, s.nu, s.density, s.inputs
    mu = 0.0 if friction is None else friction
    angle = math.atan(mu)
    lines = [
        f"# derivation calibrate --for yade (Yade {YADE_INSTALLED}): the Tsuji law, criterion force (Yade clips the "
        "normal force at zero)",
        f"# Yade {YADE_INSTALLED}'s en is a constant restitution through Thornton et al.'s (2013) fit of betan; the en "
        "below is the one whose",
        "# betan gives the target (u = sqrt(6) betan), not the target itself",
    ] + [f"# type {k + 1}: R = {s.radii[k]!r} m, Y = {Ys[k]!r} Pa, nu = {nus[k]!r}, density = {ds[k]!r} kg/m^3"
         for k in range(n)] + [
        f"# {label(i, j)}: target eps = {e}, en = {ens[i, j]!r}" for (i, j), e in zip(s.pairs, s.targets, strict=True)] + [
        friction_text(friction, "#") + (f": frictionAngle = atan(mu) = {angle!r}" if friction is not None else ""),
        f"# shortest collision at the velocities given: {min(t for t, _ in s.collisions):.4e} s -> O.dt = "
        f"{p.timestep!r} s: every contact gets at least 1.5 K(eps)/tol steps,",
        f"# the error of Yade {measured_version('yade')}'s integrator (NewtonIntegrator) in eps measured as K(eps)/N; "
        f"expected error in eps at most {p.expected_error:.1e} (tolerance {p.eps_tol:g}, --eps-tol)",
    ] + cost_lines("#", s.runs(), p.timestep) + [
        f"# run as printed in Yade {YADE_INSTALLED} (apt-get install yade); for the viscoelastic law see --for "
        f"yade@{YADE_VN} (vn)",
    ] + [f"mat{k + 1} = O.materials.append(FrictMat(young={Ys[k]!r}, poisson={nus[k]!r}, density={ds[k]!r}, "
         f"frictionAngle={angle!r}))" for k in range(n)]
    matches = ", ".join(f"(mat{i + 1}, mat{j + 1}, {ens[i, j]!r})" for i, j in s.pairs if j is not None)
    lines += [
        "geoms = [Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(hertzian=True)]  # hertzian: the wall's R_eff = R "
        "(without it Yade takes R/2)",
        (f"ip2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=MatchMaker(algo='val', val={ens[0, 0]!r}))" if n == 1 and not s.wall
         else f"ip2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=MatchMaker(matches=({matches},), algo='val', "
              f"val={ens[0, 0]!r}))"),
        "law = Law2_ScGeom_MindlinPhys_Mindlin()",
        "# ... create the bodies here (a wall is a body with one of the materials above) ...",
        f"O.dt = {p.timestep!r}",
    ]
    if s.wall:
        lines.insert(-2, "# sphere-wall contacts: the wall's material is that of the sphere type it meets here; en per "
                         "i-wall contact: " + ", ".join(f"{i + 1}-wall {ens[i, None]!r}" for i in range(n)))
    return "\n".join(lines)


#: The snippets of this module (see :data:`derivation.applications.dem.lammps.TARGETS`): the installed release
#: (the default of ``--for yade``) and the first with ``vn``.
TARGETS = (
    (YADE_INSTALLED, yade_2023, ("tsuji",), True,
     f"Yade {YADE_INSTALLED} has no vn: its en is a constant restitution (Thornton's fit), the Tsuji law with the "
     "force clipped; the viscoelastic law needs --for yade@" + YADE_VN),
    (YADE_VN, yade, ("viscoelastic",), False, None),
)
#: The version ``--for yade`` means without ``@VERSION``.
DEFAULT_VERSION = YADE_INSTALLED


@dataclass(frozen=True)
class YadeAdhesive(AdhesiveStep):
    """The parameters of Yade's DMT snippet (:func:`yade_dmt`): the ``en`` whose Thornton damping gives the target
    with the attraction on and Yade's cap of the viscous force, the surface energy ``gamma``, the sticking velocity
    and the time step."""
    en: float
    gamma: float
    u: float
    c: float
    k: float
    Y: float = field(metadata=HIDDEN)
    nu: float = field(metadata=HIDDEN)
    code: ClassVar[str] = "yade"


def yade_dmt(eps, g, Y, nu, radii, density, surface_energy, velocities=(), wall=False, friction=None, eps_tol=1e-4):
    """Yade 2023.02a input for the Tsuji law with DMT adhesion: ``Ip2_FrictMat_FrictMat_MindlinPhys(en=..., gamma=...)``
    and ``Law2_ScGeom_MindlinPhys_Mindlin(includeAdhesion=True)``, two like spheres of one type.

    Yade adds the attraction ``4 pi gamma R_eff`` (``Ip2_FrictMat_FrictMat_MindlinPhys::go``), takes its damping
    from ``en`` by Thornton's fit as without adhesion, and, where the total normal force is tensile, limits the
    viscous force to the attraction instead of clipping the force at zero (``Law2_ScGeom_MindlinPhys_Mindlin::go``,
    pkg/dem/HertzMindlin.cpp): the Tsuji law with that cap
    (:func:`derivation.arbiter.adhesion.collide_adhesive` with ``cap``), calibrated here; the printed ``en`` is
    the input whose damping gives the target with it.

    Examples
    --------
    >>> p = yade_dmt(0.8, 0.05, 7e10, 0.3, [5e-5], 2700.0, 0.05)
    >>> round(p.parameters.en, 4), "includeAdhesion=True" in p.text
    (0.8281, True)
    """
    radius = one_radius(radii)
    r = calibrate_contact(eps, g, Y, nu, radius, density, "dmt", surface_energy, "tsuji", wall, cap=True)
    u = r.damping / math.sqrt(r.stiffness)
    en = thornton_input(u)
    if en is None:
        raise InputError(f"eps: with this adhesion the target needs u = {u:.4g}, below what Yade's en < 1 gives",
                         name="eps")
    per = adhesive_term("dmt", surface_energy, radius, None if wall else radius).per_mass(r.m_eff)
    # Yade's error with this law, measured in Yade 2023.02a at eight phases (tests/cases/measure_integrator_error.py:
    # four to seven times the clipped law's), and the attraction on and off within a step (4 F_a: with 2 F_a and the
    # clipped law's constant the error reached 1.4e-4 at tolerance 1e-4)
    dt, worst, shortest = adhesive_step("yade/dmt-wall" if wall else "yade/dmt",
                                        lambda v: collide_adhesive(v, r.damping, r.stiffness, per, r.model, cap=True),
                                        [g] + [positive(x, "at") for x in velocities], r.g_sticking, eps_tol, "xi",
                                        jumps=4.0 * per.force(0.0))
    friction = None if friction is None else interval(friction, "friction", 0, 10)
    p = YadeAdhesive(eps, g, radius, density, wall, friction, eps_tol, g_sticking=r.g_sticking, m_eff=r.m_eff,
                     R_eff=r.R_eff, timestep=dt, expected_error=worst, collision_time=shortest, en=en, gamma=r.value,
                     u=u, c=r.damping, k=r.stiffness, Y=Y, nu=nu)
    return Snippet(p, yade_dmt_text(p))


def yade_dmt_text(p):
    """The Python lines of the :class:`YadeAdhesive` parameters ``p``."""
    mu = 0.0 if p.friction is None else p.friction
    angle = math.atan(mu)
    lines = [
        f"# derivation calibrate --adhesion dmt --for yade (Yade {YADE_INSTALLED}): the Tsuji law with DMT's attraction "
        "4 pi gamma R_eff; where the total normal",
        "# force is tensile Yade limits the viscous force to the attraction (no clip at zero)",
        f"# target eps = {p.eps} at g = {p.g} m/s ({'one sphere on a wall' if p.wall else 'two like spheres'}) with "
        f"gamma = {p.gamma!r} J/m^2; en = {p.en!r} is "
        "the input whose damping (Thornton's fit,",
        f"# u = sqrt(6) betan = {p.u!r}) gives the target with the attraction on, not the target; below g_sticking = "
        f"{p.g_sticking:.6g} m/s the spheres stay together",
        f"# R = {p.radius!r} m, Y = {p.Y!r} Pa, nu = {p.nu!r}, density = {p.density!r} kg/m^3",
        friction_text(p.friction, "#") + (f": frictionAngle = atan(mu) = {angle!r}" if p.friction is not None else ""),
        f"# shortest collision at the speeds given: {p.collision_time:.4e} s -> O.dt = {p.timestep!r} s, expected "
        f"error in eps at most {p.expected_error:.1e} (tolerance {p.eps_tol:g}, --eps-tol)",
        f"# run as printed in Yade {YADE_INSTALLED} (apt-get install yade)",
        f"mat1 = O.materials.append(FrictMat(young={p.Y!r}, poisson={p.nu!r}, density={p.density!r}, "
        f"frictionAngle={angle!r}))",
        ("geoms = [Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(hertzian=True)]  # hertzian: the wall's R_eff = R "
         "(without it Yade takes R/2)" if p.wall else "geoms = [Ig2_Sphere_Sphere_ScGeom()]"),
        f"ip2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=MatchMaker(algo='val', val={p.en!r}), gamma={p.gamma!r})",
        "law = Law2_ScGeom_MindlinPhys_Mindlin(includeAdhesion=True)",
        "# ... create the bodies here ...",
        f"O.dt = {p.timestep!r}",
    ]
    return "\n".join(lines)


#: The adhesive snippets of this module (:data:`derivation.applications.dem.ADHESIVE_TARGETS`).
ADHESIVE = {"dmt": (yade_dmt, "tsuji")}
