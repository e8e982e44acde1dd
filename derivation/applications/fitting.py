r"""Fitting the damping of a contact model to a table of measured eps(g), with its uncertainty.

The model's one damping constant (``A`` for the viscoelastic law, ``c`` with ``k = rho`` for the others,
CONVENTIONS.md "Fitting measured data") is found by weighted least squares on the shipped *certified*
evaluators (no ODE in the loop):

    chi^2(p) = sum_i ((eps_i - eps(g_i; p)) / sigma_i)^2,

minimised over the range of p for which every point stays inside the module's certified range of u.  The
standard uncertainty is ``sqrt((J^T W J)^-1)`` from the Jacobian at the minimum, scaled by the reduced
chi-square when no ``sigma`` is given (the scatter of the residuals then measures the noise), as
``scipy.optimize.curve_fit`` with ``absolute_sigma`` true or false.  With several models (``model="all"``) the fits
are ranked by chi-square; all models have one parameter, so the Akaike criterion orders them the same way and
its differences say whether the data can tell them apart (``delta_aic < 2``: not).

Examples
--------
>>> import numpy as np
>>> from derivation.codegen import default_module
>>> g = np.geomspace(0.1, 10, 12)
>>> data = Data(g, default_module().epsilon(g, 2e-6, 1e10), None, list(range(2, 14)), "example")
>>> r = fit(data, 1e10)
>>> f"{r.value:.6e}", r.parameter, r.n
('2.000000e-06', 'A', 12)
"""

from __future__ import annotations

import contextlib
import csv
import dataclasses
import gc
import io
import itertools
import json
import math
import os
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..checks import InputError, positive, read_regular, table_lines
from ..codegen import model_module
from ..model import CRITERIA, MODELS, VISCOELASTIC
from ..stages.separation import departs

__all__ = ["EXAMPLE_DATA", "Data", "Fit", "read_data", "parse_data", "fit", "fit_all"]


#: A synthetic drop-test table shipped with the package (made by examples/make_synthetic_data.py: direct
#: integration, A = 3e-6 s, rho = 1e10, plus seeded noise; no published table was available to the project).
EXAMPLE_DATA = str(Path(__file__).resolve().parents[1] / "data" / "synthetic_steel.csv")


@dataclass(frozen=True)
class Data:
    """Measured points: ``g``, ``eps``, optional ``sigma`` (arrays) and the line of each point in its file."""
    g: np.ndarray
    eps: np.ndarray
    sigma: object
    lines: list
    source: str


def _short(value, limit=40):
    text = repr(value)
    return text if len(text) <= limit else text[:limit] + f"... ({len(text)} characters)"


def _number(text, column, line, source, label="line"):
    if isinstance(text, bool) or not isinstance(text, (str, int, float)):  # JSON true, [1], {"x": 1}: not numbers
        raise InputError(f"{source}, {label} {line}: column {column!r} is not a number: {json.dumps(text)[:40]}")
    try:
        value = float(text.strip() if isinstance(text, str) else text)  # str.strip's whitespace, as the header's
    except (TypeError, ValueError, OverflowError):
        raise InputError(f"{source}, {label} {line}: column {column!r} is not a number: {_short(text)}") from None
    if not math.isfinite(value):
        raise InputError(f"{source}, {label} {line}: column {column!r} is not finite: {_short(text)}")
    return value


#: The standard deviations a table may give: eps lies in (0, 1], so a larger sigma says nothing, and one below
#: 1e-15 is below the rounding of eps in double precision (its weight 1/sigma^2 would also leave double range).
SIGMA_RANGE = (1e-15, 1.0)
#: The largest table file read (bytes).
MAX_DATA_BYTES = 64 * 2**20


def _cells(line, n, source):
    try:
        return next(csv.reader(io.StringIO(line)))
    except csv.Error as exc:  # a cell beyond the csv module's field limit (131072 characters), a stray NUL
        raise InputError(f"{source}, line {n}: not a CSV row ({exc})") from None


