r"""The normal tests 1-3 of Chung and Ooi's benchmark, run in the DEM codes against the project's exact values.

Y. C. Chung and J. Y. Ooi, *Benchmark tests for verifying discrete element modelling codes at particle impact
level*, Granular Matter 13, 643-656 (2011), doi:10.1007/s10035-011-0277-0.  Its normal tests:

* test 1, elastic normal impact of two identical spheres, R = 10 mm, each at 10 m/s towards the other (a
  relative speed of 20 m/s): glass (E = 48 GPa, nu = 0.20, 2800 kg/m^3) and limestone (20 GPa, 0.25, 2500);
* test 2, elastic normal impact of a sphere on a rigid plane, R = 0.1 m at 0.2 m/s: aluminium alloy (70 GPa,
  0.30, 2699) and magnesium alloy (40 GPa, 0.35, 1800);
* test 3, a sphere on a rigid plane with a coefficient of restitution e from 0 to 1, R = 2.5 mm at 3.9 m/s:
  alumina (380 GPa, 0.23, 4000) and cast iron (100 GPa, 0.25, 7000).

The paper itself is not in the sources this project can read; the conditions are those of the two codes that
ship the benchmark: Yade's ``examples/ChungOoi/Test1.py``-``Test3.py`` (2023, Angelidakis, Chareyre, Caulk; the
materials, radii and speeds above, e = 0.2 ... 1.0 in test 3) and Kratos's
``applications/DEMApplication/tests/DEM3D_chung_ooi_tests/test{1,2,3}_data/Materials*.json`` (the same
materials; Kratos commit 434e0c83 for tests 2 and 3).  Both give the aluminium alloy nu = 0.30.

Every test is a head-on collision of a Hertzian law, so the project's exact answer applies: the law of each
code's snippet (:mod:`derivation.applications.dem`: the Tsuji law in LAMMPS, LIGGGHTS, Yade 2023 and Kratos, the
viscoelastic law in MercuryDPM, each with the normal force clipped at zero, the criterion ``force``) with the
damping whose exact eps is the test's e, and from it the duration of the contact, the maximum overlap, the
maximum force and the rebound speed (:func:`exact`).  For the elastic tests these are Hertz's closed forms,

    delta_max = (5 g^2 / (4 k))^(2/5),   F_max = m_eff k delta_max^(3/2),   t_c = Theta_c0 k^(-2/5) g^(-1/5),

(``k = 4 E_eff sqrt(R_eff) / (3 m_eff)``, ``Theta_c0 = 3.218065459...``), checked against direct integration by
the tests.

The rigid plane: a code's wall here is of the sphere's own material (:mod:`derivation.applications.contacts`),
so both are given Young's modulus ``2E``: ``E_eff = 2E / (2 (1 - nu^2)) = E / (1 - nu^2)``, the rigid plane's,
exactly (the normal force depends on ``E_eff`` alone).

Each test runs in every installed code (:func:`run`) two ways: ``"own"``, the code given the test's e and
converting it with its own formula (not possible in MercuryDPM: its clipped Hertzian species takes the dissipation
and refuses an e, ``HertzianBSHPViscoelasticNormalSpecies.cc:73-78``), and ``"calibrated"``, the snippet
``derivation calibrate --for CODE`` prints for the target e.  For e = 1 the two are one run.  e = 0 is left out:
with the force clipped no finite damping gives it (eps -> 0 only as the damping grows without bound).

Examples
--------
>>> [c.label for c in cases(e_values=(0.5,))]
['1 glass', '1 limestone', '2 aluminium alloy', '2 magnesium alloy', '3 alumina e=0.5', '3 cast iron e=0.5']
>>> x = exact(cases()[0])
>>> f"{x['max_force']:.4e} N, {x['max_overlap'] * 1e6:.3f} um, {x['duration'] * 1e6:.3f} us"
'1.0697e+04 N, 274.113 um, 40.339 us'
"""

from __future__ import annotations

import dataclasses
import json
from dataclasses import dataclass

from ..arbiter.integration import collide
from ..checks import InputError
from ..model import MODELS
from ..stages.closed_forms import theta_c0
from . import calibration
from .contacts import Material, Pair, Wall
from .dem import kratos, lammps, liggghts, mercurydpm, target, yade
from .runners import available, measure

