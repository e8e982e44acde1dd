"""MercuryDPM (no package; a source build): ``HertzianBSHPViscoelasticSpecies``, the viscoelastic law with the
normal force clipped at zero, as a complete driver file.

(Kernel/Interactions/NormalForceInteractions/HertzianBSHPViscoelasticInteraction.cc:123-131 of
kuwt/MercuryDPM_fork @fb0ebf1d): ``k = (4/3) E* sqrt(R* delta)``, ``F = max(0, k delta + (3/2) A k delta')``, the
paper's law with ``E* = E_eff`` and dissipation ``A``, except that the particles separate when the force vanishes,
before ``delta = 0`` (delayed recovery, the criterion ``force``).  That changes eps from the term ``u^(5/2)`` on,
so :func:`mercurydpm` calibrates A for the force criterion and prints beside it the A of the criterion xi.  No
species of MercuryDPM keeps the attractive end of the paper's law, so the criterion xi is refused.

The snippet is a whole ``.cpp`` file: the includes, a class deriving ``Mercury3D`` whose
``setupInitialConditions()`` makes the species, the wall ``z = 0`` (with ``wall``) and the time step, with one
placeholder line ``// ...`` where the user's domain and particles go, and a ``main``.  Its time step keeps the
error of MercuryDPM's integrator (velocity Verlet; first order in the step, measured in a source build by
``tests/cases/measure_integrator_error.py``) below ``eps_tol``.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from typing import ClassVar

from ...adhesion import adhesive_term
from ...arbiter.adhesion import collide_adhesive, sticking_velocity
from ...checks import InputError, interval, positive
from ...model import MODELS
from ..adhesion import calibrate_adhesive, check_resolved
from ..calibration import calibrate, predict
from ..materials import effective_modulus, rho_identical, rho_wall, sphere_mass
from ..timestep import expected_error, measured_version, steps_per_collision
from .common import (
    HIDDEN,
    AdhesiveStep,
    Snippet,
    Types,
    adhesive_step,
    cost_lines,
    hooke_stiffness,
    measurement_lines,
    one_radius,
    round_down,
    type_lines,
    types_of,
)

__all__ = ["mercurydpm", "mercurydpm_dmt", "mercurydpm_jkr", "surface_energy_from_sticking", "TARGETS", "ADHESIVE",
           "FROM_STICKING", "Viscoelastic", "ReversibleAdhesive",
           "JKRAdhesive", "parameters", "text", "dmt_text", "jkr_text", "far_eps", "tail_of", "MERCURYDPM_SOURCE",
           "CLIP_LINES", "REVERSIBLE_LINES", "JKR_LINES", "TAIL_FRACTION"]

#: The MercuryDPM source the snippets are written from and run in (a public mirror; built by the project's tool)
MERCURYDPM_SOURCE = "kuwt/MercuryDPM_fork @fb0ebf1d"
#: Where its Hertzian viscoelastic force is clipped at zero
CLIP_LINES = "Kernel/Interactions/NormalForceInteractions/HertzianBSHPViscoelasticInteraction.cc:131"


@dataclass(frozen=True)
class Viscoelastic:
    """The parameters of a MercuryDPM snippet (:func:`mercurydpm`): the measured contact's ``A`` (criterion force)
    and ``A_this_model`` (the A of the criterion xi), its ``rho`` and effective values, the eps and collision time
    of every contact at each speed of ``at`` (``predictions``), every pair of types, the time step, the steps per
    collision it gives the shortest contact and the error MercuryDPM's integrator is expected to add to eps."""
    A: float
    A_this_model: float
    rho: float
    E_eff: float
    m_eff: float
    R_eff: float
    predictions: tuple
    pairs: tuple
    timestep: float
    expected_error: float
    speeds: tuple
    types: Types = field(metadata=HIDDEN)
    eps: object = field(metadata=HIDDEN)
    g: float = field(metadata=HIDDEN)
    friction: float | None = field(metadata=HIDDEN)
    collision_time_min: float = field(metadata=HIDDEN)
    eps_tol: float = field(metadata=HIDDEN)
    code: ClassVar[str] = "mercurydpm"


def mercurydpm(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None, criterion="force",
               eps_tol=1e-4):
    """A MercuryDPM driver file with ``HertzianBSHPViscoelasticSpecies`` (force criterion, see module doc).

    With one material (one ``eps``) a single species serves every size and the walls: MercuryDPM forms
    each pair's effective mass itself.  With several materials (one ``eps`` per pair) each type gets a
    species and each unlike pair its mixed species (``speciesHandler.getMixedObject``) with that pair's
    ``E*`` and A.  With ``wall`` the driver adds the wall ``z = 0`` (an ``InfiniteWall``, the particles above it).
    The time step keeps the error MercuryDPM's integrator adds to eps below ``eps_tol`` for every contact at ``g``
    and every speed of ``velocities``.

    Examples
    --------
    >>> p = mercurydpm(0.9, 1.0, 2.1e11, 0.3, 0.01, 7800)
    >>> p.parameters.A > p.parameters.A_this_model
    True
    >>> "class Calibrated : public Mercury3D" in p.text and "int main(" in p.text
    True
    """
    p = parameters(eps, g, Y, nu, radii, density, velocities, wall, friction, criterion, eps_tol)
    return Snippet(p, text(p))


