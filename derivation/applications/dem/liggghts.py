"""LIGGGHTS (the OS package ``liggghts``, LIGGGHTS-PUBLIC 3.8.0): ``pair_style gran model hertz`` (the Tsuji law)
and ``model hooke`` (the linear law), whose damping converts a ``coefficientRestitution`` itself.

LIGGGHTS has no viscoelastic damping; its ``hertz`` model is the Tsuji law with ``u = sqrt(5) |beta|``,
``beta = ln e / sqrt(ln^2 e + pi^2)`` (src/normal_model_hertz.h:237), its ``hooke`` model the linear law with
``u = 2 |beta|``; ``limitForce on`` clips the normal force at zero (the criterion force).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar

from ...adhesion import adhesive_term
from ...arbiter.adhesion import collide_adhesive
from ...checks import InputError, interval, positive
from ..adhesion import calibrate_contact
from ..conversions import CONVERSIONS, eps_of_u
from ..timestep import expected_error, measured_version, steps_per_collision
from .common import (
    HIDDEN,
    AdhesiveStep,
    LogSetup,
    Snippet,
    adhesive_step,
    cost_lines,
    friction_text,
    log_setup,
    one_radius,
    round_down,
)

__all__ = ["liggghts", "liggghts_linear", "liggghts_cohesion", "LIGGGHTS_VERSION", "LIGGGHTS_LOG", "TARGETS",
           "ADHESIVE", "Restitution", "Cohesion", "parameters", "text", "cohesion_text"]


#: The LIGGGHTS release whose input syntax the snippets use (the OS package ``liggghts``).
LIGGGHTS_VERSION = "LIGGGHTS-PUBLIC 3.8.0"


#: The lines every snippet starts its input with (before the box and the atoms).
_PREAMBLE = [
    f"# run as printed in {LIGGGHTS_VERSION} (apt-get install liggghts)",
    "atom_style granular",
    "atom_modify map array",
    "communicate single vel yes",
    "newton off",
    "units si",
    "hard_particles yes    # LIGGGHTS refuses Young's moduli above 1e9 Pa in SI units without it",
]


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
    >>> [line for line in p.text.splitlines() if line.startswith("fix m3")]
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
    >>> [round(float(line.split()[-1]), 12) for line in p.text.splitlines() if line.startswith(("fix m3", "fix m5"))]
    [0.436287762687, 1.0]
    """
    return _liggghts(eps, g, Y, nu, radii, density, velocities, wall, friction, criterion, eps_tol, "linear")


@dataclass(frozen=True)
class Restitution:
    """The parameters of a LIGGGHTS snippet (:func:`liggghts`, :func:`liggghts_linear`): the
    ``coefficientRestitution`` of every contact (``inputs``, keyed ``"1-1"``, ``"1-wall"``), the timestep and the
    error LIGGGHTS's integrator is expected to add to eps there."""
    inputs: dict
    timestep: float
    expected_error: float
    setup: LogSetup = field(metadata=HIDDEN)
    law: str = field(metadata=HIDDEN)
    criterion: str = field(metadata=HIDDEN)
    g: float = field(metadata=HIDDEN)
    friction: float | None = field(metadata=HIDDEN)
    eps_tol: float = field(metadata=HIDDEN)
    code: ClassVar[str] = "liggghts"

    @property
    def key(self):
        """The name of this law's measured integrator error (:mod:`derivation.applications.timestep`)."""
        return "liggghts" if self.law == "tsuji" else "liggghts/hooke"