def parse_data(text, source="data", fmt=None):
    """Points from CSV (header ``g,eps[,sigma]``, ``#`` comments) or JSON (a list of objects with those keys).

    Raises ValueError with the line number for a missing column, a non-numeric cell, eps outside (0, 1],
    g <= 0, sigma <= 0, a duplicated header name, an empty table.  A table is read by columns: a million rows
    in about a second, a refusal included (the first row that fails a check is found, then checked in full).

    Examples
    --------
    >>> d = parse_data("# drop tests\\ng,eps\\n0.5,0.91\\n1.0,0.88\\n")
    >>> d.g.tolist(), d.lines
    ([0.5, 1.0], [3, 4])
    >>> parse_data("g,eps\\n1.0,1.2\\n")
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: data, line 2: eps must be in (0, 1], got 1.2
    """
    text = text.removeprefix("\ufeff")  # a UTF-8 byte-order mark (spreadsheet exports) is not part of the header
    if fmt is None:
        fmt = "json" if text.lstrip().startswith(("[", "{")) else "csv"
    with _collector_paused():  # a million small containers: the cyclic collector would triple the time
        if fmt == "json":
            where, columns, has_sigma = _json_columns(text, source)
            label = "entry"
        else:
            where, columns, has_sigma = _csv_columns(text, source)
            label = "line"
        if not where:
            raise InputError(f"{source}: no data points", name=source)
        values = _checked_columns(where, columns, has_sigma, source, label, fmt)
    return Data(values[0], values[1], values[2] if has_sigma else None, where, source)


@contextlib.contextmanager
def _collector_paused():
    was = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was:
            gc.enable()


def _json_columns(text, source):
    """Entry numbers and the raw ``g``, ``eps`` (and ``sigma``) of a JSON table (None where a key is missing)."""
    plain = _plain_json(text)
    if plain is not None:
        return plain
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(f"{source}, line {exc.lineno}: not valid JSON ({exc.msg})") from None
    except ValueError:  # a number Python will not convert (an integer of more than 4300 digits)
        raise InputError(f"{source}: a number in the JSON has too many digits", name=source) from None
    except RecursionError:
        raise InputError(f"{source}: JSON nested too deeply (a table is a list of objects with keys g, eps)", name=source) from None
    if not isinstance(doc, list):
        raise InputError(f"{source}: JSON data must be a list of objects with keys g, eps (and sigma)", name=source)
    if set(map(type, doc)) - {dict}:  # (map over the list: C loops, a million entries in a few tenths of a second)
        first = next(i for i, item in enumerate(doc, 1) if type(item) is not dict)
        raise InputError(f"{source}, entry {first}: not an object with keys g, eps")
    with_sigma = sum(map(dict.__contains__, doc, itertools.repeat("sigma")))
    has_sigma = bool(doc) and with_sigma == len(doc)
    if with_sigma and not has_sigma:
        first = next(i for i, item in enumerate(doc, 1) if "sigma" not in item)
        raise InputError(f"{source}, entry {first}: sigma is missing (give it for every point or none)")
    keys = ("g", "eps") + (("sigma",) if has_sigma else ())
    return list(range(1, len(doc) + 1)), [list(map(dict.get, doc, itertools.repeat(k))) for k in keys], has_sigma


#: The three keys a JSON table's objects may have, each replaced by one control character in :func:`_plain_json`.
_JSON_KEYS = {"g": "\x01", "eps": "\x02", "sigma": "\x03"}
#: What is left of a number when its characters are deleted (the skeleton of the table), and the key marks deleted.
_NUMBER_CHARACTERS = str.maketrans("", "", "0123456789eE+-.")
_KEY_MARKS = str.maketrans("", "", "\x01\x02\x03")


