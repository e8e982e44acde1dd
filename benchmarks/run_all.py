"""Run every benchmark script, one after the other, and record what each printed.

Writes ``benchmarks/results/<script>.txt``: a header naming the date, the commit, the machine (processor, cores,
Python) and the seconds the script took, then the script's own output, unchanged.  The documentation's benchmarks
page shows these files.  Run it on an otherwise idle machine: the ratios each script prints are measured against
a baseline in the same run, the absolute times are not.

Run:  python benchmarks/run_all.py [NAME ...]   (default: every bench_*.py; e.g. ``bench_fit bench_closed``)
"""

import datetime
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}, {platform.system()} {platform.release()}"


def commit():
    try:
        rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=HERE, capture_output=True, text=True,
                             check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=HERE,
                               capture_output=True, text=True, check=True).stdout.strip()
        return rev + (" (with uncommitted changes)" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main(names):
    scripts = [HERE / f"{n.removesuffix('.py')}.py" for n in names] or sorted(HERE.glob("bench_*.py"))
    unknown = [s.stem for s in scripts if not (s.exists() and s.stem.startswith("bench_"))]
    if unknown:
        print(f"run_all.py: no such benchmark: {', '.join(unknown)} (they are bench_*.py in {HERE})", file=sys.stderr)
        return 2
    (HERE / "results").mkdir(exist_ok=True)
    status = 0
    for script in scripts:
        started = time.perf_counter()
        run = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, cwd=HERE.parent)
        seconds = time.perf_counter() - started
        header = (f"# {script.name}, run {datetime.date.today().isoformat()} at commit {commit()}\n"
                  f"# machine: {machine()}\n# took {seconds:.0f} s, exit status {run.returncode}\n")
        text = header + run.stdout + (("\n# standard error:\n" + run.stderr) if run.returncode else "")
        (HERE / "results" / f"{script.stem}.txt").write_text(text, encoding="utf-8")
        print(f"{script.name}: {seconds:.0f} s, exit {run.returncode}", flush=True)
        status = status or run.returncode
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
