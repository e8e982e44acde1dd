"""LAMMPS (``pip install "lammps[mpi]"``, 22 Jul 2025): ``pair_style granular`` snippets for the viscoelastic law
(``hertz/material`` + ``damping viscoelastic``), the Tsuji law and the linear law (``damping coeff_restitution``).

The viscoelastic law's force ``m_eff rho (xi^(3/2) + (3/2) A sqrt(xi) xi')`` is LAMMPS's ``hertz/material E eta_n0
nu`` with ``damping viscoelastic`` (doc/src/pair_granular.rst): elastic force ``(4/3) E_eff R^(1/2) delta^(3/2)``,
damping force ``eta_n0 m_eff a delta'`` with contact radius ``a = sqrt(R delta)``, so ``eta_n0 = (3/2) A rho /
sqrt(R_eff) = 2 A E_eff / m_eff``, one value per pair of atom types.  LAMMPS lets the normal force become
attractive at the end of the contact unless ``limit_damping`` is given: without it the contact ends at
``delta = 0`` (the criterion xi), with it when the force vanishes (force).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import ClassVar

from ...adhesion import adhesive_term, jkr_contact
from ...arbiter.adhesion import collide_adhesive, collide_jkr
from ...checks import InputError, interval, positive
from ..adhesion import calibrate_contact
from ..conversions import CONVERSIONS
from ..materials import effective_modulus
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
    measured_timestep,
    measurement_lines,
    one_radius,
    round_down,
    runs_of,
    type_lines,
    types_of,
)

__all__ = ["lammps", "lammps_tsuji", "lammps_linear", "lammps_dmt", "lammps_jkr", "LAMMPS_LOG", "TARGETS", "ADHESIVE", "LammpsContact",
           "Viscoelastic", "AdhesiveViscoelastic", "dmt_text",
           "Restitution", "viscoelastic_parameters", "viscoelastic_text", "restitution_parameters",
           "restitution_text"]



@dataclass(frozen=True)
class LammpsContact(TypeContact):
    """A contact with LAMMPS's ``hertz/material`` parameters: ``eta_n0 = 2 A E_eff / m_eff`` and the ``E`` for
    which LAMMPS's ``E / (2 (1 - nu^2))`` is the contact's ``E_eff``."""
    eta_n0: float = math.nan
    E_lammps: float = math.nan


@dataclass(frozen=True)
class Viscoelastic:
    """The parameters of LAMMPS's viscoelastic snippet (:func:`lammps`): the measured contact's ``A``, ``rho``,
    ``eta_n0`` and effective values, every contact (:class:`LammpsContact`), the timestep and the error LAMMPS's
    integrator is expected to add to eps there."""
    timestep: float
    expected_error: float
    A: float
    rho: float
    eta_n0: float
    E_eff: float
    m_eff: float
    R_eff: float
    pairs: tuple
    walls: tuple
    collision_time_min: float
    types: Types = field(metadata=HIDDEN)
    eps: object = field(metadata=HIDDEN)
    g: float = field(metadata=HIDDEN)
    criterion: str = field(metadata=HIDDEN)
    friction: float | None = field(metadata=HIDDEN)
    eps_tol: float = field(metadata=HIDDEN)
    runs: tuple = field(default=(), metadata=HIDDEN)
    code: ClassVar[str] = "lammps"


def viscoelastic_parameters(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None, eps_tol=1e-4,
                            criterion="xi"):
    """The :class:`Viscoelastic` parameters of :func:`lammps` (same arguments)."""
    t = types_of(Y, nu, radii, density, wall, eps, g, criterion=criterion)
    speeds = [g] + [positive(v, "at") for v in velocities]

    def lammps_contact(c):
        E = c.Y if c.Y is not None else 2 * (1 - c.nu ** 2) * c.E_eff
        return LammpsContact(**dataclasses.asdict(c), eta_n0=2 * c.A * c.E_eff / c.m_eff, E_lammps=E)

    pairs, walls = tuple(map(lammps_contact, t.pairs)), tuple(map(lammps_contact, t.walls))
    measured = walls[0] if walls else pairs[0]
    tmin, dt, worst = measured_timestep("lammps", pairs + walls, speeds, criterion, eps_tol)
    return Viscoelastic(dt, worst, measured.A, measured.rho, measured.eta_n0, measured.E_eff, measured.m_eff,
                        measured.R_eff, pairs, walls, tmin, t, eps, g, criterion, friction, eps_tol,
                        tuple(runs_of(pairs + walls, speeds, criterion)))


def viscoelastic_text(p):
    """The input lines of the :class:`Viscoelastic` parameters ``p``."""
    tangential = ("tangential linear_nohistory 0.0 0.0" if p.friction is None
                  else f"tangential mindlin NULL 1.0 {p.friction!r}")
    # limit_damping clips the normal force at zero: the criterion force (LAMMPS's default: the contact ends at zero
    # overlap, the criterion xi)
    limit = " limit_damping" if p.criterion == "force" else ""
    lines = measurement_lines(p.types, p.eps, p.g, "#", p.criterion) + type_lines(p.types, "#") + [
        "# eta_n0 = 2 A E_eff / m_eff for each pair of types.  LAMMPS mixes eta_n0 between types geometrically,",
        "# which is wrong when the masses differ: every pair is therefore given explicitly."
        + ("  Keep the default (no" if p.criterion == "xi" else ""),
        ("# limit_damping): the contact then ends at zero overlap, as in this model (criterion xi)." if p.criterion == "xi"
         else "# limit_damping clips the normal force at zero: the contact ends when it vanishes (criterion force)."),
        friction_text(p.friction, "#"),
        f"# shortest collision at the velocities given: {p.collision_time_min:.4e} s -> timestep {p.timestep!r} s: "
        "every contact gets at least 1.5 K(eps)/tol steps,",
        f"# the error of the integrator of LAMMPS {measured_version('lammps')} (fix nve/sphere) in eps measured as "
        "K(eps)/N (N steps per collision); expected",
        f"# error in eps at most {p.expected_error:.1e} (tolerance {p.eps_tol:g}, --eps-tol; "
        "derivation.applications.timestep)",
    ] + cost_lines("#", p.runs, p.timestep) + [
        f"# run as printed in LAMMPS {measured_version('lammps')} (pip install \"lammps[mpi]\"); needs the GRANULAR "
        "package: pair_style granular, damping viscoelastic",
        "units si               # before the box is created",
        "atom_style sphere",
        "comm_modify vel yes    # ghost atoms carry velocities (needed by granular pair styles)",
    ] + (["boundary p p f        # the wall z = 0 needs a non-periodic z (fix wall/gran refuses a periodic one)"]
         if p.walls else []) + [
        "# ... create the box and the atoms here (one atom type per entry above) ...",
        "pair_style granular",
    ]
    for c in p.pairs:
        lines.append(f"pair_coeff {c.i} {c.j} hertz/material {c.E_lammps!r} {c.eta_n0!r} {c.nu!r} "
                     f"{tangential} damping viscoelastic{limit}")
    for w in p.walls:
        lines += [f"group type{w.i} type {w.i}",
                  f"fix wall{w.i} type{w.i} wall/gran granular hertz/material {w.E_lammps!r} {w.eta_n0!r} "
                  f"{w.nu!r} {tangential} damping viscoelastic{limit} zplane 0.0 NULL   # the wall's plane: adapt"]
    if p.walls:
        lines.append("# the wall has the material of each sphere type; see LAMMPS issue 4141 on moduli in fix wall/gran")
    lines.append(f"timestep {p.timestep!r}")
    return "\n".join(lines + _run_lines(min(p.types.radii)))


def lammps(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None, eps_tol=1e-4, criterion="xi"):
    """LAMMPS ``pair_style granular`` input, one atom type per entry of the material lists.

    Every type pair gets its own ``pair_coeff i j`` with ``eta_n0 = 2 A E_eff / m_eff`` from that pair's
    effective mass, modulus and A (LAMMPS's default mixing of ``eta_n0`` between types is a geometric mean,
    which is wrong when the masses differ).  For a pair of unlike materials the ``E`` given to
    ``hertz/material`` is ``2 (1 - nu^2) E_eff`` with the pair's mean ``nu``, so that LAMMPS's
    ``E / (2 (1 - nu^2))`` is the pair's true ``E_eff`` (an explicit ``pair_coeff i j`` overrides LAMMPS's
    mixing).  With ``wall`` one ``fix wall/gran`` per type, ``m_eff`` = the sphere's mass.  ``eps``: see
    :func:`types_of`.  The timestep keeps the error that LAMMPS's integrator adds to eps below ``eps_tol`` for
    every contact at every velocity given (:mod:`derivation.applications.timestep`, measured in the installed
    LAMMPS).

    Returns
    -------
    Snippet
        Its ``parameters`` (:class:`Viscoelastic`: ``A``, ``rho`` of the measured pair, ``eta_n0`` per pair, the
        timestep) and its ``text``.

    Examples
    --------
    >>> p = lammps(0.9, 1.0, 2.1e11, 0.3, [0.01, 0.02], 7800)
    >>> [line.split()[:3] for line in p.text.splitlines() if line.startswith("pair_coeff")]
    [['pair_coeff', '1', '1'], ['pair_coeff', '1', '2'], ['pair_coeff', '2', '2']]
    """
    p = viscoelastic_parameters(eps, g, Y, nu, radii, density, velocities, wall, friction, eps_tol, criterion)
    return Snippet(p, viscoelastic_text(p))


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
    >>> [line.split()[:5] for line in p.text.splitlines() if line.startswith("pair_coeff")]
    [['pair_coeff', '1', '1', 'hertz/material', '200000000000.0']]
    >>> [round(float(line.split()[5]), 12) for line in p.text.splitlines() if line.startswith("pair_coeff")]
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
    >>> [line.split()[:6] for line in p.text.splitlines() if line.startswith("pair_coeff")]
    [['pair_coeff', '1', '1', 'hooke', '37792751.339908645', '0.5']]
    """
    return _lammps_log(eps, g, Y, nu, radii, density, velocities, wall, friction, criterion, eps_tol, "linear")


