"""The C header of every model: C99 and C++17 without a warning, the Python module's values to 1e-14
at every u >= 0 of both criteria (strong damping and past a critical damping included), NAN and EDOM for bad
input."""

import math
import shutil
import subprocess

import pytest

from derivation.codegen import model_module, shipped_models
from derivation.model import model_from
from tests.conftest import run_cli

PROGRAM = r"""
#include <stdio.h>
#include "restitution.h"
int main(void) {
    double u, g, p0, p1;
    while (scanf("%lf %lf %lf %lf", &u, &g, &p0, &p1) == 4) {
        double r[8];
        int e[8];
        errno = 0; r[0] = derivation_epsilon_u(u); e[0] = errno;
        errno = 0; r[1] = derivation_duration_u(u); e[1] = errno;
        errno = 0; r[2] = derivation_epsilon_u_force(u); e[2] = errno;
        errno = 0; r[3] = derivation_duration_u_force(u); e[3] = errno;
        errno = 0; r[4] = derivation_epsilon(g, p0, p1); e[4] = errno;
        errno = 0; r[5] = derivation_collision_time(g, p0, p1); e[5] = errno;
        errno = 0; r[6] = derivation_epsilon_force(g, p0, p1); e[6] = errno;
        errno = 0; r[7] = derivation_collision_time_force(g, p0, p1); e[7] = errno;
        for (int i = 0; i < 8; i++) printf("%.17g %d ", r[i], e[i] == EDOM);
        printf("\n");
    }
    return 0;
}
"""

US = [0.0, 1e-3, 0.3, 0.9, 1.1, 1.3, 1.7, 2.0, 2.2, 2.6, 3.0, 4.5, 7.0, 12.0, 30.0, 110.0, 640.0, 999.0, 2500.0, 1e5]


def _compilers():
    cc, cxx = shutil.which("gcc") or shutil.which("cc"), shutil.which("g++") or shutil.which("c++")
    return [(cc, ["-x", "c", "-std=c99", "-pedantic"]), (cxx, ["-x", "c++", "-std=c++17"])]


@pytest.mark.skipif(shutil.which("gcc") is None or shutil.which("g++") is None, reason="needs gcc and g++")
@pytest.mark.parametrize("name", sorted(shipped_models()))
def test_header_compiles_and_agrees_with_the_module(name, tmp_path):
    header = tmp_path / "restitution.h"
    r = run_cli("codegen", "--target", "c", "--model", name, "-o", str(header))
    assert r.returncode == 0, r.stderr
    (tmp_path / "main.c").write_text(PROGRAM)
    m = model_module(model_from(name))
    rows = [(u, 1.3, 0.0, 2.0) for u in US]
    # the physical wrappers at the same u, and bad input
    p0, p1 = m.PARAMETERS
    for u in (0.4, 2.5, 40.0):
        g, k = 1.3, 2.0
        c = u / (m.U_SCALE[0] * k ** m.U_SCALE[1] * g ** m.U_SCALE[2])
        rows.append((u, g, c, k))
    rows += [(-1.0, -1.0, 1.0, 1.0), (float("nan"), 1.0, -1.0, 1.0), (float("inf"), 1.0, 1.0, 0.0)]
    stdin = "\n".join(" ".join(repr(x) for x in row) for row in rows) + "\n"
    for compiler, flags in _compilers():
        exe = tmp_path / f"main_{flags[1]}"
        r = subprocess.run([compiler, *flags, "-O2", "-Wall", "-Wextra", "-Werror", "-I", str(tmp_path), "-o", str(exe),
                            str(tmp_path / "main.c"), "-lm"], capture_output=True, text=True)
        assert r.returncode == 0, (flags, r.stderr)
        out = subprocess.run([str(exe)], input=stdin.replace("nan", "nan").replace("inf", "inf"), capture_output=True,
                             text=True, check=True).stdout.strip().split("\n")
        for (u, g, c, k), line in zip(rows, out, strict=True):
            f = line.split()
            values = [float(x) for x in f[0::2]]
            edom = [x == "1" for x in f[1::2]]
            refs = []
            for crit in ("xi", "force"):
                for fn in (m.epsilon_u, m.duration_u):
                    try:
                        refs.append(float(fn(u, crit)))
                    except ValueError:
                        refs.append(None)
            for crit in ("xi", "force"):
                for fn in (m.epsilon, m.collision_time):
                    try:
                        refs.append(float(fn(g, c, k, criterion=crit)))
                    except ValueError:
                        refs.append(None)
            for i, (v, bad, ref) in enumerate(zip(values, edom, refs, strict=True)):
                if ref is None:
                    assert math.isnan(v) and bad, (name, flags, u, i)
                elif ref == 0 or math.isinf(ref):
                    assert v == ref and not bad, (name, flags, u, i, v, ref)
                else:
                    assert abs(v / ref - 1) < 1e-14 and not bad, (name, flags, u, i, v, ref)