def _key(contact):
    # the measured integrator error of a contact: a pair, or a sphere on a wall (measured apart)
    return "mercurydpm/wall" if contact.j is None else "mercurydpm"


def parameters(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None, criterion="force",
               eps_tol=1e-4, timestep=None):
    """The :class:`Viscoelastic` parameters of :func:`mercurydpm` (same arguments); ``timestep`` given instead of
    the measured rule is what the measurement of the integrator error runs."""
    if criterion != "force":
        raise InputError(f"MercuryDPM clips the normal force of the viscoelastic law at zero ({CLIP_LINES}) and has no "
                         "species that keeps it: it runs the criterion force only (give --criterion force, or leave "
                         "--criterion out)", name="criterion")
    t = types_of(Y, nu, radii, density, wall, eps, g, criterion="force")
    measured = t.measured
    A_model = calibrate(measured.eps if measured.eps is not None else eps, g, measured.rho).damping
    speeds = (float(g),) + tuple(float(v) for v in velocities if float(v) != float(g))
    rows = []
    for c in t.contacts:
        for v, q in zip(speeds, predict(c.A, c.rho, speeds, "force"), strict=True):
            rows.append((c, v, q.eps, q.collision_time))
    tmin = min(r[3] for r in rows)
    if timestep is None:
        timestep = round_down(min(tc / steps_per_collision(_key(c), e, eps_tol, "force") for c, _, e, tc in rows))
        worst = max(expected_error(_key(c), e, tc / timestep, "force") for c, _, e, tc in rows)
    else:
        worst = math.nan
    predictions = tuple({"contact": c.label, "g": v, "eps": e, "collision_time": tc,
                         "steps_per_collision": round(tc / timestep)} for c, v, e, tc in rows)
    friction = None if friction is None else interval(friction, "friction", 0, 10)
    return Viscoelastic(measured.A, A_model, measured.rho, measured.E_eff, measured.m_eff, measured.R_eff,
                        predictions, t.pairs, timestep, worst, speeds, t, eps, g, friction, tmin, eps_tol)


def _shear_modulus(t, i, j):
    # Mindlin's effective shear modulus 1 / ((2 - nu_i)/G_i + (2 - nu_j)/G_j), G = Y / (2 (1 + nu)); a wall: type i's
    G = [y / (2 * (1 + v)) for y, v in zip(t.Y, t.nu, strict=True)]
    j = i if j is None else j
    return 1.0 / ((2 - t.nu[i]) / G[i] + (2 - t.nu[j]) / G[j])


def _mixed_lines(mixed, c, comment, friction, t):
    """The lines that set the mixed species ``mixed`` of the contact ``c`` (a pair of types or a type on the wall)."""
    lines = [f"{mixed}->setEffectiveElasticModulus({c.E_eff!r});  // {comment}", f"{mixed}->setDissipation({c.A!r});"]
    if friction is not None:
        shear = _shear_modulus(t, c.i - 1, None if c.j is None else c.j - 1)
        lines += [f"{mixed}->setSlidingFrictionCoefficient({friction!r});", f"{mixed}->setEffectiveShearModulus({shear!r});"]
    return lines


def _driver(head, body):
    """The driver file: the comment and include lines ``head``, the class whose ``setupInitialConditions`` runs the
    statements ``body``, and a ``main`` that solves it."""
    return "\n".join(head + ["", "class Calibrated : public Mercury3D", "{", "public:",
                              "    void setupInitialConditions() override", "    {"]
                     + ["        " + b for b in body]
                     + ["    }", "};", "", "int main(int argc, char* argv[])", "{", "    Calibrated problem;",
                        "    problem.setName(\"calibrated\");", "    problem.solve(argc, argv);", "    return 0;", "}"])


