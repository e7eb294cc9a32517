/*
 * One instantiation of the runtime (float64, N = 2) with extern wrappers, so that GoogleTest can unit-test
 * the static C functions directly. Compiled twice: as is, and with RT_SCALING = 2 (the diagonal
 * preconditioner on), which gives the whole-solve wrappers an rts_ prefix and leaves the building blocks to
 * the first copy. The entry points of magmpc/unicycle_api.h are wrapped too, as a generated .c forwards to them
 * (rt_api_* and rts_api_*), so that they are compiled under the strict flags and tested without the generator.
 */
#include "runtime_instance.h"

#include "magmpc/mpc_layout.h"
#include "magmpc/unicycle.h"

typedef struct test_settings {
    double rho, sigma, alpha, eps_abs, eps_rel;
    int max_iterations, check_every, warm_start, adaptive_rho, polish;
} test_settings;
typedef struct test_info {
    int status, iterations;
    double primal_residual, dual_residual, objective, rho;
    int polished;
} test_info;
typedef struct test_costs {
    MAGMPC_QP_COSTS_TABLE(MAGMPC_DECLARE_FIELD, double, 3, 2, 2, 1, 1)
} test_costs;
typedef struct test_workspace {
    MAGMPC_ADMM_FIELDS(double, 2, 3, 2, 2, 1, 1, 1)
    MAGMPC_UNICYCLE_FIELDS(double, 2, 1)
    test_settings settings;
} test_workspace;

#define MAGMPC_REAL_IS_FLOAT 0
#define MAGMPC_N 2
#define MAGMPC_NX 3
#define MAGMPC_NU 2
#define MAGMPC_NCU 2
#define MAGMPC_NCX 1
#define MAGMPC_MAX_OBSTACLES 1
#define MAGMPC_UNICYCLE_TURNING 0
#define MAGMPC_UNICYCLE_WORKSPACE 0
#define MAGMPC_UNICYCLE_TERMINAL_BOX 0
#define MAGMPC_RATE 0
#define MAGMPC_MODEL_NX 3
#define MAGMPC_SOFT_ROWS 1
#define MAGMPC_LINEAR_COST 0
#define MAGMPC_ELLIPSOID_FIRST 0
#define MAGMPC_ELLIPSOID_COUNT 0
#define MAGMPC_INELASTIC_X_FIRST MAGMPC_NCX
#define MAGMPC_CROSS 0
#define MAGMPC_COUPLED_U_FIRST MAGMPC_NCU
#define MAGMPC_FIRST_POLISH 3
#ifndef RT_SCALING
#define RT_SCALING 0
#endif
#define MAGMPC_SCALING_ITERATIONS RT_SCALING
#define MAGMPC_WS_T test_workspace
#define MAGMPC_COSTS_T test_costs
#define MAGMPC_SETTINGS_T test_settings
#define MAGMPC_INFO_T test_info
#include "magmpc/real.h"
#include "magmpc/mpc_admm_impl.h"
#include "magmpc/unicycle_impl.h"
#include "magmpc/unicycle_api.h"

#if RT_SCALING
#define RT_SOLVE(name) rts_##name
#else
#define RT_SOLVE(name) rt_##name

double rt_wrap_angle(double a) { return magmpc_wrap_angle(a); }

void rt_linearize(double T, double theta, double v, double A[3][3], double B[3][2]) {
    magmpc_unicycle_linearize(T, theta, v, A, B);
}

void rt_halfspace(const double q[3], const double l[2], const double obstacle[MAGMPC_UNICYCLE_OBSTACLE_FIELDS], double tau,
                  double clearance, double a[2], double* b) {
    magmpc_obstacle_halfspace(q, l, obstacle, tau, clearance, a, b);
}

int rt_obstacle_points(int at_prediction, const double reference[3][3], const double iterate_x[2][3], int status,
                       double points[2][2]) {
    static test_workspace w;
    int k;
    for (k = 0; k < 3; ++k) {
        w.reference[k][0] = reference[k][0];
        w.reference[k][1] = reference[k][1];
        w.reference[k][2] = reference[k][2];
    }
    for (k = 0; k < 2; ++k) {
        w.iterate.x[k][0] = iterate_x[k][0];
        w.iterate.x[k][1] = iterate_x[k][1];
        w.iterate.x[k][2] = iterate_x[k][2];
    }
    w.obstacles_at_prediction = at_prediction;
    magmpc_unicycle_keep_prediction(&w, status);
    for (k = 0; k < 2; ++k) magmpc_obstacle_point(&w, k, reference[k + 1], points[k]);
    return w.has_prediction;
}

int rt_cholesky_solve(int n, double* M, double* rhs) {
    if (!magmpc_cholesky(n, M)) return 0;
    magmpc_cholesky_solve(n, M, rhs);
    return 1;
}

void rt_update_row(double relaxed, double lo, double hi, double rho, double weight, double* v, double* y) {
    magmpc_admm_update_row(relaxed, lo, hi, rho, weight, v, y);
}

int rt_is_finite(double x) { return magmpc_is_finite(x); }

