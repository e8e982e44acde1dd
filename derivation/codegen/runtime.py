"""The numpy runtime of every generated Python module (this file is copied into them verbatim).

A generated module is this file with its docstring replaced by a generated
header and the block between the two ``data`` marker lines replaced by the
generated numbers (:mod:`derivation.codegen.python_target`).  Here the block
holds a placeholder, ``eps = 1 - C_1 u`` on ``[0, 0.5]`` (and for the force
criterion ``1 - C_1 s^2`` in ``s = u^(1/2)``), so that this module can be
imported, linted and doctested as it stands; its numbers are *not* accurate.

Each criterion (``"xi"``: the collision ends when the compression returns to
0; ``"force"``: when the contact force first vanishes) has its own pieces, its
own range ``RANGES[criterion]`` of u and its own variable: the pieces are
rational functions of ``x = u ** POWER[criterion]`` (``u`` itself for ``xi``,
``u^(1/2)`` for ``force``, whose series has half-integer powers).  Everything below the block depends on the data only through the
names defined in it.

Inputs must be real numbers (Python or numpy ints and floats, or arrays of
them): bool, str, complex and object values raise ValueError naming the
argument, as do negative or non-finite ones and values of u beyond
``U_MAX``; in an array, one such element is enough.  A 0-d input gives a
0-d result (a Python float for a Python scalar, a 0-d array for a 0-d array).
Masked arrays (``numpy.ma``) keep their mask: the masked elements are neither
checked nor computed, and the result is masked wherever an input is.

Examples
--------
>>> epsilon_u(0.0)
1.0
>>> import numpy as np
>>> epsilon_u(np.array(0.0)).shape
()
>>> epsilon_u(True)
Traceback (most recent call last):
...
ValueError: u must be a real number or an array of real numbers, got bool
>>> epsilon_u(-1.0)
Traceback (most recent call last):
...
ValueError: u must be non-negative, got minimum -1.0
>>> epsilon_u(np.ma.masked_array([0.0, np.inf], mask=[False, True]))
masked_array(data=[1.0, --],
             mask=[False,  True],
       fill_value=1e+20)
>>> epsilon_u(np.array([0.0, np.inf]))
Traceback (most recent call last):
...
ValueError: u must be finite
>>> epsilon_u(0.1, criterion="clip")
Traceback (most recent call last):
...
ValueError: criterion must be one of 'xi', 'force', got 'clip'
"""

import sys

import numpy as np

__all__ = ["epsilon", "epsilon_u", "collision_time", "collision_time_u", "duration_u", "U_MAX", "RANGES", "THETA_C0",
           "C", "T", "CRITERIA", "ACCURACY", "THREADS", "MODEL", "PARAMETERS"]

# --- data: everything up to the end marker is written by the generator ---
MODEL = {"name": "viscoelastic", "a": "3/2", "b": "1/2"}
#: the physical wrappers' parameters; u = U_SCALE[0] * P0 * P1**U_SCALE[1] * g**U_SCALE[2] and
#: t_c = THETA_C0 * P1**TIME_SCALE[0] * g**TIME_SCALE[1] * collision_time_u(u)
PARAMETERS = ("A", "rho")
U_FORMULA = "(3/2) A rho^(2/5) g^(1/5)"
U_SCALE = (1.5, 0.4, 0.2)
TIME_SCALE = (-0.4, -0.2)
U_MAX = 0.5
THETA_C0 = 3.2180654597190431
C = (1.1534488580952888,)
T = (0.11534488580952888,)
CRITERIA = ("xi", "force")
RANGES = {"xi": 0.5, "force": 0.5}
POWER = {"xi": 1.0, "force": 0.5}
DURATION_POWER = {"xi": 1.0, "force": 0.5}
OPTIONS = {"xi": {"terms": 1, "u_max": 0.5, "tol": 1.0, "digits": 17},
           "force": {"terms": 1, "u_max": 0.5, "tol": 1.0, "digits": 17}}
