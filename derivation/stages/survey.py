r"""The systematic search for closed forms over the family: integer relations among the free coefficients.

The reversal (:mod:`derivation.stages.reversal`) fixes every even ``e_k`` and every odd ``d_k`` by the ones
before them, and ``e_1 = -C_1`` is a Gamma value for every law (:mod:`derivation.stages.exact`).  What a closed
form has to explain are the free coefficients ``e_3, e_5, ...`` and ``d_2, d_4, ...``.  For each law of a grid of
``(a, b)`` this module computes them to ``2 D`` digits and runs PSLQ (:func:`mpmath.pslq`, at D digits) on each
against the basis of the law's own first-order constants

    C_1^j / T_0^i,   i + j <= 3   (ten numbers, T_0 = Theta_c0),

less the relations the basis has by itself (b = 0: ``C_1/T_0 = 1/(2p+1)``, ``p = 1/(a+1)``; a = 1 with even b:
``C_1`` a rational multiple of ``pi = T_0``); a relation is kept only if it also holds to ``1.9 D`` digits.  A relation at ``e_3`` (and
``e_5``) is what a closed form of eps in elementary functions of ``u`` and those constants would give; one at
``d_2`` is what the T_2 relation of the paper's law is.

**The reversal form.**  ``eps_0(u) = (1 + gamma C_1 u)^(-1/gamma)`` (``exp(-C_1 u)`` at gamma = 0) solves the
reversal identity exactly (``eps_0(-u eps_0^gamma) = 1/eps_0(u)``, :mod:`derivation.stages.reversal`) and has the
law's C_1; its ``e_3`` is ``-(1 + gamma)(1 + 2 gamma) C_1^3/6`` (:func:`reversal_form_e3`).  So
``R_3 = e_3 + (1 + gamma)(1 + 2 gamma) C_1^3/6`` is the first number in which a law differs from the structure
every law shares, and the survey looks for relations of ``e_3``, ``R_3`` and ``d_2``.

Found on :data:`GRID` (36 laws, a in {1, 5/4, 3/2, 2, 5/2, 3}, b in {0, 1/4, 1/2, 1, 3/2, 2}) and three more laws, at
D = 30 (``tests/cases/survey.json``, written by ``tests/cases/generate_survey.py``, every relation checked there to
70 digits):

* ``R_3`` is **rational whenever 3 gamma is an odd integer**: gamma = -1/3 (a = 2, b = 0: ``-6/25``), 1/3
  (a = 5/4, b = 1/2: ``-4/49``; a = 2, b = 1: ``-3/49``), 1 (every a = b: ``-4/135``), 5/3 (a = 5/4, b = 2;
  a = 1/2, b = 1), 7/3 (a = 1, b = 7/3); on the lines so far ``R_3 = -6/(25 (1+b)^2)`` (gamma = -1/3) and
  ``-6/(49 (1+b))`` (gamma = 1/3).  Not at 3 gamma = 2 (a = 2, b = 3/2).  Observed, not explained;
* ``R_3`` is a rational multiple of ``C_1`` on the scale-free line ``a = 1 + 2b`` (``-C_1/(8(1+b))``, the
  exponential closed form) and at a = 1, b = 2 (gamma = 2; ``-35 C_1/1536``, ``C_1 = pi/8``: with a = 1 and an integer
  b every perturbation integral is one of powers of sin and cos over a half period, a polynomial in pi);
* ``d_2 = C_1/((3a+1) T_0)`` on ``a = b + 1`` at all six a (:func:`derivation.stages.exact.t2_relation`), rationals on
  ``a = b`` (derived, :mod:`derivation.stages.exact`), ``C_1^2/27 + 6/(25 T_0)`` at a = 2, b = 0, and
  ``16/(75 T_0)``, ``64/(735 T_0)`` at a = 1, b = 1/2 and 3/2;
* nothing for the other laws, in particular not for ``C_3`` of the paper's law or of Hertz with a linear dashpot:
  their ``R_3`` is a new constant.

Examples
--------
>>> from derivation.model import model_from
>>> row = survey_law(model_from("tsuji"), 30)
>>> row["e_3"]
'-1/10*C_1 + -1/6*C_1^3'
>>> survey_law(model_from("viscoelastic"), 20)["e_3"] is None
True
"""

from __future__ import annotations

import itertools
from fractions import Fraction

import mpmath

from ..checks import integer
from ..model import member
from .closed_forms import first_order_loss, half_duration
from .coefficients import expansion
from .strong_damping import regime

__all__ = ["survey_law", "survey", "reversal_form_e3", "GRID"]

#: The grid of the notebook's search: a in {1, 5/4, 3/2, 2, 5/2, 3}, b in {0, 1/4, 1/2, 1, 3/2, 2}.
GRID = tuple(member(Fraction(a), Fraction(b)) for a in ("1", "5/4", "3/2", "2", "5/2", "3")
             for b in ("0", "1/4", "1/2", "1", "3/2", "2"))

