"""Code generation: fast standalone epsilon(g) and collision-time code.

One generator per target, registered in :data:`TARGETS`; each renders an
approximant (:mod:`derivation.codegen.approximation`) and its certificate as a
header, a data block and a runtime copied verbatim (``runtime.py``,
``runtime.h``).

The certified default module ships inside the package as the generated file
``derivation/codegen/restitution_default.py`` (:func:`default_module` imports
it; a test regenerates it and compares bytes).  :func:`generate` with the
default options returns it, or renders the C target from its data, without
recomputing anything.

Examples
--------
>>> sorted(TARGETS)
['c', 'python']
>>> m = default_module()
>>> m.U_MAX, round(m.epsilon_u(0.5), 12)
(2.0, 0.573824628665)
"""

from __future__ import annotations

import functools
import importlib
from pathlib import Path

from ..checks import integer, interval
from . import c_target, python_target
from .approximation import U_MAX_LIMIT, Approximant, Piece, build, certify

__all__ = ["TARGETS", "generate", "DEFAULTS", "U_MAX_LIMIT", "default_module", "load_module", "DEFAULT_FILE",
           "regenerate_command", "model_module", "MODEL_DEFAULTS"]

TARGETS = {"python": python_target.render, "c": c_target.render}

#: Default options: certified to 1e-12 for u <= 2 (criterion xi, eps >= 0.095) and u <= 4 (force, eps >= 0.093).
DEFAULTS = {"u_max": 2.0, "terms": 50, "tol": 3e-13, "u_max_force": 4.0, "terms_force": 40}
#: The shipped default module (generated; regenerate with ``python -m derivation codegen -o`` this path).
DEFAULT_FILE = Path(__file__).with_name("restitution_default.py")
_CLAIM = 1e-12
#: Below this design tolerance the direct integration that certifies the module cannot confirm it.
TOL_MIN = 1e-13
#: Series coefficients used by default for a range of u.
MAX_SERIES_TERMS = 60


def _terms_for(u_max, criterion="xi"):
    if criterion == "force":
        return 30 if u_max <= 2.0 else 40
    return 30 if u_max <= 1.0 else (40 if u_max <= 1.5 else 50)


def _options(u_max, terms, tol, u_max_force=None, terms_force=None):
    u_max = DEFAULTS["u_max"] if u_max is None else interval(u_max, "u_max", 0, U_MAX_LIMIT["xi"], lo_open=True)
    terms = _terms_for(u_max) if terms is None else integer(terms, "terms", 2, MAX_SERIES_TERMS)
    tol = DEFAULTS["tol"] if tol is None else interval(tol, "tol", TOL_MIN, 1e-3)
    u_max_force = (DEFAULTS["u_max_force"] if u_max_force is None
                   else interval(u_max_force, "u_max_force", 0, U_MAX_LIMIT["force"], lo_open=True))
    terms_force = (_terms_for(u_max_force, "force") if terms_force is None
                   else integer(terms_force, "terms_force", 2, MAX_SERIES_TERMS))
    return u_max, terms, tol, u_max_force, terms_force


def regenerate_command(target, u_max, terms, tol, u_max_force, terms_force):
    """The command line that writes the same file (recorded in every header)."""
    return (f"derivation codegen --recompute --target {target} --u-max {u_max!r} --order {terms} --tol {tol!r} "
            f"--u-max-force {u_max_force!r} --order-force {terms_force}")


#: Default ranges and series lengths of the other named models, per criterion ``(u_max, terms)``: the largest
#: round u_max whose Pade approximants agree to the default tolerance (found by trying; hertz-dashpot's
#: series, criterion xi, converges on the smallest disc).  Members given as a=P,b=Q get ``MODEL_FALLBACK``.
MODEL_DEFAULTS = {
    "tsuji": {"xi": (1.5, 40), "force": (1.0, 30)},
    "hertz-dashpot": {"xi": (0.7, 40), "force": (1.0, 30)},
    "linear": {"xi": (1.0, 30), "force": (1.5, 40)},
    "hunt-crossley": {"xi": (1.0, 30), "force": (1.0, 30)},
}
MODEL_FALLBACK = {"xi": (0.6, 30), "force": (0.6, 30)}


