"""The DEM codes as targets: one module per code, each registering the snippets it writes.

A module of this package (:mod:`~derivation.applications.dem.lammps`, :mod:`~derivation.applications.dem.liggghts`,
:mod:`~derivation.applications.dem.mercurydpm`, :mod:`~derivation.applications.dem.yade`,
:mod:`~derivation.applications.dem.kratos`) computes a code's
parameters for a measured eps (the damping of every pair of particle types, its own input where the code converts
one, the timestep) as a frozen dataclass of its own, and renders them as the code's input lines in a function of
the parameters alone; each writer returns the two as a :class:`~derivation.applications.dem.common.Snippet`.
:mod:`~derivation.applications.dem.common` holds what they share.  Each lists its snippets in ``TARGETS``; :data:`TARGETS` collects them, one :class:`Target` per
code, version and law, and :func:`target` finds the one ``derivation calibrate --for CODE[@VERSION]`` means.
Adding a code is adding one module with its ``TARGETS`` (and its name to :data:`CODES`).

Examples
--------
>>> t = target("lammps", "tsuji")
>>> t.code, t.writer.__name__, t.takes_criterion
('lammps', 'lammps_tsuji', True)
>>> sorted({t.code for t in TARGETS})
['kratos', 'lammps', 'liggghts', 'mercurydpm', 'yade']
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass

from ...checks import InputError

__all__ = ["CODES", "TARGETS", "TIMESTEP_CODES", "Target", "target", "ADHESIVE_TARGETS", "adhesive_writer",
           "sticking_finder"]

#: The codes, one module each.
CODES = ("lammps", "liggghts", "mercurydpm", "yade", "kratos")
#: The codes whose snippets choose their timestep from the integrator error measured in the code (``eps_tol``).
TIMESTEP_CODES = ("lammps", "liggghts", "yade", "kratos", "mercurydpm")


@dataclass(frozen=True)
class Target:
    """One snippet a code's module writes.

    Attributes
    ----------
    code : str
        The code (a name of :data:`CODES`).
    version : str or None
        The version written for (None: the code's one version, the installed one).
    writer : callable
        ``writer(eps, g, Y, nu, radii, density, velocities, wall=, friction=, ...)``: the
        :class:`~derivation.applications.dem.common.Snippet` (parameters and text).
    models : tuple of str
        The laws it writes.
    takes_criterion : bool
        Whether the writer takes ``criterion`` (else the code's law fixes it: the criterion force).
    note : str or None
        Why a version writes other laws than the one asked for (said when it is refused).
    default : bool
        Whether the version is the one ``--for CODE`` means without ``@VERSION``.
    """
    code: str
    version: str | None
    writer: object
    models: tuple
    takes_criterion: bool
    note: str | None = None
    default: bool = True

    @property
    def timestep_measured(self):
        """Whether the timestep comes from this code's measured integrator error (``eps_tol`` applies)."""
        return self.code in TIMESTEP_CODES and (self.default or self.code != "yade")


def _collect():
    out = []
    for code in CODES:
        module = importlib.import_module(f".{code}", __name__)
        default = getattr(module, "DEFAULT_VERSION", None)
        for version, writer, models, takes_criterion, note in module.TARGETS:
            out.append(Target(code, version, writer, models, takes_criterion, note, version == default))
    return tuple(out)


#: Every snippet of every code, in the order of :data:`CODES` (a code's first is its default law).
TARGETS = _collect()


def target(spec, model=None):
    """The :class:`Target` of ``"CODE"`` or ``"CODE@VERSION"`` for the law named ``model`` (or the version's
    default law, whose ``models`` are then every law the version writes).

    Raises
    ------
    derivation.checks.InputError
        Naming ``for``, for an unknown code or version.

    Examples
    --------
    >>> target("yade").version, target("yade@2024.02a").models
    ('2023.02a', ('viscoelastic',))
    >>> target("fortran")
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: for must be one of lammps, liggghts, mercurydpm, yade, kratos (yade@2024.02a for the vn of later Yade), got 'fortran'
    """
    code, _, version = str(spec).partition("@")
    if code not in CODES:
        raise InputError(f"for must be one of {', '.join(CODES)} (yade@2024.02a for the vn of later Yade), got {spec!r}", name="for")
    mine = [t for t in TARGETS if t.code == code]
    chosen = [t for t in mine if (t.version == version if version else t.default)]
    if not chosen:
        known = sorted({t.version for t in mine if t.version})
        raise InputError(f"for: {code} snippets are written for " + (", ".join(f"{code}@{v}" for v in known) if known
                                                                     else "its one version") + f", got {spec!r}")
    for t in chosen:
        if model in t.models:
            return t
    first = chosen[0]
    return Target(first.code, first.version, first.writer, tuple(m for t in chosen for m in t.models),
                  first.takes_criterion, first.note, first.default)


def _collect_adhesive():
    out = {}
    for code in CODES:
        module = importlib.import_module(f".{code}", __name__)
        for law, (writer, model) in getattr(module, "ADHESIVE", {}).items():
            out[code, law] = (writer, model)
    return out


#: The adhesive snippets, ``{(code, adhesion): (writer, model)}``: ``writer(eps, g, Y, nu, radii, density, value,
#: velocities, wall=, friction=, eps_tol=)`` writes the code's law ``model`` with the adhesive law ``adhesion``.
ADHESIVE_TARGETS = _collect_adhesive()


def adhesive_writer(code, adhesion):
    """``(writer, model)`` of :data:`ADHESIVE_TARGETS` for ``--for CODE --adhesion LAW``.

    Raises
    ------
    derivation.checks.InputError
        Naming ``for``, for a code (or version) without a snippet of this adhesive law.

    Examples
    --------
    >>> adhesive_writer("lammps", "dmt")[1]
    'viscoelastic'
    >>> adhesive_writer("yade", "jkr")
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: for: adhesive snippets are written for lammps (dmt, jkr), liggghts (sjkr, sjkr2), mercurydpm (dmt, jkr), yade (dmt), kratos (dmt, jkr); not for yade with jkr
    """
    if (code, adhesion) in ADHESIVE_TARGETS:
        return ADHESIVE_TARGETS[code, adhesion]
    codes = {}
    for c, law in ADHESIVE_TARGETS:
        codes.setdefault(c, []).append(law)
    listed = ", ".join(f"{c} ({', '.join(laws)})" for c, laws in codes.items())
    raise InputError(f"for: adhesive snippets are written for {listed}; not for {code} with {adhesion}", name="for")


def sticking_finder(code, adhesion):
    """The function with which the module of ``code`` finds its adhesive snippet's surface energy from a measured
    sticking velocity (its ``FROM_STICKING``: ``finder(eps, g, g_sticking, Y, nu, radii, density, wall=)``), or
    None where the generic search on Hertz's laws serves
    (:func:`derivation.applications.adhesion.calibrate_contact_from_sticking`).

    Examples
    --------
    >>> sticking_finder("lammps", "dmt") is None, sticking_finder("mercurydpm", "jkr") is not None
    (True, True)
    """
    if code not in CODES:
        return None
    return getattr(importlib.import_module(f".{code}", __name__), "FROM_STICKING", {}).get(adhesion)
