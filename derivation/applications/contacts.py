r"""Materials and contacts: the stiffness ``k`` of a collision from what a DEM user knows.

A :class:`Material` is Young's modulus, Poisson's ratio and the density; a :class:`Pair` is two spheres (each a
material and a radius) and a :class:`Wall` one sphere on a plane.  Each contact has the effective radius, mass
and modulus of Hertz theory,

    R_eff = R1 R2 / (R1 + R2),   m_eff = m1 m2 / (m1 + m2),   1/Y_eff = (1 - nu1^2)/Y1 + (1 - nu2^2)/Y2,

(a wall: ``R2, m2 -> infinity``, of the sphere's own material unless another is given, as the DEM codes' walls
are), and from them the stiffness of a law with ``a = 3/2``: ``k = 4 Y_eff sqrt(R_eff) / (3 m_eff)`` per unit
effective mass, the paper's ``rho`` (:mod:`derivation.applications.materials`, computed in logarithms so that an
input whose ``k`` leaves double precision is named).  Laws with another elastic exponent (the linear spring) take
their stiffness from the DEM code, not from the material: :meth:`Contact.stiffness` refuses them.

Examples
--------
Glass beads of 1 mm radius:

>>> glass = Material(young=63e9, poisson=0.24, density=2500.0)
>>> f"{Pair(glass, 1e-3).stiffness():.6e}"
'1.903270e+14'
>>> f"{Wall(glass, 1e-3).stiffness() / Pair(glass, 1e-3).stiffness():.12f}"   # R_eff and m_eff twice as large
'0.707106781187'
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..checks import InputError, interval, positive
from ..model import Model, model_from
from .materials import effective_modulus, rho_from_spheres, sphere_mass

__all__ = ["Material", "Contact", "Pair", "Wall", "stiffness_of"]


@dataclass(frozen=True)
class Material:
    """An elastic material: Young's modulus (Pa), Poisson's ratio and density (kg/m^3), checked.

    Parameters
    ----------
    young : float
        Young's modulus, positive.
    poisson : float
        Poisson's ratio, in (-1, 1/2).
    density : float
        Mass density, positive.

    Examples
    --------
    >>> Material(63e9, 0.24, 2500.0).poisson
    0.24
    >>> Material(63e9, 0.6, 2500.0)
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: poisson must lie in (-1.0, 0.5), got 0.6
    """
    young: float
    poisson: float
    density: float

    def __post_init__(self):
        object.__setattr__(self, "young", positive(self.young, "young"))
        object.__setattr__(self, "poisson", interval(self.poisson, "poisson", -1.0, 0.5, lo_open=True, hi_open=True))
        object.__setattr__(self, "density", positive(self.density, "density"))


def _harmonic(x, y):
    """``x y / (x + y)`` without overflow."""
    lo, hi = min(x, y), max(x, y)
    return lo / (1.0 + lo / hi)


def _material(value, name):
    if not isinstance(value, Material):
        raise InputError(f"{name} must be a derivation.Material, got {type(value).__name__}", name=name)
    return value


class Contact:
    """What a collision needs from its bodies: the effective radius, mass and modulus (SI), and the stiffness."""

    radius: float
    mass: float
    modulus: float

    def stiffness(self, model="viscoelastic"):
        """``k`` per unit effective mass of a Hertzian law (``a = 3/2``): ``4 Y_eff sqrt(R_eff) / (3 m_eff)``.

        Parameters
        ----------
        model : str or derivation.Model
            A law with ``a = 3/2`` (``viscoelastic``, ``tsuji``, ``hertz-dashpot``, ``hunt-crossley``,
            ``a=3/2,b=Q``); its ``k`` is the paper's ``rho``.

        Returns
        -------
        float
            In m^(-1/2) s^(-2).

        Raises
        ------
        ValueError
            For a law whose elastic force is not Hertz's (``a != 3/2``), naming ``model``.

        Examples
        --------
        >>> steel = Material(2.1e11, 0.3, 7800.0)
        >>> f"{Pair(steel, 0.01).stiffness('tsuji'):.4e}"
        '6.6591e+11'
        >>> Pair(steel, 0.01).stiffness("linear")
        Traceback (most recent call last):
        ...
        derivation.checks.InputError: model: the linear law (a=1) takes its stiffness from the DEM code (a spring constant per unit effective mass), not from Hertz theory; give k directly
        """
        return stiffness_of(self, model if isinstance(model, Model) else model_from(model))


def stiffness_of(contact, model):
    """The stiffness of ``contact`` for the (parsed) ``model``: see :meth:`Contact.stiffness`."""
    if not model.hertzian:
        raise InputError(f"model: the {model.name} law (a={model.a}) takes its stiffness from the DEM code (a spring "
                         "constant per unit effective mass), not from Hertz theory; give k directly", name="model")
    return contact._rho


@dataclass(frozen=True)
class Pair(Contact):
    """Two spheres: ``material1`` of radius ``radius1`` and ``material2`` (default the first) of ``radius2``
    (default the first).

    Parameters
    ----------
    material1 : Material
        The first sphere's material.
    radius1 : float
        The first sphere's radius (m), positive.
    material2 : Material, optional
        The second sphere's material (default: ``material1``).
    radius2 : float, optional
        The second sphere's radius (default: ``radius1``).

    Attributes
    ----------
    radius, mass, modulus : float
        ``R_eff``, ``m_eff`` and ``Y_eff``.

    Examples
    --------
    A steel sphere of 1 cm against an aluminium one of 5 mm:

    >>> steel, alu = Material(2.1e11, 0.3, 7800.0), Material(7e10, 0.33, 2700.0)
    >>> p = Pair(steel, 0.01, alu, 0.005)
    >>> f"{p.radius:.6g} {p.mass:.6g} {p.modulus:.6g}"
    '0.00333333 0.00135508 5.86052e+10'
    >>> f"{p.stiffness():.6e}"
    '3.329264e+12'
    """
    material1: Material
    radius1: float
    material2: Material | None = None
    radius2: float | None = None

    def __post_init__(self):
        m1 = _material(self.material1, "material1")
        m2 = m1 if self.material2 is None else _material(self.material2, "material2")
        r1 = positive(self.radius1, "radius1")
        r2 = r1 if self.radius2 is None else positive(self.radius2, "radius2")
        object.__setattr__(self, "radius1", r1)
        object.__setattr__(self, "material2", m2)
        object.__setattr__(self, "radius2", r2)
        mass1, mass2 = sphere_mass(r1, m1.density), sphere_mass(r2, m2.density)
        object.__setattr__(self, "radius", _harmonic(r1, r2))
        object.__setattr__(self, "mass", _harmonic(mass1, mass2))
        object.__setattr__(self, "modulus", effective_modulus(m1.young, m1.poisson, m2.young, m2.poisson))
        object.__setattr__(self, "_rho", rho_from_spheres(m1.young, m1.poisson, r1, mass1, r2, mass2,
                                                          m2.young, m2.poisson))


@dataclass(frozen=True)
class Wall(Contact):
    """A sphere (``material``, ``radius``) on a plane wall, of ``wall`` material (default the sphere's own, as
    the walls of LAMMPS, LIGGGHTS and Yade are unless given theirs).

    Parameters
    ----------
    material : Material
        The sphere's material.
    radius : float
        The sphere's radius (m), positive.
    wall : Material, optional
        The wall's material (default: the sphere's).

    Attributes
    ----------
    mass, modulus : float
        ``m_eff`` (the sphere's mass) and ``Y_eff``; ``radius`` is ``R_eff``.

    Examples
    --------
    >>> glass = Material(63e9, 0.24, 2500.0)
    >>> w = Wall(glass, 1e-3)
    >>> w.radius, f"{w.mass:.6e}"
    (0.001, '1.047198e-05')
    >>> f"{Wall(glass, 1e-3, Material(2.1e11, 0.3, 7800.0)).stiffness():.6e}"   # a stiffer, steel wall
    '2.087043e+14'
    """
    material: Material
    radius: float
    wall: Material | None = None

    def __post_init__(self):
        m = _material(self.material, "material")
        w = m if self.wall is None else _material(self.wall, "wall")
        r = positive(self.radius, "radius")
        object.__setattr__(self, "radius", r)
        object.__setattr__(self, "wall", w)
        mass = sphere_mass(r, m.density)
        object.__setattr__(self, "mass", mass)
        object.__setattr__(self, "modulus", effective_modulus(m.young, m.poisson, w.young, w.poisson))
        object.__setattr__(self, "_rho", rho_from_spheres(m.young, m.poisson, r, mass, math.inf, math.inf,
                                                          w.young, w.poisson))
