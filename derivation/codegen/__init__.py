"""Code generation: fast standalone epsilon(g) and collision-time code.

One module per target, registered in :data:`TARGETS`; each ``render`` takes an
approximant (:mod:`derivation.codegen.approximation`) and its certificate and
returns the source text.  Generated files are written wherever the user asks
(``derivation codegen -o FILE``), never into the package.

Examples
--------
>>> sorted(TARGETS)
['c', 'python']
"""

from __future__ import annotations

import functools

from . import c_target, python_target
from .approximation import U_MAX_LIMIT, build, certify

__all__ = ["TARGETS", "generate", "DEFAULTS", "U_MAX_LIMIT", "default_module", "load_module"]

TARGETS = {"python": python_target.render, "c": c_target.render}

#: Default options: certified to 1e-12 for u <= 1 (epsilon >= 0.37).
DEFAULTS = {"u_max": 1.0, "order": 30, "tol": 3e-13}
_CLAIM = 1e-12


def _order_for(u_max):
    return 30 if u_max <= 1.0 else (40 if u_max <= 1.5 else 50)


def generate(target="python", u_max=None, order=None, tol=None, certify_points=24):
    """Source text of a generated module.

    Parameters
    ----------
    target : str
        A key of :data:`TARGETS`.
    u_max : float, optional
        Upper end of the range of u (default 1.0, at most 2.0).
    order : int, optional
        Number of series coefficients (default from u_max: 30, 40 or 50).
    tol : float, optional
        Design tolerance (default 3e-13).
    certify_points : int
        Points of the certification against direct integration (0: skip;
        the header then says so).

    Returns
    -------
    str

    Raises
    ------
    ValueError
        For an unknown target or options out of range, or when the certified
        error exceeds 1e-12.
    """
    from .. import __version__

    if target not in TARGETS:
        raise ValueError(f"target must be one of {sorted(TARGETS)}, got {target!r}")
    u_max = DEFAULTS["u_max"] if u_max is None else u_max
    try:
        u_max = float(u_max)
    except (TypeError, ValueError):
        raise ValueError(f"u_max must be a number, got {u_max!r}") from None
    if not (0 < u_max <= U_MAX_LIMIT):
        raise ValueError(f"u_max must be in (0, {U_MAX_LIMIT}], got {u_max}")
    order = _order_for(u_max) if order is None else order
    tol = DEFAULTS["tol"] if tol is None else float(tol)
    if not (1e-15 <= tol <= 1e-3):
        raise ValueError(f"tol must be between 1e-15 and 1e-3, got {tol}")
    approx = _build(u_max, order, tol)
    if certify_points:
        cert = _certify(approx, certify_points)
        claim = max(_CLAIM, 3 * tol)
        if cert["eps"] > claim or cert["collision_time"] > claim:
            raise ValueError(f"certification failed: errors {cert} exceed {claim:g}; lower u_max or tol")
    else:
        cert = {"eps": float("nan"), "collision_time": float("nan"), "points": 0}
    command = f"derivation codegen --target {target} --u-max {u_max!r} --order {order} --tol {tol!r}"
    return TARGETS[target](approx, cert, __version__, command)


@functools.lru_cache(maxsize=8)
def _build(u_max, order, tol):
    return build(u_max, order, tol)


@functools.lru_cache(maxsize=8)
def _certify(approx, points):
    return certify(approx, points)


@functools.lru_cache(maxsize=1)
def default_module():
    """The default Python module, generated in memory and imported (cached).

    This is the code path behind :func:`derivation.epsilon` and
    :func:`derivation.collision_time`.
    """
    return load_module(generate("python"), "derivation_generated_default")


def load_module(source, name="derivation_generated"):
    """Import the source of a generated Python module from memory (no file is written).

    Examples
    --------
    >>> m = load_module("U_MAX = 1.0")
    >>> m.U_MAX
    1.0
    """
    import types

    module = types.ModuleType(name)
    exec(compile(source, f"<{name}>", "exec"), module.__dict__)
    return module
