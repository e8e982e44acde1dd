"""What every DEM code's snippet needs: the particle types and their contacts, the calibrated damping of each,
the timestep rules, the shared comment lines, and the two values a writer returns.

A snippet writer (one module per code in this package) computes the code's parameters first, a frozen dataclass
of its module, and renders them as the code's input lines second (a function of the parameters alone);
:class:`Snippet` holds the two.  :func:`types_of` gives the parameters every pair of types (and every
sphere-wall contact) as a :class:`TypeContact` with its effective mass, radius and modulus, its ``rho`` and its
calibrated ``A``; :func:`log_setup` does the same (a :class:`LogSetup`) for the codes that convert a restitution
input ``e`` themselves (the Tsuji and the linear law).

Examples
--------
>>> t = types_of(2e11, 0.3, [0.01, 0.02], 7800.0, False, 0.9, 1.0)
>>> [c.label for c in t.contacts], t.measured.label, t.single
(['1-1', '1-2', '2-2'], '1-1', True)
>>> round(t.measured.A / t.contacts[1].A, 12)   # one material: A is shared
1.0
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

from ...arbiter.integration import collide
from ...checks import InputError, interval, positive
from ...codegen import model_module
from ...model import MODELS
from ..calibration import calibrate, predict
from ..conversions import exact_u, input_for
from ..materials import effective_modulus, rho_from_spheres, sphere_mass
from ..timestep import expected_error, steps_per_collision

__all__ = ["HIDDEN", "TypeContact", "Types", "LogSetup", "Snippet", "listed", "types_of", "type_lines", "measurement_lines",
           "durations", "measured_timestep", "timestep_of", "cost_lines", "runs_of", "friction_text", "round_down", "hooke_stiffness",
           "log_setup", "label", "as_dict", "one_radius", "adhesive_step", "AdhesiveSetup", "AdhesiveStep"]


#: The metadata of a parameters field the text states and the JSON leaves out (:func:`as_dict`).
HIDDEN = {"json": False}


def label(i, j):
    """The name of a contact of 0-based types ``i`` and ``j`` (``j`` None: type i on the wall): ``"1-2"``,
    ``"1-wall"``."""
    return f"{i + 1}-{'wall' if j is None else j + 1}"


@dataclass(frozen=True)
class TypeContact:
    """One contact a snippet sets: particle types ``i`` and ``j`` (1-based; ``j`` None: type i on the wall z = 0).

    Attributes
    ----------
    i, j : int, int or None
    R_eff, m_eff, E_eff : float
        Effective radius (m), mass (kg) and modulus (Pa) of the contact (a wall: the sphere's radius and mass).
    nu : float
        The pair's Poisson ratio (the mean of the two for unlike materials).
    Y : float or None
        The common Young's modulus of a like pair (None for unlike materials).
    rho : float
        The paper's stiffness of the contact.
    A : float
        Its calibrated dissipative constant (s).
    eps : float or None
        Its measured eps where one was given per contact (None: the measured pair's eps applies to all).
    """
    i: int
    j: int | None
    R_eff: float
    m_eff: float
    E_eff: float
    nu: float
    Y: float | None
    rho: float
    A: float = math.nan
    eps: float | None = None

    @property
    def label(self):
        """``"1-2"`` or ``"1-wall"``."""
        return label(self.i - 1, None if self.j is None else self.j - 1)

    def as_dict(self):
        """The contact as the JSON of a snippet gives it (no ``j`` for a wall)."""
        d = dataclasses.asdict(self)
        if self.j is None:
            del d["j"]
        return d


@dataclass(frozen=True)
class Types:
    """The particle types of a snippet and their contacts, each calibrated (:func:`types_of`).

    Attributes
    ----------
    radii, masses, Y, nu, density : tuple of float
        Per type (1-based type k is entry k - 1).
    pairs, walls : tuple of TypeContact
        Every pair of types (1-1, 1-2, ..., 2-2, ...) and, with a wall, every type on it.
    single : bool
        One eps given (one material, A shared) rather than one per contact.
    """
    radii: tuple
    masses: tuple
    Y: tuple
    nu: tuple
    density: tuple
    pairs: tuple
    walls: tuple
    single: bool

    @property
    def n(self):
        """The number of particle types."""
        return len(self.radii)

    @property
    def contacts(self):
        """The pairs, then the walls."""
        return self.pairs + self.walls

    @property
    def measured(self):
        """The contact the one eps was measured on: type 1 on the wall, or type 1 with itself."""
        return self.walls[0] if self.walls else self.pairs[0]


@dataclass(frozen=True)
class LogSetup:
    """The types and contacts of a code that converts a restitution input ``e`` itself (:func:`log_setup`).

    Attributes
    ----------
    Y, nu, radii, density : tuple of float
        Per type.
    pairs : tuple of (int, int or None)
        0-based types of each contact (``(i, None)``: type i on the wall).
    targets : tuple of float
        The target eps of each contact.
    inputs : dict
        The code's input e of each contact, keyed by its pair.
    collisions : tuple of (float, float)
        ``(duration, eps)`` of every contact at every speed.
    springs : dict or None
        The linear ``k_n`` (N/m) of each contact (the linear law), else None.
    speeds : tuple of float
        The speeds of ``collisions`` (``g``, then those of ``at``), every speed in turn for each contact.
    """
    Y: tuple
    nu: tuple
    radii: tuple
    density: tuple
    pairs: tuple
    targets: tuple
    inputs: dict
    collisions: tuple
    springs: dict | None
    speeds: tuple = ()

    def runs(self):
        """``(contact, speed, duration, eps)`` of every collision (:func:`cost_lines`)."""
        return [(label(i, j), v, t, e) for (i, j), chunk in zip(self.pairs, _chunks(self.collisions, len(self.speeds)),
                                                                 strict=True) for v, (t, e) in zip(self.speeds, chunk,
                                                                                                   strict=True)]

    @property
    def n(self):
        """The number of particle types."""
        return len(self.radii)

    @property
    def wall(self):
        """Whether the contacts include the wall."""
        return any(j is None for _, j in self.pairs)

    def labelled(self, values):
        """``{"1-1": ..., "1-wall": ...}`` of a dict keyed by pairs."""
        return {label(i, j): v for (i, j), v in values.items()}


def as_dict(value):
    """A writer's parameters as JSON-ready data: dataclasses as dicts (a contact without ``j`` on a wall; the
    fields marked ``metadata={"json": False}``, such as the types the text states, left out, and those marked
    ``{"omit_none": True}`` where they are None), tuples as lists."""
    if isinstance(value, TypeContact):
        return value.as_dict()
    if dataclasses.is_dataclass(value):
        return {f.name: as_dict(getattr(value, f.name)) for f in dataclasses.fields(value) if f.metadata.get("json", True)
                and not (f.metadata.get("omit_none") and getattr(value, f.name) is None)}
    if isinstance(value, (list, tuple)):
        return [as_dict(v) for v in value]
    if isinstance(value, dict):
        return {k: as_dict(v) for k, v in value.items()}
    return value


@dataclass(frozen=True)
class Snippet:
    """What a writer returns: the code's parameters (a frozen dataclass of the code's module) and their text.

    Attributes
    ----------
    parameters : dataclass
        Everything the snippet sets, computed (the physics); its class names the code (``code``).
    text : str
        The input lines, rendered from ``parameters`` alone.
    """
    parameters: object
    text: str

    @property
    def code(self):
        """The code the snippet is for."""
        return self.parameters.code

    def as_dict(self):
        """The parameters as JSON-ready data (:func:`as_dict` of each field the JSON carries) and the text as
        ``"snippet"``."""
        return {"code": self.code, **as_dict(self.parameters), "snippet": self.text}


def listed(value, name, n=None):
    """``value`` as a list of one value per type (``n`` of them; one value is repeated), checked."""
    items = list(value) if isinstance(value, (list, tuple)) else [value]
    if not items:
        raise InputError(f"{name} must list at least one value", name=name)
    if n is not None and len(items) not in (1, n):
        raise InputError(f"{name} must give one value or one per particle type ({n}), got {len(items)}", name=name)
    return items * n if (n is not None and len(items) == 1) else items


def types_of(Y, nu, radii, density, wall, eps, g, criterion="xi"):
    """The particle types and every pair's (and wall contact's) ``m_eff``, ``R_eff``, ``E_eff``, ``rho`` and
    calibrated ``A``, as :class:`Types`.

    ``Y``, ``nu``, ``radii``, ``density`` are one value or one per type (types = the longest list).  ``eps`` is
    one value, the measurement on the first pair (type 1 with itself, or with ``wall`` type 1 on the wall), when
    every type has the same material (A is a material constant); otherwise one value per pair in the order
    1-1, 1-2, ..., 1-n, 2-2, ... (then with ``wall`` 1-wall, 2-wall, ...), each measured at ``g``.
    """
    lists = [v for v in (Y, nu, radii, density) if isinstance(v, (list, tuple))]
    n = max([len(v) for v in lists] + [1])
    Ys, nus = listed(Y, "young", n), listed(nu, "poisson", n)
    radii, dens = [positive(r, "radius") for r in listed(radii, "radius", n)], listed(density, "density", n)
    masses = [sphere_mass(r, d) for r, d in zip(radii, dens, strict=True)]
    kinds = [(float(y), float(v), float(d)) for y, v, d in zip(Ys, nus, dens, strict=True)]
    pairs = []
    for i in range(n):
        for j in range(i, n):
            ri, rj, mi, mj = radii[i], radii[j], masses[i], masses[j]
            pairs.append(TypeContact(i + 1, j + 1, ri * rj / (ri + rj), mi * mj / (mi + mj),
                                     effective_modulus(Ys[i], nus[i], Ys[j], nus[j]),
                                     nus[i] if kinds[i] == kinds[j] else 0.5 * (nus[i] + nus[j]),
                                     Ys[i] if kinds[i] == kinds[j] else None,
                                     rho_from_spheres(Ys[i], nus[i], ri, mi, rj, mj, Ys[j], nus[j])))
    walls = [TypeContact(i + 1, None, r, mk, effective_modulus(Ys[i], nus[i]), nus[i], Ys[i], rho_from_spheres(Ys[i], nus[i], r, mk))
             for i, (r, mk) in enumerate(zip(radii, masses, strict=True))] if wall else []
    contacts = pairs + walls
    measured = walls[0] if wall else pairs[0]
    eps_list = list(eps) if isinstance(eps, (list, tuple)) else [eps]
    if len(eps_list) == 1:
        if len(set(kinds)) > 1:
            order = ", ".join(c.label for c in contacts)
            raise InputError(f"eps: several materials need one measured eps per pair of types, in the order {order}", name="eps")
        A = calibrate(eps_list[0], g, measured.rho, criterion=criterion).damping
        done = [dataclasses.replace(c, A=A, eps=eps_list[0] if c is measured else None) for c in contacts]
    elif len(eps_list) == len(contacts):
        done = [dataclasses.replace(c, A=calibrate(e, g, c.rho, criterion=criterion).damping, eps=e)
                for c, e in zip(contacts, eps_list, strict=True)]
    else:
        raise InputError(f"eps must give one value or one per pair ({len(contacts)}), got {len(eps_list)}", name="eps")
    return Types(tuple(radii), tuple(masses), tuple(Ys), tuple(nus), tuple(dens), tuple(done[:len(pairs)]),
                 tuple(done[len(pairs):]), len(eps_list) == 1)


def type_lines(t, comment):
    """One comment line per particle type of :class:`Types` ``t``: its radius, material and mass."""
    return [f"{comment} type {k + 1}: R = {t.radii[k]!r} m, Y = {t.Y[k]!r} Pa, nu = {t.nu[k]!r}, "
            f"density = {t.density[k]!r} kg/m^3, m = {t.masses[k]:.6g} kg" for k in range(t.n)]


def measurement_lines(t, eps, g, comment, criterion):
    """The comment lines that state what was measured and the A calibrated from it."""
    what = "one sphere of type 1 on a wall" if t.walls and t.single else "two spheres of type 1"
    if t.single:
        return [f"{comment} derivation calibrate: eps = {eps} at g = {g} m/s ({what}); one material, so A is shared: "
                f"A = {t.measured.A!r} s (criterion {criterion})"]
    return [f"{comment} derivation calibrate: one measured eps per pair at g = {g} m/s, each pair its own A "
            f"(criterion {criterion}):"] + [
        f"{comment}   {c.i}-{'wall' if c.j is None else c.j}: eps = {c.eps}, A = {c.A!r} s" for c in t.contacts]


def durations(speeds, contacts, criterion):
    """The collision time of every contact at every speed, on the certified module (a speed beyond its range is
    bad input, named ``at``)."""
    return [p.collision_time for c in contacts for p in predict(c.A, c.rho, speeds, criterion)]


def measured_timestep(code, contacts, speeds, criterion, eps_tol):
    """``(shortest collision, timestep, expected error)``: the largest timestep (four significant digits, rounded
    down) that keeps the code's error in eps below ``eps_tol`` for every contact at every speed."""
    rows = [(p.collision_time, p.eps) for c in contacts for p in predict(c.A, c.rho, speeds, criterion)]
    dt = round_down(min(t / steps_per_collision(code, e, eps_tol, criterion) for t, e in rows))
    return min(t for t, _ in rows), dt, max(expected_error(code, e, t / dt, criterion) for t, e in rows)


