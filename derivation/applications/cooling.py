r"""Cooling of a homogeneous granular gas of viscoelastic spheres (the paper's eq. (cool)).

Spheres of mass ``m`` and diameter ``sigma`` at number density ``n``, Maxwell
velocity distribution at granular temperature ``T`` (``m <v^2> = 3 T``,
energy units).  The normal relative speed ``w`` of colliding pairs enters with
the flux weight; with the one-dimensional Maxwell density
``p(w) = sqrt(mu / (2 pi T)) exp(-mu w^2 / (2 T))`` of the reduced mass
``mu = m/2`` the Boltzmann collision integral gives

    dT/dt = -(pi/3) n sigma^2 m I(T),   I(T) = int_0^inf p(w) w^3 (1 - eps(w)^2) dw,

the paper's ``T' ~ int int (1 - eps^2) |v1 - v2|^3 f f``.  For constant eps,
``I = 4 (1 - eps^2) T^(3/2) / (sqrt(pi) m^(3/2))`` and ``T = T0 / (1 + t/tau0)^2``
(Haff's law).  For viscoelastic spheres ``1 - eps^2 = 2 C_1 kappa w^(1/5) + ...``
with ``kappa = (3/2) A rho^(2/5)``; the leading term gives
``T = T0 / (1 + t/tau')^(5/3)`` (eq. (cool)).  :func:`rate` evaluates ``I`` with
the full ``eps(w)`` by quadrature, :func:`rate_series` with the exact series
term by term (Maxwell moments in Gamma functions), and :func:`dsmc` simulates
the gas directly.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from ..checks import InputError, positive
from ..model import scaled_velocity
from ..stages.coefficients import coefficients

__all__ = ["rate", "rate_series", "haff", "tau_haff", "tau_prime", "viscoelastic_law", "solve_cooling", "dsmc",
           "collision_frequency"]


@functools.lru_cache(maxsize=4)
def _gauss_legendre(n):
    return np.polynomial.legendre.leggauss(n)


def _moment(s, T, m):
    # int_0^inf p(w) w^s dw with p the 1-d Maxwell density of the reduced mass m/2
    mu = m / 2
    return math.sqrt(mu / (2 * math.pi * T)) * 0.5 * math.gamma((s + 1) / 2) * (2 * T / mu) ** ((s + 1) / 2)


def _prefactor(n, sigma, m):
    return math.pi / 3 * n * sigma**2 * m


def rate(T, n, sigma, m, epsilon):
    """``dT/dt`` for the velocity-dependent ``epsilon(w)`` (a vectorised function of the normal speed).

    Gauss-Legendre quadrature (400 nodes) on ``w = sqrt(2 T / mu) x`` over ``x`` in
    ``[0, 12]`` (the Maxwell weight beyond is below 1e-60).

    Examples
    --------
    Constant eps reproduces Haff's rate:

    >>> T, n, s, m = 2e-6, 1e3, 1e-3, 4e-6
    >>> haff_rate = -4 / 3 * math.sqrt(math.pi) * n * s**2 * (1 - 0.81) * T**1.5 / math.sqrt(m)
    >>> abs(rate(T, n, s, m, lambda w: 0.9 + 0 * w) / haff_rate - 1) < 1e-12
    True
    """
    T = positive(T, "T")
    mu = m / 2
    scale = math.sqrt(2 * T / mu)
    x, wts = _gauss_legendre(400)
    x = 6 * (x + 1)
    wts = 6 * wts
    w = scale * x
    integrand = np.exp(-x * x) * w**3 * (1 - np.asarray(epsilon(w)) ** 2)
    integral = math.sqrt(mu / (2 * math.pi * T)) * scale * float(np.sum(wts * integrand))
    return -_prefactor(n, sigma, m) * integral


def rate_series(T, n, sigma, m, A, rho, terms=6, digits=20):
    """``dT/dt`` with ``1 - eps^2`` expanded in the exact series, each term averaged exactly.

    An asymptotic expansion in ``kappa T^(1/10)``; useful while
    ``kappa (T/m)^(1/10)`` is small.

    Examples
    --------
    >>> from derivation import epsilon
    >>> T, n, s, m, A, rho = 1e-5, 1e3, 1e-3, 4e-6, 1e-6, 6.3e11
    >>> full = rate(T, n, s, m, lambda w: epsilon(w, A, rho))
    >>> bool(abs(rate_series(T, n, s, m, A, rho, terms=8) / full - 1) < 1e-6)
    True
    """
    r = coefficients(terms, digits)
    e = [1.0] + [(-1) ** k * float(r.C[k - 1]) for k in range(1, terms + 1)]
    sq = np.convolve(e, e)[: terms + 1]  # eps^2 as a series in u
    kappa = scaled_velocity(1.0, A, rho)  # u = kappa g^(1/5)
    integral = -sum(sq[k] * kappa**k * _moment(3 + k / 5, T, m) for k in range(1, terms + 1))
    return -_prefactor(n, sigma, m) * integral


def tau_haff(eps, T0, n, sigma, m):
    """Haff's time ``tau0`` for constant ``eps``: ``T = T0 / (1 + t/tau0)^2``.

    Examples
    --------
    >>> round(tau_haff(0.9, 1.0, 1.0, 1.0, 1.0), 6)
    4.454128
    """
    B = 4 / 3 * math.sqrt(math.pi) * n * sigma**2 * (1 - eps**2) / math.sqrt(m)
    return 2 / (B * math.sqrt(T0))


def haff(t, T0, tau0):
    """Haff's law ``T0 / (1 + t/tau0)^2``."""
    return T0 / (1 + np.asarray(t) / tau0) ** 2


