/*
 * magmpc runtime: the MPC QP solver, an operator-splitting (ADMM) primal-dual first-order method whose
 * equality-constrained step is a stage-wise Riccati recursion, factored on the board once per solve.
 *
 * The QP, in the stage-wise form every model (unicycle, ltv, lti) is brought to:
 *
 *   minimise  ½ Σ_k ( x_{k+1}ᵀ Q_k x_{k+1} + u_kᵀ R u_k )         (Q_k = Q, Q_{N-1} = P; R may be 0)
 *   s.t.      x_{k+1} = A_k x_k + B_k u_k,   x_0 given               (k = 0 … N-1)
 *             lu_k ≤ F_k u_k ≤ uu_k                                 (input rows, NCU per stage)
 *             lx_k ≤ G_k x_{k+1} ≤ ux_k                             (state rows, NCX per stage)
 *
 * Iteration (OSQP's splitting, Stellato et al. 2020, with the dynamics kept as hard equalities):
 *   z̃ = argmin ½zᵀHz + σ/2‖z − z‖² + Σ_i ρ_i/2 (c_iᵀz − v_i + y_i/ρ_i)²   s.t. dynamics   (Riccati)
 *   z ← αz̃ + (1−α)z,  v ← Π(αCz̃ + (1−α)v + y/ρ),  y ← y + ρ(αCz̃ + (1−α)v_old − v)
 * σ > 0 makes every Riccati pivot positive definite, so R = 0 (H only positive semidefinite) is fine.
 * Soft rows replace the projection Π by the proximal map of the exact penalty w·dist(·, [l, u]).
 * An ellipsoidal terminal set x̃_Nᵀ P x̃_N ≤ α enters as MAGMPC_ELLIPSOID_COUNT state rows of the last stage,
 * g_i = the rows of a square root of P, whose v is projected onto the ball ‖v‖ ≤ √α as a group (P = GᵀG).
 * Their bounds are ±√α: every row-wise test (residuals, certificate) then sees the box around the ball, a
 * valid relaxation of it.
 * Rows with no finite bound get ρ_i = 0 and are skipped; equality rows get ρ_i = 1e3·ρ.
 *
 * Diagonal preconditioning (MAGMPC_SCALING_ITERATIONS > 0): Ruiz equilibration of the QP's KKT matrix for
 * this solve's A_k, B_k, computed on the board before the first factorisation. It gives one scale D_j per
 * state and input component (the same at every stage) and, per row, E_r = 1/‖c_r ⊙ D‖∞. ADMM on the scaled
 * problem with one ρ is ADMM on this one with ρ_r = ρ·E_r² (and σ_j = σ/D_j²), so the preconditioner enters
 * as row weights on ρ and the iterates, residuals and tolerances stay in the problem's own units. σ is kept
 * uniform: it only keeps the Riccati pivots positive. Polishing uses unweighted rows (its large penalty
 * times a large weight would cost float32 its digits).
 *
 * Instantiation (only the generated .c includes this file): before including it define MAGMPC_REAL_IS_FLOAT, MAGMPC_N, MAGMPC_NX, MAGMPC_NU,
 * MAGMPC_NCU, MAGMPC_NCX and the type names MAGMPC_WS_T (a struct holding MAGMPC_ADMM_FIELDS),
 * MAGMPC_SETTINGS_T and MAGMPC_INFO_T (the generated settings and info structs, whose field names this
 * file uses). All functions are static: each generated solver gets its own copy, sized at compile time.
 */
#ifndef MAGMPC_MPC_ADMM_IMPL_H
#define MAGMPC_MPC_ADMM_IMPL_H

#include "magmpc/real.h"

#include "magmpc/mpc_layout.h"

/* Ratio of the ρ of an equality row to that of an inequality row (as OSQP). */
#define MAGMPC_RHO_EQUALITY_SCALE MAGMPC_R(1e3)
/* Adaptive ρ: refactorise only when the suggested ρ differs by more than this factor. */
#define MAGMPC_RHO_ADAPT_FACTOR MAGMPC_R(5.0)
#define MAGMPC_RHO_MIN MAGMPC_R(1e-6)
#define MAGMPC_RHO_MAX MAGMPC_R(1e6)
/* Normalised infeasibility-certificate tolerance. */
#define MAGMPC_INFEASIBILITY_TOL MAGMPC_R(1e-5)
/* Polishing: penalty on the active rows and method-of-multipliers steps (float32 keeps the penalty lower:
   its Riccati pivots lose digits as the penalty grows). */
#if MAGMPC_REAL_IS_FLOAT
#define MAGMPC_POLISH_RHO MAGMPC_R(1e4)
/* A rejected float32 polish is tried once more at this lower penalty: its Riccati steps keep more digits when
   the weights are small (R = 1e-2 next to 1e4 leaves float32 little), at the price of slower multiplier steps.
   Measured on the linear double-integrator example: 14 → 4 of 200 cross-check failures; at 1e2 alone the
   unicycle's obstacle-on-reference cases lose accuracy instead. */
#define MAGMPC_POLISH_RHO_RETRY MAGMPC_R(1e2)
#define MAGMPC_POLISH_ACCEPT_SCALE MAGMPC_R(0.1)
#else
#define MAGMPC_POLISH_ACCEPT_SCALE MAGMPC_R(1e-3)
#define MAGMPC_POLISH_RHO MAGMPC_R(1e6)
#endif
#define MAGMPC_POLISH_ITERATIONS 8
/* Polishing rounds at most (each a factorisation and multiplier steps): the first on the guessed active set,
   the others after correcting it (wrong-sign multipliers released, violated rows fixed) or re-linearising an
   active ellipsoid's tangent plane. */
#define MAGMPC_POLISH_ROUNDS 3
/* Before convergence, polishing is tried once at MAGMPC_FIRST_POLISH (the generator's solver.polish_after; the
   active set is often right after a few iterations; 0: no such try), then from MAGMPC_EARLY_POLISH_START on, at
   twice the iteration of each rejected try, whenever the residuals are within MAGMPC_EARLY_POLISH_SCALE of the
   tolerance. */
#ifndef MAGMPC_FIRST_POLISH
#define MAGMPC_FIRST_POLISH 3
#endif
#ifndef MAGMPC_EARLY_POLISH_START
#define MAGMPC_EARLY_POLISH_START 50
#endif
#ifndef MAGMPC_EARLY_POLISH_SCALE
#define MAGMPC_EARLY_POLISH_SCALE MAGMPC_R(100.0)
#endif
/* A rejected polish tightens the ADMM tolerance tenfold, down to this fraction of the settings' one. */
#define MAGMPC_TIGHTEST_TOLERANCE_SCALE MAGMPC_R(1e-3)

/* Ruiz equilibration passes per solve (0: no preconditioning, the code folds away) and the range of a scale. */
#ifndef MAGMPC_SCALING_ITERATIONS
#define MAGMPC_SCALING_ITERATIONS 0
#endif
#define MAGMPC_SCALING_MIN MAGMPC_R(1e-4)
#define MAGMPC_SCALING_MAX MAGMPC_R(1e4)

/* 0 when no row has a soft weight: the soft rows' polishing tests fold away (the generator knows). */
#ifndef MAGMPC_SOFT_ROWS
#define MAGMPC_SOFT_ROWS 1
#endif

/* The ellipsoid rows: MAGMPC_ELLIPSOID_FIRST .. + MAGMPC_ELLIPSOID_COUNT − 1 of the last stage's state rows. */
#ifndef MAGMPC_ELLIPSOID_COUNT
#define MAGMPC_ELLIPSOID_COUNT 0
#define MAGMPC_ELLIPSOID_FIRST 0
#endif

#if !defined(MAGMPC_N) || !defined(MAGMPC_NX) || !defined(MAGMPC_NU) || !defined(MAGMPC_NCU) || \
    !defined(MAGMPC_NCX) || !defined(MAGMPC_WS_T) || !defined(MAGMPC_SETTINGS_T) || !defined(MAGMPC_INFO_T)
#error "magmpc/mpc_admm.h: define the sizes and type names before including it (see the header comment)"
#endif

/* Cost matrices, constant for a generated solver (they live in flash). */
typedef struct magmpc_admm_costs {
    magmpc_real Q[MAGMPC_NX][MAGMPC_NX];
    magmpc_real P[MAGMPC_NX][MAGMPC_NX];
    magmpc_real R[MAGMPC_NU][MAGMPC_NU];
    magmpc_real soft_u[MAGMPC_NCU]; /* exact-penalty weight of each input row, 0 = hard */
    magmpc_real soft_x[MAGMPC_NCX]; /* the same for each state row */
    magmpc_real ellipsoid_radius;   /* √α of the terminal ellipsoid (unused without one) */
} magmpc_admm_costs;

/* 1 for the rows of stage k handled as the ellipsoid group. */
static int magmpc_admm_is_ellipsoid_row(int k, int r) {
    return MAGMPC_ELLIPSOID_COUNT > 0 && k == MAGMPC_N - 1 && r >= MAGMPC_ELLIPSOID_FIRST &&
           r < MAGMPC_ELLIPSOID_FIRST + MAGMPC_ELLIPSOID_COUNT;
}

/* v ← the point of the ball ‖·‖ ≤ radius nearest to t, and y ← ρ(t − v) unless y is NULL. t, v, y have
   MAGMPC_ELLIPSOID_COUNT entries; ρ is the same for every row of the group. */
static void magmpc_admm_ball_update(const magmpc_real* t, magmpc_real radius, magmpc_real rho, magmpc_real* v,
                                    magmpc_real* y) {
    magmpc_real norm2 = MAGMPC_R(0.0);
    magmpc_real scale = MAGMPC_R(1.0);
    int i;
    for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i) norm2 += t[i] * t[i];
    if (norm2 > radius * radius) scale = radius / MAGMPC_SQRT(norm2);
    for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i) {
        v[i] = scale * t[i];
        if (y) y[i] = rho * (t[i] - v[i]);
    }
}

static int magmpc_admm_row_is_inert(magmpc_real lo, magmpc_real hi) {
    return lo <= -MAGMPC_INFINITY_BOUND && hi >= MAGMPC_INFINITY_BOUND;
}