@dataclass(frozen=True)
class Restitution:
    """The parameters of LAMMPS's ``damping coeff_restitution`` snippets (:func:`lammps_tsuji`,
    :func:`lammps_linear`): the input e of every contact (``inputs``, keyed ``"1-1"``, ``"1-wall"``), the linear
    law's spring ``k_n`` (N/m; None for the Tsuji law), the timestep and the expected error in eps there."""
    timestep: float
    expected_error: float
    inputs: dict
    k_n: dict | None = field(metadata={"omit_none": True})
    setup: LogSetup = field(metadata=HIDDEN)
    law: str = field(metadata=HIDDEN)
    criterion: str = field(metadata=HIDDEN)
    g: float = field(metadata=HIDDEN)
    friction: float | None = field(metadata=HIDDEN)
    eps_tol: float = field(metadata=HIDDEN)
    code: ClassVar[str] = "lammps"

    @property
    def key(self):
        """The name of this law's measured integrator error (:mod:`derivation.applications.timestep`)."""
        return f"lammps/{'tsuji' if self.law == 'tsuji' else 'hooke'}"


def restitution_parameters(eps, g, Y, nu, radii, density, velocities=(), wall=False, friction=None, criterion="xi",
                           eps_tol=1e-4, law="tsuji"):
    """The :class:`Restitution` parameters of :func:`lammps_tsuji` (``law="tsuji"``) or :func:`lammps_linear`
    (``law="linear"``), same arguments."""
    style = {"tsuji": "hertz", "linear": "hooke"}[law]
    key = f"lammps/{'tsuji' if law == 'tsuji' else 'hooke'}"
    s = log_setup(eps, g, Y, nu, radii, density, velocities, wall, criterion, LAMMPS_LOG[style, criterion], law=law)
    dt = round_down(min(t / steps_per_collision(key, e, eps_tol, criterion) for t, e in s.collisions))
    worst = max(expected_error(key, e, t / dt, criterion) for t, e in s.collisions)
    friction = None if friction is None else interval(friction, "friction", 0, 10)
    return Restitution(dt, worst, s.labelled(s.inputs), s.labelled(s.springs) if s.springs else None, s, law,
                       criterion, g, friction, eps_tol)


