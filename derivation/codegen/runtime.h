/* The C runtime of every generated header (copied into them verbatim by derivation.codegen.c_target).
 * The block between the data markers is replaced by the generator; here it holds a placeholder
 * (eps = 1 - C_1 u on [0, 0.5]) so that this file compiles as it stands.  Its numbers are not accurate.
 * Invalid input (negative or non-finite numbers, u above DERIVATION_U_MAX) makes a function return NAN
 * and set errno to EDOM; C has no exceptions.
 */
#ifndef DERIVATION_RESTITUTION_H
#define DERIVATION_RESTITUTION_H
#include <errno.h>
#include <math.h>

/* u in [lo, hi]: num(u) / den(u), coefficients highest power first */
typedef struct {
    double lo, hi;
    int n_num;
    const double *num;
    int n_den;
    const double *den;
} derivation_piece;

/* --- data: everything up to the end marker is written by the generator --- */
#define DERIVATION_U_MAX 0.5
#define DERIVATION_THETA_C0 3.2180654597190431
static const double derivation_eps_xi_num0[] = {-1.1534488580952888, 1.0};
static const double derivation_eps_xi_den0[] = {1.0};
static const derivation_piece derivation_eps_xi[] = {{0.0, 0.5, 2, derivation_eps_xi_num0, 1, derivation_eps_xi_den0}};
static const double derivation_dur_xi_num0[] = {0.11534488580952888, 1.0};
static const double derivation_dur_xi_den0[] = {1.0};
static const derivation_piece derivation_dur_xi[] = {{0.0, 0.5, 2, derivation_dur_xi_num0, 1, derivation_dur_xi_den0}};
#define DERIVATION_EPS_XI_PIECES 1
#define DERIVATION_DUR_XI_PIECES 1
#define DERIVATION_U_MAX_FORCE 0.5
static const double derivation_eps_force_num0[] = {-1.1534488580952888, 0.0, 1.0};
static const double derivation_eps_force_den0[] = {1.0};
static const derivation_piece derivation_eps_force[] = {{0.0, 0.5, 3, derivation_eps_force_num0, 1, derivation_eps_force_den0}};
static const double derivation_dur_force_num0[] = {-0.1954008129704163, 0.0, 1.0};
static const double derivation_dur_force_den0[] = {1.0};
static const derivation_piece derivation_dur_force[] = {{0.0, 0.5, 3, derivation_dur_force_num0, 1, derivation_dur_force_den0}};
#define DERIVATION_EPS_FORCE_PIECES 1
#define DERIVATION_DUR_FORCE_PIECES 1
/* --- end of data --- */

static inline double derivation_fail(void) { errno = EDOM; return NAN; }

static inline double derivation_polyval(const double *c, int n, double u) {
    double s = c[0];
    for (int i = 1; i < n; i++) s = s * u + c[i];
    return s;
}

/* pieces in x = u (half = 0) or x = sqrt(u) (half = 1), for 0 <= u <= u_max */
static inline double derivation_pieces(const derivation_piece *p, int n, double u, double u_max, int half) {
    if (!(u >= 0.0 && u <= u_max)) return derivation_fail();
    double x = half ? sqrt(u) : u;
    for (int i = 0; i < n; i++)
        if (u <= p[i].hi || i == n - 1) return derivation_polyval(p[i].num, p[i].n_num, x) / derivation_polyval(p[i].den, p[i].n_den, x);
    return derivation_fail();
}

/* coefficient of restitution as a function of u = (3/2) A rho^(2/5) g^(1/5) */
static inline double derivation_epsilon_u(double u) {
    return derivation_pieces(derivation_eps_xi, DERIVATION_EPS_XI_PIECES, u, DERIVATION_U_MAX, 0);
}

/* duration factor 1 + sum T_k u^k */
static inline double derivation_collision_time_u(double u) {
    return derivation_pieces(derivation_dur_xi, DERIVATION_DUR_XI_PIECES, u, DERIVATION_U_MAX, 0);
}

/* the same for the criterion force: the spheres separate when the contact force first vanishes */
static inline double derivation_epsilon_force_u(double u) {
    return derivation_pieces(derivation_eps_force, DERIVATION_EPS_FORCE_PIECES, u, DERIVATION_U_MAX_FORCE, 1);
}

/* duration factor to separation, criterion force */
static inline double derivation_collision_time_force_u(double u) {
    return derivation_pieces(derivation_dur_force, DERIVATION_DUR_FORCE_PIECES, u, DERIVATION_U_MAX_FORCE, 1);
}

/* coefficient of restitution for impact velocity g >= 0, dissipative constant A >= 0, rho > 0 */
static inline double derivation_epsilon(double g, double A, double rho) {
    if (!(g >= 0.0 && isfinite(g) && A >= 0.0 && isfinite(A) && rho > 0.0 && isfinite(rho))) return derivation_fail();
    return derivation_epsilon_u(1.5 * A * pow(rho, 0.4) * pow(g, 0.2));
}

/* duration of the collision, g > 0 */
static inline double derivation_collision_time(double g, double A, double rho) {
    if (!(g > 0.0 && isfinite(g) && A >= 0.0 && isfinite(A) && rho > 0.0 && isfinite(rho))) return derivation_fail();
    double x = pow(g, 0.2), u = 1.5 * A * pow(rho, 0.4) * x;
    return DERIVATION_THETA_C0 * pow(rho, -0.4) / x * derivation_collision_time_u(u);
}

/* criterion force: coefficient of restitution */
static inline double derivation_epsilon_force(double g, double A, double rho) {
    if (!(g >= 0.0 && isfinite(g) && A >= 0.0 && isfinite(A) && rho > 0.0 && isfinite(rho))) return derivation_fail();
    return derivation_epsilon_force_u(1.5 * A * pow(rho, 0.4) * pow(g, 0.2));
}

/* criterion force: time until the spheres separate, g > 0 */
static inline double derivation_collision_time_force(double g, double A, double rho) {
    if (!(g > 0.0 && isfinite(g) && A >= 0.0 && isfinite(A) && rho > 0.0 && isfinite(rho))) return derivation_fail();
    double x = pow(g, 0.2), u = 1.5 * A * pow(rho, 0.4) * x;
    return DERIVATION_THETA_C0 * pow(rho, -0.4) / x * derivation_collision_time_force_u(u);
}

#endif
