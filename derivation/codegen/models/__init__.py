"""Shipped generated modules of the other named contact models (one file each, made by ``derivation codegen``).

Each is what ``derivation codegen --model NAME`` writes with default options (a slow test regenerates one and
compares bytes).  Regenerate all with ``python -m derivation.codegen.models``.
"""