def _chunks(items, n):
    return [items[k:k + n] for k in range(0, len(items), n)]


def runs_of(contacts, speeds, criterion):
    """``(contact, speed, duration, eps)`` of every contact of :class:`TypeContact` at every speed, on the
    certified module (:func:`cost_lines`)."""
    return [(c.label, v, p.collision_time, p.eps) for c in contacts
            for v, p in zip(speeds, predict(c.A, c.rho, speeds, criterion), strict=True)]


def cost_lines(comment, runs, dt, tolerance=True):
    """The lines that say what a snippet's timestep ``dt`` covers and costs: the relative normal impact speeds it
    was chosen for (``--g`` and ``--at``), the steps per collision each contact then takes, and what ``--at`` and
    ``--eps-tol`` change (``tolerance``: whether the timestep follows the code's measured error).

    Examples
    --------
    >>> lines = cost_lines("#", [("1-1", 1.0, 1e-4, 0.8), ("1-1", 3.0, 8e-5, 0.75)], 1e-7)
    >>> lines[0]
    '# the timestep covers the relative normal impact speeds 1.0, 3.0 m/s (--g and --at): a faster collision is shorter'
    >>> lines[-1]
    '#   1-1 at 1.0 m/s: 1000; 1-1 at 3.0 m/s: 800'
    """
    speeds = ", ".join(repr(v) for v in sorted({v for _, v, _, _ in runs}))
    lines = [f"{comment} the timestep covers the relative normal impact speeds {speeds} m/s (--g and --at): a faster "
             "collision is shorter",
             f"{comment} and needs a smaller step, so list every speed you will run with --at"
             + ("; the steps grow as 1/--eps-tol (a tenth" if tolerance else " (--eps-tol does not apply to this code's"),
             f"{comment} " + ("of the tolerance, ten times the steps). Steps per collision at this timestep (the cost):"
                              if tolerance else "timestep, a fixed fraction of the collision). Steps per collision at "
                                                "this timestep (the cost):")]
    items = [f"{c} at {v!r} m/s: {round(t / dt)}" for c, v, t, _ in runs]
    row = []
    for item in items:
        if row and len(f"{comment}   " + "; ".join(row + [item])) > 118:
            lines.append(f"{comment}   " + "; ".join(row))
            row = []
        row.append(item)
    lines.append(f"{comment}   " + "; ".join(row))
    return lines