__all__ = ["Case", "TESTS", "E_VALUES", "CODES", "LAWS", "cases", "exact", "snippet", "run", "run_all", "VARIANTS",
           "THETA_C0"]

#: The duration of the undamped Hertz collision in units of ``k^(-2/5) g^(-1/5)`` (the paper's Theta_c0, from its
#: closed form :func:`derivation.stages.closed_forms.theta_c0`).
THETA_C0 = float(theta_c0(17))
#: The e of test 3 (Yade's grid, and 0.1 for strong damping).
E_VALUES = (0.1, 0.2, 0.4, 0.6, 0.8, 1.0)
#: The two ways a code is run: its own conversion of e, and the project's calibrated snippet.
VARIANTS = ("own", "calibrated")
#: The codes, and the law of the snippet each is run with (its ``calibrate --for`` default).
LAWS = {"lammps": "tsuji", "liggghts": "tsuji", "yade": "tsuji", "kratos": "tsuji", "mercurydpm": "viscoelastic"}
CODES = tuple(LAWS)


@dataclass(frozen=True)
class Case:
    """One collision of the benchmark.

    Attributes
    ----------
    test : int
        1, 2 or 3.
    name : str
        The material's name.
    material : Material
        Its elastic constants and density.
    radius : float
        The sphere's radius (m).
    speed : float
        The relative normal impact speed (m/s): test 1 twice each sphere's speed.
    wall : bool
        A sphere on the rigid plane (tests 2 and 3) rather than two spheres.
    e : float
        The target coefficient of restitution (1 for the elastic tests).
    """
    test: int
    name: str
    material: Material
    radius: float
    speed: float
    wall: bool
    e: float = 1.0

    @property
    def label(self):
        """``"1 glass"``, ``"3 alumina e=0.4"``."""
        return f"{self.test} {self.name}" + (f" e={self.e:g}" if self.test == 3 else "")

    @property
    def contact(self):
        """The :class:`~derivation.applications.contacts.Pair` or the sphere on the rigid plane (a
        :class:`~derivation.applications.contacts.Wall` of modulus ``2E``: see the module doc)."""
        m = self.material
        if not self.wall:
            return Pair(m, self.radius)
        return Wall(Material(2.0 * m.young, m.poisson, m.density), self.radius)


#: The materials of each test: (name, E (Pa), nu, density (kg/m^3)), the radius (m), the relative speed (m/s).
TESTS = {
    1: ((("glass", 4.8e10, 0.20, 2800.0), ("limestone", 2.0e10, 0.25, 2500.0)), 0.010, 20.0, False),
    2: ((("aluminium alloy", 7.0e10, 0.30, 2699.0), ("magnesium alloy", 4.0e10, 0.35, 1800.0)), 0.10, 0.2, True),
    3: ((("alumina", 3.8e11, 0.23, 4000.0), ("cast iron", 1.0e11, 0.25, 7000.0)), 0.0025, 3.9, True),
}


def cases(tests=(1, 2, 3), e_values=E_VALUES):
    """The collisions of the benchmark: tests 1 and 2 once per material, test 3 per material and e.

    Parameters
    ----------
    tests : sequence of int
        Which of the tests 1, 2, 3.
    e_values : sequence of float
        The e of test 3, each in (0, 1].

    Returns
    -------
    list of Case
    """
    out = []
    for test in tests:
        if test not in TESTS:
            raise InputError(f"tests must be among 1, 2, 3, got {test!r}", name="tests")
        materials, radius, speed, wall = TESTS[test]
        for name, E, nu, density in materials:
            for e in (e_values if test == 3 else (1.0,)):
                if not 0 < e <= 1:
                    raise InputError(f"e_values must lie in (0, 1], got {e!r}", name="e_values")
                out.append(Case(test, name, Material(E, nu, density), radius, speed, wall, float(e)))
    return out