METHOD = {"xi": {"epsilon": ("placeholder",), "collision_time": ("placeholder",)},
          "force": {"epsilon": ("placeholder",), "collision_time": ("placeholder",)}}
POINTS = {"xi": 0, "force": 0}
ACCURACY = {"xi": {"epsilon": float("nan"), "collision_time": float("nan")},
            "force": {"epsilon": float("nan"), "collision_time": float("nan")}}
#: where the series pieces end; beyond, the strong-damping pieces (none in this placeholder)
SERIES_RANGES = {"xi": 0.5, "force": 0.5}
#: strong-damping pieces per criterion: (u_lo, u_hi, kind, params, coefficients), see derivation.codegen.tails
_TAIL_EPS = {"xi": (), "force": ()}
_TAIL_DUR = {"xi": (), "force": ()}
#: eps in closed form where the law has one (derivation.codegen.tails.closed_eps): (kind, params), else None
_CLOSED_EPS = {"xi": None, "force": None}
# pieces per criterion: (u_lo, u_hi, numerator, denominator), coefficients highest power first, in u ** POWER
_EPS = {"xi": ((0.0, 0.5, (-1.1534488580952888, 1.0), (1.0,)),),
        "force": ((0.0, 0.5, (-1.1534488580952888, 0.0, 1.0), (1.0,)),)}
_DUR = {"xi": ((0.0, 0.5, (0.11534488580952888, 1.0), (1.0,)),),
        "force": ((0.0, 0.5, (-0.1954008129704163, 0.0, 1.0), (1.0,)),)}
# --- end of data ---

_CHUNK = 32768
#: worker threads for large arrays: None uses every core (at most 8), 1 runs in the calling thread only
THREADS = None
_POOLS = {}


def _criterion(criterion):
    if not isinstance(criterion, str) or criterion not in CRITERIA:
        names = ", ".join(repr(c) for c in CRITERIA)
        raise ValueError(f"criterion must be one of {names}, got {criterion!r}")
    return criterion


def _real_array(name, x):
    if isinstance(x, (bool, np.bool_, str, bytes, bytearray, memoryview, complex, np.complexfloating)):
        raise ValueError(f"{name} must be a real number or an array of real numbers, got {type(x).__name__}")
    try:
        a = np.asarray(x)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number or an array of real numbers") from None
    if a.dtype.kind not in "iuf":
        raise ValueError(f"{name} must be a real number or an array of real numbers, got dtype {a.dtype}")
    return a.astype(float, copy=False)


def _array(name, x, zero_ok):
    a = _real_array(name, x)
    if a.size == 0:
        return a
    lo, hi = float(a.min()), float(a.max())
    if not (np.isfinite(lo) and np.isfinite(hi)):
        raise ValueError(f"{name} must be finite")
    if lo < 0 or (lo == 0 and not zero_ok):
        raise ValueError(f"{name} must be {'non-negative' if zero_ok else 'positive'}, got minimum {lo!r}")
    return a


def _range(name, top, criterion):
    if not top <= RANGES[criterion]:
        raise ValueError(f"u = {U_FORMULA} reaches {float(top)!r} > {RANGES[criterion]!r}: outside the "
                         f"range this module is certified for with criterion {criterion!r} (check {name})")


def _masked(fn, args, criterion):
    # masked arrays keep their mask: the function runs on the elements no input masks (only they are checked),
    # and the result is masked wherever an input is
    shape = np.broadcast_shapes(*(np.shape(a) for a in args))
    mask = np.zeros(shape, dtype=bool)
    for a in args:
        if np.ma.isMaskedArray(a):
            mask |= np.broadcast_to(np.ma.getmaskarray(a), shape)
    keep = ~mask
    out = np.ma.masked_all(shape, dtype=float)
    if keep.any():
        data = [np.broadcast_to(_real_array(name, np.ma.getdata(a)), shape)[keep]
                for name, a in zip(_arg_names()[len(args)], args, strict=True)]
        out[keep] = fn(*data, criterion)
    return out


