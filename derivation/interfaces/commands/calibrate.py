"""``derivation calibrate``: the damping of a contact model from one measured eps, from a table of them
(``--data``), or as the input lines of a DEM code (``--for``).

The stiffness is the model's own parameter (``--rho`` for the paper's law, ``--k`` for the others), or comes
from the material data where Hertz theory gives it (a = 3/2).
"""

from __future__ import annotations

import json

from ...applications.calibration import calibrate
from ...checks import InputError, interval, number_list, positive
from ...model import criterion_from
from ..options import (
    call,
    criterion_option,
    format_option,
    material,
    model_of,
    model_option,
    stiffness_from_material,
)
from ..tables import calibration_json, render_calibration
from . import SUMMARIES, command

__all__ = ["NAME", "add_parser", "run", "inputs", "hertz_stiffness"]

#: The subcommand this module implements.
NAME = "calibrate"
#: the stiffness flags of the two parameter conventions, and what to say when one is given to the other
#: The parts of the command loaded only when asked for (``--data``: the fit; ``--for``: the DEM codes), so that
#: one measurement loads neither
_PARTS = {"data": "calibrate_data", "for": "calibrate_for", "adhesion": "calibrate_adhesion"}
_FOREIGN = {"k": "--k belongs to the other models; the model viscoelastic takes --rho or the material data",
            "rho": "--rho belongs to the model viscoelastic; give --k for the model {name}"}


def add_parser(sub):
    """Add ``derivation calibrate`` to the subparsers ``sub`` (its options, help and limits); return its parser."""
    p = sub.add_parser(NAME, help=SUMMARIES[NAME])
    p.add_argument("--data", default=None,
                   help="fit to a table of measurements instead: CSV with a header naming g, eps and optionally sigma "
                        "(# comments) or JSON, a list of objects with those keys; --model all ranks every model")
    p.add_argument("--plot", default=None, help="with --data: write a PNG of the data, the fits and the residuals")
    p.add_argument("--eps", default=None,
                   help="measured coefficient of restitution E, in (0, 1] (1: no damping, A = 0). "
                        "With --for and several materials: one value per pair of types, in the order 1-1, 1-2, ..., 2-2, ...")
    p.add_argument("--g", default=None, help="the relative normal impact speed G at which E was measured (m/s): the speed at which the surfaces "
                                                       "approach along the line of centres at contact (a sphere on a wall: its normal speed)")
    p.add_argument("--rho", default=None, help="rho (m^(-1/2) s^(-2)); or give the material data below")
    p.add_argument("--young", default=None, help="Young's modulus Y (Pa)")
    p.add_argument("--poisson", default=None, help="Poisson ratio nu")
    p.add_argument("--radius", default=None,
                   help="sphere radius (m); with --for, --young --poisson --radius --density take comma-separated lists, "
                        "one particle type per entry (one value applies to all types)")
    p.add_argument("--density", default=None, help="material density (kg/m^3)")
    p.add_argument("--wall", action="store_true",
                   help="the measurement is of a sphere hitting a wall (needs the material data); with --for the "
                        "snippet adds the wall")
    p.add_argument("--friction", default=None,
                   help="with --for: friction coefficient of the tangential model (default: none, frictionless, "
                        "stated in the snippet)")
    p.add_argument("--at", default=None, help="comma-separated relative normal impact speeds (m/s) at which to predict eps and t_c; with --for: "
                                              "the speeds the printed timestep covers besides --g (a faster collision is "
                                              "shorter and needs a smaller step: give every speed you will run; the snippet "
                                              "states the steps per collision at each)")
    p.add_argument("--k", dest="k", default=None,
                   help="other models: stiffness k per unit effective mass (for tsuji and linear eps does not depend "
                        "on g, and --g may be left out)")
    criterion_option(p, default=None,  # None: xi, or both criteria for --data with --model all
                     note="; with --for mercurydpm, kratos or yade (codes that clip the force) the default is force")
    model_option(p)
    p.add_argument("--for", dest="code", default=None,
                   help="print the input of a DEM code (needs the material data): lammps (viscoelastic, --model tsuji "
                        "or linear), liggghts (--model tsuji or linear), "
                        "mercurydpm, yade (the installed 2023.02a: --model tsuji --criterion force), yade@2024.02a "
                        "(vn: the viscoelastic law; not run here) or kratos (Kratos DEM 10.4.4: --model tsuji "
                        "--criterion force)")
    p.add_argument("--adhesion", default=None,
                   help="an adhesive contact (needs the material data and --g): dmt (a constant attraction 4 pi gamma "
                        "R_eff while the spheres overlap; --surface-energy), jkr (JKR's contact, lasting to the "
                        "pull-off distance; --surface-energy), sjkr or sjkr2 (LIGGGHTS's cohesion, "
                        "proportional to the contact area; --cohesion-energy-density); prints the damping and the "
                        "sticking velocity g_sticking below which the spheres stay together; with --for: lammps "
                        "(dmt, jkr), kratos (dmt, --model tsuji), yade (dmt, --model tsuji: 2023.02a) or liggghts "
                        "(sjkr, sjkr2, --model tsuji)")
    p.add_argument("--surface-energy", default=None,
                   help="with --adhesion dmt or jkr: the surface energy gamma (J/m^2, as LAMMPS's dmt and jkr take "
                        "it); 0: no adhesion")
    p.add_argument("--cohesion-energy-density", default=None,
                   help="with --adhesion sjkr or sjkr2: LIGGGHTS's cohesionEnergyDensity (J/m^3); 0: no adhesion")
    p.add_argument("--g-sticking", default=None,
                   help="with --adhesion, instead of --surface-energy or --cohesion-energy-density: the measured "
                        "sticking velocity (m/s, below --g); the adhesion's parameter is found with the damping, so "
                        "that both measurements hold")
    p.add_argument("--eps-tol", default=None,
                   help="with --for lammps, liggghts, yade, kratos or mercurydpm: the largest error in eps the code's integrator may add at "
                        "the printed timestep, 1e-7 to 1e-2 (default 1e-4; the timestep follows from the error measured "
                        "in the code: every contact gets at least 1.5 K(eps)/tol steps, K the code's measured error "
                        "constant, so the cost grows as 1/tol)")
    format_option(p, ("text", "json"))
    return p