static magmpc_real magmpc_admm_row_rho(magmpc_real rho, magmpc_real lo, magmpc_real hi) {
    if (magmpc_admm_row_is_inert(lo, hi)) return MAGMPC_R(0.0);
    return lo == hi ? MAGMPC_RHO_EQUALITY_SCALE * rho : rho;
}

/* out = Mᵀ v for an r×c row-major matrix M (r rows of length c). */
static inline void magmpc_admm_mtv(int r, int c, const magmpc_real* M, const magmpc_real* v, magmpc_real* out) {
    int i, j;
    MAGMPC_UNROLL for (j = 0; j < c; ++j) out[j] = MAGMPC_R(0.0);
    MAGMPC_UNROLL for (i = 0; i < r; ++i)
        MAGMPC_UNROLL for (j = 0; j < c; ++j) out[j] += M[i * c + j] * v[i];
}

/* out = M v. */
static inline void magmpc_admm_mv(int r, int c, const magmpc_real* M, const magmpc_real* v, magmpc_real* out) {
    int i, j;
    MAGMPC_UNROLL for (i = 0; i < r; ++i) {
        magmpc_real acc = MAGMPC_R(0.0);
        MAGMPC_UNROLL for (j = 0; j < c; ++j) acc += M[i * c + j] * v[j];
        out[i] = acc;
    }
}

/* The row values of stage k at the iterate: cu = F_k u_k, cx = G_k x_{k+1}. */
static inline void magmpc_admm_row_values(const MAGMPC_WS_T* w, int k, magmpc_real* cu, magmpc_real* cx) {
    magmpc_admm_mv(MAGMPC_NCU, MAGMPC_NU, &w->F[k][0][0], w->u[k], cu);
    magmpc_admm_mv(MAGMPC_NCX, MAGMPC_NX, &w->G[k][0][0], w->x[k], cx);
}

/* In-place Cholesky of an n×n SPD matrix (lower factor). Returns 0 on a non-positive pivot. */
static int magmpc_admm_cholesky(int n, magmpc_real* M) {
    int i, j, k;
    MAGMPC_UNROLL for (j = 0; j < n; ++j) {
        magmpc_real diag = M[j * n + j];
        for (k = 0; k < j; ++k) diag -= M[j * n + k] * M[j * n + k];
        if (!(diag > MAGMPC_R(0.0))) return 0;
        diag = MAGMPC_SQRT(diag);
        M[j * n + j] = diag;
        MAGMPC_UNROLL for (i = j + 1; i < n; ++i) {
            magmpc_real v = M[i * n + j];
            for (k = 0; k < j; ++k) v -= M[i * n + k] * M[j * n + k];
            M[i * n + j] = v / diag;
        }
        MAGMPC_UNROLL for (i = 0; i < j; ++i) M[i * n + j] = MAGMPC_R(0.0);
    }
    return 1;
}

/* b ← (L Lᵀ)⁻¹ b. */
static inline void magmpc_admm_cholesky_solve(int n, const magmpc_real* L, magmpc_real* b) {
    int i, k;
    MAGMPC_UNROLL for (i = 0; i < n; ++i) {
        MAGMPC_UNROLL for (k = 0; k < i; ++k) b[i] -= L[i * n + k] * b[k];
        b[i] /= L[i * n + i];
    }
    MAGMPC_UNROLL for (i = n - 1; i >= 0; --i) {
        MAGMPC_UNROLL for (k = i + 1; k < n; ++k) b[i] -= L[k * n + i] * b[k];
        b[i] /= L[i * n + i];
    }
}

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

/* colnorm_j ← max(colnorm_j, |c_rj| D_j / ‖c_r ⊙ D‖∞) over the rows that constrain anything: the column norms
   of a row group once every row is equilibrated. */
static void magmpc_admm_row_columns(int rows, int n, const magmpc_real* C, const magmpc_real* lo, const magmpc_real* hi,
                                    const magmpc_real* D, magmpc_real* colnorm) {
    int r, j;
    for (r = 0; r < rows; ++r) {
        const magmpc_real norm = magmpc_admm_scaled_norm(n, C + r * n, D);
        if (magmpc_admm_row_is_inert(lo[r], hi[r]) || !(norm > MAGMPC_R(0.0))) continue;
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
    const magmpc_real norm = magmpc_max(w->scale_x[i], magmpc_max(k > 0 ? magmpc_admm_scaled_norm(MAGMPC_NX, w->A[k][i], w->scale_x) : MAGMPC_R(0.0),
                                                                  magmpc_admm_scaled_norm(MAGMPC_NU, w->B[k][i], w->scale_u)));
    int j;
    col_x[i] = magmpc_max(col_x[i], w->scale_x[i] / norm);
    if (k > 0)
        for (j = 0; j < MAGMPC_NX; ++j) col_x[j] = magmpc_max(col_x[j], MAGMPC_FABS(w->A[k][i][j]) * w->scale_x[j] / norm);
    for (j = 0; j < MAGMPC_NU; ++j) col_u[j] = magmpc_max(col_u[j], MAGMPC_FABS(w->B[k][i][j]) * w->scale_u[j] / norm);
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
 * MAGMPC_SCALING_ITERATIONS passes, O(N) each; the result is w->scale_x, w->scale_u.
 */
static void magmpc_admm_equilibrate(MAGMPC_WS_T* w, const magmpc_admm_costs* c) {
    int pass, k, i;
    for (i = 0; i < MAGMPC_NX; ++i) w->scale_x[i] = MAGMPC_R(1.0);
    for (i = 0; i < MAGMPC_NU; ++i) w->scale_u[i] = MAGMPC_R(1.0);
    for (pass = 0; pass < MAGMPC_SCALING_ITERATIONS; ++pass) {
        magmpc_real col_x[MAGMPC_NX];
        magmpc_real col_u[MAGMPC_NU];
        for (i = 0; i < MAGMPC_NX; ++i) col_x[i] = MAGMPC_R(0.0);
        for (i = 0; i < MAGMPC_NU; ++i) col_u[i] = MAGMPC_R(0.0);
        magmpc_admm_cost_columns(MAGMPC_NX, &c->Q[0][0], w->scale_x, col_x);
        magmpc_admm_cost_columns(MAGMPC_NX, &c->P[0][0], w->scale_x, col_x);
        magmpc_admm_cost_columns(MAGMPC_NU, &c->R[0][0], w->scale_u, col_u);
        for (k = 0; k < MAGMPC_N; ++k) {
            magmpc_admm_row_columns(MAGMPC_NCU, MAGMPC_NU, &w->F[k][0][0], w->lu[k], w->uu[k], w->scale_u, col_u);
            magmpc_admm_row_columns(MAGMPC_NCX, MAGMPC_NX, &w->G[k][0][0], w->lx[k], w->ux[k], w->scale_x, col_x);
            for (i = 0; i < MAGMPC_NX; ++i) magmpc_admm_dynamics_columns(w, k, i, col_x, col_u);
        }
        magmpc_admm_rescale(MAGMPC_NX, col_x, w->scale_x);
        magmpc_admm_rescale(MAGMPC_NU, col_u, w->scale_u);
    }
}

/* ρ_r of every row of stage k for the current ρ and bounds; `weighted` applies the preconditioner's E_r²
   (the ellipsoid group shares its smallest: the ball projection needs one ρ). */
static void magmpc_admm_stage_rho(MAGMPC_WS_T* w, int k, int weighted) {
    int r;
    for (r = 0; r < MAGMPC_NCU; ++r) w->rhou[k][r] = magmpc_admm_row_rho(w->rho, w->lu[k][r], w->uu[k][r]);
    for (r = 0; r < MAGMPC_NCX; ++r) w->rhox[k][r] = magmpc_admm_row_rho(w->rho, w->lx[k][r], w->ux[k][r]);
    if (MAGMPC_SCALING_ITERATIONS == 0 || !weighted) return;
    {
        magmpc_real group = MAGMPC_INFINITY_BOUND;
        for (r = 0; r < MAGMPC_NCU; ++r) w->rhou[k][r] *= magmpc_admm_row_weight(MAGMPC_NU, w->F[k][r], w->scale_u);
        for (r = 0; r < MAGMPC_NCX; ++r) {
            const magmpc_real weight = magmpc_admm_row_weight(MAGMPC_NX, w->G[k][r], w->scale_x);
            if (magmpc_admm_is_ellipsoid_row(k, r)) group = magmpc_min(group, weight);
            else w->rhox[k][r] *= weight;
        }
        for (r = 0; r < MAGMPC_NCX; ++r)
            if (magmpc_admm_is_ellipsoid_row(k, r)) w->rhox[k][r] *= group;
    }
}

/* Q̄_k = (P at the last stage, Q otherwise) + σI + Σ_r ρ_r g_r g_rᵀ over stage k's state rows: the Hessian of
   x_{k+1} in the step's LQR problem. */
static void magmpc_admm_stage_hessian(const MAGMPC_WS_T* w, const magmpc_admm_costs* c, magmpc_real sigma, int k,
                                      magmpc_real Qbar[MAGMPC_NX][MAGMPC_NX]) {
    const magmpc_real(*W)[MAGMPC_NX] = k == MAGMPC_N - 1 ? c->P : c->Q;
    int i, j, r;
    for (i = 0; i < MAGMPC_NX; ++i)
        MAGMPC_UNROLL for (j = 0; j < MAGMPC_NX; ++j) Qbar[i][j] = W[i][j] + (i == j ? sigma : MAGMPC_R(0.0));
    for (r = 0; r < MAGMPC_NCX; ++r) {
        const magmpc_real rho = w->rhox[k][r];
        if (rho == MAGMPC_R(0.0)) continue;
        for (i = 0; i < MAGMPC_NX; ++i)
            MAGMPC_UNROLL for (j = 0; j < MAGMPC_NX; ++j) Qbar[i][j] += rho * w->G[k][r][i] * w->G[k][r][j];
    }
}

/*
 * Riccati factorisation of the step's LQR problem for the current ρ and σ, backward from S_{N-1} = Q̄_{N-1}:
 *   M_k = R + σI + Σ ρ f fᵀ + B_kᵀ S_k B_k = L_k L_kᵀ,   K_k = −M_k⁻¹ B_kᵀ S_k A_k,
 *   S_{k-1} = Q̄_{k-1} + A_kᵀ S_k A_k + (A_kᵀ S_k B_k) K_k.
 * Only the innermost products are unrolled (the rest runs 2–3 times per solve). `weighted`: the rows' ρ carry the
 * preconditioner's weights (not while polishing). Returns 0 on failure.
 */
static int magmpc_admm_factor(MAGMPC_WS_T* w, const magmpc_admm_costs* c, magmpc_real sigma, int weighted) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU };
    magmpc_real Qbar[NX][NX];
    magmpc_real SB[NX][NU];
    magmpc_real SA[NX][NX];
    int k, i, j, l, r;
    for (k = 0; k < N; ++k) magmpc_admm_stage_rho(w, k, weighted);
    magmpc_admm_stage_hessian(w, c, sigma, N - 1, w->S[N - 1]);
    for (k = N - 1; k >= 0; --k) {
        for (i = 0; i < NX; ++i) {
            for (j = 0; j < NU; ++j) {
                magmpc_real acc = MAGMPC_R(0.0);
                MAGMPC_UNROLL for (l = 0; l < NX; ++l) acc += w->S[k][i][l] * w->B[k][l][j];
                SB[i][j] = acc;
            }
            for (j = 0; j < NX; ++j) {
                magmpc_real acc = MAGMPC_R(0.0);
                MAGMPC_UNROLL for (l = 0; l < NX; ++l) acc += w->S[k][i][l] * w->A[k][l][j];
                SA[i][j] = acc;
            }
        }
        for (i = 0; i < NU; ++i)
            for (j = 0; j < NU; ++j) {
                magmpc_real acc = c->R[i][j] + (i == j ? sigma : MAGMPC_R(0.0));
                MAGMPC_UNROLL for (l = 0; l < NX; ++l) acc += w->B[k][l][i] * SB[l][j];
                w->L[k][i][j] = acc;
            }
        for (r = 0; r < NCU; ++r) {
            const magmpc_real rho = w->rhou[k][r];
            if (rho == MAGMPC_R(0.0)) continue;
            for (i = 0; i < NU; ++i)
                MAGMPC_UNROLL for (j = 0; j < NU; ++j) w->L[k][i][j] += rho * w->F[k][r][i] * w->F[k][r][j];
        }
        if (!magmpc_admm_cholesky(NU, &w->L[k][0][0])) return 0;
        /* K = −M⁻¹ Bᵀ S A, column by column. */
        for (j = 0; j < NX; ++j) {
            magmpc_real col[NU];
            for (i = 0; i < NU; ++i) {
                magmpc_real acc = MAGMPC_R(0.0);
                MAGMPC_UNROLL for (l = 0; l < NX; ++l) acc += w->B[k][l][i] * SA[l][j];
                col[i] = acc;
            }
            magmpc_admm_cholesky_solve(NU, &w->L[k][0][0], col);
            for (i = 0; i < NU; ++i) w->K[k][i][j] = -col[i];
        }
        if (k == 0) break;
        /* SB becomes Aᵀ S B, then S_{k-1}, symmetrised. */
        {
            magmpc_real ATSB[NX][NU];
            for (i = 0; i < NX; ++i)
                for (j = 0; j < NU; ++j) {
                    magmpc_real acc = MAGMPC_R(0.0);
                    MAGMPC_UNROLL for (l = 0; l < NX; ++l) acc += w->A[k][l][i] * SB[l][j];
                    ATSB[i][j] = acc;
                }
            magmpc_admm_stage_hessian(w, c, sigma, k - 1, Qbar);
            for (i = 0; i < NX; ++i)
                for (j = 0; j < NX; ++j) {
                    magmpc_real acc = Qbar[i][j];
                    MAGMPC_UNROLL for (l = 0; l < NX; ++l) acc += w->A[k][l][i] * SA[l][j];
                    MAGMPC_UNROLL for (l = 0; l < NU; ++l) acc += ATSB[i][l] * w->K[k][l][j];
                    w->S[k - 1][i][j] = acc;
                }
        }
        for (i = 0; i < NX; ++i)
            for (j = 0; j < i; ++j) {
                const magmpc_real avg = MAGMPC_R(0.5) * (w->S[k - 1][i][j] + w->S[k - 1][j][i]);
                w->S[k - 1][i][j] = avg;
                w->S[k - 1][j][i] = avg;
            }
    }
    return 1;
}

