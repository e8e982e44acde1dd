"""Regenerate the shipped module of every named model: ``python -m derivation.codegen.models``."""

from derivation.codegen import SHIPPED, generate, shipped_path

for name in SHIPPED:
    path = shipped_path(name)
    path.write_text(generate(model=name, use_shipped=False), encoding="utf-8")
    print(path)
