"""Code generation target ``python``: one importable file that needs numpy only.

The file is a generated header (what made it, its range and certified
accuracy), a generated data block, and the runtime
:mod:`derivation.codegen.runtime` copied verbatim, so that the code users run
is the code that ruff, the doctests and the tests see.
"""

from __future__ import annotations

import inspect
import re

from ..model import entry
from ..stages.strong_damping import regime
from . import runtime
from .pieces import closed_eps

__all__ = ["PythonGenerator", "render"]

_BEGIN = "# --- data: everything up to the end marker is written by the generator ---\n"
_END = "# --- end of data ---\n"
_WRAP_BEGIN = "# --- physical wrappers: the generator writes these in the parameters of other models ---\n"
_WRAP_END = "# --- end of physical wrappers ---\n"


def _paper_description(model):
    # the paper's law in the paper's notation (A, rho, C_k, T_k, Theta_c0)
    return [
        "Coefficient of normal restitution and collision time of viscoelastic spheres.",
        None,
        "Physics: xi'' + rho (xi^(3/2) + (3/2) A sqrt(xi) xi') = 0, xi(0) = 0, xi'(0) = g",
        "(Schwager and Poeschel, Phys. Rev. E 57, 650 (1998), corrected; see derivation.arbiter.errata).",
        f"    u        = {model.u_formula}",
        "    epsilon  = 1 - C_1 u + C_2 u^2 - ...",
        "    t_c      = Theta_c0 rho^(-2/5) g^(-1/5) (1 + T_1 u + T_2 u^2 + ...)",
        "Units: any consistent set (SI: A in s, rho in m^(-1/2) s^(-2), g in m/s, t_c in s).",
        "Criteria (argument criterion=): 'xi', the collision ends when xi returns to 0 (the paper);",
        "    'force', the spheres separate when the contact force first vanishes (delayed recovery, as",
        "    in DEM codes that clip the normal force at zero); its series has half-integer powers of u",
        "    from u^(5/2) on, so its pieces are functions of s = u^(1/2); t_c is the time to separation.",
    ]


def _paper_docstrings(model):
    return ("""Coefficient of restitution for impact velocity g, dissipative constant A and rho.

    Scalars or numpy arrays (broadcast); g = 0 gives 1.  ``criterion`` is "xi"
    (the compression returns to 0) or "force" (the contact force first
    vanishes).  Raises ValueError for negative, non-finite or non-real input
    and when u exceeds RANGES[criterion].
    """, """Duration t_c of the collision (same units as 1/(rho^(2/5) g^(1/5))); g must be positive.

    With ``criterion="force"``, the time until the spheres separate (the contact force vanishes).
    """)


def _family_description(m):
    return [
        f"Coefficient of normal restitution and duration of a collision with the contact model {m.name!r}.",
        None,
        f"Physics: xi'' + k xi^({m.a}) + c xi^({m.b}) xi' = 0, xi(0) = 0, xi'(0) = g (per unit effective mass;",
        "see CONVENTIONS.md of derivation, 'Contact models beyond the paper').",
        f"    u        = {m.u_formula}" + ("   (eps does not depend on g)" if m.g_independent else ""),
        "    epsilon  = 1 + sum_p e_p u^p",
        f"    t_c      = THETA_C0 k^({-1 / (m.a + 1)}) g^({m.time_exponent}) (1 + sum_p d_p u^p)",
        "Units: any consistent set (SI: k in m^(1-a) s^-2, c in m^(-b) s^-1, g in m/s, t_c in s).",
        "Functions: epsilon_u(u, criterion), duration_u(u, criterion) (scaled time), collision_time_u (the",
        "    factor 1 + sum_p d_p u^p), epsilon(g, c, k, criterion), collision_time(g, c, k, criterion).",
        "Criteria (argument criterion=): 'xi', the collision ends when xi returns to 0; 'force', when the",
        "    contact force first vanishes (delayed recovery); t_c is then the time to separation.",
    ]


def _family_docstrings(m):
    p, q = m.parameters
    return (f"Coefficient of restitution of the model {m.name!r} for impact velocity g, damping {p}, stiffness {q} "
            f"(u = {m.u_formula}).",
            f'Duration of the collision of the model {m.name!r} (to separation with criterion="force"); g must be '
            "positive.")


#: How a module describes its model, by the notation of its registry entry (:attr:`derivation.model.Entry.notation`):
#: the header's lines (None where the generation lines go) and the docstrings of the physical wrappers.
DESCRIPTIONS = {"paper": (_paper_description, _paper_docstrings), "family": (_family_description, _family_docstrings)}