def text(p):
    """The driver file of the :class:`Viscoelastic` parameters ``p``: it compiles and runs as printed (with the
    user's particles at the placeholder line)."""
    t, friction = p.types, p.friction
    # the species classes (Kernel/Species/HertzianBSHPViscoelasticSpecies.h, ...MindlinSpecies.h of the source); a
    # species has a density; a bare normal-force species has none and cannot be added to the species handler
    species = "HertzianBSHPViscoelasticMindlinSpecies" if friction is not None else "HertzianBSHPViscoelasticSpecies"
    version = measured_version("mercurydpm")
    lines = measurement_lines(t, p.eps, p.g, "//", "force") + type_lines(t, "//") + [
        f"// MercuryDPM clips the normal force at zero ({CLIP_LINES}): the particles part when the force vanishes",
        "// (criterion force, delayed recovery), so A is calibrated for that criterion on derivation's certified evaluator",
        f"// (with the paper's criterion, contact ending at zero overlap, the first pair would have A = {p.A_this_model!r} s)",
        "// " + ("friction: none given (--friction MU), so the contacts are frictionless (mu = 0)" if friction is None
                 else f"friction coefficient mu = {friction!r} (--friction), Mindlin's shear modulus of each contact"),
        f"// time step {p.timestep!r} s: the error of MercuryDPM's integrator (velocity Verlet, {version}) in eps,",
        "// measured as K(eps)/N with N the steps per collision, stays below the tolerance "
        f"{p.eps_tol:g} (--eps-tol; at most {p.expected_error:.1e} expected)",
    ] + cost_lines("//", [(r["contact"], r["g"], r["collision_time"], r["eps"]) for r in p.predictions], p.timestep) + [
        f"// written from MercuryDPM's source ({MERCURYDPM_SOURCE}) and run in a build of it (derivation measure --for",
        "// mercurydpm); compile it as a driver of your build (a Drivers/ folder's CMakeLists.txt) or by hand:",
        "//   g++ -std=c++17 -O2 -DUNIX -I$SRC/Kernel -I$BUILD/Kernel calibrated.cpp $BUILD/Kernel/libMercuryBase.a "
        "-llapack -lblas",
        "#include \"Mercury3D.h\"",
        "#include \"Particles/SphericalParticle.h\"",
        f"#include \"Species/{species}.h\"",
    ] + (["#include \"Walls/InfiniteWall.h\""] if t.walls else []) + [
    ]
    n_species = 1 if t.single else t.n
    body = []
    for k in range(n_species):
        own = next(c for c in t.pairs if c.i == k + 1 and c.j == k + 1)
        body += [f"auto s{k + 1} = speciesHandler.copyAndAddObject({species}());"
                 + ("  // every type and the walls" if t.single else f"  // type {k + 1}"),
                 f"s{k + 1}->setDensity({t.density[k]!r});",
                 f"s{k + 1}->setEffectiveElasticModulus({own.E_eff!r});  // E* of like pairs: Y / (2 (1 - nu^2))",
                 f"s{k + 1}->setDissipation({own.A!r});  // A (s), criterion force"]
        if friction is not None:
            body += [f"s{k + 1}->setSlidingFrictionCoefficient({friction!r});",
                     f"s{k + 1}->setEffectiveShearModulus({_shear_modulus(t, k, k)!r});"]
    if not t.single:
        for c in t.pairs:
            if c.i != c.j:
                body += _mixed_lines(f"speciesHandler.getMixedObject(s{c.i}, s{c.j})", c, f"pair {c.label}",
                                     friction, t)
    if t.walls:
        if t.single:
            body += ["// the wall z = 0 (the particles above it), of the species of the spheres",
                     "InfiniteWall wall;", "wall.setSpecies(s1);"]
        else:
            # the wall's own species, and each type's contact with it the mixed species of the two
            body += ["// the wall z = 0 (the particles above it), its own species; each type's contact with it is the "
                     "mixed species",
                     f"auto w = speciesHandler.copyAndAddObject({species}());",
                     f"w->setDensity({t.density[0]!r});  // a wall does not move: its density does not count"]
            for c in t.walls:
                body += _mixed_lines(f"speciesHandler.getMixedObject(s{c.i}, w)", c, c.label, friction, t)
            body += ["InfiniteWall wall;", "wall.setSpecies(w);"]
        body += ["wall.set(Vec3D(0.0, 0.0, -1.0), Vec3D(0.0, 0.0, 0.0));", "wallHandler.copyAndAddObject(wall);"]
    body += [f"setTimeStep({p.timestep!r});",
             "// ... your domain (setMin, setMax), gravity, particles (species s1" + ("" if t.single else f" to s{t.n}")
             + " by type) and setTimeMax here"]
    return _driver(lines, body)


#: Where MercuryDPM's reversible adhesive force is (the constant pull while the spheres overlap, the linear tail
#: beyond contact) and its Hertzian viscoelastic normal force (the Tsuji law, not clipped)
REVERSIBLE_LINES = ("Kernel/Interactions/AdhesiveForceInteractions/ReversibleAdhesiveInteraction.cc:94-103; "
                    "Kernel/Interactions/NormalForceInteractions/HertzianViscoelasticInteraction.cc:117-131")
#: The reach of the snippet's adhesive tail, ``f_max / k_a``, as a fraction of Hertz's undamped maximum overlap at
#: the target speed (the tail is then crossed in tens of steps; its energy enters the calibration exactly)
TAIL_FRACTION = 0.1


@dataclass(frozen=True)
class ReversibleAdhesive(AdhesiveStep):
    """The parameters of MercuryDPM's DMT snippet (:func:`mercurydpm_dmt`): the ``dissipation`` (the Tsuji law's u)
    that gives the target with the attraction and its tail, the pull ``adhesion_force_max`` = 4 pi gamma R_eff
    (N), the tail's ``adhesion_stiffness`` (N/m) and reach (m), ``tail_energy`` = f_max reach / m_eff (m^2/s^2:
    what the tail adds to g^2 on the way in and takes on the way out), the effective modulus, ``c`` and ``k`` of
    the Tsuji law per unit effective mass, the surface energy."""
    dissipation: float
    adhesion_force_max: float
    adhesion_stiffness: float
    reach: float
    tail_energy: float
    E_eff: float
    c: float
    k: float
    surface_energy: float
    Y: float = field(metadata=HIDDEN)
    nu: float = field(metadata=HIDDEN)
    code: ClassVar[str] = "mercurydpm"


