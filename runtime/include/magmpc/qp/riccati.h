/*
 * magmpc runtime: the stage-wise Riccati recursion of the QP's equality-constrained step (magmpc/qp/problem.h):
 * minimise ½zᵀ(H + σI + Cᵀ W C)z + linear terms subject to the dynamics, for diagonal row weights W — the
 * factorisation once per set of weights, then a backward and a forward pass per right-hand side. σ > 0 (one per
 * input and state component, so that it can follow each one's units) keeps every pivot positive definite, so
 * R = 0 (H only positive semidefinite) is fine. Nothing is precomputed
 * offline: A_k and B_k are this solve's.
 */
#ifndef MAGMPC_QP_RICCATI_H
#define MAGMPC_QP_RICCATI_H

#include "magmpc/qp/cross.h"
#include "magmpc/qp/problem.h"

/* Q̄_k = (P at the last stage, Q otherwise) + diag(σ_x) + Σ_r w_r g_r g_rᵀ over stage k's state rows (w_r their
   weights) + Σ_r w_r e_r e_rᵀ over stage k + 1's coupled input rows (x_{k+1} starts that stage, magmpc/qp/cross.h):
   the Hessian of x_{k+1} in the step's LQR problem. */
static void magmpc_riccati_stage_hessian(const MAGMPC_WS_T* w, const magmpc_qp_costs* c, const magmpc_real* sigma_x, int k,
                                      magmpc_real Qbar[MAGMPC_NX][MAGMPC_NX]) {
    const magmpc_real(*W)[MAGMPC_NX] = k == MAGMPC_N - 1 ? c->P : c->Q;
    int i, j, r;
    for (i = 0; i < MAGMPC_NX; ++i)
        MAGMPC_UNROLL for (j = 0; j < MAGMPC_NX; ++j) Qbar[i][j] = W[i][j] + (i == j ? sigma_x[i] : MAGMPC_R(0.0));
    for (r = 0; r < MAGMPC_NCX; ++r) {
        const magmpc_real weight = w->factors.weight_x[k][r];
        if (weight == MAGMPC_R(0.0)) continue;
        for (i = 0; i < MAGMPC_NX; ++i)
            MAGMPC_UNROLL for (j = 0; j < MAGMPC_NX; ++j) Qbar[i][j] += weight * w->qp.G[k][r][i] * w->qp.G[k][r][j];
    }
#if MAGMPC_CROSS
    for (r = MAGMPC_COUPLED_U_FIRST; k + 1 < MAGMPC_N && r < MAGMPC_NCU; ++r) {
        const magmpc_real weight = w->factors.weight_u[k + 1][r];
        if (weight == MAGMPC_R(0.0)) continue;
        for (i = 0; i < MAGMPC_NX; ++i)
            MAGMPC_UNROLL for (j = 0; j < MAGMPC_NX; ++j) Qbar[i][j] += weight * MAGMPC_QP_E(w, k + 1, r)[i] * MAGMPC_QP_E(w, k + 1, r)[j];
    }
#endif
}

/*
 * Riccati factorisation of the step's LQR problem for the rows' weights (factors.weight_u/x) and σ, backward
 * from S_{N-1} = Q̄_{N-1}:
 *   M_k = R + diag(σ_u) + Σ w f fᵀ + B_kᵀ S_k B_k = L_k L_kᵀ,   K_k = −M_k⁻¹ (B_kᵀ S_k A_k + N_kᵀ),
 *   S_{k-1} = Q̄_{k-1} + A_kᵀ S_k A_k + (A_kᵀ S_k B_k + N_k) K_k   (Q̄_{k-1} with stage k's coupled rows' Σ w e eᵀ),
 * with the cross term N_k = S + Σ w e fᵀ of magmpc/qp/cross.h (0 without MAGMPC_CROSS; e, f a coupled input row's
 * parts on x_k and u_k). K_0 keeps N_0: the rollout from x_0 (magmpc_riccati_solve) is the LQR minimiser.
 * Only the innermost products are unrolled (the rest runs a few times per solve). Returns 0 on a pivot that is
 * not positive.
 */
static int magmpc_riccati_factor(MAGMPC_WS_T* w, const magmpc_qp_costs* c, const magmpc_real* sigma_u, const magmpc_real* sigma_x) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU };
    magmpc_real Qbar[NX][NX];
    magmpc_real SB[NX][NU];
    magmpc_real SA[NX][NX];