def _json_numbers_only(cells):
    """Whether every cell of ``",".join(cells)`` that float() reads is written as JSON writes a number: no leading
    zero, no plus sign, a digit on both sides of a point, no negative zero (found by counting, not by a regular
    expression: a million rows in a few hundredths of a second)."""
    d = "," + cells + ","
    if any(bad in d for bad in (",+", ",.", ".,", ".e", ".E", ",-.", ",-0,")):
        return False
    for zero in (",0", ",-0"):  # a zero that starts a cell (after its sign) is the whole integer part
        n = d.count(zero)
        if n and n != d.count(zero + ".") and n != sum(d.count(zero + after) for after in ".eE,"):
            return False
    return True


def _plain_json(text):
    """:func:`_json_columns` of the common JSON table in a few operations over the whole text: a list of objects
    with the same keys (``g``, ``eps`` and optionally ``sigma``) in the same order, numbers as values, no white
    space but json.dump's (after ``,`` and ``:``).  The structure is checked as one string (the table with its
    numbers deleted against the one expected), each number as JSON writes numbers and by float(): a million rows
    in about a second, where json.loads alone takes more.  None for any other text, which json.loads reads."""
    t = text.strip()
    if not (t.startswith('[{"') and t.endswith("}]")) or any(c in t for c in "\x00\x01\x02\x03"):
        return None
    # the separators of the first object (json.dump's ", " and ": ", or none) are those of every object
    first = t[2:t.index("}")]
    comma, colon = (", ", ": ") if '": ' in first else (",", ":")
    names = [part.partition(colon)[0][1:-1] for part in first.split(comma)]
    if len(set(names)) != len(names) or not {"g", "eps"} <= set(names) <= set(_JSON_KEYS):
        return None
    for name in names:
        t = t.replace(f'"{name}"{colon}', _JSON_KEYS[name])
    rows = t.count("{")
    template = "{" + comma.join(_JSON_KEYS[name] for name in names) + "}"
    if t.translate(_NUMBER_CHARACTERS) != "[" + comma.join([template] * rows) + "]":
        return None  # (white space anywhere else, another key, order or value: not this table)
    cells = t[2:-2].replace("}" + comma + "{", comma).translate(_KEY_MARKS)
    if comma != ",":
        cells = cells.replace(comma, ",")
    if not _json_numbers_only(cells):
        return None
    try:
        values = np.array(cells.split(","), dtype=float)
    except ValueError:
        return None
    if not np.isfinite(values).all():  # beyond double range: json.loads reads it, the checks name it
        return None
    width = len(names)
    has_sigma = "sigma" in names
    columns = [values[names.index(k)::width] for k in ("g", "eps") + (("sigma",) if has_sigma else ())]
    return list(range(1, rows + 1)), columns, has_sigma


def _csv_columns(text, source):
    """Line numbers and the raw cells of ``g``, ``eps`` (and ``sigma``) of a CSV table."""
    plain = _plain_csv(text)
    if plain is not None:
        return plain
    lines = table_lines(text)
    content = [(n, line) for n, line in enumerate(lines, 1) if line.strip() and not line.lstrip().startswith("#")]
    if not content:
        raise InputError(f"{source}: empty (no header line and no data)", name=source)
    n0, header_line = content[0]
    header = [h.strip().lower() for h in _cells(header_line, n0, source)]
    seen = set()
    for h in header:
        if h in seen:
            raise InputError(f"{source}, line {n0}: column {h!r} appears twice in the header")
        seen.add(h)
    for need in ("g", "eps"):
        if need not in header:
            raise InputError(f"{source}, line {n0}: the header must name the columns g and eps "
                             f"(and optionally sigma), got {header_line.strip()!r}")
    has_sigma = "sigma" in header
    width = len(header)
    body = content[1:]
    where = [n for n, _ in body]
    split = [_cells(line, n, source) for n, line in body]
    for n, cells in zip(where, split, strict=True):
        if len(cells) != width:
            raise InputError(f"{source}, line {n}: {len(cells)} cells for {width} columns")
    return where, [[cells[header.index(c)] for cells in split]
                   for c in ("g", "eps") + (("sigma",) if has_sigma else ())], has_sigma