def far_eps(collide, g, tail_energy):
    """eps far from the contact of a law whose attraction reaches beyond it by a conservative tail of energy
    ``tail_energy`` per unit mass (``f_max reach / m_eff``; ``v^2`` gains it on the way in and loses it on the
    way out): the contact is met at ``g0 = sqrt(g^2 + tail_energy)``, left at ``eps0 g0`` (``collide(g0)``: an
    :class:`~derivation.arbiter.adhesion.AdhesiveCollision`), and the spheres get out of the tail only if
    ``(eps0 g0)^2 > tail_energy``.  Returns 0.0 where they stay together.

    Examples
    --------
    Without a tail eps is the contact's; with ``T = 0.44`` the contact is met at 1.2 and, left at 0.9 (eps0 = 0.75),
    the spheres get out at ``sqrt(0.81 - 0.44)``; left at 0.6 they stay together:

    >>> from types import SimpleNamespace
    >>> def contact(eps0):
    ...     return lambda v: SimpleNamespace(eps=eps0, stuck=False)
    >>> far_eps(contact(0.8), 1.0, 0.0), round(far_eps(contact(0.75), 1.0, 0.44) ** 2, 12), far_eps(contact(0.5), 1.0, 0.44)
    (0.8, 0.37, 0.0)
    """
    g0 = math.sqrt(g * g + tail_energy)
    c = collide(g0)
    if c.stuck:
        return 0.0
    out = (c.eps * g0) ** 2 - tail_energy
    return math.sqrt(out) / g if out > 0 else 0.0


def mercurydpm_dmt(eps, g, Y, nu, radii, density, surface_energy, velocities=(), wall=False, friction=None,
                   eps_tol=1e-4):
    """A MercuryDPM driver file with ``HertzianViscoelasticReversibleAdhesiveSpecies``: the Tsuji law with DMT's
    pull and MercuryDPM's linear tail beyond contact, one particle type.

    MercuryDPM's Hertzian viscoelastic force is ``(4/3) E* sqrt(R* delta) delta`` with the damping
    ``dissipation sqrt(m* k(delta))`` (not clipped: the Tsuji law with u = dissipation), and its reversible
    adhesive force pulls with ``f_max`` while the spheres overlap and with ``f_max + k_a delta`` for
    ``-f_max/k_a < delta < 0`` ({lines}), on the way in as on the way out.  The pull is DMT's, ``f_max = 4 pi gamma
    R_eff``; the tail is MercuryDPM's, conservative, and the snippet sets its reach to :data:`TAIL_FRACTION` of
    the maximum overlap.  eps and g are taken outside the tail (where a measurement sees them): the contact is met
    at ``sqrt(g^2 + T)`` and left with ``eps^2 g^2 + T``, ``T = f_max reach / m_eff`` (:func:`far_eps`), so the
    damping is calibrated on the DMT contact for that, and the sticking velocity is the speed below which the
    spheres do not get out of the tail.  The time step comes from MercuryDPM's integrator error (velocity Verlet)
    measured for this law at each speed where they part.

    Examples
    --------
    >>> p = mercurydpm_dmt(0.8, 0.05, 7e10, 0.3, [5e-5], 2700.0, 0.05)
    >>> "HertzianViscoelasticReversibleAdhesiveSpecies" in p.text, 0 < p.parameters.g_sticking < 0.05
    (True, True)
    """
    eps, g, radius = _adhesive_inputs(eps, g, radii, friction)
    term, f_max, reach, tail, m_eff, k, damping, collide, g_s = _dmt_contact(eps, g, Y, nu, radius, density,
                                                                            surface_energy, wall)
    speeds = [g] + [positive(x, "at") for x in velocities]
    # the integrator's error measured for this law in the build (tests/cases/measure_integrator_error.py: about
    # twice the viscoelastic law's at eps = 0.75, the attraction's kinks at contact and at the tail's end)
    dt, worst, shortest = adhesive_step("mercurydpm/dmt-wall" if wall else "mercurydpm/dmt",
                                        lambda v: collide(math.sqrt(v * v + tail)), speeds, g_s, eps_tol, "xi")
    p = ReversibleAdhesive(eps, g, radius, density, wall, None, eps_tol, g_sticking=g_s, m_eff=m_eff,
                           R_eff=radius if wall else radius / 2, timestep=dt, expected_error=worst,
                           collision_time=shortest, dissipation=damping / math.sqrt(k), adhesion_force_max=f_max,
                           # without adhesion any k_a > 0 gives the reach 0 / k_a = 0 (MercuryDPM stops at k_a = 0:
                           # ReversibleAdhesiveSpecies::getInteractionDistance, "adhesionStiffness cannot be zero")
                           adhesion_stiffness=f_max / reach if f_max > 0 else 1.0, reach=reach if f_max > 0 else 0.0,
                           tail_energy=tail, E_eff=effective_modulus(Y, nu), c=damping, k=k,
                           surface_energy=term.value, Y=Y, nu=nu)
    return Snippet(p, dmt_text(p))