/* Linear terms of stage k's step: ru = −σu_k + Fᵀ(y − ρv), qx = −σx_{k+1} + Gᵀ(y − ρv). Inert rows (ρ = 0)
   skip unless they carry a fixed multiplier (a violated soft row while polishing: its y = ±weight). */
static void magmpc_admm_linear_terms(const MAGMPC_WS_T* w, magmpc_real sigma, int k, magmpc_real* ru,
                                     magmpc_real* qx) {
    int i, r;
    MAGMPC_UNROLL for (i = 0; i < MAGMPC_NU; ++i) ru[i] = -sigma * w->u[k][i];
    MAGMPC_UNROLL for (i = 0; i < MAGMPC_NX; ++i) qx[i] = -sigma * w->x[k][i];
    MAGMPC_UNROLL for (r = 0; r < MAGMPC_NCU; ++r) {
        const magmpc_real rho = w->rhou[k][r];
        if (rho == MAGMPC_R(0.0) && (!MAGMPC_SOFT_ROWS || w->yu[k][r] == MAGMPC_R(0.0))) continue;
        MAGMPC_UNROLL for (i = 0; i < MAGMPC_NU; ++i) ru[i] += w->F[k][r][i] * (w->yu[k][r] - rho * w->vu[k][r]);
    }
    MAGMPC_UNROLL for (r = 0; r < MAGMPC_NCX; ++r) {
        const magmpc_real rho = w->rhox[k][r];
        if (rho == MAGMPC_R(0.0) && (!MAGMPC_SOFT_ROWS || w->yx[k][r] == MAGMPC_R(0.0))) continue;
        MAGMPC_UNROLL for (i = 0; i < MAGMPC_NX; ++i) qx[i] += w->G[k][r][i] * (w->yx[k][r] - rho * w->vx[k][r]);
    }
}

/*
 * The equality-constrained step: the linear terms go into d (inputs) and s (states) first, then one
 * backward pass turns them into the feed-forward terms and value gradients, and a forward rollout from x0
 * gives (ut, xt). O(N) with stage-sized work only.
 */
static void magmpc_admm_step(MAGMPC_WS_T* w, magmpc_real sigma) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU };
    magmpc_real h[NU];
    magmpc_real tmp[NX];
    magmpc_real xprev[NX];
    int k, i;
    for (k = 0; k < N; ++k) magmpc_admm_linear_terms(w, sigma, k, w->d[k], w->s[k]);
    for (k = N - 1; k >= 0; --k) {
        /* s[k] is complete here: the value gradient of x_{k+1}. */
        magmpc_admm_mtv(NX, NU, &w->B[k][0][0], w->s[k], h);
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) {
            h[i] += w->d[k][i];
            w->d[k][i] = -h[i];
        }
        magmpc_admm_cholesky_solve(NU, &w->L[k][0][0], w->d[k]);
        if (k == 0) break;
        magmpc_admm_mtv(NX, NX, &w->A[k][0][0], w->s[k], tmp);
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->s[k - 1][i] += tmp[i];
        magmpc_admm_mtv(NU, NX, &w->K[k][0][0], h, tmp);
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->s[k - 1][i] += tmp[i];
    }
    MAGMPC_UNROLL for (i = 0; i < NX; ++i) xprev[i] = w->x0[i];
    for (k = 0; k < N; ++k) {
        magmpc_admm_mv(NU, NX, &w->K[k][0][0], xprev, w->ut[k]);
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) w->ut[k][i] += w->d[k][i];
        magmpc_admm_mv(NX, NX, &w->A[k][0][0], xprev, w->xt[k]);
        magmpc_admm_mv(NX, NU, &w->B[k][0][0], w->ut[k], tmp);
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) {
            w->xt[k][i] += tmp[i];
            xprev[i] = w->xt[k][i];
        }
    }
}

/*
 * One row of the splitting update. t = (relaxed row value) + y/ρ is projected onto [lo, hi], or for a soft
 * row (weight > 0) moved by the proximal map of weight·dist(·, [lo, hi]); then y = ρ(t − v).
 */
static void magmpc_admm_update_row(magmpc_real relaxed, magmpc_real lo, magmpc_real hi, magmpc_real rho,
                                   magmpc_real weight, magmpc_real* v, magmpc_real* y) {
    const magmpc_real t = relaxed + *y / rho;
    magmpc_real p = magmpc_clamp(t, lo, hi);
    if (weight > MAGMPC_R(0.0)) {
        const magmpc_real reach = weight / rho;
        if (t - p > reach) p = t - reach;
        else if (p - t > reach) p = t + reach;
    }
    *v = p;
    *y = rho * (t - p);
}

/* The splitting/dual update of the ellipsoid group (last stage), cx = G x̃_N; gap grows to max |cx − v|. */
static void magmpc_admm_update_ellipsoid(MAGMPC_WS_T* w, const magmpc_admm_costs* c, const magmpc_real* cx,
                                         magmpc_real alpha, magmpc_real* gap) {
    enum { E0 = MAGMPC_ELLIPSOID_FIRST, NE = MAGMPC_ELLIPSOID_COUNT > 0 ? MAGMPC_ELLIPSOID_COUNT : 1 };
    const int k = MAGMPC_N - 1;
    const magmpc_real rho = w->rhox[k][E0];
    magmpc_real t[NE];
    int i;
    if (rho == MAGMPC_R(0.0)) return;
    for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i)
        t[i] = alpha * cx[E0 + i] + (MAGMPC_R(1.0) - alpha) * w->vx[k][E0 + i] + w->yx[k][E0 + i] / rho;
    magmpc_admm_ball_update(t, c->ellipsoid_radius, rho, &w->vx[k][E0], &w->yx[k][E0]);
    for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i) *gap = magmpc_max(*gap, MAGMPC_FABS(cx[E0 + i] - w->vx[k][E0 + i]));
}

