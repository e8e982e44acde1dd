"""Argument checks, one place for the library and the command line alike.

Every check takes the value and the name to report (``"g"`` in the library,
``"--g"`` from the command line) and returns the value converted, or raises
:class:`InputError` (a :class:`ValueError`) whose message starts with that name.
:class:`InputError` is the one exception type of the package for bad input: the
command line turns it, and only it, into one line and exit status 2.  Numbers in messages
are printed plainly (``-1.0``, not ``np.float64(-1.0)``).  Integers are parsed
as integers: ``"1e1"`` and ``2.0`` are not orders.

Examples
--------
>>> positive(2, "g")
2.0
>>> positive("-1", "--g")
Traceback (most recent call last):
...
derivation.checks.InputError: --g must be positive and finite, got -1.0
>>> integer("1e1", "--order", 1, 60)
Traceback (most recent call last):
...
derivation.checks.InputError: --order must be an integer, got '1e1'
>>> number_list("1,,2", "--g")
Traceback (most recent call last):
...
derivation.checks.InputError: --g has an empty item: '1,,2'
"""

from __future__ import annotations

import math
import numbers
import os
import stat
from fractions import Fraction

__all__ = ["InputError", "show", "real", "positive", "nonnegative", "integer", "number_list", "positive_list", "choice",
           "rational", "interval", "read_regular", "read_stream",
           "table_lines"]


class InputError(ValueError):
    """Bad input: a value out of range, malformed or not what the argument takes; the message names the argument.

    A :class:`ValueError`, so that callers of the library catch it as such; the command line reports it in
    one line with exit status 2 (any other exception there is an internal error, exit status 1).

    Parameters
    ----------
    message : str
        The one line the user reads; it starts with ``name`` where there is one.
    name : str, optional
        The argument the error is about (``"g"``), so that the command line can name the option the user typed
        instead (:meth:`renamed`).
    also : tuple of str
        Further arguments the message names, each as a word of its own (``... with digits = 90 ...``).

    Examples
    --------
    >>> e = InputError("terms = 70 with digits = 90 would take too long", name="terms", also=("digits",))
    >>> str(e.renamed({"terms": "--order", "digits": "--digits"}))
    '--order = 70 with --digits = 90 would take too long'
    >>> e.renamed({"g": "--g"}) is e
    True
    """

    def __init__(self, message, name=None, also=()):
        super().__init__(message)
        self.name = name
        self.also = tuple(also)

    def renamed(self, flags):
        """The same error with the arguments it is about named by ``flags[name]`` (the options the user typed),
        or itself where ``flags`` names none of them."""
        text = str(self)
        if self.name in flags and text.startswith(self.name):
            text = flags[self.name] + text[len(self.name):]
        for other in self.also:  # quoted as a word of its own: " k = 2", " k give"
            if other in flags:
                text = text.replace(f" {other} ", f" {flags[other]} ")
        if text == str(self):
            return self
        return InputError(text, flags.get(self.name, self.name), tuple(flags.get(o, o) for o in self.also))


def show(value):
    """``value`` as it should appear in a message: plain numbers, quoted strings.

    Examples
    --------
    >>> import numpy as np
    >>> show(np.float64(-1.0)), show("x"), show(3)
    ('-1.0', "'x'", '3')
    """
    if isinstance(value, bool) or value is None:
        return repr(value)
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))
    return repr(value)


def real(value, name):
    """``value`` as a finite float; strings are parsed (the command line), bool and complex refused.

    Examples
    --------
    >>> real("2.5", "x")
    2.5
    >>> real(True, "x")
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: x must be a real number, got True
    """
    if isinstance(value, bool) or isinstance(value, complex):
        raise InputError(f"{name} must be a real number, got {show(value)}", name=name)
    if isinstance(value, str):
        text = value.strip()
        if not text:
            raise InputError(f"{name} must be a number, got an empty value", name=name)
        try:
            x = float(text)
        except ValueError:
            raise InputError(f"{name} must be a number, got {value!r}", name=name) from None
    else:
        try:
            x = float(value)
        except (TypeError, ValueError):
            raise InputError(f"{name} must be a real number, got {show(value)}", name=name) from None
    if not math.isfinite(x):
        raise InputError(f"{name} must be finite, got {show(value) if not isinstance(value, str) else repr(value)}", name=name)
    return x