mercurydpm_dmt.__doc__ = mercurydpm_dmt.__doc__.format(lines=REVERSIBLE_LINES)


def _dmt_contact(eps, g, Y, nu, radius, density, surface_energy, wall, rel=1e-10):
    """The calibrated contact of :func:`mercurydpm_dmt`: ``(term, f_max, reach, T, m_eff, k, damping, collide,
    g_s)``, the sticking velocity outside the tail to ``rel``."""
    term = adhesive_term("dmt", surface_energy, radius, None if wall else radius)
    f_max, reach, tail = tail_of(g, Y, nu, radius, density, surface_energy, wall)
    m_eff = _m_eff(radius, density, wall)
    g0 = math.sqrt(g * g + tail)
    # the damping of the DMT contact met at g0 (the contact's own sticking velocity is not needed: the far one is)
    model, per = MODELS["tsuji"], term.per_mass(m_eff)
    k = (rho_wall if wall else rho_identical)(Y, nu, radius, density)
    eps0 = math.sqrt(eps * eps * g * g + tail) / g0
    damping = calibrate_adhesive(eps0, g0, k, per, model)
    check_resolved(eps0, collide_adhesive(g0, damping, k, per, model, rtol=1e-11).eps, g0)

    def collide(v):
        return collide_adhesive(v, damping, k, per, model)

    g_s = _far_sticking(collide, g, tail, rel) if f_max > 0 else 0.0
    return term, f_max, reach, tail, m_eff, k, damping, collide, g_s


def _m_eff(radius, density, wall):
    """The effective mass of two like spheres (half a sphere's) or of a sphere on a wall (its own)."""
    return sphere_mass(radius, density) * (1.0 if wall else 0.5)


def _adhesive_inputs(eps, g, radii, friction):
    """``(eps, g, radius)`` of an adhesive snippet, checked (friction refused: MercuryDPM's friction species need a
    sliding stiffness that derivation does not calibrate)."""
    if friction is not None:
        raise InputError("friction: MercuryDPM's adhesive species with friction need a sliding stiffness that "
                         "derivation does not calibrate; leave --friction out", name="friction")
    return interval(eps, "eps", 0, 1, lo_open=True), positive(g, "g"), one_radius(radii)


def tail_of(g, Y, nu, radius, density, surface_energy, wall=False):
    """``(f_max, reach, T)`` of the snippet's reversible adhesion: DMT's pull ``4 pi gamma R_eff`` (N), the tail's
    reach (m: :data:`TAIL_FRACTION` of Hertz's undamped maximum overlap at ``g``, known before the damping is) and
    its energy ``T = f_max reach / m_eff`` (m^2/s^2).

    Examples
    --------
    >>> f, reach, T = tail_of(0.05, 7e10, 0.3, 5e-5, 2700.0, 0.05)
    >>> round(f / (4 * math.pi * 0.05 * 2.5e-5), 12), round(T / 0.05**2, 6)
    (1.0, 0.008374)
    """
    k = (rho_wall if wall else rho_identical)(Y, nu, radius, density)
    m_eff = _m_eff(radius, density, wall)
    f_max = adhesive_term("dmt", surface_energy, radius, None if wall else radius).force(0.0)
    reach = TAIL_FRACTION * (5 * g * g / (4 * k)) ** 0.4
    return f_max, reach, f_max * reach / m_eff


def _far_sticking(collide, g, tail, rel=1e-10):
    """The speed (outside the tail) below which the spheres stay together: the root of ``(eps0 g0)^2 - T``
    (continuous: ``-T`` where the contact itself sticks, and eps0 goes to 0 continuously at its sticking velocity)
    between 0 (where the damped contact returns less than the tail's energy) and ``g`` (where they part), by
    Brent's method."""
    from scipy.optimize import brentq  # heavy: only here

    def excess(v):
        g0 = math.sqrt(v * v + tail)
        c = collide(g0)
        return (0.0 if c.stuck else c.eps * g0) ** 2 - tail

    return brentq(excess, 0.0, g, xtol=rel * g * 1e-3, rtol=rel)


