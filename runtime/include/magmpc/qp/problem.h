/*
 * magmpc runtime: the stage-wise QP every model (unicycle, ltv, lti) is brought to, as the solvers see it:
 *
 *   minimise  ½ Σ_k ( x_{k+1}ᵀ Q_k x_{k+1} + u_kᵀ R u_k )         (Q_k = Q, Q_{N-1} = P; R may be 0)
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
 * Instantiation: MAGMPC_N, MAGMPC_NX, MAGMPC_NU, MAGMPC_NCU, MAGMPC_NCX, and MAGMPC_WS_T (the generated
 * workspace struct), defined before the runtime's implementation headers are included.
 */
#ifndef MAGMPC_QP_PROBLEM_H
#define MAGMPC_QP_PROBLEM_H

#include "magmpc/real.h"

#include "magmpc/mpc_layout.h"
#include "magmpc/qp/kernels.h"

#if !defined(MAGMPC_N) || !defined(MAGMPC_NX) || !defined(MAGMPC_NU) || !defined(MAGMPC_NCU) || !defined(MAGMPC_NCX) || \
    !defined(MAGMPC_WS_T)
#error "magmpc/qp/problem.h: define the sizes and the workspace type before including the runtime (see above)"
#endif

/* The ellipsoid rows: MAGMPC_ELLIPSOID_FIRST .. + MAGMPC_ELLIPSOID_COUNT − 1 of the last stage's state rows. */
#ifndef MAGMPC_ELLIPSOID_COUNT
#define MAGMPC_ELLIPSOID_COUNT 0
#define MAGMPC_ELLIPSOID_FIRST 0
#endif
enum { MAGMPC_ELLIPSOID_ROWS_ = MAGMPC_ELLIPSOID_COUNT > 0 ? MAGMPC_ELLIPSOID_COUNT : 1 };

/* 0 when no row has a soft weight: the soft rows' tests fold away (the generator knows). */
#ifndef MAGMPC_SOFT_ROWS
#define MAGMPC_SOFT_ROWS 1
#endif

/* Cost matrices and per-row penalty weights, constant for a generated solver (they live in flash). */
typedef struct magmpc_qp_costs {
    MAGMPC_QP_COSTS_TABLE(MAGMPC_DECLARE_FIELD, magmpc_real, MAGMPC_NX, MAGMPC_NU, MAGMPC_NCU, MAGMPC_NCX)
} magmpc_qp_costs;

/* 1 for the rows of stage k handled as the ellipsoid group. */
static int magmpc_qp_is_ellipsoid_row(int k, int r) {
    return MAGMPC_ELLIPSOID_COUNT > 0 && k == MAGMPC_N - 1 && r >= MAGMPC_ELLIPSOID_FIRST &&
           r < MAGMPC_ELLIPSOID_FIRST + MAGMPC_ELLIPSOID_COUNT;
}

#endif /* MAGMPC_QP_PROBLEM_H */
