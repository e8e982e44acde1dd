"""The shipped approximants as data: one JSON file per named model, read by the one runtime.

A file ``derivation/data/approximants/<model>.json`` holds, for each criterion, the approximant
(:class:`derivation.codegen.approximation.Approximant`: its pieces, its tail pieces, its options) and its
certificate (the errors measured against direct integration), plus the version and the command that made them.
:func:`module` evaluates it with :mod:`derivation.codegen.runtime`, the code that every generated Python module
carries; :func:`derivation.codegen.generate` renders the standalone ``.py`` and ``.h`` from the same data.

Non-finite numbers (the last piece of a tail ends at u = inf) are written as the strings ``"inf"`` and ``"nan"``,
so that the files are strict JSON.

Examples
--------
>>> from derivation.model import MODELS
>>> data = read(MODELS["tsuji"])
>>> data["model"], sorted(data["criteria"])
({'name': 'tsuji', 'a': '3/2', 'b': '1/4'}, ['force', 'xi'])
>>> m = module(MODELS["tsuji"])
>>> m.PARAMETERS, round(m.epsilon_u(0.5), 9)
(('c', 'k'), 0.486396675)
"""

from __future__ import annotations

import functools
import importlib.util
import json
import math
import types
from pathlib import Path

from ..model import REGISTRY, entry
from . import python_target, runtime
from .pieces import Approximant, Piece

__all__ = ["FORMAT", "FOLDER", "path", "as_data", "variants", "read", "write", "module"]

#: The layout's version, written in every file.
FORMAT = 1
#: Where the shipped files are.
FOLDER = Path(__file__).resolve().parents[1] / "data" / "approximants"

_CERTIFICATE = ("eps", "collision_time", "points", "strong_eps", "strong_collision_time", "strong_points",
                "strong_u")


def path(model):
    """The data file of the named ``model``'s shipped approximants, or None for a model without (``a=P,b=Q``)."""
    name = entry(model).shipped
    return None if name is None else FOLDER / f"{name}.json"


def _number(x):
    if isinstance(x, int):
        return x  # the counts of points
    x = float(x)
    return x if math.isfinite(x) else repr(x)  # 'inf', '-inf', 'nan'


def _floats(xs):
    return [_number(x) for x in xs]


def _float(x):
    return float(x) if isinstance(x, str) else x


def as_data(variants, version, command):
    """The JSON-ready dict of ``{criterion: (Approximant, certificate)}`` made by ``version`` with ``command``.

    Parameters
    ----------
    variants : dict
        ``{criterion: (Approximant, certificate)}``, as :func:`derivation.codegen.generate` computes them.
    version, command : str
        The version of derivation and the command line that regenerates them.

    Returns
    -------
    dict
        ``{"format", "model", "version", "command", "criteria": {criterion: {"approximant", "certificate"}}}``.
    """
    def pieces(ps):
        return [[_number(p.lo), _number(p.hi), _floats(p.num), _floats(p.den), p.kind] for p in ps]

    def tail(ts):
        return [[_number(lo), _number(hi), kind, _floats(params), _floats(coeffs)]
                for lo, hi, kind, params, coeffs in ts]

    criteria = {}
    model = None
    for criterion, (a, cert) in variants.items():
        model = a.model
        criteria[str(criterion)] = {
            "approximant": {
                "u_max": a.u_max, "terms": a.terms, "digits": a.digits, "tol": a.tol,
                "theta_c0": a.theta_c0, "C": _floats(a.C), "T": _floats(a.T), "power": a.power,
                "duration_power": a.duration_power,
                "eps": pieces(a.eps), "duration": pieces(a.duration),
                "eps_tail": tail(a.eps_tail), "duration_tail": tail(a.duration_tail)},
            "certificate": {key: (_floats(cert[key]) if key == "strong_u" else _number(cert[key]))
                            for key in _CERTIFICATE if key in cert},
        }
    return {"format": FORMAT, "model": model.as_dict(), "version": version, "command": command,
            "criteria": criteria}


def variants(data, model=None):
    """``{criterion: (Approximant, certificate)}`` of a dict of :func:`as_data` or read from a file (:func:`read`).

    ``model`` is the :class:`derivation.model.Model` the data are of (default: the named model of its
    ``"model"`` entry).
    """
    model = REGISTRY[data["model"]["name"]].model if model is None else model

    def pieces(rows):
        return tuple(Piece(_float(lo), _float(hi), tuple(map(_float, num)), tuple(map(_float, den)), kind)
                     for lo, hi, num, den, kind in rows)

    def tail(rows):
        return tuple((_float(lo), _float(hi), kind, tuple(map(_float, params)), tuple(map(_float, coeffs)))
                     for lo, hi, kind, params, coeffs in rows)

    out = {}
    for criterion, item in data["criteria"].items():
        a = item["approximant"]
        approx = Approximant(a["u_max"], a["terms"], a["digits"], a["tol"], pieces(a["eps"]), pieces(a["duration"]),
                             a["theta_c0"], tuple(map(_float, a["C"])), tuple(map(_float, a["T"])), criterion,
                             a["power"], model, a["duration_power"], tail(a["eps_tail"]), tail(a["duration_tail"]))
        cert = {key: ([_float(x) for x in value] if key == "strong_u" else _float(value))
                for key, value in item["certificate"].items()}
        out[criterion] = (approx, cert)
    return out


@functools.cache
def _read(file):
    return json.loads(Path(file).read_text(encoding="utf-8"))


def read(model):
    """The parsed data file of the named ``model`` (cached; do not modify it), or None for a model without one."""
    file = path(model)
    return None if file is None else _read(file)


def write(file, data):
    """Write ``data`` (:func:`as_data`) to ``file`` as the shipped files are written: strict JSON on one line."""
    Path(file).write_text(json.dumps(data, allow_nan=False) + "\n", encoding="utf-8")


@functools.lru_cache(maxsize=1)
def _runtime_code():
    # the runtime's code object, from its cached bytecode where Python keeps one
    spec = importlib.util.spec_from_file_location(runtime.__name__, runtime.__file__)
    return spec.loader.get_code(runtime.__name__)


@functools.cache
def module(model):
    """The named ``model``'s shipped approximants as a module with the API of a generated Python module.

    The module is the runtime (:mod:`derivation.codegen.runtime`, executed afresh for it) with the data of the
    file in place of its placeholder block, the physical wrappers in the model's own parameters and the header of
    the generated file as its docstring: the same functions and numbers as the file that ``derivation codegen``
    writes for it.  None for a model without a shipped file.
    """
    data = read(model)
    if data is None:
        return None
    gen = python_target.PythonGenerator(variants(data), data["version"], data["command"])
    name = f"derivation.codegen.models.{entry(model).shipped}"
    mod = types.ModuleType(name)
    mod.__file__ = str(path(model))
    exec(_runtime_code(), mod.__dict__)
    mod.__dict__.update(gen.values())
    exec(compile(gen.wrappers(), f"<{name} wrappers>", "exec"), mod.__dict__)
    mod.__doc__ = gen.header()[3:-4]  # the runtime's own docstring was just set by its code
    return mod
