r"""Parameters for DEM codes that implement the viscoelastic Hertz law.

This model's force on each sphere, ``F = m_eff rho (xi^(3/2) + (3/2) A sqrt(xi) xi')``
with ``m_eff rho = (4/3) E_eff sqrt(R_eff)`` (:mod:`derivation.applications.materials`),
is written in the form each code documents:

* **LAMMPS**, ``pair_style granular`` with normal model ``hertz/material E eta_n0 nu``
  and ``damping viscoelastic`` (doc/src/pair_granular.rst): elastic force
  ``(4/3) E_eff R^(1/2) delta^(3/2)`` with ``E_eff`` mixed from ``E`` and ``nu`` as in
  :func:`derivation.applications.materials.effective_modulus`, damping force
  ``eta_n0 m_eff a delta'`` with contact radius ``a = sqrt(R delta)``.  Equal
  forces need ``eta_n0 = (3/2) A rho / sqrt(R_eff) = 2 A E_eff / m_eff``, in
  1/(time distance).  ``eta_n0`` depends on ``m_eff``: one value per pair of
  atom types, exact for spheres of one size per type.  LAMMPS lets the
  normal force become attractive at the end of the contact unless
  ``limit_damping`` is given, which is this model's criterion (contact ends
  at ``delta = 0``); do not add ``limit_damping``.
* **MercuryDPM**, ``HertzianBSHPViscoelasticNormalSpecies``
  (Kernel/Interactions/NormalForceInteractions/HertzianBSHPViscoelasticInteraction.cc):
  ``k = (4/3) E* sqrt(R* delta)``, ``F = max(0, k delta + (3/2) A k delta')``,
  i.e. the same law with ``E* = E_eff`` and dissipation ``A``, except that the
  force is clipped at zero: the particles separate when the force vanishes,
  before ``delta = 0`` (delayed recovery).  That changes eps at second order in
  u, so :func:`mercurydpm` calibrates A for the clipped law by direct
  integration (:func:`derivation.arbiter.integration.collide` with
  ``clip_attraction=True``); the A it prints differs from this model's A.

* **Yade**, ``Ip2_FrictMat_FrictMat_MindlinPhys`` with ``en`` and ``vn`` and
  ``Law2_ScGeom_MindlinPhys_Mindlin`` (pkg/dem/HertzMindlin.cpp): normal force
  ``kno delta^(3/2) + cn delta'`` with ``kno = (4/3) E_eff sqrt(R)``,
  ``cn = (2/3) beta (kno/m_eff)^(-2/5) (3/2) kno sqrt(delta)``, so
  ``(3/2) A = beta rho^(-2/5)`` with ``rho = kno / m_eff``: ``beta = (3/2) A rho^(2/5)``.
  Yade sets ``beta = v*^2 vn^(-1/5)`` where ``v*`` solves ``R(v*) = en`` for its
  Padé fit ``R`` of the restitution function (Müller and Pöschel 2011), and it
  clips the normal force at zero like MercuryDPM.  :func:`yade` therefore
  calibrates A for the clipped law and prints the ``en`` for which Yade's own
  inversion returns exactly that A (``en = R(sqrt(u))``, ``u = beta vn^(1/5)``), with
  ``vn = g``: pasted into Yade it gives this collision, not the small error of
  the Padé fit.  Without ``vn`` Yade uses a constant restitution (Thornton's
  fit): a different law, not offered here.
"""

from __future__ import annotations

from ..arbiter.integration import check_physical, collide
from .calibration import calibrate
from .materials import effective_modulus, rho_from_spheres, sphere_mass

__all__ = ["lammps", "mercurydpm", "yade", "yade_restitution", "calibrate_clipped", "CODES"]


def _pair(Y, nu, radius, density):
    m = sphere_mass(radius, density)
    R_eff, m_eff = radius / 2, m / 2
    E_eff = effective_modulus(Y, nu)
    return m, R_eff, m_eff, E_eff, rho_from_spheres(Y, nu, radius, m, radius, m)


