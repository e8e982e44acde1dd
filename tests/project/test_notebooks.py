"""Every notebook runs from top to bottom, and every cell that draws a figure shows it.

The notebooks are stored without outputs; nbclient executes each in a fresh
kernel (the way Jupyter does, with matplotlib's inline backend), and the test
asserts that each cell calling a ``figure_*`` function produced a PNG image.
"""

import pathlib
import re

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")

NOTEBOOKS = sorted((pathlib.Path(__file__).resolve().parents[2] / "notebooks").glob("*.ipynb"))
FIGURE_CALL = re.compile(r"^\s*fig\w* = figure_\w+\(", re.M)


@pytest.mark.slow
@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_runs_and_shows_its_figures(path):
    nb = nbformat.read(path, as_version=4)
    nbclient.NotebookClient(nb, timeout=180, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}}
                            ).execute()
    figure_cells = [c for c in nb.cells if c.cell_type == "code" and FIGURE_CALL.search(c.source)]
    assert figure_cells or path.name == "05_errata.ipynb", "a notebook without figures"
    for cell in figure_cells:
        images = [o for o in cell.get("outputs", []) if "image/png" in o.get("data", {})]
        assert images, f"no figure shown by cell: {cell.source[:80]!r}"


def test_every_notebook_is_stored_without_outputs():
    for path in NOTEBOOKS:
        nb = nbformat.read(path, as_version=4)
        assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code"), path.name
