"""Reading large tables: a million rows of CSV and of JSON, valid and with a bad last row (refused).

    python benchmarks/bench_tables.py [rows]

Prints the seconds of :func:`derivation.applications.fitting.read_data` for each (median of three).
"""

import json
import os
import statistics
import sys
import tempfile
import time

from derivation.applications.fitting import read_data


def _time(path):
    times = []
    for _ in range(3):
        start = time.perf_counter()
        try:
            read_data(path)
        except ValueError:
            pass
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main(rows=1_000_000):
    with tempfile.TemporaryDirectory() as folder:
        cases = {}
        for bad in (False, True):
            tail = "1.0,abc\n" if bad else ""
            path = os.path.join(folder, f"table{'_bad' if bad else ''}.csv")
            with open(path, "w", encoding="utf-8") as fh:
                fh.write("g,eps\n" + "".join(f"{0.1 + i * 1e-6:.6f},{0.9 - i * 1e-8:.8f}\n" for i in range(rows)) + tail)
            cases[f"csv{' bad last row' if bad else ''}"] = path
            points = [{"g": 0.1 + i * 1e-6, "eps": 0.9 - i * 1e-8} for i in range(rows)] + ([{"g": 1, "eps": "x"}] if bad else [])
            path = os.path.join(folder, f"table{'_bad' if bad else ''}.json")
            with open(path, "w", encoding="utf-8") as fh:
                json.dump(points, fh)
            cases[f"json{' bad last row' if bad else ''}"] = path
        for name, path in cases.items():
            print(f"{name:20s} {rows} rows: {_time(path):.2f} s")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 1_000_000)
