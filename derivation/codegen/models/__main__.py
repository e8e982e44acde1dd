"""Regenerate the shipped modules of the other named models: ``python -m derivation.codegen.models``."""

from pathlib import Path

from derivation.codegen import generate
from derivation.model import MODELS

for name in MODELS:
    if name != "viscoelastic":
        path = Path(__file__).with_name(name.replace("-", "_") + ".py")
        path.write_text(generate(model=name), encoding="utf-8")
        print(path)