def restitution_text(p):
    """The input lines of the :class:`Restitution` parameters ``p``."""
    s, friction, criterion = p.setup, p.friction, p.criterion
    Ys, nus, rs, ds, inputs, springs = s.Y, s.nu, s.radii, s.density, s.inputs, s.springs
    limit = " limit_damping" if criterion == "force" else ""
    tangential = ("tangential linear_nohistory 0.0 0.0" if friction is None
                  else f"tangential mindlin NULL 1.0 {friction!r}")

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

    name = {"tsuji": "the Tsuji law (hertz/material", "linear": "the linear law (hooke"}[p.law]
    lines = [
        f"# derivation calibrate --for lammps: {name} + damping coeff_restitution), criterion "
        f"{criterion}" + (" (limit_damping: the normal force is clipped at zero)" if limit else " (no limit_damping)"),
        ("# damping coeff_restitution e = the target: exact for this law when the contact ends at zero overlap"
         if criterion == "xi" else "# the e below is the input whose u gives the target with the force clipped"),
    ] + [f"# type {k + 1}: R = {rs[k]!r} m, Y = {Ys[k]!r} Pa, nu = {nus[k]!r}, density = {ds[k]!r} kg/m^3"
         for k in range(s.n)] + [
        f"# {label(i, j)}: target eps = {e}, e = {inputs[i, j]!r}" for (i, j), e in zip(s.pairs, s.targets, strict=True)]
    if springs:
        lines.append(f"# k_n (N/m) of each pair: Hertz's maximum overlap at g = {p.g!r} m/s (LIGGGHTS's characteristic "
                     "velocity rule; eps does not depend on k_n, the duration does)")
    if springs and friction is not None:
        lines.append("# tangential linear_history: k_t = 2/7 k_n, no tangential damping (a head-on eps does not "
                     "depend on them)")
    lines += [
        friction_text(friction, "#"),
        f"# shortest collision at the velocities given: {min(t for t, _ in s.collisions):.4e} s -> timestep "
        f"{p.timestep!r} s: every contact gets at least 1.5 K(eps)/tol steps,",
        f"# the error of the integrator of LAMMPS {measured_version(p.key)} (fix nve/sphere) in eps measured as "
        f"K(eps)/N; expected error in eps at most {p.expected_error:.1e} (tolerance {p.eps_tol:g}, --eps-tol)",
    ] + cost_lines("#", s.runs(), p.timestep) + [
        f"# run as printed in LAMMPS {measured_version(p.key)} (pip install \"lammps[mpi]\")",
        "units si               # before the box is created",
        "atom_style sphere",
        "comm_modify vel yes    # ghost atoms carry velocities (needed by granular pair styles)",
    ] + (["boundary p p f        # the wall z = 0 needs a non-periodic z (fix wall/gran refuses a periodic one)"]
         if s.wall else []) + [
        "# ... create the box and the atoms here (one atom type per entry above) ...",
        "pair_style granular",
    ]
    for i, j in s.pairs:
        if j is not None:
            lines.append(f"pair_coeff {i + 1} {j + 1} {normal(i, j)} damping coeff_restitution{limit}")
        else:
            lines += [f"group type{i + 1} type {i + 1}",
                      f"fix wall{i + 1} type{i + 1} wall/gran granular {normal(i, j)} damping "
                      f"coeff_restitution{limit} zplane 0.0 NULL   # the wall's plane: adapt"]
    lines.append(f"timestep {p.timestep!r}")
    return "\n".join(lines + _run_lines(min(s.radii)))


