"""The subcommands of ``derivation``, one module each: ``add_parser(sub)`` declares its options, ``run(args, out)``
parses what the library does not, calls the library and renders the result."""

from . import audit, calibrate, codegen, coefficients, figures, measure, series, verify

#: The subcommands in the order ``derivation --help`` lists them.
COMMANDS = {m.NAME: m for m in (series, coefficients, verify, codegen, figures, calibrate, measure, audit)}

__all__ = ["COMMANDS"]