def timestep_of(times):
    """``(shortest collision, timestep)``: a fiftieth of the shortest (the codes whose integrator error is not
    measured here)."""
    tmin = min(times)
    return tmin, tmin / 50


def friction_text(friction, comment):
    """The comment line on the tangential model (frictionless unless ``friction`` is given)."""
    if friction is None:
        return f"{comment} friction: none given (--friction MU), so the contacts are frictionless (mu = 0)"
    return f"{comment} friction coefficient mu = {friction!r} (--friction)"


@dataclass(frozen=True)
class AdhesiveSetup:
    """What an adhesive snippet was written for (its text states it, its JSON leaves it out): the target ``eps`` at
    ``g``, the one particle type's ``radius`` and ``density``, a ``wall`` or a pair, the ``friction`` and the
    tolerance ``eps_tol`` of the step.  The parameters of each code's adhesive snippet extend it."""
    eps: float = field(metadata=HIDDEN)
    g: float = field(metadata=HIDDEN)
    radius: float = field(metadata=HIDDEN)
    density: float = field(metadata=HIDDEN)
    wall: bool = field(metadata=HIDDEN)
    friction: float | None = field(metadata=HIDDEN)
    eps_tol: float = field(metadata=HIDDEN)


@dataclass(frozen=True)
class AdhesiveStep(AdhesiveSetup):
    """What every adhesive snippet prints besides its code's own input: the sticking velocity (m/s), the contact's
    effective mass (kg) and radius (m), the timestep (s), the error in eps the code's integrator is expected to add
    there, and the shortest collision at the speeds given (s)."""
    g_sticking: float
    m_eff: float
    R_eff: float
    timestep: float
    expected_error: float
    collision_time: float