/* z ← αz̃ + (1−α)z and the splitting/dual update of every row. Returns max |Cz̃ − v| over the rows. */
static magmpc_real magmpc_admm_update(MAGMPC_WS_T* w, const magmpc_admm_costs* c, magmpc_real alpha) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    const magmpc_real beta = MAGMPC_R(1.0) - alpha;
    magmpc_real cu[NCU];
    magmpc_real cx[NCX];
    magmpc_real gap = MAGMPC_R(0.0);
    int k, i, r;
    /* The input and the state rows are written out separately rather than through one helper: this is
       the innermost loop of every iteration, and the helper cost 3 % more instructions on the M4F. */
    for (k = 0; k < N; ++k) {
        magmpc_admm_mv(NCU, NU, &w->F[k][0][0], w->ut[k], cu);
        magmpc_admm_mv(NCX, NX, &w->G[k][0][0], w->xt[k], cx);
        MAGMPC_UNROLL for (r = 0; r < NCU; ++r) {
            const magmpc_real rho = w->rhou[k][r];
            if (rho == MAGMPC_R(0.0)) {
                w->vu[k][r] = cu[r]; /* y stays: 0, or a violated soft row's fixed ±weight while polishing */
                if (!MAGMPC_SOFT_ROWS) w->yu[k][r] = MAGMPC_R(0.0); /* (without soft rows: kept 0 here) */
            } else {
                magmpc_admm_update_row(alpha * cu[r] + beta * w->vu[k][r], w->lu[k][r], w->uu[k][r], rho, c->soft_u[r],
                                       &w->vu[k][r], &w->yu[k][r]);
                gap = magmpc_max(gap, MAGMPC_FABS(cu[r] - w->vu[k][r]));
            }
        }
        MAGMPC_UNROLL for (r = 0; r < NCX; ++r) {
            const magmpc_real rho = w->rhox[k][r];
            if (magmpc_admm_is_ellipsoid_row(k, r)) continue; /* a group, below */
            if (rho == MAGMPC_R(0.0)) {
                w->vx[k][r] = cx[r];
                if (!MAGMPC_SOFT_ROWS) w->yx[k][r] = MAGMPC_R(0.0);
            } else {
                magmpc_admm_update_row(alpha * cx[r] + beta * w->vx[k][r], w->lx[k][r], w->ux[k][r], rho, c->soft_x[r],
                                       &w->vx[k][r], &w->yx[k][r]);
                gap = magmpc_max(gap, MAGMPC_FABS(cx[r] - w->vx[k][r]));
            }
        }
        if (MAGMPC_ELLIPSOID_COUNT > 0 && k == N - 1) magmpc_admm_update_ellipsoid(w, c, cx, alpha, &gap);
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) w->u[k][i] = alpha * w->ut[k][i] + beta * w->u[k][i];
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->x[k][i] = alpha * w->xt[k][i] + beta * w->x[k][i];
    }
    return gap;
}

/*
 * Reduced gradient of a stage-wise gradient (gu, gx) along the dynamics: the gradient with respect to the
 * inputs once the states are eliminated, by the adjoint recursion λ_N = gx_N, λ_k = gx_k + A_kᵀλ_{k+1},
 * grad_k = gu_k + B_kᵀλ_{k+1}. Returns ‖grad‖∞, or ‖D_u ⊙ grad‖∞ (the scaled problem's) when weight_u = D_u
 * is not NULL; *lambda1 receives λ_1 (adjoint of x_1).
 */
static magmpc_real magmpc_admm_reduced_gradient(const MAGMPC_WS_T* w, const magmpc_real* gu, const magmpc_real* gx,
                                                magmpc_real* lambda1, const magmpc_real* weight_u) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU };
    magmpc_real lambda[NX];
    magmpc_real tmp[NX];
    magmpc_real worst = MAGMPC_R(0.0);
    int k, i;
    MAGMPC_UNROLL for (i = 0; i < NX; ++i) lambda[i] = gx[(N - 1) * NX + i];
    for (k = N - 1; k >= 0; --k) {
        magmpc_real bl[NU];
        magmpc_admm_mtv(NX, NU, &w->B[k][0][0], lambda, bl);
        MAGMPC_UNROLL for (i = 0; i < NU; ++i)
            worst = magmpc_max(worst, MAGMPC_FABS(gu[k * NU + i] + bl[i]) * (weight_u ? weight_u[i] : MAGMPC_R(1.0)));
        if (k == 0) break;
        magmpc_admm_mtv(NX, NX, &w->A[k][0][0], lambda, tmp);
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) lambda[i] = gx[(k - 1) * NX + i] + tmp[i];
    }
    MAGMPC_UNROLL for (i = 0; i < NX; ++i) lambda1[i] = lambda[i];
    return worst;
}

/* Cᵀy stage by stage (rows with ρ = 0 carry y = 0 already). */
static void magmpc_admm_ct(const MAGMPC_WS_T* w, const magmpc_real* yu, const magmpc_real* yx, magmpc_real* gu,
                           magmpc_real* gx) {
    int k;
    for (k = 0; k < MAGMPC_N; ++k) {
        magmpc_admm_mtv(MAGMPC_NCU, MAGMPC_NU, &w->F[k][0][0], yu + k * MAGMPC_NCU, gu + k * MAGMPC_NU);
        magmpc_admm_mtv(MAGMPC_NCX, MAGMPC_NX, &w->G[k][0][0], yx + k * MAGMPC_NCX, gx + k * MAGMPC_NX);
    }
}

static magmpc_real magmpc_admm_norm(int n, const magmpc_real* v) {
    magmpc_real worst = MAGMPC_R(0.0);
    int i;
    MAGMPC_UNROLL for (i = 0; i < n; ++i) worst = magmpc_max(worst, MAGMPC_FABS(v[i]));
    return worst;
}

/* Quadratic form and gradient of the cost at z: returns ½zᵀHz, writes Hz into (hu, hx). */
static magmpc_real magmpc_admm_cost(const MAGMPC_WS_T* w, const magmpc_admm_costs* c,
                                    magmpc_real hu[MAGMPC_N][MAGMPC_NU], magmpc_real hx[MAGMPC_N][MAGMPC_NX]) {
    magmpc_real total = MAGMPC_R(0.0);
    int k, i;
    for (k = 0; k < MAGMPC_N; ++k) {
        magmpc_admm_mv(MAGMPC_NU, MAGMPC_NU, &c->R[0][0], w->u[k], hu[k]);
        magmpc_admm_mv(MAGMPC_NX, MAGMPC_NX, k == MAGMPC_N - 1 ? &c->P[0][0] : &c->Q[0][0], w->x[k], hx[k]);
        MAGMPC_UNROLL for (i = 0; i < MAGMPC_NU; ++i) total += MAGMPC_R(0.5) * w->u[k][i] * hu[k][i];
        MAGMPC_UNROLL for (i = 0; i < MAGMPC_NX; ++i) total += MAGMPC_R(0.5) * w->x[k][i] * hx[k][i];
    }
    return total;
}

/* ‖c − v‖∞ over the n rows of a group that constrain anything; *scale grows to max(|c|, |v|) over them.
   Rolled on purpose: it runs at checks only, and unrolled it cost 268 B of flash at N = 4 for 1.3 % of
   the instructions (measured on the M4F). */
static inline magmpc_real magmpc_admm_group_residual(int n, const magmpc_real* c, const magmpc_real* v, const magmpc_real* lo,
                                              const magmpc_real* hi, magmpc_real* scale) {
    magmpc_real worst = MAGMPC_R(0.0);
    int r;
    for (r = 0; r < n; ++r) {
        if (magmpc_admm_row_is_inert(lo[r], hi[r])) continue;
        worst = magmpc_max(worst, MAGMPC_FABS(c[r] - v[r]));
        *scale = magmpc_max(*scale, magmpc_max(MAGMPC_FABS(c[r]), MAGMPC_FABS(v[r])));
    }
    return worst;
}

/* Primal residual ‖Cz − v‖∞ over the rows that constrain anything, and the scale max(‖Cz‖∞, ‖v‖∞). */
static magmpc_real magmpc_admm_primal_residual(const MAGMPC_WS_T* w, magmpc_real* scale) {
    magmpc_real cu[MAGMPC_NCU];
    magmpc_real cx[MAGMPC_NCX];
    magmpc_real worst = MAGMPC_R(0.0);
    int k;
    *scale = MAGMPC_R(0.0);
    for (k = 0; k < MAGMPC_N; ++k) {
        magmpc_admm_row_values(w, k, cu, cx);
        worst = magmpc_max(worst, magmpc_admm_group_residual(MAGMPC_NCU, cu, w->vu[k], w->lu[k], w->uu[k], scale));
        worst = magmpc_max(worst, magmpc_admm_group_residual(MAGMPC_NCX, cx, w->vx[k], w->lx[k], w->ux[k], scale));
    }
    return worst;
}

/* Support term of one row at dy: hi·dy for dy > 0, lo·dy for dy < 0. dy has been through
   magmpc_admm_certificate_sign, so the bound it multiplies is finite. */
static magmpc_real magmpc_admm_support(magmpc_real lo, magmpc_real hi, magmpc_real dy) {
    if (dy > MAGMPC_R(0.0)) return hi * dy;
    if (dy < MAGMPC_R(0.0)) return lo * dy;
    return MAGMPC_R(0.0);
}

/*
 * Farkas test on the last dual step dy (hard rows only): Cᵀdy + Gᵀν = 0 for the dynamics' ν (the adjoint
 * recursion), and support(dy) + ν-term < 0 prove that no input sequence meets the hard constraints.
 */