def _plain_csv(text):
    """:func:`_csv_columns` of the common table in a few operations over the whole text (no comments, blank
    lines, quotes or NUL bytes; a header ``g,eps[,sigma]`` in any order, rows of as many cells): without quotes a
    row is its text split at commas, as csv.reader splits it.  None for any other table, which is read line by
    line."""
    body = text.replace("\r\n", "\n").replace("\r", "\n").rstrip()
    if "#" in body or '"' in body or "\0" in body or _BLANK_LINE.search(body):
        return None
    first, _, rest = body.partition("\n")
    header = [h.strip().lower() for h in first.split(",")]
    if not first.strip() or not rest or len(set(header)) != len(header) or not {"g", "eps"} <= set(header):
        return None
    width, rows = len(header), rest.count("\n") + 1
    cells = rest.replace("\n", ",").split(",")
    if len(cells) != width * rows:
        return None  # a row of another width: the line-by-line reading names it
    has_sigma = "sigma" in header
    columns = [cells[header.index(c)::width] for c in ("g", "eps") + (("sigma",) if has_sigma else ())]
    return list(range(2, rows + 2)), columns, has_sigma


#: A line with nothing but white space (``str.strip``'s) between two line ends.
_BLANK_LINE = re.compile(r"\n\s*\n")


def _as_floats(column, fmt):
    """The column as floats, NaN where a cell is not a plain number (a string for CSV, an int or float for JSON:
    the rows with a NaN are checked one by one).  Converted in blocks: a block with a bad cell cell by cell."""
    if isinstance(column, np.ndarray):  # read by _plain_json: floats already
        return column
    plain = (int, float) if fmt == "json" else (str,)
    if fmt == "json" and set(map(type, column)) <= _NUMBERS:  # the common JSON table: numbers only, at once
        try:
            return np.array(column, dtype=float)
        except OverflowError:  # an integer beyond double range: found below, cell by cell
            pass
    out = np.empty(len(column))
    for start in range(0, len(column), _BLOCK):
        block = column[start:start + _BLOCK]
        try:
            if fmt != "json" or set(map(type, block)) <= _NUMBERS:  # CSV cells are strings
                out[start:start + len(block)] = np.fromiter(map(float, block), dtype=float, count=len(block))
                continue
        except (ValueError, OverflowError):
            pass
        for i, c in enumerate(block, start):
            try:
                out[i] = float(c) if type(c) in plain else math.nan
            except (ValueError, OverflowError):
                out[i] = math.nan
    return out


#: Cells converted at once by :func:`_as_floats`.
_BLOCK = 4096
_NUMBERS = {int, float}


def _checked_columns(where, columns, has_sigma, source, label, fmt):
    """``[g, eps(, sigma)]`` as arrays after every check; the first row (in table order) that the vectorised
    checks do not pass goes through :func:`_checked_row`, which raises its refusal (or, for a cell that is a
    number in another spelling, such as a JSON string, gives its values)."""
    values = [_as_floats(c, fmt) for c in columns]
    g, e = values[0], values[1]
    with np.errstate(invalid="ignore"):
        ok = (g > 0) & (g < math.inf) & (e > 0) & (e <= 1)
        if has_sigma:
            ok &= (values[2] >= SIGMA_RANGE[0]) & (values[2] <= SIGMA_RANGE[1])
    for i in np.flatnonzero(~ok):
        row = dict(zip(("g", "eps", "sigma")[:len(columns)], (col[i] for col in columns), strict=True))
        for v, x in zip(values, _checked_row(where[i], row, has_sigma, source, label), strict=True):
            v[i] = x
    return values