#: the monomials ``C_1^j / T_0^i``, ``i + j <= 3``
_POWERS = tuple((j, i) for i in range(4) for j in range(4 - i))
_NAMES = tuple((f"C_1^{j}" if j > 1 else "C_1" if j else "1") + (f"/T_0^{i}" if i > 1 else "/T_0" if i else "")
               for j, i in _POWERS)


def _basis(model, dps):
    with mpmath.workdps(dps):
        c, t = first_order_loss(model, dps), 2 * half_duration(model, dps)
        return [c**j / t**i for j, i in _POWERS]


def _independent(model, dps):
    """The indices of a basis without the relations it has by itself (b = 0: C_1/T_0 is rational; a = 1 with
    even b: C_1 is a rational multiple of pi), found at ``dps`` digits and confirmed at ``2 dps``."""
    keep = []
    fine, finer = _basis(model, dps), _basis(model, 2 * dps)
    for i in range(len(fine)):
        if keep:
            with mpmath.workdps(dps):
                rel = mpmath.pslq([fine[j] for j in keep + [i]], maxcoeff=10**6, maxsteps=10**5)
            if rel is not None:
                with mpmath.workdps(2 * dps):
                    terms = [c * finer[j] for c, j in zip(rel, keep + [i], strict=True)]
                    if abs(mpmath.fsum(terms)) < mpmath.mpf(10) ** -int(1.9 * dps) * max(abs(x) for x in terms):
                        continue
        keep.append(i)
    return keep


def reversal_form_e3(model):
    """``e_3`` of ``(1 + gamma C_1 u)^(-1/gamma)``: ``-(1 + gamma)(1 + 2 gamma) C_1^3 / 6`` (a Fraction times C_1^3).

    Examples
    --------
    >>> from derivation.model import model_from
    >>> reversal_form_e3(model_from("tsuji")), reversal_form_e3(model_from("hunt-crossley"))
    (Fraction(-1, 6), Fraction(-1, 1))
    """
    g = model.velocity_exponent
    return -(1 + g) * (1 + 2 * g) / 6


def _relation(value, model, digits, keep):
    """The sparsest relation: PSLQ of ``value`` with every subset of up to three basis numbers, at ``digits``
    digits, each answer confirmed to 1.9 times that many (a search over the whole basis at once misses relations
    that a small subset shows: e_3 of a=2,b=1 at 40 digits)."""
    fine = _basis(model, 2 * digits)
    for size in (1, 2, 3):
        for subset in itertools.combinations(keep, size):
            with mpmath.workdps(digits):
                rel = mpmath.pslq([+value] + [+fine[i] for i in subset], maxcoeff=10**6, maxsteps=10**4)
            if not rel or rel[0] == 0:
                continue
            with mpmath.workdps(2 * digits):
                terms = [rel[0] * value] + [c * fine[i] for c, i in zip(rel[1:], subset, strict=True)]
                if abs(mpmath.fsum(terms)) > mpmath.mpf(10) ** -int(1.9 * digits) * max(abs(x) for x in terms):
                    continue
            parts = [(f"{Fraction(-c, rel[0])}" if i == 0 else f"{Fraction(-c, rel[0])}*{_NAMES[i]}")
                     for c, i in zip(rel[1:], subset, strict=True) if c]
            return " + ".join(parts) if parts else "0"
    return None


def survey_law(model, digits=30):
    """The relations of ``e_3``, ``R_3`` and ``d_2`` of one law (criterion xi), or None where PSLQ finds none.

    Parameters
    ----------
    model : str or derivation.model.Model
    digits : int
        D: the search runs at D digits on values known to 2 D (20 to 100).

    Returns
    -------
    dict
        ``{"law", "a", "b", "regime", "basis", "e_3", "R_3", "d_2"}``: relations as strings in the names of the basis
        (``"1/15"``, ``"-1/10*C_1 + -1/6*C_1^3"``), ``basis`` the names used.
    """
    digits = integer(digits, "digits", 20, 100)
    r = expansion(3, 2 * digits, "xi", model)
    keep = _independent(model, 2 * digits)
    row = {"law": model.spec, "a": str(model.a), "b": str(model.b), "regime": regime(model),
           "basis": [_NAMES[i] for i in keep]}
    k = reversal_form_e3(model)
    with mpmath.workdps(2 * digits):
        c1 = first_order_loss(model, 2 * digits)
        e3 = r.eps_terms[Fraction(3)]
        values = {"e_3": e3, "R_3": e3 - mpmath.mpf(k.numerator) / k.denominator * c1**3,
                  "d_2": r.duration_terms.get(Fraction(2), mpmath.mpf(0))}
    for name, value in values.items():
        row[name] = "0" if abs(value) < mpmath.mpf(10) ** (-2 * digits + 5) else _relation(value, model, digits, keep)
    return row


def survey(laws=GRID, digits=30):
    """:func:`survey_law` over many laws (default :data:`GRID`).

    Examples
    --------
    >>> from derivation.model import model_from
    >>> [r["d_2"] for r in survey([model_from("a=1,b=1"), model_from("a=3,b=2")], 30)]
    ['1/24', '1/10*C_1/T_0']
    """
    return [survey_law(law, digits) for law in laws]
