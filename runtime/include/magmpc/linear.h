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
 * With input-rate terms (a weight S on Δu_k = u_k − u_{k−1}, bounds on Δu_k / T; u_{−1} the input in force)
 * the QP's state is x'_k = (x_k, u_{k−1}) and its input w_k = Δu_k (the lifting: magmpc/qp/rate.h):
 *   x'_{k+1} = [A_k B_k; 0 I] x'_k + [B_k; I] w_k,   cost ½ Σ (x'_{k+1}ᵀ diag(Q, R) x'_{k+1} + w_kᵀ S w_k)
 * (diag(P, R) on the last stage); the input rows bound w_k (the rate box, hard), and the input bounds become
 * state rows on the tail of x'_{k+1}, after the rows above: holding the input in force meets them, so the
 * interior point keeps them inelastic (MAGMPC_INELASTIC_X_FIRST). The API stays in the model's terms.
 * The algorithm is in magmpc/linear_impl.h, instantiated by the generated .c after the method's implementation
 * with the defines of magmpc/instance.h.
 */
#ifndef MAGMPC_LINEAR_H
#define MAGMPC_LINEAR_H

#include "magmpc/mpc_layout.h"

/* The row layout above. */
#define MAGMPC_LINEAR_NCU(nu) (nu)
#define MAGMPC_LINEAR_FIRST_ELLIPSOID(nx) (nx)
#define MAGMPC_LINEAR_FIRST_INPUT(nx, ellipsoid) ((nx) + (ellipsoid))
#define MAGMPC_LINEAR_NCX(nx, ellipsoid, nu, rate) ((nx) + (ellipsoid) + ((rate) ? (nu) : 0))

/* The run-time problem data beyond the solver's own, as a field table (see mpc_layout.h). */
#define MAGMPC_LINEAR_TABLE(field_, real, N, NX, NU)                                                       \
    field_(real, bound_u_lo, [N][NU]) /* input bounds per stage (±MAGMPC_INFINITY_BOUND: none) */          \
    field_(real, bound_u_hi, [N][NU])                                                                      \
    field_(real, bound_x_lo, [N][NX]) /* bounds on x_{k+1} per stage */                                    \
    field_(real, bound_x_hi, [N][NX])                                                                      \
    field_(real, previous_input, [NU]) /* u_{-1}, the input in force (rate terms) */                       \
    field_(int, has_previous_input, ) /* 1 once set_previous_input gave it */                              \
    field_(int, has_dynamics, )       /* ltv: 1 once A_k, B_k were set */                                  \
    field_(int, last_status, )        /* MAGMPC_STATUS_* of the last solve */

/* Spec constants of a linear problem (flash); an lti model's A and B are its own constants (see linear_impl.h). */
#define MAGMPC_LINEAR_DATA_TABLE(field_, real, NX, NU, ELLIPSOID_ROWS)                                     \
    field_(real, terminal, [NX])        /* terminal box half-widths (MAGMPC_INFINITY_BOUND: none) */        \
    field_(real, root_p, [ELLIPSOID_ROWS][NX]) /* ellipsoid rows */                                         \
    field_(real, step_lo, [NU])         /* rate terms: the box on a step Δu_k, T·(the spec's per second) */ \
    field_(real, step_hi, [NU])

#define MAGMPC_LINEAR_FIELDS(real, N, NX, NU) MAGMPC_LINEAR_TABLE(MAGMPC_DECLARE_FIELD, real, N, NX, NU)

#endif /* MAGMPC_LINEAR_H */
