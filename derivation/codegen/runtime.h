/* The C runtime of every generated header (copied into them verbatim by derivation.codegen.c_target).
 * The block between the data markers is replaced by the generator; here it holds a placeholder
 * (eps = 1 - C_1 u on [0, 0.5], no strong-damping pieces) so that this file compiles as it stands.  Its numbers
 * are not accurate.  Invalid input (negative or non-finite numbers, u beyond the pieces) makes a function return
 * NAN and set errno to EDOM; C has no exceptions.  Past a critical damping (criterion xi) eps is 0 and the
 * duration INFINITY, which are results, not errors.  C99 and C++17.
 */
#ifndef DERIVATION_RESTITUTION_H
#define DERIVATION_RESTITUTION_H
#include <errno.h>
#include <math.h>

/* u in [lo, hi]: num(x) / den(x), x = u^power, coefficients highest power first */
typedef struct {
    double lo, hi;
    int n_num;
    const double *num;
    int n_den;
    const double *den;
} derivation_piece;

/* u in (lo, hi]: a strong-damping piece (derivation.codegen.tails); kind 0 const c[0], 1 the scale-free closed
 * form at v = u / q0, 2 exp(Chebyshev in ln u mapped from [q0, q1]), 3 exp(Chebyshev in ln(q2 - u) from [q0, q1]),
 * 4 exp(c0 + c1 ln(q0 - u)), 5 exp(c0 + c1 ln u), 6 exp(c0 + c1 ln u) ln u */
typedef struct {
    double lo, hi;
    int kind;
    double q0, q1, q2, q3;
    int n;
    const double *c;
} derivation_tail;

/* --- data: everything up to the end marker is written by the generator --- */
#define DERIVATION_THETA_C0 3.2180654597190431
#define DERIVATION_U_SCALE0 1.5
#define DERIVATION_U_SCALE1 0.4
#define DERIVATION_U_SCALE2 0.2
#define DERIVATION_TIME_SCALE0 -0.4
#define DERIVATION_TIME_SCALE1 -0.2
#define DERIVATION_U_MAX 0.5
#define DERIVATION_U_MAX_FORCE 0.5
#define DERIVATION_POWER_XI 1.0
#define DERIVATION_DURATION_POWER_XI 1.0
#define DERIVATION_POWER_FORCE 0.5
#define DERIVATION_DURATION_POWER_FORCE 0.5
static const double derivation_eps_xi_num0[] = {-1.1534488580952888, 1.0};
static const double derivation_eps_xi_den0[] = {1.0};
static const derivation_piece derivation_eps_xi[] = {{0.0, 0.5, 2, derivation_eps_xi_num0, 1, derivation_eps_xi_den0}};
static const double derivation_dur_xi_num0[] = {0.11534488580952888, 1.0};
static const double derivation_dur_xi_den0[] = {1.0};
static const derivation_piece derivation_dur_xi[] = {{0.0, 0.5, 2, derivation_dur_xi_num0, 1, derivation_dur_xi_den0}};
#define DERIVATION_EPS_XI_PIECES 1
#define DERIVATION_DUR_XI_PIECES 1
static const double derivation_eps_force_num0[] = {-1.1534488580952888, 0.0, 1.0};
static const double derivation_eps_force_den0[] = {1.0};
static const derivation_piece derivation_eps_force[] = {{0.0, 0.5, 3, derivation_eps_force_num0, 1, derivation_eps_force_den0}};
static const double derivation_dur_force_num0[] = {-0.1954008129704163, 0.0, 1.0};
static const double derivation_dur_force_den0[] = {1.0};
static const derivation_piece derivation_dur_force[] = {{0.0, 0.5, 3, derivation_dur_force_num0, 1, derivation_dur_force_den0}};
#define DERIVATION_EPS_FORCE_PIECES 1
#define DERIVATION_DUR_FORCE_PIECES 1
static const double derivation_none[] = {0.0};
static const derivation_tail derivation_eps_xi_tail[] = {{0.0, 0.0, 0, 0.0, 0.0, 0.0, 0.0, 1, derivation_none}};
static const derivation_tail derivation_dur_xi_tail[] = {{0.0, 0.0, 0, 0.0, 0.0, 0.0, 0.0, 1, derivation_none}};
static const derivation_tail derivation_eps_force_tail[] = {{0.0, 0.0, 0, 0.0, 0.0, 0.0, 0.0, 1, derivation_none}};
static const derivation_tail derivation_dur_force_tail[] = {{0.0, 0.0, 0, 0.0, 0.0, 0.0, 0.0, 1, derivation_none}};
#define DERIVATION_EPS_XI_TAILS 0
#define DERIVATION_DUR_XI_TAILS 0
#define DERIVATION_EPS_FORCE_TAILS 0
#define DERIVATION_DUR_FORCE_TAILS 0
#define DERIVATION_CLOSED_XI 0
#define DERIVATION_CLOSED_FORCE 0
#define DERIVATION_CLOSED_S 1.0
/* --- end of data --- */