def run(args, out):
    """Run ``derivation calibrate`` with the parsed ``args``, writing its output to the stream ``out``."""
    criterion_given = args.criterion is not None
    criterion = criterion_from(args.criterion or "xi", "--criterion")
    if any(getattr(args, n) is not None for n in ("adhesion", "surface_energy", "cohesion_energy_density",
                                                 "g_sticking")):
        if args.eps is None:
            raise InputError("calibrate --adhesion needs --eps (the measured coefficient of restitution)")
        command(_PARTS["adhesion"]).run(args, model_of(args), criterion, out, criterion_given)
        return
    if args.data is not None:
        command(_PARTS["data"]).run(args, criterion, criterion_given, out)
        return
    if args.plot is not None:
        raise InputError("--plot goes with --data", name="--plot")
    if args.eps is None:
        raise InputError("calibrate needs --eps (one measurement) or --data FILE (a table of them)")
    model = model_of(args)
    p_damping, p_stiffness = model.parameters
    foreign = next((n for n in _FOREIGN if n != p_stiffness and getattr(args, n) is not None), None)
    if foreign:
        raise InputError(_FOREIGN[foreign].format(name=model.name))
    if args.g is None and not model.g_independent:
        raise InputError("calibrate needs --g (the relative normal impact speed of the measurement)")
    if args.code is not None:  # a DEM code's input, or what its own conversion gives
        command(_PARTS["for"]).run(args, model, criterion, out, criterion_given)
        return
    eps, g, at, mat, given = inputs(args, p_stiffness, snippets=False)
    stiffness = hertz_stiffness(args, model, mat, given, p_stiffness)
    r = call(calibrate, eps, g, stiffness, model, criterion, at,
             rename={"eps": "--eps", "g": "--g", p_stiffness: f"--{p_stiffness}", "at": "--at"})
    if args.format == "json":
        json.dump(calibration_json(r), out)
        out.write("\n")
        return
    out.write(render_calibration(r))


def inputs(args, p_stiffness, snippets):
    """``(eps, g, at, material, stiffness given)`` checked: one eps (a list of them for a snippet of several
    materials), the speeds, and either the material data or the model's stiffness flag, not both."""
    if snippets:  # one measured eps, or one per pair of particle types (several materials)
        eps = [interval(x, "--eps", 0, 1, lo_open=True) for x in number_list(args.eps, "--eps")]
        eps = eps[0] if len(eps) == 1 else eps
    else:
        eps = interval(args.eps, "--eps", 0, 1, lo_open=True)
    g = positive(args.g, "--g") if args.g is not None else None
    at = [positive(x, "--at") for x in number_list(args.at, "--at")] if args.at is not None else []
    mat = material(args, several_types=snippets)
    given = getattr(args, p_stiffness)
    if given is not None and mat is not None:
        raise InputError(f"give either --{p_stiffness} or the material data (--young --poisson --radius --density), "
                         "not both")
    if given is None and mat is None:
        raise InputError(f"give --{p_stiffness}, or all of --young --poisson --radius --density")
    if args.wall and mat is None:
        raise InputError(f"--wall needs the material data (--young --poisson --radius --density), not --{p_stiffness}", name="--wall")
    if args.eps_tol is not None and not snippets:
        raise InputError("--eps-tol goes with --for (the timestep of a DEM code's snippet)", name="--eps-tol")
    if args.friction is not None and not snippets:
        raise InputError("--friction goes with --for (it sets the DEM code's tangential model)", name="--friction")
    return eps, g, at, mat, given


def hertz_stiffness(args, model, mat, given, p_stiffness):
    """The model's stiffness: from the material data (Hertz's, for a = 3/2 only) or the flag given."""
    if mat is not None and not model.hertzian:
        raise InputError(f"the material data give a Hertz stiffness (a = 3/2); the model {model.name} has "
                         f"a = {model.a}: give --k")
    return stiffness_from_material(mat, args.wall) if mat is not None else positive(given, f"--{p_stiffness}")