/* dy with the components that would need an infinite bound set to 0. */
static magmpc_real magmpc_admm_certificate_sign(magmpc_real lo, magmpc_real hi, magmpc_real dy) {
    if (dy > MAGMPC_R(0.0) && hi >= MAGMPC_INFINITY_BOUND) return MAGMPC_R(0.0);
    if (dy < MAGMPC_R(0.0) && lo <= -MAGMPC_INFINITY_BOUND) return MAGMPC_R(0.0);
    return dy;
}

static int magmpc_admm_primal_infeasible(MAGMPC_WS_T* w, const magmpc_admm_costs* c, magmpc_real* gu, magmpc_real* gx) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    magmpc_real lambda1[NX];
    magmpc_real a0x0[NX];
    magmpc_real norm = MAGMPC_R(0.0);
    magmpc_real support = MAGMPC_R(0.0);
    magmpc_real residual;
    int k, r, i;
    /* Multipliers of the wrong sign for a side without a bound cannot be part of a certificate: drop them
       (the projected dy is as valid a candidate, and noise of that sign would otherwise void the test). */
    for (k = 0; k < N; ++k) {
        for (r = 0; r < NCU; ++r) {
            const magmpc_real dy = c->soft_u[r] > MAGMPC_R(0.0) ? MAGMPC_R(0.0) : w->yu[k][r] - w->dyu[k][r];
            w->dyu[k][r] = magmpc_admm_certificate_sign(w->lu[k][r], w->uu[k][r], dy);
        }
        for (r = 0; r < NCX; ++r) {
            const magmpc_real dy = c->soft_x[r] > MAGMPC_R(0.0) ? MAGMPC_R(0.0) : w->yx[k][r] - w->dyx[k][r];
            w->dyx[k][r] = magmpc_admm_certificate_sign(w->lx[k][r], w->ux[k][r], dy);
        }
    }
    for (k = 0; k < N; ++k) {
        norm = magmpc_max(norm, magmpc_max(magmpc_admm_norm(NCU, w->dyu[k]), magmpc_admm_norm(NCX, w->dyx[k])));
        for (r = 0; r < NCU; ++r) support += magmpc_admm_support(w->lu[k][r], w->uu[k][r], w->dyu[k][r]);
        for (r = 0; r < NCX; ++r)
            if (!magmpc_admm_is_ellipsoid_row(k, r)) support += magmpc_admm_support(w->lx[k][r], w->ux[k][r], w->dyx[k][r]);
    }
    if (MAGMPC_ELLIPSOID_COUNT > 0) {
        /* The ball's support function: sup over ‖v‖ ≤ radius of dyᵀv = radius·‖dy‖. */
        magmpc_real norm2 = MAGMPC_R(0.0);
        for (r = 0; r < MAGMPC_ELLIPSOID_COUNT; ++r) norm2 += w->dyx[N - 1][MAGMPC_ELLIPSOID_FIRST + r] * w->dyx[N - 1][MAGMPC_ELLIPSOID_FIRST + r];
        support += c->ellipsoid_radius * MAGMPC_SQRT(norm2);
    }
    if (!(norm > MAGMPC_R(0.0))) return 0;
    magmpc_admm_ct(w, &w->dyu[0][0], &w->dyx[0][0], gu, gx);
    residual = magmpc_admm_reduced_gradient(w, gu, gx, lambda1, 0);
    /* x_1 = A_0 x_0 + B_0 u_0: the dynamics' right-hand side enters through λ_1 (ν_0 = −λ_1). */
    magmpc_admm_mv(NX, NX, &w->A[0][0][0], w->x0, a0x0);
    for (i = 0; i < NX; ++i) support -= a0x0[i] * lambda1[i];
    return residual <= MAGMPC_INFEASIBILITY_TOL * norm && support < -MAGMPC_INFEASIBILITY_TOL * norm;
}

/* Rows that constrain nothing in this solve carry no multiplier: a warm start can bring one from a solve in
   which they did (an obstacle slot now empty, a bound removed), and an inert row with y ≠ 0 would act as a
   fixed multiplier in the step. */
static void magmpc_admm_clear_inert_duals(MAGMPC_WS_T* w) {
    int k, r;
    for (k = 0; k < MAGMPC_N; ++k) {
        for (r = 0; r < MAGMPC_NCU; ++r)
            if (magmpc_admm_row_is_inert(w->lu[k][r], w->uu[k][r])) w->yu[k][r] = MAGMPC_R(0.0);
        for (r = 0; r < MAGMPC_NCX; ++r)
            if (magmpc_admm_row_is_inert(w->lx[k][r], w->ux[k][r])) w->yx[k][r] = MAGMPC_R(0.0);
    }
}

/* Keeps y for the next check's dual step. */
static void magmpc_admm_snapshot_duals(MAGMPC_WS_T* w) {
    int k, r;
    for (k = 0; k < MAGMPC_N; ++k) {
        for (r = 0; r < MAGMPC_NCU; ++r) w->dyu[k][r] = w->yu[k][r];
        for (r = 0; r < MAGMPC_NCX; ++r) w->dyx[k][r] = w->yx[k][r];
    }
}

/* Shifts the previous solution one stage forward (warm start); the last stage repeats. */
static void magmpc_admm_shift(MAGMPC_WS_T* w) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    int k, i;
    for (k = 0; k + 1 < N; ++k) {
        for (i = 0; i < NU; ++i) w->u[k][i] = w->u[k + 1][i];
        for (i = 0; i < NX; ++i) w->x[k][i] = w->x[k + 1][i];
        for (i = 0; i < NCU; ++i) {
            w->vu[k][i] = w->vu[k + 1][i];
            w->yu[k][i] = w->yu[k + 1][i];
        }
        for (i = 0; i < NCX; ++i) {
            w->vx[k][i] = w->vx[k + 1][i];
            w->yx[k][i] = w->yx[k + 1][i];
        }
    }
}

MAGMPC_COLD static void magmpc_admm_cold_start(MAGMPC_WS_T* w) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    int k, i;
    for (k = 0; k < N; ++k) {
        for (i = 0; i < NU; ++i) w->u[k][i] = MAGMPC_R(0.0);
        for (i = 0; i < NX; ++i) w->x[k][i] = MAGMPC_R(0.0);
        for (i = 0; i < NCU; ++i) w->vu[k][i] = w->yu[k][i] = w->dyu[k][i] = MAGMPC_R(0.0);
        for (i = 0; i < NCX; ++i) w->vx[k][i] = w->yx[k][i] = w->dyx[k][i] = MAGMPC_R(0.0);
    }
}

/*
 * Residuals of the current iterate into info; the scales of the relative tests into *scale_p, *scale_d.
 * Scratch: the step's (ut, xt) and (d, s), free between a splitting update and the next step — which keeps
 * the stack independent of N.
 */
static void magmpc_admm_residuals(MAGMPC_WS_T* w, const magmpc_admm_costs* c, MAGMPC_INFO_T* info,
                                  magmpc_real* scale_p, magmpc_real* scale_d) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU };
    magmpc_real(*gu)[NU] = w->ut;
    magmpc_real(*gx)[NX] = w->xt;
    magmpc_real(*hu)[NU] = w->d;
    magmpc_real(*hx)[NX] = w->s;
    magmpc_real lambda1[NX];
    int k, i;
    info->primal_residual = magmpc_admm_primal_residual(w, scale_p);
    info->objective = magmpc_admm_cost(w, c, hu, hx);
    magmpc_admm_ct(w, &w->yu[0][0], &w->yx[0][0], &gu[0][0], &gx[0][0]);
    *scale_d = MAGMPC_R(0.0);
    for (k = 0; k < N; ++k) {
        *scale_d = magmpc_max(*scale_d, magmpc_max(magmpc_admm_norm(NU, hu[k]), magmpc_admm_norm(NX, hx[k])));
        *scale_d = magmpc_max(*scale_d, magmpc_max(magmpc_admm_norm(NU, gu[k]), magmpc_admm_norm(NX, gx[k])));
        for (i = 0; i < NU; ++i) gu[k][i] += hu[k][i];
        for (i = 0; i < NX; ++i) gx[k][i] += hx[k][i];
    }
    info->dual_residual = magmpc_admm_reduced_gradient(w, &gu[0][0], &gx[0][0], lambda1, 0);
}

/* Scaled primal residual of one row group: max E_r |c_r z − v_r| (E_r = 1/‖c_r ⊙ D‖∞); *scale grows to
   max E_r max(|c_r z|, |v_r|). */
static magmpc_real magmpc_admm_scaled_group(int rows, int n, const magmpc_real* C, const magmpc_real* z, const magmpc_real* v,
                                            const magmpc_real* lo, const magmpc_real* hi, const magmpc_real* D,
                                            magmpc_real* scale) {
    magmpc_real worst = MAGMPC_R(0.0);
    int r, j;
    for (r = 0; r < rows; ++r) {
        const magmpc_real norm = magmpc_admm_scaled_norm(n, C + r * n, D);
        magmpc_real cz = MAGMPC_R(0.0);
        if (magmpc_admm_row_is_inert(lo[r], hi[r]) || !(norm > MAGMPC_R(0.0))) continue;
        for (j = 0; j < n; ++j) cz += C[r * n + j] * z[j];
        worst = magmpc_max(worst, MAGMPC_FABS(cz - v[r]) / norm);
        *scale = magmpc_max(*scale, magmpc_max(MAGMPC_FABS(cz), MAGMPC_FABS(v[r])) / norm);
    }
    return worst;
}

/* ‖D ⊙ a‖∞ and ‖D ⊙ (b − a)‖∞, whichever is larger (the scaled norms of Hz and Cᵀy from Hz and Hz + Cᵀy). */
static magmpc_real magmpc_admm_scaled_parts(int n, const magmpc_real* a, const magmpc_real* b, const magmpc_real* D) {
    magmpc_real worst = MAGMPC_R(0.0);
    int i;
    for (i = 0; i < n; ++i) worst = magmpc_max(worst, D[i] * magmpc_max(MAGMPC_FABS(a[i]), MAGMPC_FABS(b[i] - a[i])));
    return worst;
}

/*
 * The residual ratio (primal / dual, each relative to its scale) on which the adaptive ρ rule acts, measured on
 * the preconditioned problem as OSQP does: rows weighted by E_r, gradients by D. Right after
 * magmpc_admm_residuals, whose scratch (Hz in (d, s), Hz + Cᵀy in (ut, xt)) it reads.
 */
