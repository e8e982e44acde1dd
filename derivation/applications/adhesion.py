r"""Calibration of an adhesive (DMT) contact from measurements: the damping for a measured eps at a known
adhesion, and damping and adhesion together from a measured eps and a measured sticking velocity.

Both invert :func:`derivation.arbiter.adhesion.collide_dmt` (direct integration) by bracketing and bisection on a
monotone function: at fixed ``g`` and adhesion, eps falls as the damping grows; at fixed damping the sticking
velocity grows with the adhesion.

Examples
--------
>>> c = calibrate_dmt(0.5, 2.0, 1.0, 0.3, model="linear")
>>> from derivation.arbiter.adhesion import collide_dmt
>>> from derivation.model import model_from
>>> round(collide_dmt(2.0, c, 1.0, 0.3, model_from("linear")).eps, 9)
0.5
"""

from __future__ import annotations

from ..arbiter.adhesion import collide_dmt, sticking_velocity
from ..checks import InputError, interval, nonnegative, positive
from ..model import model_from

__all__ = ["calibrate_dmt", "calibrate_dmt_from_sticking"]


def _eps(g, damping, k, f, model):
    r = collide_dmt(g, damping, k, f, model)
    return 0.0 if r.stuck else r.eps


def calibrate_dmt(eps, g, stiffness, adhesion, model="viscoelastic", rel=1e-12):
    """The damping whose DMT collision at ``g`` with the adhesion ``adhesion`` (per unit effective mass) has the
    coefficient of restitution ``eps``.

    Parameters
    ----------
    eps : float
        The measured eps, in (0, 1].
    g : float
        The relative normal impact speed it was measured at, positive.
    stiffness, adhesion : float
        ``k`` (the paper's ``rho``) and the attraction per unit effective mass, non-negative.
    model : str or Model

    Returns
    -------
    float
        The model's damping parameter (``A`` for the paper's law, ``c`` otherwise).

    Raises
    ------
    ValueError
        Naming ``eps`` for a target no damping reaches (the largest eps, undamped, is 1).
    """
    model = model_from(model)
    eps = interval(eps, "eps", 0, 1, lo_open=True)
    g = positive(g, "g")
    k = positive(stiffness, model.parameters[1])
    f = nonnegative(adhesion, "adhesion")
    if eps == 1:
        return 0.0
    from scipy.optimize import brentq  # heavy: only here

    lo, hi = 0.0, model.damping_for(1.0, g, k)   # u = 1 to start; doubled until eps falls below the target
    for _ in range(200):
        if _eps(g, hi, k, f, model) < eps:
            break
        lo, hi = hi, 2.0 * hi
    else:  # pragma: no cover
        raise InputError(f"eps: no damping gives {eps} at g = {g}", name="eps")
    # eps falls continuously with the damping (to 0 where the spheres stick): Brent's method on eps - target
    return brentq(lambda d: _eps(g, d, k, f, model) - eps, lo, hi, xtol=1e-300, rtol=max(rel, 1e-15))


def calibrate_dmt_from_sticking(eps, g, g_sticking, stiffness, model="viscoelastic", rel=1e-9):
    """Damping and adhesion together, from eps measured at ``g`` and the measured sticking velocity
    ``g_sticking < g``: for each adhesion the damping that gives eps (:func:`calibrate_dmt`), and the adhesion
    whose sticking velocity is the measured one.

    Returns
    -------
    (float, float)
        The damping parameter and the adhesion (per unit effective mass).

    Examples
    --------
    >>> c, f = calibrate_dmt_from_sticking(0.5, 2.0, 0.4, 1.0, model="linear", rel=1e-6)
    >>> from derivation.arbiter.adhesion import sticking_velocity
    >>> from derivation.model import model_from
    >>> round(sticking_velocity(c, 1.0, f, model_from("linear"), rel=1e-6), 4)
    0.4
    """
    model = model_from(model)
    eps = interval(eps, "eps", 0, 1, lo_open=True)
    g = positive(g, "g")
    gs = positive(g_sticking, "g_sticking")
    k = positive(stiffness, model.parameters[1])
    if not gs < g:
        raise InputError(f"g_sticking must lie below g (the spheres part at g = {g}), got {gs}", name="g_sticking")
    if eps == 1:
        raise InputError("eps: with eps = 1 (no damping) nothing sticks: no sticking velocity to match", name="eps")

    def excess(f):
        c = calibrate_dmt(eps, g, k, f, model, rel=rel)
        return sticking_velocity(c, k, f, model, rel=rel) - gs

    from scipy.optimize import brentq  # heavy: only here

    lo, hi = 0.0, gs * gs * 1e-3
    for _ in range(200):
        if excess(hi) > 0:
            break
        lo, hi = hi, 2.0 * hi
    else:  # pragma: no cover
        raise InputError("g_sticking: no adhesion gives this sticking velocity with this eps", name="g_sticking")
    # the sticking velocity grows continuously with the adhesion (the damping following it): Brent's method
    f = brentq(excess, lo, hi, xtol=1e-300, rtol=max(rel, 1e-15))
    return calibrate_dmt(eps, g, k, f, model, rel=rel), f