def _any_masked(*args):
    # numpy imports numpy.ma on first use (12 ms): until a caller has, no argument can be a masked array
    ma = sys.modules.get("numpy.ma")
    return ma is not None and any(isinstance(a, ma.MaskedArray) for a in args)


def _result(out, *inputs):
    # 0-d in, 0-d out: a Python float when every input was a Python (or numpy) scalar
    if np.ndim(out) == 0:
        if any(isinstance(x, np.ndarray) for x in inputs):
            return np.asarray(out, dtype=float).reshape(())
        return float(out)
    return out


def _horner(coeffs, x, out):
    np.multiply(x, coeffs[0], out=out)
    for a in coeffs[1:-1]:
        out += a
        out *= x
    out += coeffs[-1]
    return out


def _chunked(coeffs, x, out):
    for i in range(0, x.size, _CHUNK):
        _horner(coeffs, x[i:i + _CHUNK], out[i:i + _CHUNK])
    return out


def _variable(u, power):
    return u if power == 1.0 else (np.sqrt(u) if power == 0.5 else u ** power)


def _evaluate(pieces, u, power=1.0, tail=()):
    shape = u.shape
    u = np.ascontiguousarray(u).reshape(-1)
    out = np.empty_like(u)
    if u.size and u.max() <= pieces[0][1]:
        return _chunked(pieces[0][2], _variable(u, power), out).reshape(shape)
    last = len(pieces) - 1
    for i, (lo, hi, num, den) in enumerate(pieces):
        # without strong-damping pieces the last piece takes everything above its start: the range check has
        # bounded u, and a rounded end of a piece must leave no value unset
        mask = (u >= lo) if i == last and not tail else (u >= lo) & (u <= hi)
        x = _variable(u[mask], power)
        value = np.polyval(num, x)
        if len(den) > 1:
            value /= np.polyval(den, x)
        out[mask] = value
    if tail:
        _strong(tail, u, out)
    return out.reshape(shape)


def _chebyshev(c, z):
    # Clenshaw's recurrence for sum c_j T_j(z)
    b1 = np.zeros_like(z)
    b2 = np.zeros_like(z)
    for a in c[:0:-1]:
        b1, b2 = 2 * z * b1 - b2 + a, b1
    return z * b1 - b2 + c[0]


def _strong(tail, u, out):
    # the strong-damping pieces (derivation.codegen.tails): u in (lo, hi]; log(0) at a critical damping gives
    # 0 and infinity on purpose
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        for lo, hi, kind, params, coeffs in tail:
            mask = (u > lo) & (u <= hi)
            if not mask.any():
                continue
            x = u[mask]
            if kind == "const":
                value = np.full(x.shape, coeffs[0])
            elif kind == "scale-free":  # the linear oscillator at v = u / sqrt(1 + b), criterion xi
                v = x / params[0]
                value = np.where(v < 2, np.exp(-np.pi * v / np.sqrt(np.maximum(4 - v * v, 0.0))), 0.0)
            elif kind == "oscillator":  # the linear law's duration factor 1 / w, criterion xi
                v = x / params[0]
                value = np.where(v < 2, 1 / np.sqrt(np.maximum((1 - v / 2) * (1 + v / 2), 0.0)), np.inf)
            elif kind == "cheb-log":
                value = np.exp(_chebyshev(coeffs, (2 * np.log(x) - params[0] - params[1]) / (params[1] - params[0])))
            elif kind == "cheb-crit":  # u_c as hi + lo: u_c - u keeps its digits next to u_c
                y = np.log((params[2] - x) + params[3])
                value = np.exp(_chebyshev(coeffs, (2 * y - params[0] - params[1]) / (params[1] - params[0])))
            elif kind == "crit-power":
                value = np.exp(coeffs[0] + coeffs[1] * np.log((params[0] - x) + params[1]))
            elif kind == "crit-log":  # the trapping laws' duration next to u_c: logarithmic
                d = (params[0] - x) + params[1]
                value = np.where(d > 0, coeffs[0] + coeffs[1] * np.log(np.maximum(d, 0.0)), np.inf)
            elif kind == "power":
                value = np.exp(coeffs[0] + coeffs[1] * np.log(x))
            else:  # "power-log": its limit at u = inf (an overflowed u) is 0 for a negative power, else inf
                value = np.exp(coeffs[0] + coeffs[1] * np.log(x)) * np.log(x)
                value = np.where(np.isinf(x), 0.0 if coeffs[1] < 0 else np.inf, value)
            out[mask] = value


