r"""What the DEM codes' own eps-to-damping conversions really give (the audit).

Each code turns a target restitution coefficient ``e`` into its damping parameter
with a formula of its own, then simulates its own force law with its own end of
contact.  Written per unit effective mass every one of these laws is a member of
the family ``xi'' + k xi^a + c xi^b xi' = 0`` (CONVENTIONS.md), and the code's
parameter *is* the scaled ``u`` of that member (derivations in :data:`CONVERSIONS`);
so the eps a simulation produces is the exact ``eps(u)`` of that member and
criterion, evaluated here on the shipped certified modules (or by direct
integration where u is beyond their range).

Sources were read in public copies of the codes' repositories; line numbers are those of the copy and
commit named (for an installed release, of the files it installs).  What a code does is decided by running it
(``audit(run=True)``).

=====================  ==========================================================================
LAMMPS                 ``src/GRANULAR/gran_sub_mod_damping.cpp`` (lammps/lammps @ 07b704ca):
                       ``GranSubModDampingTsuji::init`` lines 141-148 (Marshall 2009 eq. 53
                       polynomial times sqrt 2), ``GranSubModDampingCoeffRestitution::init`` lines
                       175-183 (hooke: ``-2 ln e / sqrt(pi^2 + ln^2 e)``; otherwise
                       ``-sqrt(3/2) 2 sqrt(5/6) ln e / sqrt(pi^2 + ln^2 e) = -sqrt 5 ln e / ...``);
                       the prefactors in ``gran_sub_mod_damping_kernel.h`` (same commit): tsuji and
                       coeff_restitution ``damp sqrt(m_eff F_n / delta)`` (lines 64-75),
                       viscoelastic ``damp m_eff a`` (lines 54-59); normal force
                       ``gran_normal_hertz_force = k a delta``, ``a = sqrt(R delta)``
                       (``gran_sub_mod_normal_kernel.h``).  Without ``limit_damping`` the force
                       may turn attractive (criterion ``xi``); ``limit_damping`` "limit damping to
                       prevent attractive interaction" (``doc/src/pair_gran.rst``) gives ``force``.
Yade                   ``pkg/dem/HertzMindlin.cpp`` (bchareyre/yade-mpi @ 15182aca):
                       ``Ip2_FrictMat_FrictMat_MindlinPhys::go`` line 89,
                       ``alpha = -sqrt(5/6) 2 ln e / sqrt(ln^2 e + pi^2) sqrt(2 E sqrt R)``,
                       ``kno = 4/3 E sqrt R`` (line 65); ``Law2_ScGeom_MindlinPhys_Mindlin::go``:
                       ``cn = alpha sqrt(mbar) uN^(1/4)`` and the viscous force added without a
                       clip in this version (criterion ``xi``).  The later copy of the same file
                       in SudoDEM/SudoDEM (``SudoDEM3D/pkg/dem/HertzMindlin.cpp``) sets the
                       normal force to zero when it turns attractive (criterion ``force``).
                       With ``en`` and ``vn`` (Yade >= 2024.02a) the [3/6] Pade approximant of
                       Mueller and Poeschel 2011 (``restitutionCoefficient``, c61292558/yade4deepin,
                       excerpt only: no line number) is inverted: the viscoelastic law, ``force``.
MercuryDPM             ``Kernel/Species/NormalForceSpecies/HertzianViscoelasticNormalSpecies.cc``
                       (kuwt/MercuryDPM_fork @ fb0ebf1d, the source build run here):
                       ``setEffectiveElasticModulusAndRestitutionCoefficient``, lines 109-134,
                       ``dissipation = sqrt(5 ln^2 e / (ln^2 e + pi^2))``;
                       ``Kernel/Interactions/NormalForceInteractions/HertzianViscoelasticInteraction.cc``
                       ``computeNormalForce``: ``k_n = 4/3 E sqrt(R delta)``,
                       ``F = k_n delta - dissipation sqrt(m k_n) v_n``, not clipped (``xi``).
                       ``HertzianBSHPViscoelastic``: ``F = max(0, k_n delta + 3/2 A k_n v)`` (the
                       viscoelastic law, ``force``); its eps conversion is refused in the source
                       (``setEffectiveElasticModulusAndRestitutionCoefficient`` logs an error).
=====================  ==========================================================================

Why the code's parameter is u: Hertz with ``eta = damp sqrt(m k_n(delta))`` and
``k_n = K sqrt(delta)`` gives per unit mass ``xi'' + (K/m) xi^(3/2) + damp sqrt(K/m)
xi^(1/4) xi' = 0``: the Tsuji member with ``u = c/sqrt(k) = damp``; likewise
Yade's ``alpha / sqrt(kno) = -sqrt 5 ln e / sqrt(...)`` and MercuryDPM's
``dissipation``.  Hooke with ``eta = damp sqrt(m k)`` is the linear member with
``u = damp``.  The log formula is exact for the linear spring with criterion
``xi`` (``eps = exp(-pi u / sqrt(4 - u^2))``) and is used for the Hertz law with the
factor ``sqrt 5 / 2``: that is where the codes' eps differs from the target.

Thornton et al. (2013) give fitted coefficients for the Tsuji law; the paper and
code using them were not found in the search index, so they are not audited.

Examples
--------
>>> row = audit_row(CONVERSIONS[0], 0.5)
>>> row["code"], round(row["eps_produced"], 12)   # hooke + coeff_restitution is exact
('LAMMPS', 0.5)
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass

import mpmath
import numpy as np

from ..arbiter.integration import collide
from ..checks import InputError, interval
from ..codegen import default_module, model_module
from ..model import MODELS
from ..progress import bar
from ..stages.coefficients import expansion
from .calibration import solve_u
from .runners import measure, version

__all__ = ["FINDINGS", "Conversion", "CONVERSIONS", "TARGETS", "eps_of_u", "exact_u", "audit_row", "audit_table",
           "thornton_input", "KRATOS_E_RANGE",
           "code_comparison", "input_for", "marshall_tsuji", "thornton_betan", "YADE_PADE_3_6", "pade_of_series", "rational_in_sqrt_u",
           "pade_anchors", "audit", "AUDIT_TARGETS", "AUDIT_RUN"]

#: Target restitution coefficients of the audit table.
TARGETS = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95)


def _log_linear(e):
    L = math.log(e)
    return -2 * L / math.sqrt(math.pi**2 + L * L)


def _log_hertz(e):
    L = math.log(e)
    return -math.sqrt(5.0) * L / math.sqrt(math.pi**2 + L * L)


def marshall_tsuji(e):
    """LAMMPS ``damping tsuji``: Marshall (2009) eq. 53, times sqrt 2 (gran_sub_mod_damping.cpp lines 143-148).

    Examples
    --------
    >>> round(marshall_tsuji(0.5), 6)
    0.48188
    """
    p = 1.2728 - 4.2783 * e + 11.087 * e**2 - 22.348 * e**3 + 27.467 * e**4 - 18.022 * e**5 + 4.8218 * e**6
    return p * math.sqrt(2.0)


#: Thornton et al. (2013) Table 2, the fit Yade's constant-restitution en uses (h_1 .. h_10)
_THORNTON_H = (-6.918798, -16.41105, 146.8049, -796.4559, 2928.711, -7206.864, 11494.29, -11342.18, 6276.757,
               -1489.915)


def thornton_betan(e):
    """Yade's ``betan`` for a constant restitution ``en = e``: Thornton et al. (2013) eqs. (B6), (B7).

    As in ``pkg/dem/HertzMindlin.cpp``, ``Ip2_FrictMat_FrictMat_MindlinPhys::go``, branch "constant coefficient of
    restitution" (read in the copy c61292558/yade4deepin @d99fdd05); the installed Yade 2023.02a prints the same
    ``betan`` to every digit (``tests/applications/test_dem_codes.py``).  The normal damping is then ``betan`` times the
    critical ``2 sqrt(m_eff k_n)`` with the tangent stiffness ``k_n = (3/2) k xi^(1/2)``: the Tsuji law with
    ``u = sqrt(6) betan``, and the force is clipped at zero (criterion force).

    Examples
    --------
    >>> round(thornton_betan(0.5), 10)
    0.2330248577
    """
    if e >= 1:
        return 0.0
    alpha = 0.0
    for h in reversed(_THORNTON_H):
        alpha = alpha * e + h
    alpha *= e
    return math.sqrt(1.0 / (1.0 - (1.0 + e) ** 2 * math.exp(alpha)) - 1.0)


def _yade_thornton(e):
    return math.sqrt(6.0) * thornton_betan(e)


def thornton_input(u, e_max=0.9999):
    """The restitution input ``e <= e_max`` whose Thornton ``betan`` gives the Tsuji law's ``u = sqrt(6) betan``
    (on the branch where ``betan`` decreases), or None where ``u`` is below what ``e_max`` gives.

    Yade 2023.02a takes ``en`` up to 1 (``e_max`` 0.9999 here); Kratos DEM 10.4.4 sets the damping to zero above
    ``e = 0.999`` (``KratosMultiphysics/DEMApplication/sphere_strategy.py``, ``GammaForHertzThornton``).

    Examples
    --------
    >>> e = thornton_input(math.sqrt(6.0) * thornton_betan(0.5))
    >>> round(e, 9)
    0.5
    >>> thornton_input(1e-9, e_max=0.999) is None
    True
    """
    lo, hi = 1e-6, e_max
    if math.sqrt(6.0) * thornton_betan(hi) > u:
        return None
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if math.sqrt(6.0) * thornton_betan(mid) > u:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


#: Kratos DEM 10.4.4 clamps the input of its conversions to [0.001, 0.999], 0.999 and above giving no damping
#: (``KratosMultiphysics/DEMApplication/sphere_strategy.py``: ``GammaForHertzThornton``, ``RootByBisection``).
KRATOS_E_RANGE = (0.001, 0.999)


def _kratos_hertz(e):
    # DEM_D_Hertz_viscous_Coulomb: damping 2 gamma sqrt(m_eff k_n) with the tangent k_n = 2 E_eff sqrt(R_eff xi)
    # (custom_constitutive/DEM_D_Hertz_viscous_Coulomb_CL.cpp), gamma Thornton's fit of e: u = sqrt(6) gamma
    if e > KRATOS_E_RANGE[1]:
        return 0.0
    return math.sqrt(6.0) * thornton_betan(max(e, KRATOS_E_RANGE[0]))


def _yade_pade(e):
    # Yade en + vn: v* with [3/6](v*) = e (Mueller and Poeschel 2011), u = v*^2
    # bisection to the last bit, on plain floats (numpy's polyval costs microseconds a scalar; audits ask thousands)
    num, den = YADE_PADE_3_6

    def horner(c, x):
        acc = 0.0
        for coefficient in reversed(c):
            acc = acc * x + coefficient
        return acc

    lo, hi = 0.0, 4.0
    while True:
        mid = 0.5 * (lo + hi)
        if not lo < mid < hi:
            return mid
        s = math.sqrt(mid)
        if horner(num, s) / horner(den, s) > e:
            lo = mid
        else:
            hi = mid


@dataclass(frozen=True)
class Conversion:
    """A code's conversion from a target eps to its damping, and what it simulates.

    ``formula(e)`` returns the scaled parameter u of ``model`` that the code ends
    up with (None: the code takes the damping as given, no conversion).
    """
    code: str
    setting: str
    model: str
    criterion: str
    formula: object
    source: str
    #: the release the row holds for, as the code names it; rows of an installed release are run by ``audit``
    version: str = ""
    #: the input for the code, ``snippet(e)`` with the code's own conversion at input ``e`` (None: not run here)
    snippet: object = None
    #: the smallest input the code accepts, exclusive (0: any e > 0); LIGGGHTS-PUBLIC 3.8.0 refuses
    #: coefficientRestitution <= 0.05 (src/global_properties.cpp:488, run here)
    e_min: float = 0.0

    @property
    def law(self):
        """The :class:`~derivation.model.Model` it simulates (its registry entry's, by the name :attr:`model`)."""
        return MODELS[self.model]


def _marshall_tsuji_2025(e):
    # LAMMPS 22 Jul 2025: damping tsuji without the sqrt 2 of later sources (measured in the installed release)
    return marshall_tsuji(e) / math.sqrt(2.0)


#: The material of the audit's runs: steel spheres of 1 cm at 1 m/s (eps of these laws does not depend on them).
AUDIT_RUN = {"g": 1.0, "radius": 0.01, "density": 7800.0, "young": 2e11, "poisson": 0.3, "k_linear": 1e7}


def _lammps_input(pair_coeff, extra=""):
    def snippet(e):
        return "\n".join(["units si", "atom_style sphere", "comm_modify vel yes", "# ... box and atoms ...",
                          "pair_style granular", "pair_coeff * * " + pair_coeff.format(e=e, **AUDIT_RUN) + extra,
                          "timestep 5e-8"])
    return snippet


def _liggghts_input(model, limit):
    def snippet(e):
        lines = ["atom_style granular", "atom_modify map array", "communicate single vel yes", "newton off", "units si",
                 "hard_particles yes", "# ... box and atoms ...", "neighbor 0.001 bin", "neigh_modify delay 0",
                 f"fix m1 all property/global youngsModulus peratomtype {AUDIT_RUN['young']!r}",
                 f"fix m2 all property/global poissonsRatio peratomtype {AUDIT_RUN['poisson']!r}",
                 f"fix m3 all property/global coefficientRestitution peratomtypepair 1 {e!r}",
                 "fix m4 all property/global coefficientFriction peratomtypepair 1 0.0"]
        if model == "hooke":
            lines.append("fix m5 all property/global characteristicVelocity scalar 1.0")
        lines += [f"pair_style gran model {model} tangential history" + (" limitForce on" if limit else ""),
                  "pair_coeff * *", "timestep 5e-8"]
        return "\n".join(lines)
    return snippet


def _kratos_input(e):
    # the audit's Kratos input: one material, its COEFFICIENT_OF_RESTITUTION converted by Kratos itself
    relation = {"COEFFICIENT_OF_RESTITUTION": e, "STATIC_FRICTION": 0.0, "DYNAMIC_FRICTION": 0.0,
                "FRICTION_DECAY": 500.0, "ROLLING_FRICTION": 0.0, "ROLLING_FRICTION_WITH_WALLS": 0.0,
                "DEM_DISCONTINUUM_CONSTITUTIVE_LAW_NAME": "DEM_D_Hertz_viscous_Coulomb"}
    doc = {"...": "...", "MaterialsDEM.json": {
        "materials": [{"material_name": "type1", "material_id": 1, "Variables": {
            "PARTICLE_DENSITY": AUDIT_RUN["density"], "YOUNG_MODULUS": AUDIT_RUN["young"],
            "POISSON_RATIO": AUDIT_RUN["poisson"]}}],
        "material_relations": [{"material_names_list": ["type1", "type1"], "material_ids_list": [1, 1],
                                "Variables": relation}]},
        "ProjectParameters.json": {"MaxTimeStep": 5e-9, "NeighbourSearchFrequency": 1}}
    return json.dumps(doc)


def _yade_input(e):
    return "\n".join([f"mat1 = O.materials.append(FrictMat(young={AUDIT_RUN['young']!r}, poisson={AUDIT_RUN['poisson']!r}, "
                      f"density={AUDIT_RUN['density']!r}, frictionAngle=0.0))", "geoms = [Ig2_Sphere_Sphere_ScGeom()]",
                      f"ip2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=MatchMaker(algo='val', val={e!r}))",
                      "law = Law2_ScGeom_MindlinPhys_Mindlin()", "# ... bodies ...", "O.dt = 5e-8"])


def _mercurydpm_input(e):
    # the audit's MercuryDPM input: a whole driver file, HertzianViscoelasticSpecies converting e itself
    e_eff = AUDIT_RUN["young"] / (2 * (1 - AUDIT_RUN["poisson"] ** 2))
    return "\n".join([
        '#include "Mercury3D.h"', '#include "Particles/SphericalParticle.h"',
        '#include "Species/HertzianViscoelasticSpecies.h"', "", "class Audit : public Mercury3D", "{", "public:",
        "    void setupInitialConditions() override", "    {",
        "        auto s = speciesHandler.copyAndAddObject(HertzianViscoelasticSpecies());",
        f"        s->setDensity({AUDIT_RUN['density']!r});",
        f"        s->setEffectiveElasticModulusAndRestitutionCoefficient({e_eff!r}, {e!r});",
        "        setTimeStep(5e-8);", "        // ... the bodies ...", "    }", "};", "",
        "int main()", "{", "    Audit problem;", "    problem.solve();", "    return 0;", "}"])


#: The MercuryDPM source the audit rows hold for (a source build: no release or package)
_MERCURYDPM = "revision fb0ebf1d"
_LAMMPS_25 = "22 Jul 2025"
_LAMMPS_26 = "source @07b704ca (2026)"
_HERTZ = "hertz/material {young!r} {e!r} {poisson!r} tangential linear_nohistory 0.0 0.0 damping "
_HOOKE = "hooke {k_linear!r} {e!r} tangential linear_nohistory 0.0 0.0 damping "

CONVERSIONS = (
    Conversion("LAMMPS", "hooke + damping coeff_restitution", "linear", "xi", _log_linear,
               "src/GRANULAR/gran_sub_mod_damping.cpp:179", _LAMMPS_25, _lammps_input(_HOOKE + "coeff_restitution")),
    Conversion("LAMMPS", "hooke + coeff_restitution + limit_damping", "linear", "force", _log_linear,
               "src/GRANULAR/gran_sub_mod_damping.cpp:179; limit_damping clips the force", _LAMMPS_25,
               _lammps_input(_HOOKE + "coeff_restitution", " limit_damping")),
    Conversion("LAMMPS", "hertz + damping coeff_restitution", "tsuji", "xi", _log_hertz,
               "src/GRANULAR/gran_sub_mod_damping.cpp:175-183", _LAMMPS_25,
               _lammps_input(_HERTZ + "coeff_restitution")),
    Conversion("LAMMPS", "hertz + coeff_restitution + limit_damping", "tsuji", "force", _log_hertz,
               "src/GRANULAR/gran_sub_mod_damping.cpp:175-183; limit_damping clips the force", _LAMMPS_25,
               _lammps_input(_HERTZ + "coeff_restitution", " limit_damping")),
    Conversion("LAMMPS", "hertz + damping tsuji", "tsuji", "xi", _marshall_tsuji_2025,
               "Marshall (2009) eq. 53 without sqrt 2: measured in the installed release", _LAMMPS_25,
               _lammps_input(_HERTZ + "tsuji")),
    Conversion("LAMMPS", "hooke + damping tsuji", "linear", "xi", _marshall_tsuji_2025,
               "Marshall (2009) eq. 53 without sqrt 2: measured in the installed release", _LAMMPS_25,
               _lammps_input(_HOOKE + "tsuji")),
    Conversion("LAMMPS", "hertz + damping tsuji", "tsuji", "xi", marshall_tsuji,
               "src/GRANULAR/gran_sub_mod_damping.cpp:143-148", _LAMMPS_26),
    Conversion("LAMMPS", "hooke + damping tsuji", "linear", "xi", marshall_tsuji,
               "src/GRANULAR/gran_sub_mod_damping.cpp:143-148", _LAMMPS_26),
    Conversion("LAMMPS", "hertz + damping viscoelastic", "viscoelastic", "xi", None,
               "gran_sub_mod_damping_kernel.h:54-59 (damp m_eff a: no conversion)", _LAMMPS_25),
    Conversion("LIGGGHTS", "gran model hertz (limitForce off)", "tsuji", "xi", _log_hertz,
               "the Tsuji law with u = sqrt(5) |ln e| / sqrt(ln^2 e + pi^2): measured", "LIGGGHTS-PUBLIC 3.8.0",
               _liggghts_input("hertz", False), 0.05),
    Conversion("LIGGGHTS", "gran model hertz limitForce on", "tsuji", "force", _log_hertz,
               "the same damping, the normal force clipped at zero: measured", "LIGGGHTS-PUBLIC 3.8.0",
               _liggghts_input("hertz", True), 0.05),
    Conversion("LIGGGHTS", "gran model hooke (limitForce off)", "linear", "xi", _log_linear,
               "the linear spring with the log formula: measured", "LIGGGHTS-PUBLIC 3.8.0",
               _liggghts_input("hooke", False), 0.05),
    Conversion("LIGGGHTS", "gran model hooke limitForce on", "linear", "force", _log_linear,
               "the linear spring, the normal force clipped at zero: measured", "LIGGGHTS-PUBLIC 3.8.0",
               _liggghts_input("hooke", True), 0.05),
    Conversion("Yade", "HertzMindlin en (no clip, yade-mpi)", "tsuji", "xi", _log_hertz,
               "pkg/dem/HertzMindlin.cpp:89 (bchareyre/yade-mpi)", "source, before 2013"),
    Conversion("Yade", "HertzMindlin en (force clipped at zero)", "tsuji", "force", _log_hertz,
               "SudoDEM3D/pkg/dem/HertzMindlin.cpp (SudoDEM copy of Yade's file)", "source, 1.00 to 2022.01a"),
    Conversion("Yade", "HertzMindlin en (Thornton 2013 fit, force clipped)", "tsuji", "force", _yade_thornton,
               "pkg/dem/HertzMindlin.cpp Ip2_FrictMat_FrictMat_MindlinPhys::go, constant-restitution branch "
               "(c61292558/yade4deepin @d99fdd05; the installed 2023.02a gives the same betan)", "2023.02a",
               _yade_input),
    Conversion("Yade", "HertzMindlin en + vn (Pade [3/6])", "viscoelastic", "force", _yade_pade,
               "pkg/dem/HertzMindlin.cpp restitutionCoefficient (c61292558/yade4deepin, excerpt)",
               "source, 2024.02a on"),
    Conversion("Kratos", "DEM_D_Hertz_viscous_Coulomb (Thornton 2013 fit, force clipped)", "tsuji", "force",
               _kratos_hertz, "KratosMultiphysics/DEMApplication/sphere_strategy.py:617-637 GammaForHertzThornton, "
               ":814-850 ModifySubProperties (installed 10.4.4); custom_constitutive/DEM_D_Hertz_viscous_Coulomb_CL.cpp",
               "10.4.4", _kratos_input),
    Conversion("MercuryDPM", "HertzianViscoelastic", "tsuji", "xi", _log_hertz,
               "Kernel/Species/NormalForceSpecies/HertzianViscoelasticNormalSpecies.cc:109-134; "
               "Interactions/NormalForceInteractions/HertzianViscoelasticInteraction.cc:117-131, not clipped "
               "(kuwt/MercuryDPM_fork @fb0ebf1d)", _MERCURYDPM, _mercurydpm_input),
    Conversion("MercuryDPM", "HertzianBSHPViscoelastic", "viscoelastic", "force", None,
               "HertzianBSHPViscoelasticNormalSpecies.cc:73-78 (a conversion of e refused), "
               "HertzianBSHPViscoelasticInteraction.cc:131 (force clipped) (kuwt/MercuryDPM_fork @fb0ebf1d)",
               _MERCURYDPM),
)


#: Inconsistencies found by the audit: where, what, the corrected statement, and the computation that shows it.
FINDINGS = (
    {"where": "LAMMPS coeff_restitution, Yade HertzMindlin en, MercuryDPM HertzianViscoelastic (sqrt 5 log formula)",
     "what": "exact only when the contact ends at xi = 0; with the attractive force clipped (LAMMPS limit_damping, "
             "later Yade) the rebound is faster",
     "corrected": "target 0.5 gives 0.5503, target 0.1 gives 0.2527; eps below about 0.2 is out of reach; the input "
                  "that gives the target is audit_row(...)['input_for_target'] (0.4363 for 0.5)",
     "computation": "tests/applications/test_conversions.py::test_lammps_hertz_coeff_restitution_in_physical_units"},
    {"where": "LAMMPS damping tsuji with the hooke normal model (gran_sub_mod_damping.cpp:143-148)",
     "what": "Tsuji's alpha(e) belongs to the Hertz law; with hooke the same damp gives the linear spring",
     "corrected": "eps = exp(-pi u / sqrt(4 - u^2)) with u = sqrt 2 poly(e): 0.4584 for a target of 0.5, 0.0624 for "
                  "0.1; coeff_restitution is exact with hooke",
     "computation": "tests/applications/test_conversions.py::test_lammps_tsuji_polynomial_with_hooke_is_off"},
    {"where": "CONVENTIONS.md, 'Two ways a collision ends': MercuryDPM simulates the force criterion",
     "what": "in the MercuryDPM source read here HertzianViscoelasticInteraction::computeNormalForce does not clip "
             "the normal force (criterion xi); HertzianBSHPViscoelasticInteraction clips it (max(0, F): force)",
     "corrected": "MercuryDPM: HertzianViscoelastic ends at xi = 0, HertzianBSHPViscoelastic when the force vanishes",
     "computation": "source reading (kuwt/MercuryDPM_fork); the audit table uses the criterion each source implies"},
    {"where": "Yade HertzMindlin, Law2_ScGeom_MindlinPhys_Mindlin::go",
     "what": "the end of contact depends on the version: bchareyre/yade-mpi adds the viscous force unclipped (xi), "
             "the later copy (SudoDEM) sets an attractive normal force to zero (force)",
     "corrected": "both rows are in the audit table; with en and the clip the eps produced is 0.5503 for 0.5",
     "computation": "source reading; audit_table()"},
    {"where": "Kratos DEM 10.4.4, DEM_D_Hertz_viscous_Coulomb's COEFFICIENT_OF_RESTITUTION (sphere_strategy.py, "
              "GammaForHertzThornton)",
     "what": "the e given is not the eps produced: Kratos's gamma(e) is Thornton et al.'s fit, and the law it damps "
             "(the Tsuji law, force clipped, u = sqrt(6) gamma) gives 0.89992 for e = 0.9; above e = 0.999 there is "
             "no damping at all",
     "corrected": "the input e whose gamma gives the target (derivation calibrate --for kratos: 0.499989 for 0.5)",
     "computation": "tests/applications/test_dem_codes.py::test_kratos_gives_what_the_audit_predicts"},
    {"where": "Kratos DEM 10.4.4, ProjectParameters NeighbourSearchFrequency (default 50)",
     "what": "a contact is found at the next neighbour search only: the bodies move into each other unresisted for up "
             "to 50 steps, and eps comes out too high (a sphere on a wall: 0.5104 for a target of 0.5 at 1,900 steps "
             "per collision; two spheres, e = 0.9: 0.90015 where the law gives 0.89992)",
     "corrected": "NeighbourSearchFrequency 1, printed in every Kratos snippet (0.49995 there)",
     "computation": "tests/applications/test_dem_codes.py::test_kratos_wall_contacts_need_a_search_every_step"},
)


def eps_of_u(model, u, criterion):
    """The exact eps of a member at scaled parameter u: shipped certified module, else direct integration.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> round(eps_of_u(model_from("linear"), 0.5, "xi"), 12) == round(math.exp(-0.5 * math.pi / math.sqrt(4 - 0.25)), 12)
    True
    """
    m = model_module(model)
    if m is not None and u <= m.RANGES[criterion]:
        return float(m.epsilon_u(u, criterion))
    return collide(1.0, model.damping_for(u, 1.0, 1.0), 1.0, criterion=criterion, model=model)[0]


def exact_u(model, eps, criterion):
    """The scaled parameter that gives ``eps`` exactly (bisection on :func:`eps_of_u`).

    Examples
    --------
    >>> from derivation.model import model_from
    >>> round(exact_u(model_from("linear"), 0.5, "xi"), 12) == round(_log_linear(0.5), 12)
    True
    """
    hi = 0.25
    while eps_of_u(model, hi, criterion) > eps:
        hi *= 2  # eps falls to 0 at a critical damping (criterion xi), or as a power of u
        if hi > _U_CAP:
            raise InputError(f"eps = {eps} is out of reach for the model {model.name} with the criterion {criterion}: the "
                             f"lowest eps it reaches (u <= {_U_CAP:g}) is {eps_of_u(model, _U_CAP, criterion):.4g}", name="eps")
    return solve_u(lambda x: eps_of_u(model, x, criterion), eps, hi)


#: Largest u searched by :func:`exact_u` (the modules cover every u; the arbiter integrates up to 1000).
_U_CAP = 1e6


def input_for(conversion, u_exact):
    """The target to give the code's own formula so that it ends up at ``u_exact`` (bisection; formula decreasing)."""
    return _input_for(conversion, u_exact)


def _input_for(conversion, u_exact):
    # the target to give the code's own formula so that it ends up at u_exact (bisection in e; formula
    # decreasing); a u beyond the formula's largest (at e -> 0) is refused with the lowest eps the setting reaches
    # the smallest input the code takes: its own bound (LIGGGHTS: above 0.05), else the smallest its formula
    # evaluates (Thornton's fit: not 0)
    for e_min in (conversion.e_min or 1e-300, 1e-12, 1e-6):
        try:
            u_sup = conversion.formula(e_min)
            break
        except (ArithmeticError, ValueError):
            continue
    if not u_exact < u_sup:
        lowest = eps_of_u(conversion.law, u_sup, conversion.criterion)
        where = f"e = {e_min:g}, its smallest input" if conversion.e_min else "e -> 0"
        raise InputError(f"eps: {conversion.code} {conversion.setting} ({conversion.version}) reaches eps > "
                         f"{lowest:.5f} only (its damping at {where}, u = {u_sup:.6g}; this target needs u = "
                         f"{u_exact:.6g})", name="eps")
    lo, hi = e_min, 1.0
    for _ in range(1100):  # to the last bit of any e >= 1e-300
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        if conversion.formula(mid) > u_exact:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def audit_row(conversion, target):
    """One cell of the audit: the code's u, the eps it produces, the exact u and the input that would give target."""
    try:
        u_exact = exact_u(conversion.law, target, conversion.criterion)
    except InputError:  # a member without a module, beyond the integrated u
        u_exact = None
    row = {"code": conversion.code, "setting": conversion.setting, "model": conversion.model,
           "criterion": conversion.criterion, "target": target, "u_exact": u_exact, "source": conversion.source,
           "version": conversion.version}
    if conversion.formula is None:
        row.update(u_code=None, eps_produced=None, input_for_target=None)
        return row
    u_code = conversion.formula(target)
    try:  # None where the code's own formula cannot reach the target (the force clipped: eps >= e^-2)
        wanted = None if u_exact is None else _input_for(conversion, u_exact)
    except InputError:
        wanted = None
    row.update(u_code=u_code, eps_produced=eps_of_u(conversion.law, u_code, conversion.criterion),
               input_for_target=wanted)
    return row


def audit_table(targets=TARGETS, conversions=CONVERSIONS):
    """Rows of :func:`audit_row` for every conversion and target."""
    return [audit_row(c, t) for c in conversions for t in targets]


def code_comparison(code, model, eps, criterion):
    """``calibrate --for CODE --model M``: the exact u and what the code's own formulas set, for one target.

    Returns
    -------
    dict
        ``code`` (the code's name), ``model``, ``criterion``, ``eps``, ``u_exact`` (None where no damping
        reaches the target with this end of contact) and ``rows`` (:func:`audit_row` of each of the code's
        conversions for the model).
    """
    name = {"lammps": "LAMMPS", "yade": "Yade", "mercurydpm": "MercuryDPM"}[code]
    matching = [c for c in CONVERSIONS if c.code == name and c.model == model.name]
    try:
        u_exact = exact_u(model, eps, criterion)
    except InputError:
        u_exact = None
    return {"code": name, "model": model, "criterion": criterion, "eps": eps, "u_exact": u_exact,
            "rows": [audit_row(c, eps) for c in matching]}


#: Yade's [3/6] Pade approximant of the restitution function of v* = u^(1/2) (Mueller and Poeschel 2011),
#: as printed in Yade's pkg/dem/HertzMindlin.cpp, function restitutionCoefficient (coefficients of v*^0, v*^1, ...)
YADE_PADE_3_6 = ((1.0, 1.07232, 0.574198, 0.141552), (1.0, 1.07232, 1.72765, 1.37842, 1.19449, 0.467273, 0.235585))


def pade_of_series(L, M, digits=20):
    """The ``[L/M]`` Padé approximant in ``v* = u^(1/2)`` of the exact force-criterion series of eps.

    Returns ``(numerator, denominator)`` coefficient tuples (lowest power first), floats.

    Examples
    --------
    Our [3/6] reproduces the coefficients Yade prints (6 digits) -- two routes to one function:

    >>> num, den = pade_of_series(3, 6)
    >>> [round(c, 5) for c in num], [round(c, 5) for c in den]
    ([1.0, 1.07232, 0.5742, 0.14155], [1.0, 1.07232, 1.72765, 1.37842, 1.19449, 0.46727, 0.23559])
    """
    n = L + M
    r = expansion((n + 1) // 2 + 1, digits, "force")
    with mpmath.workdps(digits + 5):
        c = [mpmath.mpf(0)] * (n + 1)
        c[0] = mpmath.mpf(1)
        for p, v in r.eps_terms.items():
            if 2 * p <= n:
                c[int(2 * p)] = v
        p, q = mpmath.pade(c, L, M)
    return tuple(float(x) for x in p), tuple(float(x) for x in q)


def rational_in_sqrt_u(coefficients, u):
    """Evaluate ``num(v*)/den(v*)`` at ``v* = u^(1/2)`` (coefficients lowest power first)."""
    num, den = coefficients
    s = np.sqrt(np.asarray(u, dtype=float))
    return np.polyval(num[::-1], s) / np.polyval(den[::-1], s)


def pade_anchors(u_max=4.0, points=4001, ranges=(0.1, 0.5, 1.0, 2.0, 4.0)):
    """Errors of the [3/6] (Yade's coefficients) and [1/4] Padé approximants against the exact eps (force criterion).

    The exact eps is the shipped module's (certified to 1.3e-13 for u <= 4). The [1/4] is built here from
    the exact series and rounded to 6 digits as the published approximants are.

    Returns
    -------
    dict
        ``{name: {"coefficients": ..., "max_abs": {u_max: ...}, "max_rel": {u_max: ...}}}``.
    """
    m = default_module()
    u = np.linspace(0.0, u_max, points)
    exact = m.epsilon_u(u, "force")
    p14 = tuple(tuple(float(f"{c:.6g}") for c in part) for part in pade_of_series(1, 4))
    out = {}
    for name, coeffs, source in (("[3/6]", YADE_PADE_3_6, "Yade pkg/dem/HertzMindlin.cpp (Mueller and Poeschel 2011)"),
                                 ("[1/4]", p14, "built from the exact series, rounded to 6 digits")):
        err = rational_in_sqrt_u(coeffs, u) - exact
        out[name] = {"coefficients": coeffs, "source": source,
                     "max_abs": {r: float(np.max(np.abs(err[u <= r]))) for r in ranges if r <= u_max},
                     "max_rel": {r: float(np.max(np.abs(err[u <= r] / exact[u <= r]))) for r in ranges if r <= u_max}}
    return out


#: Targets of ``derivation audit`` by default.
AUDIT_TARGETS = (0.1, 0.5, 0.9)


def audit(code=None, targets=AUDIT_TARGETS, run=False):
    """Every conversion row: what the project predicts the code gives for each target, and with ``run`` what the
    installed code gives (rows of the installed releases only; ``measured`` is None for the others).

    The prediction is the exact eps of the law the code simulates at the u its own conversion sets
    (:func:`eps_of_u`); the measurement runs the code's own conversion at input ``e = target`` in one head-on
    collision (:func:`derivation.applications.runners.measure`, steel spheres of 1 cm at 1 m/s, about 1,000 steps
    per collision).

    Returns
    -------
    list of dict
        ``code``, ``version``, ``setting``, ``law``, ``criterion``, ``target``, ``predicted``, ``measured``, ``source``.
    """
    codes = sorted({c.code for c in CONVERSIONS})
    if code is not None and code.lower() not in [c.lower() for c in codes]:
        raise InputError(f"code must be one of {', '.join(c.lower() for c in codes)}, got {code!r}", name="code")
    installed = {}
    rows = []
    for c in bar(CONVERSIONS, desc="running the codes" if run else "audit"):  # a bar on a terminal only
        if code is not None and c.code.lower() != code.lower():
            continue
        name = c.code.lower()
        if run and c.snippet is not None and name not in installed:
            installed[name] = version(name)
        for t in targets:
            t = interval(t, "targets", 0, 1, lo_open=True)
            try:
                predicted = None if c.formula is None else eps_of_u(c.law, c.formula(t), c.criterion)
            except InputError:  # no end of contact at that damping (the linear spring beyond u = 2)
                predicted = None
            measured = None
            if run and c.snippet is not None and installed.get(name) == c.version:
                measured = measure(name, c.snippet(t), AUDIT_RUN["g"], [AUDIT_RUN["radius"]], [AUDIT_RUN["density"]],
                                   phase=0.37)["eps"]
            rows.append({"code": name, "version": c.version, "setting": c.setting, "law": c.model,
                         "criterion": c.criterion, "target": t, "predicted": predicted, "measured": measured,
                         "source": c.source})
    return rows