def _model_options(model, u_max, terms, tol, u_max_force, terms_force):
    from .approximation import MODEL_U_MAX_LIMIT

    d = MODEL_DEFAULTS.get(model.name, MODEL_FALLBACK)
    u_max = d["xi"][0] if u_max is None else interval(u_max, "u_max", 0, MODEL_U_MAX_LIMIT, lo_open=True)
    terms = d["xi"][1] if terms is None else integer(terms, "terms", 2, MAX_SERIES_TERMS)
    tol = DEFAULTS["tol"] if tol is None else interval(tol, "tol", TOL_MIN, 1e-3)
    u_max_force = (d["force"][0] if u_max_force is None
                   else interval(u_max_force, "u_max_force", 0, MODEL_U_MAX_LIMIT, lo_open=True))
    terms_force = d["force"][1] if terms_force is None else integer(terms_force, "terms_force", 2, MAX_SERIES_TERMS)
    return u_max, terms, tol, u_max_force, terms_force


def generate(target="python", u_max=None, terms=None, tol=None, certify_points=24, use_shipped=True,
             u_max_force=None, terms_force=None, model="viscoelastic"):
    """Source text of a generated module.

    Parameters
    ----------
    target : str
        A key of :data:`TARGETS`.
    u_max : float, optional
        Upper end of the range of u for the criterion ``xi`` (default 2.0, at most 2).
    terms : int, optional
        Number of series coefficients for ``xi`` (default from u_max: 30, 40 or 50).
    tol : float, optional
        Design tolerance (default 3e-13, at least :data:`TOL_MIN`).
    certify_points : int
        Points of the certification against direct integration (0: skip;
        the header then says so).
    use_shipped : bool
        With the default options, return (or render from) the shipped module
        instead of computing it again.
    u_max_force, terms_force : optional
        The same for the criterion ``force`` (defaults 4.0 and 40; u at most 4).
    model : str or derivation.model.Model
        The contact model (default the paper's).  Other models get a Python module
        with ``epsilon(g, c, k, criterion)`` and ``collision_time(g, c, k, criterion)``
        and their own defaults (:data:`MODEL_DEFAULTS`); the C target is the paper's law only.

    Returns
    -------
    str

    Raises
    ------
    ValueError
        For an unknown target or options out of range (naming the option),
        too few coefficients for the range, or when the certified error
        exceeds 1e-12.

    Examples
    --------
    >>> generate("fortran")
    Traceback (most recent call last):
    ...
    ValueError: target must be one of 'c', 'python', got 'fortran'
    >>> generate(terms=1)
    Traceback (most recent call last):
    ...
    ValueError: terms must be between 2 and 60, got 1
    """
    from .. import __version__
    from ..checks import choice
    from ..model import VISCOELASTIC, model_from

    choice(target, "target", tuple(sorted(TARGETS)))
    model = model_from(model)
    if model != VISCOELASTIC:
        if target != "python":
            raise ValueError(f"target {target!r} is generated for the model 'viscoelastic' only; use target "
                             f"'python' for the model {model.name!r}")
        options = _model_options(model, u_max, terms, tol, u_max_force, terms_force)
        u_max, terms, tol, u_max_force, terms_force = options
        variants = _variants(((u_max, terms, tol, certify_points, model, "xi"),
                              (u_max_force, terms_force, tol, certify_points, model, "force")))
        command = regenerate_command(target, *options) + f" --model {model.name}"  # a=P,b=Q members: name = spec
        return TARGETS[target](variants, __version__, command)
    options = _options(u_max, terms, tol, u_max_force, terms_force)
    u_max, terms, tol, u_max_force, terms_force = options
    defaults = (DEFAULTS["u_max"], DEFAULTS["terms"], DEFAULTS["tol"], DEFAULTS["u_max_force"], DEFAULTS["terms_force"])
    if options == defaults and certify_points == 24 and use_shipped and DEFAULT_FILE.exists():
        if target == "python":
            return DEFAULT_FILE.read_text(encoding="utf-8")
        variants = shipped_variants()
    else:
        variants = _variants(((u_max, terms, tol, certify_points, None, "xi"),
                              (u_max_force, terms_force, tol, certify_points, None, "force")))
    return TARGETS[target](variants, __version__, regenerate_command(target, *options))


