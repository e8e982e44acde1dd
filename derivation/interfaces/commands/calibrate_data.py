"""``derivation calibrate --data FILE``: the damping fitted to a table of measurements (every model with
``--model all``), loaded by :mod:`derivation.interfaces.commands.calibrate` only when ``--data`` is given."""

from __future__ import annotations

import json

from ...applications.fitting import fit, fit_all, read_data
from ...checks import InputError, positive
from ..figures import plot_fits
from ..options import call, material, model_of, output_file, stiffness_from_material
from ..tables import fit_as_json, render_fits

__all__ = ["run"]


def run(args, criterion, criterion_given, out):
    """``calibrate --data FILE``: weighted least squares of the damping on the certified evaluators."""
    for flag, value in (("--eps", args.eps), ("--g", args.g), ("--for", args.code), ("--at", args.at),
                        ("--friction", args.friction), ("--eps-tol", args.eps_tol)):
        if value is not None:
            raise InputError(f"{flag} does not go with --data (the table gives the measurements; {flag} belongs to "
                             "one measurement or --for)", name=flag)
    plot = output_file(args.plot, "--plot") if args.plot is not None else None
    if plot is not None and not plot.lower().endswith(".png"):
        raise InputError(f"--plot must name a .png file, got {plot}", name="--plot")
    all_models = args.model.strip().lower() == "all"
    model = None if all_models else model_of(args)
    mat = material(args)
    given = [x for x in (args.rho, args.k) if x is not None]
    if len(given) + (mat is not None) != 1:
        raise InputError("--data needs exactly one of --rho, --k or the material data (--young --poisson --radius "
                         "--density); the other models use k = rho", name="--data")
    if args.wall and mat is None:
        raise InputError("--wall needs the material data (--young --poisson --radius --density): with --rho or --k "
                         "the stiffness is already that of the collision measured", name="--wall")
    if mat is not None:
        rho = stiffness_from_material(mat, args.wall)
    else:
        rho = positive(given[0], "--rho" if args.rho is not None else "--k")
    data = call(read_data, args.data, rename={"data": "--data"})
    if all_models:
        criteria = (criterion,) if criterion_given else ("xi", "force")
        fits, excluded = call(fit_all, data, rho, criteria, rename={"data": "--data"})
    else:
        fits, excluded = [call(fit, data, rho, model, criterion, rename={"data": "--data"})], []
    if plot:
        try:
            plot_fits(fits, data, plot)
        except ImportError:  # pragma: no cover
            raise InputError("--plot needs matplotlib: pip install \".[notebooks]\" from the repository", name="--plot") from None
    if args.format == "json":
        doc = fit_as_json(fits[0]) if not all_models else {"fits": [fit_as_json(r) for r in fits], "excluded": excluded}
        json.dump(doc, out)
        out.write("\n")
        return
    out.write(render_fits(fits, data, excluded))
    if plot:
        out.write(f"# plot: {plot}\n")
