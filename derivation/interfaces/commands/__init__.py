"""The subcommands of ``derivation``, one module each: ``add_parser(sub)`` declares its options, ``run(args, out)``
parses what the library does not, calls the library and renders the result.

A command's module is imported only when that command runs or its options are shown (:func:`command`), so that
``derivation --help`` and every other command load only what they use.
"""

import importlib

#: The subcommands in the order ``derivation --help`` lists them, with their one-line summaries.
SUMMARIES = {
    "series": "sqrt(Theta) series of eta and x with exact coefficients",
    "coefficients": "C_1..C_K and T_1..T_K to D significant digits",
    "verify": "compare the series with direct integration in physical units",
    "codegen": "write a generated numeric module (numpy only, or a C header)",
    "figures": "write the figures (PNG) of the notebooks; needs matplotlib (about 30 s)",
    "calibrate": "the dissipative constant A for which epsilon(G) = E",
    "measure": "run one head-on collision in a real DEM code (LAMMPS, LIGGGHTS, Yade) with a snippet's settings and report the eps it gives",
    "audit": "the eps each DEM code's own conversion gives, predicted and (--measure) run in the installed codes, with the version every row holds for",
}

__all__ = ["SUMMARIES", "command"]


def command(name):
    """The module of the subcommand ``name`` (a key of :data:`SUMMARIES`), imported."""
    return importlib.import_module(f"{__name__}.{name}")