#if MAGMPC_CROSS
    magmpc_real cross[NX][NU];
#endif
    int k, i, j, l, r;
    magmpc_riccati_stage_hessian(w, c, sigma_x, N - 1, w->factors.S[N - 1]);
    for (k = N - 1; k >= 0; --k) {
#if MAGMPC_CROSS
        for (i = 0; i < NX; ++i)
            MAGMPC_UNROLL for (j = 0; j < NU; ++j) cross[i][j] = c->S[i][j];
        for (r = MAGMPC_COUPLED_U_FIRST; r < NCU; ++r) {
            const magmpc_real weight = w->factors.weight_u[k][r];
            if (weight == MAGMPC_R(0.0)) continue;
            for (i = 0; i < NX; ++i)
                MAGMPC_UNROLL for (j = 0; j < NU; ++j) cross[i][j] += weight * MAGMPC_QP_E(w, k, r)[i] * w->qp.F[k][r][j];
        }
#endif
        for (i = 0; i < NX; ++i) {
            for (j = 0; j < NU; ++j) {
                magmpc_real acc = MAGMPC_R(0.0);
                MAGMPC_UNROLL for (l = 0; l < NX; ++l) acc += w->factors.S[k][i][l] * w->qp.B[k][l][j];
                SB[i][j] = acc;
            }
            for (j = 0; j < NX; ++j) {
                magmpc_real acc = MAGMPC_R(0.0);
                MAGMPC_UNROLL for (l = 0; l < NX; ++l) acc += w->factors.S[k][i][l] * w->qp.A[k][l][j];
                SA[i][j] = acc;
            }
        }
        for (i = 0; i < NU; ++i)
            for (j = 0; j < NU; ++j) {
                magmpc_real acc = c->R[i][j] + (i == j ? sigma_u[i] : MAGMPC_R(0.0));
                MAGMPC_UNROLL for (l = 0; l < NX; ++l) acc += w->qp.B[k][l][i] * SB[l][j];
                w->factors.L[k][i][j] = acc;
            }
        for (r = 0; r < NCU; ++r) {
            const magmpc_real weight = w->factors.weight_u[k][r];
            if (weight == MAGMPC_R(0.0)) continue;
            for (i = 0; i < NU; ++i)
                MAGMPC_UNROLL for (j = 0; j < NU; ++j) w->factors.L[k][i][j] += weight * w->qp.F[k][r][i] * w->qp.F[k][r][j];
        }
        if (!magmpc_cholesky(NU, &w->factors.L[k][0][0])) return 0;
        /* K = −M⁻¹ Bᵀ S A, column by column. */
        for (j = 0; j < NX; ++j) {
            magmpc_real col[NU];
            for (i = 0; i < NU; ++i) {
                magmpc_real acc = MAGMPC_R(0.0);
                MAGMPC_UNROLL for (l = 0; l < NX; ++l) acc += w->qp.B[k][l][i] * SA[l][j];
#if MAGMPC_CROSS
                acc += cross[j][i];
#endif
                col[i] = acc;
            }
            magmpc_cholesky_solve(NU, &w->factors.L[k][0][0], col);
            for (i = 0; i < NU; ++i) w->factors.K[k][i][j] = -col[i];
        }
        if (k == 0) break;
        /* SB becomes Aᵀ S B, then S_{k-1}, symmetrised. */
        {
            magmpc_real ATSB[NX][NU];
            for (i = 0; i < NX; ++i)
                for (j = 0; j < NU; ++j) {
                    magmpc_real acc = MAGMPC_R(0.0);
                    MAGMPC_UNROLL for (l = 0; l < NX; ++l) acc += w->qp.A[k][l][i] * SB[l][j];
#if MAGMPC_CROSS
                    acc += cross[i][j];
#endif
                    ATSB[i][j] = acc;
                }
            magmpc_riccati_stage_hessian(w, c, sigma_x, k - 1, Qbar);
            for (i = 0; i < NX; ++i)
                for (j = 0; j < NX; ++j) {
                    magmpc_real acc = Qbar[i][j];
                    MAGMPC_UNROLL for (l = 0; l < NX; ++l) acc += w->qp.A[k][l][i] * SA[l][j];
                    MAGMPC_UNROLL for (l = 0; l < NU; ++l) acc += ATSB[i][l] * w->factors.K[k][l][j];
                    w->factors.S[k - 1][i][j] = acc;
                }
        }
        for (i = 0; i < NX; ++i)
            for (j = 0; j < i; ++j) {
                const magmpc_real avg = MAGMPC_R(0.5) * (w->factors.S[k - 1][i][j] + w->factors.S[k - 1][j][i]);
                w->factors.S[k - 1][i][j] = avg;
                w->factors.S[k - 1][j][i] = avg;
            }
    }
    return 1;
}