static inline double derivation_fail(void) { errno = EDOM; return NAN; }

static inline double derivation_polyval(const double *c, int n, double x) {
    double s = c[0];
    for (int i = 1; i < n; i++) s = s * x + c[i];
    return s;
}

static inline double derivation_chebyshev(const double *c, int n, double z) {
    double b1 = 0.0, b2 = 0.0;
    for (int j = n - 1; j >= 1; j--) {
        double b0 = 2.0 * z * b1 - b2 + c[j];
        b2 = b1;
        b1 = b0;
    }
    return z * b1 - b2 + c[0];
}

static inline double derivation_tail_value(const derivation_tail *t, double u) {
    double v, y;
    switch (t->kind) {
    case 0:
        return t->c[0];
    case 1:
        v = u / t->q0;
        return v < 2.0 ? exp(-3.14159265358979323846 * v / sqrt(4.0 - v * v)) : 0.0;
    case 2:
        return exp(derivation_chebyshev(t->c, t->n, (2.0 * log(u) - t->q0 - t->q1) / (t->q1 - t->q0)));
    case 3:
        y = log((t->q2 - u) + t->q3); /* u_c as hi + lo: u_c - u keeps its digits next to u_c */
        return exp(derivation_chebyshev(t->c, t->n, (2.0 * y - t->q0 - t->q1) / (t->q1 - t->q0)));
    case 4:
        y = (t->q0 - u) + t->q1;
        if (!(y > 0.0)) return t->c[1] > 0.0 ? 0.0 : INFINITY; /* at the critical damping itself */
        return exp(t->c[0] + t->c[1] * log(y));
    case 5:
        return exp(t->c[0] + t->c[1] * log(u));
    case 8: /* the trapping laws' duration next to u_c: logarithmic */
        y = (t->q0 - u) + t->q1;
        return y > 0.0 ? t->c[0] + t->c[1] * log(y) : INFINITY;
    case 7: /* the linear law's duration factor 1 / w, criterion xi */
        v = u / t->q0;
        return v < 2.0 ? 1.0 / sqrt((1.0 - 0.5 * v) * (1.0 + 0.5 * v)) : INFINITY;
    default:
        return exp(t->c[0] + t->c[1] * log(u)) * log(u);
    }
}

/* log1p(x) - x for every x > -1, by its series where |x| <= 0.1 (no cancellation) */
static inline double derivation_log1p_minus(double x) {
    if (fabs(x) > 0.1) return log1p(x) - x;
    double total = 0.0, term = x;
    for (int k = 2; k < 27; k++) {
        term = -term * x;
        total += term / k;
    }
    return total;
}

