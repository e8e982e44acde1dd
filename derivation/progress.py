"""Progress bars for long work: tqdm on standard error, only when switched on and stderr is a terminal.

The command line switches them on (:func:`enable`); library calls stay silent
unless the caller does the same.  Without tqdm installed, or when standard
error is not a terminal, :func:`bar` returns the iterable unchanged.

Examples
--------
>>> list(bar(range(3), desc="work"))
[0, 1, 2]
"""

from __future__ import annotations

import sys

__all__ = ["enable", "bar", "enabled"]

_STATE = {"on": False}


def enable(on=True):
    """Show progress bars from now on (if standard error is a terminal and tqdm is installed)."""
    _STATE["on"] = bool(on)


def enabled():
    """Whether :func:`bar` would draw a bar now."""
    if not _STATE["on"]:
        return False
    try:
        return sys.stderr.isatty()
    except (AttributeError, ValueError):
        return False


def bar(iterable, total=None, desc=None):
    """``iterable`` wrapped in a tqdm bar on standard error when :func:`enabled`, else unchanged."""
    if not enabled():
        return iterable
    try:
        from tqdm import tqdm  # heavy: a bar is drawn only on a terminal; its import would cost every call
    except ImportError:  # pragma: no cover - tqdm is a dependency; stay silent without it
        return iterable
    return tqdm(iterable, total=total, desc=desc, file=sys.stderr, leave=False, dynamic_ncols=True)
