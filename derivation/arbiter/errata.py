r"""Inconsistencies found in the paper, each with the computation that shows it.

Every entry of :data:`ERRATA` says where (equation label of the LaTeX source),
what the paper prints, the corrected statement, and names a function that
checks it by computation; ``check(entry)`` runs that function and returns its
evidence, a dict whose ``"confirmed"`` is True when the computation supports
the correction.  The test suite runs every check; the errata notebook shows
them.

Examples
--------
>>> [e["id"] for e in ERRATA][:3]
['cdef-sign', 'epsfinal-three-halves', 'initial-velocity']
"""

from __future__ import annotations

import math
import re

from ..stages.closed_forms import c1 as c1_energy
from ..stages.coefficients import coefficients, exact_coefficients
from ..stages.values import values_at_half_time
from .integration import collide
from .verification import paper_fit

__all__ = ["ERRATA", "EQUATION_NUMBERS", "numbered", "check", "check_all"]

#: The number each equation label of the paper's LaTeX source has in the article, as REVTeX numbers the source
#: (one number per ``equation`` and per ``eqnarray`` row without ``\\nonumber``; the rows of a ``mathletters``
#: block share one number with letters, 4a and 4b, and a label of the block is its number; a label in a row
#: without a number gets the next numbered row's, as LaTeX gives it).  Read from the source by
#: ``tests/arbiter/test_errata.py``, which numbers it again where the source is found; ``deltas`` stands after a
#: row break, so it labels the row of ``sol2`` (35), as LaTeX prints it.
EQUATION_NUMBERS = {"restitution": "1", "xitaylor": "2", "eps1": "6", "Tconst": "7", "T": "7", "Thetadef": "8",
                    "initial": "12", "xtoeta": "17", "etaeq": "19", "etaseries": "20", "firstTermseta": "22",
                    "firstTermsx": "23", "xkdef": "24", "reversal": "26", "xinv": "27", "tmp1": "29", "delta": "30",
                    "xmax1": "32", "sol1": "33", "deltas": "35", "sol2": "35", "solvs": "40", "Cdef": "41",
                    "epsfinal": "42", "Thetac": "44", "cool": "46"}


def numbered(where):
    """``where`` with the article's equation number beside each label of the LaTeX source it names.

    Examples
    --------
    >>> numbered("eq. (Cdef), C_1; also the sentence after it")
    'eq. (Cdef) [Eq. (41) of the article], C_1; also the sentence after it'
    """
    def one(m):
        label = m.group(1)
        return f"({label}) [Eq. ({EQUATION_NUMBERS[label]}) of the article]" if label in EQUATION_NUMBERS else m.group(0)

    return re.sub(r"\(([A-Za-z]\w*)\)", one, where)


def _cdef_sign():
    # the series values x_j(h) against C_1 from the energy integral (closed_forms), an independent route

    X, dX, _ = values_at_half_time(1, 20)
    paper = 2.5 * float(X[1]) / float(X[0])
    c1 = float(c1_energy(20))
    return {"x_1(h)": float(X[1]), "x_0(h)": float(X[0]), "paper (5/2) x_1/x_0": paper,
            "C_1 (energy integral)": c1, "confirmed": paper < 0 < c1 and abs(paper + c1) < 1e-12}


def _epsfinal_three_halves():

    A, rho, g = 2e-5, 2.0e9, 0.3
    eps = collide(g, A, rho)[0]
    C1, C2 = (float(c) for c in coefficients(2, 17).C)
    w = A * rho**0.4 * g**0.2
    paper = 1 - C1 * w + C2 * w * w
    u = 1.5 * w
    corrected = 1 - C1 * u + C2 * u * u
    return {"A": A, "rho": rho, "g": g, "u": u, "direct integration": eps, "paper (epsfinal b)": paper,
            "corrected, two terms": corrected,
            "confirmed": abs(corrected - eps) < 2 * 0.52288 * u**3 and abs(paper - eps) > 10 * abs(corrected - eps)}


