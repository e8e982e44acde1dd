"""The shipped approximants of the named contact models, as modules: ``from derivation.codegen.models import tsuji``.

Each name is the :attr:`derivation.model.Entry.shipped` stem of a model (``viscoelastic``, ``tsuji``,
``hertz_dashpot``, ``linear``, ``hunt_crossley``); the module is its data file evaluated by the runtime
(:func:`derivation.codegen.store.module`), with the API of the file ``derivation codegen --model NAME`` writes.
Recompute every data file with ``python -m derivation.codegen.models``.
"""

import sys

from ...model import REGISTRY
from .. import store

__all__ = sorted(e.shipped for e in REGISTRY.values() if e.shipped)


def __getattr__(name):
    for e in REGISTRY.values():
        if e.shipped == name:
            m = store.module(e.model)
            sys.modules.setdefault(m.__name__, m)
            return m
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