static magmpc_real magmpc_admm_scaled_ratio(const MAGMPC_WS_T* w) {
    const magmpc_real tiny = MAGMPC_R(1e-10);
    magmpc_real lambda1[MAGMPC_NX];
    magmpc_real primal = MAGMPC_R(0.0), scale_p = MAGMPC_R(0.0), scale_d = MAGMPC_R(0.0), dual;
    int k;
    for (k = 0; k < MAGMPC_N; ++k) {
        primal = magmpc_max(primal, magmpc_admm_scaled_group(MAGMPC_NCU, MAGMPC_NU, &w->F[k][0][0], w->u[k], w->vu[k], w->lu[k],
                                                             w->uu[k], w->scale_u, &scale_p));
        primal = magmpc_max(primal, magmpc_admm_scaled_group(MAGMPC_NCX, MAGMPC_NX, &w->G[k][0][0], w->x[k], w->vx[k], w->lx[k],
                                                             w->ux[k], w->scale_x, &scale_p));
        scale_d = magmpc_max(scale_d, magmpc_admm_scaled_parts(MAGMPC_NU, w->d[k], w->ut[k], w->scale_u));
        scale_d = magmpc_max(scale_d, magmpc_admm_scaled_parts(MAGMPC_NX, w->s[k], w->xt[k], w->scale_x));
    }
    dual = magmpc_admm_reduced_gradient(w, &w->ut[0][0], &w->xt[0][0], lambda1, w->scale_u);
    return (primal / magmpc_max(scale_p, tiny)) / magmpc_max(dual / magmpc_max(scale_d, tiny), tiny);
}

static int magmpc_admm_converged(const MAGMPC_INFO_T* info, const MAGMPC_SETTINGS_T* s, magmpc_real scale_p,
                                 magmpc_real scale_d) {
    return info->primal_residual <= s->eps_abs + s->eps_rel * scale_p &&
           info->dual_residual <= s->eps_abs + s->eps_rel * scale_d;
}

/* v ← Π(Cz): the splitting variable of an iterate whose z is to be judged on its own. */
MAGMPC_COLD static void magmpc_admm_project_rows(MAGMPC_WS_T* w, const magmpc_admm_costs* c) {
    magmpc_real cu[MAGMPC_NCU];
    magmpc_real cx[MAGMPC_NCX];
    int k, r;
    for (k = 0; k < MAGMPC_N; ++k) {
        magmpc_admm_row_values(w, k, cu, cx);
        /* A soft row constrains nothing (its penalty is in the cost): v = cz. */
        for (r = 0; r < MAGMPC_NCU; ++r)
            w->vu[k][r] = MAGMPC_SOFT_ROWS && c->soft_u[r] > MAGMPC_R(0.0) ? cu[r] : magmpc_clamp(cu[r], w->lu[k][r], w->uu[k][r]);
        for (r = 0; r < MAGMPC_NCX; ++r)
            w->vx[k][r] = MAGMPC_SOFT_ROWS && c->soft_x[r] > MAGMPC_R(0.0) ? cx[r] : magmpc_clamp(cx[r], w->lx[k][r], w->ux[k][r]);
    }
    if (MAGMPC_ELLIPSOID_COUNT > 0) {
        k = MAGMPC_N - 1;
        magmpc_admm_mv(MAGMPC_NCX, MAGMPC_NX, &w->G[k][0][0], w->x[k], cx);
        magmpc_admm_ball_update(cx + MAGMPC_ELLIPSOID_FIRST, c->ellipsoid_radius, MAGMPC_R(1.0),
                                &w->vx[k][MAGMPC_ELLIPSOID_FIRST], 0);
    }
}

/* A soft row's multiplier at its weight (within the rounding of the proximal step y = ρ·(weight/ρ)): the row is
   violated. */
#define MAGMPC_SOFT_SATURATION_TOL MAGMPC_R(1e-3)
static int magmpc_admm_soft_saturated(magmpc_real y, magmpc_real weight) {
    return MAGMPC_FABS(y) >= (MAGMPC_R(1.0) - MAGMPC_SOFT_SATURATION_TOL) * weight;
}

/*
 * Active-set guess of one row (OSQP's rule): lower if c − lo < −y, upper if hi − c < y. Sets the row's
 * bounds for polishing: an equality at the active bound, or no bound at all (and y = 0); a violated soft row
 * keeps its multiplier ±weight and no bound. Returns 1 (every row can be polished).
 */
static int magmpc_admm_polish_row(magmpc_real cz, magmpc_real weight, magmpc_real* lo, magmpc_real* hi, magmpc_real* y) {
    const magmpc_real inf = MAGMPC_INFINITY_BOUND;
    if (magmpc_admm_row_is_inert(*lo, *hi)) return 1;
    if (MAGMPC_SOFT_ROWS && weight > MAGMPC_R(0.0) && magmpc_admm_soft_saturated(*y, weight)) {
        /* Violated: the exact penalty's gradient is the constant ±weight there, so the row leaves the
           polished QP as a fixed multiplier (a linear cost term) and no bound. */
        *y = *y > MAGMPC_R(0.0) ? weight : -weight;
        *lo = -inf;
        *hi = inf;
        return 1;
    }
    if (*lo > -inf && cz - *lo < -*y) {
        *hi = *lo;
    } else if (*hi < inf && *hi - cz < *y) {
        *lo = *hi;
    } else {
        *lo = -inf;
        *hi = inf;
        *y = MAGMPC_R(0.0);
    }
    return 1;
}

/* A hard row's optimality after polishing (complementarity with the dual's sign): y > 0 only at the upper
   bound, y < 0 only at the lower one (within tol). A sign test alone would pass a two-sided row whose
   multiplier pushes away from the bound it sits at — a wrong active set with tiny residuals. */
static int magmpc_admm_hard_row_ok(magmpc_real cz, magmpc_real y, magmpc_real lo, magmpc_real hi, magmpc_real tol) {
    if (y > tol && cz < hi - tol) return 0;
    if (y < -tol && cz > lo + tol) return 0;
    return 1;
}

/* A soft row's optimality after polishing: y in the subdifferential of weight·dist(cz, [lo, hi]) — |y| ≤ weight;
   y > 0 only at or above hi and y < 0 only at or below lo; beyond a bound, y at ±weight. */
static int magmpc_admm_soft_row_ok(magmpc_real cz, magmpc_real y, magmpc_real lo, magmpc_real hi, magmpc_real weight,
                                   magmpc_real tol) {
    if (MAGMPC_FABS(y) > (MAGMPC_R(1.0) + MAGMPC_SOFT_SATURATION_TOL) * weight) return 0;
    if (y > tol && cz < hi - tol) return 0;
    if (y < -tol && cz > lo + tol) return 0;
    if (cz > hi + tol && !magmpc_admm_soft_saturated(y, weight)) return 0;
    if (cz < lo - tol && !magmpc_admm_soft_saturated(y, weight)) return 0;
    return 1;
}

/* The dual test of a polished row: complementarity for a hard row, the subdifferential for a soft one. */
static int magmpc_admm_polished_row_ok(magmpc_real cz, magmpc_real y, magmpc_real lo, magmpc_real hi, magmpc_real weight,
                                       magmpc_real tol) {
    return MAGMPC_SOFT_ROWS && weight > MAGMPC_R(0.0) ? magmpc_admm_soft_row_ok(cz, y, lo, hi, weight, tol)
                                                      : magmpc_admm_hard_row_ok(cz, y, lo, hi, tol);
}

/*
 * One hard row's active-set correction between polishing rounds (the guess from the ADMM iterate refined as in
 * a primal-dual active-set method): an active row whose multiplier has the wrong sign is released, an inactive
 * row the polished point violates is fixed at the bound it crosses. lo0, hi0: the row's own bounds; lo, hi,
 * y, v: the polishing's. Returns 1 when the row changed.
 */
static int magmpc_admm_refine_row(magmpc_real cz, magmpc_real lo0, magmpc_real hi0, magmpc_real tol, magmpc_real* lo,
                                  magmpc_real* hi, magmpc_real* y, magmpc_real* v) {
    const magmpc_real inf = MAGMPC_INFINITY_BOUND;
    if (lo0 == hi0 || magmpc_admm_row_is_inert(lo0, hi0)) return 0; /* an equality, or no row at all */
    if (*lo == *hi) {
        if (!((*lo == hi0 && *y < -tol) || (*lo == lo0 && *y > tol))) return 0;
        *lo = -inf;
        *hi = inf;
        *y = MAGMPC_R(0.0);
        *v = cz;
        return 1;
    }
    if (cz > hi0 + tol) *lo = *hi = hi0;
    else if (cz < lo0 - tol) *lo = *hi = lo0;
    else return 0;
    *v = *lo;
    return 1;
}

/* The corrections of every hard row (soft rows keep their first guess; the ellipsoid has its own rule).
   Returns 1 when the active set changed. */
static int magmpc_admm_refine_active_set(MAGMPC_WS_T* w, const magmpc_admm_costs* c, magmpc_real tol) {
    magmpc_real cu[MAGMPC_NCU];
    magmpc_real cx[MAGMPC_NCX];
    int k, r, changed = 0;
    for (k = 0; k < MAGMPC_N; ++k) {
        magmpc_admm_row_values(w, k, cu, cx);
        for (r = 0; r < MAGMPC_NCU; ++r)
            if (c->soft_u[r] == MAGMPC_R(0.0))
                changed |= magmpc_admm_refine_row(cu[r], w->plu[k][r], w->puu[k][r], tol, &w->lu[k][r], &w->uu[k][r],
                                                  &w->yu[k][r], &w->vu[k][r]);
        for (r = 0; r < MAGMPC_NCX; ++r)
            if (c->soft_x[r] == MAGMPC_R(0.0) && !magmpc_admm_is_ellipsoid_row(k, r))
                changed |= magmpc_admm_refine_row(cx[r], w->plx[k][r], w->pux[k][r], tol, &w->lx[k][r], &w->ux[k][r],
                                                  &w->yx[k][r], &w->vx[k][r]);
    }
    return changed;
}

