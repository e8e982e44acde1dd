"""Command line: ``derivation series|coefficients|verify|codegen|figures|calibrate ...`` (CONVENTIONS.md).

Each subcommand is a module of :mod:`derivation.interfaces.commands`; this one builds the parser from them and
maps what can go wrong to the exit statuses of CONVENTIONS.md: 0 on success; 2 on bad usage or bad input,
which is a :class:`derivation.checks.InputError` and nothing else (one line on standard error); 1 on an
internal failure, any other exception, reported in one line that says so; 130 after Ctrl-C.
"""

from __future__ import annotations

import argparse
import os
import sys

from ..checks import InputError
from ..progress import enable
from ..version import __version__
from .commands import COMMANDS

__all__ = ["main", "main_entry"]


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2
        raise InputError(message)


def parser():
    """The argument parser of every subcommand (the CLI reference is generated from it)."""
    p = _Parser(prog="derivation", description="Coefficient of restitution of viscoelastic spheres, derived to any order.")
    p.add_argument("--version", action="version", version=f"derivation {__version__}")
    sub = p.add_subparsers(dest="command", parser_class=_Parser)
    sub.required = True
    for command in COMMANDS.values():
        command.add_parser(sub)
    return p


def main(argv=None, out=None, err=None):
    """Run the command line; return the exit status.

    Examples
    --------
    >>> import io
    >>> buf = io.StringIO()
    >>> main(["series", "--order", "2.5"], out=buf)
    0
    >>> print(buf.getvalue().splitlines()[1])
    eta = - 4/15 alpha v^(1/5) Theta^(3/2) - 4/35 Theta^(5/2)
    >>> main(["series", "--order", "1e1"], err=io.StringIO())
    2
    """
    out = out or sys.stdout
    err = err or sys.stderr
    try:
        args = parser().parse_args(argv)
        COMMANDS[args.command].run(args, out)
        out.flush()
        return 0
    except InputError as exc:
        err.write(f"derivation: error: {exc}\n")
        return 2
    except SystemExit as exc:  # --help / --version
        return int(exc.code or 0)
    except KeyboardInterrupt:
        err.write("derivation: interrupted\n")
        return 130
    except BrokenPipeError:  # pragma: no cover - the reader went away (| head)
        return 0
    except OSError as exc:  # standard output full or closed
        err.write(f"derivation: error: cannot write the output: {exc.strerror or exc}\n")
        return 2
    except Exception as exc:  # an internal failure: one line that says so, never a traceback
        err.write(f"derivation: internal error: {type(exc).__name__}: {exc}\n")
        return 1


def main_entry():  # pragma: no cover - console script
    """Entry point of the ``derivation`` console script: progress bars on a terminal, clean exits."""
    enable()
    status = main()
    try:
        sys.stdout.flush()
    except BrokenPipeError:
        status = 0
    except OSError as exc:
        sys.stderr.write(f"derivation: error: cannot write the output: {exc.strerror or exc}\n")
        status = 2
    # nothing left for the interpreter to flush at exit (no second error message)
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass
    sys.exit(status)
