"""Recompute and certify the shipped approximants of every named model: ``python -m derivation.codegen.models``."""

from derivation.codegen import approximants, store
from derivation.model import REGISTRY

for e in REGISTRY.values():
    if e.shipped:
        path = store.path(e.model)
        store.write(path, approximants(model=e.model, use_shipped=False))
        print(path)