#: The comment lines above some names of the data block.
_COMMENTS = {
    "PARAMETERS": "#: the physical wrappers' parameters; u = U_SCALE[0] * P0 * P1**U_SCALE[1] * g**U_SCALE[2] and\n"
                  "#: t_c = THETA_C0 * P1**TIME_SCALE[0] * g**TIME_SCALE[1] * collision_time_u(u)\n",
    "C": "#: C_1.. and T_1.. (rounded to doubles; exact digits: derivation coefficients)\n",
    "_EPS": "# pieces per criterion: (u_lo, u_hi, numerator, denominator), coefficients highest power first\n",
    "SERIES_RANGES": "#: where the series pieces end; beyond, the strong-damping pieces\n",
    "_TAIL_EPS": "#: strong-damping pieces per criterion: (u_lo, u_hi, kind, params, coefficients), see "
                 "derivation.codegen.tails\n",
    "_CLOSED_EPS": "#: eps in closed form where the law has one (derivation.codegen.tails.closed_eps): (kind, params), "
                   "else None\n",
}


class PythonGenerator:
    """Printer of a generated Python module (one method per part, as pydy's code generators).

    Parameters
    ----------
    variants : dict
        ``{criterion: (Approximant, certificate)}``.
    version, command : str
        Version of derivation and the command that regenerates the file.
    """
    def __init__(self, variants, version, command):
        self.variants = variants
        self.version = version
        self.command = command
        self.first = variants["xi"][0] if "xi" in variants else next(iter(variants.values()))[0]
        self.model = self.first.model
        self.description, self.docstrings = DESCRIPTIONS[entry(self.model).notation]

    def header(self):
        generated = ["", f"Generated by derivation {self.version}; do not edit.  Regenerate with:",
                     f"    {self.command} -o FILE", ""]
        lines = []
        for line in self.description(self.model):
            lines += generated if line is None else [line]
        return '"""' + "\n".join(lines + [""] + self.common()) + '\n"""\n'

    def common(self):
        lines = []
        for criterion, (approx, _) in self.variants.items():
            lines.append(f"Options, criterion {criterion!r}: terms={approx.terms} u_max={approx.u_max!r} "
                         f"tol={approx.tol!r}; series coefficients to {approx.digits} significant digits")
        lines.append("Method:")
        for criterion, (approx, _) in self.variants.items():
            for p in approx.eps:
                lines.append(f"    criterion {criterion!r}: epsilon, u in [{p.lo!r}, {p.hi!r}]: {p.kind}")
            for p in approx.duration:
                lines.append(f"    criterion {criterion!r}: t_c,     u in [{p.lo!r}, {p.hi!r}]: {p.kind}")
        for criterion, (approx, _) in self.variants.items():
            kinds = sorted({p[2] for p in approx.eps_tail + approx.duration_tail})
            if kinds:
                lines.append(f"    criterion {criterion!r}: u > {approx.u_max!r}: strong-damping pieces from direct "
                             f"integration ({', '.join(kinds)}; derivation.codegen.tails)")
        for criterion in self.variants:
            closed = closed_eps(self.model, criterion)
            if closed:
                lines.append(f"    criterion {criterion!r}: epsilon is evaluated in closed form for every u instead "
                             f"({closed[0]}, derivation.codegen.tails.closed_eps): exact to a few units of rounding")
        if all(ap.eps_tail for ap, _ in self.variants.values()):
            lines.append("Range (RANGES): every u >= 0, both criteria (past a critical damping, criterion xi: eps = 0 and "
                         "an infinite duration).")
        else:
            ranges = ", ".join(f"{c!r}: 0 <= u <= {ap.u_max!r}" for c, (ap, _) in self.variants.items())
            lines.append(f"Range (RANGES): {ranges}; inputs outside it raise ValueError.")
        for criterion, (approx, cert) in self.variants.items():
            lines += [
                f"Accuracy, criterion {criterion!r}: relative error at most {cert['eps']:.1e} (epsilon) and "
                f"{cert['collision_time']:.1e} (t_c)",
                f"    against direct numerical integration in physical units at {cert['points']} points of "
                "(0, RANGES[criterion]]",
                f"    (design tolerance {approx.tol!r} against the {approx.terms}-term series / higher Pade).",
            ]
            if "strong_eps" in cert:
                lines += [f"    Beyond u = {approx.u_max!r}: error at most {cert['strong_eps']:.1e} (epsilon; relative, "
                          f"absolute / 1e-3 where eps < 1e-3) and {cert['strong_collision_time']:.1e} (t_c)",
                          f"    at {cert['strong_points']} points up to u = {cert['strong_u'][1]:g} (beyond it the "
                          "derived asymptotic power laws)."]
            if criterion == "xi" and regime(self.model) in ("trapping", "scale-free"):
                lines += ["    Next to the critical damping u_c (h = 1 - u/u_c): relative error within max(1e-12, 10 kappa "
                          "1e-16),",
                          "    kappa = |d ln eps / d ln u| the condition number of the problem at a double u (about 1/h for "
                          "a trapping law,",
                          "    1.1 h^(-3/2) for a scale-free one); the shipped laws are measured down to h = 1e-8, or to",
                          "    where eps underflows (scale-free: h = 1e-5), in tests/codegen/test_near_critical.py."]
        lines += ["", "Inputs: real numbers or arrays of them (bool, str, complex raise ValueError); 0-d in, 0-d out."]
        return lines

    def values(self):
        """The data block as ``{name: value}``, in the block's order: what the runtime reads."""
        def pieces(ps):
            return tuple((p.lo, p.hi, p.num, p.den) for p in ps)

        a = self.first
        v = self.variants
        accuracy = {c: {"epsilon": cert["eps"], "collision_time": cert["collision_time"]} for c, (_, cert) in v.items()}
        strong = {c: {"epsilon": cert.get("strong_eps", float("nan")),
                      "collision_time": cert.get("strong_collision_time", float("nan")),
                      "points": cert.get("strong_points", 0),
                      "u_far": cert.get("strong_u", [0.0, 0.0])[1]} for c, (_, cert) in v.items()}
        us, ts = self.model.scales
        return {
            "MODEL": self.model.as_dict(),
            "PARAMETERS": self.model.parameters,
            "U_FORMULA": self.model.u_formula,
            "U_SCALE": us,
            "TIME_SCALE": ts,
            "U_MAX": a.u_max,
            "THETA_C0": a.theta_c0,
            "C": a.C,
            "T": a.T,
            "CRITERIA": tuple(v),
            "RANGES": {c: (float("inf") if ap.eps_tail else ap.u_max) for c, (ap, _) in v.items()},
            "POWER": {c: ap.power for c, (ap, _) in v.items()},
            "DURATION_POWER": {c: ap.power_of["duration"] for c, (ap, _) in v.items()},
            "OPTIONS": {c: dict(terms=ap.terms, u_max=ap.u_max, tol=ap.tol, digits=ap.digits) for c, (ap, _) in v.items()},
            "METHOD": {c: dict(epsilon=tuple(p.kind for p in ap.eps), collision_time=tuple(p.kind for p in ap.duration))
                       for c, (ap, _) in v.items()},
            "POINTS": {c: cert["points"] for c, (_, cert) in v.items()},
            "ACCURACY": accuracy,
            "_EPS": {c: pieces(ap.eps) for c, (ap, _) in v.items()},
            "_DUR": {c: pieces(ap.duration) for c, (ap, _) in v.items()},
            "SERIES_RANGES": {c: ap.u_max for c, (ap, _) in v.items()},
            "_TAIL_EPS": {c: ap.eps_tail for c, (ap, _) in v.items()},
            "_TAIL_DUR": {c: ap.duration_tail for c, (ap, _) in v.items()},
            "_CLOSED_EPS": {c: closed_eps(self.model, c) for c in v},
            "STRONG_ACCURACY": strong,
        }

    def data(self):
        """The data block's text: :meth:`values` written out, between the two marker lines."""
        lines = [_BEGIN]
        for name, value in self.values().items():
            lines.append(_COMMENTS.get(name, "") + _inf(f"{name} = {value!r}\n"))
        return "".join(lines + [_END])

    @staticmethod
    def runtime():
        """The runtime source without its docstring, split around the data block: ``(before, after)``."""
        src = inspect.getsource(runtime)
        body = src[src.index('"""', 3) + 4:]  # after the closing quotes of the docstring
        before, rest = body.split(_BEGIN, 1)
        after = rest.split(_END, 1)[1]
        return before, after

    def wrappers(self):
        """The physical functions in the model's own parameters; they replace the runtime's block."""
        p, q = self.model.parameters
        crit = 'criterion="xi"'
        eps_doc, tc_doc = self.docstrings(self.model)
        return (
            _WRAP_BEGIN
            + f"def epsilon(g, {p}, {q}, {crit}):\n"
            f'    """{eps_doc}"""\n'
            f"    return _epsilon(g, {p}, {q}, criterion)\n\n\n"
            f"def collision_time(g, {p}, {q}, {crit}):\n"
            f'    """{tc_doc}"""\n'
            f"    return _collision_time(g, {p}, {q}, criterion)\n"
            + _WRAP_END
        )

    def render(self):
        before, after = self.runtime()
        head, rest = after.split(_WRAP_BEGIN, 1)
        after = head + self.wrappers() + rest.split(_WRAP_END, 1)[1]
        return self.header() + before + self.data() + after


def _inf(text):
    # repr writes inf and nan bare; the module spells them as float("inf") and float("nan")
    return re.sub(r"\b(inf|nan)\b", r'float("\1")', text)


def render(variants, version, command):
    """The module source (deterministic) for ``{criterion: (approximant, certificate)}``."""
    return PythonGenerator(variants, version, command).render()