def _checked_row(n, r, has_sigma, source, label):
    """``(g, eps[, sigma])`` of one row after every check, in the order of the refusals (the first that fails
    raises)."""
    place = f"{source}, {label} {n}"
    for column in ("g", "eps") + (("sigma",) if has_sigma else ()):
        if column not in r or r[column] is None or (isinstance(r[column], str) and not r[column].strip()):
            raise InputError(f"{place}: column {column!r} is missing", name=place)
    gv = _number(r["g"], "g", n, source, label)
    ev = _number(r["eps"], "eps", n, source, label)
    if not gv > 0:
        raise InputError(f"{place}: g must be positive, got {gv!r}", name=place)
    if not 0 < ev <= 1:
        raise InputError(f"{place}: eps must be in (0, 1], got {ev!r}", name=place)
    if not has_sigma:
        return gv, ev
    sv = _number(r["sigma"], "sigma", n, source, label)
    if not SIGMA_RANGE[0] <= sv <= SIGMA_RANGE[1]:
        raise InputError(f"{place}: sigma must lie in [{SIGMA_RANGE[0]:g}, {SIGMA_RANGE[1]:g}] (a standard "
                         f"deviation of eps, which lies in (0, 1], above its rounding), got {sv!r}", name=place)
    return gv, ev, sv


def read_data(path):
    """:func:`parse_data` of a file (``.json`` as JSON, anything else as CSV)."""
    text = read_regular(path, "data", MAX_DATA_BYTES)  # bounded: /dev/zero, a FIFO or a huge file is refused
    return parse_data(text, os.path.basename(path), "json" if path.lower().endswith(".json") else None)


def _evaluator(model):
    m = model_module(model)
    if m is None:
        raise InputError(f"model {model.name}: fitting needs a shipped certified module (the named models)", name="model")
    return m


@dataclass(frozen=True)
class Fit:
    """One model's damping constant fitted to measured points (:func:`fit`).

    Attributes
    ----------
    model : Model
    criterion : Criterion
    parameter : str
        The constant fitted, in the model's own terms (``"A"`` for the paper's law, ``"c"`` otherwise).
    value, std : float
        Its value and standard deviation (from sigma where given, else from the scatter of the residuals).
    chi2, chi2_reduced : float
        The weighted sum of squared residuals, and per degree of freedom (``n - 1``).
    n : int
        The number of points.
    residuals : tuple of float
        Measured minus fitted eps, in the order of the data.
    sigma_given : bool
    k : float
        The stiffness the fit used (``rho`` for the paper's law).
    at_bound : bool
        The value at the end of the certified range (the data want more damping than it covers).
    u_range : tuple of float
        The u the fitted curve spans over the data.
    aic, delta_aic : float or None
        Akaike's criterion and its difference to the best fit (:func:`fit_all` only).
    indistinguishable : bool or None
        ``delta_aic < 2`` (:func:`fit_all` only).
    """
    model: object
    criterion: str
    parameter: str
    value: float
    std: float
    chi2: float
    chi2_reduced: float
    n: int
    residuals: tuple
    sigma_given: bool
    k: float
    at_bound: bool
    u_range: tuple
    aic: float | None = None
    delta_aic: float | None = None
    indistinguishable: bool | None = None