def dmt_text(p):
    """The driver file of the :class:`ReversibleAdhesive` parameters ``p``: it compiles and runs as printed (with
    the user's particles at the placeholder line)."""
    species = "HertzianViscoelasticReversibleAdhesiveSpecies"
    version = measured_version("mercurydpm")
    where = "one sphere on the wall z = 0" if p.wall else "two like spheres"
    lines = [
        f"// derivation calibrate --adhesion dmt --for mercurydpm: target eps = {p.eps} at g = {p.g} m/s ({where}),",
        f"// R = {p.radius!r} m, density = {p.density!r} kg/m^3, Y = {p.Y!r} Pa, nu = {p.nu!r}, surface energy "
        f"gamma = {p.surface_energy!r} J/m^2",
        f"// {species}: the Tsuji law (MercuryDPM's Hertzian viscoelastic force, not clipped, u = dissipation) with",
        "// DMT's pull f_max = 4 pi gamma R_eff while the spheres overlap and MercuryDPM's linear tail beyond",
        f"// contact, to f_max / k_a = {p.reach:.6g} m ({REVERSIBLE_LINES.split(';')[0]})",
        f"// eps and g are those outside the tail: the tail adds {p.tail_energy:.6g} m^2/s^2 to g^2 on the way in and",
        "// takes it on the way out; the dissipation is calibrated for that on derivation's integration",
        f"// below g_sticking = {p.g_sticking:.6g} m/s the spheres stay together (eps = 0)",
        f"// time step {p.timestep!r} s: the error of MercuryDPM's integrator (velocity Verlet, {version}) in eps",
        f"// stays below the tolerance {p.eps_tol:g} (--eps-tol; at most {p.expected_error:.1e} expected); shortest",
        f"// collision at the speeds given {p.collision_time:.4e} s",
    ]
    return _one_species_driver(p, species, lines, [
        f"s1->setEffectiveElasticModulus({p.E_eff!r});  // E* of like pairs: Y / (2 (1 - nu^2))",
        f"s1->setDissipation({p.dissipation!r});  // the Tsuji law's u, with the attraction on",
        f"s1->setAdhesionStiffness({p.adhesion_stiffness!r});  // k_a (N/m): the tail's slope",
        f"s1->setAdhesionForceMax({p.adhesion_force_max!r});  // 4 pi gamma R_eff (N)"])


def _one_species_driver(p, species, comments, settings):
    """The driver file of an adhesive snippet ``p`` of one species (one particle type; the wall of it with
    ``p.wall``): the ``comments``, how to compile it, the includes, and the species' ``settings`` lines after its
    density."""
    head = comments + [
        f"// written from MercuryDPM's source ({MERCURYDPM_SOURCE}) and run in a build of it; compile it as a driver",
        "// of your build or by hand:",
        "//   g++ -std=c++17 -O2 -DUNIX -I$SRC/Kernel -I$BUILD/Kernel calibrated.cpp $BUILD/Kernel/libMercuryBase.a "
        "-llapack -lblas",
        "#include \"Mercury3D.h\"",
        "#include \"Particles/SphericalParticle.h\"",
        f"#include \"Species/{species}.h\"",
    ] + (["#include \"Walls/InfiniteWall.h\""] if p.wall else [])
    body = [f"auto s1 = speciesHandler.copyAndAddObject({species}());" + ("  // the sphere and the wall" if p.wall
                                                                         else ""),
            f"s1->setDensity({p.density!r});"] + settings
    if p.wall:
        body += ["InfiniteWall wall;", "wall.setSpecies(s1);",
                 "wall.set(Vec3D(0.0, 0.0, -1.0), Vec3D(0.0, 0.0, 0.0));", "wallHandler.copyAndAddObject(wall);"]
    body += [f"setTimeStep({p.timestep!r});",
             "// ... your domain (setMin, setMax), gravity, particles (species s1) and setTimeMax here"]
    return _driver(head, body)


#: Where MercuryDPM's JKR adhesive force is (JKR's pull-off force while the spheres overlap; the tail beyond contact
#: unreached, the species setting no interaction distance) and its linear viscoelastic normal force (not clipped)
JKR_LINES = ("Kernel/Interactions/AdhesiveForceInteractions/JKRAdhesiveInteraction.cc:94-104; "
             "Kernel/Species/AdhesiveForceSpecies/JKRAdhesiveSpecies.cc:100-111; "
             "Kernel/Interactions/NormalForceInteractions/LinearViscoelasticInteraction.cc:112-117")


@dataclass(frozen=True)
class JKRAdhesive(AdhesiveStep):
    """The parameters of MercuryDPM's JKR-species snippet (:func:`mercurydpm_jkr`): the linear spring
    ``stiffness`` (N/m) and the ``dissipation`` (kg/s) that give the target with the attraction, MercuryDPM's
    ``surfaceEnergy`` (``2 gamma``, J/m^2), the ``pull`` 3 pi gamma R_eff (N) it gives, ``c`` and ``k`` of the
    linear law per unit effective mass, the surface energy gamma."""
    stiffness: float
    dissipation: float
    mercury_surface_energy: float
    pull: float
    c: float
    k: float
    surface_energy: float
    code: ClassVar[str] = "mercurydpm"


