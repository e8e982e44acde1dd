"""The adhesive audit: what each DEM code does with its restitution input when adhesion is on, and the eps it then
produces (CONVENTIONS.md, "Adhesive collisions (project rules)").

Each row is one code's setting with an adhesive law: the code's own conversion of its restitution input ``e`` to a
damping (the one it applies without adhesion), the law it then simulates with the attraction on, and where that is
written in its source. :func:`adhesive_audit` predicts the eps each row gives at input ``e = target`` by direct
integration of that law with the attraction (:func:`derivation.arbiter.adhesion.collide_adhesive`), and with
``run=True`` runs the installed code at the same input (one head-on collision of two 100 um aluminium spheres at
5 cm/s, :data:`ADHESIVE_RUN`). What the rows show:

- LAMMPS 22 Jul 2025 refuses its restitution inputs (``damping tsuji``, ``coeff_restitution``) with a cohesive
  normal model (``dmt``, ``jkr``): the run stops with "Cannot use ... model with a cohesive normal model";
- LIGGGHTS-PUBLIC 3.8.0 ignores the cohesion in its damping (``coefficientRestitution`` gives the Tsuji damping of
  ``e``, the cohesion then takes more: eps below ``e``);
- Kratos DEM 10.4.4 applies its non-adhesive conversion (Thornton's fit) and adds the DMT attraction after clipping
  the force at zero;
- Yade 2023.02a applies its non-adhesive conversion too (Thornton's fit) and, with the attraction on, limits the
  viscous force to it where the total force is tensile (instead of clipping the force at zero);
- MercuryDPM (a source build, kuwt/MercuryDPM_fork @fb0ebf1d) applies its non-adhesive conversion
  (``setEffectiveElasticModulusAndRestitutionCoefficient``: the Tsuji damping of e) with its reversible adhesion,
  whose pull and tail beyond contact then take more (eps far from the contact, :func:`~derivation.applications.dem.
  mercurydpm.far_eps`), and its exact linear conversion with its JKR species, whose pull then takes more.

``tests/cases/measure_adhesive_audit.py`` writes the measured rows to ``derivation/data/adhesive_audit_measured.json``
with the versions; the suite checks them against today's predictions.

Examples
--------
>>> rows = adhesive_audit(code="liggghts", targets=(0.9,))
>>> [(r["setting"], r["target"], round(r["predicted"], 4)) for r in rows]
[('hertz + cohesion sjkr, coefficientRestitution e', 0.9, 0.8855), ('hertz + cohesion sjkr2, coefficientRestitution e', 0.9, 0.8652)]
"""

from __future__ import annotations

import functools
import json
import math
from dataclasses import dataclass

from ..adhesion import adhesive_term
from ..arbiter.adhesion import collide_adhesive
from ..checks import InputError, interval
from ..model import MODELS
from .conversions import CONVERSIONS
from .dem.kratos import kratos_dmt, kratos_jkr
from .dem.lammps import lammps_dmt, lammps_jkr
from .dem.liggghts import liggghts_cohesion
from .dem.mercurydpm import far_eps, mercurydpm_dmt, mercurydpm_jkr, tail_of
from .dem.yade import yade_dmt
from .materials import effective_modulus, rho_identical, sphere_mass
from .runners import measure, version

__all__ = ["ADHESIVE_RUN", "ADHESIVE_TARGETS", "ADHESIVE_AUDIT", "AdhesiveAuditRow", "adhesive_audit"]

#: The runs of the audit: two like aluminium spheres of 100 um at 5 cm/s, gamma = 0.05 J/m^2 (DMT, JKR) or
#: K = 3e7 J/m^3 (LIGGGHTS's cohesion); a contact eps changes with all of them, unlike without adhesion.
ADHESIVE_RUN = {"g": 0.05, "radius": 5e-5, "density": 2700.0, "young": 7e10, "poisson": 0.3, "surface_energy": 0.05,
                "cohesion_energy_density": 3e7}
