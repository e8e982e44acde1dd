import io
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


@pytest.fixture
def cli():
    return run_cli


@pytest.fixture
def cli_process():
    return run_cli_process
