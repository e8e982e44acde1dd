"""Generating a module: its options, the approximants computed afresh (or read from the shipped data) and the
text of a target.

:func:`generate` renders the ``.py`` or ``.h`` of a model with one generator per target (:data:`TARGETS`);
:func:`approximants` gives the approximants and certificates it renders, from the shipped data for the default
options (:mod:`derivation.codegen.store`) or built and certified afresh (:mod:`derivation.codegen.approximation`).
:mod:`derivation.codegen` exposes every name of this module.

Examples
--------
>>> sorted(TARGETS)
['c', 'python']
>>> options(VISCOELASTIC)
(2.0, 50, 3e-13, 4.0, 40)
"""

from __future__ import annotations

import contextlib
import copy
import functools
import os
import signal
import time
from fractions import Fraction

from ..arbiter.strong_damping import returns
from ..checks import InputError, choice, integer, interval
from ..model import VISCOELASTIC, entry
from ..progress import busy
from ..stages.coefficients import estimated_minutes
from ..stages.strong_damping import regime
from ..stages.values import truncation_probe
from ..version import __version__
from . import c_target, python_target, store
from .approximation import (
    U_MAX_LIMIT,
    build,
    certify,
    terms_for,
    u_max_limit,
)

__all__ = ["TARGETS", "generate", "approximants", "DEFAULTS", "U_MAX_LIMIT", "regenerate_command", "options",
           "refuse_before_work"]

TARGETS = {"python": python_target.render, "c": c_target.render}

#: Default options of the paper's law: certified to 1e-12 for u <= 2 (criterion xi, eps >= 0.095) and
#: u <= 4 (force, eps >= 0.093); every model's come from its :attr:`derivation.model.Entry.schedule`.
DEFAULTS = {"u_max": 2.0, "terms": 50, "tol": 3e-13, "u_max_force": 4.0, "terms_force": 40}
_CLAIM = 1e-12
#: Below this design tolerance the direct integration that certifies the module cannot confirm it.
TOL_MIN = 1e-13
#: Series coefficients used by default for a range of u.
MAX_SERIES_TERMS = 60
_TOL = 3e-13


def options(model, u_max=None, terms=None, tol=None, u_max_force=None, terms_force=None):
    """The checked options of a module of ``model``: ``(u_max, terms, tol, u_max_force, terms_force)``.

    What is not given comes from the model's schedule (:attr:`derivation.model.Entry.schedule`): its default range, and for a range given the
    series terms it needs.

    Examples
    --------
    >>> options(VISCOELASTIC)
    (2.0, 50, 3e-13, 4.0, 40)
    >>> options(VISCOELASTIC, u_max=1.2)
    (1.2, 40, 3e-13, 4.0, 40)
    """
    def one(criterion, u_max, terms, u_name, t_name):
        if u_max is not None:
            u_max = interval(u_max, u_name, 0, u_max_limit(model, criterion), lo_open=True)
        u_max, default_terms = terms_for(model, criterion, u_max)
        terms = default_terms if terms is None else integer(terms, t_name, 2, MAX_SERIES_TERMS)
        return u_max, terms

    u_max, terms = one("xi", u_max, terms, "u_max", "terms")
    tol = _TOL if tol is None else interval(tol, "tol", TOL_MIN, 1e-3)
    u_max_force, terms_force = one("force", u_max_force, terms_force, "u_max_force", "terms_force")
    return u_max, terms, tol, u_max_force, terms_force


def regenerate_command(target, u_max, terms, tol, u_max_force, terms_force, model=VISCOELASTIC):
    """The command line that writes the same file (recorded in every header; ``--model`` where it is not the
    default)."""
    command = (f"derivation codegen --recompute --target {target} --u-max {u_max!r} --order {terms} --tol {tol!r} "
               f"--u-max-force {u_max_force!r} --order-force {terms_force}")
    return command if model == VISCOELASTIC else command + f" --model {model.name}"  # a=P,b=Q: name = spec


