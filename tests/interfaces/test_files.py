"""Every file the project writes is written atomically: a failure never leaves a partial
file or changes an existing one, and a concurrent reader sees the old file or the new one."""

import os
import resource
import signal
import stat
import subprocess
import sys
import threading

import pytest

from derivation.checks import InputError
from derivation.interfaces import options
from tests.conftest import run_cli


def _limited(limit):
    def setup():  # in the child: a file-size limit, with SIGXFSZ ignored so that write() fails with EFBIG
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return setup


def test_codegen_under_a_file_size_limit_leaves_the_old_file(tmp_path):
    target = tmp_path / "restitution.py"
    target.write_text("old contents\n")
    r = subprocess.run([sys.executable, "-m", "derivation", "codegen", "-o", str(target)], capture_output=True,
                       text=True, preexec_fn=_limited(4096), timeout=120)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and str(target) in r.stderr, r.stderr
    assert target.read_text() == "old contents\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["restitution.py"]  # no temporary file left


def test_codegen_writes_a_new_file_with_the_usual_permissions(tmp_path):
    target = tmp_path / "m.py"
    r = run_cli("codegen", "-o", str(target))
    assert r.returncode == 0, r.stderr
    mask = os.umask(0)
    os.umask(mask)
    assert target.stat().st_mode & 0o777 == 0o666 & ~mask
    assert target.read_text().startswith('"""')
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.py"]


def test_a_failed_rename_keeps_the_old_file(tmp_path, monkeypatch):
    target = tmp_path / "out.txt"
    target.write_text("old")
    target.chmod(0o640)

    def refuse(src, dst):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(options.os, "replace", refuse)
    with pytest.raises(InputError, match="--output: cannot write .*out.txt: No space left on device"):
        options.write_file(str(target), "new" * 1000, "--output")
    assert target.read_text() == "old" and sorted(p.name for p in tmp_path.iterdir()) == ["out.txt"]
    monkeypatch.undo()
    options.write_file(str(target), "new", "--output")
    assert target.read_text() == "new" and target.stat().st_mode & 0o777 == 0o640  # the old permissions kept


def test_a_concurrent_reader_sees_the_old_file_or_the_new_one(tmp_path):
    target = tmp_path / "same.py"
    versions = [f"# version {i}\n" + "x = 1\n" * 20000 for i in range(2)]
    options.write_file(str(target), versions[0], "-o")
    seen, stop = [], threading.Event()

    def read():
        while not stop.is_set():
            seen.append(target.read_text())

    reader = threading.Thread(target=read)
    reader.start()
    for i in range(60):
        options.write_file(str(target), versions[i % 2], "-o")
    stop.set()
    reader.join()
    assert seen and all(text in versions for text in seen)


def test_an_unwritable_folder_is_named():
    # /proc takes no new files, not even from root (CI runs as root)
    with pytest.raises(InputError, match="-o: cannot write /proc/derivation-test.txt"):
        options.write_file("/proc/derivation-test.txt", "x", "-o")


def test_a_device_is_written_in_place_not_replaced(tmp_path):
    # -o /dev/null must not put a regular file where the device was (CI runs as root, which could)
    before = os.stat("/dev/null")
    options.write_file("/dev/null", "discarded\n", "-o")
    after = os.stat("/dev/null")
    assert stat.S_ISCHR(after.st_mode) and after.st_rdev == before.st_rdev
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    got = []
    reader = threading.Thread(target=lambda: got.append(fifo.read_text()))
    reader.start()
    options.write_file(str(fifo), "through the pipe\n", "-o")
    reader.join(timeout=10)
    assert got == ["through the pipe\n"] and stat.S_ISFIFO(os.stat(fifo).st_mode)
