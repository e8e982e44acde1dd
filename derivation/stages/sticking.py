r"""The sticking velocity derived: how ``g_s`` scales with the damping and the surface energy, and how eps goes to 0.

The exit energy.  With an attraction that is conservative inside the contact (DMT's constant ``f``, JKR's contact)
the mechanical energy per unit mass falls only by the damping's work ``D(g)``, so at the end of the contact

    eps^2 g^2 / 2 = g^2 / 2 - U_0 - D(g),

``U_0`` the work the contact keeps however it is left (0 for DMT, JKR's snap-in energy ``-potential(0)``).  The
spheres stick where the right side is negative; ``D`` is smooth in ``g``, so at the sticking velocity the right
side crosses 0 linearly and **eps goes to 0 as a square root**, ``eps ~ sqrt(2 (g_s - D'(g_s) ) (g - g_s)) / g_s``.

Weak damping.  To first order in the damping, ``D`` is the damping's work along the undamped orbit.  For DMT the
sticking speeds go to 0 with the damping, and the undamped orbit at ``g -> 0`` is the fall into the attraction's
well: from ``xi = 0`` at rest to ``xi_m = ((a+1) f / k)^(1/a)`` (where ``k xi^(a+1)/(a+1) = f xi``) and back, at the
speed ``|xi'| = sqrt(2 f xi - 2 k xi^(a+1)/(a+1))``.  Its damping work ``D_0 = 2 c int_0^xi_m xi^b |xi'| d xi`` gives,
with ``xi = xi_m Y`` and ``v_w = sqrt(2 f xi_m)``,

    g_s^2 -> 2 D_0 = 4 c xi_m^(b+1) v_w K,    K = B((2b+3)/(2a), 3/2) / a      (c -> 0),

exact as the damping goes to 0 (:func:`dmt_sticking_velocity_weak`, :func:`sticking_constant`).  So
``g_s ~ c^(1/2) f^((2b+a+3)/(4a)) k^(-(2b+3)/(4a))``: for the viscoelastic (paper's) law
``g_s ~ A^(1/2) gamma^(11/12)``, Tsuji's ``gamma^(5/6)``, a Hertz dashpot's ``gamma^(3/4)``, the linear law's
``g_s = f sqrt(2 pi c) k^(-3/4)`` (``K = pi/8``: a damped oscillator about ``f/k`` of energy ``f^2/(2k)`` loses
``c f^2/(2k)`` a unit time over one period ``2 pi/sqrt(k)``).  In the first-order coefficient of eps
(:func:`derivation.stages.closed_forms.adhesive_first_order_loss`) the same law is ``2 u C_1(w) = 1`` at large
adhesion groups ``w``, where ``C_1(w) -> 2 K X_m^(b+1) sqrt(2 w X_m)``, ``X_m = ((a+1) w)^(1/a)``.

Near ``g_s`` at weak damping ``D`` hardly depends on ``g`` (``g ~ g_s << v_w``), so ``eps^2 = 1 - (g_s/g)^2``: the
curve every weakly damped DMT contact follows near sticking, whatever its law.

JKR.  Undamped, the snap-in energy ``-U(0)`` is lost at the snap-off and the spheres stick below
``g_0 = sqrt(-2 U(0))`` (the elastic JKR limit; Thornton and Ning's (1998) sticking velocity is of this form), with
the contact ending at LAMMPS's pull-off distance (the point of the largest pull)

    -2 U(0) = 2 kappa (pi w)^(5/3) R^(4/3) E^(-2/3) / m,   kappa = 3 2^(2/3) / 5 - 3 3^(1/3) / 10 = 0.5197657...,

``w = 2 gamma`` (:func:`jkr_elastic_sticking_velocity`; computed by sympy from the JKR relations in the contact
radius: :func:`derive_jkr_kappa`).  Written with the pull-off force ``F_c = (3/2) pi w R`` it is
``g_0 = 0.72724 (F_c^5 / (E^2 R m^3))^(1/6)``.  With weak damping the orbit at ``g_0`` (from the snap-in to the
pull-off point, where it arrives at rest) adds its damping work: ``g_s^2 = g_0^2 + 2 D_0 + O(c^2)``
(:func:`jkr_sticking_velocity_weak`).

Examples
--------
>>> import mpmath
>>> from derivation.model import MODELS
>>> mpmath.nstr(sticking_constant(MODELS["linear"], 30), 25)   # the damped oscillator's pi/8 = 0.39269908169872415480783042...
'0.3926990816987241548078304'
>>> mpmath.nstr(sticking_constant(MODELS["viscoelastic"], 20), 15)  # B(4/3, 3/2) / (3/2)
'0.305930641161917'
"""

