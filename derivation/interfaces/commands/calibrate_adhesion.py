"""``derivation calibrate --adhesion LAW``: the damping of an adhesive contact for a measured eps, its sticking
velocity, and (``--for``) the input lines of a DEM code; loaded by :mod:`derivation.interfaces.commands.calibrate`
only when an adhesion flag is given (CONVENTIONS.md, "Adhesive collisions")."""

from __future__ import annotations

import json

from ...adhesion import ADHESIONS
from ...applications.adhesion import calibrate_contact, calibrate_contact_from_sticking, predict_adhesive
from ...applications.dem import adhesive_writer, sticking_finder
from ...checks import InputError, interval, nonnegative, number_list, positive
from ..options import call, material
from ..tables import json_strings

__all__ = ["run", "FLAGS"]

#: The flag of each adhesive law's parameter.
FLAGS = {"dmt": "--surface-energy", "jkr": "--surface-energy", "sjkr": "--cohesion-energy-density",
         "sjkr2": "--cohesion-energy-density"}


def _law_and_value(args):
    law = args.adhesion
    if law is None:
        flag = ("--surface-energy" if args.surface_energy is not None else "--cohesion-energy-density"
                if args.cohesion_energy_density is not None else "--g-sticking")
        raise InputError(f"{flag} goes with --adhesion (dmt and jkr take --surface-energy; sjkr and sjkr2 take "
                         "--cohesion-energy-density)", name=flag)
    if law not in ADHESIONS:
        raise InputError(f"--adhesion must be one of {', '.join(ADHESIONS)}, got {law!r}", name="--adhesion")
    flag = FLAGS[law]
    other = "--cohesion-energy-density" if flag == "--surface-energy" else "--surface-energy"
    if getattr(args, other[2:].replace("-", "_")) is not None:
        raise InputError(f"{other} does not go with --adhesion {law}, which takes {flag} "
                         f"({ADHESIONS[law].parameter}, {ADHESIONS[law].unit})", name=other)
    text = getattr(args, flag[2:].replace("-", "_"))
    if args.g_sticking is not None:
        if text is not None:
            raise InputError(f"--g-sticking finds {ADHESIONS[law].parameter} from the measured sticking velocity: "
                             f"give it or {flag}, not both", name="--g-sticking")
        return law, None
    if text is None:
        raise InputError(f"--adhesion {law} needs {flag} ({ADHESIONS[law].parameter}, {ADHESIONS[law].unit}; "
                         "0: the law without adhesion) or --g-sticking (the measured sticking velocity, from which "
                         "it is found)", name=flag)
    return law, nonnegative(text, flag)


def run(args, model, criterion, out, criterion_given):
    """Check every flag, then calibrate (or write the snippet of ``--for``)."""
    law, value = _law_and_value(args)
    if args.data is not None:
        raise InputError("--data does not go with --adhesion (the fit to a table is of the laws without adhesion)",
                         name="--data")
    if criterion_given and criterion != "xi":
        raise InputError("--criterion: an adhesive contact ends at zero overlap (criterion xi), where the attraction "
                         "stops; the force does not vanish first", name="--criterion")
    p_stiffness = model.parameters[1]
    if getattr(args, p_stiffness) is not None:
        raise InputError(f"--adhesion needs the material data (--young --poisson --radius --density: the attraction "
                         f"depends on the radius and the mass), not --{p_stiffness}", name=f"--{p_stiffness}")
    if args.g is None:
        raise InputError("calibrate --adhesion needs --g: with adhesion eps depends on the speed for every model")
    mat = material(args, several_types=args.code is not None)
    if mat is None:
        raise InputError("--adhesion needs the material data: --young --poisson --radius --density")
    eps = interval(args.eps, "--eps", 0, 1, lo_open=True)
    g = positive(args.g, "--g")
    at = [positive(x, "--at") for x in number_list(args.at, "--at")] if args.at is not None else []
    # the code's adhesive snippet writes one law, checked before any work; it may be another than Hertz's
    # (MercuryDPM's JKR species: the linear law, its spring from the material data by LIGGGHTS's hooke rule)
    own = args.code is not None
    if own:
        wanted = call(adhesive_writer, args.code, law, rename={"for": "--for"})[1]
        if model.name != wanted:
            raise InputError(f"--for {args.code} --adhesion {law} writes the model {wanted} (the code's law with "
                             f"this adhesion): give --model {wanted}", name="--model")
    if not model.hertzian and not own:
        raise InputError(f"--model: with --adhesion the law needs Hertz's force (a = 3/2: the material data give its "
                         f"stiffness); the model {model.name} has a = {model.a}", name="--model")
    if value is None:   # --g-sticking: the parameter from the measured sticking velocity
        finder = sticking_finder(args.code, law) if own else None
        value = (_from_sticking_of(finder, args, eps, g, mat) if finder is not None
                 else _from_sticking(args, law, model, eps, g, mat))
    if args.code is not None:
        _snippet(args, law, value, model, eps, g, at, mat, out)
        return
    if args.eps_tol is not None or args.friction is not None:
        flag = "--eps-tol" if args.eps_tol is not None else "--friction"
        raise InputError(f"{flag} goes with --for (a DEM code's snippet)", name=flag)
    Y, nu, (R,), D = mat
    rename = {"eps": "--eps", "g": "--g", "Y": "--young", "nu": "--poisson", "radius": "--radius",
              "density": "--density", "surface_energy": "--surface-energy",
              "cohesion_energy_density": "--cohesion-energy-density", "adhesion": FLAGS[law]}
    r = call(calibrate_contact, eps, g, Y, nu, R, D, law, value, model, args.wall, rename=rename)
    rows = predict_adhesive(r, at)
    if args.format == "json":
        json.dump(_json(r, rows), out)
        out.write("\n")
    else:
        out.write(_text(r, rows, args.g_sticking is not None))