#: The input restitution coefficients of ``derivation audit --adhesion`` by default.
ADHESIVE_TARGETS = (0.7, 0.9)


@dataclass(frozen=True)
class AdhesiveAuditRow:
    """One code's restitution input with an adhesive law.

    Attributes
    ----------
    code, version, setting : str
        The code, the release the row holds for, the setting in the code's own keywords.
    adhesion : str
        The adhesive law (a name of :data:`derivation.adhesion.ADHESIONS`).
    behaviour : str
        What the code does with the restitution input when the adhesion is on.
    source : str
        Where the code does it (file and line, or "run": what the installed release did).
    model : str or None
        The law it then simulates (None: the code refuses the input).
    u_of : callable or None
        ``u_of(e)``: the code's own conversion of its input to the law's scaled damping.
    clip : bool
        The force clipped at zero before the attraction is added (Kratos).
    cap : bool
        The damping force limited to the attraction where the total is tensile (Yade).
    snippet : callable
        ``snippet(e)``: the code's input with ``e`` as its restitution input, as :func:`measure` runs it.
    tail : callable or None
        ``tail()``: the energy per unit mass of an attraction that reaches beyond contact (MercuryDPM's reversible
        adhesion; eps is then taken outside it), None where the attraction ends at contact.
    stiffness : callable or None
        ``stiffness()``: the law's ``k`` per unit effective mass where it is not Hertz's of the run's material
        (MercuryDPM's linear spring), None for Hertz's.
    """
    code: str
    version: str
    setting: str
    adhesion: str
    behaviour: str
    source: str
    model: str | None
    u_of: object
    clip: bool
    snippet: object
    cap: bool = False
    tail: object = None
    stiffness: object = None


def _value(adhesion):
    return ADHESIVE_RUN["cohesion_energy_density" if adhesion.startswith("sjkr") else "surface_energy"]


def _common():
    r = ADHESIVE_RUN
    return r["g"], r["young"], r["poisson"], [r["radius"]], r["density"]


def _swap(text, old, new, what):
    """``text`` with its one ``old`` line replaced by ``new`` (``what`` names it where a writer changed it)."""
    if old not in text:  # pragma: no cover - the writer's line changed
        raise InputError(f"the {what} was not found", name="snippet")
    return text.replace(old, new, 1)


def _lammps_refused(normal, damping):
    def snippet(e):
        write = {"dmt": lammps_dmt, "jkr": lammps_jkr}[normal]
        p = write(0.9, *_common(), ADHESIVE_RUN["surface_energy"])
        text = _swap(p.text, f"{p.parameters.eta_n0!r} 0.3 ", f"{e!r} 0.3 ", "LAMMPS snippet's damping coefficient")
        return text.replace("damping viscoelastic", f"damping {damping}")
    return snippet


def _liggghts(law):
    def snippet(e):
        q = liggghts_cohesion(0.9, *_common(), ADHESIVE_RUN["cohesion_energy_density"], cohesion=law)
        return _swap(q.text, f"peratomtypepair 1 {q.parameters.coefficient_restitution!r}", f"peratomtypepair 1 {e!r}",
                     "LIGGGHTS snippet's coefficientRestitution")
    return snippet


def _kratos(write):
    def snippet(e):
        p = write(0.9, *_common(), ADHESIVE_RUN["surface_energy"])
        doc = json.loads(p.text)
        doc["MaterialsDEM.json"]["material_relations"][0]["Variables"]["COEFFICIENT_OF_RESTITUTION"] = e
        # half the snippet's step: it is set for the snippet's own input, and Kratos's error in eps is of first
        # order in the step (measured for the JKR row at e = 0.5: -1.5e-3, -7.4e-4, -3.7e-4 at 1, 1/2, 1/4 of it)
        doc["ProjectParameters.json"]["MaxTimeStep"] = p.parameters.timestep / 2
        return json.dumps(doc, indent=1)
    return snippet