def _series_log(x):
    # log1p(x) - x for |x| <= 0.1 by its series (25 terms: below 1e-27 of the sum), without the cancellation
    total = np.zeros_like(x)
    term = x  # (-1)^(k+1) x^k
    for k in range(2, 27):
        term = -term * x
        total += term / k
    return total


def _log1p_minus(x):
    # log1p(x) - x, accurate to rounding for every x > -1
    small = np.abs(x) <= 0.1
    out = np.log1p(x) - x
    if small.any():
        out[small] = _series_log(x[small])
    return out


def _equal_exponents(u):
    # a = b: q = u eps solves log1p(-q) + q = log1p(u) - u (the first integral, (1 - q) e^q = (1 + u) e^-u);
    # Newton in q where q <= 1/2, in y = ln(1 - q) beyond (q -> 1 as u grows: 1 - q ~ (1 + u) e^-(1 + u))
    out = np.ones_like(u)
    pos = u > 0
    x = u[pos]
    target = _log1p_minus(x)
    q = np.minimum(x / (1 + 2 * x / 3), 0.5)
    low = x <= 1.0
    ql, tl = q[low], target[low]
    for _ in range(7):  # Newton from this start: relative change 7e-12 after 5 steps, rounding after 6
        ql = np.clip(ql - (_log1p_minus(-ql) - tl) * (1 - ql) / -ql, ql / 2, (1 + ql) / 2)
    th = target[~low]
    y = np.full(th.shape, np.log(0.5))
    for _ in range(8):  # the same in y = ln(1 - q): rounding after 6 steps for every u > 1
        e = np.exp(y)
        y = y - (y + 1 - e - th) / (1 - e)
    q[low] = ql
    q[~low] = -np.expm1(y)
    out[pos] = q / x
    tiny = pos & (u < 1e-8)  # where log1p(u) - u underflows: the series 1 - 2u/3 + 4u^2/9 (error below 1e-24)
    out[tiny] = 1 - u[tiny] * (2 / 3 - u[tiny] * 4 / 9)
    return out


def _closed_eps(kind, params, u):
    # the closed forms of derivation.codegen.tails.closed_eps, for every u >= 0
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        if kind == "equal-exponents":
            return _equal_exponents(u)
        v = u / params[0]
        if kind == "scale-free":  # criterion xi: exp(-pi v / sqrt(4 - v^2)), 0 past u_c
            return np.where(v < 2, np.exp(-np.pi * v / np.sqrt(np.maximum((2 - v) * (2 + v), 0.0))), 0.0)
        # criterion force: exp(-v t/2) at the first zero t of Y + v Y' of the oscillator
        w = np.sqrt(np.maximum((1 - v / 2) * (1 + v / 2), 0.0))
        r = np.sqrt(np.maximum((v / 2 - 1) * (v / 2 + 1), 0.0))
        q = v * v / 2 - 1
        under = np.arctan2(v * w, q) / np.where(w > 0, w, 1.0)
        # tanh(r t) = v r / q; past v = 4 through 1 - v r/q = 1/(q (q + v r)), every digit kept
        over = np.where(v < 4, np.arctanh(v * r / np.where(q > 0, q, 1.0)),
                        np.log((1 + v * r / q) * q * (q + v * r)) / 2) / np.where(r > 0, r, 1.0)
        t = np.where(v < 2, np.where(v > 0, under, np.pi), np.where(v > 2, over, 2.0))
        return np.exp(-v * t / 2)