def mercurydpm_jkr(eps, g, Y, nu, radii, density, surface_energy, velocities=(), wall=False, friction=None,
                   eps_tol=1e-4):
    """A MercuryDPM driver file with ``LinearViscoelasticFrictionJKRAdhesiveSpecies``: the linear law with the pull
    of MercuryDPM's JKR species, one particle type.

    MercuryDPM's linear viscoelastic force is ``k delta + dissipation delta'`` while the spheres overlap (not
    clipped: the linear law, criterion xi), and its JKR adhesive force (despite the name, not JKR's contact) is the
    constant ``(3/2) pi surfaceEnergy R_eff`` while they overlap, with a tail beyond contact that the species never
    reaches ({lines}; run: the adhesion stiffness does not change eps).  With ``surfaceEnergy = 2 gamma`` (JKR's
    work of adhesion) the pull is JKR's pull-off force ``3 pi gamma R_eff``: DMT's law with 3/4 of DMT's pull
    (:data:`derivation.adhesion.CODE_TERMS`' ``jkr-mercurydpm``).  The spring is LIGGGHTS's ``hooke`` rule at
    ``g`` (:func:`~derivation.applications.dem.common.hooke_stiffness`: Hertz's maximum overlap), the dissipation is
    calibrated on the integration of this law with the attraction.  The pull switches on and off at contact within
    a step, an error of first order (at most the two jumps' impulse over a step relative to ``m_eff g``, 0.43 of it
    measured), and so does the damping force ``c eps g`` at the contact's end (an error up to ``c eps dt``,
    measured); with MercuryDPM's measured velocity-Verlet error they set the time step.

    Examples
    --------
    >>> p = mercurydpm_jkr(0.8, 0.05, 7e10, 0.3, [5e-5], 2700.0, 0.05)
    >>> "LinearViscoelasticFrictionJKRAdhesiveSpecies" in p.text, 0 < p.parameters.g_sticking < 0.05
    (True, True)
    """
    eps, g, radius = _adhesive_inputs(eps, g, radii, friction)
    term, per, m_eff, k_n, k, damping, g_s = _jkr_contact(eps, g, Y, nu, radius, density, surface_energy, wall)
    model = MODELS["linear"]
    speeds = [g] + [positive(x, "at") for x in velocities]
    dt, worst, shortest = adhesive_step("mercurydpm/jkr-wall" if wall else "mercurydpm/jkr",
                                        lambda v: collide_adhesive(v, damping, k, per, model), speeds, g_s, eps_tol,
                                        "xi", jumps=2.0 * per.force(0.0), damping_end=damping)
    p = JKRAdhesive(eps, g, radius, density, wall, None, eps_tol, g_sticking=g_s, m_eff=m_eff,
                    R_eff=radius if wall else radius / 2, timestep=dt, expected_error=worst, collision_time=shortest,
                    stiffness=k_n, dissipation=damping * m_eff, mercury_surface_energy=2.0 * term.value,
                    pull=term.force(0.0), c=damping, k=k, surface_energy=term.value)
    return Snippet(p, jkr_text(p))


mercurydpm_jkr.__doc__ = mercurydpm_jkr.__doc__.format(lines=JKR_LINES)


def _jkr_contact(eps, g, Y, nu, radius, density, surface_energy, wall, rel=1e-10):
    """The calibrated contact of :func:`mercurydpm_jkr`: ``(term, per, m_eff, k_n, k, damping, g_s)``."""
    m, m_eff = sphere_mass(radius, density), _m_eff(radius, density, wall)
    k_n = hooke_stiffness(Y, nu, radius, m, g) if wall else hooke_stiffness(Y, nu, radius, m, g, radius, m)
    model, k = MODELS["linear"], k_n / m_eff
    term = adhesive_term("jkr-mercurydpm", surface_energy, radius, None if wall else radius)
    per = term.per_mass(m_eff)
    damping = calibrate_adhesive(eps, g, k, per, model)
    check_resolved(eps, collide_adhesive(g, damping, k, per, model, rtol=1e-11).eps, g)
    g_s = sticking_velocity(damping, k, per, model, rel=rel) if term.value > 0 else 0.0
    return term, per, m_eff, k_n, k, damping, g_s


