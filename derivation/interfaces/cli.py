"""Command line: ``derivation series|coefficients|verify|codegen|figures|calibrate ...`` (CONVENTIONS.md).

Each subcommand is a module of :mod:`derivation.interfaces.commands`; this one builds the parser from them and
maps what can go wrong to the exit statuses of CONVENTIONS.md: 0 on success; 2 on bad usage or bad input,
which is a :class:`derivation.checks.InputError` (one line on standard error); 1 on an internal failure, any
other exception, reported in one line that says so; 130 after Ctrl-C.

What is checked here, once for every subcommand:

- every message is printed as one line: control characters in an echoed argument are escaped, and an echo
  longer than :data:`MAX_ECHO` characters is cut;
- a warning (numpy's, scipy's) never reaches the user: inside a command every warning is an error, and a
  floating-point failure (overflow, underflow to zero, division by zero) is reported as bad input naming the
  numeric options it was computed from (:func:`_values_typed`);
- a message naming a library variable that is not an option (``m1 must be positive``) names the numeric options typed;
- a closed or full standard output (also for ``--help``) is exit 2 with one line on standard error; a closed
  standard error leaves the exit status alone.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import warnings

from ..checks import InputError
from ..progress import enable, heartbeat
from ..version import __version__
from .commands import DESCRIPTIONS, EXAMPLES, SUMMARIES, command

__all__ = ["main", "main_entry", "one_line", "MAX_ECHO", "parser"]

#: The longest message printed; a longer one (an echoed argument of megabytes) is cut, and says so.
MAX_ECHO = 400

#: Where ``--help`` and ``--version`` write (the stream ``main`` was given), so that a failure to write shows.
_HELP = {"out": None}


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2
        raise InputError(message)

    def _print_message(self, message, file=None):
        # argparse swallows write errors (--help >/dev/full would exit 0): write to main's stream and let them show
        if message:
            (_HELP["out"] or sys.stdout).write(message)


def parser(only=None):
    """The argument parser of every subcommand (the CLI reference is generated from it).

    With ``only`` (a subcommand's name, or ``""`` for none) the other subcommands are listed by name and summary
    without their options, and their modules are not imported: what :func:`main` parses with.
    """
    p = _Parser(prog="derivation", description="Coefficient of restitution of viscoelastic spheres, derived to any order.",
                epilog="Every command exits 0, or 2 with one line on standard error naming the option at fault "
                       "(bad values, numbers beyond double precision computed from them, unreadable files, closed "
                       "or full output); a request refused is refused before the work, within about 2 s, by an "
                       "estimate (10 minutes at most for coefficients and codegen); on a terminal, work past 2 s "
                       "shows a progress bar or a line that counts the seconds.  Files are written whole or not "
                       "at all.")
    p.add_argument("--version", action="version", version=f"derivation {__version__}")
    sub = p.add_subparsers(dest="command", parser_class=_Parser)
    sub.required = True
    for name, summary in SUMMARIES.items():
        if only is None or name == only:
            command(name).add_parser(sub)
            _teach(sub.choices[name], name)
        else:
            sub.add_parser(name, help=summary)
    return p


class _Formatter(argparse.HelpFormatter):
    # paragraphs wrapped one by one; a paragraph of indented lines (the examples) kept as written
    def _fill_text(self, text, width, indent):
        return "\n\n".join(block if block.startswith("  ") else super(_Formatter, self)._fill_text(block, width, indent)
                           for block in text.split("\n\n"))


def _teach(p, name):
    """A subcommand's help: what it does first, its examples last (after its own notes)."""
    p.formatter_class = _Formatter
    p.description = DESCRIPTIONS[name]
    examples = "Examples:\n\n" + "\n".join(f"  {line}" for line in EXAMPLES[name])
    p.epilog = f"{p.epilog}\n\n{examples}" if p.epilog else examples


def _chosen(argv):
    """The subcommand ``argv`` names (its first word that is not an option), ``""`` for none."""
    for token in argv:
        if not token.startswith("-"):
            return token if token in SUMMARIES else ""
        if token == "--":
            return ""
    return ""


def one_line(text, limit=MAX_ECHO):
    r"""``text`` as one printable line: control characters escaped, cut after ``limit`` characters.

    Examples
    --------
    >>> one_line("--model: unknown 'a=1\nb=2'")
    "--model: unknown 'a=1\\nb=2'"
    >>> len(one_line("x" * 10_000)) <= 400 + 40
    True
    """
    text = "".join(c if c.isprintable() else repr(c)[1:-1] for c in str(text))
    if len(text) > limit:
        text = text[:limit] + f"... ({len(text) - limit} more characters)"
    return text


class _Erasing:
    """The output stream, erasing the progress line before each write (both may be the same terminal)."""

    def __init__(self, stream, clear):
        self._stream, self._clear = stream, clear

    def write(self, text):
        self._clear()
        return self._stream.write(text)

    def __getattr__(self, name):
        return getattr(self._stream, name)


class _Sink:
    """Standard error when it is closed: nothing can be said, the exit status still tells."""

    def write(self, text):
        return len(text)

    def flush(self):
        pass


def _values_typed(argv):
    """The numeric options typed (``the values of --g=1e300, --k=1e300``), which a floating-point failure or a
    refused intermediate value was computed from: all of them, since the failure does not say which one."""
    found = []
    argv = [str(a) for a in argv]
    for i, token in enumerate(argv):
        if not token.startswith("--"):
            continue
        flag, eq, value = token.partition("=")
        if not eq:
            if i + 1 >= len(argv):
                continue
            value = argv[i + 1]
        if any(_is_number(item) for item in value.split(",")):
            found.append(f"{flag}={value}")
    return "the values of " + ", ".join(found) if found else "the values given"


def _is_number(text):
    try:
        return math.isfinite(float(text))
    except ValueError:
        return False


def _name_the_option(exc, argv):
    """An error about a library variable (``m1 must be positive``: its :attr:`~derivation.checks.InputError.name`
    is not an option), which the user never typed, gets the options it was computed from named."""
    message = str(exc)
    name = exc.name
    if name and not name.startswith("-") and "--" not in message \
            and message.startswith(tuple(f"{name} {verb} " for verb in ("must", "is", "has"))):
        return f"{_values_typed(argv)}: {message} (computed from the values given)"
    return message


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
    out = sys.stdout if out is None else out
    err = sys.stderr if err is None else err
    err = _Sink() if err is None else err
    argv = sys.argv[1:] if argv is None else [str(a) for a in argv]

    def say(text):
        try:
            err.write(one_line(text) + "\n")
            err.flush()
        except (OSError, ValueError):  # standard error full or closed: the exit status still tells
            pass

    if out is None:  # started with standard output closed (>&-)
        say("derivation: error: standard output is closed")
        return 2
    _HELP["out"] = out
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # numpy's and scipy's warnings are failures to check for, never printed
            try:
                args = parser(_chosen(argv)).parse_args(argv)
                with heartbeat(f"derivation {args.command}") as clear:  # on a terminal: a line after 2 s of work
                    command(args.command).run(args, _Erasing(out, clear))
            except SystemExit as exc:  # --help / --version: what they wrote must reach the output
                out.flush()
                return int(exc.code or 0)
            out.flush()
        return 0
    except InputError as exc:
        say(f"derivation: error: {_name_the_option(exc, argv)}")
        return 2
    except KeyboardInterrupt:
        say("derivation: interrupted")
        return 130
    except BrokenPipeError:  # the reader went away (| head)
        return 0
    except (OverflowError, ZeroDivisionError, FloatingPointError, RuntimeWarning) as exc:
        # a number beyond double precision, computed from one of the inputs: bad input, named
        what = str(exc).strip("()") or type(exc).__name__
        say(f"derivation: error: {_values_typed(argv)}: the values give a number beyond double precision "
            f"({type(exc).__name__}: {what})")
        return 2
    except OSError as exc:  # standard output full or closed
        say(f"derivation: error: cannot write the output: {exc.strerror or exc}")
        return 2
    except RecursionError as exc:  # pragma: no cover - a nested input the readers did not refuse
        say(f"derivation: internal error: RecursionError: {exc}")
        return 1
    except Exception as exc:  # an internal failure: one line that says so, never a traceback
        say(f"derivation: internal error: {type(exc).__name__}: {exc}")
        return 1
    finally:
        _HELP["out"] = None


def main_entry():  # pragma: no cover - console script
    """Entry point of the ``derivation`` console script: progress bars on a terminal, clean exits."""
    enable()
    status = main()
    if sys.stdout is not None:
        try:
            sys.stdout.flush()
        except BrokenPipeError:
            status = 0
        except (OSError, ValueError) as exc:
            if sys.stderr is not None:
                try:
                    sys.stderr.write(f"derivation: error: cannot write the output: {getattr(exc, 'strerror', None) or exc}\n")
                    sys.stderr.flush()
                except (OSError, ValueError):
                    pass
            status = 2
    # nothing left for the interpreter to flush at exit (no second error message)
    for stream in (sys.stdout, sys.stderr):
        try:
            if stream is not None:
                devnull = os.open(os.devnull, os.O_WRONLY)
                os.dup2(devnull, stream.fileno())
        except (OSError, ValueError):
            pass
    sys.exit(status)