def _of_u(table, u, criterion, power, tails, closed=None):
    if _any_masked(u):
        return _masked(lambda v, c: _of_u(table, v, c, power, tails, closed), (u,), criterion)
    pieces = table[_criterion(criterion)]
    a = _array("u", u, True)
    if a.size:
        _range("u", a.max(), criterion)
    if closed is not None and closed[criterion] is not None:
        kind, params = closed[criterion]
        return _result(_closed_eps(kind, params, np.asarray(a, dtype=float)), u)
    return _result(_evaluate(pieces, a, power[criterion], tails[criterion]), u)


def epsilon_u(u, criterion="xi"):
    """Coefficient of restitution as a function of the scaled parameter u (U_FORMULA), 0 <= u <= RANGES[criterion]."""
    return _of_u(_EPS, u, criterion, POWER, _TAIL_EPS, _CLOSED_EPS)


def collision_time_u(u, criterion="xi"):
    """Duration factor 1 + sum_p d_p u^p: t_c = THETA_C0 P1^TIME_SCALE[0] g^TIME_SCALE[1] * collision_time_u(u).

    With ``criterion="force"`` the duration is the time until the spheres separate.
    """
    return _of_u(_DUR, u, criterion, DURATION_POWER, _TAIL_DUR)


def duration_u(u, criterion="xi"):
    """Duration in scaled time, THETA_C0 * collision_time_u(u) (the time unit is L/g, L = (g^2/k)^(1/(a+1)))."""
    return THETA_C0 * collision_time_u(u, criterion)


def _fast_range(flat, out, lo, hi, scaled, x_top, exponent):
    # one reduction per chunk: max(x) <= x_top also fails for NaN (negative g gives NaN) and inf
    buf = np.empty(min(_CHUNK, hi - lo))
    with np.errstate(invalid="ignore"):  # negative g: NaN here, then the general path raises
        for i in range(lo, hi, _CHUNK):
            x = np.power(flat[i:min(i + _CHUNK, hi)], exponent, out=buf[: min(_CHUNK, hi - i)])
            if not x.max() <= x_top:
                return False
            _horner(scaled, x, out[i:i + x.size])
    return True


def _workers():
    # numpy releases the GIL inside ufuncs, so chunks can run on all cores (standard library threads)
    import os

    n = max(1, int(THREADS if THREADS is not None else min(os.cpu_count() or 1, 8)))
    if n == 1:
        return None, 1
    if n not in _POOLS:
        from concurrent.futures import ThreadPoolExecutor

        _POOLS[n] = ThreadPoolExecutor(n)
    return _POOLS[n], n


