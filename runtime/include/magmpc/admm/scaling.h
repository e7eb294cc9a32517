/*
 * magmpc runtime, ADMM: diagonal preconditioning computed on the board (MAGMPC_SCALING_ITERATIONS > 0). Ruiz
 * equilibration of the QP's KKT matrix for this solve's A_k, B_k, before the first factorisation, gives one
 * scale D_j per state and input component (the same at every stage) and, per row, E_r = 1/‖c_r ⊙ D‖∞. ADMM on
 * the scaled problem with one ρ is ADMM on this one with ρ_r = ρ·E_r² (and σ_j = σ/D_j²), so the
 * preconditioner enters as row weights on ρ, and the iterates, residuals and tolerances stay in the problem's
 * own units. σ is kept uniform: it only keeps the Riccati pivots positive. Polishing uses unweighted rows (its
 * large penalty times a large weight would cost float32 its digits).
 */
#ifndef MAGMPC_ADMM_SCALING_H
#define MAGMPC_ADMM_SCALING_H

#include "magmpc/qp/problem.h"

/* MAGMPC_SCALING_ITERATIONS (the instance's, magmpc/instance.h): Ruiz equilibration passes per solve (0: no
   preconditioning, the code folds away). The range of a scale: */
#define MAGMPC_SCALING_MIN MAGMPC_R(1e-4)
#define MAGMPC_SCALING_MAX MAGMPC_R(1e4)

/* ‖row ⊙ D‖∞ of a row of n entries. */
static magmpc_real magmpc_admm_scaled_norm(int n, const magmpc_real* row, const magmpc_real* D) {
    magmpc_real norm = MAGMPC_R(0.0);
    int j;
    for (j = 0; j < n; ++j) norm = magmpc_max(norm, MAGMPC_FABS(row[j]) * D[j]);
    return norm;
}


/* The weight E_r² = 1/‖c_r ⊙ D‖∞² of a row on ρ (1 for a zero row). */
static magmpc_real magmpc_admm_row_weight(int n, const magmpc_real* row, const magmpc_real* D) {
    const magmpc_real norm = magmpc_admm_scaled_norm(n, row, D);
    return norm > MAGMPC_R(0.0) ? MAGMPC_R(1.0) / (norm * norm) : MAGMPC_R(1.0);
}


/* The weight of input row r of stage k: its part on the inputs (F) and, for a coupled row, on x_k (E), each
   on its components' scales. */
static magmpc_real magmpc_admm_input_row_weight(const MAGMPC_WS_T* w, int k, int r) {
    magmpc_real norm = magmpc_admm_scaled_norm(MAGMPC_NU, w->qp.F[k][r], w->scaling.u);
#if MAGMPC_CROSS
    if (r >= MAGMPC_COUPLED_U_FIRST) norm = magmpc_max(norm, magmpc_admm_scaled_norm(MAGMPC_NX, MAGMPC_QP_E(w, k, r), w->scaling.x));
#endif
    return norm > MAGMPC_R(0.0) ? MAGMPC_R(1.0) / (norm * norm) : MAGMPC_R(1.0);
}


/* colnorm_j ← max(colnorm_j, |c_rj| D_j / ‖c_r ⊙ D‖∞) over the rows that constrain anything: the column norms
   of a row group once every row is equilibrated. */
static void magmpc_admm_row_columns(int rows, int n, const magmpc_real* C, const magmpc_real* lo, const magmpc_real* hi,
                                    const magmpc_real* D, magmpc_real* colnorm) {
    int r, j;
    for (r = 0; r < rows; ++r) {
        const magmpc_real norm = magmpc_admm_scaled_norm(n, C + r * n, D);
        if (magmpc_row_is_inert(lo[r], hi[r]) || !(norm > MAGMPC_R(0.0))) continue;
        for (j = 0; j < n; ++j) colnorm[j] = magmpc_max(colnorm[j], MAGMPC_FABS(C[r * n + j]) * D[j] / norm);
    }
}


/* colnorm_j ← max over i of D_i |W_ij| D_j: a cost block's column norms after scaling. */
static void magmpc_admm_cost_columns(int n, const magmpc_real* W, const magmpc_real* D, magmpc_real* colnorm) {
    int i, j;
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) colnorm[j] = magmpc_max(colnorm[j], D[i] * MAGMPC_FABS(W[i * n + j]) * D[j]);
}


