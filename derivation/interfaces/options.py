"""What the subcommands share: their common options, the parsing of model, criterion and material data at
the edge, output files checked before any work, and library names turned into the flags a user typed.

Every bad input is a :class:`derivation.checks.InputError`, raised here or by the library; the command line
reports it in one line with exit status 2 (:mod:`derivation.interfaces.cli`).
"""

from __future__ import annotations

import array
import contextlib
import os
import stat
import tempfile

try:
    import fcntl
except ImportError:  # pragma: no cover - not a POSIX system: no file attributes to read
    fcntl = None

from ..applications.materials import rho_identical, rho_wall
from ..checks import InputError, interval, number_list, positive
from ..model import CRITERIA, criterion_from, model_from
from ..stages.strong_damping import eps_closed_form

#: The model of every subcommand that takes ``--model``, when it is not given.
DEFAULT_MODEL = "viscoelastic"

__all__ = ["DEFAULT_MODEL", "criterion_option", "model_option", "format_option", "model_of", "call", "output_file", "output_dir",
           "write_file", "atomic_output", "material", "stiffness_from_material", "closed_form_text"]


def criterion_option(p, default="xi", note=""):
    """Add ``--criterion xi|force`` (how the collision ends) to the parser ``p`` (``note``: what the command adds
    to the help)."""
    p.add_argument("--criterion", choices=CRITERIA, default=None if default is None else criterion_from(default),
                   type=_criterion_type,
                   help="how the collision ends: xi (default, the paper: the compression returns to 0) or force "
                        "(delayed recovery: the contact force first vanishes, as in codes that clip it at zero)" + note)


def _criterion_type(text):
    """``--criterion``'s value as a :class:`~derivation.model.Criterion` (parsed once, here); any other text is
    left for argparse's check of the choices, which refuses it in its own words."""
    return criterion_from(text) if text in CRITERIA else text


def model_option(p):
    """Add ``--model NAME|a=P,b=Q`` (the contact law; default the paper's) to the parser ``p``."""
    p.add_argument("--model", default=DEFAULT_MODEL,
                   help="contact model xi'' + k xi^a + c xi^b xi' = 0: viscoelastic (default, the paper), tsuji, "
                        "hertz-dashpot, linear, hunt-crossley, or a=P,b=Q for any other member (P, Q rationals)")


def format_option(p, choices=("text", "json", "latex")):
    """Add ``--format`` with ``choices`` (default ``text``) to the parser ``p``."""
    p.add_argument("--format", choices=choices, default="text", help="output format (default: text)")


def call(fn, *args, rename=None, **kwargs):
    """Call a library function; an InputError about one of its arguments names the option the user typed.

    ``rename`` maps the library's argument names to the flags (``{"g": "--g"}``); the error's
    :attr:`~derivation.checks.InputError.name` (and ``also``) say which argument it is about
    (:meth:`~derivation.checks.InputError.renamed`).  Only :class:`~derivation.checks.InputError` is translated:
    any other exception is an internal error and passes through.
    """
    try:
        return fn(*args, **kwargs)
    except InputError as exc:
        renamed = exc.renamed(rename or {})
        if renamed is exc:
            raise
        raise renamed from None


def model_of(args):
    """The :class:`~derivation.model.Model` of ``--model`` (parsed once, here)."""
    return call(model_from, args.model, "--model")


def output_file(path, flag):
    """Check before any work that ``path`` can be written (a file in an existing, writable folder)."""
    if path is None:
        return None
    if not path.strip():
        raise InputError(f"{flag} must name a file, got an empty value", name=flag)
    if os.path.isdir(path):
        raise InputError(f"{flag}: {path} is a directory", name=flag)
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise InputError(f"{flag}: the folder {folder} does not exist", name=flag)
    if len(os.fsencode(os.path.basename(path))) > os.pathconf(folder, "PC_NAME_MAX"):
        raise InputError(f"{flag}: the file name is longer than the {os.pathconf(folder, 'PC_NAME_MAX')} bytes "
                         "the folder's file system allows", name=flag)
    if not os.access(folder, os.W_OK) or (os.path.exists(path) and not os.access(path, os.W_OK)):
        raise InputError(f"{flag}: cannot write {path}", name=flag)
    if os.path.exists(path) and stat.S_ISFIFO(os.stat(path).st_mode):
        # a pipe without a reader would block the write until killed: refused unless something reads it now
        try:
            os.close(os.open(path, os.O_WRONLY | os.O_NONBLOCK))
        except OSError:
            raise InputError(f"{flag}: {path} is a pipe that nothing reads", name=flag) from None
    return path