/*
 * The step's LQR solve on the factors: scratch.step.d (inputs) and .s (states) hold the stage-wise linear
 * terms of the cost on entry; one backward pass turns them into the feed-forward terms and value gradients,
 * and a forward rollout gives the minimiser (scratch.step.u, .x) — from the measured x0 (from_x0 = 1: a
 * step to a new point) or from 0 (a Newton direction, whose x_0 is fixed). O(N) with stage-sized work only.
 */
static void magmpc_riccati_solve(MAGMPC_WS_T* w, int from_x0) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU };
    magmpc_real h[NU];
    magmpc_real tmp[NX];
    magmpc_real xprev[NX];
    int k, i;
    for (k = N - 1; k >= 0; --k) {
        /* s[k] is complete here: the value gradient of x_{k+1}. */
        magmpc_mtv(NX, NU, &w->qp.B[k][0][0], w->scratch.step.s[k], h);
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) {
            h[i] += w->scratch.step.d[k][i];
            w->scratch.step.d[k][i] = -h[i];
        }
        magmpc_cholesky_solve(NU, &w->factors.L[k][0][0], w->scratch.step.d[k]);
        if (k == 0) break;
        magmpc_mtv(NX, NX, &w->qp.A[k][0][0], w->scratch.step.s[k], tmp);
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->scratch.step.s[k - 1][i] += tmp[i];
        magmpc_mtv(NU, NX, &w->factors.K[k][0][0], h, tmp);
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->scratch.step.s[k - 1][i] += tmp[i];
    }
    MAGMPC_UNROLL for (i = 0; i < NX; ++i) xprev[i] = from_x0 ? w->qp.x0[i] : MAGMPC_R(0.0);
    for (k = 0; k < N; ++k) {
        magmpc_mv(NU, NX, &w->factors.K[k][0][0], xprev, w->scratch.step.u[k]);
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) w->scratch.step.u[k][i] += w->scratch.step.d[k][i];
        magmpc_mv(NX, NX, &w->qp.A[k][0][0], xprev, w->scratch.step.x[k]);
        magmpc_mv(NX, NU, &w->qp.B[k][0][0], w->scratch.step.u[k], tmp);
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) {
            w->scratch.step.x[k][i] += tmp[i];
            xprev[i] = w->scratch.step.x[k][i];
        }
    }
}

/*
 * One step of iterative refinement of the LQR solve above, for the same factors and σ: `rhs_u`, `rhs_x` hold the
 * linear terms the solve started from, scratch.step.u/.x its solution on entry and the refined one on return;
 * `keep_u`, `keep_x` (N·NU, N·NX) are scratch. The residual is the reduced gradient of the step's LQR cost at the
 * solution (matrix-vector products only, so it keeps the digits the factorisation's subtractions lose when the
 * row weights span many decades); the correction is the LQR solve of that residual.
 */
static inline void magmpc_riccati_refine(MAGMPC_WS_T* w, const magmpc_qp_costs* c, const magmpc_real* sigma_u,
                                         const magmpc_real* sigma_x, const magmpc_real* rhs_u,
                                  const magmpc_real* rhs_x, magmpc_real* keep_u, magmpc_real* keep_x) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    magmpc_real lambda[NX], tmp[NX], gx[NX], bl[NU];
#if MAGMPC_CROSS
    magmpc_real yu[NCU];
#endif
    int k, i, r;
#if MAGMPC_CROSS
    /* (gcc cannot see that the backward pass writes these before it reads them) */
    for (r = 0; r < NCU; ++r) yu[r] = MAGMPC_R(0.0);
    for (i = 0; i < NX; ++i) lambda[i] = MAGMPC_R(0.0);
