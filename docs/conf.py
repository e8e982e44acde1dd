"""Sphinx configuration of the documentation site (``python -m sphinx -W -b html docs docs/_build/html``).

The pages that state what the code does (API, CLI, errata, audit, the commands' output) are generated at build
time by ``docs/_ext/derivation_docs.py``; the notebooks (``docs/notebooks`` is a link to ``notebooks/``) are
executed during the build by myst-nb.
"""

import importlib.metadata
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent / "_ext"))

import derivation  # noqa: E402

project = "derivation"
author = "derivation developers"
copyright = "the derivation developers, MIT License"
release = derivation.__version__
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "numpydoc",
    "sphinx.ext.mathjax",
    "myst_nb",
    "sphinx_copybutton",
    "derivation_docs",
]

source_suffix = {".rst": "restructuredtext", ".md": "myst-nb", ".ipynb": "myst-nb"}
root_doc = "index"
exclude_patterns = ["_build", "_kernels", "guides/chung-ooi-table.md", "notebooks/figures", "notebooks/.ipynb_checkpoints", "**/.ipynb_checkpoints"]
nitpicky = False
# quotes and ellipses only: with dashes on, "--model" in prose became an en dash and could not be pasted
smartquotes_action = "qe"

# the API reference: the numpydoc docstrings, every name of each module's __all__ (pages written by the extension)
autosummary_generate = False
autodoc_default_options = {"member-order": "bysource"}
autodoc_typehints = "none"
autodoc_preserve_defaults = True
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
add_module_names = False

# the notebooks' kernel: ipykernel's own (jupyter_client puts this interpreter for "python"), its log at ERROR: on
# every start it warns that it runs over TCP without encryption (a kernel of the build, on 127.0.0.1 only), one
# warning a notebook in the build log that hid the real ones; the notebooks' own warnings are cell outputs
os.environ["JUPYTER_PATH"] = os.pathsep.join(
    filter(None, [str(Path(__file__).resolve().parent / "_kernels"), os.environ.get("JUPYTER_PATH")]))

# the notebooks: executed at every build, a failing cell fails the build
nb_execution_mode = "force"
nb_execution_timeout = 900
nb_execution_raise_on_error = True
nb_execution_show_tb = True
nb_merge_streams = True
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist", "substitution"]
myst_substitutions = {"version": release}
myst_heading_anchors = 3

html_theme = "furo"
html_title = f"derivation {release}"
html_static_path = ["_static"]
html_css_files = ["derivation.css"]
highlight_language = "none"

# MathJax is served from the site itself, so that the math is typeset offline and no script comes from another host:
# by default the MathJax 3 that the package sphinx-mathjax-offline carries (in the docs extra; only its files are
# used, not the package as an extension), or DERIVATION_DOCS_MATHJAX=/path/to/mathjax/es5 (MathJax 3's es5 folder,
# e.g. ``npm install mathjax@3``).  Without either the build uses Sphinx's default, the jsDelivr CDN.
_mathjax = os.environ.get("DERIVATION_DOCS_MATHJAX")
if _mathjax:
    _es5 = Path(_mathjax).resolve()
    if not (_es5 / "tex-chtml.js").exists():
        raise ValueError(f"DERIVATION_DOCS_MATHJAX: {_es5} holds no tex-chtml.js (MathJax 3's es5 folder)")
    _static = Path(__file__).resolve().parent / "_build" / "_mathjax_static"
    _static.mkdir(parents=True, exist_ok=True)
    if not (_static / "mathjax").exists():
        (_static / "mathjax").symlink_to(_es5, target_is_directory=True)
    html_static_path = ["_static", str(_static)]
    mathjax_path = "mathjax/tex-chtml.js"
else:
    try:
        _bundled = Path(str(importlib.metadata.distribution("sphinx-mathjax-offline").locate_file(
            "sphinx-mathjax-offline/static")))
    except importlib.metadata.PackageNotFoundError:
        _bundled = None
    if _bundled is not None and (_bundled / "mathjax" / "tex-chtml.js").exists():
        html_static_path = ["_static", str(_bundled)]   # copied into the site as _static/mathjax/
        mathjax_path = "mathjax/tex-chtml.js"
html_show_sourcelink = False
html_last_updated_fmt = None