def positive(value, name):
    """A finite float ``> 0``."""
    x = _real_or_sign_error(value, name, "positive")
    if not x > 0:
        raise InputError(f"{name} must be positive and finite, got {show(x)}", name=name)
    return x


def nonnegative(value, name):
    """A finite float ``>= 0``.

    Examples
    --------
    >>> nonnegative(0, "A")
    0.0
    """
    x = _real_or_sign_error(value, name, "non-negative")
    if not x >= 0:
        raise InputError(f"{name} must be non-negative and finite, got {show(x)}", name=name)
    return x


def _real_or_sign_error(value, name, kind):
    try:
        return real(value, name)
    except InputError as exc:
        if "finite" in str(exc):
            raise InputError(f"{name} must be {kind} and finite, got {str(exc).split('got ', 1)[1]}", name=name) from None
        raise


def interval(value, name, lo, hi, *, lo_open=False, hi_open=False):
    """A finite float in the interval from ``lo`` to ``hi`` (closed unless said open).

    Examples
    --------
    >>> interval("0.9", "--eps", 0, 1, lo_open=True)
    0.9
    >>> interval(1.5, "eps", 0, 1, lo_open=True)
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: eps must lie in (0, 1], got 1.5
    """
    x = real(value, name)
    ok = (x > lo if lo_open else x >= lo) and (x < hi if hi_open else x <= hi)
    if not ok:
        left, right = "(" if lo_open else "[", ")" if hi_open else "]"
        raise InputError(f"{name} must lie in {left}{show(lo)}, {show(hi)}{right}, got {show(x)}", name=name)
    return x


def integer(value, name, lo, hi):
    """An ``int`` from ``lo`` to ``hi``: ints, integral numpy integers, or strings of digits.

    Examples
    --------
    >>> integer("12", "--digits", 1, 1000)
    12
    >>> integer(2.0, "order", 1, 60)
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: order must be an integer, got 2.0
    """
    if isinstance(value, bool):
        raise InputError(f"{name} must be an integer, got {value!r}", name=name)
    if isinstance(value, numbers.Integral):
        n = int(value)
    elif isinstance(value, str):
        text = value.strip()
        if not text:
            raise InputError(f"{name} must be an integer, got an empty value", name=name)
        try:
            n = int(text, 10)
        except ValueError:
            raise InputError(f"{name} must be an integer, got {value!r}", name=name) from None
    else:
        raise InputError(f"{name} must be an integer, got {show(value)}", name=name)
    if not lo <= n <= hi:
        raise InputError(f"{name} must be between {lo} and {hi}, got {n}", name=name)
    return n


