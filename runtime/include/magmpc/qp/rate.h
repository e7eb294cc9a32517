/*
 * magmpc runtime: input-rate terms, once for every model. With MAGMPC_RATE = 1 the QP's state carries the input
 * in force, x'_k = (x_k, u_{k-1}) — MAGMPC_NX = MAGMPC_MODEL_NX + MAGMPC_NU — and its input is the step
 * w_k = u_k − u_{k-1}:
 *   x'_{k+1} = [A_k B_k; 0 I] x'_k + [B_k; I] w_k.
 * The stage is still the QP of magmpc/qp/problem.h: a weight on u_k becomes a state weight on x'_{k+1}, the rate
 * weight the input weight, and rows on u_k state rows of x'_{k+1} (each model places them: magmpc/unicycle.h,
 * magmpc/linear.h). A model writes its A_k, B_k through magmpc_rate_set_dynamics and reads an input of the
 * iterate through magmpc_rate_input, with the terms on or off. Included by the models' implementations, after
 * the method's.
 */
#ifndef MAGMPC_QP_RATE_H
#define MAGMPC_QP_RATE_H

#include "magmpc/qp/problem.h"

/* The model's A_k (MODEL_NX × MODEL_NX, row-major) and B_k (MODEL_NX × NU) into stage k of the QP: as they are,
   or with rate terms [A B; 0 I] and [B; I]. */
static inline void magmpc_rate_set_dynamics(MAGMPC_WS_T* w, int k, const magmpc_real* A, const magmpc_real* B) {
    enum { NXM = MAGMPC_MODEL_NX, NU = MAGMPC_NU, NQ = MAGMPC_NX };
    int i, j;
    /* block by block, no branch in the loops: the model's rows, then (rate terms) the input in force's */
    for (i = 0; i < NXM; ++i) {
        for (j = 0; j < NXM; ++j) w->qp.A[k][i][j] = A[i * NXM + j];
        for (j = 0; j < NU; ++j) w->qp.B[k][i][j] = B[i * NU + j];
#if MAGMPC_RATE
        for (j = 0; j < NU; ++j) w->qp.A[k][i][NXM + j] = B[i * NU + j];
#endif
    }
#if MAGMPC_RATE
    for (i = NXM; i < NQ; ++i) {
        for (j = 0; j < NQ; ++j) w->qp.A[k][i][j] = i == j ? MAGMPC_R(1.0) : MAGMPC_R(0.0);
        for (j = 0; j < NU; ++j) w->qp.B[k][i][j] = i - NXM == j ? MAGMPC_R(1.0) : MAGMPC_R(0.0);
    }
#endif
}

/* Input i of stage k of the iterate, in the QP's variables: an input of the QP, or with rate terms the tail of
   x'_{k+1}. */
static inline magmpc_real magmpc_rate_input(const MAGMPC_WS_T* w, int k, int i) {
#if MAGMPC_RATE
    return w->iterate.x[k][MAGMPC_MODEL_NX + i];
#else
    return w->iterate.u[k][i];
#endif
}

#endif /* MAGMPC_QP_RATE_H */