def one_radius(radii):
    """The one radius of an adhesive snippet (they are written for one particle type)."""
    if len(radii) != 1:
        raise InputError("radius: adhesive snippets are written for one particle type (one --radius)", name="radius")
    return radii[0]


def adhesive_step(key, collide, speeds, g_sticking, eps_tol, criterion="xi", jumps=0.0, damping_end=0.0):
    """``(timestep, expected error, shortest collision)`` of an adhesive snippet: the code's measured error constant
    ``key`` at each speed where the spheres part (``collide(v)``: an
    :class:`~derivation.arbiter.adhesion.AdhesiveCollision`), and, where the force jumps (JKR's snap-in and
    snap-off, ``jumps`` the sum of the jumps per unit mass), the jumps' impulse over a step relative to the
    slowest speed, a first-order error.  ``damping_end``: the damping constant per unit mass of a law whose damping
    force does not vanish at the contact's end (the linear law's ``c delta'``), which then switches off within a
    step: an error up to ``c eps dt`` (measured in MercuryDPM: the error steps by ``c eps dt`` as the end crosses a
    step, at phases the four of the error measurement can miss).

    Raises
    ------
    derivation.checks.InputError
        Naming ``g`` where the spheres stick at every speed given.
    """
    runs = [(v, c.duration, c.eps) for v, c in ((v, collide(v)) for v in speeds) if not c.stuck]
    if not runs:
        raise InputError(f"g: the spheres stick at every speed given (g_sticking = {g_sticking:.6g} m/s)", name="g")
    dt = round_down(min(t / steps_per_collision(key, e, eps_tol, criterion) for _, t, e in runs))
    slow = min(v for v, _, _ in runs)
    end = damping_end * max(e for _, _, e in runs)
    if jumps or end:
        rate = max(expected_error(key, e, 1.0, criterion) / t for _, t, e in runs)   # K(eps) / t_c: error per dt
        dt = min(dt, round_down(eps_tol / (rate + jumps / slow + end)))
    worst = max(expected_error(key, e, t / dt, criterion) for _, t, e in runs) + (jumps / slow + end) * dt
    return dt, worst, min(t for _, t, _ in runs)