def parameters(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None, criterion="xi", eps_tol=1e-4,
               law="tsuji"):
    """The :class:`Restitution` parameters of :func:`liggghts` (``law="tsuji"``) or :func:`liggghts_linear`
    (``law="linear"``), same arguments.

    Raises
    ------
    derivation.checks.InputError
        Naming ``eps`` where a contact needs a ``coefficientRestitution`` LIGGGHTS refuses.
    """
    style = {"tsuji": "hertz", "linear": "hooke"}[law]
    key = "liggghts" if law == "tsuji" else "liggghts/hooke"
    conversion = LIGGGHTS_LOG[style, criterion]
    s = log_setup(eps, g, Y, nu, radii, density, velocities, wall, criterion, conversion, law=law)
    low = min(s.inputs.values())
    if low <= conversion.e_min:  # run: "0.05 < coefficientRestitution <= 1 required"
        lowest = conversion.e_min if criterion == "xi" else eps_of_u(conversion.law, conversion.formula(conversion.e_min), criterion)
        raise InputError(f"eps: {LIGGGHTS_VERSION} requires 0.05 < coefficientRestitution <= 1 "
                         f"(src/global_properties.cpp:488): {style}, criterion {criterion}, reaches eps > {lowest:.5f} "
                         f"only (this target needs coefficientRestitution = {low:.4g})", name="eps")
    dt = round_down(min(t / steps_per_collision(key, e, eps_tol, criterion) for t, e in s.collisions))
    worst = max(expected_error(key, e, t / dt, criterion) for t, e in s.collisions)
    friction = None if friction is None else interval(friction, "friction", 0, 10)
    return Restitution(s.labelled(s.inputs), dt, worst, s, law, criterion, g, friction, eps_tol)