def tau_prime(T0, n, sigma, m, A, rho):
    """``tau'`` of eq. (cool) from the leading term ``1 - eps^2 = 2 C_1 kappa w^(1/5)``.

    ``dT/dt = -B' T^(8/5)`` gives ``T = T0 (1 + t/tau')^(-5/3)``, ``tau' = 5 / (3 B' T0^(3/5))``.

    Examples
    --------
    >>> t = tau_prime(1e-5, 1e3, 1e-3, 4e-6, 1e-6, 6.3e11)
    >>> f"{t:.4e}"
    '1.8654e+03'
    """
    lead = rate_series(1.0, n, sigma, m, A, rho, terms=1)  # = -B' * 1^(8/5) exactly for the k = 1 term
    return 5 / (3 * (-lead) * T0**0.6)


def viscoelastic_law(t, T0, tau):
    """``T0 / (1 + t/tau)^(5/3)`` (eq. (cool))."""
    return T0 / (1 + np.asarray(t) / tau) ** (5 / 3)


def solve_cooling(T0, times, n, sigma, m, epsilon):
    """``T(t)`` from ``dT/dt = rate(T)`` with the full ``epsilon(w)`` (scipy, tight tolerance).

    Parameters
    ----------
    times : array
        Increasing times, starting at 0 or later.
    """
    from scipy.integrate import solve_ivp  # heavy: scipy's import costs more than most calls

    times = np.asarray(times, dtype=float)
    sol = solve_ivp(lambda t, y: [rate(y[0], n, sigma, m, epsilon)], (0.0, float(times[-1])), [T0], t_eval=times,
                    rtol=1e-10, atol=T0 * 1e-14, method="LSODA")
    return sol.y[0]


def collision_frequency(T, n, sigma, m):
    """Hard-sphere collision frequency per particle, ``4 sqrt(pi) n sigma^2 sqrt(T/m)``.

    Examples
    --------
    >>> round(collision_frequency(1.0, 1.0, 1.0, 1.0), 6)
    7.089815
    """
    return 4 * math.sqrt(math.pi) * n * sigma**2 * math.sqrt(T / m)


def dsmc(N, t_end, n, sigma, m, T0, epsilon, resolution=0.02, seed=0):
    """Direct simulation of a homogeneous granular gas; returns ``(times, T)``.

    Each step pairs the particles at random (disjoint pairs), draws an impact
    direction ``e`` uniformly on the sphere and lets a pair collide with
    probability ``(N - 1) 4 pi sigma^2 max(g.e, 0) dt / V`` (``V = N / n``),
    which gives every particle the hard-sphere collision rate; colliding
    pairs get ``g_n' = -epsilon(g_n) g_n``.  The step is ``resolution`` mean
    collision times at the current temperature.  ``epsilon`` is any
    vectorised function of the normal speed, for example a generated module's
    ``lambda w: module.epsilon(w, A, rho)``.

    Examples
    --------
    Elastic particles keep their temperature:

    >>> t, T = dsmc(2000, 1.0, 1.0, 1.0, 1.0, 1.0, lambda w: 1.0 + 0 * w)
    >>> bool(abs(T[-1] / T[0] - 1) < 1e-12)
    True
    """
    rng = np.random.default_rng(seed)
    V = N / n
    v = rng.normal(0.0, math.sqrt(T0 / m), (N, 3))
    v -= v.mean(axis=0)
    t = 0.0
    T = m * np.mean(np.sum(v * v, axis=1)) / 3
    times, temps = [t], [T]
    while t < t_end:
        dt = min(resolution / collision_frequency(T, n, sigma, m), t_end - t)
        k = (N - 1) * 4 * math.pi * sigma**2 * dt / V
        perm = rng.permutation(N)
        i, j = perm[0::2][: N // 2], perm[1::2][: N // 2]
        e = rng.normal(size=(len(i), 3))
        e /= np.linalg.norm(e, axis=1)[:, None]
        gn = np.einsum("ij,ij->i", v[i] - v[j], e)
        p = k * np.maximum(gn, 0.0)
        if p.max(initial=0.0) > 1:
            raise InputError(f"resolution too coarse: collision probability {p.max():.2f} > 1")
        hit = rng.random(len(i)) < p
        if hit.any():
            ii, jj, ee, g = i[hit], j[hit], e[hit], gn[hit]
            dv = (0.5 * (1 + np.asarray(epsilon(g))) * g)[:, None] * ee
            v[ii] -= dv
            v[jj] += dv
        t += dt
        T = m * np.mean(np.sum((v - v.mean(axis=0)) ** 2, axis=1)) / 3
        times.append(t)
        temps.append(T)
    return np.array(times), np.array(temps)
