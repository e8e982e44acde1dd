r"""Parameters for DEM codes that implement the viscoelastic Hertz law.

This model's force on each sphere, ``F = m_eff rho (xi^(3/2) + (3/2) A sqrt(xi) xi')``
with ``m_eff rho = (4/3) E_eff sqrt(R_eff)`` (:mod:`derivation.materials`),
is written in the form each code documents:

* **LAMMPS**, ``pair_style granular`` with normal model ``hertz/material E eta_n0 nu``
  and ``damping viscoelastic`` (doc/src/pair_granular.rst): elastic force
  ``(4/3) E_eff R^(1/2) delta^(3/2)`` with ``E_eff`` mixed from ``E`` and ``nu`` as in
  :func:`derivation.materials.effective_modulus`, damping force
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
  integration (:func:`derivation.integration.collide` with
  ``clip_attraction=True``); the A it prints differs from this model's A.

Yade is not covered yet: its Hertz-Mindlin law with ``en`` uses a
constant-restitution viscous damping, not this law.
"""

from __future__ import annotations

from .calibration import calibrate
from .integration import check_physical, collide
from .materials import effective_modulus, rho_from_spheres, sphere_mass

__all__ = ["lammps", "mercurydpm", "calibrate_clipped", "CODES"]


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


CODES = {"lammps": lammps, "mercurydpm": mercurydpm}