def generate(target="python", u_max=None, terms=None, tol=None, certify_points=24, use_shipped=True,
             u_max_force=None, terms_force=None, model=VISCOELASTIC):
    """Source text of a generated module.

    Parameters
    ----------
    target : str
        A key of :data:`TARGETS` that the model is generated for (its :attr:`derivation.model.Entry.targets`).
    u_max : float, optional
        Upper end of the range of u for the criterion ``xi`` (default and limit: the model's schedule; the
        paper's law: 2.0, at most 2).
    terms : int, optional
        Number of series coefficients for ``xi`` (default from u_max).
    tol : float, optional
        Design tolerance (default 3e-13, at least :data:`TOL_MIN`).
    certify_points : int
        Points of the certification against direct integration (0: skip;
        the header then says so).
    use_shipped : bool
        With the default options, return the shipped module of the model (or render the C target from its
        data) instead of computing it again.
    u_max_force, terms_force : optional
        The same for the criterion ``force`` (the paper's law: 4.0 and 40; u at most 4).
    model : str or derivation.model.Model
        The contact model (default the paper's).  A module of another model has
        ``epsilon(g, c, k, criterion)`` and ``collision_time(g, c, k, criterion)``.

    Returns
    -------
    str

    Raises
    ------
    derivation.checks.InputError
        For an unknown target or options out of range (naming the option),
        too few coefficients for the range, or when the certified error
        exceeds 1e-12.

    Examples
    --------
    >>> generate("fortran")
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: target must be one of 'c', 'python', got 'fortran'
    >>> generate(terms=1)
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: terms must be between 2 and 60, got 1
    """
    choice(target, "target", tuple(sorted(TARGETS)))
    targets = entry(model).targets
    if target not in targets:
        raise InputError(f"target {target} is not generated for the model {model.name}; use target "
                         f"{' or '.join(targets)}", name="target")
    data = approximants(u_max, terms, tol, certify_points, use_shipped, u_max_force, terms_force, model)
    chosen = options(model, u_max, terms, tol, u_max_force, terms_force)
    return TARGETS[target](store.variants(data, model), data["version"], regenerate_command(target, *chosen, model))


def approximants(u_max=None, terms=None, tol=None, certify_points=24, use_shipped=True, u_max_force=None,
                 terms_force=None, model=VISCOELASTIC):
    """The approximants of ``model`` and their certificates as data (:func:`derivation.codegen.store.as_data`).

    Parameters as :func:`generate`.  With the model's default options and ``use_shipped`` they are the shipped
    data file's (:func:`derivation.codegen.store.read`), else computed afresh and certified by direct integration.

    Examples
    --------
    >>> data = approximants()
    >>> data["model"]["name"], data["criteria"]["xi"]["certificate"]["points"]
    ('viscoelastic', 24)
    """
    chosen = options(model, u_max, terms, tol, u_max_force, terms_force)
    u_max, terms, tol, u_max_force, terms_force = chosen
    if use_shipped and certify_points == 24 and chosen == options(model):
        shipped = store.read(model)
        if shipped is not None:
            return copy.deepcopy(shipped)  # the parsed file is cached for the shipped modules: callers get their own
    refuse_before_work(model, u_max, terms, u_max_force, terms_force)
    variants = _variants(((u_max, terms, tol, certify_points, model, "xi"),
                          (u_max_force, terms_force, tol, certify_points, model, "force")))
    return store.as_data(variants, __version__, regenerate_command("python", *chosen, model))


