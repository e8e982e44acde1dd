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

import math
from dataclasses import dataclass, field
from typing import ClassVar

from ...checks import InputError, interval
from ..calibration import calibrate, predict
from ..timestep import expected_error, measured_version, steps_per_collision
from .common import HIDDEN, Snippet, Types, cost_lines, measurement_lines, round_down, type_lines, types_of

__all__ = ["mercurydpm", "TARGETS", "Viscoelastic", "parameters", "text", "MERCURYDPM_SOURCE", "CLIP_LINES"]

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
        "",
        "class Calibrated : public Mercury3D",
        "{",
        "public:",
        "    void setupInitialConditions() override",
        "    {",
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
    lines += ["        " + b for b in body] + [
        "    }",
        "};",
        "",
        "int main(int argc, char* argv[])",
        "{",
        "    Calibrated problem;",
        "    problem.setName(\"calibrated\");",
        "    problem.solve(argc, argv);",
        "    return 0;",
        "}",
    ]
    return "\n".join(lines)


#: The snippets of this module (see :data:`derivation.applications.dem.lammps.TARGETS`).
TARGETS = ((None, mercurydpm, ("viscoelastic",), True, None),)