/* The dynamics row i of stage k, x_{k+1,i} − A_k[i]·x_k − B_k[i]·u_k = 0, equilibrated: its entries' share of
   the column norms (x_0 is data, not a variable, at k = 0). */
static void magmpc_admm_dynamics_columns(const MAGMPC_WS_T* w, int k, int i, magmpc_real* col_x, magmpc_real* col_u) {
    const magmpc_real norm = magmpc_max(w->scaling.x[i], magmpc_max(k > 0 ? magmpc_admm_scaled_norm(MAGMPC_NX, w->qp.A[k][i], w->scaling.x) : MAGMPC_R(0.0),
                                                                  magmpc_admm_scaled_norm(MAGMPC_NU, w->qp.B[k][i], w->scaling.u)));
    int j;
    col_x[i] = magmpc_max(col_x[i], w->scaling.x[i] / norm);
    if (k > 0)
        for (j = 0; j < MAGMPC_NX; ++j) col_x[j] = magmpc_max(col_x[j], MAGMPC_FABS(w->qp.A[k][i][j]) * w->scaling.x[j] / norm);
    for (j = 0; j < MAGMPC_NU; ++j) col_u[j] = magmpc_max(col_u[j], MAGMPC_FABS(w->qp.B[k][i][j]) * w->scaling.u[j] / norm);
}


/* D_j ← D_j / √colnorm_j within [MAGMPC_SCALING_MIN, MAGMPC_SCALING_MAX]; an empty column keeps its scale. */
static void magmpc_admm_rescale(int n, const magmpc_real* colnorm, magmpc_real* D) {
    int j;
    for (j = 0; j < n; ++j)
        if (colnorm[j] > MAGMPC_R(0.0))
            D[j] = magmpc_clamp(D[j] / MAGMPC_SQRT(colnorm[j]), MAGMPC_SCALING_MIN, MAGMPC_SCALING_MAX);
}


/*
 * Ruiz equilibration (Ruiz 2001, as in OSQP) of the KKT matrix [H Cᵀ Aᵀ; C 0 0; A 0 0] of this solve, with
 * one scale per state and input component: each pass divides every column by the square root of its ∞-norm,
 * taken over all stages, the rows (constraints and dynamics) equilibrated to unit ∞-norm in between.
 * MAGMPC_SCALING_ITERATIONS passes, O(N) each; the result is w->scaling.x, w->scaling.u.
 */
static void magmpc_admm_equilibrate(MAGMPC_WS_T* w, const magmpc_qp_costs* c) {
    int pass, k, i;
    for (i = 0; i < MAGMPC_NX; ++i) w->scaling.x[i] = MAGMPC_R(1.0);
    for (i = 0; i < MAGMPC_NU; ++i) w->scaling.u[i] = MAGMPC_R(1.0);
    for (pass = 0; pass < MAGMPC_SCALING_ITERATIONS; ++pass) {
        magmpc_real col_x[MAGMPC_NX];
        magmpc_real col_u[MAGMPC_NU];
        for (i = 0; i < MAGMPC_NX; ++i) col_x[i] = MAGMPC_R(0.0);
        for (i = 0; i < MAGMPC_NU; ++i) col_u[i] = MAGMPC_R(0.0);
        magmpc_admm_cost_columns(MAGMPC_NX, &c->Q[0][0], w->scaling.x, col_x);
        magmpc_admm_cost_columns(MAGMPC_NX, &c->P[0][0], w->scaling.x, col_x);
        magmpc_admm_cost_columns(MAGMPC_NU, &c->R[0][0], w->scaling.u, col_u);
        for (k = 0; k < MAGMPC_N; ++k) {
            magmpc_admm_row_columns(MAGMPC_NCU, MAGMPC_NU, &w->qp.F[k][0][0], w->qp.lu[k], w->qp.uu[k], w->scaling.u, col_u);
            magmpc_admm_row_columns(MAGMPC_NCX, MAGMPC_NX, &w->qp.G[k][0][0], w->qp.lx[k], w->qp.ux[k], w->scaling.x, col_x);
            for (i = 0; i < MAGMPC_NX; ++i) magmpc_admm_dynamics_columns(w, k, i, col_x, col_u);
        }
        magmpc_admm_rescale(MAGMPC_NX, col_x, w->scaling.x);
        magmpc_admm_rescale(MAGMPC_NU, col_u, w->scaling.u);
    }
}

#endif /* MAGMPC_ADMM_SCALING_H */