def _yade_snippet(e):
    p = yade_dmt(0.9, *_common(), ADHESIVE_RUN["surface_energy"])
    return _swap(p.text, f"val={p.parameters.en!r})", f"val={e!r})", "Yade snippet's en")


@functools.lru_cache(maxsize=2)
def _mercurydpm_written(write):
    """A MercuryDPM adhesive snippet at the audit's run (its tail or its spring, its species lines)."""
    return write(0.9, *_common(), ADHESIVE_RUN["surface_energy"])


def _mercurydpm_snippet(e):
    p = _mercurydpm_written(mercurydpm_dmt)
    q = p.parameters
    return _swap(p.text, f"s1->setEffectiveElasticModulus({q.E_eff!r});  // E* of like pairs: Y / (2 (1 - nu^2))\n"
                 f"        s1->setDissipation({q.dissipation!r});  // the Tsuji law's u, with the attraction on",
                 f"s1->setEffectiveElasticModulusAndRestitutionCoefficient({q.E_eff!r}, {e!r});",
                 "MercuryDPM snippet's modulus and dissipation lines")


def _mercurydpm_jkr_snippet(e):
    p = _mercurydpm_written(mercurydpm_jkr)
    q = p.parameters
    mass = 2 * q.m_eff   # the harmonic mean 2/(1/m1 + 1/m2) the conversion takes: the particle's mass
    return _swap(p.text, f"s1->setStiffness({q.stiffness!r});  // k_n (N/m)\n"
                 f"        s1->setDissipation({q.dissipation!r});  // (kg/s), with the pull on",
                 f"s1->setStiffnessAndRestitutionCoefficient({q.stiffness!r}, {e!r}, {mass!r});",
                 "MercuryDPM snippet's stiffness and dissipation lines")


def _linear_log(e):
    """MercuryDPM's linear conversion, ``dissipation = -sqrt(2 m k / (pi^2 + ln^2 e)) ln e`` with ``m`` twice the
    effective mass: the linear law's exact u of e, ``-2 ln e / sqrt(pi^2 + ln^2 e)``."""
    L = math.log(e)
    return -2.0 * L / math.sqrt(math.pi**2 + L * L)


def _formula(code, setting):
    """The code's own conversion of its restitution input to the law's u: its row of the non-adhesive audit."""
    row = next(c for c in CONVERSIONS if c.code == code and setting in c.setting)
    return row.formula


_REFUSED = "refuses it: the run stops with 'Cannot use {damping} model with a cohesive normal model, {normal}'"
_LAMMPS_SOURCE = "src/GRANULAR/granular_model.cpp:271 (22 Jul 2025); run"