def fit(data, k, model=VISCOELASTIC, criterion="xi"):
    """Weighted least-squares fit of one model's damping constant to measured points.

    Parameters
    ----------
    data : Data
    k : float
        ``rho`` of the material (for the other models their stiffness ``k = rho``).
    model : str or Model
    criterion : {"xi", "force"}

    Returns
    -------
    Fit

    Raises
    ------
    ValueError
        Fewer than two points, or a point no parameter can reach (named by its line).
    """
    from scipy.optimize import minimize_scalar  # heavy: scipy's import costs more than most calls

    k = positive(k, "rho")
    n = len(data.g)
    if n < 2:
        raise InputError(f"data: {n} point(s) for one parameter and its uncertainty; give at least 2", name="data")
    m = _evaluator(model)
    top = m.RANGES[criterion]
    if top == float("inf"):  # a module for every u: search up to where eps is half the lowest measured
        top, floor = 1.0, 0.5 * float(np.min(data.eps))
        while float(m.epsilon_u(top, criterion)) > floor and top < 1e12:
            top *= 2
    lowest = float(m.epsilon_u(top, criterion))
    for e, line in zip(data.eps, data.lines, strict=True):
        if e < lowest:
            raise InputError(f"{data.source}, line {line}: eps = {e!r} is below {lowest:.4f}, the lowest eps of the "
                             f"model {model.name} (criterion {criterion!r}) in its certified range: no damping fits it")
    s = model.u(data.g, 1.0, k)  # u = p * s(g) for the damping parameter p
    if not (np.all(np.isfinite(s)) and np.all(s > 0)):
        raise InputError(f"rho = {k!r} and the velocities give a scale of u outside double precision; rescale the units", name="rho")
    # the parameter in units of the largest one that keeps every point in the certified range, q = p / p_max in
    # [0, 1], so that the search and the Jacobian are of order one whatever the units
    p_max = top / float(np.max(s))
    r = s / float(np.max(s)) * top  # u = q r
    w = 1.0 / data.sigma**2 if data.sigma is not None else np.ones(n)

    def f(q):
        return m.epsilon_u(np.minimum(q * r, top), criterion)

    def chi2(q):
        return float(np.sum(w * (data.eps - f(q)) ** 2))

    # the minimum in [0, 1]: a coarse scan, then bounded Brent on the best bracket
    grid = np.linspace(0.0, 1.0, 65)
    i = int(np.argmin([chi2(q) for q in grid]))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]
    q = float(minimize_scalar(chi2, bounds=(lo, hi), method="bounded", options={"xatol": 1e-14}).x)

    def jacobian(q):
        h = 1e-6 * max(q, 1e-3)
        lo_, hi_ = max(q - h, 0.0), min(q + h, 1.0)
        return (f(hi_) - f(lo_)) / (hi_ - lo_)

    # chi^2 is flat to rounding within sqrt(machine epsilon) of its minimum: Gauss-Newton steps on the
    # residuals themselves give the last digits
    for _ in range(3):
        J = jacobian(q)
        info = float(np.sum(w * J**2))
        if not info > 0:
            break
        q = min(max(q + float(np.sum(w * J * (data.eps - f(q)))) / info, 0.0), 1.0)
    J = jacobian(q)
    resid = data.eps - f(q)
    chi2_min = float(np.sum(w * resid**2))
    red = chi2_min / (n - 1)
    info = float(np.sum(w * J**2))
    var = 1.0 / info if info > 0 else math.inf
    if data.sigma is None:
        var *= red
    p = q * p_max
    return Fit(model, criterion, model.parameters[0], p, math.sqrt(var) * p_max, chi2_min, red, n,
               tuple(resid.tolist()), data.sigma is not None, k, q >= 1 - 1e-9, (float(q * np.min(r)), float(q * top)))


def fit_all(data, k, criteria=CRITERIA):
    """:func:`fit` for every named model and criterion, best first, with Akaike differences.

    The criterion is ``n ln(chi2/n) + 2`` without sigma (Gaussian likelihood, noise fitted) and ``chi2 + 2``
    with it; ``delta_aic`` is the difference to the best, and ``indistinguishable`` marks ``delta_aic < 2``.
    Points a model cannot reach exclude that model (reported under ``excluded``).
    """
    fits, excluded = [], []
    for name, model in MODELS.items():
        for criterion in criteria:
            if criterion == "force" and not departs(model) and "xi" in criteria:
                continue  # a <= b: the same curve as xi (hunt-crossley)
            try:
                fits.append(fit(data, k, model, criterion))
            except InputError as exc:
                excluded.append({"model": name, "criterion": criterion, "reason": str(exc)})
    if not fits:
        raise InputError("data: no model fits these points: " + "; ".join(e["reason"] for e in excluded))
    fits = [dataclasses.replace(r, aic=(r.chi2 + 2) if r.sigma_given else (r.n * math.log(max(r.chi2, 1e-300) / r.n) + 2))
            for r in fits]
    fits.sort(key=lambda r: r.aic)
    fits = [dataclasses.replace(r, delta_aic=r.aic - fits[0].aic, indistinguishable=r.aic - fits[0].aic < 2) for r in fits]
    return fits, excluded