def _variants(jobs):
    """``{criterion: (approximant, certificate)}``; the criteria are independent, so on several cores each
    is computed in its own process (half the time of ``codegen --recompute``), else one after the other.
    The first failure (an option too small for its range, say) is reported at once: the other job is stopped."""
    import os
    import time

    if (os.cpu_count() or 1) > 1 and len(jobs) > 1:
        try:
            import multiprocessing
        except ImportError:  # pragma: no cover
            multiprocessing = None
        if multiprocessing is not None:
            pool = multiprocessing.get_context("fork").Pool(len(jobs))
            try:
                pending = {job[-1]: pool.apply_async(_variant, job) for job in jobs}
                while not all(r.ready() for r in pending.values()):
                    for r in pending.values():
                        if r.ready() and not r.successful():
                            r.get()  # raises the worker's exception
                    time.sleep(0.02)
                return {criterion: r.get() for criterion, r in pending.items()}
            finally:
                pool.terminate()
                pool.join()
    return {job[-1]: _variant(*job) for job in jobs}


def _variant(u_max, terms, tol, certify_points, model, criterion):
    try:
        approx = _build(u_max, terms, tol, criterion, model)
    except ArithmeticError as exc:
        name = "terms" if criterion == "xi" else "terms_force"
        raise ValueError(f"{name} = {terms} series coefficients are too few for u_max = {u_max!r} (criterion "
                         f"{criterion!r}) at tol = {tol!r} ({exc}); use more terms or the default") from None
    if certify_points:
        cert = _certify(approx, certify_points)
        claim = max(_CLAIM, 3 * tol)
        if cert["eps"] > claim or cert["collision_time"] > claim:
            raise ValueError(f"certification failed for the criterion {criterion!r}: errors {cert['eps']:.1e} (eps), "
                             f"{cert['collision_time']:.1e} (t_c) exceed {claim:g}; lower u_max or tol")
    else:
        cert = {"eps": float("nan"), "collision_time": float("nan"), "points": 0}
    return approx, cert


@functools.lru_cache(maxsize=8)
def _build(u_max, terms, tol, criterion, model=None):
    return build(u_max, terms, tol, criterion, model)


@functools.lru_cache(maxsize=8)
def _certify(approx, points):
    return certify(approx, points)


@functools.lru_cache(maxsize=1)
def default_module():
    """The shipped default module, imported (cached): certified to 1e-12 for ``u <= 2`` (xi) and ``u <= 4`` (force).

    This is the code path behind :func:`derivation.epsilon` and
    :func:`derivation.collision_time`; it costs one import.
    """
    return importlib.import_module(".restitution_default", __name__)


def model_module(model):
    """The shipped generated module of a named contact model (``derivation/codegen/models/``), imported, or None.

    For ``viscoelastic`` it is :func:`default_module`; members given as ``a=P,b=Q`` have none.

    Examples
    --------
    >>> m = model_module("tsuji")
    >>> m.MODEL["b"], m.PARAMETERS, round(m.epsilon_u(0.5), 9)
    ('1/4', ('c', 'k'), 0.486396675)
    """
    from ..model import MODELS, VISCOELASTIC, model_from

    model = model_from(model)
    if model == VISCOELASTIC:
        return default_module()
    if model.name not in MODELS:
        return None
    return importlib.import_module(".models." + model.name.replace("-", "_"), __name__)


def shipped_variants():
    """``{criterion: (Approximant, certificate)}`` read back from the shipped default module's data."""
    m = default_module()
    out = {}
    for c in m.CRITERIA:
        def pieces(table, kinds):
            return tuple(Piece(lo, hi, num, den, kind) for (lo, hi, num, den), kind in zip(table, kinds, strict=True))

        o = m.OPTIONS[c]
        approx = Approximant(o["u_max"], o["terms"], o["digits"], o["tol"], pieces(m._EPS[c], m.METHOD[c]["epsilon"]),
                             pieces(m._DUR[c], m.METHOD[c]["collision_time"]), m.THETA_C0, m.C, m.T, c,
                             m.POWER[c])
        cert = {"eps": m.ACCURACY[c]["epsilon"], "collision_time": m.ACCURACY[c]["collision_time"],
                "points": m.POINTS[c]}
        out[c] = (approx, cert)
    return out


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
