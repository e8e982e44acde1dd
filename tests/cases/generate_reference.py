"""Write ``reference.json``: C_k and T_k from direct high-precision integration.

An independent route to the coefficients: the collision equation (paper eq.
(xitaylor) with rho = 1, g = 1, so that u = (3/2) A) is integrated with
mpmath's Taylor-series ODE solver at ``DPS`` digits for ``u`` at Chebyshev
nodes in [-R, R] (negative u is the inverse collision, which gains energy), and
the interpolating polynomial of eps(u) and of v^(1/5) t_c / Theta_c0 gives the
coefficients.  Nothing of the series engine is used; Theta_c0 is computed
here by integrating the undamped collision too.

The start and end of the collision, where sqrt(X) is not smooth, are
integrated with z = sqrt(X) as independent variable and P = X'^2:
dP/dz = -4 z^4 -/+ 4 u z^2 sqrt(P), dt/dz = +/- 2 z / sqrt(P) (upper signs on
the way in); the middle part, through the maximum, in time.

Run:  python tests/cases/generate_reference.py   (about five minutes)
"""

import json
import pathlib
import time

import mpmath

from derivation.arbiter.integration import collide_scaled_mp

DPS = 40
R = "0.08"         # half-width of the interval of u (the radius of convergence is about 1.4)
NODES = 22
KEEP = 6          # coefficients written
DIGITS = 14       # digits written; the test allows an error of 100 units in the last


def collide(u):
    """(eps, tau) for X'' + u sqrt(X) X' + X^(3/2) = 0, X(0) = 0, X'(0) = 1 (mpmath.odefun)."""
    return collide_scaled_mp(u, DPS)


def main():
    start = time.time()
    with mpmath.workdps(DPS):
        r = mpmath.mpf(R)
        nodes = [r * mpmath.cos(mpmath.pi * (2 * i + 1) / (2 * NODES)) for i in range(NODES)]
        data = [collide(u) for u in nodes]
        theta_c0 = collide(mpmath.mpf(0))[1]
        eps = [d[0] for d in data]
        tau = [d[1] / theta_c0 for d in data]
        # interpolating polynomial through the nodes: solve the Vandermonde system
        V = mpmath.matrix([[u**k for k in range(NODES)] for u in nodes])
        ce = mpmath.lu_solve(V, mpmath.matrix(eps))
        ct = mpmath.lu_solve(V, mpmath.matrix(tau))
        out = {
            "method": f"mpmath.odefun at {DPS} digits, interpolation at {NODES} Chebyshev nodes in [-{R}, {R}]",
            "digits": DIGITS,
            "Theta_c0": mpmath.nstr(theta_c0, DIGITS + 4),
            "C": {str(k): mpmath.nstr((-1) ** k * ce[k], DIGITS) for k in range(1, KEEP + 1)},
            "T": {str(k): mpmath.nstr(ct[k], DIGITS) for k in range(1, KEEP + 1)},
            "eps_constant_term": mpmath.nstr(ce[0] - 1, 5),
        }
    path = pathlib.Path(__file__).with_name("reference.json")
    path.write_text(json.dumps(out, indent=1) + "\n")
    print(json.dumps(out, indent=1))
    print(f"{time.time() - start:.0f} s")


if __name__ == "__main__":
    main()