from __future__ import annotations

import math

import mpmath

from ..adhesion import adhesion_from
from ..checks import InputError, nonnegative, positive
from ..model import VISCOELASTIC

__all__ = ["sticking_constant", "dmt_sticking_velocity_weak", "jkr_kappa", "derive_jkr_kappa",
           "jkr_elastic_sticking_velocity", "jkr_sticking_velocity_weak", "jkr_eps_first_order"]


def _mp(q):
    return mpmath.mpf(q.numerator) / q.denominator


def _constants(model, damping, stiffness):
    """``(k, c)``: the stiffness and the damping constant per unit mass from the model's two parameters, each checked
    under its own name (``A``, ``rho`` for the paper's law)."""
    p0, p1 = model.parameters
    k = positive(stiffness, p1)
    return k, model.damping(nonnegative(damping, p0), k)


def sticking_constant(model, dps=15):
    r"""``K = B((2b+3)/(2a), 3/2) / a``: the damping work of DMT's fall into the attraction's well, in its units
    (``D_0 = 2 c xi_m^(b+1) v_w K``), for the model's exponents.

    Parameters
    ----------
    model : derivation.model.Model
    dps : int
        Digits.

    Returns
    -------
    mpmath.mpf

    Examples
    --------
    >>> from derivation.model import MODELS
    >>> mpmath.nstr(sticking_constant(MODELS["tsuji"], 20), 12)
    '0.364297597183'
    """
    with mpmath.workdps(dps + 5):
        a, b = _mp(model.a), _mp(model.b)
        value = mpmath.beta((2 * b + 3) / (2 * a), mpmath.mpf(3) / 2) / a
    with mpmath.workdps(dps):
        return +value


def dmt_sticking_velocity_weak(damping, stiffness, adhesion, model=VISCOELASTIC):
    r"""The sticking velocity of DMT's attraction in the limit of weak damping: ``sqrt(4 c xi_m^(b+1) v_w K)``
    (module docstring), exact as the damping goes to 0; the integration's ``g_s``
    (:func:`derivation.arbiter.adhesion.sticking_velocity`) approaches it with a relative difference proportional
    to the damping (measured: 9.85e-3 at ``u(v_w) = 0.01`` and 9.85e-4 at 0.001 for the paper's law, 1.17 u for Tsuji's, 1.5 u
    for the linear law; ``u(v_w)`` the model's u at the well's speed ``v_w``).

    Parameters
    ----------
    damping, stiffness : float
        The model's parameters (the paper's law: ``A`` and ``rho``).
    adhesion : float or derivation.adhesion.AdhesiveTerm
        DMT's attraction per unit effective mass (a number ``f``, or a ``dmt`` term per unit mass).
    model : derivation.model.Model

    Returns
    -------
    float
        ``g_s`` (0.0 without damping or without adhesion).

    Examples
    --------
    >>> from derivation.model import MODELS
    >>> round(dmt_sticking_velocity_weak(0.01, 1.0, 0.5, MODELS["linear"]) / (0.5 * math.sqrt(2 * math.pi * 0.01)), 12)
    1.0
    """
    k, c = _constants(model, damping, stiffness)
    term = adhesion_from(adhesion)
    if not term.constant:
        raise InputError(f"adhesion: the weak-damping law is DMT's (a constant attraction), got {term.kind}",
                         name="adhesion")
    f = term.force(0.0)
    if f == 0 or c == 0:
        return 0.0
    a, b = float(model.a), float(model.b)
    xi_m = ((a + 1.0) * f / k) ** (1.0 / a)
    v_w = math.sqrt(2.0 * f * xi_m)
    return math.sqrt(4.0 * c * xi_m ** (b + 1.0) * v_w * float(sticking_constant(model)))