def rational(value, name):
    """An exact :class:`~fractions.Fraction` from ``"3/2"``, ``"1.5"``, an int or a Fraction.

    Examples
    --------
    >>> rational("5.5", "--order")
    Fraction(11, 2)
    >>> rational("x", "b")
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: b must be a rational number such as 3/2 or 1.5, got 'x'
    """
    if isinstance(value, bool):
        raise InputError(f"{name} must be a rational number, got {value!r}", name=name)
    if isinstance(value, (numbers.Rational, Fraction)):
        return Fraction(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise InputError(f"{name} must be finite, got {show(value)}", name=name)
        return Fraction(value)
    text = str(value).strip()
    if not text:
        raise InputError(f"{name} must be a number, got an empty value", name=name)
    try:
        if "e" in text.lower():  # "1e1" is not how an exact order or exponent is written
            raise ValueError
        q = Fraction(text)
    except (ValueError, ZeroDivisionError):
        raise InputError(f"{name} must be a rational number such as 3/2 or 1.5, got {value!r}", name=name) from None
    return q


def number_list(text, name):
    """The items of a comma-separated list, as strings; empty lists and empty items are errors.

    Examples
    --------
    >>> number_list("0.1, 1,10", "--g")
    ['0.1', '1', '10']
    """
    if text is None or not str(text).strip():
        raise InputError(f"{name} must list at least one number, got an empty value", name=name)
    items = [s.strip() for s in str(text).split(",")]
    if any(not s for s in items):
        raise InputError(f"{name} has an empty item: {text!r}", name=name)
    return items


def choice(value, name, choices):
    """``value`` if it is one of ``choices``.

    Examples
    --------
    >>> choice("xi", "criterion", ("xi",))
    'xi'
    >>> choice("x", "criterion", ("xi",))
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: criterion must be one of 'xi', got 'x'
    """
    if not isinstance(value, str) or value not in choices:
        raise InputError(f"{name} must be one of {', '.join(repr(c) for c in choices)}, got {show(value)}", name=name)
    return value


def positive_list(values, name):
    """A sequence of positive finite numbers (a list, tuple or 1-d array) as a list of floats; a string, a scalar
    or a mapping is refused rather than iterated.

    Examples
    --------
    >>> positive_list((1, 2.5), "at")
    [1.0, 2.5]
    >>> positive_list("12", "at")
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: at must be a sequence of positive numbers, got '12'
    >>> positive_list(5, "at")
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: at must be a sequence of positive numbers, got 5
    """
    if isinstance(values, (str, bytes, bytearray, memoryview, dict)) or not hasattr(values, "__iter__"):
        raise InputError(f"{name} must be a sequence of positive numbers, got {show(values)}", name=name)
    if getattr(values, "ndim", 1) != 1:
        raise InputError(f"{name} must be a sequence of positive numbers, got an array of {values.ndim} dimensions", name=name)
    return [positive(v, name) for v in values]


def read_regular(path, name, max_bytes):
    """The UTF-8 text of the regular file ``path``, at most ``max_bytes`` long: a folder, a missing file, a FIFO,
    a device or a socket (which could block or never end), a larger file or one that is not UTF-8 is refused,
    naming ``name``, before anything is read past the limit.

    Examples
    --------
    >>> read_regular("/dev/zero", "data", 100)
    Traceback (most recent call last):
    ...
    derivation.checks.InputError: data: /dev/zero is not a regular file (a device, a pipe or a socket); give a file
    """
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        raise InputError(f"{name}: no such file: {path}", name=name) from None
    except OSError as exc:
        raise InputError(f"{name}: cannot read {path}: {exc.strerror or exc}", name=name) from None
    if stat.S_ISDIR(mode):
        raise InputError(f"{name}: {path} is a folder, not a file", name=name)
    if not stat.S_ISREG(mode):
        raise InputError(f"{name}: {path} is not a regular file (a device, a pipe or a socket); give a file", name=name)
    try:
        with open(path, "rb") as fh:
            raw = fh.read(max_bytes + 1)
    except OSError as exc:
        raise InputError(f"{name}: cannot read {path}: {exc.strerror or exc}", name=name) from None
    return _text(raw, f"{path}", name, max_bytes)


def _text(raw, what, name, max_bytes):
    if len(raw) > max_bytes:
        size = f"{max_bytes // 2**20} MiB" if max_bytes >= 2**20 else f"{max_bytes} bytes"
        raise InputError(f"{name}: {what} is larger than {size}", name=name)
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputError(f"{name}: {what} is not UTF-8 text (byte {exc.start})", name=name) from None


def read_stream(stream, name, max_bytes):
    """The UTF-8 text of a stream (standard input), at most ``max_bytes`` long; a closed or missing stream, a
    longer text or one that is not UTF-8 is refused, naming ``name``."""
    if stream is None or getattr(stream, "closed", False):
        raise InputError(f"{name}: standard input is closed", name=name)
    try:
        raw = getattr(stream, "buffer", stream).read(max_bytes + 1)
    except (OSError, ValueError) as exc:
        raise InputError(f"{name}: cannot read standard input: {exc}", name=name) from None
    if isinstance(raw, str):
        raw = raw.encode("utf-8", "surrogateescape")
    return _text(raw, "standard input", name, max_bytes)


def table_lines(text):
    """The lines of a table: split at ``\\n``, ``\\r\\n`` and ``\\r`` only (not at the other characters that
    :meth:`str.splitlines` takes for line ends, such as form feeds or U+2028, which may stand inside a cell).

    Examples
    --------
    >>> table_lines("g,eps\\r\\n1,0.9\\r2,0.8\\x0c\\n")
    ['g,eps', '1,0.9', '2,0.8\\x0c', '']
    """
    return text.replace("\r\n", "\n").replace("\r", "\n").split("\n")