def lammps(eps, g, Y, nu, radius, density, velocities=()):
    """LAMMPS ``pair_style granular`` parameters for two identical spheres.

    Returns
    -------
    dict
        ``A``, ``rho``, ``eta_n0`` and the ``snippet`` to paste (SI units).

    Examples
    --------
    >>> p = lammps(0.9, 1.0, 2.1e11, 0.3, 0.01, 7800)
    >>> print(p["snippet"].splitlines()[-2])  # doctest: +ELLIPSIS
    pair_coeff * * hertz/material 210000000000.0 ... 0.3 tangential linear_nohistory 1.0 0.0 damping viscoelastic
    """
    m, R_eff, m_eff, E_eff, rho = _pair(Y, nu, radius, density)
    cal = calibrate(eps, g, rho, velocities)
    A = cal["A"]
    eta = 2 * A * E_eff / m_eff
    tmin = min([cal["collision_time"]] + [p["collision_time"] for p in cal["predictions"]])
    snippet = "\n".join([
        f"# derivation calibrate: eps = {eps} at g = {g} m/s; Y = {Y}, nu = {nu}, R = {radius} m, density = {density}",
        f"# dissipative constant A = {A!r} s, rho = {rho!r}; eta_n0 = 2 A E_eff / m_eff (identical spheres, m_eff = m/2)",
        f"# shortest collision at the velocities given: {tmin:.4e} s -> timestep at most about {tmin / 50:.2e} s",
        "# keep the default (no limit_damping): the contact then ends at zero overlap, as in this model,",
        "# and the law is this model's at every impact velocity (eps(g) as derivation predicts)",
        "units si",
        "pair_style granular",
        f"pair_coeff * * hertz/material {Y!r} {eta!r} {nu!r} tangential linear_nohistory 1.0 0.0 damping viscoelastic",
        f"timestep {tmin / 50:.3e}",
    ])
    return {"code": "lammps", "A": A, "rho": rho, "eta_n0": eta, "E_eff": E_eff, "m_eff": m_eff, "R_eff": R_eff,
            "collision_time_min": tmin, "snippet": snippet}


def calibrate_clipped(eps, g, rho):
    """``A`` for which the law with the force clipped at zero gives ``eps`` at ``g`` (direct integration).

    Examples
    --------
    >>> A = calibrate_clipped(0.9, 1.0, 6.3e11)
    >>> abs(collide(1.0, A, 6.3e11, clip_attraction=True)[0] - 0.9) < 1e-12
    True
    """
    start = calibrate(eps, g, rho)["A"]
    lo, hi = start * 0.5, start * 2.0
    f = lambda A: collide(g, A, rho, clip_attraction=True)[0] - eps  # noqa: E731
    flo, fhi = f(lo), f(hi)
    if not (flo > 0 > fhi):
        raise ValueError(f"eps = {eps} cannot be reached by the clipped law near A = {start:g}")
    for _ in range(80):  # secant-bisection on a monotone function
        mid = hi - fhi * (hi - lo) / (fhi - flo)
        if not lo < mid < hi:
            mid = 0.5 * (lo + hi)
        fm = f(mid)
        if fm > 0:
            lo, flo = mid, fm
        else:
            hi, fhi = mid, fm
        if abs(fm) < 1e-14 or hi - lo < 1e-15 * hi:
            return mid
    return mid


def mercurydpm(eps, g, Y, nu, radius, density, velocities=()):
    """MercuryDPM ``HertzianBSHPViscoelasticNormalSpecies`` parameters (clipped law, see module doc).

    Examples
    --------
    >>> p = mercurydpm(0.9, 1.0, 2.1e11, 0.3, 0.01, 7800)
    >>> p["A"] > p["A_this_model"]
    True
    """
    m, R_eff, m_eff, E_eff, rho = _pair(Y, nu, radius, density)
    A_model = calibrate(eps, g, rho)["A"]
    A = calibrate_clipped(eps, g, rho)
    rows = []
    for v in velocities:
        v = check_physical("at", v)
        e_clip, t_clip, _ = collide(v, A, rho, clip_attraction=True)
        rows.append({"g": v, "eps": e_clip, "collision_time": t_clip})
    tmin = min([collide(g, A, rho, clip_attraction=True)[1]] + [r["collision_time"] for r in rows])
    snippet = "\n".join([
        f"// derivation calibrate: eps = {eps} at g = {g} m/s; Y = {Y}, nu = {nu}, R = {radius} m, density = {density}",
        "// MercuryDPM clips the normal force at zero (particles part before zero overlap), so A is calibrated",
        f"// for that law: A = {A!r} s (this model, contact ending at zero overlap: A = {A_model!r} s)",
        f"// shortest collision at the velocities given: {tmin:.4e} s",
        "auto species = speciesHandler.copyAndAddObject(Species<HertzianBSHPViscoelasticNormalSpecies>());",
        f"species->setDensity({density!r});",
        f"species->setEffectiveElasticModulus({E_eff!r});  // E* = Y / (2 (1 - nu^2)) for one material",
        f"species->setDissipation({A!r});",
        f"setTimeStep({tmin / 50:.3e});",
    ])
    return {"code": "mercurydpm", "A": A, "A_this_model": A_model, "rho": rho, "E_eff": E_eff, "m_eff": m_eff,
            "R_eff": R_eff, "predictions": rows, "snippet": snippet}