def _one_material(mat):
    """``(Y, nu, R, D)`` of the one material ``--g-sticking`` calibrates (one value per flag)."""
    if any(isinstance(v, list) and len(v) > 1 for v in mat):
        raise InputError("--g-sticking calibrates one contact: give one material (one value per flag)",
                         name="--g-sticking")
    return tuple(v[0] if isinstance(v, list) else v for v in mat)


def _from_sticking_of(finder, args, eps, g, mat):
    """The surface energy a code's own search finds (MercuryDPM's snippets: the sticking velocity outside its tail,
    its JKR species' linear law)."""
    Y, nu, R, D = _one_material(mat)
    return call(finder, eps, g, positive(args.g_sticking, "--g-sticking"), Y, nu, [R], D, wall=args.wall,
                rename={"eps": "--eps", "g": "--g", "g_sticking": "--g-sticking", "radius": "--radius"})


def _from_sticking(args, law, model, eps, g, mat):
    """The law's parameter whose sticking velocity is ``--g-sticking`` with eps at g (one material only)."""
    gs = positive(args.g_sticking, "--g-sticking")
    Y, nu, R, D = _one_material(mat)
    clip = args.code == "kratos"   # Kratos clips its force at zero and adds the attraction after it
    cap = args.code == "yade"      # Yade limits the viscous force to the attraction in tension
    kind = "jkr-kratos" if clip and law == "jkr" else law   # Kratos's JKR: its own attraction on Hertz's contact
    r = call(calibrate_contact_from_sticking, eps, g, gs, Y, nu, R, D, kind, model, args.wall,
             clip, cap=cap, rename={"eps": "--eps", "g": "--g", "g_sticking": "--g-sticking", "Y": "--young",
                           "nu": "--poisson", "radius": "--radius", "density": "--density",
                           "surface_energy": FLAGS[law], "cohesion_energy_density": FLAGS[law],
                           "adhesion": "--g-sticking"})
    return r.value


def _snippet(args, law, value, model, eps, g, at, mat, out):
    writer, _ = call(adhesive_writer, args.code, law, rename={"for": "--for"})   # its model checked in run
    friction = interval(args.friction, "--friction", 0, 10) if args.friction is not None else None
    options = {} if args.eps_tol is None else {"eps_tol": interval(args.eps_tol, "--eps-tol", 1e-7, 1e-2)}
    Y, nu, radii, D = mat

    def one(v):
        return v[0] if isinstance(v, list) and len(v) == 1 else v

    p = call(writer, eps, g, one(Y), one(nu), radii, one(D), value, at, wall=args.wall, friction=friction, **options,
             rename={"eps": "--eps", "g": "--g", "at": "--at", "young": "--young", "poisson": "--poisson",
                     "radius": "--radius", "density": "--density", "surface_energy": FLAGS[law],
                     "cohesion_energy_density": FLAGS[law], "adhesion": FLAGS[law], "friction": "--friction",
                     "eps_tol": "--eps-tol"})
    if args.format == "json":
        head = {"model": model.as_dict(), "criterion": "xi", "adhesion": {"name": law, _key(law): repr(value)}}
        json.dump(json_strings({**head, **p.as_dict()}), out)
        out.write("\n")
    else:
        out.write(p.text + "\n")


def _key(law):
    return ADHESIONS[law].parameter.replace(" ", "_")


def _json(r, rows):
    p, q = r.model.parameters
    return {"model": r.model.as_dict(), "criterion": "xi", "adhesion": {"name": r.adhesion, _key(r.adhesion): repr(r.value)},
            "parameter": p, p: repr(r.damping), q: repr(r.stiffness), "eps": repr(r.eps), "g": repr(r.g),
            "g_sticking": repr(r.g_sticking), "m_eff": repr(r.m_eff), "R_eff": repr(r.R_eff), "wall": r.wall,
            "eps_direct_integration": repr(r.eps_check),
            "predictions": [{"g": repr(v), "eps": repr(e), "stuck": s} for v, e, s in rows]}


def _text(r, rows, found=False):
    p, q = r.model.parameters
    law = ADHESIONS[r.adhesion]
    what = "a sphere on a wall" if r.wall else "two like spheres"
    unit = " s" if p == "A" else ""
    lines = [f"# adhesion {r.adhesion} ({law.summary}), {law.parameter} {r.value!r} {law.unit}; {what}, "
             f"m_eff = {r.m_eff:.6g} kg, R_eff = {r.R_eff!r} m; "
             + ("the contact lasts to the pull-off distance beyond zero overlap" if r.adhesion == "jkr"
                else "criterion xi (the contact ends at zero overlap)"),
             f"{p} = {r.damping!r}{unit}   (model {r.model.name}: eps = {r.eps} at g = {r.g!r} m/s with the adhesion)",
             f"{q} = {r.stiffness!r}",
             f"g_sticking = {r.g_sticking!r} m/s   (below it the spheres stay together: eps = 0)",
             *([f"{law.parameter} = {r.value!r} {law.unit}   (found with the damping: eps at g and this "
                "g_sticking both hold)"] if found else []),
             f"check by direct integration: eps = {r.eps_check:.12f} (target {r.eps})"]
    for v, e, s in rows:
        lines.append(f"at g = {v!r} m/s: " + ("the spheres stick (eps = 0)" if s else f"eps = {e:.12f}"))
    return "\n".join(lines) + "\n"