/* eps in closed form (derivation.codegen.tails.closed_eps), every u >= 0: kind 1 the scale-free law, criterion
 * xi, exp(-pi v / sqrt(4 - v^2)), v = u / s; 2 the scale-free law, criterion force, exp(-v t / 2) at the first zero
 * t of Y + v Y' of the oscillator; 3 a = b, q = u eps from log1p(-q) + q = log1p(u) - u by Newton's method */
static inline double derivation_closed_eps(int kind, double s, double u) {
    const double pi = 3.14159265358979323846;
    if (kind == 3) {
        if (u < 1e-8) return 1.0 - u * (2.0 / 3.0 - u * 4.0 / 9.0);
        double target = derivation_log1p_minus(u);
        if (u <= 1.0) {
            double q = fmin(u / (1.0 + 2.0 * u / 3.0), 0.5);
            for (int i = 0; i < 7; i++) {
                double next = q - (derivation_log1p_minus(-q) - target) * (1.0 - q) / -q;
                q = fmin(fmax(next, 0.5 * q), 0.5 * (1.0 + q));
            }
            return q / u;
        }
        double y = log(0.5);
        for (int i = 0; i < 8; i++) {
            double e = exp(y);
            y -= (y + 1.0 - e - target) / (1.0 - e);
        }
        return -expm1(y) / u;
    }
    double v = u / s;
    if (kind == 1) return v < 2.0 ? exp(-pi * v / sqrt((2.0 - v) * (2.0 + v))) : 0.0;
    double t, q = v * v / 2.0 - 1.0;
    if (v == 0.0) return 1.0;
    if (v < 2.0) {
        double w = sqrt((1.0 - v / 2.0) * (1.0 + v / 2.0));
        t = atan2(v * w, q) / w;
    } else if (v == 2.0) {
        t = 2.0;
    } else {
        double r = sqrt((v / 2.0 - 1.0) * (v / 2.0 + 1.0));
        /* tanh(r t) = v r / q; past v = 4 through 1 - v r / q = 1 / (q (q + v r)), every digit kept */
        t = (v < 4.0 ? atanh(v * r / q) : log((1.0 + v * r / q) * q * (q + v * r)) / 2.0) / r;
    }
    return exp(-v * t / 2.0);
}

/* the series pieces up to u_max (x = u^power), then the strong-damping pieces; NAN and EDOM for bad u */
static inline double derivation_value(const derivation_piece *p, int n, const derivation_tail *t, int nt,
                                      double u_max, double power, double u) {
    if (!(u >= 0.0) || isinf(u)) return derivation_fail();
    if (u <= u_max) {
        double x = power == 1.0 ? u : (power == 0.5 ? sqrt(u) : pow(u, power));
        for (int i = 0; i < n; i++)
            if (u <= p[i].hi || i == n - 1)
                return derivation_polyval(p[i].num, p[i].n_num, x) / derivation_polyval(p[i].den, p[i].n_den, x);
    }
    for (int i = 0; i < nt; i++)
        if (u > t[i].lo && u <= t[i].hi) return derivation_tail_value(&t[i], u);
    return derivation_fail();
}

/* coefficient of restitution as a function of the scaled damping u, criterion xi (the compression returns to 0) */
static inline double derivation_epsilon_u(double u) {
    if (DERIVATION_CLOSED_XI && u >= 0.0 && !isinf(u) && (DERIVATION_EPS_XI_TAILS > 0 || u <= DERIVATION_U_MAX))
        return derivation_closed_eps(DERIVATION_CLOSED_XI, DERIVATION_CLOSED_S, u);
    return derivation_value(derivation_eps_xi, DERIVATION_EPS_XI_PIECES, derivation_eps_xi_tail,
                            DERIVATION_EPS_XI_TAILS, DERIVATION_U_MAX, DERIVATION_POWER_XI, u);
}