#: Every adhesive row, by code.
ADHESIVE_AUDIT = tuple(
    [AdhesiveAuditRow("lammps", "22 Jul 2025", f"{normal} + damping {damping}", normal,
                      _REFUSED.format(damping=damping, normal=normal), _LAMMPS_SOURCE, None, None, False,
                      _lammps_refused(normal, damping))
     for normal in ("dmt", "jkr") for damping in ("tsuji", "coeff_restitution")]
    + [AdhesiveAuditRow("liggghts", "LIGGGHTS-PUBLIC 3.8.0", f"hertz + cohesion {law}, coefficientRestitution e", law,
                        "ignores the cohesion: the Tsuji damping of e as without adhesion (u = sqrt(5) |ln e| / "
                        "sqrt(ln^2 e + pi^2)), the cohesion then takes more", "src/normal_model_hertz.h:111-112 "
                        "(@25fc3965: gamman from betaeff, which coefficientRestitution alone sets); "
                        f"src/cohesion_model_{law}.h adds its force after; run", "tsuji",
                        _formula("LIGGGHTS", "hertz (limitForce off)"),
                        False, _liggghts(law))
       for law in ("sjkr", "sjkr2")]
    + [AdhesiveAuditRow("kratos", "10.4.4", "DEM_D_Hertz_viscous_Coulomb_DMT, COEFFICIENT_OF_RESTITUTION e", "dmt",
                        "applies its non-adhesive conversion (Thornton's fit), clips the Hertz force and its damping "
                        "at zero and adds the attraction 2 pi PARTICLE_COHESION R_eff after the clip (PARTICLE_COHESION "
                        "= 2 gamma, the work of adhesion)",
                        "DEMApplication/sphere_strategy.py:617-637 GammaForHertzThornton (10.4.4); "
                        "custom_constitutive/DEM_D_Hertz_viscous_Coulomb_CL.cpp, DEM_D_DMT_cohesive_law.cpp; run", "tsuji",
                        _formula("Kratos", "Thornton"), True,
                        _kratos(kratos_dmt)),
       AdhesiveAuditRow("kratos", "10.4.4", "DEM_D_Hertz_viscous_Coulomb_JKR, COEFFICIENT_OF_RESTITUTION e", "jkr-kratos",
                        "applies its non-adhesive conversion (Thornton's fit), clips the Hertz force and its damping "
                        "at zero and adds the attraction sqrt(8 pi PARTICLE_COHESION E_eff a^3), a = sqrt(R_eff delta), "
                        "after the clip: JKR's attractive term on Hertz's contact, ending at contact",
                        "DEMApplication/sphere_strategy.py:617-637 GammaForHertzThornton (10.4.4); "
                        "custom_constitutive/DEM_D_JKR_cohesive_law.cpp, CalculateCohesiveNormalForce; run", "tsuji",
                        _formula("Kratos", "Thornton"), True,
                        _kratos(kratos_jkr))]
    + [AdhesiveAuditRow("yade", "2023.02a", "Mindlin en, gamma, includeAdhesion=True", "dmt",
                        "applies its non-adhesive conversion (Thornton's fit), adds the attraction 4 pi gamma R_eff and, "
                        "where the total force is tensile, limits the viscous force to the attraction (no clip)",
                        "pkg/dem/HertzMindlin.cpp (yade4deepin @d99fdd05): Ip2_FrictMat_FrictMat_MindlinPhys::go "
                        "(Adhesion = 4 pi R gamma), Law2_ScGeom_MindlinPhys_Mindlin::go (limit viscous component to the "
                        "max adhesive force); run", "tsuji",
                        _formula("Yade", "Thornton"), False, _yade_snippet, cap=True)]
    + [AdhesiveAuditRow("mercurydpm", "revision fb0ebf1d", "HertzianViscoelasticReversibleAdhesiveSpecies, "
                        "setEffectiveElasticModulusAndRestitutionCoefficient(E*, e)", "dmt",
                        "applies its non-adhesive conversion (the Tsuji damping of e, u = sqrt(5) |ln e| / "
                        "sqrt(ln^2 e + pi^2)); the reversible adhesion's pull f_max while the spheres overlap and its "
                        "tail beyond contact (f_max + k_a delta to delta = -f_max/k_a) then take more",
                        "Kernel/Species/NormalForceSpecies/HertzianViscoelasticNormalSpecies.cc:109-138; "
                        "Kernel/Interactions/AdhesiveForceInteractions/ReversibleAdhesiveInteraction.cc:94-103 "
                        "(kuwt/MercuryDPM_fork @fb0ebf1d); run", "tsuji",
                        _formula("MercuryDPM", "HertzianViscoelastic"), False, _mercurydpm_snippet,
                        tail=lambda: tail_of(*(ADHESIVE_RUN[key] for key in ("g", "young", "poisson", "radius",
                                                                            "density", "surface_energy")))[2]),
       AdhesiveAuditRow("mercurydpm", "revision fb0ebf1d", "LinearViscoelasticFrictionJKRAdhesiveSpecies, "
                        "setStiffnessAndRestitutionCoefficient(k, e, m)", "jkr-mercurydpm",
                        "applies its non-adhesive conversion (the linear law's exact damping of e, dissipation = "
                        "-sqrt(2 m k / (pi^2 + ln^2 e)) ln e, m the particle's mass); the JKR species' pull (3/2) pi "
                        "surfaceEnergy R_eff while the spheres overlap then takes more",
                        "Kernel/Species/NormalForceSpecies/LinearViscoelasticNormalSpecies.cc:186-210; "
                        "Kernel/Interactions/AdhesiveForceInteractions/JKRAdhesiveInteraction.cc:94-104 "
                        "(kuwt/MercuryDPM_fork @fb0ebf1d); run", "linear", _linear_log, False,
                        _mercurydpm_jkr_snippet, stiffness=lambda: _mercurydpm_written(mercurydpm_jkr).parameters.k)])


