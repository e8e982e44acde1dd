"""What every DEM code's snippet needs: the particle types and their contacts, the calibrated damping of each,
the timestep rules, and the shared comment lines.

A snippet writer (one module per code in this package) gets the material lists and the measured eps, and
:func:`types_of` gives it every pair of types (and every sphere-wall contact) with its effective mass, radius
and modulus, its ``rho`` and its calibrated ``A``; :func:`log_setup` does the same for the codes that convert a
restitution input ``e`` themselves (the Tsuji and the linear law).
"""

from __future__ import annotations

import math

from ...arbiter.integration import collide
from ...checks import InputError, interval, positive
from ...codegen import model_module
from ...model import MODELS
from ..calibration import calibrate, predict
from ..conversions import exact_u, input_for
from ..materials import effective_modulus, rho_from_spheres, sphere_mass
from ..timestep import expected_error, steps_per_collision

__all__ = ["listed", "types_of", "type_lines", "measurement_lines", "durations", "measured_timestep", "timestep_of",
           "friction_text", "round_down", "hooke_stiffness", "log_setup"]


def listed(value, name, n=None):
    items = list(value) if isinstance(value, (list, tuple)) else [value]
    if not items:
        raise InputError(f"{name} must list at least one value", name=name)
    if n is not None and len(items) not in (1, n):
        raise InputError(f"{name} must give one value or one per particle type ({n}), got {len(items)}", name=name)
    return items * n if (n is not None and len(items) == 1) else items


def types_of(Y, nu, radii, density, wall, eps, g, criterion="xi"):
    """Particle types, every pair's (and wall contact's) ``m_eff``, ``R_eff``, ``E_eff``, ``rho`` and calibrated ``A``.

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
            pairs.append({"i": i + 1, "j": j + 1, "R_eff": ri * rj / (ri + rj), "m_eff": mi * mj / (mi + mj),
                          "E_eff": effective_modulus(Ys[i], nus[i], Ys[j], nus[j]),
                          "nu": nus[i] if kinds[i] == kinds[j] else 0.5 * (nus[i] + nus[j]),
                          "Y": Ys[i] if kinds[i] == kinds[j] else None,
                          "rho": rho_from_spheres(Ys[i], nus[i], ri, mi, rj, mj, Ys[j], nus[j])})
    walls = [{"i": i + 1, "R_eff": r, "m_eff": mk, "E_eff": effective_modulus(Ys[i], nus[i]), "nu": nus[i], "Y": Ys[i],
              "rho": rho_from_spheres(Ys[i], nus[i], r, mk)}
             for i, (r, mk) in enumerate(zip(radii, masses, strict=True))] if wall else []
    contacts = pairs + walls
    measured = walls[0] if wall else pairs[0]
    eps_list = list(eps) if isinstance(eps, (list, tuple)) else [eps]
    if len(eps_list) == 1:
        if len(set(kinds)) > 1:
            order = ", ".join(f"{p['i']}-{p['j']}" for p in pairs) + "".join(f", {w['i']}-wall" for w in walls)
            raise InputError(f"eps: several materials need one measured eps per pair of types, in the order {order}", name="eps")
        cal = calibrate(eps_list[0], g, measured["rho"], criterion=criterion)
        for c in contacts:
            c["A"], c["eps"] = cal.damping, None
        measured["eps"] = eps_list[0]
    elif len(eps_list) == len(contacts):
        for c, e in zip(contacts, eps_list, strict=True):
            c["A"], c["eps"] = calibrate(e, g, c["rho"], criterion=criterion).damping, e
    else:
        raise InputError(f"eps must give one value or one per pair ({len(contacts)}), got {len(eps_list)}", name="eps")
    return {"n": n, "radii": radii, "masses": masses, "Y": Ys, "nu": nus, "density": dens, "kinds": kinds,
            "pairs": pairs, "walls": walls, "measured": measured, "single": len(eps_list) == 1}


def type_lines(t, comment):
    return [f"{comment} type {k + 1}: R = {t['radii'][k]!r} m, Y = {t['Y'][k]!r} Pa, nu = {t['nu'][k]!r}, "
            f"density = {t['density'][k]!r} kg/m^3, m = {t['masses'][k]:.6g} kg" for k in range(t["n"])]


def measurement_lines(t, eps, g, comment, criterion):
    what = "one sphere of type 1 on a wall" if t["walls"] and t["single"] else "two spheres of type 1"
    if t["single"]:
        return [f"{comment} derivation calibrate: eps = {eps} at g = {g} m/s ({what}); one material, so A is shared: "
                f"A = {t['measured']['A']!r} s (criterion {criterion})"]
    return [f"{comment} derivation calibrate: one measured eps per pair at g = {g} m/s, each pair its own A "
            f"(criterion {criterion}):"] + [
        f"{comment}   {c['i']}-{c.get('j', 'wall')}: eps = {c['eps']}, A = {c['A']!r} s" for c in t["pairs"] + t["walls"]]


def durations(speeds, contacts, criterion):
    # the collision time of every contact at every speed, on the certified module (a speed beyond its range
    # is bad input, named "at")
    return [p.collision_time for c in contacts for p in predict(c["A"], c["rho"], speeds, criterion)]


def measured_timestep(code, contacts, speeds, criterion, eps_tol):
    """``(shortest collision, timestep, expected error)``: the largest timestep (four significant digits, rounded
    down) that keeps the code's error in eps below ``eps_tol`` for every contact at every speed."""
    rows = [(p.collision_time, p.eps) for c in contacts for p in predict(c["A"], c["rho"], speeds, criterion)]
    dt = round_down(min(t / steps_per_collision(code, e, eps_tol, criterion) for t, e in rows))
    return min(t for t, _ in rows), dt, max(expected_error(code, e, t / dt, criterion) for t, e in rows)


def timestep_of(times):
    tmin = min(times)
    return tmin, tmin / 50


def friction_text(friction, comment):
    if friction is None:
        return f"{comment} friction: none given (--friction MU), so the contacts are frictionless (mu = 0)"
    return f"{comment} friction coefficient mu = {friction!r} (--friction)"


def round_down(dt):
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
    """Types, pairs (``(i, None)``: type i on the wall), targets, the code's input e per pair, every contact's
    ``(duration, eps)`` at every speed, and each pair's linear ``k_n`` (``law="linear"``; else None), for a code
    whose conversion of e gives the Tsuji law (``hertz``) or the linear one (``hooke``).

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
    return n, Ys, nus, rs, ds, pairs, targets, inputs, contacts, (springs or None)