def _initial_velocity():
    # x = rho^2 xi: differentiate and put xi'(0) = g
    import sympy  # heavy: sympy's import costs about a second

    t, rho, g = sympy.symbols("t rho g", positive=True)
    xi = sympy.Function("xi")
    dx0 = sympy.diff(rho**2 * xi(t), t).subs(sympy.Derivative(xi(t), t), g)
    v = rho**2 * g
    return {"dx/dt(0)": str(dx0), "v": str(v), "paper": "g/rho**2",
            "confirmed": sympy.simplify(dx0 - v) == 0 and sympy.simplify(g / rho**2 - v) != 0}


def _third_derivative():
    import sympy  # heavy: sympy's import costs about a second

    th, a, v = sympy.symbols("Theta alpha v", positive=True)
    x = sympy.Function("x")(th)
    xdd = -(a * v ** sympy.Rational(-1, 5) * x.diff(th) * sympy.sqrt(x) + v ** sympy.Rational(-2, 5) * x ** sympy.Rational(3, 2))
    third = sympy.diff(xdd, th)
    xd, xdd_s = x.diff(th), x.diff(th, 2)
    corrected = (-a * v ** sympy.Rational(-1, 5) * (xdd_s * sympy.sqrt(x) + xd**2 / (2 * sympy.sqrt(x)))
                 - sympy.Rational(3, 2) * v ** sympy.Rational(-2, 5) * xd * sympy.sqrt(x))
    paper = (a * v ** sympy.Rational(-1, 5) * (xdd_s * sympy.sqrt(x) + xd / (2 * sympy.sqrt(x)))
             - sympy.Rational(3, 2) * v ** sympy.Rational(-2, 5) * xd * sympy.sqrt(x))
    return {"d^3x/dTheta^3": str(third), "confirmed": sympy.simplify(third - corrected) == 0
            and sympy.simplify(third - paper) != 0}


def _c2_relation():
    import sympy  # heavy: sympy's import costs about a second


    C, _, _ = exact_coefficients(2)
    ratio = sympy.simplify(C[1] / C[0] ** 2)
    return {"C_2 / C_1^2": str(ratio), "confirmed": ratio == sympy.Rational(3, 5)}


def _rounding():

    r = coefficients(2, 12)
    c1, c2 = float(r.C[0]), float(r.C[1])
    return {"C_1": c1, "C_2": c2, "C_1 to 5 decimals": round(c1, 5), "C_2 to 5 decimals": round(c2, 5),
            "confirmed": round(c1, 5) == 1.15345 and round(c2, 5) == 0.79827
            and math.floor(c1 * 1e5) / 1e5 == 1.15344 and math.floor(c2 * 1e5) / 1e5 == 0.79826}


def _paper_fit():

    fit = paper_fit(u_max_values=(0.02, 0.05), points=12)
    ex, pa = fit["exact"], fit["paper"]
    bias_side = all(f["C1_from_eps"] < ex["C1"] and f["C2_from_eps"] < ex["C2"] and f["C1_from_duration"] > ex["C1"]
                    for f in fit["fits"])
    paper_side = pa["C1_from_eps"] > ex["C1"] and pa["C2_from_eps"] > ex["C2"] and pa["C1_from_duration"] < ex["C1"]
    return {"fits": fit["fits"], "exact": ex, "paper": pa, "confirmed": bias_side and paper_side}