#: Yade's Padé fit of the restitution function of v* (pkg/dem/HertzMindlin.cpp, after Müller and Pöschel 2011)
_YADE_NUM = (1.0, 1.07232, 0.574198, 0.141552)
_YADE_DEN = (1.0, 1.07232, 1.72765, 1.37842, 1.19449, 0.467273, 0.235585)


def yade_restitution(v_star):
    """Yade's ``restitutionCoefficient(v*)``, the fit it inverts to turn ``en`` into ``beta``.

    Examples
    --------
    >>> yade_restitution(0.0)
    1.0
    """
    num = sum(c * v_star**k for k, c in enumerate(_YADE_NUM))
    den = sum(c * v_star**k for k, c in enumerate(_YADE_DEN))
    return num / den


def yade(eps, g, Y, nu, radius, density, velocities=()):
    """Yade ``Ip2_FrictMat_FrictMat_MindlinPhys(en, vn)`` parameters (clipped law, see module doc).

    Examples
    --------
    >>> p = yade(0.9, 1.0, 2.1e11, 0.3, 0.01, 7800)
    >>> abs(p["en"] - 0.9) < 0.01, p["vn"]
    (True, 1.0)
    """
    m, R_eff, m_eff, E_eff, rho = _pair(Y, nu, radius, density)
    A = calibrate_clipped(eps, g, rho)
    beta = 1.5 * A * rho**0.4
    u = beta * g**0.2
    en = yade_restitution(u**0.5)
    rows = [{"g": v, "eps": collide(v, A, rho, clip_attraction=True)[0]} for v in map(lambda x: check_physical("at", x), velocities)]
    tmin = min([collide(g, A, rho, clip_attraction=True)[1]] + [collide(r["g"], A, rho, clip_attraction=True)[1] for r in rows])
    snippet = "\n".join([
        f"# derivation calibrate: eps = {eps} at g = {g} m/s; Y = {Y}, nu = {nu}, R = {radius} m, density = {density}",
        "# Yade clips the normal force at zero; A is calibrated for that law by direct integration:",
        f"# A = {A!r} s, beta = (3/2) A rho^(2/5) = {beta!r}.  en below is not the measured {eps}: it is the value",
        "# whose inversion by Yade's Pade fit (getVstar) gives exactly this beta, so the collisions are exact.",
        "# Keep vn: without it Yade reads en as a constant restitution (Thornton's fit), a different law.",
        f"# shortest collision at the velocities given: {tmin:.4e} s",
        f"O.materials.append(FrictMat(young={Y!r}, poisson={nu!r}, density={density!r}, frictionAngle=0))",
        f"ip2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=MatchMaker(algo='val', val={en!r}), vn=MatchMaker(algo='val', val={g!r}))",
        "law = Law2_ScGeom_MindlinPhys_Mindlin()",
        f"O.dt = {tmin / 50:.3e}",
    ])
    return {"code": "yade", "A": A, "beta": beta, "en": en, "vn": g, "rho": rho, "E_eff": E_eff, "m_eff": m_eff,
            "R_eff": R_eff, "predictions": rows, "snippet": snippet}


CODES = {"lammps": lammps, "mercurydpm": mercurydpm, "yade": yade}
