"""The numpy runtime of every generated Python module (this file is copied into them verbatim).

A generated module is this file with its docstring replaced by a generated
header and the block between the two ``data`` marker lines replaced by the
generated numbers (:mod:`derivation.codegen.python_target`).  Here the block
holds a placeholder, ``eps = 1 - C_1 u`` on ``[0, 0.5]``, so that this module
can be imported, linted and doctested as it stands; its numbers are *not*
accurate.  Everything below the block depends on the data only through the
names defined in it.

Inputs must be real numbers (Python or numpy ints and floats, or arrays of
them): bool, str, complex and object values raise ValueError naming the
argument, as do negative or non-finite ones and values of u beyond
``U_MAX``.  A 0-d input gives a 0-d result (a Python float for a Python
scalar, a 0-d array for a 0-d array).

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
>>> epsilon_u(0.1, criterion="clip")
Traceback (most recent call last):
...
ValueError: criterion must be one of 'xi', got 'clip'
"""

import numpy as np

__all__ = ["epsilon", "epsilon_u", "collision_time", "collision_time_u", "U_MAX", "THETA_C0", "C", "T",
           "CRITERIA", "ACCURACY", "THREADS"]

# --- data: everything up to the end marker is written by the generator ---
U_MAX = 0.5
THETA_C0 = 3.2180654597190431
C = (1.1534488580952888,)
T = (0.11534488580952888,)
CRITERIA = ("xi",)
OPTIONS = {"order": 1, "u_max": 0.5, "tol": 1.0, "digits": 17}
METHOD = {"xi": {"epsilon": ("placeholder",), "collision_time": ("placeholder",)}}
POINTS = {"xi": 0}
ACCURACY = {"xi": {"epsilon": float("nan"), "collision_time": float("nan")}}
# pieces per criterion: (u_lo, u_hi, numerator, denominator), coefficients highest power first
_EPS = {"xi": ((0.0, 0.5, (-1.1534488580952888, 1.0), (1.0,)),)}
_DUR = {"xi": ((0.0, 0.5, (0.11534488580952888, 1.0), (1.0,)),)}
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
    if isinstance(x, (bool, np.bool_, str, bytes, complex, np.complexfloating)):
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


def _range(name, top):
    if top > U_MAX:
        raise ValueError(f"u = (3/2) A rho^(2/5) g^(1/5) reaches {float(top)!r} > U_MAX = {U_MAX!r}: outside the "
                         f"range this module is certified for (check {name})")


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


def _evaluate(pieces, u):
    shape = u.shape
    u = np.ascontiguousarray(u).reshape(-1)
    out = np.empty_like(u)
    if u.size and u.max() <= pieces[0][1]:
        return _chunked(pieces[0][2], u, out).reshape(shape)
    for lo, hi, num, den in pieces:
        mask = (u >= lo) & (u <= hi)
        x = u[mask]
        value = np.polyval(num, x)
        if len(den) > 1:
            value /= np.polyval(den, x)
        out[mask] = value
    return out.reshape(shape)


def _of_u(table, u, criterion):
    pieces = table[_criterion(criterion)]
    a = _array("u", u, True)
    if a.size:
        _range("u", a.max())
    return _result(_evaluate(pieces, a), u)


def epsilon_u(u, criterion="xi"):
    """Coefficient of restitution as a function of u = (3/2) A rho^(2/5) g^(1/5), 0 <= u <= U_MAX."""
    return _of_u(_EPS, u, criterion)


def collision_time_u(u, criterion="xi"):
    """Duration factor 1 + sum T_k u^k: t_c = THETA_C0 rho^(-2/5) g^(-1/5) * collision_time_u(u)."""
    return _of_u(_DUR, u, criterion)


def _fast_range(flat, out, lo, hi, scaled, x_top):
    # one reduction per chunk: max(x) <= x_top also fails for NaN (negative g gives NaN) and inf
    buf = np.empty(min(_CHUNK, hi - lo))
    with np.errstate(invalid="ignore"):  # negative g: NaN here, then the general path raises
        for i in range(lo, hi, _CHUNK):
            x = np.power(flat[i:min(i + _CHUNK, hi)], 0.2, out=buf[: min(_CHUNK, hi - i)])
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


def _fast(g, k, coeffs, top):
    # u = k g^(1/5) with every g in [0, (top/k)^5]: Horner in x = g^(1/5) with scaled
    # coefficients, chunk by chunk (data stay in cache); None if any chunk needs the general path
    n = len(coeffs) - 1
    scaled = [c * k ** (n - i) for i, c in enumerate(coeffs)]
    x_top = top / k if k > 0 else np.inf
    flat = g.reshape(-1)
    out = np.empty_like(flat)
    pool, workers = _workers() if flat.size >= 8 * _CHUNK else (None, 1)
    if pool is None:
        ok = _fast_range(flat, out, 0, flat.size, scaled, x_top)
    else:
        step = -(-flat.size // (workers * _CHUNK)) * _CHUNK
        jobs = [pool.submit(_fast_range, flat, out, lo, min(lo + step, flat.size), scaled, x_top)
                for lo in range(0, flat.size, step)]
        ok = all([j.result() for j in jobs])
    return out.reshape(g.shape) if ok else None


def _physical(g, A, rho, g_zero_ok):
    return _array("g", g, g_zero_ok), _array("A", A, True), _array("rho", rho, False)


def epsilon(g, A, rho, criterion="xi"):
    """Coefficient of restitution for impact velocity g, dissipative constant A and rho.

    Scalars or numpy arrays (broadcast); g = 0 gives 1.  Raises ValueError for
    negative, non-finite or non-real input and when u exceeds U_MAX.
    """
    pieces = _EPS[_criterion(criterion)]
    if (isinstance(g, np.ndarray) and g.dtype == np.float64 and g.ndim and g.size
            and isinstance(A, float) and isinstance(rho, float)):
        if np.isfinite(A) and A >= 0 and np.isfinite(rho) and rho > 0:
            out = _fast(np.ascontiguousarray(g), 1.5 * A * rho ** 0.4, pieces[0][2], pieces[0][1])
            if out is not None:
                return out
    g_, A_, rho_ = _physical(g, A, rho, True)
    u = 1.5 * A_ * rho_ ** 0.4 * g_ ** 0.2
    if u.size:
        _range("g, A and rho", u.max())
    return _result(_evaluate(pieces, np.asarray(u, dtype=float)), g, A, rho)


def collision_time(g, A, rho, criterion="xi"):
    """Duration t_c of the collision (same units as 1/(rho^(2/5) g^(1/5))); g must be positive."""
    pieces = _DUR[_criterion(criterion)]
    g_, A_, rho_ = _physical(g, A, rho, False)
    x = g_ ** 0.2
    u = 1.5 * A_ * rho_ ** 0.4 * x
    if np.size(u):
        _range("g, A and rho", np.max(u))
    out = THETA_C0 * rho_ ** -0.4 / x * _evaluate(pieces, np.asarray(u, dtype=float))
    return _result(out, g, A, rho)
