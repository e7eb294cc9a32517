/*
 * magmpc runtime: the terms of the stage-wise QP (magmpc/qp/problem.h) that couple a stage's start state x_k with
 * its input u_k, with MAGMPC_CROSS:
 *   a cross weight  x_kᵀ S u_k  in the cost (costs.S, NX × NU), and
 *   coupled input rows  lu_k ≤ F_k u_k + E_k x_k ≤ uu_k  (the input rows from MAGMPC_COUPLED_U_FIRST on; E_k is
 *   qp.E, zero on the rows before).
 * x_0 is given, so on stage 0 both are constants and linear terms in u_0; the QP's states are x_1..x_N, so x_k of
 * stage k ≥ 1 is the previous stage's state, whose gradient receives S u_k + E_kᵀ y_k. Without MAGMPC_CROSS every
 * function here folds away. The Riccati recursion takes them as the LQR problem's cross term N_k = S + Σ w e fᵀ
 * (magmpc/qp/riccati.h).
 */
#ifndef MAGMPC_QP_CROSS_H
#define MAGMPC_QP_CROSS_H

#include "magmpc/qp/problem.h"

/* x_k, the start of stage k, of a trajectory xs (x_1..x_N, as the workspace holds them): xs[k − 1], or x0 on
   stage 0 (the measured x_0 for a point; NULL for a direction, whose x_0 part is zero). */
#define MAGMPC_QP_START(xs, k, x0) ((k) > 0 ? &(xs)[(k) - 1][0] : (x0))

/* cu += E_k x_k over the coupled input rows (xk NULL: nothing). */
static MAGMPC_INLINE void magmpc_qp_cross_rows(const MAGMPC_WS_T* w, int k, const magmpc_real* xk, magmpc_real* cu) {
#if MAGMPC_CROSS
    int r, i;
    if (!xk) return;
    for (r = MAGMPC_COUPLED_U_FIRST; r < MAGMPC_NCU; ++r) {
        magmpc_real v = MAGMPC_R(0.0);
        MAGMPC_UNROLL for (i = 0; i < MAGMPC_NX; ++i) v += MAGMPC_QP_E(w, k, r)[i] * xk[i];
        cu[r] += v;
    }
#else
    (void)w;
    (void)k;
    (void)xk;
    (void)cu;
#endif
}

/* The cross weight's gradient at (x_k, u_k): gu += Sᵀ x_k (xk NULL: none), gx_prev += S u_k (gx_prev NULL on stage
   0: x_0 is no variable). Returns x_kᵀ S u_k, its cost (0 without x_k). */
static MAGMPC_INLINE magmpc_real magmpc_qp_cross_cost(const magmpc_qp_costs* c, const magmpc_real* xk, const magmpc_real* u,
                                                      magmpc_real* gu, magmpc_real* gx_prev) {
#if MAGMPC_CROSS
    magmpc_real cost = MAGMPC_R(0.0);
    int i, j;
    for (i = 0; i < MAGMPC_NX; ++i) {
        magmpc_real su = MAGMPC_R(0.0);
        MAGMPC_UNROLL for (j = 0; j < MAGMPC_NU; ++j) su += c->S[i][j] * u[j];
        if (gx_prev) gx_prev[i] += su;
        if (xk) cost += xk[i] * su;
    }
    if (xk)
        for (j = 0; j < MAGMPC_NU; ++j) {
            magmpc_real sx = MAGMPC_R(0.0);
            MAGMPC_UNROLL for (i = 0; i < MAGMPC_NX; ++i) sx += c->S[i][j] * xk[i];
            gu[j] += sx;
        }
    return cost;
#else
    (void)c;
    (void)xk;
    (void)u;
    (void)gu;
    (void)gx_prev;
    return MAGMPC_R(0.0);
#endif
}

/* gx_prev += E_kᵀ y over the coupled input rows (y: stage k's NCU input-row values; gx_prev NULL: nothing). */
static MAGMPC_INLINE void magmpc_qp_cross_rows_t(const MAGMPC_WS_T* w, int k, const magmpc_real* y, magmpc_real* gx_prev) {
#if MAGMPC_CROSS
    int r, i;
    if (!gx_prev) return;
    for (r = MAGMPC_COUPLED_U_FIRST; r < MAGMPC_NCU; ++r) {
        if (y[r] == MAGMPC_R(0.0)) continue;
        MAGMPC_UNROLL for (i = 0; i < MAGMPC_NX; ++i) gx_prev[i] += MAGMPC_QP_E(w, k, r)[i] * y[r];
    }
#else
    (void)w;
    (void)k;
    (void)y;
    (void)gx_prev;
#endif
}

/* ‖(F_k row r, E_k row r)‖∞: the row's largest coefficient over both parts. */
static MAGMPC_INLINE magmpc_real magmpc_qp_input_row_norm(const MAGMPC_WS_T* w, int k, int r) {
    magmpc_real v = magmpc_norm_inf(MAGMPC_NU, w->qp.F[k][r]);
#if MAGMPC_CROSS
    if (r >= MAGMPC_COUPLED_U_FIRST) v = magmpc_max(v, magmpc_norm_inf(MAGMPC_NX, MAGMPC_QP_E(w, k, r)));
#endif
    return v;
}

#endif /* MAGMPC_QP_CROSS_H */
