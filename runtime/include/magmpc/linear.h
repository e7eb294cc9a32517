/*
 * magmpc runtime: linear MPC models on the board — `ltv` (A_k, B_k set at run time) and `lti` (A, B constant
 * from the spec). The problem, in the user's coordinates (docs/solver.md):
 *   min  Σ_k ½(x_{k+1} − x_r,k+1)ᵀ Q_k (x_{k+1} − x_r,k+1) + ½(u_k − u_r,k)ᵀ R (u_k − u_r,k)   (Q_{N−1} = P)
 *   s.t. x_{k+1} = A_k x_k + B_k u_k + c_k,   u_lo,k ≤ u_k ≤ u_hi,k,   x_lo,k ≤ x_{k+1} ≤ x_hi,k,
 *        lo_g,k ≤ C_g x_{k+1} ≤ hi_g,k  (state groups),   lo_g,k ≤ D_g u_k ≤ hi_g,k  (input groups),
 *        lo_g,k ≤ C_g x_k + D_g u_k ≤ hi_g,k  (coupled groups, k = 0..N−1),   terminal set,
 * and a cross weight (x_k − x_r,k)ᵀ S (u_k − u_r,k) in the cost (k = 0..N−1; magmpc/qp/cross.h),
 * with the references x_r, u_r (tracking; zero without), the affine term c (lti: the spec's constant; ltv: set
 * at run time) and the bounds replaceable per stage at run time. The affine term is taken out by a shift: with
 * d_0 = 0, d_{k+1} = A_k d_k + c_k the QP's state is x̂_k = x_k − d_k (linear dynamics), every state row's
 * bounds move by its row times d, and the cost's linear terms are q_k = Q_k (d_{k+1} − x_r,k+1), r_k = −R u_r,k —
 * always in the range of the cost's Hessian, so the QP stays bounded whatever the references.
 * Rows of magmpc/mpc_admm_impl.h:
 *   input rows (per stage): one unit row per input, then (without rate terms) the input groups' rows, then the
 *                           coupled groups' rows (D on u_k, C on x_k as qp.E; with rate terms D on Δu_k and
 *                           (C, D) on x'_k, since u_k = u_{k−1} + Δu_k);
 *   state rows (per stage): one unit row per state (the last stage's bounds intersected with a terminal
 *                           box), then, with an ellipsoidal terminal set, MAGMPC_ELLIPSOID_COUNT rows holding
 *                           a square root of P on the last stage (inert elsewhere), then the state groups' rows,
 *                           with rate terms the input groups' rows (on the tail: D u_k), and last the rows on the
 *                           input in force.
 * A group's rows are inert (no bound) on the stages it does not name. With input-rate terms (a weight S on
 * Δu_k = u_k − u_{k−1}, bounds on Δu_k / T; u_{−1} the input in force)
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

/* The row layout above: nrx state-group rows, nru input-group rows, nrc coupled rows (C x_k + D u_k: input
   rows with a part on x_k, last). */
#define MAGMPC_LINEAR_FIRST_COUPLED(nu, nru, rate) ((nu) + ((rate) ? 0 : (nru)))
#define MAGMPC_LINEAR_NCU(nu, nru, nrc, rate) (MAGMPC_LINEAR_FIRST_COUPLED(nu, nru, rate) + (nrc))
#define MAGMPC_LINEAR_FIRST_ELLIPSOID(nx) (nx)
#define MAGMPC_LINEAR_FIRST_GROUP_X(nx, ellipsoid) ((nx) + (ellipsoid))
#define MAGMPC_LINEAR_FIRST_INPUT(nx, ellipsoid, nrx, nru, rate) ((nx) + (ellipsoid) + (nrx) + ((rate) ? (nru) : 0))
#define MAGMPC_LINEAR_NCX(nx, ellipsoid, nu, nrx, nru, rate) \
    (MAGMPC_LINEAR_FIRST_INPUT(nx, ellipsoid, nrx, nru, rate) + ((rate) ? (nu) : 0))

/* The run-time problem data beyond the solver's own, as a field table (see mpc_layout.h). NT: N + 1 with
   references (tracking), else 1; NA: N with an affine term, else 1; NR: the groups' rows (at least 1). */
#define MAGMPC_LINEAR_TABLE(field_, real, N, NX, NU, NT, NA, NR)                                           \
    field_(real, bound_u_lo, [N][NU]) /* input bounds per stage (±MAGMPC_INFINITY_BOUND: none) */          \
    field_(real, bound_u_hi, [N][NU])                                                                      \
    field_(real, bound_x_lo, [N][NX]) /* bounds on x_{k+1} per stage */                                    \
    field_(real, bound_x_hi, [N][NX])                                                                      \
    field_(real, bound_row_lo, [N][NR]) /* the groups' rows per stage (x_{k+1} or u_k) */                  \
    field_(real, bound_row_hi, [N][NR])                                                                    \
    field_(real, reference_x, [NT][NX]) /* x_r,0..N (x_r,0 does not enter the cost: x_0 is measured) */    \
    field_(real, reference_u, [NT][NU]) /* u_r,0..N−1 */                                                   \
    field_(real, affine, [NA][NX])      /* c_k */                                                          \
    field_(real, shift, [NA][NX])       /* d_{k+1}: x_{k+1} = x̂_{k+1} + d_{k+1} */                         \
    field_(real, previous_input, [NU]) /* u_{-1}, the input in force (rate terms) */                       \
    field_(int, has_previous_input, ) /* 1 once set_previous_input gave it */                              \
    field_(int, has_dynamics, )       /* ltv: 1 once A_k, B_k were set */                                  \
    field_(int, last_status, )        /* MAGMPC_STATUS_* of the last solve */

/* Spec constants of a linear problem (flash); an lti model's A and B are its own constants (see linear_impl.h).
   Per group row j: its coefficients on x_{k+1} (C, state groups) or u_k (D, input groups), its spec bounds, the
   stages it holds on (first..last, in its own numbering: 1..N for a state row, 0..N−1 for an input row) and
   its place among the stage's rows (0..NCU−1 input rows, NCU + i for state row i). */
#define MAGMPC_LINEAR_DATA_TABLE(field_, real, NX, NU, ELLIPSOID_ROWS, NR)                                 \
    field_(real, terminal, [NX])        /* terminal box half-widths (MAGMPC_INFINITY_BOUND: none) */        \
    field_(real, root_p, [ELLIPSOID_ROWS][NX]) /* ellipsoid rows */                                         \
    field_(real, step_lo, [NU])         /* rate terms: the box on a step Δu_k, T·(the spec's per second) */ \
    field_(real, step_hi, [NU])                                                                            \
    field_(real, row_c, [NR][NX])                                                                          \
    field_(real, row_d, [NR][NU])                                                                          \
    field_(real, row_lo, [NR])                                                                             \
    field_(real, row_hi, [NR])                                                                             \
    field_(int, row_first_stage, [NR])                                                                     \
    field_(int, row_last_stage, [NR])                                                                      \
    field_(int, row_slot, [NR])                                                                            \
    field_(int, row_is_state, [NR])

#define MAGMPC_LINEAR_FIELDS(real, N, NX, NU, NT, NA, NR) MAGMPC_LINEAR_TABLE(MAGMPC_DECLARE_FIELD, real, N, NX, NU, NT, NA, NR)

#endif /* MAGMPC_LINEAR_H */