#: A trapping law's module (criterion xi) is refused where ``u_max`` exceeds this fraction of its critical
#: damping u_c: measured, a=5,b=0 fails its certification at u_max = 0.89 u_c (0.52) and a=2,b=0 passes at 0.67 u_c.
TRAP_MARGIN = 0.8
#: Minutes the strong-damping pieces and the certification add to a model's expansion (measured: 1 to 5 min for
#: the members tried, ``a=2,b=1/2`` to ``a=1/2,b=0``), in the estimate that refuses a module before the work.
TAIL_MINUTES = 2.0
#: The longest a module computed afresh may be estimated to take (minutes).
MAX_MINUTES = 10
#: Members whose Theta-series needs more terms than this at the probe of
#: :func:`derivation.stages.values.truncation_probe` are refused whatever the time estimate says: the estimate
#: scales with the probe's own fraction of a second, which a loaded machine stretches or shrinks, while such a
#: member's module takes far longer (a=6,b=6, probe 121: still computing its strong-damping pieces after 32 min).
MAX_PROBE_TERMS = 100
#: Laws with ``a - b`` below this (criterion force) get the economized series alone, ``u_max_force`` at most
#: :data:`SOFT_U_MAX_FORCE`: their force series converges on a small disc (a=1/12,b=0: radius about 0.72, the
#: coefficients growing as 0.72^-k past the departure at u^13), and its Pade piece was measured to miss 1e-12 by far
#: (8e-8 at u_max_force 0.45, after 247 s); a=1/4,b=0 passes at the default 0.6.  Below 0.25 the truncation of
#: 30 terms is (0.25 / 0.72)^30 = 2e-14.
SOFT_A_MINUS_B = Fraction(1, 4)
SOFT_U_MAX_FORCE = 0.25


def refuse_before_work(model, u_max, terms, u_max_force, terms_force):
    """Refuse, in about a second and before the work, a module that would be refused after it or run too long.

    Three checks: a law with a small ``a - b`` (:data:`SOFT_A_MINUS_B`) beyond :data:`SOFT_U_MAX_FORCE` for the
    criterion force, a trapping law whose path at ``u_max / TRAP_MARGIN`` no longer returns to ``xi = 0`` (a coarse
    integration, :func:`derivation.arbiter.strong_damping.returns`), and the estimated time of the two
    expansions (:func:`derivation.stages.coefficients.estimated_minutes`) plus :data:`TAIL_MINUTES` against
    :data:`MAX_MINUTES`.

    Raises
    ------
    derivation.checks.InputError
        Naming ``u_max`` or the model.

    Examples
    --------
    >>> from derivation.model import model_from
    >>> refuse_before_work(model_from("a=5,b=0"), 0.6, 30, 0.6, 30)
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: u_max = 0.6 is too close to the critical damping of the trapping law a=5,b=0: its path no longer returns to xi = 0 at u = 0.75 (1.25 times it), and its eps cannot be certified that close to u_c (the spheres never separate beyond it); give a smaller value
    >>> refuse_before_work(model_from("a=6,b=6"), 0.6, 30, 0.6, 30)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: the module of the model a=6,b=6 is not computed afresh: its series' Theta rows converge slowly (121 terms at the probe, at most 100) and it is estimated at ... minutes of expansion and certification at least (limit 10); use the series (coefficients) instead
    """
    if regime(model) == "trapping" and not returns(model, u_max / TRAP_MARGIN, horizon=100, floor=1e-12, rtol=1e-9):
        raise InputError(f"u_max = {u_max!r} is too close to the critical damping of the trapping law {model.name}: "
                         f"its path no longer returns to xi = 0 at u = {u_max / TRAP_MARGIN:.3g} ({1 / TRAP_MARGIN:g} times "
                         "it), and its eps cannot be certified that close to u_c (the spheres never separate beyond "
                         "it); give a smaller value", name="u_max")
    if model.a > model.b and model.a - model.b < SOFT_A_MINUS_B and u_max_force > SOFT_U_MAX_FORCE:
        raise InputError(f"u_max_force = {u_max_force!r} is beyond what the force criterion's series of {model.name} "
                         f"certifies: with a - b < {SOFT_A_MINUS_B} it converges on a small disc (a=1/12,b=0: radius "
                         f"0.72) and its Pade piece misses 1e-12 (8e-8 measured at 0.45); give at most "
                         f"{SOFT_U_MAX_FORCE:g}, where the economized series alone holds", name="u_max_force")
    digits = 30  # derivation.codegen.approximation.build
    minutes = max(estimated_minutes(model, terms, digits, "xi"),
                  estimated_minutes(model, terms_force, digits, "force")) + TAIL_MINUTES
    probe = truncation_probe(model)[0]
    if minutes > MAX_MINUTES or probe > MAX_PROBE_TERMS:
        raise InputError(f"the module of the model {model.name} is not computed afresh: its series' Theta rows converge "
                         f"slowly ({probe} terms at the probe, at most {MAX_PROBE_TERMS}) and it is estimated at "
                         f"{minutes:.0f} minutes of expansion and certification at least (limit {MAX_MINUTES}); use the "
                         "series (coefficients) instead")