#endif
    for (k = 0; k < N; ++k) {
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) keep_u[k * NU + i] = w->scratch.step.u[k][i];
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) keep_x[k * NX + i] = w->scratch.step.x[k][i];
    }
    /* Backward: λ_k = Q̄_k Δx_k + rhs_x + A_{k+1}ᵀλ_{k+1}; the inputs' residual M Δu + rhs_u + B_kᵀλ into step.d. */
    for (k = N - 1; k >= 0; --k) {
        const magmpc_real* x = &keep_x[k * NX];
        const magmpc_real* u = &keep_u[k * NU];
        magmpc_mv(NX, NX, k == N - 1 ? &c->P[0][0] : &c->Q[0][0], x, gx);
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) gx[i] += sigma_x[i] * x[i] + rhs_x[k * NX + i];
        for (r = 0; r < NCX; ++r) {
            const magmpc_real weight = w->factors.weight_x[k][r];
            magmpc_real v = MAGMPC_R(0.0);
            if (weight == MAGMPC_R(0.0)) continue;
            MAGMPC_UNROLL for (i = 0; i < NX; ++i) v += w->qp.G[k][r][i] * x[i];
            MAGMPC_UNROLL for (i = 0; i < NX; ++i) gx[i] += weight * v * w->qp.G[k][r][i];
        }
#if MAGMPC_CROSS
        /* x_{k+1} starts stage k + 1: its cross weight's and coupled rows' part (yu from that stage, below) */
        if (k < N - 1) {
            (void)magmpc_qp_cross_cost(c, 0, &keep_u[(k + 1) * NU], bl, gx);
            magmpc_qp_cross_rows_t(w, k + 1, yu, gx);
        }
#endif
        if (k == N - 1) {
            MAGMPC_UNROLL for (i = 0; i < NX; ++i) lambda[i] = gx[i];
        } else {
            magmpc_mtv(NX, NX, &w->qp.A[k + 1][0][0], lambda, tmp);
            MAGMPC_UNROLL for (i = 0; i < NX; ++i) lambda[i] = gx[i] + tmp[i];
        }
        magmpc_mv(NU, NU, &c->R[0][0], u, w->scratch.step.d[k]);
        magmpc_mtv(NX, NU, &w->qp.B[k][0][0], lambda, bl);
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) w->scratch.step.d[k][i] += sigma_u[i] * u[i] + rhs_u[k * NU + i] + bl[i];
#if MAGMPC_CROSS
        {
            /* the step is a direction: x_0's part is 0 */
            const magmpc_real* xk = k > 0 ? &keep_x[(k - 1) * NX] : 0;
            (void)magmpc_qp_cross_cost(c, xk, u, w->scratch.step.d[k], 0);
            for (r = 0; r < NCU; ++r) yu[r] = MAGMPC_R(0.0);
            for (r = 0; r < NCU; ++r) {
                MAGMPC_UNROLL for (i = 0; i < NU; ++i) yu[r] += w->qp.F[k][r][i] * u[i];
            }
            magmpc_qp_cross_rows(w, k, xk, yu);
            for (r = 0; r < NCU; ++r) {
                yu[r] *= w->factors.weight_u[k][r];
                MAGMPC_UNROLL for (i = 0; i < NU; ++i) w->scratch.step.d[k][i] += yu[r] * w->qp.F[k][r][i];
            }
        }
#else
        for (r = 0; r < NCU; ++r) {
            const magmpc_real weight = w->factors.weight_u[k][r];
            magmpc_real v = MAGMPC_R(0.0);
            if (weight == MAGMPC_R(0.0)) continue;
            MAGMPC_UNROLL for (i = 0; i < NU; ++i) v += w->qp.F[k][r][i] * u[i];
            MAGMPC_UNROLL for (i = 0; i < NU; ++i) w->scratch.step.d[k][i] += weight * v * w->qp.F[k][r][i];
        }
#endif
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->scratch.step.s[k][i] = MAGMPC_R(0.0);
    }
    magmpc_riccati_solve(w, 0);
    for (k = 0; k < N; ++k) {
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) w->scratch.step.u[k][i] += keep_u[k * NU + i];
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->scratch.step.x[k][i] += keep_x[k * NX + i];
    }
}

#endif /* MAGMPC_QP_RICCATI_H */
