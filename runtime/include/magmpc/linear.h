/*
 * magmpc runtime: linear MPC models on the board — `ltv` (A_k, B_k set at run time) and `lti` (A, B constant
 * from the spec). The problem regulates the state to the origin of the user's coordinates:
 *   x_{k+1} = A_k x_k + B_k u_k,   u_lo,k ≤ u_k ≤ u_hi,k,   x_lo,k ≤ x_{k+1} ≤ x_hi,k,   terminal set,
 * with the bounds from the spec, replaceable per stage at run time (e.g. an ltv linearisation about a
 * trajectory, in deviation form). Rows of magmpc/mpc_admm_impl.h:
 *   input rows (per stage): one unit row per input;
 *   state rows (per stage): one unit row per state (the last stage's bounds intersected with a terminal
 *                           box), then, with an ellipsoidal terminal set, MAGMPC_ELLIPSOID_COUNT rows holding
 *                           a square root of P on the last stage (inert elsewhere).
 * The algorithm is in magmpc/linear_impl.h, instantiated by the generated .c after magmpc/mpc_admm_impl.h.
 */
#ifndef MAGMPC_LINEAR_H
#define MAGMPC_LINEAR_H

#include "magmpc/mpc_layout.h"

/* The row layout above. */
#define MAGMPC_LINEAR_NCU(nu) (nu)
#define MAGMPC_LINEAR_FIRST_ELLIPSOID(nx) (nx)
#define MAGMPC_LINEAR_NCX(nx, ellipsoid) ((nx) + (ellipsoid))

/* The run-time problem data beyond the solver's own, as a field table (see mpc_layout.h). */
#define MAGMPC_LINEAR_TABLE(field_, real, N, NX, NU)                                                       \
    field_(real, bound_u_lo, [N][NU]) /* input bounds per stage (±MAGMPC_INFINITY_BOUND: none) */          \
    field_(real, bound_u_hi, [N][NU])                                                                      \
    field_(real, bound_x_lo, [N][NX]) /* bounds on x_{k+1} per stage */                                    \
    field_(real, bound_x_hi, [N][NX])                                                                      \
    field_(int, has_dynamics, )       /* ltv: 1 once A_k, B_k were set */                                  \
    field_(int, last_status, )        /* MAGMPC_STATUS_* of the last solve */

/* Spec constants of a linear problem (flash); an lti model's A and B are its own constants (see linear_impl.h). */
#define MAGMPC_LINEAR_DATA_TABLE(field_, real, NX, ELLIPSOID_ROWS)                                         \
    field_(real, terminal, [NX])        /* terminal box half-widths (MAGMPC_INFINITY_BOUND: none) */        \
    field_(real, root_p, [ELLIPSOID_ROWS][NX]) /* ellipsoid rows */

#define MAGMPC_LINEAR_FIELDS(real, N, NX, NU) MAGMPC_LINEAR_TABLE(MAGMPC_DECLARE_FIELD, real, N, NX, NU)

#endif /* MAGMPC_LINEAR_H */