def _variants(jobs):
    """``{criterion: (approximant, certificate)}``; the criteria are independent, so on several cores each
    is computed in its own process (half the time of ``codegen --recompute``), else one after the other.
    The first failure (an option too small for its range, say) is reported at once: the other job is stopped."""
    if (os.cpu_count() or 1) > 1 and len(jobs) > 1:
        try:
            import multiprocessing  # heavy: worker processes only for a module computed afresh
        except ImportError:  # pragma: no cover
            multiprocessing = None
        if multiprocessing is not None:
            # Ctrl-C is the parent's: the workers ignore it (no traceback of theirs) and are terminated below
            pool = multiprocessing.get_context("fork").Pool(len(jobs), initializer=signal.signal,
                                                            initargs=(signal.SIGINT, signal.SIG_IGN))
            stack = contextlib.ExitStack()
            try:
                pending = {job[-1]: pool.apply_async(_variant, job) for job in jobs}
                stack.enter_context(busy())  # the workers draw their bars on the terminal
                while not all(r.ready() for r in pending.values()):
                    for r in pending.values():
                        if r.ready() and not r.successful():
                            r.get()  # raises the worker's exception
                    time.sleep(0.02)
                return {criterion: r.get() for criterion, r in pending.items()}
            finally:
                stack.close()
                pool.terminate()
                pool.join()
    return {job[-1]: _variant(*job) for job in jobs}


def _variant(u_max, terms, tol, certify_points, model, criterion):
    try:
        approx = _build(u_max, terms, tol, criterion, model)
    except ArithmeticError as exc:
        name = "terms" if criterion == "xi" else "terms_force"
        raise InputError(f"{name} = {terms} series coefficients are too few for u_max = {u_max!r} (criterion "
                         f"{criterion!r}) at tol = {tol!r} ({exc}); use more terms or the default", name=name) from None
    if certify_points:
        cert = _certify(approx, certify_points)
        claim = max(_CLAIM, 3 * tol)
        if cert["eps"] > claim or cert["collision_time"] > claim:
            raise InputError(f"certification failed for the criterion {criterion!r}: errors {cert['eps']:.1e} (eps), "
                             f"{cert['collision_time']:.1e} (t_c) exceed {claim:g}; lower u_max or tol")
        if cert.get("strong_eps", 0.0) > _STRONG_CLAIM:  # the durations' error is reported in the header
            raise InputError(f"certification of the strong-damping pieces failed for the criterion {criterion!r}: "
                             f"eps error {cert['strong_eps']:.1e} exceeds {_STRONG_CLAIM:g}")
    else:
        cert = {"eps": float("nan"), "collision_time": float("nan"), "points": 0}
    return approx, cert


#: The strong-damping pieces' refusal threshold on eps (relative, absolute / 1e-3 below eps = 1e-3).  The target is
#: 1e-12; near a trapping law's critical damping the integration itself is good to a few 1e-14 absolute only (a
#: path beside the separatrix: its error over u_c - u), which the certificate in the header states as found.
_STRONG_CLAIM = 1e-10


@functools.lru_cache(maxsize=8)
def _build(u_max, terms, tol, criterion, model):
    return build(u_max, terms, tol, criterion, model)


@functools.lru_cache(maxsize=8)
def _certify(approx, points):
    return certify(approx, points)