def _run_lines(radius):
    # the integrator the error was measured with, and neighbor lists rebuilt as soon as an atom may have moved
    # half the skin (so that no contact starts late whatever the skin)
    return [f"neighbor {0.1 * radius!r} bin   # skin: a tenth of the smallest radius (any skin is exact with the "
            "next line; a larger one rebuilds less)",
            "neigh_modify delay 0 every 1 check yes",
            "fix integrate all nve/sphere   # the integrator the timestep was measured with (velocity Verlet); one "
            "per atom, no other"]


def _lammps_log(eps, g, Y, nu, radii, density, velocities, wall, friction, criterion, eps_tol, law):
    p = restitution_parameters(eps, g, Y, nu, radii, density, velocities, wall, friction, criterion, eps_tol, law)
    return Snippet(p, restitution_text(p))


#: LAMMPS 22 Jul 2025's damping coeff_restitution (without, with limit_damping), by normal model and criterion
LAMMPS_LOG = {(style, c.criterion): c for c in CONVERSIONS for style in ("hertz", "hooke")
              if c.code == "LAMMPS" and "coeff_restitution" in c.setting and style in c.setting}


@dataclass(frozen=True)
class AdhesiveViscoelastic(AdhesiveStep):
    """The parameters of LAMMPS's DMT snippet (:func:`lammps_dmt`): the calibrated ``A`` (the damping that gives the
    target with the attraction on), ``eta_n0 = 2 A E_eff / m_eff``, the ``E`` given to ``dmt``, the surface energy,
    the sticking velocity, the timestep and the error LAMMPS's integrator is expected to add to eps there."""
    A: float
    rho: float
    eta_n0: float
    E_lammps: float
    nu: float
    surface_energy: float
    E_eff: float
    pull_off: float
    law: str = field(default="dmt", metadata=HIDDEN)
    code: ClassVar[str] = "lammps"


