"""derivation.applications.cooling: rates by two routes, Haff's law, eq. (cool), and the direct simulation."""

import math

import numpy as np
import pytest

from derivation.applications.cooling import (
    _moment,
    collision_frequency,
    dsmc,
    haff,
    rate,
    rate_series,
    solve_cooling,
    tau_haff,
    tau_prime,
    viscoelastic_law,
)
from derivation.codegen import default_module

N_, S_, M_ = 1e6, 1e-3, 4.08e-6   # number density, diameter, mass (steel beads of 1 mm)
RHO = 1.19e15


def eps_of(A):
    gen = default_module()
    return lambda w: gen.epsilon(np.maximum(w, 1e-300), A, RHO)


def test_moment_against_quadrature():
    from scipy.integrate import quad

    T, m = 2e-5, M_
    mu = m / 2
    p = lambda w: math.sqrt(mu / (2 * math.pi * T)) * math.exp(-mu * w * w / (2 * T))  # noqa: E731
    for s in (3.0, 3.2, 4.4):
        num = quad(lambda w, s=s: p(w) * w**s, 0, np.inf, epsabs=0, epsrel=1e-12)[0]
        assert abs(_moment(s, T, m) / num - 1) < 1e-10


def test_haff_law_two_routes():
    T0, eps = 3e-5, 0.8
    tau0 = tau_haff(eps, T0, N_, S_, M_)
    t = np.linspace(0, 20 * tau0, 50)
    numeric = solve_cooling(T0, t, N_, S_, M_, lambda w: eps + 0 * w)
    assert np.max(np.abs(numeric / haff(t, T0, tau0) - 1)) < 1e-8


def test_rate_series_converges_to_quadrature():
    A, T = 1e-7, 3e-5
    full = rate(T, N_, S_, M_, eps_of(A))
    errs = [abs(rate_series(T, N_, S_, M_, A, RHO, terms=k) / full - 1) for k in (2, 6, 12)]
    assert errs[0] > errs[1] > errs[2] and errs[2] < 1e-7


def test_five_thirds_law_at_weak_damping():
    # eq. (cool) is the leading order: exact as u -> 0
    A, T0 = 1e-10, 3e-5
    tau = tau_prime(T0, N_, S_, M_, A, RHO)
    t = np.linspace(0, 30 * tau, 40)
    numeric = solve_cooling(T0, t, N_, S_, M_, eps_of(A))
    rel = np.max(np.abs(numeric / viscoelastic_law(t, T0, tau) - 1))
    u_th = 1.5 * A * RHO**0.4 * (2 * math.sqrt(T0 / M_)) ** 0.2
    assert rel < 3 * u_th and u_th < 1e-3


@pytest.mark.slow
def test_dsmc_follows_the_cooling_equation():
    A, T0 = 1e-7, 3.6e-5
    eps = eps_of(A)
    tau = tau_prime(T0, N_, S_, M_, A, RHO)
    t, T = dsmc(20000, 10 * tau, N_, S_, M_, T0, eps, seed=3)
    numeric = solve_cooling(T0, [t[-1] / 2, t[-1]], N_, S_, M_, eps)
    sim = np.interp([t[-1] / 2, t[-1]], t, T)
    assert np.all(np.abs(sim / numeric - 1) < 0.03)
    assert T[-1] < 0.3 * T0


def test_collision_frequency_scales_with_sqrt_T():
    assert collision_frequency(4.0, 1.0, 1.0, 1.0) == pytest.approx(2 * collision_frequency(1.0, 1.0, 1.0, 1.0))


@pytest.mark.parametrize("bad", [-1.0, 0.0, math.nan])
def test_bad_temperature(bad):
    with pytest.raises(ValueError, match="T"):
        rate(bad, N_, S_, M_, lambda w: 0.9 + 0 * w)
