"""The public API of CONVENTIONS.md ("The public API"): what ``import derivation`` gives, for any model and criterion.

Strings (``"tsuji"``, ``"a=2,b=1/3"``, ``"force"``) become a :class:`~derivation.model.Model` and a
:class:`~derivation.model.Criterion` here, once; everything below takes the typed values.  The package face
(:mod:`derivation`) loads this module on first use, so that ``derivation --help`` need not.
"""


from .applications import calibration as _calibration
from .applications import evaluation as _evaluation
from .applications.contacts import Material, Pair, Wall
from .checks import InputError as _InputError
from .model import Model, criterion_from, model_from
from .stages.coefficients import Expansion, exact_coefficients
from .stages.coefficients import expansion as _expansion
from .stages.series import eta_terms, x_terms

__all__ = ["Model", "Material", "Pair", "Wall", "Expansion", "stiffness", "calibrate", "epsilon", "collision_time",
           "coefficients", "exact_coefficients", "eta_terms", "x_terms"]


def _parameters(c, k, A, rho):
    """The two physical parameters, given positionally (``c``, ``k``) or by the paper's names (``A``, ``rho``)."""
    if A is not None:
        if c is not None:
            raise _InputError("A: give the damping parameter once, as c or as A")
        c = A
    if rho is not None:
        if k is not None:
            raise _InputError("rho: give the stiffness once, as k or as rho")
        k = rho
    if c is None or k is None:
        raise _InputError(f"{'c' if c is None else 'k'} is needed: give the damping parameter c (A for the paper's "
                          "law) and the stiffness k (rho)")
    return c, k


def stiffness(young, poisson, radius, density, model="viscoelastic"):
    """The stiffness ``k`` of two identical spheres: ``k = 4 Y_eff sqrt(R_eff) / (3 m_eff)`` per unit reduced mass.

    The paper's ``rho`` (``k`` of ``xi'' + k xi^a + c xi^b xi' = 0``) for every law with Hertz's elastic force
    (``a = 3/2``), with ``Y_eff = Y / (2 (1 - nu^2))``, ``R_eff = R/2`` and ``m_eff = m/2``.  For two different
    spheres or a sphere on a wall, :class:`Pair` and :class:`Wall` have the same :meth:`~Pair.stiffness`.

    Parameters
    ----------
    young : float
        Young's modulus (Pa), positive.
    poisson : float
        Poisson's ratio, in (-1, 1/2).
    radius : float
        Radius of each sphere (m), positive.
    density : float
        Mass density (kg/m^3), positive.
    model : str or Model
        A law with ``a = 3/2``; others (the linear spring) take their stiffness from the DEM code and are refused.

    Returns
    -------
    float
        ``k`` in m^(-1/2) s^(-2).

    Raises
    ------
    ValueError
        Naming the argument: a non-positive or non-finite input, a Poisson ratio out of range, a law that is not
        Hertzian, or a ``k`` beyond double precision.

    Examples
    --------
    Two steel spheres of 1 cm (the paper's ``rho = 2 Y sqrt(R_eff) / (3 m_eff (1 - nu^2))``):

    >>> f"{stiffness(2.1e11, 0.3, 0.01, 7800.0):.4e}"
    '6.6591e+11'
    """
    return Pair(Material(young, poisson, density), radius).stiffness(model_from(model))


def calibrate(eps, g, k, model="viscoelastic", criterion="xi"):
    """The damping parameter that gives the coefficient of restitution ``eps`` at the impact speed ``g``.

    ``eps(u) = eps`` is solved on the model's certified module (or its closed form, or for a member ``a=P,b=Q``
    without a module by direct integration), and the value found is checked by one direct integration.

    Parameters
    ----------
    eps : float
        The measured coefficient of restitution, in (0, 1].
    g : float or None
        The relative normal impact speed (m/s) at which it was measured, positive; None for the laws whose eps
        does not depend on g (tsuji, linear).
    k : float
        The stiffness (:func:`stiffness`; the paper's ``rho``).
    model : str or Model
        The contact law: ``"viscoelastic"`` (the paper's, default), ``"tsuji"``, ``"hertz-dashpot"``,
        ``"linear"``, ``"hunt-crossley"``, ``"a=P,b=Q"`` or a :class:`Model`.
    criterion : {"xi", "force"}
        How the collision ends: ``"xi"`` when the overlap returns to zero, ``"force"`` when the contact force
        first vanishes (codes that clip the normal force at zero).

    Returns
    -------
    float
        ``A`` (s) for the paper's law, the damping constant ``c`` per unit effective mass otherwise.

    Raises
    ------
    ValueError
        Naming the argument, for bad input or a target the law does not reach.

    Examples
    --------
    >>> f"{calibrate(0.9, 1.0, 6.3e11):.10e}"
    '1.1725820537e-06'
    >>> c = calibrate(0.5, None, 1e6, model="linear")
    >>> round(c / 1e3, 9)                               # 2 |ln e| sqrt(k) / sqrt(pi^2 + ln^2 e)
    0.430907524
    """
    return _calibration.calibrate(eps, g, k, model_from(model), criterion_from(criterion)).damping


