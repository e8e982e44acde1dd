"""``derivation calibrate --for CODE``: the input lines of a DEM code that reproduce a measured eps, or what the
code's own conversion gives for a law it does not write; loaded by :mod:`derivation.interfaces.commands.calibrate`
only when ``--for`` is given."""

from __future__ import annotations

import json

from ...applications.conversions import code_comparison
from ...applications.dem import TIMESTEP_CODES, target
from ...checks import InputError, interval
from ...model import Criterion
from ..options import call
from ..tables import json_strings, render_code_comparison
from .calibrate import hertz_stiffness, inputs

__all__ = ["run"]


#: The codes whose law fixes the criterion force (MercuryDPM, Kratos, Yade 2023.02a: the normal force clipped), so that
#: leaving ``--criterion`` out means it
_FORCE_ONLY = ("mercurydpm", "kratos", "yade")


def run(args, model, criterion, out, criterion_given=True):
    """The snippet of ``--for CODE`` for ``model`` and ``criterion``, or the comparison with the code's own
    conversion where the code does not write the model (``criterion_given``: whether ``--criterion`` was typed;
    a code that runs the criterion force only then takes it by default)."""
    p_stiffness = model.parameters[1]
    writer = call(target, args.code, model.name, rename={"for": "--for"})
    if model.name not in writer.models and writer.note:  # a version that writes other laws
        # Yade 2023.02a and Kratos run the criterion force only
        force_only = (writer.code == "yade" and writer.default) or writer.code == "kratos"
        hint = " --criterion force" if force_only and criterion != "force" else ""
        raise InputError(f"--for {args.code} writes snippets for the model{'s' * (len(writer.models) > 1)} "
                         f"{', '.join(writer.models)} only ({writer.note}): give --model {writer.models[0]}{hint}", name="--for")
    snippets = model.name in writer.models
    eps, g, at, mat, given = inputs(args, p_stiffness, snippets)
    if snippets:
        if mat is None:
            raise InputError(f"--for {args.code} needs --young --poisson --radius --density, not --{p_stiffness}", name="--for")
        friction = interval(args.friction, "--friction", 0, 10) if args.friction is not None else None
        options = {} if args.eps_tol is None else {"eps_tol": interval(args.eps_tol, "--eps-tol", 1e-7, 1e-2)}
        if options and not writer.timestep_measured:
            raise InputError(f"--eps-tol goes with --for {' or '.join(TIMESTEP_CODES)} (the codes and versions whose "
                             "integrator error is measured here)", name="--eps-tol")
        if writer.takes_criterion:
            options["criterion"] = criterion if criterion_given or writer.code not in _FORCE_ONLY else Criterion.FORCE
        _dem(writer.writer, eps, g, mat, args.wall, friction, at, args.format, out, options, model)
        return
    hertz_stiffness(args, model, mat, given, p_stiffness)  # the same refusals as without --for
    comparison = code_comparison(writer.code, model, eps, criterion)
    if comparison["u_exact"] is None:  # nothing to compare: the target is out of the law's reach
        raise InputError(f"--eps {eps}: no damping of the model {model.name} gives this eps with the criterion "
                         f"{criterion}, so no setting of {comparison['code']} can", name="--eps")
    out.write(render_code_comparison(comparison, args.format))


def _dem(write, eps, g, mat, wall, friction, at, fmt, out, options, model):
    Y, nu, radii, D = mat

    def one(v):
        return v[0] if isinstance(v, list) and len(v) == 1 else v

    p = call(write, eps, g, one(Y), one(nu), radii, one(D), at, wall=wall, friction=friction, **options,
             rename={"eps": "--eps", "g": "--g", "at": "--at", "young": "--young", "poisson": "--poisson",
                     "radius": "--radius", "density": "--density"})
    if fmt == "json":
        # the writers without a criterion option calibrate for the code's clipped force (Yade's vn)
        head = {"model": model.as_dict(), "criterion": options.get("criterion", Criterion.FORCE)}
        json.dump(json_strings({**head, **p.as_dict()}), out)
        out.write("\n")
    else:
        out.write(p.text + "\n")