def text(p):
    """The input lines of the :class:`Restitution` parameters ``p``."""
    s, criterion, law, g, friction = p.setup, p.criterion, p.law, p.g, p.friction
    n, Ys, nus, rs, ds, inputs, springs, wall = s.n, s.Y, s.nu, s.radii, s.density, s.inputs, s.springs, s.wall
    style = {"tsuji": "hertz", "linear": "hooke"}[law]
    # a wall is a material of its own in LIGGGHTS: type n + i is the wall that the spheres of type i meet, of
    # their material, its coefficientRestitution with type i the i-wall input (the other entries never meet)
    types = n + (n if wall else 0)
    mat = list(range(n)) + (list(range(n)) if wall else [])

    def entry(a, b):
        i, j = min(a, b), max(a, b)
        return inputs[i, j] if j < n else inputs[j - n, None]  # j: a wall type

    matrix = " ".join(repr(entry(a, b)) for a in range(types) for b in range(types))
    mu = 0.0 if friction is None else friction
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
        for (i, j), e in zip(s.pairs, s.targets, strict=True)]
    if springs:
        lines.append(f"# characteristicVelocity = g = {g!r} m/s: LIGGGHTS's k_n then gives Hertz's maximum overlap at g "
                     "(eps does not depend on it); k_n per pair: " + ", ".join(
                         f"{i + 1}-{'wall' if j is None else j + 1} {k:.6g} N/m" for (i, j), k in springs.items()))
    lines += [
        friction_text(friction, "#"),
        f"# shortest collision at the velocities given: {min(t for t, _ in s.collisions):.4e} s -> timestep {p.timestep!r} s: "
        "every contact gets at least 1.5 K(eps)/tol steps,",
        f"# the error of the integrator of {measured_version(p.key)} (fix nve/sphere) in eps measured as K(eps)/N; "
        f"expected error in eps at most {p.expected_error:.1e} (tolerance {p.eps_tol:g}, --eps-tol)",
    ] + cost_lines("#", s.runs(), p.timestep) + [
    ] + _PREAMBLE + [
        "# ... create the box and the atoms here (one atom type per entry above) ...",
        f"neighbor {0.1 * min(rs)!r} bin",
        "neigh_modify delay 0 every 1 check yes   # lists rebuilt as soon as an atom may have moved half the skin",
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
    lines += [f"timestep {p.timestep!r}",
              "fix integrate all nve/sphere   # the integrator the timestep was measured with; one per atom, no other"]
    return "\n".join(lines)


def _liggghts(eps, g, Y, nu, radii, density, velocities, wall, friction, criterion, eps_tol, law):
    p = parameters(eps, g, Y, nu, radii, density, velocities, wall, friction, criterion, eps_tol, law)
    return Snippet(p, text(p))


#: LIGGGHTS's own conversion of e, by its model (hertz: the Tsuji law, hooke: linear) and criterion (limitForce
#: off, on)
LIGGGHTS_LOG = {(style, c.criterion): c for c in CONVERSIONS for style in ("hertz", "hooke")
                if c.code == "LIGGGHTS" and style in c.setting}


@dataclass(frozen=True)
class Cohesion(AdhesiveStep):
    """The parameters of LIGGGHTS's cohesive snippet (:func:`liggghts_cohesion`): the ``coefficientRestitution``
    whose damping gives the target with the cohesion on, the Tsuji law's ``u`` and ``c`` it stands for, the
    cohesion energy density, the sticking velocity, the timestep and the expected error in eps there."""
    coefficient_restitution: float
    u: float
    c: float
    k: float
    cohesion_energy_density: float
    cohesion: str = field(metadata=HIDDEN)
    Y: float = field(metadata=HIDDEN)
    nu: float = field(metadata=HIDDEN)
    code: ClassVar[str] = "liggghts"


def liggghts_cohesion(eps, g, Y, nu, radii, density, cohesion_energy_density, velocities=(), wall=False,
                      friction=None, eps_tol=1e-4, cohesion="sjkr"):
    """LIGGGHTS input for the Tsuji law with ``cohesion sjkr`` (or ``sjkr2``), one particle type.

    LIGGGHTS's ``hertz`` model damps as the Tsuji law with ``u = sqrt(5) |beta|`` whatever the cohesion
    (src/normal_model_hertz.h:237; the cohesion model adds its force afterwards, src/cohesion_model_sjkr.h:66-72):
    its ``coefficientRestitution`` is then not the eps it gives.  Printed here is the input whose ``u`` gives the
    target with the cohesion on (:func:`derivation.applications.adhesion.calibrate_contact`, model tsuji), and
    the sticking velocity.  The contact ends at zero overlap (``limitForce off``; criterion xi).

    Returns
    -------
    Snippet
        Its ``parameters`` (:class:`Cohesion`) and its ``text``.

    Examples
    --------
    >>> p = liggghts_cohesion(0.8, 0.05, 7e10, 0.3, [5e-5], 2700.0, 3e5)
    >>> [line.split()[:4] for line in p.text.splitlines() if line.startswith("fix m5")]
    [['fix', 'm5', 'all', 'property/global']]
    """
    radius = one_radius(radii)
    if cohesion not in ("sjkr", "sjkr2"):
        raise InputError(f"cohesion must be sjkr or sjkr2, got {cohesion!r}", name="cohesion")
    r = calibrate_contact(eps, g, Y, nu, radius, density, cohesion, cohesion_energy_density, "tsuji", wall)
    u = r.damping / math.sqrt(r.stiffness)           # the Tsuji law: u = c / sqrt(k)
    beta = u / math.sqrt(5.0)
    if not beta < 1:
        raise InputError(f"eps: with this cohesion the target needs u = {u:.4g} >= sqrt(5), beyond any "
                         "coefficientRestitution of LIGGGHTS's hertz model", name="eps")
    e = math.exp(-math.pi * beta / math.sqrt(1.0 - beta * beta))
    if not e > 0.05:
        raise InputError(f"eps: {LIGGGHTS_VERSION} requires 0.05 < coefficientRestitution <= 1 "
                         f"(src/global_properties.cpp:488); with this cohesion the target needs {e:.4g}", name="eps")
    per = adhesive_term(cohesion, cohesion_energy_density, radius, None if wall else radius).per_mass(r.m_eff)
    dt, worst, shortest = adhesive_step("liggghts", lambda v: collide_adhesive(v, r.damping, r.stiffness, per, r.model),
                                        [g] + [positive(x, "at") for x in velocities], r.g_sticking, eps_tol)
    friction = None if friction is None else interval(friction, "friction", 0, 10)
    p = Cohesion(eps, g, radius, density, wall, friction, eps_tol, g_sticking=r.g_sticking, m_eff=r.m_eff,
                 R_eff=r.R_eff, timestep=dt, expected_error=worst, collision_time=shortest, coefficient_restitution=e,
                 u=u, c=r.damping, k=r.stiffness, cohesion_energy_density=r.value, cohesion=cohesion, Y=Y, nu=nu)
    return Snippet(p, cohesion_text(p))


def cohesion_text(p):
    """The input lines of the :class:`Cohesion` parameters ``p``."""
    types = 2 if p.wall else 1     # the wall is a material of its own (type 2), of the sphere's material
    what = "one sphere on a wall" if p.wall else "two like spheres"
    mu = 0.0 if p.friction is None else p.friction
    lines = [
        f"# derivation calibrate --adhesion {p.cohesion} --for liggghts: the Tsuji law (pair_style gran model hertz) "
        f"with cohesion {p.cohesion}, criterion xi (limitForce off)",
        f"# eps = {p.eps} at g = {p.g} m/s ({what}) with cohesionEnergyDensity = {p.cohesion_energy_density!r} "
        f"J/m^3: LIGGGHTS's damping ignores the cohesion,",
        f"# so coefficientRestitution = {p.coefficient_restitution!r} (u = {p.u!r}) is the input that gives the "
        "target with it, not the target",
        f"# R = {p.radius!r} m, Y = {p.Y!r} Pa, nu = {p.nu!r}, density = {p.density!r} kg/m^3; m_eff = {p.m_eff:.6g} "
        f"kg; below g_sticking = {p.g_sticking:.6g} m/s the spheres stay together (eps = 0)",
        friction_text(p.friction, "#"),
        f"# shortest collision at the speeds given: {p.collision_time:.4e} s -> timestep {p.timestep!r} s, expected "
        f"error in eps at most {p.expected_error:.1e} (tolerance {p.eps_tol:g}, --eps-tol)",
    ] + _PREAMBLE + [
        "# ... create the box and the atoms here (one atom type) ...",
        f"neighbor {0.1 * p.radius!r} bin",
        "neigh_modify delay 0 every 1 check yes   # lists rebuilt as soon as an atom may have moved half the skin",
        "fix m1 all property/global youngsModulus peratomtype " + " ".join([repr(p.Y)] * types),
        "fix m2 all property/global poissonsRatio peratomtype " + " ".join([repr(p.nu)] * types),
        f"fix m3 all property/global coefficientRestitution peratomtypepair {types} "
        + " ".join([repr(p.coefficient_restitution)] * types**2),
        f"fix m4 all property/global coefficientFriction peratomtypepair {types} " + " ".join([repr(mu)] * types**2),
        f"fix m5 all property/global cohesionEnergyDensity peratomtypepair {types} "
        + " ".join([repr(p.cohesion_energy_density)] * types**2),
        f"pair_style gran model hertz tangential history cohesion {p.cohesion}",
        "pair_coeff * *",
    ]
    if p.wall:
        lines += ["group type1 type 1",
                  f"fix wall1 type1 wall/gran model hertz tangential history cohesion {p.cohesion} primitive type 2 "
                  "zplane 0.0   # the wall's plane: adapt"]
    lines += [f"timestep {p.timestep!r}",
              "fix integrate all nve/sphere   # the integrator the timestep was measured with; one per atom, no other"]
    return "\n".join(lines)


def _cohesion_writer(cohesion):
    def write(eps, g, Y, nu, radii, density, cohesion_energy_density, velocities=(), wall=False, friction=None,
              eps_tol=1e-4):
        return liggghts_cohesion(eps, g, Y, nu, radii, density, cohesion_energy_density, velocities, wall, friction,
                                 eps_tol, cohesion)
    write.__name__ = f"liggghts_{cohesion}"
    return write


#: The adhesive snippets of this module: ``{adhesion: (writer, model)}``.
ADHESIVE = {"sjkr": (_cohesion_writer("sjkr"), "tsuji"), "sjkr2": (_cohesion_writer("sjkr2"), "tsuji")}


#: The snippets of this module (see :data:`derivation.applications.dem.lammps.TARGETS`).
TARGETS = (
    (None, liggghts, ("tsuji",), True,
     "its hertz model is the Tsuji law, its hooke the linear one; LIGGGHTS-PUBLIC 3.8.0 has no viscoelastic damping"),
    (None, liggghts_linear, ("linear",), True, None),
)
