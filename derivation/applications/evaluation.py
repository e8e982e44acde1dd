r"""eps(g) and the duration of any contact model and criterion, from the fastest certified route.

A named model (:data:`derivation.model.MODELS`) is evaluated by its shipped generated module
(:func:`derivation.codegen.model_module`: certified to 1e-12 against direct integration, every ``u >= 0``); a member
``a=P,b=Q`` without one by direct integration of the scaled collision (:func:`derivation.arbiter.integration.collide`,
``k = g = 1``, once per distinct ``u``), up to ``u = 1000``.  Both take scalars or numpy arrays, broadcast, in the
model's own parameters (damping first, then stiffness: ``A`` and ``rho`` for the paper's law, ``c`` and ``k``
otherwise).

Examples
--------
>>> from derivation.model import MODELS, model_from
>>> round(epsilon(1.0, 30.0, 1e4, "xi", MODELS["tsuji"]), 9)           # u = c / sqrt(k) = 0.3
0.653551283
>>> round(epsilon(1.0, 0.3, 1.0, "xi", model_from("a=2,b=1/3")), 9)   # integrated; mpmath: 0.6392796158561019
0.639279616
"""

from __future__ import annotations

import math

import numpy as np

from ..arbiter.integration import U_MAX, collide
from ..arbiter.strong_damping import critical_damping
from ..checks import InputError
from ..codegen import model_module
from ..model import MODELS
from ..stages.strong_damping import duration_exponent, eps_exponent, regime

__all__ = ["epsilon", "collision_time", "route", "strong_damping_map"]


def route(model):
    """Where :func:`epsilon` of ``model`` comes from: ``"shipped module"`` or ``"direct integration"``."""
    return "shipped module" if model_module(model) is not None else "direct integration"


def epsilon(g, damping, stiffness, criterion, model):
    """eps at impact speed ``g`` for the model's damping and stiffness parameters (see the module docstring).

    Parameters
    ----------
    g : float or array
        Relative normal impact speed, non-negative (positive where u grows as g falls).
    damping, stiffness : float or array
        The model's parameters (``model.parameters``), non-negative and positive.
    criterion : str
        ``"xi"`` or ``"force"``, already checked.
    model : derivation.model.Model

    Returns
    -------
    float or numpy array
        eps in [0, 1] (0 past a critical damping with the criterion xi).
    """
    m = model_module(model)
    if m is not None:
        return m.epsilon(g, damping, stiffness, criterion)
    return _integrated(g, damping, stiffness, criterion, model, 0)


def collision_time(g, damping, stiffness, criterion, model):
    """The duration of the collision (until the spheres part), in the time unit of the inputs; ``inf`` past a
    critical damping.  Parameters as :func:`epsilon`; ``g`` must be positive."""
    m = model_module(model)
    if m is not None:
        return m.collision_time(g, damping, stiffness, criterion)
    return _integrated(g, damping, stiffness, criterion, model, 1)


def _real(name, x, zero_ok):
    if isinstance(x, (bool, np.bool_, str, bytes, bytearray, memoryview, complex, np.complexfloating)):
        raise InputError(f"{name} must be a real number or an array of real numbers, got {type(x).__name__}", name=name)
    try:
        a = np.asarray(x)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a real number or an array of real numbers", name=name) from None
    if a.dtype.kind not in "iuf":
        raise InputError(f"{name} must be a real number or an array of real numbers, got dtype {a.dtype}", name=name)
    a = a.astype(float)
    if a.size and not np.all(np.isfinite(a)):
        raise InputError(f"{name} must be finite", name=name)
    if a.size and (a.min() < 0 or (a.min() == 0 and not zero_ok)):
        raise InputError(f"{name} must be {'non-negative' if zero_ok else 'positive'}, got minimum {float(a.min())!r}", name=name)
    return a


def _integrated(g, damping, stiffness, criterion, model, which):
    p_damping, p_stiffness = model.parameters
    g_ = _real("g", g, which == 0 and model.velocity_exponent >= 0)
    c_ = _real(p_damping, damping, True)
    k_ = _real(p_stiffness, stiffness, False)
    try:
        g_, c_, k_ = np.broadcast_arrays(g_, c_, k_)
    except ValueError:
        raise InputError(f"g, {p_damping} and {p_stiffness} must have shapes that broadcast, got "
                         f"{np.shape(g)}, {np.shape(damping)} and {np.shape(stiffness)}") from None
    with np.errstate(all="ignore"):
        u = np.asarray(model.u(g_, c_, k_), dtype=float)
    if u.size and not np.all(u <= U_MAX):
        raise InputError(f"g, {p_damping} and {p_stiffness} give u = {model.u_formula} = {float(np.max(u)):.4g}, beyond "
                         f"the {U_MAX:g} up to which a member without a shipped module is integrated")
    values = {}
    for x in np.unique(u):
        if x == 0:
            values[x] = (1.0, float(collide(1.0, 0.0, 1.0, criterion=criterion, model=model)[1]))
        else:
            e, t, _ = collide(1.0, model.damping_for(float(x), 1.0, 1.0), 1.0, criterion=criterion, model=model)
            values[x] = (e, t)
    out = np.array([values[x][which] for x in u.ravel()], dtype=float).reshape(u.shape)
    if which == 1:
        with np.errstate(over="ignore"):
            out = out * model.time_unit(g_, k_)
    if out.ndim == 0 and not any(isinstance(x, np.ndarray) for x in (g, damping, stiffness)):
        return float(out)
    return out


def strong_damping_map(models=None):
    """The strong-damping map of the named laws (or of the :class:`~derivation.model.Model` values ``models``):
    regime, critical damping (criterion xi) and the derived exponents of eps ~ K u^(-p) and of the duration, with
    K measured on the shipped modules at u = 1000 (where they come from direct integration).

    Returns
    -------
    list of dict
        One row per model: ``model``, ``a``, ``b``, ``regime``, ``u_critical`` and per criterion ``p_``, ``K_``,
        ``duration_``, ``D_`` (None where a law has no such power law or no shipped module).

    Examples
    --------
    >>> from derivation.model import MODELS
    >>> row = strong_damping_map([MODELS["linear"]])[0]
    >>> row["regime"], row["u_critical"], row["p_xi"], row["p_force"]     # eps = 0 past u_c = 2 (xi)
    ('scale-free', 2.0, None, '2')
    """
    rows = []
    for model in models or MODELS.values():
        module = model_module(model)
        row = {"model": model.name, "a": str(model.a), "b": str(model.b), "regime": regime(model),
               "u_critical": critical_damping(model, "xi")}
        for criterion in ("xi", "force"):
            p = eps_exponent(model, criterion)
            dur = duration_exponent(model, criterion)
            row[f"p_{criterion}"] = None if p is None else str(p)
            row[f"K_{criterion}"] = (None if p is None or module is None
                                     else float(module.epsilon_u(1000.0, criterion)) * 1000.0 ** float(p))
            row[f"duration_{criterion}"] = None if dur is None else f"u^({dur[0]})" + (" ln u" if dur[1] else "")
            # the duration's constant D of Theta ~ D u^r (ln u): measured at u = 1000 as K is (the ln u forms
            # converge slowly, with 1/ln u)
            row[f"D_{criterion}"] = (None if dur is None or module is None else
                                     float(module.duration_u(1000.0, criterion))
                                     / (1000.0 ** float(dur[0]) * (math.log(1000.0) if dur[1] else 1.0)))
        rows.append(row)
    return rows
