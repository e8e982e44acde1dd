"""One way down: ground -> stages -> arbiter -> codegen -> applications -> interfaces.

Every import in the package, at the top of a module or inside a function, goes to the same layer or a lower one.
Imports inside functions are kept for heavy third-party modules only (sympy, scipy, matplotlib and the notebook
tools), each with its reason in a comment on the line; everything else is imported at the top of the module.
"""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[2] / "derivation"

#: the package's layers, lowest first; the package face (``derivation/__init__.py``, ``__main__``) is on top
LAYERS = ("ground", "stages", "arbiter", "codegen", "applications", "interfaces", "face")
GROUND = {"checks", "model", "adhesion", "version", "progress"}
#: third-party modules that may be imported inside a function (their import costs time that most calls never need)
HEAVY = {"sympy", "scipy", "matplotlib", "nbformat", "nbclient", "multiprocessing", "mpl_toolkits", "tqdm"}


def layer_of(dotted):
    """The layer of a module ``derivation.x.y`` (None for modules outside the package)."""
    parts = dotted.split(".")
    if parts[0] != "derivation":
        return None
    if len(parts) == 1 or parts[1] in ("__main__",):
        return "face"
    if parts[1] in GROUND:
        return "ground"
    if parts[1] == "data":
        return "ground"
    # a name of the package face itself (``from .. import __version__``)
    return parts[1] if parts[1] in LAYERS else "face"


def modules():
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        yield path, ".".join(parts), path.name == "__init__.py"


def imports(path, dotted, is_package):
    """``(line, target module, inside a function, source line)`` of every import in the file."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    lines = path.read_text(encoding="utf-8").splitlines()
    package = dotted if is_package else dotted.rsplit(".", 1)[0]
    found = []

    def visit(node, in_function):
        for child in ast.iter_child_nodes(node):
            inner = in_function or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda))
            if isinstance(child, ast.Import):
                for alias in child.names:
                    found.append((child.lineno, alias.name, in_function, lines[child.lineno - 1]))
            elif isinstance(child, ast.ImportFrom):
                if child.level:
                    base = package.split(".")
                    base = base[: len(base) - (child.level - 1)]
                    target = ".".join(base + ([child.module] if child.module else []))
                else:
                    target = child.module
                if child.level and not child.module:  # from . import x: x is a module of that package
                    for alias in child.names:
                        found.append((child.lineno, f"{target}.{alias.name}", in_function, lines[child.lineno - 1]))
                else:
                    found.append((child.lineno, target, in_function, lines[child.lineno - 1]))
            visit(child, inner)

    visit(tree, False)
    return found


ALL = [(path, dotted, imp) for path, dotted, pkg in modules() for imp in imports(path, dotted, pkg)]


def test_the_walk_sees_the_package():
    names = {dotted for _, dotted, _ in modules()}
    assert {"derivation.stages.series", "derivation.interfaces", "derivation.model"} <= names
    assert len(ALL) > 100


def test_no_import_goes_up_a_layer():
    bad = []
    for path, dotted, (line, target, _, _) in ALL:
        here, there = layer_of(dotted), layer_of(target)
        if there is not None and LAYERS.index(there) > LAYERS.index(here):
            bad.append(f"{path.relative_to(PACKAGE.parent)}:{line}: {here} imports {target} ({there})")
    assert not bad, "\n".join(bad)


#: The runtime of the generated modules is a standalone program (numpy only, no layer of the package), copied
#: verbatim into every generated file; its lazy imports (``os`` and ``concurrent.futures``) serve only its thread
#: pool and are left as the generated files have them.
STANDALONE = {"derivation.codegen.runtime"}


def _standalone(dotted):
    return dotted in STANDALONE


def test_imports_inside_functions_are_heavy_third_party_with_a_reason():
    bad = []
    for path, dotted, (line, target, inside, text) in ALL:
        if not inside or _standalone(dotted):
            continue
        top = target.split(".")[0]
        if top not in HEAVY or "#" not in text:
            bad.append(f"{path.relative_to(PACKAGE.parent)}:{line}: {text.strip()}")
    assert not bad, f"{len(bad)} imports inside functions:\n" + "\n".join(bad)


@pytest.mark.parametrize("dotted, layer", [("derivation.model", "ground"), ("derivation.stages.series", "stages"),
                                           ("derivation.interfaces.cli", "interfaces"), ("derivation", "face"),
                                           ("numpy", None)])
def test_layer_of(dotted, layer):
    assert layer_of(dotted) == layer