def _predict(row, e):
    if row.model is None:
        return None
    r = ADHESIVE_RUN
    model = MODELS[row.model]
    R, D = r["radius"], r["density"]
    k = row.stiffness() if row.stiffness is not None else rho_identical(r["young"], r["poisson"], R, D)
    per = adhesive_term(row.adhesion, _value(row.adhesion), R, R,
                        modulus=effective_modulus(r["young"], r["poisson"])).per_mass(sphere_mass(R, D) / 2)
    damping = model.damping_for(row.u_of(e), r["g"], k)

    def collide(v):
        return collide_adhesive(v, damping, k, per, model, clip=row.clip, cap=row.cap)

    if row.tail is not None:   # eps outside the attraction's reach
        return far_eps(collide, r["g"], row.tail())
    c = collide(r["g"])
    return 0.0 if c.stuck else c.eps


def adhesive_audit(code=None, targets=ADHESIVE_TARGETS, run=False, settings=None):
    """Every adhesive row at each input ``e`` of ``targets``: what the project predicts the code gives (None where
    the code refuses the input) and, with ``run``, what the installed code gives (``measured``: the eps, 0.0 where
    the spheres stuck, or the string ``"refused: ..."`` with the code's own message; None for a release that is
    not installed).

    Parameters
    ----------
    code : str, optional
        One code only: ``lammps``, ``liggghts``, ``kratos``, ``yade`` or ``mercurydpm``.
    targets : sequence of float
        The restitution inputs, in (0, 1).
    run : bool
        Run each row in the installed code (a few seconds a row).
    settings : collection of str, optional
        Only the rows whose ``setting`` is one of these.

    Returns
    -------
    list of dict
        ``code``, ``version``, ``setting``, ``adhesion``, ``behaviour``, ``target``, ``predicted``, ``measured``,
        ``source``.
    """
    codes = sorted({r.code for r in ADHESIVE_AUDIT})
    if code is not None and code.lower() not in codes:
        raise InputError(f"code must be one of {', '.join(codes)} for the adhesive audit, got {code!r}", name="code")
    targets = [interval(t, "targets", 0, 1, lo_open=True, hi_open=True) for t in targets]
    installed = {}
    rows = []
    for row in ADHESIVE_AUDIT:
        if (code is not None and row.code != code.lower()) or (settings is not None and row.setting not in settings):
            continue
        if run and row.code not in installed:
            installed[row.code] = version(row.code)
        for t in targets:
            measured = None
            if run and installed.get(row.code) == row.version:
                try:
                    r = measure(row.code, row.snippet(t), ADHESIVE_RUN["g"], [ADHESIVE_RUN["radius"]],
                                [ADHESIVE_RUN["density"]], phase=0.37, max_steps=10**6)
                    measured = 0.0 if r["stuck"] else r["eps"]
                except InputError as exc:
                    if row.model is not None:
                        raise
                    measured = "refused: " + str(exc).splitlines()[0]
            rows.append({"code": row.code, "version": row.version, "setting": row.setting, "adhesion": row.adhesion,
                         "behaviour": row.behaviour, "target": t, "predicted": _predict(row, t),
                         "measured": measured, "source": row.source})
    return rows