def lammps_dmt(eps, g, Y, nu, radii, density, surface_energy, velocities=(), wall=False, friction=None, eps_tol=1e-4,
               law="dmt"):
    """LAMMPS input for the paper's law with DMT adhesion: ``pair_style granular`` with ``dmt E eta_n0 nu gamma``
    and ``damping viscoelastic``, one particle type.

    LAMMPS's ``dmt`` is ``hertz/material``'s force minus ``F_pulloff = 4 pi gamma R_eff`` while the spheres
    overlap, and ``damping viscoelastic`` damps with ``eta_n0 m_eff a delta'``, ``a = sqrt(R_eff delta)``
    (LAMMPS 22 Jul 2025, src/GRANULAR/gran_sub_mod_normal.cpp, GranSubModNormalDMT): the paper's law with the
    constant attraction of :mod:`derivation.adhesion`, the contact ending at zero overlap (criterion xi).  The
    damping is calibrated with the attraction on (:func:`derivation.applications.adhesion.calibrate_contact`);
    LAMMPS refuses ``damping tsuji`` and ``coeff_restitution`` with a cohesive model (the audit runs it).  The
    timestep: the measured error constant of LAMMPS's viscoelastic law at the target, over the collision with
    the attraction (longer than without; the tests measure the error of the printed step in LAMMPS).

    Returns
    -------
    Snippet
        Its ``parameters`` (:class:`AdhesiveViscoelastic`) and its ``text``.

    Examples
    --------
    >>> p = lammps_dmt(0.8, 0.05, 7e10, 0.3, [5e-5], 2700.0, 0.05)
    >>> [line.split()[:4] + line.split()[7:8] for line in p.text.splitlines() if line.startswith("pair_coeff")]
    [['pair_coeff', '1', '1', 'dmt', '0.05']]
    """
    radius = one_radius(radii)
    if law not in ("dmt", "jkr"):
        raise InputError(f"law must be dmt or jkr, got {law!r}", name="law")
    r = calibrate_contact(eps, g, Y, nu, radius, density, law, surface_energy, "viscoelastic", wall)
    E_eff = effective_modulus(Y, nu)   # a wall has the sphere's material (as LAMMPS's wall/gran takes it)
    E_lammps = Y
    speeds = [g] + [positive(v, "at") for v in velocities]
    # JKR: the snap-in (a jump of the force by (8/3) pi gamma R_eff at zero overlap) and the snap-off (3 pi gamma
    # R_eff at the pull-off distance) fall inside a step: an error of first order, at most the jumps' impulse over a
    # step relative to g m_eff (measured in LAMMPS 22 Jul 2025: 0.46 of it at most over the phases)
    jumps = 17.0 / 3.0 * math.pi * surface_energy * r.R_eff / r.m_eff if law == "jkr" else 0.0
    dt, worst, shortest = adhesive_step("lammps", _collision(r, law, radius, wall, surface_energy), speeds,
                                        r.g_sticking, eps_tol, jumps=jumps)
    friction = None if friction is None else interval(friction, "friction", 0, 10)
    p = AdhesiveViscoelastic(eps, g, radius, density, wall, friction, eps_tol, g_sticking=r.g_sticking, m_eff=r.m_eff,
                             R_eff=r.R_eff, timestep=dt, expected_error=worst, collision_time=shortest, A=r.damping,
                             rho=r.stiffness, eta_n0=2 * r.damping * E_eff / r.m_eff, E_lammps=E_lammps, nu=nu,
                             surface_energy=r.value, E_eff=E_eff,
                             pull_off=jkr_contact(E_eff, r.R_eff, surface_energy).pull_off if law == "jkr" else 0.0,
                             law=law)
    return Snippet(p, dmt_text(p))


def _collision(r, law, radius, wall, surface_energy):
    """One collision of the calibrated contact ``r`` at a speed (the attraction of ``law`` on)."""
    if law == "jkr":
        contact = jkr_contact(r.E_eff, r.R_eff, surface_energy).per_mass(r.m_eff)
        return lambda v: collide_jkr(v, r.damping, r.stiffness, contact)
    per = adhesive_term("dmt", surface_energy, radius, None if wall else radius).per_mass(r.m_eff)
    return lambda v: collide_adhesive(v, r.damping, r.stiffness, per)


