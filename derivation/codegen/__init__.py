"""Code generation: fast standalone epsilon(g) and collision-time code.

One generator per target, registered in :data:`TARGETS`; each renders an
approximant (:mod:`derivation.codegen.approximation`) and its certificate as a
header, a data block and a runtime copied verbatim (``runtime.py``,
``runtime.h``).

The certified approximants of every named model ship inside the package as data
(``derivation/data/approximants/<model>.json``, :mod:`derivation.codegen.store`;
a test recomputes them and compares): :func:`model_module` evaluates them with
the runtime, and :func:`generate` with a model's default options renders its
``.py`` or ``.h`` from them without recomputing anything.

Evaluating a shipped module needs the store and the runtime only: the names that generate a module
(:func:`generate`, :func:`approximants`, :func:`options`, :data:`TARGETS`, ...) live in
:mod:`derivation.codegen.generation` and are loaded from it on first use (PEP 562), so that a program that only
evaluates does not import the code that builds and certifies approximants.

Examples
--------
>>> sorted(TARGETS)
['c', 'python']
>>> m = default_module()
>>> m.U_MAX, round(m.epsilon_u(0.5), 12)
(2.0, 0.573824628665)
"""

from __future__ import annotations

import importlib
import types

from ..model import REGISTRY, VISCOELASTIC
from . import store

__all__ = ["TARGETS", "generate", "approximants", "DEFAULTS", "U_MAX_LIMIT", "default_module",
           "load_module", "regenerate_command", "model_module", "options", "shipped_models", "refuse_before_work"]

#: The names of :mod:`derivation.codegen.generation` this package gives, each loaded on first use.
_GENERATION = ("TARGETS", "generate", "approximants", "DEFAULTS", "U_MAX_LIMIT", "regenerate_command", "options",
               "refuse_before_work", "TRAP_MARGIN", "TAIL_MINUTES", "MAX_MINUTES", "MAX_PROBE_TERMS", "TOL_MIN",
               "MAX_SERIES_TERMS", "SOFT_A_MINUS_B", "SOFT_U_MAX_FORCE")


def __getattr__(name):
    if name in _GENERATION:
        value = getattr(importlib.import_module(".generation", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_GENERATION))


def model_module(model):
    """The shipped approximants of a named contact model as a module (:func:`derivation.codegen.store.module`),
    or None.

    The module has the API of a file that :func:`generate` writes: ``epsilon_u``, ``duration_u``,
    ``collision_time_u`` and ``epsilon`` and ``collision_time`` in the model's parameters.  Members given as
    ``a=P,b=Q`` have none.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> m = model_module(model_from("tsuji"))
    >>> m.MODEL["b"], m.PARAMETERS, round(m.epsilon_u(0.5), 9)
    ('1/4', ('c', 'k'), 0.486396675)
    """
    return store.module(model)


def default_module():
    """The shipped module of the paper's law (:func:`model_module` of it): certified to 1e-12 for every
    ``u >= 0``, both criteria.

    This is the code path behind :func:`derivation.epsilon` and :func:`derivation.collision_time` for the paper's
    law.
    """
    return model_module(VISCOELASTIC)


def shipped_models():
    """The names of the models that have shipped, certified approximants (their :attr:`derivation.model.Entry.shipped`).

    Examples
    --------
    >>> shipped_models()
    ('viscoelastic', 'tsuji', 'hertz-dashpot', 'linear', 'hunt-crossley')
    """
    return tuple(name for name, e in REGISTRY.items() if e.shipped)


def load_module(source, name="derivation_generated"):
    """Import the source of a generated Python module from memory (no file is written).

    Examples
    --------
    >>> m = load_module("U_MAX = 1.0")
    >>> m.U_MAX
    1.0
    """
    module = types.ModuleType(name)
    exec(compile(source, f"<{name}>", "exec"), module.__dict__)
    return module