/* 1 when the ellipsoid looks active at the iterate (OSQP's active-set rule for the group): ‖y‖ > radius − ‖Gx‖.
   Reads y from the polish copy (pyx), which holds it while the rows' bounds are changed. */
static int magmpc_admm_ellipsoid_active(const MAGMPC_WS_T* w, const magmpc_admm_costs* c) {
    magmpc_real cx[MAGMPC_NCX];
    magmpc_real gx2 = MAGMPC_R(0.0), y2 = MAGMPC_R(0.0);
    int i;
    if (MAGMPC_ELLIPSOID_COUNT == 0) return 0;
    magmpc_admm_mv(MAGMPC_NCX, MAGMPC_NX, &w->G[MAGMPC_N - 1][0][0], w->x[MAGMPC_N - 1], cx);
    for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i) {
        const magmpc_real y = w->pyx[MAGMPC_N - 1][MAGMPC_ELLIPSOID_FIRST + i];
        gx2 += cx[MAGMPC_ELLIPSOID_FIRST + i] * cx[MAGMPC_ELLIPSOID_FIRST + i];
        y2 += y * y;
    }
    return MAGMPC_SQRT(y2) > c->ellipsoid_radius - MAGMPC_SQRT(gx2);
}


enum { MAGMPC_ELLIPSOID_ROWS_ = MAGMPC_ELLIPSOID_COUNT > 0 ? MAGMPC_ELLIPSOID_COUNT : 1 };

/*
 * An active ellipsoid is polished on its tangent plane: the group's first row becomes nᵀG (n = Gx_N/‖Gx_N‖
 * at the current x_N, from the rows kept in `rows`) held at the radius as an equality, the others inert.
 * `first` sets the row's multiplier from the group's (nᵀy) and keeps the rows; later calls re-linearise at
 * the new x_N. Returns 0 when x_N sits at the centre (no tangent).
 */
static int magmpc_admm_tangent_row(MAGMPC_WS_T* w, const magmpc_admm_costs* c, magmpc_real rows[][MAGMPC_NX], int first) {
    enum { K = MAGMPC_N - 1, E0 = MAGMPC_ELLIPSOID_FIRST };
    magmpc_real n[MAGMPC_ELLIPSOID_ROWS_];
    magmpc_real norm2 = MAGMPC_R(0.0), y = MAGMPC_R(0.0), norm;
    int i, j;
    if (first)
        for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i)
            for (j = 0; j < MAGMPC_NX; ++j) rows[i][j] = w->G[K][E0 + i][j];
    magmpc_admm_mv(MAGMPC_ELLIPSOID_COUNT, MAGMPC_NX, &rows[0][0], w->x[K], n);
    for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i) norm2 += n[i] * n[i];
    if (!(norm2 > MAGMPC_R(1e-12) * c->ellipsoid_radius * c->ellipsoid_radius)) return 0;
    norm = MAGMPC_SQRT(norm2);
    for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i) {
        n[i] /= norm;
        y += n[i] * w->pyx[K][E0 + i];
    }
    for (j = 0; j < MAGMPC_NX; ++j) {
        magmpc_real g = MAGMPC_R(0.0);
        for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i) g += n[i] * rows[i][j];
        w->G[K][E0][j] = g;
        for (i = 1; i < MAGMPC_ELLIPSOID_COUNT; ++i) w->G[K][E0 + i][j] = MAGMPC_R(0.0);
    }
    w->lx[K][E0] = w->ux[K][E0] = w->vx[K][E0] = c->ellipsoid_radius;
    if (first) w->yx[K][E0] = y;
    return 1;
}

/* Ends a tangent polish: the rows back, the tangent multiplier spread along n of the polished x_N.
   Returns 0 when that multiplier has the wrong sign (the ellipsoid pushes outward: not active after all). */
static int magmpc_admm_tangent_end(MAGMPC_WS_T* w, magmpc_real rows[][MAGMPC_NX], magmpc_real tol) {
    enum { K = MAGMPC_N - 1, E0 = MAGMPC_ELLIPSOID_FIRST };
    const magmpc_real y = w->yx[K][E0];
    magmpc_real n[MAGMPC_ELLIPSOID_ROWS_];
    magmpc_real norm2 = MAGMPC_R(0.0);
    int i, j;
    for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i)
        for (j = 0; j < MAGMPC_NX; ++j) w->G[K][E0 + i][j] = rows[i][j];
    magmpc_admm_mv(MAGMPC_ELLIPSOID_COUNT, MAGMPC_NX, &rows[0][0], w->x[K], n);
    for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i) norm2 += n[i] * n[i];
    if (!(norm2 > MAGMPC_R(0.0))) return 0;
    for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i) w->yx[K][E0 + i] = y * n[i] / MAGMPC_SQRT(norm2);
    return y >= -tol;
}

/*
 * Solution polishing: guess the active set from (z, y), then solve the equality-constrained QP on it by a
 * few method-of-multipliers steps that reuse the Riccati step with a large penalty on the active rows.
 * Accepted only when the polished point is at least as good in both residuals and its duals are right (the
 * complementarity for hard rows, the penalty's subdifferential for soft ones); otherwise the ADMM iterate is
 * restored. Returns 1 when accepted.
 */
MAGMPC_COLD static int magmpc_admm_polish_at(MAGMPC_WS_T* w, const magmpc_admm_costs* c, const MAGMPC_SETTINGS_T* settings,
                                 MAGMPC_INFO_T* info, magmpc_real scale_p_admm, magmpc_real scale_d_admm,
                                 magmpc_real polish_rho) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    const magmpc_real rho_saved = w->rho;
    const magmpc_real primal_before = info->primal_residual;
    const magmpc_real dual_before = info->dual_residual;
    magmpc_real cu[NCU];
    magmpc_real cx[NCX];
    magmpc_real scale_p, scale_d;
    magmpc_real ellipsoid_rows[MAGMPC_ELLIPSOID_ROWS_][NX];
    int k, i, r, it, round, ellipsoid_active, ok = 1;
    for (k = 0; k < N; ++k) {
        for (i = 0; i < NU; ++i) w->pu[k][i] = w->u[k][i];
        for (i = 0; i < NX; ++i) w->px[k][i] = w->x[k][i];
        magmpc_admm_row_values(w, k, cu, cx);
        for (r = 0; r < NCU; ++r) {
            w->pyu[k][r] = w->yu[k][r];
            w->plu[k][r] = w->lu[k][r];
            w->puu[k][r] = w->uu[k][r];
            ok = ok && magmpc_admm_polish_row(cu[r], c->soft_u[r], &w->lu[k][r], &w->uu[k][r], &w->yu[k][r]);
            w->vu[k][r] = w->lu[k][r];
        }
        for (r = 0; r < NCX; ++r) {
            w->pyx[k][r] = w->yx[k][r];
            w->plx[k][r] = w->lx[k][r];
            w->pux[k][r] = w->ux[k][r];
            if (magmpc_admm_is_ellipsoid_row(k, r)) {
                /* Inactive (decided for the group below): no bound while polishing. */
                w->lx[k][r] = -MAGMPC_INFINITY_BOUND;
                w->ux[k][r] = MAGMPC_INFINITY_BOUND;
                w->yx[k][r] = MAGMPC_R(0.0);
            } else {
                ok = ok && magmpc_admm_polish_row(cx[r], c->soft_x[r], &w->lx[k][r], &w->ux[k][r], &w->yx[k][r]);
            }
            w->vx[k][r] = w->lx[k][r];
        }
    }
    /* The ellipsoid is not polyhedral: active (the rows' rule for the group, radius − ‖Gx‖ < ‖y‖), it is
       polished on its tangent plane, re-linearised a few times; inactive, it is left out. */
    ellipsoid_active = magmpc_admm_ellipsoid_active(w, c);
    if (ellipsoid_active) ok = ok && magmpc_admm_tangent_row(w, c, ellipsoid_rows, 1);
    w->rho = polish_rho / MAGMPC_RHO_EQUALITY_SCALE; /* active rows are equalities: they get polish_rho */
    for (round = 0; ok && round < MAGMPC_POLISH_ROUNDS; ++round) {
        if (round > 0) { /* another round only for a corrected active set or a re-linearised tangent */
            const int refined = magmpc_admm_refine_active_set(w, c, settings->eps_abs);
            if (!refined && !ellipsoid_active) break;
            if (ellipsoid_active) ok = magmpc_admm_tangent_row(w, c, ellipsoid_rows, 0);
        }
        ok = ok && magmpc_admm_factor(w, c, settings->sigma, 0);
        for (it = 0; ok && it < MAGMPC_POLISH_ITERATIONS; ++it) {
            magmpc_real gap;
            magmpc_admm_step(w, settings->sigma);
            /* α = 1 and v fixed at the bound: the update is y ← y + ρ(Cz̃ − b), the method of multipliers,
               done once the active rows are met far inside the tolerance. */
            gap = magmpc_admm_update(w, c, MAGMPC_R(1.0));
            if (it > 0 && gap <= MAGMPC_R(0.01) * MAGMPC_POLISH_ACCEPT_SCALE * settings->eps_abs) break;
        }
    }
    if (ellipsoid_active) ok = magmpc_admm_tangent_end(w, ellipsoid_rows, settings->eps_abs) && ok;
    for (k = 0; k < N; ++k) {
        for (r = 0; r < NCU; ++r) {
            w->lu[k][r] = w->plu[k][r];
            w->uu[k][r] = w->puu[k][r];
        }
        for (r = 0; r < NCX; ++r) {
            w->lx[k][r] = w->plx[k][r];
            w->ux[k][r] = w->pux[k][r];
        }
    }
    w->rho = rho_saved;
    if (ok) {
        magmpc_admm_project_rows(w, c);
        magmpc_admm_residuals(w, c, info, &scale_p, &scale_d);
        for (k = 0; k < N && ok; ++k) {
            magmpc_admm_row_values(w, k, cu, cx);
            for (r = 0; r < NCU; ++r)
                ok = ok && magmpc_admm_polished_row_ok(cu[r], w->yu[k][r], w->lu[k][r], w->uu[k][r], c->soft_u[r], settings->eps_abs);
            for (r = 0; r < NCX; ++r)
                ok = ok && (magmpc_admm_is_ellipsoid_row(k, r) ||
                            magmpc_admm_polished_row_ok(cx[r], w->yx[k][r], w->lx[k][r], w->ux[k][r], c->soft_x[r], settings->eps_abs));
        }
        ok = ok && magmpc_is_finite(info->primal_residual) && magmpc_is_finite(info->dual_residual) &&
             info->primal_residual <= magmpc_max(primal_before, settings->eps_abs) &&
             info->dual_residual <= magmpc_max(dual_before, settings->eps_abs);
        /* A polished point is meant to be exact on its active set: it must beat the tolerance by far, measured
           on the smaller of its own scales and the ADMM iterate's (either can be large: the polished duals, or
           those of an early, rough iterate; the larger would loosen a relative test). */
        scale_p = magmpc_min(scale_p, scale_p_admm);
        scale_d = magmpc_min(scale_d, scale_d_admm);
        if (ok && info->primal_residual <= MAGMPC_POLISH_ACCEPT_SCALE * (settings->eps_abs + settings->eps_rel * scale_p) &&
            info->dual_residual <= MAGMPC_POLISH_ACCEPT_SCALE * (settings->eps_abs + settings->eps_rel * scale_d))
            return 1;
        ok = 0;
    }
    /* Rejected: back to the ADMM iterate. */
    for (k = 0; k < N; ++k) {
        for (i = 0; i < NU; ++i) w->u[k][i] = w->pu[k][i];
        for (i = 0; i < NX; ++i) w->x[k][i] = w->px[k][i];
        for (r = 0; r < NCU; ++r) w->yu[k][r] = w->pyu[k][r];
        for (r = 0; r < NCX; ++r) w->yx[k][r] = w->pyx[k][r];
    }
    magmpc_admm_project_rows(w, c);
    magmpc_admm_residuals(w, c, info, &scale_p, &scale_d);
    return 0;
}

