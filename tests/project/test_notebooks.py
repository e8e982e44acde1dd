"""The notebooks as stored: without outputs.

They are executed once per run, where the site is built (``tests/project/test_docs.py``, fixture ``site``:
myst-nb runs each in a fresh kernel with ``nb_execution_raise_on_error``, so a cell that raises fails the build),
and checked there: ``test_every_notebook_page_shows_its_figures`` asserts that every cell calling a ``figure_*``
function shows a PNG image on its page.
"""

import pathlib

import pytest

nbformat = pytest.importorskip("nbformat")

NOTEBOOKS = sorted((pathlib.Path(__file__).resolve().parents[2] / "notebooks").glob("*.ipynb"))


def test_every_notebook_is_stored_without_outputs():
    assert NOTEBOOKS
    for path in NOTEBOOKS:
        nb = nbformat.read(path, as_version=4)
        assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code"), path.name