def dmt_text(p):
    """The input lines of the :class:`AdhesiveViscoelastic` parameters ``p``."""
    tangential = ("tangential linear_nohistory 0.0 0.0" if p.friction is None
                  else f"tangential mindlin NULL 1.0 {p.friction!r}")
    what = "one sphere on a wall" if p.wall else "two like spheres"
    normal = f"{p.law} {p.E_lammps!r} {p.eta_n0!r} {p.nu!r} {p.surface_energy!r} {tangential} damping viscoelastic"
    ends = ("the contact ends at zero overlap" if p.law == "dmt" else
            f"the contact forms at zero overlap and ends at the pull-off distance {p.pull_off:.6g} m beyond it")
    pull = (f"pull-off force 4 pi gamma R_eff = {4 * math.pi * p.surface_energy * p.R_eff:.6g} N" if p.law == "dmt"
            else f"pull-off force 3 pi gamma R_eff = {3 * math.pi * p.surface_energy * p.R_eff:.6g} N")
    lines = [
        f"# derivation calibrate --adhesion {p.law}: eps = {p.eps} at g = {p.g} m/s ({what}) with the surface energy "
        f"gamma = {p.surface_energy!r} J/m^2: A = {p.A!r} s ({ends})",
        f"# R = {p.radius!r} m, density = {p.density!r} kg/m^3; m_eff = {p.m_eff:.6g} kg, R_eff = {p.R_eff!r} m, "
        + pull,
        f"# eta_n0 = 2 A E_eff / m_eff; below g_sticking = {p.g_sticking:.6g} m/s the spheres stay together (eps = 0)",
        "# LAMMPS refuses damping tsuji and coeff_restitution with a cohesive normal model: viscoelastic it is",
        friction_text(p.friction, "#"),
        f"# shortest collision at the speeds given: {p.collision_time:.4e} s -> timestep {p.timestep!r} s, "
        f"expected error in eps at most {p.expected_error:.1e} (tolerance {p.eps_tol:g}, --eps-tol)",
        f"# run as printed in LAMMPS {measured_version('lammps')} (pip install \"lammps[mpi]\"); needs the GRANULAR "
        "package",
        "units si               # before the box is created",
        "atom_style sphere",
        "comm_modify vel yes    # ghost atoms carry velocities (needed by granular pair styles)",
    ] + (["boundary p p f        # the wall z = 0 needs a non-periodic z (fix wall/gran refuses a periodic one)"]
         if p.wall else []) + [
        "# ... create the box and the atoms here (one atom type) ...",
        "pair_style granular",
        f"pair_coeff 1 1 {normal}",
    ]
    if p.wall:
        lines += ["group type1 type 1",
                  f"fix wall1 type1 wall/gran granular {normal} zplane 0.0 NULL   # the wall's plane: adapt"]
    lines.append(f"timestep {p.timestep!r}")
    return "\n".join(lines + _run_lines(p.radius))


#: The adhesive snippets of this module: ``{adhesion: (writer, model)}`` (``derivation calibrate --adhesion ... --for
#: lammps``).
def lammps_jkr(eps, g, Y, nu, radii, density, surface_energy, velocities=(), wall=False, friction=None, eps_tol=1e-4):
    """LAMMPS input for the paper's law with JKR adhesion: ``jkr E eta_n0 nu gamma`` with ``damping viscoelastic``
    (the damping ``eta_n0 m_eff a delta'`` with JKR's contact radius ``a``), one particle type; as
    :func:`lammps_dmt` otherwise.  The contact lasts to LAMMPS's pull-off distance
    (:class:`derivation.adhesion.JKRContact`).

    Examples
    --------
    >>> p = lammps_jkr(0.8, 0.05, 7e10, 0.3, [5e-5], 2700.0, 0.05)
    >>> [line.split()[:4] for line in p.text.splitlines() if line.startswith("pair_coeff")]
    [['pair_coeff', '1', '1', 'jkr']]
    """
    return lammps_dmt(eps, g, Y, nu, radii, density, surface_energy, velocities, wall, friction, eps_tol, law="jkr")


ADHESIVE = {"dmt": (lammps_dmt, "viscoelastic"), "jkr": (lammps_jkr, "viscoelastic")}


#: The snippets of this module: ``(version, writer, models, takes_criterion, note)``; the first is ``--for lammps``'s
#: default law.
TARGETS = (
    (None, lammps, ("viscoelastic",), True, None),
    (None, lammps_tsuji, ("tsuji",), True, None),
    (None, lammps_linear, ("linear",), True, None),
)
