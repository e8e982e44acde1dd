"""MercuryDPM (no package; a source build): ``HertzianBSHPViscoelasticSpecies``, the viscoelastic law with the
normal force clipped at zero.

(Kernel/Interactions/NormalForceInteractions/HertzianBSHPViscoelasticInteraction.cc): ``k = (4/3) E* sqrt(R*
delta)``, ``F = max(0, k delta + (3/2) A k delta')``, the same law with ``E* = E_eff`` and dissipation ``A``,
except that the particles separate when the force vanishes, before ``delta = 0`` (delayed recovery, the criterion
``force``).  That changes eps from the term ``u^(5/2)`` on, so :func:`mercurydpm` calibrates A for the force
criterion and prints beside it the A of the criterion xi.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

from ...arbiter.integration import collide
from ...checks import positive
from ..calibration import calibrate
from .common import (
    HIDDEN,
    Snippet,
    Types,
    durations,
    friction_text,
    measurement_lines,
    timestep_of,
    type_lines,
    types_of,
)

__all__ = ["mercurydpm", "TARGETS", "Viscoelastic", "parameters", "text"]



@dataclass(frozen=True)
class Viscoelastic:
    """The parameters of a MercuryDPM snippet (:func:`mercurydpm`): the measured contact's ``A`` (criterion force)
    and ``A_this_model`` (the A of the criterion xi), its ``rho`` and effective values, the eps and collision time
    at each speed of ``at`` (``predictions``), every pair of types, and the time step."""
    A: float
    A_this_model: float
    rho: float
    E_eff: float
    m_eff: float
    R_eff: float
    predictions: tuple
    pairs: tuple
    types: Types = field(metadata=HIDDEN)
    eps: object = field(metadata=HIDDEN)
    g: float = field(metadata=HIDDEN)
    friction: float | None = field(metadata=HIDDEN)
    collision_time_min: float = field(metadata=HIDDEN)
    timestep: float = field(metadata=HIDDEN)
    code: ClassVar[str] = "mercurydpm"


def mercurydpm(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None):
    """MercuryDPM ``HertzianBSHPViscoelasticSpecies`` parameters (force criterion, see module doc; not run here).

    With one material (one ``eps``) a single species serves every size and the walls: MercuryDPM forms
    each pair's effective mass itself.  With several materials (one ``eps`` per pair) each type gets a
    species and each unlike pair its mixed species (``speciesHandler.getMixedObject``) with that pair's
    ``E*`` and A.

    Examples
    --------
    >>> p = mercurydpm(0.9, 1.0, 2.1e11, 0.3, 0.01, 7800)
    >>> p.parameters.A > p.parameters.A_this_model
    True
    """
    p = parameters(eps, g, Y, nu, radii, density, velocities, wall, friction)
    return Snippet(p, text(p))


def parameters(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None):
    """The :class:`Viscoelastic` parameters of :func:`mercurydpm` (same arguments)."""
    t = types_of(Y, nu, radii, density, wall, eps, g, criterion="force")
    measured = t.measured
    A_model = calibrate(measured.eps if measured.eps is not None else eps, g, measured.rho).damping
    rows = []
    for v in velocities:
        v = positive(v, "at")
        e_clip, t_clip, _ = collide(v, measured.A, measured.rho, criterion="force")
        rows.append({"g": v, "eps": e_clip, "collision_time": t_clip})
    tmin, dt = timestep_of(durations([g] + [r["g"] for r in rows], t.contacts, "force"))
    return Viscoelastic(measured.A, A_model, measured.rho, measured.E_eff, measured.m_eff, measured.R_eff,
                        tuple(rows), t.pairs, t, eps, g, friction, tmin, dt)


def text(p):
    """The driver lines of the :class:`Viscoelastic` parameters ``p``."""
    t, friction = p.types, p.friction
    # the species classes that exist (Kernel/Species/HertzianBSHPViscoelasticSpecies.h and ...MindlinSpecies.h of
    # kuwt/MercuryDPM_fork @af75c633; the self-test Drivers/SelfTests/Interactions/
    # HertzianBSHPInteractionTwoParticleElasticCollisionSelfTest.cpp uses the first): a species has a density; a
    # bare normal-force species has none and cannot be added to the species handler
    species = "HertzianBSHPViscoelasticMindlinSpecies" if friction is not None else "HertzianBSHPViscoelasticSpecies"
    lines = measurement_lines(t, p.eps, p.g, "//", "force") + type_lines(t, "//") + [
        "// MercuryDPM clips the normal force at zero: the particles part when the force vanishes (criterion force,",
        "// delayed recovery), so A is calibrated for that criterion on derivation's certified evaluator",
        f"// (with the paper's criterion, contact ending at zero overlap, the first pair would have A = {p.A_this_model!r} s)",
        friction_text(friction, "//"),
        f"// shortest collision at the velocities given: {p.collision_time_min:.4e} s -> time step {p.timestep:.3e} s "
        "(1/50 of it; the error of",
        "// MercuryDPM's integrator is not measured here: at 1/50 LAMMPS's adds 4e-4 to 4e-3, see derivation audit)",
        f"// written from MercuryDPM's source (kuwt/MercuryDPM_fork @af75c633, Kernel/Species/{species}.h); not run here",
        "// (MercuryDPM has no package): compile it in a driver as the self-test HertzianBSHPInteractionTwoParticle-",
        "// ElasticCollisionSelfTest.cpp does, the lines below inside setupInitialConditions()",
        "#include \"Mercury3D.h\"",
        f"#include \"Species/{species}.h\"",
    ]
    n_species = 1 if t.single else t.n
    for k in range(n_species):
        own = next(c for c in t.pairs if c.i == k + 1 and c.j == k + 1)
        lines += [f"auto s{k + 1} = speciesHandler.copyAndAddObject({species}());"
                  + ("  // every type and the walls" if t.single else f"  // type {k + 1}"),
                  f"s{k + 1}->setDensity({t.density[k]!r});",
                  f"s{k + 1}->setEffectiveElasticModulus({own.E_eff!r});  // E* of like pairs: Y / (2 (1 - nu^2))",
                  f"s{k + 1}->setDissipation({own.A!r});"]
        if friction is not None:
            lines.append(f"s{k + 1}->setSlidingFrictionCoefficient({friction!r});  // set a sliding stiffness too")
    if not t.single:
        for c in t.pairs:
            if c.i != c.j:
                lines += [f"speciesHandler.getMixedObject(s{c.i}, s{c.j})->setEffectiveElasticModulus({c.E_eff!r});",
                          f"speciesHandler.getMixedObject(s{c.i}, s{c.j})->setDissipation({c.A!r});"]
        if t.walls:
            lines.append("// walls: give each wall the species of the type whose wall contact was measured")
    lines.append(f"setTimeStep({p.timestep:.3e});")
    return "\n".join(lines)


#: The snippets of this module (see :data:`derivation.applications.dem.lammps.TARGETS`).
TARGETS = ((None, mercurydpm, ("viscoelastic",), False, None),)