int rt_polish_row(double cz, double weight, double* lo, double* hi, double* y) {
    return magmpc_admm_polish_row(cz, weight, lo, hi, y);
}

int rt_soft_row_ok(double cz, double y, double lo, double hi, double weight, double tol) {
    return magmpc_qp_soft_row_ok(cz, y, lo, hi, weight, tol);
}

int rt_hard_row_ok(double cz, double y, double lo, double hi, double tol) {
    return magmpc_qp_hard_row_ok(cz, y, lo, hi, tol);
}

int rt_refine_row(double cz, double lo0, double hi0, double tol, double* lo, double* hi, double* y, double* v) {
    return magmpc_admm_refine_row(cz, lo0, hi0, tol, lo, hi, y, v);
}
#endif

static test_workspace w;

/* The RodBot's weights and an unconstrained workspace, for the whole solves below. */
static const magmpc_qp_costs line_costs = {
    .Q = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1000}},
    .P = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1000}},
    .R = {{0, 0}, {0, 0}},
    .soft_u = {0, 0},
    .soft_x = {0},
};
static const magmpc_unicycle_data line_data = {
    .sample_time = 1.0, .v_min = 0.0, .v_max = 1.0, .omega_min = -0.4, .omega_max = 0.4, .kappa = 0.0,
    .x_min = 0, .x_max = 0, .y_min = 0, .y_max = 0, .clearance = 0.25, .terminal = {0, 0, 0},
};

/* A whole solve through the runtime: straight reference along x at 0.5 length/s, robot dy to the side. */
int RT_SOLVE(solve_line)(double dy, double u[2], int* iterations) {
    const test_settings settings = {.rho = 0.1, .sigma = 1e-6, .alpha = 1.6, .eps_abs = 1e-8, .eps_rel = 1e-8,
                                    .max_iterations = 4000, .check_every = 5, .warm_start = 0,
                                    .adaptive_rho = 1, .polish = 1};
    const double state[3] = {0.0, dy, 0.0};
    test_info info;
    int k;
    for (k = 0; k <= 2; ++k) {
        w.reference[k][0] = 0.5 * k;
        w.reference[k][1] = 0.0;
        w.reference[k][2] = 0.0;
    }
    w.num_obstacles = 0;
    w.iterate.rho = 0.0;
    w.iterate.warm = 0;
    if (!magmpc_unicycle_build(&w, &line_data, &line_costs, state)) return -1;
    magmpc_admm_solve(&w, &line_costs, &settings, &info);
    magmpc_unicycle_keep_prediction(&w, info.status); /* as a generated solve does */
    magmpc_unicycle_command(&w, &line_data, u);
    *iterations = info.iterations;
    return info.status;
}

#if RT_SCALING
/* The preconditioner's scales of the last solve. */
void RT_SOLVE(scales)(double scale_x[3], double scale_u[2]) {
    int i;
    for (i = 0; i < 3; ++i) scale_x[i] = w.scaling.x[i];
    for (i = 0; i < 2; ++i) scale_u[i] = w.scaling.u[i];
}
#endif

/* ---- the entry points, as a generated .c binds them (magmpc/unicycle_api.h) ---- */

static const test_settings api_defaults = {.rho = 0.1, .sigma = 1e-6, .alpha = 1.6, .eps_abs = 1e-8, .eps_rel = 1e-8,
                                           .max_iterations = 4000, .check_every = 5, .warm_start = 1,
                                           .adaptive_rho = 1, .polish = 1};
static test_workspace api_ws;

int RT_SOLVE(api_init)(int null_workspace) {
    test_settings s;
    magmpc_mpc_api_default_settings(&s, &api_defaults);
    return magmpc_unicycle_api_init(null_workspace ? 0 : &api_ws, &s, &api_defaults, &line_data);
}

int RT_SOLVE(api_set_reference)(const double x[3], const double y[3], const double theta[3]) {
    return magmpc_unicycle_api_set_reference(&api_ws, x, y, theta);
}

int RT_SOLVE(api_set_obstacles)(int count, const double* cx, const double* cy, const double* r) {
    return magmpc_unicycle_api_set_obstacles(&api_ws, count, cx, cy, r);
}

int RT_SOLVE(api_set_obstacle_linearization)(int at) { return magmpc_unicycle_api_set_obstacle_linearization(&api_ws, at); }

int RT_SOLVE(api_set_previous_input)(const double* u) { return magmpc_unicycle_api_set_previous_input(&api_ws, u, &line_data); }

int RT_SOLVE(api_solve)(const double* state, int* status, int* iterations) {
    test_info info;
    const int rc = magmpc_unicycle_api_solve(&api_ws, state, &info, &line_data, &line_costs);
    *status = info.status;
    *iterations = info.iterations;
    return rc;
}

int RT_SOLVE(api_get_command)(double u[2]) { return magmpc_unicycle_api_get_command(&api_ws, u, &line_data); }

int RT_SOLVE(api_get_trajectory)(double x[3][3], double u[2][2]) { return magmpc_unicycle_api_get_trajectory(&api_ws, x, u); }