def output_dir(path, flag):
    """Create (if needed) and check a writable output folder before any work."""
    if not path.strip():
        raise InputError(f"{flag} must name a folder, got an empty value", name=flag)
    if os.path.exists(path) and not os.path.isdir(path):
        raise InputError(f"{flag}: {path} exists and is not a folder", name=flag)
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as exc:
        raise InputError(f"{flag}: cannot create {path}: {exc.strerror}", name=flag) from None
    if not os.access(path, os.W_OK):
        raise InputError(f"{flag}: cannot write into {path}", name=flag)
    return path


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextlib.contextmanager
def atomic_output(path, flag):
    """A temporary path in the folder of ``path``, renamed onto ``path`` when the block ends without an error and
    removed otherwise: a failure (a full disk, a file-size limit, Ctrl-C) never leaves a partial file and never
    changes an existing one, and a concurrent reader sees the old file or the new one (``os.replace``).  The new
    file gets the old one's permissions (a new one: 0666 less the umask).  A path that is not a regular file (a
    device, a pipe) is written in place, and so is a file in a folder whose entries can be created but never
    renamed or removed (Linux's append-only attribute, ``chattr +a``), where a temporary file would stay.  OSError
    becomes an InputError naming ``flag`` and the path.
    """
    folder = os.path.dirname(os.path.abspath(path))
    if (os.path.exists(path) and not stat.S_ISREG(os.stat(path).st_mode)) or _append_only(folder):
        # a device or a pipe (-o /dev/stdout, a FIFO): written in place, never replaced by a regular file
        try:
            yield path
        except OSError as exc:
            raise InputError(f"{flag}: cannot write {path}: {exc.strerror}", name=flag) from None
        return
    try:
        # the temporary name stays within the file-name limit (255 bytes) whatever the target's length
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=f".{os.path.basename(path)[:100]}.", suffix=".tmp")
        os.close(fd)
    except OSError as exc:
        raise InputError(f"{flag}: cannot write {path}: {exc.strerror}", name=flag) from None
    try:
        yield tmp
        mode = os.stat(path).st_mode & 0o777 if os.path.exists(path) else 0o666 & ~_umask()
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except OSError as exc:
        raise InputError(f"{flag}: cannot write {path}: {exc.strerror}", name=flag) from None
    finally:
        with contextlib.suppress(OSError):  # gone already, or a folder that changed under us
            os.unlink(tmp)


#: Linux's ``FS_IOC_GETFLAGS`` and its append-only and immutable flags (``chattr +a``, ``+i``).
_GETFLAGS, _FIXED_ENTRIES = 0x80086601, 0x20 | 0x10


def _append_only(folder):
    """Whether ``folder`` keeps every entry made in it (append-only or immutable: ``lsattr -d``); False where the
    file system or the platform cannot say."""
    if fcntl is None:  # not a POSIX system
        return False
    try:
        fd = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
        try:
            flags = array.array("l", [0])
            fcntl.ioctl(fd, _GETFLAGS, flags, True)
        finally:
            os.close(fd)
    except (ImportError, OSError, ValueError):
        return False
    return bool(flags[0] & _FIXED_ENTRIES)


def write_file(path, text, flag):
    """Write ``text`` to ``path`` atomically (:func:`atomic_output`)."""
    with atomic_output(path, flag) as tmp:
        with open(tmp, "w", encoding="utf-8") as fh:
            fh.write(text)
            fh.flush()
            if stat.S_ISREG(os.fstat(fh.fileno()).st_mode):  # on disk before the rename (devices take no fsync)
                os.fsync(fh.fileno())


def _poisson(x, flag):
    return interval(x, flag, -1.0, 0.5, lo_open=True, hi_open=True)


def material(args, several_types=False):
    """Checked material data ``(Y, nu, radii, density)`` from the flags, or None if none was given.

    With ``several_types`` (``--for``) every flag takes a comma-separated list, one particle type per entry
    (a list of one value is used for every type).
    """
    given = [args.young, args.poisson, args.radius, args.density]
    if not any(x is not None for x in given):
        return None
    if not all(x is not None for x in given):
        missing = [f for f, x in zip(("--young", "--poisson", "--radius", "--density"), given, strict=True) if x is None]
        raise InputError(f"the material data need all of --young --poisson --radius --density (missing {' '.join(missing)})")
    if several_types:
        def each(text, flag, check):
            return [check(x, flag) for x in number_list(text, flag)]

        Y = each(args.young, "--young", positive)
        nu = each(args.poisson, "--poisson", _poisson)
        radii = each(args.radius, "--radius", positive)
        D = each(args.density, "--density", positive)
        n = max(len(Y), len(nu), len(radii), len(D))
        for values, flag in ((Y, "--young"), (nu, "--poisson"), (radii, "--radius"), (D, "--density")):
            if len(values) not in (1, n):
                raise InputError(f"{flag} must give one value or one per particle type ({n}), got {len(values)}", name=flag)
        return Y, nu, radii, D
    Y = positive(args.young, "--young")
    nu = _poisson(args.poisson, "--poisson")
    D = positive(args.density, "--density")
    return Y, nu, [positive(args.radius, "--radius")], D


def stiffness_from_material(mat, wall):
    """Hertz's ``rho`` (``k`` of the models with ``a = 3/2``) of two like spheres, or of a sphere on a wall."""
    Y, nu, (R,), D = mat
    return call(rho_wall if wall else rho_identical, Y, nu, R, D,
                rename={"Y": "--young", "nu": "--poisson", "radius": "--radius", "density": "--density"})


def closed_form_text(model, criterion):
    """The JSON ``"closed_form"`` of ``coefficients``: eps(u) as a sympy-parsable string in ``u``, or None."""
    expr = eps_closed_form(model, criterion)
    return None if expr is None else str(expr)