def derive_jkr_kappa():
    r"""``kappa`` of the elastic JKR limit as sympy computes it: ``-U(0)`` in units of
    ``(pi w)^(5/3) R^(4/3) E^(-2/3)``, the integral of JKR's force over the overlap from the pull-off point
    (contact radius ``(9/8)^(1/3)``) to the snap-in (``2^(1/3)``), in the contact radius
    ``s = a (E / (pi w R^2))^(1/3)``: ``delta = s^2 - sqrt(2 s)``, ``F = 4 s^3 / 3 - sqrt(8 s^3)``.

    Examples
    --------
    >>> derive_jkr_kappa()
    -3*3**(1/3)/10 + 3*2**(2/3)/5
    """
    import sympy as sp  # heavy: sympy's import costs about a second

    s = sp.symbols("s", positive=True)
    delta = s**2 - sp.sqrt(2 * s)
    force = sp.Rational(4, 3) * s**3 - sp.sqrt(8 * s**3)
    work = sp.integrate(sp.expand(force * sp.diff(delta, s)), (s, sp.Rational(9, 8) ** sp.Rational(1, 3),
                                                                  2 ** sp.Rational(1, 3)))
    return sp.nsimplify(sp.simplify(-work))


def jkr_kappa(dps=15):
    """``kappa = 3 2^(2/3)/5 - 3 3^(1/3)/10`` (:func:`derive_jkr_kappa`) at ``dps`` digits.

    Examples
    --------
    >>> mpmath.nstr(jkr_kappa(20), 15)
    '0.519765760088697'
    """
    with mpmath.workdps(dps + 5):
        value = 3 * mpmath.cbrt(4) / 5 - 3 * mpmath.cbrt(3) / 10
    with mpmath.workdps(dps):
        return +value


def jkr_elastic_sticking_velocity(contact):
    r"""``g_0 = sqrt(2 kappa (pi w)^(5/3) R^(4/3) E^(-2/3) / m)``, ``w = 2 gamma``: the speed below which an
    undamped JKR contact (:class:`derivation.adhesion.JKRContact`, ``m`` its :attr:`mass`) sticks.

    Examples
    --------
    >>> from derivation.adhesion import JKRContact
    >>> c = JKRContact(1e9, 1e-5, 0.05, 4e-12)
    >>> round(jkr_elastic_sticking_velocity(c) / math.sqrt(-2 * c.potential(0.0)), 12)   # the closed-form potential
    1.0
    """
    w = 2.0 * contact.gamma
    return math.sqrt(2.0 * float(jkr_kappa()) * (math.pi * w) ** (5.0 / 3.0) * contact.R ** (4.0 / 3.0)
                     * contact.E ** (-2.0 / 3.0) / contact.mass)


def _jkr_damping_work(contact, model, energy, dps):
    """``int (a^2/R)^b |delta'| d delta`` (the damping work over ``c``) along the undamped JKR orbit of energy
    ``energy`` above the pull-off point's (``delta'^2/2 + U(delta) = energy``, ``U`` 0 there): in from contact to
    the deepest overlap and out to the pull-off point, by quadrature in the contact radius ``a``.  Returns
    ``(work, U(0))``, as mpmath numbers."""
    b = _mp(model.b)
    E, R, m = (mpmath.mpf(x) for x in (contact.E, contact.R, contact.mass))
    w = 2 * mpmath.mpf(contact.gamma)
    C = mpmath.sqrt(2 * mpmath.pi * w / E)   # delta = a^2/R - C sqrt(a)

    def V(a):   # the potential in the contact radius, up to a constant (JKRContact._V, here at dps digits)
        return (8 * E * a**5 / (15 * R * R) - 4 * E * C * a**mpmath.mpf(3.5) / (3 * R) + E * C * C * a * a / 2) / m

    a_end = mpmath.cbrt(9 * mpmath.pi * w * R * R / (8 * E))    # the pull-off point
    a_in = mpmath.cbrt(2 * mpmath.pi * w * R * R / E)           # delta = 0: the snap-in

    def U(a):
        return V(a) - V(a_end)

    def left(a):
        return energy - U(a)

    # beyond the deepest overlap: Hertz's (15/8)^(1/5) (energy m R^2/E)^(1/5), deeper with the attraction
    a_max = mpmath.findroot(left, (a_in, 4 * a_in + 2 * (energy * m * R * R / E) ** 0.2), solver="anderson")

    def integrand(a):
        return (a * a / R) ** b * mpmath.sqrt(max(2 * left(a), 0)) * (2 * a / R - C / (2 * mpmath.sqrt(a)))

    work = 2 * mpmath.quad(integrand, [a_in, a_max]) + mpmath.quad(integrand, [a_end, a_in])
    return work, U(a_in)