def surface_energy_from_sticking(adhesion, eps, g, g_sticking, Y, nu, radii, density, wall=False, rel=1e-7):
    """The surface energy gamma (J/m^2) with which the contact of MercuryDPM's snippet for ``adhesion`` (``dmt``:
    :func:`mercurydpm_dmt`, the sticking velocity outside its tail; ``jkr``: :func:`mercurydpm_jkr`), its damping
    calibrated to ``eps`` at ``g``, sticks below the measured ``g_sticking``: Brent's method on ``ln gamma``
    (``g_s`` grows with gamma), each step a calibration and a sticking velocity on the integration.

    Raises
    ------
    derivation.checks.InputError
        Naming ``g_sticking`` at or above ``g`` or where no surface energy gives it with this eps; ``eps`` for
        eps = 1 (nothing sticks without damping).

    Examples
    --------
    >>> gamma = surface_energy_from_sticking("jkr", 0.8, 0.05, 0.003, 7e10, 0.3, [5e-5], 2700.0)
    >>> round(mercurydpm_jkr(0.8, 0.05, 7e10, 0.3, [5e-5], 2700.0, gamma).parameters.g_sticking, 9)
    0.003
    """
    from scipy.optimize import brentq  # heavy: only here

    if adhesion not in ("dmt", "jkr"):
        raise InputError(f"adhesion must be dmt or jkr, got {adhesion!r}", name="adhesion")
    eps, g, radius = _adhesive_inputs(eps, g, radii, None)
    contact = _dmt_contact if adhesion == "dmt" else _jkr_contact
    gs = positive(g_sticking, "g_sticking")
    if not gs < g:
        raise InputError(f"g_sticking must lie below g (the spheres part at g = {g}), got {gs}", name="g_sticking")
    if eps == 1:
        raise InputError("eps: with eps = 1 (no damping) nothing sticks: no sticking velocity to match", name="eps")
    seen = {}

    def miss(x):   # ln(g_s / g_sticking) at gamma = e^x; 50 where no damping gives eps (the pull takes more)
        if x not in seen:
            try:
                g_s = contact(eps, g, Y, nu, radius, density, math.exp(x), wall, rel / 10)[-1]
                seen[x] = math.log(g_s / gs)
            except InputError:
                seen[x] = 50.0
        return seen[x]

    # the start: the pull that does the work m_eff g_s^2 / 2 over a hundredth of R_eff; then out by factors of 4
    # until the miss changes sign
    r_eff = radius if wall else radius / 2
    lo = hi = math.log(_m_eff(radius, density, wall) * gs * gs / 2 / (4 * math.pi * r_eff * r_eff / 100))
    for _ in range(40):
        if miss(lo) < 0:
            break
        lo -= math.log(4)
    for _ in range(40):
        if miss(hi) > 0:
            break
        lo, hi = max(lo, hi), hi + math.log(4)
    if not miss(lo) < 0 < miss(hi):   # pragma: no cover - 4^40 either way
        raise InputError(f"g_sticking: no surface energy gives g_s = {gs} with eps = {eps} at g = {g}", name="g_sticking")
    # beyond the largest surface energy that still gives eps no calibration exists (the miss is 50 there): bisect
    # towards that edge until a finite miss above 0 closes the bracket, or the edge shows that g_s stays below
    for _ in range(24):
        if miss(hi) < 50:
            break
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if miss(mid) < 0 else (lo, mid)
    else:
        raise InputError(f"g_sticking: no surface energy gives g_s = {gs} with eps = {eps} at g = {g} (at the "
                         "largest that still gives eps the spheres stick below a smaller speed)", name="g_sticking")
    return math.exp(brentq(miss, lo, hi, xtol=rel / 10, rtol=1e-15))


def jkr_text(p):
    """The driver file of the :class:`JKRAdhesive` parameters ``p``: it compiles and runs as printed (with the
    user's particles at the placeholder line)."""
    species = "LinearViscoelasticFrictionJKRAdhesiveSpecies"
    version = measured_version("mercurydpm")
    where = "one sphere on the wall z = 0" if p.wall else "two like spheres"
    lines = [
        f"// derivation calibrate --adhesion jkr --for mercurydpm --model linear: target eps = {p.eps} at g = {p.g} m/s",
        f"// ({where}), R = {p.radius!r} m, density = {p.density!r} kg/m^3, surface energy gamma = "
        f"{p.surface_energy!r} J/m^2",
        f"// {species}: the linear law (MercuryDPM's linear viscoelastic",
        "// force, not clipped: the contact ends at zero overlap) with the pull (3/2) pi surfaceEnergy R_eff while the",
        f"// spheres overlap; surfaceEnergy = 2 gamma, so the pull is JKR's pull-off force 3 pi gamma R_eff = {p.pull:.6g} N",
        "// (not JKR's contact: no snap-in, no neck; the species' tail beyond contact is never reached:",
        f"// {JKR_LINES.split(';')[1].strip()})",
        "// the stiffness is LIGGGHTS's hooke rule at g (Hertz's maximum overlap); the dissipation is calibrated for",
        "// the target with the pull on, on derivation's integration",
        f"// below g_sticking = {p.g_sticking:.6g} m/s the spheres stay together (eps = 0)",
        f"// time step {p.timestep!r} s: the error of MercuryDPM's integrator (velocity Verlet, {version}), of the",
        "// pull's switching within a step and of the damping force's at the contact's end stay below the tolerance",
        f"// {p.eps_tol:g} in eps (--eps-tol; at most {p.expected_error:.1e} expected);",
        f"// shortest collision at the speeds given {p.collision_time:.4e} s",
    ]
    return _one_species_driver(p, species, lines, [
        f"s1->setStiffness({p.stiffness!r});  // k_n (N/m)",
        f"s1->setDissipation({p.dissipation!r});  // (kg/s), with the pull on",
        f"s1->setSurfaceEnergy({p.mercury_surface_energy!r});  // 2 gamma (J/m^2): JKR's work of adhesion"])


#: The snippets of this module (see :data:`derivation.applications.dem.lammps.TARGETS`).
TARGETS = ((None, mercurydpm, ("viscoelastic",), True, None),)

#: The adhesive snippets of this module: ``{adhesion: (writer, model)}``.
ADHESIVE = {"dmt": (mercurydpm_dmt, "tsuji"), "jkr": (mercurydpm_jkr, "linear")}
#: The adhesive snippets whose surface energy this module finds from a measured sticking velocity itself (its DMT
#: snippet's g_s is the one outside MercuryDPM's tail, its JKR species' law is the linear one): ``{adhesion:
#: finder(eps, g, g_sticking, Y, nu, radii, density, wall=)}``.
FROM_STICKING = {law: functools.partial(surface_energy_from_sticking, law) for law in ("dmt", "jkr")}
