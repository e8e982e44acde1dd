r"""Adhesion as data: the attractive force terms the DEM codes add to a contact law, one entry per named law.

An adhesive law adds an attraction ``F_a(delta)`` (N, pulling the spheres together) while they overlap
(``delta > 0``) to any law of the family (:mod:`derivation.model`), the contact ending at ``delta = 0``:

* ``dmt`` -- Derjaguin-Muller-Toporov: ``F_a = 4 pi gamma R_eff``, whatever the overlap (``gamma``: the surface
  energy, J/m^2, as LAMMPS's ``dmt``, Yade's Hertz-Mindlin ``includeAdhesion`` and Kratos's ``_DMT`` laws take it;
  CONVENTIONS.md, "Adhesive collisions").
* ``sjkr`` -- LIGGGHTS's ``cohesion sjkr``: ``F_a = K A`` with ``K`` the cohesion energy density (J/m^3) and ``A``
  the area of the circle in which the two undeformed spheres intersect, ``pi a^2`` with
  ``a^2 = ((S^2 - r^2)(r^2 - D^2)) / (4 r^2)``, ``r = S - delta`` the distance of the centres, ``S = r_1 + r_2``,
  ``D = r_1 - r_2`` (computed as ``delta (2S - delta)(1 - D^2/r^2) / 4``); a sphere on a wall: ``A = pi (R^2 - (R - delta)^2)`` (LIGGGHTS-PUBLIC 3.8.0,
  src/cohesion_model_sjkr.h:66-69).
* ``sjkr2`` -- ``cohesion sjkr2``: ``A = 2 pi (2 r_1 r_2 / (r_1 + r_2)) delta`` for a pair and ``2 pi R delta`` on a
  wall (src/cohesion_model_sjkr2.h:63-67): linear in the overlap.  For a pair it is ``4 pi R_eff delta``, twice the
  geometric area ``2 pi R_eff delta`` that sjkr gives for small overlaps, while on a wall (``R_eff = R``) it is the
  geometric one: a pair sticks as a wall contact of twice the cohesion would.

* ``jkr-kratos`` -- Kratos DEM's JKR attraction (``DEM_D_Hertz_viscous_Coulomb_JKR``, 10.4.4:
  custom_constitutive/DEM_D_JKR_cohesive_law.cpp, CalculateCohesiveNormalForce): ``F_a = sqrt(8 pi w E_eff a^3)``,
  JKR's attractive term, but with Hertz's contact radius ``a = sqrt(R_eff delta)`` and only while ``delta > 0``
  (``w`` = ``PARTICLE_COHESION``, twice the surface energy ``gamma``: ``--adhesion jkr --for kratos``).  Not JKR's
  contact (:class:`JKRContact`): no snap-in, no neck beyond contact.
* ``jkr-mercurydpm`` -- MercuryDPM's ``JKRAdhesiveSpecies`` (kuwt/MercuryDPM_fork @fb0ebf1d:
  Kernel/Interactions/AdhesiveForceInteractions/JKRAdhesiveInteraction.cc:94-104): a constant pull, JKR's pull-off
  force ``(3/2) pi w R_eff = 3 pi gamma R_eff`` (``w`` = MercuryDPM's ``surfaceEnergy``, twice ``gamma``), while the
  spheres overlap.  Its linear tail beyond contact (lines 101-102) is never reached: the species sets no interaction
  distance (JKRAdhesiveSpecies.cc:100-111, commented out), so MercuryDPM computes the interaction only while the
  spheres overlap (run: the adhesion stiffness does not change eps).  DMT's law with 3/4 of the pull.

Each has the work ``W(delta) = integral_0^delta F_a`` in closed form, which the energy certificate of sticking
needs (:mod:`derivation.arbiter.adhesion`).  The zero-adhesion limit is the law without it exactly.

Examples
--------
>>> a = adhesive_term("dmt", 0.05, 0.01, 0.01)        # gamma = 0.05 J/m^2, two spheres of 1 cm
>>> round(a.force(1e-6), 12), round(a.work(2e-6) / a.force(0.0), 18)   # 4 pi gamma R_eff N; F delta J
(0.003141592654, 2e-06)
>>> b = adhesive_term("sjkr", 1e5, 0.01, 0.01)        # K = 1e5 J/m^3
>>> round(b.force(1e-6) / (1e5 * 3.141592653589793 * 0.01 * 1e-6), 6)   # pi a^2 = pi (R delta - delta^2/4)
0.999975
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .checks import InputError, nonnegative, positive

__all__ = ["ADHESIONS", "TERMS", "CODE_TERMS", "AdhesionLaw", "AdhesiveTerm", "JKRContact", "adhesive_term", "adhesion_from", "jkr_contact"]


@dataclass(frozen=True)
class AdhesionLaw:
    """One named adhesive law: its name, what its parameter is, a one-line summary and where it is defined."""
    name: str
    parameter: str
    unit: str
    summary: str
    source: str


#: The adhesive laws, by name (what ``--adhesion`` takes).
ADHESIONS = {
    "dmt": AdhesionLaw("dmt", "surface energy", "J/m^2",
                       "DMT: a constant attraction 4 pi gamma R_eff while the spheres overlap",
                       "LAMMPS pair granular dmt (F_pulloff = 4 pi gamma R_eff), Yade includeAdhesion, Kratos _DMT"),
    "jkr": AdhesionLaw("jkr", "surface energy", "J/m^2",
                       "JKR: Hertz's contact with the surface energy, the contact radius a(delta) as variable, the "
                       "contact lasting to the pull-off distance",
                       "LAMMPS pair granular jkr (src/GRANULAR/gran_sub_mod_normal.cpp, GranSubModNormalJKR)"),
    "sjkr": AdhesionLaw("sjkr", "cohesion energy density", "J/m^3",
                        "LIGGGHTS cohesion sjkr: K times the area in which the undeformed spheres intersect",
                        "LIGGGHTS-PUBLIC 3.8.0 src/cohesion_model_sjkr.h:66-69"),
    "sjkr2": AdhesionLaw("sjkr2", "cohesion energy density", "J/m^3",
                         "LIGGGHTS cohesion sjkr2: K times 2 pi (2 r1 r2/(r1 + r2)) delta (a wall: 2 pi R delta)",
                         "LIGGGHTS-PUBLIC 3.8.0 src/cohesion_model_sjkr2.h:63-67"),
}


#: The laws that add an attraction to the law's own force (JKR replaces the contact: :class:`JKRContact`).
TERMS = ("dmt", "sjkr", "sjkr2")
#: Attractions of one code's own law, chosen by ``--adhesion NAME --for CODE`` (its surface energy as ``value``):
#: Kratos's JKR attraction on Hertz's contact, MercuryDPM's JKR species' constant pull.
CODE_TERMS = ("jkr-kratos", "jkr-mercurydpm")


@dataclass(frozen=True)
class AdhesiveTerm:
    """The attraction of one contact: law ``kind`` (a name of :data:`ADHESIONS`, or ``"constant"``: a DMT attraction
    given as ``value`` itself), its parameter ``value``, the radii ``r1``, ``r2`` (``r2`` None:
    a sphere on a wall) and the ``mass`` it acts on (1: forces in N; the effective mass: per unit mass, the form
    the integration takes).

    :meth:`force` and :meth:`work` are the attraction and its work from ``delta = 0`` (for ``delta < 0``, outside
    the contact, DMT's constant is continued, the others' 0, so that the integration's right-hand side is smooth
    across the contact's end).
    """
    kind: str
    value: float
    r1: float
    r2: float | None = None
    mass: float = 1.0
    #: The contact's effective modulus (Pa), for an attraction that depends on it (``jkr-kratos``); else 0.
    modulus: float = 0.0

    @property
    def constant(self):
        """Whether the attraction is the same at every overlap (DMT's, MercuryDPM's JKR species')."""
        return self.kind in ("constant", "dmt", "jkr-mercurydpm")

    @property
    def r_eff(self):
        """``r1 r2 / (r1 + r2)``, or ``r1`` on a wall."""
        return self.r1 if self.r2 is None else self.r1 * self.r2 / (self.r1 + self.r2)

    def per_mass(self, mass):
        """The same attraction per unit of ``mass`` (the contact's effective mass)."""
        return AdhesiveTerm(self.kind, self.value, self.r1, self.r2, self.mass * positive(mass, "mass"), self.modulus)

    def force(self, delta):
        """The attraction at the overlap ``delta`` (N, or per unit mass)."""
        v, m = self.value, self.mass
        if self.kind == "constant":
            return v / m
        if self.kind == "dmt":
            return 4.0 * math.pi * v * self.r_eff / m
        if self.kind == "jkr-mercurydpm":   # (3/2) pi w R_eff, w = 2 gamma: continued as DMT's
            return 3.0 * math.pi * v * self.r_eff / m
        d = max(delta, 0.0)
        if self.kind == "jkr-kratos":   # sqrt(8 pi w E a^3), a = sqrt(R_eff d), w = 2 gamma
            return math.sqrt(16.0 * math.pi * v * self.modulus) * (self.r_eff * d) ** 0.75 / m
        if self.kind == "sjkr2":
            return v * (4.0 * math.pi * self.r_eff if self.r2 is not None else 2.0 * math.pi * self.r1) * d / m
        if self.r2 is None:  # the circle in which the sphere meets the wall's plane
            return v * math.pi * d * (2.0 * self.r1 - d) / m
        # pi a^2 = pi d (2S - d) (1 - D^2 / (S - d)^2) / 4, written so that no difference of near-equal numbers
        # is taken (S^2 - r^2 at overlaps of 1e-9 R lost half the digits, and the integrator then crawled)
        S, D = self.r1 + self.r2, self.r1 - self.r2
        return v * math.pi * d * (2.0 * S - d) * (1.0 - (D / (S - d)) ** 2) / 4.0 / m

    def work(self, delta):
        """The work of the attraction from contact to the overlap ``delta >= 0`` (J, or per unit mass)."""
        v, m, d = self.value, self.mass, max(delta, 0.0)
        if self.constant:
            return self.force(d) * d
        if self.kind == "sjkr2":
            return 0.5 * self.force(d) * d
        if self.kind == "jkr-kratos":   # the integral of c d^(3/4): (4/7) c d^(7/4)
            return 4.0 / 7.0 * self.force(d) * d
        if self.r2 is None:
            return v * math.pi * d * d * (self.r1 - d / 3.0) / m
        # the integral of pi a^2 from 0 to d: pi (S d^2 - d^3/3 - D^2 d^2 / (S - d)) / 4
        S, D = self.r1 + self.r2, self.r1 - self.r2
        return v * math.pi * d * d * (S - d / 3.0 - D * D / (S - d)) / 4.0 / m


def adhesive_term(kind, value, r1, r2=None, mass=1.0, modulus=0.0):
    """The :class:`AdhesiveTerm` of the law ``kind`` (a name of :data:`ADHESIONS`) with its parameter ``value``
    (surface energy or cohesion energy density, non-negative) between spheres of radii ``r1`` and ``r2`` (None:
    ``r1`` on a wall), per unit ``mass``.

    Raises
    ------
    derivation.checks.InputError
        Naming ``adhesion`` for an unknown law, the law's parameter for a negative or non-finite value.

    Examples
    --------
    >>> adhesive_term("jkr", 0.1, 0.01)
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: adhesion: an added attraction is one of dmt, sjkr, sjkr2, got 'jkr' (JKR changes the contact itself: jkr_contact)
    """
    if kind not in TERMS + CODE_TERMS:
        extra = " (JKR changes the contact itself: jkr_contact)" if kind == "jkr" else ""
        raise InputError(f"adhesion: an added attraction is one of {', '.join(TERMS)}, got {kind!r}{extra}",
                         name="adhesion")
    name = ADHESIONS[kind.split("-")[0]].parameter.replace(" ", "_")
    value = nonnegative(value, name)
    r1 = positive(r1, "radius")
    r2 = None if r2 is None else positive(r2, "radius")
    if kind == "jkr-kratos":
        modulus = positive(modulus, "modulus")
    return AdhesiveTerm(kind, value, r1, r2, positive(mass, "mass"), float(modulus))


def adhesion_from(adhesion):
    """``adhesion`` as the attraction per unit mass the integration takes: an :class:`AdhesiveTerm`, or a number
    ``f`` (a DMT attraction per unit effective mass, non-negative).

    Examples
    --------
    >>> adhesion_from(0.5).force(0.0)
    0.5
    """
    if isinstance(adhesion, AdhesiveTerm):
        return adhesion
    # a DMT attraction given as the force per unit mass itself (kind "constant")
    return AdhesiveTerm("constant", nonnegative(adhesion, "adhesion"), 1.0, None, 1.0)


@dataclass(frozen=True)
class JKRContact:
    r"""A JKR contact (Johnson, Kendall and Roberts 1971) as LAMMPS's ``jkr`` takes it: effective modulus ``E``
    (``E_eff``, Pa), effective radius ``R`` (m), surface energy ``gamma`` (J/m^2; the work of adhesion is
    ``w = 2 gamma``) and the ``mass`` its forces act on (1: newtons; the effective mass: per unit mass).

    The overlap ``delta`` and the contact radius ``a`` are tied by ``delta = a^2/R - sqrt(2 pi w a / E)``; the
    force (positive: repulsive) is ``F = 4 E a^3 / (3 R) - sqrt(8 pi w E a^3)``.  The contact forms at ``delta = 0``
    (the spheres snap in with ``a = (2 pi w R^2 / E)^(1/3)``) and ends at the pull-off distance ``delta_f =
    (3 pi^2 gamma^2 R / (16 E^2))^(1/3)`` beyond it, where the force is ``-3 pi gamma R`` and ``a =
    (9 pi w R^2 / (8 E))^(1/3)`` (LAMMPS 22 Jul 2025: gran_normal_jkr_force, gran_normal_jkr_pulloff_distance; the
    point of the largest pull of the JKR curve, where Thornton and Ning (1998) let a contact break).
    :meth:`potential` is the work to bring the contact from there to ``delta``, in closed form in ``a``.

    Examples
    --------
    >>> c = JKRContact(1e10, 1e-5, 0.1)
    >>> round(c.force(-c.pull_off) / (-3 * math.pi * 0.1 * 1e-5), 9)        # the pull-off force
    1.0
    >>> round(c.potential(-c.pull_off), 18), c.potential(0.0) < 0, c.potential(1e-7) > 0
    (0.0, True, True)
    """
    E: float
    R: float
    gamma: float
    mass: float = 1.0

    @property
    def _C(self):
        return math.sqrt(4.0 * math.pi * self.gamma / self.E)      # sqrt(2 pi w / E), w = 2 gamma

    @property
    def pull_off(self):
        """The distance beyond contact at which the spheres part (positive), LAMMPS's pull-off distance."""
        return (3.0 * math.pi**2 * self.gamma**2 * self.R / (16.0 * self.E**2)) ** (1.0 / 3.0)

    @property
    def a_end(self):
        """The contact radius at the pull-off distance, ``(9 pi w R^2 / (8 E))^(1/3)``."""
        return (9.0 * math.pi * 2.0 * self.gamma * self.R**2 / (8.0 * self.E)) ** (1.0 / 3.0)

    def radius(self, delta):
        """The contact radius ``a`` at the overlap ``delta >= -pull_off`` (the branch the contact follows; below
        the pull-off distance the value there)."""
        C, R = self._C, self.R
        if C == 0:
            return math.sqrt(R * max(delta, 0.0))
        delta = max(delta, -self.pull_off)
        # s = sqrt(a): s^4 / R - C s = delta, the largest root; Newton from above converges monotonically (convex)
        s = max(math.sqrt(self.a_end), (R * abs(delta)) ** 0.25, (C * R) ** (1.0 / 3.0)) * 2.0
        for _ in range(100):
            f = s**4 / R - C * s - delta
            step = f / (4.0 * s**3 / R - C)
            s -= step
            if abs(step) <= 1e-15 * s:
                break
        return s * s

    def force(self, delta):
        """The contact force at ``delta`` (positive: repulsive), per unit :attr:`mass`."""
        a = self.radius(delta)
        return (4.0 * self.E * a**3 / (3.0 * self.R) - 2.0 * self.E * self._C * a**1.5) / self.mass

    def _V(self, a):
        E, R, C = self.E, self.R, self._C
        return 8.0 * E * a**5 / (15.0 * R * R) - 4.0 * E * C * a**3.5 / (3.0 * R) + E * C * C * a * a / 2.0

    def potential(self, delta):
        """The work of the contact force from the pull-off point to ``delta``: ``integral F d delta``, per unit
        :attr:`mass` (0 at ``-pull_off``)."""
        return (self._V(self.radius(delta)) - self._V(self.a_end)) / self.mass

    def per_mass(self, mass):
        """The same contact per unit of ``mass``."""
        return JKRContact(self.E, self.R, self.gamma, self.mass * positive(mass, "mass"))


def jkr_contact(E_eff, R_eff, surface_energy, mass=1.0):
    """A checked :class:`JKRContact` (the surface energy non-negative; 0 is Hertz's contact).

    Examples
    --------
    >>> jkr_contact(1e10, 1e-5, -1.0)
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: surface_energy must be non-negative and finite, got -1.0
    """
    return JKRContact(positive(E_eff, "E_eff"), positive(R_eff, "R_eff"), nonnegative(surface_energy, "surface_energy"),
                      positive(mass, "mass"))