def _peak_force(model, g, c, k):
    """The largest ``k xi^a + c xi^b xi'`` (per unit effective mass) of the collision: the zero of its rate
    ``F' = k a xi^(a-1) xi' + c b xi^(b-1) xi'^2 - c xi^b F`` on the way in, by DOP853 with a located event."""
    from scipy.integrate import solve_ivp  # heavy: only here

    a, b = float(model.a), float(model.b)
    scale = (g * g / k) ** (1.0 / (a + 1.0))   # the undamped maximum overlap, up to a factor of order one
    t_scale = scale / g

    def motion(t, y):
        x = max(y[0], 0.0)
        return [y[1], -(k * x**a + c * x**b * y[1])]

    def rate(t, y):
        x, v = y
        if x <= 0:
            return 1.0
        F = k * x**a + c * x**b * v
        return k * a * x ** (a - 1) * v + c * b * x ** (b - 1) * v * v - c * x**b * F

    rate.terminal, rate.direction = True, -1
    sol = solve_ivp(motion, (0.0, 50.0 * t_scale), [0.0, g], method="DOP853", rtol=1e-12,
                    atol=[1e-15 * scale, 1e-15 * g], events=rate)
    if not sol.t_events[0].size:  # pragma: no cover - the force always has a maximum
        raise InputError("the contact force has no maximum")
    x, v = sol.y_events[0][0]
    return k * x**a + c * x**b * v


def exact(case, model="tsuji"):
    """The project's exact values of one collision of the benchmark, for a code whose law is ``model`` (criterion
    force: the normal force clipped at zero, as in every code's snippet here).

    Parameters
    ----------
    case : Case
    model : str
        The code's law (:data:`LAWS`): ``"tsuji"`` or ``"viscoelastic"``.

    Returns
    -------
    dict
        ``eps`` (the target), ``damping`` (the model's damping parameter that gives it), ``rebound_speed``
        (m/s), ``duration`` (s, until the force vanishes), ``max_overlap`` (m), ``max_force`` (N).

    Examples
    --------
    >>> c = cases(tests=(3,), e_values=(0.5,))[0]
    >>> x, y = exact(c, "tsuji"), exact(c, "viscoelastic")
    >>> round(x["rebound_speed"], 12), f"{x['max_force']:.2f} N", f"{y['max_force']:.2f} N"
    (1.95, '453.35 N', '477.95 N')
    """
    law = MODELS[model]
    contact, g = case.contact, case.speed
    k = contact.stiffness(law)
    if case.e == 1:
        damping = 0.0
        x_max = (5.0 * g * g / (4.0 * k)) ** 0.4
        return {"eps": 1.0, "damping": 0.0, "rebound_speed": g, "duration": THETA_C0 * k**-0.4 * g**-0.2,
                "max_overlap": x_max, "max_force": contact.mass * k * x_max**1.5}
    damping = calibration.calibrate(case.e, g, k, law, "force").damping
    eps, duration, x_max = collide(g, damping, k, criterion="force", model=law)
    force = _peak_force(law, g, law.damping(damping, k), k)
    return {"eps": eps, "damping": damping, "rebound_speed": eps * g, "duration": duration, "max_overlap": x_max,
            "max_force": contact.mass * force}


def _writer_text(code):
    """The writer of a code's benchmark snippet and the function that renders its parameters."""
    texts = {"lammps": lammps.restitution_text, "liggghts": liggghts.text, "yade": yade.thornton_text,
             "kratos": kratos.text, "mercurydpm": mercurydpm.text}
    return target(code, LAWS[code]).writer, texts[code]


