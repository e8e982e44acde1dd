"""Progress bars for long work: tqdm on standard error, only when switched on and stderr is a terminal.

The command line switches them on (:func:`enable`); library calls stay silent
unless the caller does the same.  Without tqdm installed, or when standard
error is not a terminal, :func:`bar` returns the iterable unchanged.

Work that has no bar of its own still shows that it runs: inside :func:`heartbeat` (the command line wraps
every subcommand in one) a line ``derivation codegen: working, 12 s`` appears on the terminal after
:data:`QUIET_SECONDS` and is updated every second while no bar is drawn, then erased.

Examples
--------
>>> list(bar(range(3), desc="work"))
[0, 1, 2]
"""

from __future__ import annotations

import contextlib
import os
import sys
import threading
import time

__all__ = ["enable", "bar", "enabled", "heartbeat", "busy", "QUIET_SECONDS"]

#: Seconds of work before :func:`heartbeat` says anything (a request answered sooner shows nothing).
QUIET_SECONDS = 2.0

_STATE = {"on": False, "bars": 0}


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
    try:
        wide = os.get_terminal_size(sys.stderr.fileno()).columns > 0
    except (AttributeError, OSError, ValueError):
        wide = False
    if not wide:  # a terminal that reports no width (a bare pty): tqdm draws nothing there, the heartbeat does
        return iterable
    return tqdm(iterable, total=total, desc=desc, file=sys.stderr, leave=False, dynamic_ncols=True)


def _bars_drawn():
    tqdm_module = sys.modules.get("tqdm.std")  # bars open now (tqdm keeps them); none if tqdm was never imported
    return _STATE["bars"] + (len(getattr(tqdm_module.tqdm, "_instances", ())) if tqdm_module else 0)


@contextlib.contextmanager
def busy():
    """Mark the terminal's line as taken (a bar, or worker processes drawing theirs): :func:`heartbeat` waits."""
    _STATE["bars"] += 1
    try:
        yield
    finally:
        _STATE["bars"] -= 1


@contextlib.contextmanager
def heartbeat(label):
    """While the block runs longer than :data:`QUIET_SECONDS`, show ``label: working, N s`` on the terminal
    (updated every second, erased at the end) whenever no bar is drawn; nothing when :func:`enabled` is false.
    The block gets a function that erases the line, to call before writing other output to the terminal.

    Examples
    --------
    >>> with heartbeat("derivation series"):
    ...     pass
    """
    if not enabled():
        yield _nothing
        return
    stop = threading.Event()
    shown = [False]  # whether the line is on the terminal now
    lock = threading.Lock()

    def clear():  # erase the line (before other output reaches the terminal)
        with lock:
            if shown[0]:
                try:
                    sys.stderr.write("\r\x1b[K")
                    sys.stderr.flush()
                except (OSError, ValueError):
                    pass
                shown[0] = False

    def beat():
        start = time.monotonic()
        if stop.wait(QUIET_SECONDS):
            return
        while not stop.is_set():
            if _bars_drawn() == 0:
                with lock:
                    try:
                        sys.stderr.write(f"\r{label}: working, {time.monotonic() - start:.0f} s\x1b[K")
                        sys.stderr.flush()
                        shown[0] = True
                    except (OSError, ValueError):
                        return
            stop.wait(1.0)

    thread = threading.Thread(target=beat, name="derivation-heartbeat", daemon=True)
    thread.start()
    try:
        yield clear
    finally:
        stop.set()
        thread.join()
        clear()


def _nothing():
    pass
