import io
import re
import subprocess
import sys
from types import SimpleNamespace

import pytest

from derivation.interfaces import cli as _cli


def run_cli(*args, timeout=300):
    """Run the command line in-process; returns ``returncode``, ``stdout`` and ``stderr`` like a subprocess."""
    out, err = io.StringIO(), io.StringIO()
    code = _cli.main([str(a) for a in args], out=out, err=err)
    return SimpleNamespace(returncode=code, stdout=out.getvalue(), stderr=err.getvalue())


def run_cli_process(*args, timeout=300):
    """Run ``python -m derivation ARGS`` in a subprocess (for what only a real process shows)."""
    return subprocess.run([sys.executable, "-m", "derivation", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout)


_NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")


def same_up_to_rounding(a, b, tol=1e-12):
    """Whether two texts are identical except for numbers that differ by at most ``tol`` (relative above 1,
    absolute below): what direct integration gives differs in its last bits between CPUs (the
    shipped modules' certificates and Chebyshev tails, recomputed on another machine, moved by 1e-15), and the
    recorded outputs must not depend on the machine that wrote them.

    >>> same_up_to_rounding("eps = 0.8000000000001 (u = 2)", "eps = 0.8000000000000 (u = 2)")
    True
    >>> same_up_to_rounding("eps = 0.81", "eps = 0.80"), same_up_to_rounding("a 1", "b 1")
    (False, False)
    """
    if a == b:
        return True
    if _NUMBER.split(a) != _NUMBER.split(b):
        return False
    for x, y in zip(_NUMBER.findall(a), _NUMBER.findall(b), strict=True):
        if x != y and abs(float(x) - float(y)) > tol * max(1.0, abs(float(x)), abs(float(y))):
            return False
    return True


@pytest.fixture
def cli():
    return run_cli


@pytest.fixture
def cli_process():
    return run_cli_process


def pytest_collection_modifyitems(config, items):
    """The tests that read the built site (fixture ``site`` of ``tests/project/test_docs.py``: the build executes the
    notebooks, two minutes) go first and to one worker (``--dist loadgroup``, group ``site``): the build starts at
    once, beside the rest of the suite, and runs once."""
    site = [item for item in items if "site" in getattr(item, "fixturenames", ())]
    if not site:
        return
    for item in site:
        item.add_marker(pytest.mark.xdist_group("site"))
    chosen = set(map(id, site))
    items[:] = site + [item for item in items if id(item) not in chosen]