def snippet(case, code, variant="calibrated", eps_tol=1e-4):
    """The input of ``code`` for ``case``, calibrated or with the code's own conversion of e.

    ``"calibrated"``: what ``derivation calibrate --for CODE --criterion force`` prints for the case (Young's
    modulus 2E for a wall); ``"own"``: the same with the code's own input set to the test's e (the code converts
    it itself), or None where the code has no such input (MercuryDPM).

    Examples
    --------
    >>> c = cases(tests=(3,), e_values=(0.5,))[0]
    >>> own, mine = snippet(c, "liggghts", "own"), snippet(c, "liggghts")
    >>> [x for x in own.splitlines() if x.startswith("fix m3")][0].split()[-1]
    '0.5'
    >>> float([x for x in mine.splitlines() if x.startswith("fix m3")][0].split()[-1]) < 0.5
    True
    >>> own.splitlines()[0]
    "# Chung-Ooi, the code's own conversion: its input e is the test's e = 0.5 (not the calibrated input)"
    >>> snippet(c, "mercurydpm", "own") is None
    True
    """
    if code not in LAWS:
        raise InputError(f"code must be one of {', '.join(LAWS)}, got {code!r}", name="code")
    if variant not in VARIANTS:
        raise InputError(f"variant must be one of {', '.join(VARIANTS)}, got {variant!r}", name="variant")
    writer, render = _writer_text(code)
    m = case.material
    young = 2.0 * m.young if case.wall else m.young

    def made(criterion):
        return writer(case.e, case.speed, young, m.poisson, [case.radius], m.density, wall=case.wall,
                      criterion=criterion, eps_tol=eps_tol)

    if variant == "calibrated" or case.e == 1:
        return made("force").text
    if code == "mercurydpm":
        return None
    said = f"Chung-Ooi, the code's own conversion: its input e is the test's e = {case.e:g} (not the calibrated input)"
    if code in ("lammps", "liggghts"):
        # their input e is the target itself for the criterion xi; the same snippet with the force clipped
        # (limit_damping, limitForce on) is the code converting the test's e with the force clipped
        p = made("xi").parameters
        return f"# {said}\n" + render(dataclasses.replace(p, criterion="force"))
    p = made("force").parameters
    s = p.setup
    own = {key: case.e for key in s.inputs}
    changes = {"setup": dataclasses.replace(s, inputs=own)}
    for name in ("inputs", "en"):
        if hasattr(p, name):
            changes[name] = s.labelled(own)
    text = render(dataclasses.replace(p, **changes))
    if code == "kratos":  # JSON: the note goes first in its "derivation" notes
        doc = json.loads(text)
        doc["derivation"].insert(0, said)
        return json.dumps(doc, indent=2)
    return f"# {said}\n" + text


def run(case, code, variant="calibrated", eps_tol=1e-4):
    """One collision of the benchmark in ``code`` (installed here): what it gives and the exact values.

    Returns
    -------
    dict or None
        ``case``, ``code``, ``variant``, ``version``, ``steps_per_collision``, and for each of ``rebound_speed``,
        ``contact_time``, ``max_overlap`` and ``max_force`` the code's value (:func:`derivation.applications.runners.measure`)
        beside the exact one (``exact_...``; ``exact_contact_time`` None for e < 1); a ``note`` instead of values
        where the code's input cannot reach the target (LAMMPS's and LIGGGHTS's Tsuji law with the force clipped
        give eps > 0.135 whatever their e); None where the variant does not exist (MercuryDPM's own e).
    """
    row = {"case": case.label, "test": case.test, "material": case.name, "e": case.e, "code": code,
           "variant": variant}
    try:
        text = snippet(case, code, variant, eps_tol)
    except InputError as exc:  # a target the code's input cannot reach (the Tsuji law clipped: eps > 0.135)
        return {**row, "version": None, "steps_per_collision": None, "note": str(exc)}
    if text is None:
        return None
    x = exact(case, LAWS[code])
    if case.wall:
        got = measure(code, text, case.speed, [case.radius], [case.material.density], wall=1)
    else:
        got = measure(code, text, case.speed, [case.radius], [case.material.density])
    row.update(version=got["version"], steps_per_collision=got["steps_per_collision"])
    for key in ("rebound_speed", "max_overlap", "max_force"):
        row[key], row["exact_" + key] = got[key], x[key]
    # the time of positive overlap: for e < 1 with the force clipped the spheres part (force zero) before the
    # overlap is back to zero, so only the elastic tests compare it with the exact duration
    row["contact_time"] = got["contact_time"]
    row["exact_contact_time"] = x["duration"] if case.e == 1 else None
    return row


def run_all(codes=None, tests=(1, 2, 3), e_values=E_VALUES, eps_tol=1e-4, progress=None):
    """Every case in every code of ``codes`` (default: those installed here), both variants.

    ``progress(iterable, total)`` wraps the work (a progress bar); returns the list of rows of :func:`run`.
    """
    codes = [c for c in CODES if available(c)] if codes is None else list(codes)
    jobs = [(case, code, variant) for case in cases(tests, e_values) for code in codes for variant in VARIANTS
            if not (variant == "own" and (case.e == 1 or code == "mercurydpm"))]
    rows = []
    for case, code, variant in (progress(jobs, len(jobs)) if progress else jobs):
        row = run(case, code, variant, eps_tol)
        if row is not None:
            rows.append(row)
    return rows