def _fast(g, k, coeffs, top, power):
    # u = k g^U_SCALE[2] (g^(1/5) for the paper's law), the piece a polynomial in u^power = k^power g^(power/5)
    # with every g below the piece's end: Horner in x = g^(power/5) with scaled coefficients, chunk by chunk
    # (data stay in cache); None if any chunk needs the general path
    exponent = U_SCALE[2] * power
    if exponent <= 0:
        return None  # u does not grow with g: the general path
    n = len(coeffs) - 1
    kp = k ** power
    scaled = [c * kp ** (n - i) for i, c in enumerate(coeffs)]
    x_top = top ** power / kp if k > 0 else np.finfo(float).max  # inf and NaN take the general path
    flat = g.reshape(-1)
    out = np.empty_like(flat)
    pool, workers = _workers() if flat.size >= 8 * _CHUNK else (None, 1)
    if pool is None:
        ok = _fast_range(flat, out, 0, flat.size, scaled, x_top, exponent)
    else:
        step = -(-flat.size // (workers * _CHUNK)) * _CHUNK
        jobs = [pool.submit(_fast_range, flat, out, lo, min(lo + step, flat.size), scaled, x_top, exponent)
                for lo in range(0, flat.size, step)]
        ok = all([j.result() for j in jobs])
    return out.reshape(g.shape) if ok else None


def _physical(g, A, rho, g_zero_ok):
    out = _array("g", g, g_zero_ok), _array(PARAMETERS[0], A, True), _array(PARAMETERS[1], rho, False)
    try:
        np.broadcast_shapes(*(a.shape for a in out))
    except ValueError:
        shapes = ", ".join(f"{n} {a.shape}" for n, a in zip(("g", *PARAMETERS), out, strict=True))
        raise ValueError(f"{_names()} must broadcast to one shape, got shapes {shapes}") from None
    return out


def _u(x, A_, rho_):
    # u from x = g^U_SCALE[2]; inf where the product overflows (A = rho = 1e308): eps 0 and an infinite duration,
    # as u grows without bound
    with np.errstate(over="ignore"):
        return U_SCALE[0] * A_ * rho_ ** U_SCALE[1] * x


def _arg_names():
    return {1: ("u",), 3: ("g", *PARAMETERS)}


def _names():
    return f"g, {PARAMETERS[0]} and {PARAMETERS[1]}"


def _epsilon(g, A, rho, criterion="xi"):
    if _any_masked(g, A, rho):
        return _masked(_epsilon, (g, A, rho), criterion)
    pieces = _EPS[_criterion(criterion)]
    closed = _CLOSED_EPS[criterion]
    if (closed is None and isinstance(g, np.ndarray) and g.dtype == np.float64 and g.ndim and g.size
            and isinstance(A, float) and isinstance(rho, float)):
        if np.isfinite(A) and A >= 0 and np.isfinite(rho) and rho > 0:
            out = _fast(np.ascontiguousarray(g), U_SCALE[0] * A * rho ** U_SCALE[1], pieces[0][2], pieces[0][1],
                        POWER[criterion])
            if out is not None:
                return out
    g_, A_, rho_ = _physical(g, A, rho, U_SCALE[2] >= 0)
    u = _u(g_ ** U_SCALE[2], A_, rho_)
    if u.size:
        _range(_names(), u.max(), criterion)
    if closed is not None:
        return _result(_closed_eps(closed[0], closed[1], np.asarray(u, dtype=float)), g, A, rho)
    return _result(_evaluate(pieces, np.asarray(u, dtype=float), POWER[criterion], _TAIL_EPS[criterion]), g, A, rho)


def _collision_time(g, A, rho, criterion="xi"):
    if _any_masked(g, A, rho):
        return _masked(_collision_time, (g, A, rho), criterion)
    pieces = _DUR[_criterion(criterion)]
    g_, A_, rho_ = _physical(g, A, rho, False)
    x = g_ ** U_SCALE[2]
    u = _u(x, A_, rho_)
    if np.size(u):
        _range(_names(), np.max(u), criterion)
    scale = THETA_C0 * rho_ ** TIME_SCALE[0]
    # the paper's law: g^(-1/5) = 1 / g^(1/5), one power and one array pass fewer
    unit = scale / x if TIME_SCALE[1] == -U_SCALE[2] else scale * g_ ** TIME_SCALE[1]
    out = unit * _evaluate(pieces, np.asarray(u, dtype=float), DURATION_POWER[criterion], _TAIL_DUR[criterion])
    return _result(out, g, A, rho)


# --- physical wrappers: the generator writes these in the parameters of other models ---
def epsilon(g, A, rho, criterion="xi"):
    """Coefficient of restitution for impact velocity g, dissipative constant A and rho.

    Scalars or numpy arrays (broadcast); g = 0 gives 1.  ``criterion`` is "xi"
    (the compression returns to 0) or "force" (the contact force first
    vanishes).  Raises ValueError for negative, non-finite or non-real input
    and when u exceeds RANGES[criterion].
    """
    return _epsilon(g, A, rho, criterion)


def collision_time(g, A, rho, criterion="xi"):
    """Duration t_c of the collision (same units as 1/(rho^(2/5) g^(1/5))); g must be positive.

    With ``criterion="force"``, the time until the spheres separate (the contact force vanishes).
    """
    return _collision_time(g, A, rho, criterion)
# --- end of physical wrappers ---