/* criterion force: the spheres separate when the contact force first vanishes */
static inline double derivation_epsilon_u_force(double u) {
    if (DERIVATION_CLOSED_FORCE && u >= 0.0 && !isinf(u) &&
        (DERIVATION_EPS_FORCE_TAILS > 0 || u <= DERIVATION_U_MAX_FORCE))
        return derivation_closed_eps(DERIVATION_CLOSED_FORCE, DERIVATION_CLOSED_S, u);
    return derivation_value(derivation_eps_force, DERIVATION_EPS_FORCE_PIECES, derivation_eps_force_tail,
                            DERIVATION_EPS_FORCE_TAILS, DERIVATION_U_MAX_FORCE, DERIVATION_POWER_FORCE, u);
}

/* duration factor (1 + sum d_p u^p in the series range): t_c = THETA_C0 * time unit * factor */
static inline double derivation_collision_time_u(double u) {
    return derivation_value(derivation_dur_xi, DERIVATION_DUR_XI_PIECES, derivation_dur_xi_tail,
                            DERIVATION_DUR_XI_TAILS, DERIVATION_U_MAX, DERIVATION_DURATION_POWER_XI, u);
}

static inline double derivation_collision_time_force_u(double u) {
    return derivation_value(derivation_dur_force, DERIVATION_DUR_FORCE_PIECES, derivation_dur_force_tail,
                            DERIVATION_DUR_FORCE_TAILS, DERIVATION_U_MAX_FORCE, DERIVATION_DURATION_POWER_FORCE, u);
}

/* the duration in scaled time (the time unit L/g, L = (g^2/k)^(1/(a+1))) */
static inline double derivation_duration_u(double u) { return DERIVATION_THETA_C0 * derivation_collision_time_u(u); }

static inline double derivation_duration_u_force(double u) {
    return DERIVATION_THETA_C0 * derivation_collision_time_force_u(u);
}

/* the names of earlier headers */
static inline double derivation_epsilon_force_u(double u) { return derivation_epsilon_u_force(u); }

/* u of the physical parameters: impact velocity g >= 0, damping p0 >= 0, stiffness p1 > 0 (NAN if bad) */
static inline double derivation_u_of(double g, double p0, double p1) {
    if (!(g >= 0.0 && isfinite(g) && p0 >= 0.0 && isfinite(p0) && p1 > 0.0 && isfinite(p1))) return derivation_fail();
    double x = DERIVATION_U_SCALE2 == 0.0 ? 1.0 : pow(g, DERIVATION_U_SCALE2);
    return DERIVATION_U_SCALE0 * p0 * pow(p1, DERIVATION_U_SCALE1) * x;
}

static inline double derivation_time_unit(double g, double p1) {
    return DERIVATION_THETA_C0 * pow(p1, DERIVATION_TIME_SCALE0) * pow(g, DERIVATION_TIME_SCALE1);
}

/* coefficient of restitution for impact velocity g >= 0 and the model's two parameters (see the header) */
static inline double derivation_epsilon(double g, double p0, double p1) {
    double u = derivation_u_of(g, p0, p1);
    return isnan(u) ? u : derivation_epsilon_u(u);
}

/* duration of the collision, g > 0 */
static inline double derivation_collision_time(double g, double p0, double p1) {
    if (!(g > 0.0)) return derivation_fail();
    double u = derivation_u_of(g, p0, p1);
    return isnan(u) ? u : derivation_time_unit(g, p1) * derivation_collision_time_u(u);
}

/* criterion force: coefficient of restitution */
static inline double derivation_epsilon_force(double g, double p0, double p1) {
    double u = derivation_u_of(g, p0, p1);
    return isnan(u) ? u : derivation_epsilon_u_force(u);
}

/* criterion force: time until the spheres separate, g > 0 */
static inline double derivation_collision_time_force(double g, double p0, double p1) {
    if (!(g > 0.0)) return derivation_fail();
    double u = derivation_u_of(g, p0, p1);
    return isnan(u) ? u : derivation_time_unit(g, p1) * derivation_collision_time_force_u(u);
}

#endif