def jkr_eps_first_order(g, damping, stiffness, contact, model=VISCOELASTIC, dps=20):
    r"""eps of a JKR collision to first order in the damping: ``eps^2 = 1 + 2 U(0)/g^2 - 2 c D_1(g)/g^2``, ``D_1``
    the damping work over ``c`` along the undamped orbit of the impact speed ``g`` (snap-in, the deepest overlap,
    the pull-off point), ``U(0) < 0`` the snap-in's energy (JKR's elastic loss, exact); 0.0 where the right side is
    negative (stuck).  For DMT's attraction the same first order is
    :func:`derivation.stages.closed_forms.adhesive_first_order_loss`.

    Parameters
    ----------
    g : float
        Relative normal impact speed.
    damping, stiffness : float
        The model's parameters (the damping :func:`derivation.arbiter.adhesion.collide_jkr` applies,
        ``c (a^2/R)^b delta'``).
    contact : derivation.adhesion.JKRContact
        Per unit effective mass.
    model : derivation.model.Model
    dps : int
        Digits of the quadrature.

    Returns
    -------
    float

    Examples
    --------
    >>> from derivation.adhesion import JKRContact
    >>> c = JKRContact(0.75, 1.0, 0.01)
    >>> round(jkr_eps_first_order(1.0, 0.0, 1.0, c) - math.sqrt(1 + 2 * c.potential(0.0)), 12)   # undamped: exact
    0.0
    """
    g = positive(g, "g")
    _, c = _constants(model, damping, stiffness)
    with mpmath.workdps(dps):
        u0 = mpmath.mpf(contact.potential(0.0))
        work = _jkr_damping_work(contact, model, g * g / 2 + u0, dps)[0] if c and contact.gamma else 0
        square = 1 + 2 * u0 / g**2 - 2 * c * work / g**2
        return float(mpmath.sqrt(square)) if square > 0 else 0.0


def jkr_sticking_velocity_weak(damping, stiffness, contact, model=VISCOELASTIC, dps=20):
    r"""The JKR sticking velocity to first order in the damping: ``sqrt(g_0^2 + 2 D_0)``, ``D_0`` the damping work
    ``c int (a^2/R)^b |delta'| d delta`` along the undamped orbit at ``g_0`` (in to the deepest overlap, out to the
    pull-off point, ``|delta'| = sqrt(-2 U(delta))``), by quadrature in the contact radius.  The damping is
    :func:`derivation.arbiter.adhesion.collide_jkr`'s, ``c (a^2/R)^b delta'``.

    Returns
    -------
    float

    Examples
    --------
    >>> from derivation.adhesion import JKRContact
    >>> c = JKRContact(0.75, 1.0, 0.01)
    >>> jkr_sticking_velocity_weak(0.0, 1.0, c) == jkr_elastic_sticking_velocity(c)
    True
    """
    _, c = _constants(model, damping, stiffness)
    g0 = jkr_elastic_sticking_velocity(contact)
    if c == 0 or contact.gamma == 0:
        return g0
    with mpmath.workdps(dps):
        work, u0 = _jkr_damping_work(contact, model, mpmath.mpf(0), dps)   # the orbit at g_0 has energy 0
        return float(mpmath.sqrt(-2 * u0 + 2 * c * work))
