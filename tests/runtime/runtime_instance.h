/* Extern wrappers of one runtime instantiation (see runtime_instance.c). */
#ifndef MAGMPC_TEST_RUNTIME_INSTANCE_H
#define MAGMPC_TEST_RUNTIME_INSTANCE_H

#ifdef __cplusplus
extern "C" {
#endif

double rt_wrap_angle(double a);
void rt_linearize(double T, double theta, double v, double A[3][3], double B[3][2]);
/* obstacle: the 6 fields of a slot (magmpc/unicycle.h), tau seconds after the state's instant. */
void rt_halfspace(const double q[3], const double l[2], const double obstacle[6], double tau, double clearance, double a[2],
                  double* b);
/* The linearisation points of the two stages (N = 2) after a solve that ended with `status` and left
   iterate_x (deviations from `reference`) — with the same reference given again. Returns has_prediction. */
int rt_obstacle_points(int at_prediction, const double reference[3][3], const double iterate_x[2][3], int status,
                       double points[2][2]);
int rt_cholesky_solve(int n, double* M, double* rhs);
void rt_update_row(double relaxed, double lo, double hi, double rho, double weight, double* v, double* y);
int rt_is_finite(double x);
/* Polishing's active-set guess of one row (bounds and y in-out) and its soft-row optimality test. */
int rt_polish_row(double cz, double weight, double* lo, double* hi, double* y);
int rt_soft_row_ok(double cz, double y, double lo, double hi, double weight, double tol);
int rt_hard_row_ok(double cz, double y, double lo, double hi, double tol);
int rt_refine_row(double cz, double lo0, double hi0, double tol, double* lo, double* hi, double* y, double* v);
/* Solves a 2-step problem on a straight reference with the robot dy to the side; returns the status. */
int rt_solve_line(double dy, double u[2], int* iterations);
/* The same two with the diagonal preconditioner on (2 Ruiz passes). */
int rts_solve_line(double dy, double u[2], int* iterations);
void rts_scales(double scale_x[3], double scale_u[2]);

/* The entry points of magmpc/unicycle_api.h on one workspace of this instance (N = 2, one obstacle slot), as a
   generated .c forwards to them; rts_api_* the same with the preconditioner. Return the MAGMPC_OK /
   MAGMPC_ERROR_* codes. */
#define RT_API_DECLARATIONS(p)                                                                              \
    int p##api_init(int null_workspace);                                                                    \
    int p##api_set_reference(const double x[3], const double y[3], const double theta[3]);                  \
    int p##api_set_obstacles(int count, const double* cx, const double* cy, const double* r);               \
    int p##api_set_obstacle_linearization(int at);                                                          \
    int p##api_set_previous_input(const double* u);                                                         \
    int p##api_solve(const double* state, int* status, int* iterations);                                    \
    int p##api_get_command(double u[2]);                                                                    \
    int p##api_get_trajectory(double x[3][3], double u[2][2]);
RT_API_DECLARATIONS(rt_)
RT_API_DECLARATIONS(rts_)

#ifdef __cplusplus
}
#endif

#endif
