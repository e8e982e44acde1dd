"""Property tests (hypothesis) of the truncated power-series algebra behind stages 2 and 3, in exact rationals.

Each property is checked against a second route: inverse against multiplication, powers against repeated
multiplication and against each other, composition against the series of the composite evaluated exactly.
"""

from fractions import Fraction

from hypothesis import given, settings
from hypothesis import strategies as st

from derivation.stages import powerseries as ps

small = st.fractions(min_value=-3, max_value=3, max_denominator=7)
unit = st.fractions(min_value=Fraction(1, 2), max_value=3, max_denominator=7)
order = st.integers(min_value=0, max_value=7)


def series(first=small):
    return st.builds(lambda a0, rest: [a0] + rest, first, st.lists(small, min_size=0, max_size=8))


def pad(a, k):
    return (list(a) + [Fraction(0)] * (k + 1))[: k + 1]


@settings(max_examples=60, deadline=None)
@given(series(unit), order)
def test_inverse_times_series_is_one(a, k):
    inv = ps.inverse(pad(a, k), k)
    assert ps.mul(inv, pad(a, k), k) == [1] + [0] * k


@settings(max_examples=60, deadline=None)
@given(st.lists(small, min_size=0, max_size=6), st.integers(min_value=0, max_value=4), order)
def test_integer_power_is_repeated_product(rest, n, k):
    a = pad([Fraction(1)] + rest, k)  # power() takes series with constant term 1
    expected = [Fraction(1)] + [Fraction(0)] * k
    for _ in range(n):
        expected = ps.mul(expected, a, k)
    assert ps.power(a, Fraction(n), k) == expected


@settings(max_examples=60, deadline=None)
@given(st.lists(small, min_size=1, max_size=6), order)
def test_square_root_squared(rest, k):
    a = pad([Fraction(1)] + rest, k)  # constant term 1: the exact square root exists
    r = ps.power(a, Fraction(1, 2), k)
    assert ps.mul(r, r, k) == a


@settings(max_examples=60, deadline=None)
@given(series(), st.lists(small, min_size=1, max_size=6), order, st.fractions(-1, 1, max_denominator=5))
def test_composition_evaluates_like_the_composite_polynomial(f, g_rest, k, x):
    # for polynomials f, g (g(0) = 0), the truncation of f(g(u)) agrees with the exact polynomial product
    g = [Fraction(0)] + g_rest
    comp = ps.compose(pad(f, k), pad(g, k), k)
    full = [Fraction(0)] * (len(f) * len(g) + 1)
    gk = [Fraction(1)]
    for c in f:
        for i, v in enumerate(gk):
            full[i] += c * v
        gk = [sum(gk[j] * g[i - j] for j in range(len(gk)) if 0 <= i - j < len(g)) for i in range(len(gk) + len(g) - 1)]
    assert comp == pad(full, k)
