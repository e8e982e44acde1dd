import io
import os
import re
import subprocess
import sys
from pathlib import Path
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


def _wants_site(config):
    """Whether this run will read the built site: the whole suite or test_docs.py, slow tests not left out."""
    import importlib.util

    from tests.project.site_build import ROOT

    option = config.option
    if getattr(option, "collectonly", False) or "not slow" in (option.markexpr or "") or option.keyword:
        return False
    if any(importlib.util.find_spec(name) is None for name in ("sphinx", "myst_nb")):
        return False
    target = ROOT / "tests" / "project" / "test_docs.py"
    paths = [Path(str(a).split("::")[0]).resolve() for a in (config.args or [])] or [ROOT]
    return any(p == target or p in target.parents for p in paths)


def pytest_configure(config):
    """Start the site build for the run in the controlling process, before the workers exist: it then runs beside
    them (tests/project/site_build.py), and the workers inherit where it goes."""
    if hasattr(config, "workerinput") or not _wants_site(config):
        return
    import tempfile

    from tests.project import site_build

    out = Path(tempfile.mkdtemp(prefix="derivation-site-"))
    config.stash[_SITE] = (site_build.start(out), out)
    os.environ[site_build.ENV] = str(out)


def pytest_unconfigure(config):
    started = config.stash.get(_SITE, None)
    if started is not None:
        import shutil

        from tests.project import site_build

        process, out = started
        site_build.stop(process)
        os.environ.pop(site_build.ENV, None)
        shutil.rmtree(out, ignore_errors=True)


_SITE = pytest.StashKey()


#: Docstring examples of seconds each (an mpmath integration, a bisection of integrations, a search over laws):
#: run by the whole suite, left out of the fast subset (``-m "not slow"``) like the slow tests.
SLOW_DOCTESTS = frozenset({
    "derivation.arbiter.verification.compare_mp",
    "derivation.arbiter.verification.radius_of_convergence",
    "derivation.arbiter.integration.collide_scaled_mp",
    "derivation.applications.adhesion.calibrate_dmt_from_sticking",
    "derivation.applications.adhesion.calibrate_contact_from_sticking",
    "derivation.applications.adhesion.eps_curve",
    "derivation.applications.dem.yade.yade_dmt",
    "derivation.stages.survey",
    "derivation.stages.survey.survey",
    "derivation.codegen.approximation.build",
    "derivation.stages.closed_forms.search_closed_form",
    "derivation.arbiter.verification.series_values",
    "derivation.applications.adhesion.calibrate_contact",
    "derivation.applications.adhesion.predict_adhesive",
    "derivation.applications.dem.lammps.lammps_dmt",
    "derivation.applications.dem.kratos.kratos_dmt",
    "derivation.applications.dem.liggghts.liggghts_cohesion",
})


#: How many cases of a parametrized test the fast subset runs (the first ones, in the order they are written):
#: every test function runs there, the whole table of cases in the suite.
FAST_CASES = 3


@pytest.hookimpl(tryfirst=True)  # before -m deselects
def pytest_collection_modifyitems(config, items):
    """The slow docstring examples and the cases of a parametrized test beyond its first :data:`FAST_CASES` get the
    mark ``slow`` (the fast subset ``-m "not slow"`` runs each test function, the suite every case).  The slow tests
    run first.  The tests that read the built site (fixture ``site`` of ``tests/project/test_docs.py``: the build
    executes the notebooks, two minutes) go first and to one worker (``--dist loadgroup``, group ``site``)."""
    seen = {}
    for item in items:
        if isinstance(item, pytest.DoctestItem) and item.name in SLOW_DOCTESTS:
            item.add_marker(pytest.mark.slow)
        if getattr(item, "callspec", None) is not None and item.get_closest_marker("slow") is None:
            # a parametrized test: its first FAST_CASES cases are in the fast subset, every case in the suite
            key = (item.path, item.cls, item.originalname)
            seen[key] = seen.get(key, 0) + 1
            if seen[key] > FAST_CASES:
                item.add_marker(pytest.mark.slow)
    site = [item for item in items if "site" in getattr(item, "fixturenames", ())]
    if not site:
        return
    for item in site:
        item.add_marker(pytest.mark.xdist_group("site"))
    chosen = set(map(id, site))
    rest = [item for item in items if id(item) not in chosen]
    # then the slow tests, then the quick ones: the workers share out the long ones first and end on small ones
    # together, instead of one waiting for the other's last long test
    # the site's readers first, on one worker (measured: 6:16 for the suite; with the readers last, while the
    # build started for the run went on beside both workers, 7:07: three busy processes on two cores cost 13 % more
    # CPU time); then the slow tests, then the quick ones
    items[:] = site + [i for i in rest if i.get_closest_marker("slow")] + [i for i in rest if not i.get_closest_marker("slow")]