/* Polishing at MAGMPC_POLISH_RHO, and for float32 once more at MAGMPC_POLISH_RHO_RETRY. Returns 1 when accepted. */
static int magmpc_admm_polish(MAGMPC_WS_T* w, const magmpc_admm_costs* c, const MAGMPC_SETTINGS_T* settings,
                              MAGMPC_INFO_T* info, magmpc_real scale_p_admm, magmpc_real scale_d_admm) {
    if (magmpc_admm_polish_at(w, c, settings, info, scale_p_admm, scale_d_admm, MAGMPC_POLISH_RHO)) return 1;
#ifdef MAGMPC_POLISH_RHO_RETRY
    if (magmpc_admm_polish_at(w, c, settings, info, scale_p_admm, scale_d_admm, MAGMPC_POLISH_RHO_RETRY)) return 1;
#endif
    return 0;
}

/*
 * Solves the QP held in w. settings: rho, sigma, alpha, max_iterations, eps_abs, eps_rel, check_every,
 * warm_start, adaptive_rho, polish. Fills info (status, iterations, residuals, objective, rho, polished). The caller has
 * validated the data (finite, lo ≤ hi).
 */
static int magmpc_admm_solve(MAGMPC_WS_T* w, const magmpc_admm_costs* c, const MAGMPC_SETTINGS_T* settings,
                             MAGMPC_INFO_T* info) {
    const magmpc_real sigma = settings->sigma;
    const int check_every = settings->check_every > 0 ? settings->check_every : 1;
    magmpc_real tolerance_scale = MAGMPC_R(1.0);
    int next_polish = MAGMPC_FIRST_POLISH > 0 ? MAGMPC_FIRST_POLISH : MAGMPC_EARLY_POLISH_START;
    magmpc_real last_scale_p = MAGMPC_R(0.0), last_scale_d = MAGMPC_R(0.0);
    int it;
    info->status = MAGMPC_STATUS_MAX_ITERATIONS;
    info->polished = 0;
    if (settings->warm_start && w->warm) magmpc_admm_shift(w);
    else magmpc_admm_cold_start(w);
    if (MAGMPC_SOFT_ROWS) magmpc_admm_clear_inert_duals(w); /* (without soft rows the update keeps them 0) */
    magmpc_admm_snapshot_duals(w);
    if (MAGMPC_SCALING_ITERATIONS > 0) magmpc_admm_equilibrate(w, c);
    if (!(w->rho > MAGMPC_R(0.0))) w->rho = settings->rho;
    if (!settings->adaptive_rho) w->rho = settings->rho;
    if (!magmpc_admm_factor(w, c, sigma, 1)) {
        info->status = MAGMPC_STATUS_NUMERICAL_ERROR;
        w->warm = 0;
        return info->status;
    }
    for (it = 1; it <= settings->max_iterations; ++it) {
        /* A termination check, or only an early polishing try (that one leaves the tolerance schedule alone). */
        const int check = it % check_every == 0 || it == settings->max_iterations;
        const int polish_try = settings->polish && it == next_polish;
        magmpc_real scale_p, scale_d, scaled_ratio = MAGMPC_R(1.0);
        magmpc_admm_step(w, sigma);
        magmpc_admm_update(w, c, settings->alpha);
        if (!check && !polish_try) continue;
        magmpc_admm_residuals(w, c, info, &scale_p, &scale_d);
        if (MAGMPC_SCALING_ITERATIONS > 0 && settings->adaptive_rho)
            scaled_ratio = magmpc_admm_scaled_ratio(w); /* for the ρ rule below, before the scratch is reused */
        last_scale_p = scale_p;
        last_scale_d = scale_d;
        info->iterations = it;
        if (!magmpc_is_finite(info->primal_residual) || !magmpc_is_finite(info->dual_residual)) {
            info->status = MAGMPC_STATUS_NUMERICAL_ERROR;
            break;
        }
        if (check && magmpc_admm_converged(info, settings, tolerance_scale * scale_p, tolerance_scale * scale_d)) {
            /* Converged at the current tolerance: polish; if the active set was not yet right, go on with a
               tighter tolerance (the ADMM iterate is then accurate on its own at the tightest level). */
            info->status = MAGMPC_STATUS_SOLVED;
            if (!settings->polish) break;
            if (magmpc_admm_polish(w, c, settings, info, scale_p, scale_d)) {
                info->polished = 1;
                break;
            }
            if (tolerance_scale <= MAGMPC_TIGHTEST_TOLERANCE_SCALE) break;
            tolerance_scale *= MAGMPC_R(0.1);
            info->status = MAGMPC_STATUS_MAX_ITERATIONS;
            if (!magmpc_admm_factor(w, c, sigma, 1)) {
                info->status = MAGMPC_STATUS_NUMERICAL_ERROR;
                break;
            }
            continue;
        }
        if (settings->polish && ((MAGMPC_FIRST_POLISH > 0 && it == MAGMPC_FIRST_POLISH) ||
                                 (it >= next_polish && magmpc_admm_converged(info, settings, MAGMPC_EARLY_POLISH_SCALE * scale_p,
                                                                             MAGMPC_EARLY_POLISH_SCALE * scale_d)))) {
            /* The active set is often right long before ADMM converges: try it, backing off geometrically. */
            if (magmpc_admm_polish(w, c, settings, info, scale_p, scale_d)) {
                info->polished = 1;
                info->status = MAGMPC_STATUS_SOLVED;
                break;
            }
            next_polish = it < MAGMPC_EARLY_POLISH_START ? MAGMPC_EARLY_POLISH_START : 2 * it;
            if (!magmpc_admm_factor(w, c, sigma, 1)) {
                info->status = MAGMPC_STATUS_NUMERICAL_ERROR;
                break;
            }
        }
        if (!check) continue;
        /* (ut, xt) are scratch here, as in the residuals. */
        if (magmpc_admm_primal_infeasible(w, c, &w->ut[0][0], &w->xt[0][0])) {
            info->status = MAGMPC_STATUS_PRIMAL_INFEASIBLE;
            break;
        }
        magmpc_admm_snapshot_duals(w);
        if (settings->adaptive_rho && it < settings->max_iterations) {
            const magmpc_real tiny = MAGMPC_R(1e-10);
            const magmpc_real ratio = MAGMPC_SCALING_ITERATIONS > 0
                                          ? scaled_ratio
                                          : (info->primal_residual / magmpc_max(scale_p, tiny)) /
                                                magmpc_max(info->dual_residual / magmpc_max(scale_d, tiny), tiny);
            const magmpc_real suggested = magmpc_clamp(w->rho * MAGMPC_SQRT(ratio), MAGMPC_RHO_MIN, MAGMPC_RHO_MAX);
            if (suggested > MAGMPC_RHO_ADAPT_FACTOR * w->rho || suggested * MAGMPC_RHO_ADAPT_FACTOR < w->rho) {
                /* y stays; the scaled dual y/ρ changes with ρ, as in OSQP. */
                w->rho = suggested;
                if (!magmpc_admm_factor(w, c, sigma, 1)) {
                    info->status = MAGMPC_STATUS_NUMERICAL_ERROR;
                    break;
                }
            }
        }
    }
    if (info->status == MAGMPC_STATUS_MAX_ITERATIONS && settings->polish &&
        magmpc_admm_polish(w, c, settings, info, last_scale_p, last_scale_d)) {
        info->polished = 1;
        info->status = MAGMPC_STATUS_SOLVED;
    }
    /* The tightened tolerances are only a means to a polish: meeting the settings' own is success. */
    if (info->status == MAGMPC_STATUS_MAX_ITERATIONS && magmpc_admm_converged(info, settings, last_scale_p, last_scale_d))
        info->status = MAGMPC_STATUS_SOLVED;
    info->rho = w->rho;
    w->warm = info->status == MAGMPC_STATUS_SOLVED || info->status == MAGMPC_STATUS_MAX_ITERATIONS;
    return info->status;
}

#endif /* MAGMPC_MPC_ADMM_IMPL_H */
