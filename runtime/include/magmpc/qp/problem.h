/*
 * magmpc runtime: the stage-wise QP every model (unicycle, ltv, lti) is brought to, as the solvers see it:
 *
 *   minimise  Σ_k ( ½ x_{k+1}ᵀ Q_k x_{k+1} + ½ u_kᵀ R u_k          (Q_k = Q, Q_{N-1} = P; R may be 0)
 *                   + q_kᵀ x_{k+1} + r_kᵀ u_k )                      (linear terms: with MAGMPC_LINEAR_COST only)
 *   s.t.      x_{k+1} = A_k x_k + B_k u_k,   x_0 given               (k = 0 … N-1)
 *             lu_k ≤ F_k u_k ≤ uu_k                                 (input rows, NCU per stage)
 *             lx_k ≤ G_k x_{k+1} ≤ ux_k                             (state rows, NCX per stage)
 *
 * with a soft (exact-penalty) weight per row, and an optional ellipsoidal terminal set x̃_Nᵀ P x̃_N ≤ α held as
 * MAGMPC_ELLIPSOID_COUNT state rows of the last stage, g_i = the rows of a square root of P (P = GᵀG), whose
 * values form a group ‖G x̃_N‖ ≤ √α. Their bounds are ±√α: every row-wise test then sees the box around the
 * ball, a valid relaxation of it. The data live in the workspace's `qp` group (magmpc/mpc_layout.h), written
 * by the model's builder; the costs are constant (flash).
 *
 * Instantiation: the sizes, the row kinds and MAGMPC_WS_T (the generated workspace struct), defined before the
 * runtime's implementation headers are included: the contract is magmpc/instance.h.
 */
#ifndef MAGMPC_QP_PROBLEM_H
#define MAGMPC_QP_PROBLEM_H

#include "magmpc/real.h"

#include "magmpc/mpc_layout.h"
#include "magmpc/qp/kernels.h"

#define MAGMPC_INSTANCE_PART_QP
#include "magmpc/instance.h"

/* The ellipsoid rows: MAGMPC_ELLIPSOID_FIRST .. + MAGMPC_ELLIPSOID_COUNT − 1 of the last stage's state rows. */
enum { MAGMPC_ELLIPSOID_ROWS_ = MAGMPC_ELLIPSOID_COUNT > 0 ? MAGMPC_ELLIPSOID_COUNT : 1 };

/* MAGMPC_SOFT_ROWS is 0 when no row has a soft weight: the soft rows' tests fold away (the generator knows). */

/* Cost matrices and per-row penalty weights: MAGMPC_COSTS_T, the instance's struct of MAGMPC_QP_COSTS_TABLE
   (constant in flash, or in the workspace when the weights are set at run time). */
typedef MAGMPC_COSTS_T magmpc_qp_costs;

/* Row r of E_k (NX values), the part on x_k of a coupled input row (magmpc/qp/cross.h): qp.E is flat so that an
   instance without cross terms holds one placeholder value, not N·NCU·NX. */
#define MAGMPC_QP_E(w, k, r) (&(w)->qp.E[((k) * MAGMPC_NCU + (r)) * MAGMPC_NX])

/* 1 for the rows of stage k handled as the ellipsoid group. */
static inline int magmpc_qp_is_ellipsoid_row(int k, int r) {
    return MAGMPC_ELLIPSOID_COUNT > 0 && k == MAGMPC_N - 1 && r >= MAGMPC_ELLIPSOID_FIRST &&
           r < MAGMPC_ELLIPSOID_FIRST + MAGMPC_ELLIPSOID_COUNT;
}

/*
 * Reduced gradient of a stage-wise gradient (gu, gx) along the dynamics: the gradient with respect to the
 * inputs once the states are eliminated, by the adjoint recursion λ_N = gx_N, λ_k = gx_k + A_kᵀλ_{k+1},
 * grad_k = gu_k + B_kᵀλ_{k+1}. Returns ‖grad‖∞, or ‖D_u ⊙ grad‖∞ (the scaled problem's) when weight_u = D_u
 * is not NULL; *lambda1 receives λ_1 (adjoint of x_1).
 */
static inline magmpc_real magmpc_qp_reduced_gradient(const MAGMPC_WS_T* w, const magmpc_real* gu, const magmpc_real* gx,
                                                magmpc_real* lambda1, const magmpc_real* weight_u) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU };
    magmpc_real lambda[NX];
    magmpc_real tmp[NX];
    magmpc_real worst = MAGMPC_R(0.0);
    int k, i;
    MAGMPC_UNROLL for (i = 0; i < NX; ++i) lambda[i] = gx[(N - 1) * NX + i];
    for (k = N - 1; k >= 0; --k) {
        magmpc_real bl[NU];
        magmpc_mtv(NX, NU, &w->qp.B[k][0][0], lambda, bl);
        MAGMPC_UNROLL for (i = 0; i < NU; ++i)
            worst = magmpc_max(worst, MAGMPC_FABS(gu[k * NU + i] + bl[i]) * (weight_u ? weight_u[i] : MAGMPC_R(1.0)));
        if (k == 0) break;
        magmpc_mtv(NX, NX, &w->qp.A[k][0][0], lambda, tmp);
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) lambda[i] = gx[(k - 1) * NX + i] + tmp[i];
    }
    MAGMPC_UNROLL for (i = 0; i < NX; ++i) lambda1[i] = lambda[i];
    return worst;
}


/* Cᵀy stage by stage (rows with ρ = 0 carry y = 0 already); a coupled input row's E_kᵀy goes to x_k, the stage
   before's state (x_0's part is dropped: x_0 is data). */
static inline void magmpc_qp_ct(const MAGMPC_WS_T* w, const magmpc_real* yu, const magmpc_real* yx, magmpc_real* gu,
                           magmpc_real* gx) {
    int k;
    for (k = 0; k < MAGMPC_N; ++k) {
        magmpc_mtv(MAGMPC_NCU, MAGMPC_NU, &w->qp.F[k][0][0], yu + k * MAGMPC_NCU, gu + k * MAGMPC_NU);
        magmpc_mtv(MAGMPC_NCX, MAGMPC_NX, &w->qp.G[k][0][0], yx + k * MAGMPC_NCX, gx + k * MAGMPC_NX);
    }
#if MAGMPC_CROSS
    for (k = 1; k < MAGMPC_N; ++k) {
        int r, i;
        for (r = MAGMPC_COUPLED_U_FIRST; r < MAGMPC_NCU; ++r)
            for (i = 0; i < MAGMPC_NX; ++i) gx[(k - 1) * MAGMPC_NX + i] += MAGMPC_QP_E(w, k, r)[i] * yu[k * MAGMPC_NCU + r];
    }
#endif
}

#endif /* MAGMPC_QP_PROBLEM_H */
