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
    "figures": "write the figures (PNG) of the notebooks; needs matplotlib (about 15 s for all twelve)",
    "calibrate": "the dissipative constant A for which epsilon(G) = E",
    "measure": "run one head-on collision in a real DEM code (LAMMPS, LIGGGHTS, Yade, Kratos) with a snippet's settings and report the eps it gives",
    "audit": "the eps each DEM code's own conversion gives, predicted and (--measure) run in the installed codes, with the version every row holds for",
}

#: What each subcommand does, the first paragraph of its ``--help``.
DESCRIPTIONS = {
    "series": "Prints the series of the scaled compression in powers of sqrt(Theta) (the paper's stage 1: eta and "
              "x = Theta (1 + eta)) up to Theta^ORDER, every coefficient an exact rational, for any contact model "
              "and either way a collision ends.",
    "coefficients": "Prints the coefficients of the coefficient of restitution eps(u) = 1 - C_1 u + C_2 u^2 - ... "
                    "and of the collision time t_c = Theta_c0 rho^(-2/5) g^(-1/5) (1 + T_1 u + ...) to --digits "
                    "significant digits "
                    "(--exact: as exact expressions), where u is the dimensionless damping of the collision "
                    "(for the paper's law u = (3/2) A rho^(2/5) g^(1/5)); other models give the powers of their "
                    "own series, and the trapping laws their critical damping u_c.",
    "verify": "Compares the summed series with direct numerical integration of the collision in physical units at "
              "each relative normal impact speed given (--g), and prints both and their difference: the check "
              "anyone can rerun.",
    "codegen": "Writes a self-contained numeric module (numpy only, or a C header) that evaluates eps and the "
               "collision time of a model at double precision over every damping, certified against direct "
               "integration; by default the shipped one, precomputed, at once (--recompute computes it afresh).",
    "figures": "Writes the figures of the notebooks as PNG files into a folder, all twelve or those --only names "
               "(needs matplotlib: pip install '.[notebooks]'; about 15 s for all).",
    "calibrate": "From one measured coefficient of restitution E at the relative normal impact speed G, the "
                 "model's dissipative constant (A for the paper's law, c for the others) and its eps and collision "
                 "time at other speeds (--at); with the material data and --for, the input of a DEM code that "
                 "reproduces E, with its timestep; with --data, every model fitted to a table of measurements.",
    "measure": "Runs one head-on collision in an installed DEM code with the settings of a snippet (as calibrate "
               "--for prints it, the box and particles left to this command) and reports the eps and the "
               "contact duration the code gives.",
    "audit": "For each DEM code's own conversion from an input e to its damping: the eps the code actually "
             "produces (derivation's prediction; with --measure, run in the installed codes) and the input that "
             "gives the target instead.",
}

#: One or two command lines per subcommand, the end of its ``--help``; each runs as shown
#: (``tests/interfaces/test_cli.py`` runs them, in a temporary folder).
EXAMPLES = {
    "series": ["derivation series --order 4", "derivation series --order 3 --model hertz-dashpot --criterion force"],
    "coefficients": ["derivation coefficients --order 12 --digits 40",
                     "derivation coefficients --order 4 --exact --model tsuji"],
    "verify": ["derivation verify --A 1e-6 --rho 6.3e11 --g 0.1,1,10 --order 12",
               "derivation verify --model hertz-dashpot --c 300 --k 1e9 --g 0.5,1 --criterion force --order 12"],
    "codegen": ["derivation codegen -o restitution.py", "derivation codegen --target c -o restitution.h"],
    "figures": ["derivation figures -o figures --only 3,12"],
    "calibrate": ["derivation calibrate --eps 0.9 --g 1 --rho 6.3e11 --at 0.1,10",
                  "derivation calibrate --eps 0.7 --g 0.5 --young 63e9 --poisson 0.24 --radius 0.001 "
                  "--density 2500 --for lammps"],
    "measure": ["derivation calibrate --eps 0.8 --g 1 --young 7e10 --poisson 0.3 --radius 0.01 --density 2700 "
                "--for lammps | derivation measure - --for lammps --g 1 --radius 0.01 --density 2700"],
    "audit": ["derivation audit --targets 0.5,0.9", "derivation audit --code lammps --measure --targets 0.9"],
}

__all__ = ["DESCRIPTIONS", "EXAMPLES", "SUMMARIES", "command"]


def command(name):
    """The module of the subcommand ``name`` (a key of :data:`SUMMARIES`), imported."""
    return importlib.import_module(f"{__name__}.{name}")