def round_down(dt):
    """``dt`` rounded down to four significant digits."""
    scale = 10.0 ** (math.floor(math.log10(dt)) - 3)
    return float(f"{math.floor(dt / scale) * scale:.4g}")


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


def log_setup(eps, g, Y, nu, radii, density, velocities, wall, criterion, conversion, invert=None, law="tsuji"):
    """The :class:`LogSetup` of a code whose conversion of e gives the Tsuji law (``hertz``) or the linear one
    (``hooke``): types, pairs (``(i, None)``: type i on the wall), targets, the code's input e per pair, every
    contact's ``(duration, eps)`` at every speed, and each pair's linear ``k_n`` (``law="linear"``; else None).

    ``invert(target)`` is the code's input for a target (default: the target itself with the contact ending at
    zero overlap, else the input whose u gives the target with the force criterion).  The linear spring is
    :func:`hooke_stiffness` at the speed ``g``."""
    model = MODELS[law]
    n = max([len(v) for v in (Y, nu, radii, density) if isinstance(v, (list, tuple))] + [1])
    Ys, nus = [positive(y, "young") for y in listed(Y, "young", n)], listed(nu, "poisson", n)
    rs = [positive(r, "radius") for r in listed(radii, "radius", n)]
    ds = [positive(d, "density") for d in listed(density, "density", n)]
    pairs = [(i, j) for i in range(n) for j in range(i, n)] + ([(i, None) for i in range(n)] if wall else [])
    targets = list(eps) if isinstance(eps, (list, tuple)) else [eps] * len(pairs)
    if len(targets) != len(pairs):
        raise InputError(f"eps must give one value or one per pair of types ({len(pairs)}), got {len(targets)}", name="eps")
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
    return LogSetup(tuple(Ys), tuple(nus), tuple(rs), tuple(ds), tuple(pairs), tuple(targets), inputs, tuple(contacts),
                    springs or None, tuple(speeds))