def epsilon(g, c=None, k=None, criterion="xi", model="viscoelastic", *, A=None, rho=None):
    """Coefficient of restitution ``eps(g)`` of any model and criterion.

    Named models run their shipped, certified modules: relative error below 1e-12 against direct integration
    over every ``u >= 0`` (the module's header states how much: series and Pade pieces, then strong-damping
    pieces fitted to direct integration up to u = 1000, then the derived power laws).  A member ``a=P,b=Q``
    without one is integrated directly, once per distinct u, up to u = 1000.

    Parameters
    ----------
    g : float or numpy array
        Relative normal impact speed (m/s), non-negative.
    c, k : float or numpy array
        The damping parameter (``A`` of the paper's law, in s; ``c`` per unit effective mass otherwise) and the
        stiffness (``rho``; ``k``); may also be given as ``A=`` and ``rho=``.  Broadcast with ``g``.
    A, rho : float or numpy array, optional
        The paper's names of ``c`` and ``k``, as keywords (``epsilon(g, A=..., rho=...)``).
    criterion : {"xi", "force"}
        ``"xi"``: the collision ends when the compression returns to 0 (the paper); ``"force"``: when the contact
        force first vanishes (delayed recovery, as in DEM codes that clip the force at zero).
    model : str or Model
        ``"viscoelastic"`` (the paper's, default), ``"tsuji"``, ``"hertz-dashpot"``, ``"linear"``,
        ``"hunt-crossley"`` or ``"a=P,b=Q"``.

    Returns
    -------
    float or numpy array
        eps in [0, 1]; 1 at g = 0 for the paper's law; 0 past a critical damping (criterion xi).

    Raises
    ------
    ValueError
        Naming the argument, for a negative, non-finite or non-real input, or an unknown criterion or model.

    Examples
    --------
    >>> round(epsilon(1.0, 1e-6, 6.3e11), 12)
    0.913953289051
    >>> round(epsilon(1.0, 1e-6, 6.3e11, criterion="force"), 11)  # direct integration: 0.914358011936433
    0.91435801194
    >>> round(epsilon(1.0, 30.0, 1e4, model="tsuji"), 9)          # direct integration: 0.6535512826406848
    0.653551283
    >>> round(epsilon(1.0, 0.3, 1.0, model="a=2,b=1/3"), 9)       # mpmath integration: 0.6392796158561019
    0.639279616
    """
    c, k = _parameters(c, k, A, rho)
    return _evaluation.epsilon(g, c, k, criterion_from(criterion), model_from(model))


def collision_time(g, c=None, k=None, criterion="xi", model="viscoelastic", *, A=None, rho=None):
    """Duration ``t_c`` of the collision (for ``"force"``, until the spheres part), of any model; see :func:`epsilon`.

    For the paper's law ``t_c = Theta_c0 rho^(-2/5) g^(-1/5) (1 + T_1 u + T_2 u^2 + ...)``; every law from the same
    certified module as :func:`epsilon`, with the same accuracy; past a critical damping it is infinite.

    Parameters
    ----------
    g : float or numpy array
        Relative normal impact speed (m/s), positive.
    c, k : float or numpy array
        As for :func:`epsilon` (also ``A=``, ``rho=``).
    A, rho : float or numpy array, optional
        The paper's names of ``c`` and ``k``, as keywords.
    criterion : {"xi", "force"}
        ``"xi"``: until the compression returns to 0 (the paper); ``"force"``: until the contact force vanishes.
    model : str or Model
        The contact law: ``"viscoelastic"`` (the paper's, default), ``"tsuji"``, ``"hertz-dashpot"``,
        ``"linear"``, ``"hunt-crossley"``, ``"a=P,b=Q"`` or a :class:`Model`.

    Returns
    -------
    float or numpy array
        The duration in seconds (the time unit of the inputs); ``inf`` past a critical damping.

    Raises
    ------
    ValueError
        Naming the argument, for g <= 0 or a negative, non-finite or non-real input.

    Examples
    --------
    >>> print(f"{collision_time(1.0, 1e-6, 6.3e11):.10e}")
    6.1937831338e-05
    >>> print(f"{collision_time(1.0, 1e-6, 6.3e11, criterion='force'):.10e}")  # direct integration: 6.04375467071e-05
    6.0437546707e-05
    >>> print(f"{collision_time(1.0, 30.0, 1e4, model='tsuji'):.8e}")        # direct integration: 8.499147091e-02
    8.49914709e-02
    """
    c, k = _parameters(c, k, A, rho)
    return _evaluation.collision_time(g, c, k, criterion_from(criterion), model_from(model))


def coefficients(order, digits=20, model="viscoelastic", criterion="xi"):
    """The series of eps and of the duration in u, to ``u^order``, every digit checked (one result for every model).

    Parameters
    ----------
    order : int
        The highest power of u, from 1 to 60 (with the criterion force the half-integer powers below it too).
    digits : int
        Significant digits, from 1 to 1000, each confirmed by a second run with more guard digits.
    model : str or Model
        The contact law: ``"viscoelastic"`` (the paper's, default), ``"tsuji"``, ``"hertz-dashpot"``,
        ``"linear"``, ``"hunt-crossley"``, ``"a=P,b=Q"`` or a :class:`Model`.
    criterion : {"xi", "force"}

    Returns
    -------
    Expansion
        ``eps_terms`` and ``duration_terms`` (``{power: value}``), ``T_0`` (the undamped duration in scaled
        time); for the criterion xi also the paper's view: ``C``, ``T``, ``theta_c0`` and ``paper_strings()``.

    Raises
    ------
    ValueError
        Naming the argument, for an order or digits out of range or a request estimated over 10 minutes.

    Examples
    --------
    >>> C, T, theta = coefficients(2, 12).paper_strings()
    >>> C, theta
    (['1.15344885810', '0.798266560945'], '3.21806545972')
    >>> coefficients(2, 12, model="hunt-crossley").strings()[0]     # 1 - 2u/3 + 4u^2/9 - ... exactly
    {'1': '-0.666666666667', '2': '0.444444444444'}
    """
    return _expansion(order, digits, criterion_from(criterion), model_from(model))

