import subprocess
import sys

import pytest


def run_cli(*args, timeout=300):
    """Run ``python -m derivation ARGS`` in a subprocess; return the CompletedProcess."""
    return subprocess.run([sys.executable, "-m", "derivation", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout)


@pytest.fixture
def cli():
    return run_cli