ERRATA = [
    {
        "id": "cdef-sign",
        "where": "eq. (Cdef), C_1; also the sentence after it",
        "paper": "C_1 = (5/2) x_1(Theta_c0/2) / x_0(Theta_c0/2)",
        "corrected": "C_1 = -(5/2) x_1(Theta_c0/2) / x_0(Theta_c0/2)  (x_1(h) < 0, so C_1 > 0); "
                     "eq. (solvs) itself, v' = v (1 + (5/2) u x_1/x_0 + ...), is right",
        "check": _cdef_sign,
    },
    {
        "id": "epsfinal-three-halves",
        "where": "eq. (epsfinal), second line",
        "paper": "eps = 1 - C_1 A rho^(2/5) g^(1/5) + C_2 A^2 rho^(4/5) g^(2/5)",
        "corrected": "eps = 1 - C_1 (3/2) A rho^(2/5) g^(1/5) + C_2 (9/4) A^2 rho^(4/5) g^(2/5), "
                     "since alpha v^(1/5) = (3/2) A rho^(2/5) g^(1/5)",
        "check": _epsfinal_three_halves,
    },
    {
        "id": "initial-velocity",
        "where": "equation after (initial): dx/dt(0) = (1/rho^2) dxi/dt(0) = g/rho^2 = v",
        "paper": "dx/dt(0) = (1/rho^2) dxi/dt(0) = g / rho^2",
        "corrected": "dx/dt(0) = rho^2 dxi/dt(0) = rho^2 g = v (x = rho^2 xi); the conclusion x'(0) = v^(4/5) stands",
        "check": _initial_velocity,
    },
    {
        "id": "third-derivative",
        "where": "display before 'Hence lim d^3x/dTheta^3 = +-infinity'",
        "paper": "d^3x/dTheta^3 = alpha v^(-1/5) (x'' sqrt(x) + x' / (2 sqrt(x))) - (3/2) v^(-2/5) x' sqrt(x)",
        "corrected": "d^3x/dTheta^3 = -alpha v^(-1/5) (x'' sqrt(x) + x'^2 / (2 sqrt(x))) - (3/2) v^(-2/5) x' sqrt(x); "
                     "the divergence at x -> 0 is unchanged",
        "check": _third_derivative,
    },
    {
        "id": "c2-confirmed",
        "where": "eq. (Cdef), C_2 (confirmed, not an error)",
        "paper": "C_2 = (15/4) (x_1/x_0)^2",
        "corrected": "correct as printed: beta cancels from C_2, and C_2 = (3/5) C_1^2",
        "check": _c2_relation,
    },
    {
        "id": "rounding",
        "where": "sentence after eq. (Cdef)",
        "paper": "C_1 = 1.15344 and C_2 = 0.79826",
        "corrected": "C_1 = 1.15345 and C_2 = 0.79827 rounded to five decimals (the paper truncates); "
                     "C_1 = 1.1534488581, C_2 = 0.7982665609",
        "check": _rounding,
    },
    {
        "id": "equation-references",
        "where": "text after eq. (eps1) and the caption of fig. 3",
        "paper": "'The (numerical) integration of equation (eps1)'",
        "corrected": "the equation integrated is (xitaylor); (eps1) only defines eps. "
                     "Also: the matching equations write Theta_0^c for Theta_c^0",
        "check": None,
    },
    {
        "id": "numerical-fit",
        "where": "paragraph after eq. (Thetac): C_1^num = 1.15356, C_2^num = 0.80439, C_1^num = 1.15342 at alpha = 0.05",
        "paper": "fitted values said to agree with theory",
        "corrected": "a two-term least-squares fit to exact data is biased the other way (C_1, C_2 low from eps, "
                     "C_1 high from Theta_c, because C_3 > 0 and T_2 > 0), so the paper's deviations come from its "
                     "numerical data, not from the fit; they agree with the exact values to 1e-4 (C_1) and 0.8% (C_2)",
        "check": _paper_fit,
    },
]


def check(entry):
    """Run the computation behind one erratum; return its evidence.

    Examples
    --------
    >>> check(ERRATA[2])["confirmed"]
    True
    """
    if entry["check"] is None:  # a slip of wording: nothing to compute, so nothing is claimed as confirmed
        return {"confirmed": None, "kind": "textual", "note": "a reading of the text; nothing to compute"}
    return entry["check"]()


def check_all():
    """``{id: evidence}`` for every erratum."""
    return {e["id"]: check(e) for e in ERRATA}
