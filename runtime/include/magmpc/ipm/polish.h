/*
 * magmpc runtime, interior point: polishing. Near the optimum the interior-point iterate tells the active set
 * apart (an active side's slack is far below its multiplier) long before its own digits run out: in float32
 * the row weights multiplier/slack grow past what the Riccati step can resolve, and the last iterations gain
 * nothing. So the equality-constrained QP on that active set is solved instead — a few method-of-multipliers
 * steps, each a Newton step of the augmented Lagrangian on the Riccati step with a moderate penalty on the
 * active rows (a violated soft row enters as its fixed multiplier ±w) — and its point is kept only when it
 * passes on its own: the hard rows met, every multiplier right for its row (magmpc/qp/optimality.h), the
 * reduced gradient within the tolerance. Each step is iterative refinement in mixed precision: the point (u and
 * the states rolled out from it) and the Lagrangian's reduced gradient are kept and summed wide
 * (magmpc/qp/wide.h), the step is solved in the working precision. In float32 the gradient's own rounding,
 * ε·‖Hz‖ summed through the costates, divided by the smallest curvature of an ill-conditioned horizon, was the
 * error of the inputs (up to 1e-2 at N ≥ 10); summed wide it no longer is. Why ADMM has a polisher of its own:
 * magmpc/admm/polish.h.
 */
#ifndef MAGMPC_IPM_POLISH_H
#define MAGMPC_IPM_POLISH_H

#include <float.h>

#include "magmpc/ipm/stage.h"
#include "magmpc/qp/optimality.h"
#include "magmpc/qp/riccati.h"
#include "magmpc/qp/wide.h"

/* Penalty on the active rows: float32 keeps it where the Riccati pivots keep their digits, and may end with a few
   steps at a lower one: the update y ← y + ρ(c z − b) passes the rounding of c z times ρ to the multipliers. */
#if MAGMPC_REAL_IS_FLOAT
#define MAGMPC_IPM_POLISH_RHO MAGMPC_R(1e4)
#define MAGMPC_IPM_POLISH_RHO_MAX MAGMPC_R(1e6)
#define MAGMPC_IPM_POLISH_RHO_FINAL MAGMPC_R(1e2)
#else
#define MAGMPC_IPM_POLISH_RHO MAGMPC_R(1e7)
#define MAGMPC_IPM_POLISH_RHO_MAX MAGMPC_R(1e9)
#endif
/* How far past its weight an active soft row's multiplier may be (relative): the rounding of a degenerate row,
   one at its bound with the multiplier at its weight, not a wrong active set (magmpc_ipm_polish_measure_row). */
#if MAGMPC_REAL_IS_FLOAT
#define MAGMPC_IPM_POLISH_SOFT_EXCESS MAGMPC_R(1e-4)
#else
#define MAGMPC_IPM_POLISH_SOFT_EXCESS MAGMPC_R(1e-6)
#endif
/* A polished point is meant to be exact on its active set: its residuals (summed wide, in either precision) must
   beat the tolerances by this factor. */
#define MAGMPC_IPM_POLISH_ACCEPT MAGMPC_R(0.1)
/* The first polish is tried once μ ≤ this · max(1, |objective|) (and the residuals within their tolerances):
   the active set is told apart by then, most digits of the iteration's end are not. */
#define MAGMPC_IPM_POLISH_FROM MAGMPC_R(1e-4)
/* Method-of-multipliers steps at most per round, and rounds at most (the first on the iterate's active set,
   the others after correcting it, one released row at a time: at long horizons the iterate's active set can
   hold a few rows whose multipliers push away); the early try takes fewer (the iteration goes on after it). */
#define MAGMPC_IPM_POLISH_ITERATIONS 10
#define MAGMPC_IPM_POLISH_ROUNDS 8
#define MAGMPC_IPM_POLISH_EARLY_ROUNDS 2

enum { MAGMPC_IPM_FREE = 0, MAGMPC_IPM_ACTIVE = 1, MAGMPC_IPM_FIXED = 2 };

/* A row's polishing mode, multiplier and bound from the iterate, into its scratch. */
MAGMPC_COLD static void magmpc_ipm_polish_row(const magmpc_ipm_row* row) {
    const magmpc_real* q = row->q;
    magmpc_real* p = row->p;
    const magmpc_real y = (row->sides.hi ? q[MAGMPC_IPM_Z_HI] : MAGMPC_R(0.0)) - (row->sides.lo ? q[MAGMPC_IPM_Z_LO] : MAGMPC_R(0.0));
    p[MAGMPC_IPM_POLISH_MODE] = MAGMPC_IPM_FREE;
    p[MAGMPC_IPM_POLISH_Y] = MAGMPC_R(0.0);
    p[MAGMPC_IPM_POLISH_B] = MAGMPC_R(0.0);
    if (!row->sides.lo && !row->sides.hi) return;
    /* slack against multiplier, each in its own units (ρ, η) */
    if (row->sides.t && !row->hard && q[MAGMPC_IPM_T] * row->dual * row->inv_scale > magmpc_ipm_z_t(row->sides, row->weight, q)) {
        /* Violated: the penalty's gradient is the constant ±w there. */
        p[MAGMPC_IPM_POLISH_MODE] = MAGMPC_IPM_FIXED;
        p[MAGMPC_IPM_POLISH_Y] = y > MAGMPC_R(0.0) ? row->weight : -row->weight;
    } else if (row->sides.lo && q[MAGMPC_IPM_S_LO] * row->dual * row->inv_scale < q[MAGMPC_IPM_Z_LO]) {
        p[MAGMPC_IPM_POLISH_MODE] = MAGMPC_IPM_ACTIVE;
        p[MAGMPC_IPM_POLISH_Y] = y;
        p[MAGMPC_IPM_POLISH_B] = row->lo;
    } else if (row->sides.hi && q[MAGMPC_IPM_S_HI] * row->dual * row->inv_scale < q[MAGMPC_IPM_Z_HI]) {
        p[MAGMPC_IPM_POLISH_MODE] = MAGMPC_IPM_ACTIVE;
        p[MAGMPC_IPM_POLISH_Y] = y;
        p[MAGMPC_IPM_POLISH_B] = row->hi;
    }
}

/* The wide input u_k: iterate.u its rounding, refine.rhs_u the rest. */
static MAGMPC_INLINE magmpc_wide magmpc_ipm_polish_u(const MAGMPC_WS_T* w, int k, int i) {
    magmpc_wide u;
    u.hi = w->iterate.u[k][i];
    u.lo = w->refine.rhs_u[k][i];
    return u;
}

/* x ← the rollout of the inputs from x0 in the wide type (magmpc/qp/wide.h): iterate.x holds its rounding,
   refine.rhs_x the rest, so that the states meet the dynamics to twice the working precision. */
static void magmpc_ipm_polish_rollout(MAGMPC_WS_T* w) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU };
    magmpc_wide prev[NX], next[NX];
    int k, i, j;
    MAGMPC_UNROLL for (i = 0; i < NX; ++i) prev[i] = magmpc_wide_of(w->qp.x0[i]);
    for (k = 0; k < N; ++k) {
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) {
            next[i] = magmpc_wide_of(MAGMPC_R(0.0));
            MAGMPC_UNROLL for (j = 0; j < NX; ++j) next[i] = magmpc_wide_mac_wide(next[i], prev[j], w->qp.A[k][i][j]);
            MAGMPC_UNROLL for (j = 0; j < NU; ++j) next[i] = magmpc_wide_mac_wide(next[i], magmpc_ipm_polish_u(w, k, j), w->qp.B[k][i][j]);
        }
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) {
            prev[i] = magmpc_wide_normalise(next[i]);
            w->iterate.x[k][i] = prev[i].hi;
            w->refine.rhs_x[k][i] = prev[i].lo;
        }
    }
}

/* The wide state x_{k+1} of the rollout. */
static MAGMPC_INLINE magmpc_wide magmpc_ipm_polish_x(const MAGMPC_WS_T* w, int k, int i) {
    magmpc_wide x;
    x.hi = w->iterate.x[k][i];
    x.lo = w->refine.rhs_x[k][i];
    return x;
}


/* The wide start state x_k of stage k (x_0 given). */
static MAGMPC_INLINE magmpc_wide magmpc_ipm_polish_start(const MAGMPC_WS_T* w, int k, int i) {
    return k > 0 ? magmpc_ipm_polish_x(w, k - 1, i) : magmpc_wide_of(w->qp.x0[i]);
}

/* Row r's value of stage k, wide. */
static magmpc_wide magmpc_ipm_polish_value(const MAGMPC_WS_T* w, int k, int r) {
    magmpc_wide v = magmpc_wide_of(MAGMPC_R(0.0));
    int j;
    if (r < MAGMPC_NCU) {
        MAGMPC_UNROLL for (j = 0; j < MAGMPC_NU; ++j) v = magmpc_wide_mac_wide(v, magmpc_ipm_polish_u(w, k, j), w->qp.F[k][r][j]);
#if MAGMPC_CROSS
        if (r >= MAGMPC_COUPLED_U_FIRST)
            MAGMPC_UNROLL for (j = 0; j < MAGMPC_NX; ++j) v = magmpc_wide_mac_wide(v, magmpc_ipm_polish_start(w, k, j), MAGMPC_QP_E(w, k, r)[j]);
#endif
    } else {
        MAGMPC_UNROLL for (j = 0; j < MAGMPC_NX; ++j) v = magmpc_wide_mac_wide(v, magmpc_ipm_polish_x(w, k, j), w->qp.G[k][r - MAGMPC_NCU][j]);
    }
    return v;
}

/* An active row's distance c z − b from the bound it is held at, summed wide. */
static magmpc_real magmpc_ipm_polish_distance(const MAGMPC_WS_T* w, int k, int r, const magmpc_real* p) {
    return magmpc_wide_round(magmpc_wide_sub_real(magmpc_ipm_polish_value(w, k, r), p[MAGMPC_IPM_POLISH_B]));
}

/* What the polished point measures. */
typedef struct magmpc_ipm_check {
    magmpc_real primal;    /* largest violation of a hard row, or distance of an active row from its bound */
    magmpc_real dual;      /* ‖reduced gradient of the Lagrangian‖∞ */
    magmpc_real scale_p;   /* largest |row value| / ρ */
    magmpc_real scale_d;   /* largest entry of Hz and of Cᵀy */
    magmpc_real objective; /* ½zᵀHz + Σ w·dist(c z, [lo, hi]) over the soft rows */
    int rows_ok;           /* every row's multiplier right for its value */
} magmpc_ipm_check;

/* One row judged on its own at value v with the multiplier y (magmpc_ipm_polish_check). */
MAGMPC_COLD static void magmpc_ipm_polish_measure_row(const magmpc_ipm_row* row, magmpc_wide v, magmpc_real y, magmpc_real tol, magmpc_ipm_check* m) {
    const magmpc_real* p = row->p;
    const magmpc_real value = magmpc_wide_round(v);
    const magmpc_real below = row->sides.lo ? magmpc_wide_round(magmpc_wide_sub_real(v, row->lo)) : MAGMPC_INFINITY_BOUND;
    const magmpc_real above = row->sides.hi ? magmpc_wide_round(magmpc_wide_sub_real(v, row->hi)) : -MAGMPC_INFINITY_BOUND;
    const magmpc_real outside = magmpc_max(MAGMPC_R(0.0), magmpc_max(-below, above));
    if (!row->sides.lo && !row->sides.hi) return;
    {
        /* the row in its own units (ρ, η: magmpc/ipm/scale.h) */
        const magmpc_real inv_scale = row->inv_scale, inv_dual = MAGMPC_R(1.0) / row->dual;
        m->scale_p = magmpc_max(m->scale_p, MAGMPC_FABS(value) * inv_scale); /* an active bound is v */
        if (p[MAGMPC_IPM_POLISH_MODE] == MAGMPC_IPM_ACTIVE)
            m->primal = magmpc_max(m->primal, MAGMPC_FABS(p[MAGMPC_IPM_POLISH_B] == row->hi && row->sides.hi ? above : below) * inv_scale);
        if (row->hard) m->primal = magmpc_max(m->primal, outside * inv_scale);
        m->rows_ok = m->rows_ok &&
                     magmpc_qp_row_dual_ok(value * inv_scale, y * inv_dual, row->sides.lo ? row->lo * inv_scale : -MAGMPC_INFINITY_BOUND,
                                           row->sides.hi ? row->hi * inv_scale : MAGMPC_INFINITY_BOUND,
                                           row->hard ? MAGMPC_R(0.0) : row->weight * inv_dual, tol);
        /* A soft row held at its bound with a multiplier past its weight: the penalty cannot hold it there, the
           optimum crosses it. The shared test allows MAGMPC_SOFT_SATURATION_TOL (ADMM's multipliers are noisier);
           the polish's are exact, and that allowance was a point 1e-3 off (tests/crosscheck/test_coupled_rows.cpp). */
        if (!row->hard && p[MAGMPC_IPM_POLISH_MODE] == MAGMPC_IPM_ACTIVE &&
            MAGMPC_FABS(y) > (MAGMPC_R(1.0) + MAGMPC_IPM_POLISH_SOFT_EXCESS) * row->weight)
            m->rows_ok = 0;
    }
    if (!row->hard) m->objective += row->weight * outside;
}

/*
 * The reduced gradient of the Lagrangian at the rolled-out iterate (magmpc_ipm_polish_rollout), every sum wide:
 * the rows' multipliers are their polishing y — plus ρ(c z − b) on the active rows when augmented (POLISH_D, the gradient
 * of the augmented Lagrangian ½zᵀHz + Σ_active (y (c z − b) + ρ/2 (c z − b)²) + Σ_fixed y c z) — and the
 * costates run backwards through the dynamics. Its rounding goes to scratch.step.d, with step.s = 0: the Riccati
 * solve of it is the Newton step (the step depends on the gradient only through its reduced form, x_0 being
 * fixed), and each solve corrects the rounding of the last. Returns its ∞-norm; with m, measures the point.
 */
static magmpc_real magmpc_ipm_polish_residual(MAGMPC_WS_T* w, const magmpc_qp_costs* c, int augmented, magmpc_real tol, magmpc_ipm_check* m) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    magmpc_wide lambda[NX], next[NX];
    magmpc_real y[NCU + NCX];
#if MAGMPC_CROSS
    magmpc_real y_after[NCU]; /* the next stage's input-row multipliers: x_{k+1} starts that stage */
#endif
    magmpc_real worst = MAGMPC_R(0.0);
    int k, i, j, r;
    MAGMPC_UNROLL for (i = 0; i < NX; ++i) lambda[i] = magmpc_wide_of(MAGMPC_R(0.0));
#if MAGMPC_CROSS
    MAGMPC_UNROLL for (i = 0; i < NCU; ++i) y_after[i] = MAGMPC_R(0.0);
#endif
    if (m) {
        m->primal = m->scale_p = m->scale_d = m->objective = MAGMPC_R(0.0);
        m->rows_ok = 1;
    }
    for (k = N - 1; k >= 0; --k) {
        const magmpc_real* H = k == N - 1 ? &c->P[0][0] : &c->Q[0][0];
        for (r = 0; r < NCU + NCX; ++r) {
            const magmpc_ipm_row row = magmpc_ipm_row_at(w, c, k, r);
            const magmpc_real* p = row.p;
            const magmpc_real mode = p[MAGMPC_IPM_POLISH_MODE];
            y[r] = mode == MAGMPC_IPM_FREE ? MAGMPC_R(0.0) : p[MAGMPC_IPM_POLISH_Y];
            if (augmented && mode == MAGMPC_IPM_ACTIVE) y[r] += p[MAGMPC_IPM_POLISH_RHO_ROW] * p[MAGMPC_IPM_POLISH_D];
            if (m) magmpc_ipm_polish_measure_row(&row, magmpc_ipm_polish_value(w, k, r), y[r], tol, m);
        }
        /* λ_{k+1} ← Q_k x_{k+1} + G_kᵀ y_x + A_{k+1}ᵀ λ_{k+2} */
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) {
            magmpc_wide hx = magmpc_wide_of(MAGMPC_R(0.0)), cy = magmpc_wide_of(MAGMPC_R(0.0));
            MAGMPC_UNROLL for (j = 0; j < NX; ++j) hx = magmpc_wide_mac_wide(hx, magmpc_ipm_polish_x(w, k, j), H[i * NX + j]);
#if MAGMPC_LINEAR_COST
            if (m) m->objective += MAGMPC_R(0.5) * w->qp.q[k][i] * w->iterate.x[k][i]; /* the other ½ with hx's below */
            hx = magmpc_wide_add_real(hx, w->qp.q[k][i]);
#endif
            MAGMPC_UNROLL for (j = 0; j < NCX; ++j) cy = magmpc_wide_mac(cy, w->qp.G[k][j][i], y[NCU + j]);
#if MAGMPC_CROSS
            if (k < N - 1) { /* S u_{k+1} + E_{k+1}ᵀ y_{k+1} */
                MAGMPC_UNROLL for (j = 0; j < NU; ++j) hx = magmpc_wide_mac_wide(hx, magmpc_ipm_polish_u(w, k + 1, j), c->S[i][j]);
                for (j = MAGMPC_COUPLED_U_FIRST; j < NCU; ++j) cy = magmpc_wide_mac(cy, MAGMPC_QP_E(w, k + 1, j)[i], y_after[j]);
            }
#endif
            if (m) {
                const magmpc_real hxi = magmpc_wide_round(hx);
                m->objective += MAGMPC_R(0.5) * w->iterate.x[k][i] * hxi;
                m->scale_d = magmpc_max(m->scale_d, magmpc_max(MAGMPC_FABS(hxi), MAGMPC_FABS(magmpc_wide_round(cy))));
            }
            next[i] = magmpc_wide_add(hx, cy);
            if (k < N - 1) MAGMPC_UNROLL for (j = 0; j < NX; ++j) next[i] = magmpc_wide_mac_wide(next[i], lambda[j], w->qp.A[k + 1][j][i]);
        }
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) {
            lambda[i] = next[i];
            w->scratch.step.s[k][i] = MAGMPC_R(0.0);
        }
        /* the inputs' reduced gradient R u_k + F_kᵀ y_u + B_kᵀ λ_{k+1} */
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) {
            magmpc_wide hu = magmpc_wide_of(MAGMPC_R(0.0)), cy = magmpc_wide_of(MAGMPC_R(0.0)), g;
            MAGMPC_UNROLL for (j = 0; j < NU; ++j) hu = magmpc_wide_mac_wide(hu, magmpc_ipm_polish_u(w, k, j), c->R[i][j]);
#if MAGMPC_LINEAR_COST
            if (m) m->objective += MAGMPC_R(0.5) * w->qp.r[k][i] * w->iterate.u[k][i]; /* the other ½ with hu's below */
            hu = magmpc_wide_add_real(hu, w->qp.r[k][i]);
#endif
            MAGMPC_UNROLL for (j = 0; j < NCU; ++j) cy = magmpc_wide_mac(cy, w->qp.F[k][j][i], y[j]);
#if MAGMPC_CROSS
            { /* Sᵀ x_k; its cost x_kᵀ S u_k is ½ with hu's below and ½ with the stage before's hx (x_0's: here) */
                magmpc_wide sx = magmpc_wide_of(MAGMPC_R(0.0));
                MAGMPC_UNROLL for (j = 0; j < NX; ++j) sx = magmpc_wide_mac_wide(sx, magmpc_ipm_polish_start(w, k, j), c->S[j][i]);
                if (m && k == 0) m->objective += MAGMPC_R(0.5) * w->iterate.u[k][i] * magmpc_wide_round(sx);
                hu = magmpc_wide_add(hu, sx);
            }
#endif
            if (m) {
                const magmpc_real hui = magmpc_wide_round(hu);
                m->objective += MAGMPC_R(0.5) * w->iterate.u[k][i] * hui;
                m->scale_d = magmpc_max(m->scale_d, magmpc_max(MAGMPC_FABS(hui), MAGMPC_FABS(magmpc_wide_round(cy))));
            }
            g = magmpc_wide_add(hu, cy);
            MAGMPC_UNROLL for (j = 0; j < NX; ++j) g = magmpc_wide_mac_wide(g, lambda[j], w->qp.B[k][j][i]);
            w->scratch.step.d[k][i] = magmpc_wide_round(g);
            worst = magmpc_max(worst, MAGMPC_FABS(w->scratch.step.d[k][i]));
        }
#if MAGMPC_CROSS
        MAGMPC_UNROLL for (i = 0; i < NCU; ++i) y_after[i] = y[i];
#endif
    }
    if (m) m->dual = worst;
    return worst;
}

/* Measures the polished point (*m) and returns 1 when it passes: every row's multiplier right, the residuals
   within MAGMPC_IPM_POLISH_ACCEPT times their tolerances. Called after magmpc_ipm_polish_solve, whose point is
   rolled out already. */
MAGMPC_COLD static int magmpc_ipm_polish_accept(MAGMPC_WS_T* w, const magmpc_qp_costs* c, const MAGMPC_SETTINGS_T* settings, magmpc_ipm_check* m) {
    (void)magmpc_ipm_polish_residual(w, c, 0, MAGMPC_IPM_POLISH_ACCEPT * settings->eps_abs, m);
    return m->rows_ok && magmpc_is_finite(m->dual) && magmpc_is_finite(m->objective) &&
           m->primal <= MAGMPC_IPM_POLISH_ACCEPT * (settings->eps_abs + settings->eps_rel * m->scale_p) &&
           m->dual <= MAGMPC_IPM_POLISH_ACCEPT * (settings->eps_abs * w->scale.dual + settings->eps_rel * m->scale_d);
}

/* The rows' penalty weights: each active row's own ρ, 0 elsewhere. */
MAGMPC_COLD static void magmpc_ipm_polish_weights(MAGMPC_WS_T* w, const magmpc_qp_costs* c) {
    int k, r;
    for (k = 0; k < MAGMPC_N; ++k)
        for (r = 0; r < MAGMPC_NCU + MAGMPC_NCX; ++r) {
            const magmpc_ipm_row row = magmpc_ipm_row_at(w, c, k, r);
            const magmpc_real weight = row.p[MAGMPC_IPM_POLISH_MODE] == MAGMPC_IPM_ACTIVE ? row.p[MAGMPC_IPM_POLISH_RHO_ROW] : MAGMPC_R(0.0);
            if (r < MAGMPC_NCU) w->factors.weight_u[k][r] = weight;
            else w->factors.weight_x[k][r - MAGMPC_NCU] = weight;
        }
}

/*
 * The method of multipliers on the current modes, every active row starting at penalty rho: Newton steps of the
 * augmented Lagrangian, each followed by y ← y + ρ(c z − b) on the active rows, until the active rows are met
 * and the gradient stops shrinking. A row whose distance from its bound does not halve in a step is stiff
 * (its multiplier converges at the rate 1/(1 + ρ c H⁻¹cᵀ)): its ρ grows tenfold, up to MAGMPC_IPM_POLISH_RHO_MAX,
 * and the step is factored again. Returns 0 on a factorisation failure or a non-finite point.
 */
static int magmpc_ipm_polish_solve(MAGMPC_WS_T* w, const magmpc_qp_costs* c, const MAGMPC_SETTINGS_T* settings, magmpc_real rho) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    magmpc_real gap = MAGMPC_INFINITY_BOUND, gap_last = MAGMPC_INFINITY_BOUND, grad_prev = MAGMPC_INFINITY_BOUND;
    int k, i, r, it, stiff = 1;
    for (k = 0; k < N; ++k)
        for (r = 0; r < NCU + NCX; ++r) {
            const magmpc_ipm_row row = magmpc_ipm_row_at(w, c, k, r);
            row.p[MAGMPC_IPM_POLISH_RHO_ROW] = rho * row.dual * row.inv_scale; /* ρ in the row's units: η/ρ */
            row.p[MAGMPC_IPM_POLISH_GAP] = MAGMPC_INFINITY_BOUND;
        }
    magmpc_ipm_polish_rollout(w);
    for (k = 0; k < N; ++k)
        for (r = 0; r < NCU + NCX; ++r) {
            const magmpc_ipm_row row = magmpc_ipm_row_at(w, c, k, r);
            if (row.p[MAGMPC_IPM_POLISH_MODE] == MAGMPC_IPM_ACTIVE)
                row.p[MAGMPC_IPM_POLISH_D] = magmpc_ipm_polish_distance(w, k, r, row.p);
        }
    for (it = 0; it < MAGMPC_IPM_POLISH_ITERATIONS; ++it) {
        magmpc_real grad;
        if (stiff) {
            magmpc_ipm_polish_weights(w, c);
            if (!magmpc_riccati_factor(w, c, w->scale.sigma_u, w->scale.sigma_x)) return 0;
            stiff = 0;
        }
        grad = magmpc_ipm_polish_residual(w, c, 1, MAGMPC_R(0.0), 0);
        if (!magmpc_is_finite(grad)) return 0;
        /* Done when the active rows are met and the gradient is far below its tolerance or stops shrinking (at the
           floor of the point's own precision: summed wide, far below the working precision's). */
        if (gap <= MAGMPC_R(0.01) * settings->eps_abs &&
            (grad <= MAGMPC_R(0.01) * settings->eps_abs * w->scale.dual || !(grad < MAGMPC_R(0.9) * grad_prev)))
            break;
        grad_prev = grad;
        magmpc_riccati_solve(w, 0);
        for (k = 0; k < N; ++k)
            MAGMPC_UNROLL for (i = 0; i < NU; ++i) {
                const magmpc_wide u = magmpc_wide_normalise(magmpc_wide_add_real(magmpc_ipm_polish_u(w, k, i), w->scratch.step.u[k][i]));
                w->iterate.u[k][i] = u.hi;
                w->refine.rhs_u[k][i] = u.lo;
            }
        magmpc_ipm_polish_rollout(w); /* the states from the inputs, not from the step's own rollout */
        gap_last = gap;
        gap = MAGMPC_R(0.0);
        for (k = 0; k < N; ++k) {
            for (r = 0; r < NCU + NCX; ++r) {
                const magmpc_ipm_row row = magmpc_ipm_row_at(w, c, k, r);
                magmpc_real* p = row.p;
                magmpc_real d, g;
                if (p[MAGMPC_IPM_POLISH_MODE] != MAGMPC_IPM_ACTIVE) continue;
                d = p[MAGMPC_IPM_POLISH_D] = magmpc_ipm_polish_distance(w, k, r, p);
                g = d * row.inv_scale;
                p[MAGMPC_IPM_POLISH_Y] += p[MAGMPC_IPM_POLISH_RHO_ROW] * d;
                if (MAGMPC_FABS(g) > MAGMPC_R(0.01) * settings->eps_abs && MAGMPC_FABS(g) > MAGMPC_R(0.5) * p[MAGMPC_IPM_POLISH_GAP] &&
                    p[MAGMPC_IPM_POLISH_RHO_ROW] < MAGMPC_IPM_POLISH_RHO_MAX * row.dual * row.inv_scale) {
                    p[MAGMPC_IPM_POLISH_RHO_ROW] *= MAGMPC_R(10.0);
                    stiff = 1;
                }
                p[MAGMPC_IPM_POLISH_GAP] = MAGMPC_FABS(g);
                gap = magmpc_max(gap, MAGMPC_FABS(g));
            }
        }
        if (!magmpc_is_finite(gap)) return 0;
        /* The active rows stopped closing: on this active set the method of multipliers is not converging (rows
           that cannot all be met, or a penalty at its cap); the round's point goes to the mode correction. */
        if (it >= 2 && gap > settings->eps_abs && gap > MAGMPC_R(0.9) * gap_last) break;
    }
    return 1;
}

/*
 * Corrects the modes from the polished point, as a primal-dual active-set method does: an active row whose
 * multiplier pushes away from its bound is released (a soft one whose multiplier passed ±w is fixed there), a
 * free row the point violates is held at the bound it crosses (a soft one gets its fixed multiplier), a fixed
 * soft row the point no longer violates is held at its bound. Only the active row that pushes away most (in its
 * own units) is released per round: where active rows are dependent (a vertex of the cone, the ω bound and the
 * v bound on two inputs) their multipliers split arbitrarily, and releasing every one that pushes away leaves
 * the point outside the rows it no longer holds. Returns 1 when a mode changed.
 */
MAGMPC_COLD static int magmpc_ipm_polish_correct(MAGMPC_WS_T* w, const magmpc_qp_costs* c, magmpc_real tol) {
    magmpc_real cu[MAGMPC_NCU], cx[MAGMPC_NCX], worst = MAGMPC_R(0.0);
    magmpc_real* release = 0;
    int k, r, changed = 0;
    for (k = 0; k < MAGMPC_N; ++k) {
        magmpc_ipm_row_values(w, k, w->iterate.u[k], MAGMPC_QP_START(w->iterate.x, k, w->qp.x0), w->iterate.x[k], cu, cx);
        for (r = 0; r < MAGMPC_NCU + MAGMPC_NCX; ++r) {
            const magmpc_ipm_row row = magmpc_ipm_row_at(w, c, k, r);
            magmpc_real* p = row.p;
            const magmpc_real v = r < MAGMPC_NCU ? cu[r] : cx[r - MAGMPC_NCU];
            const magmpc_real y = p[MAGMPC_IPM_POLISH_Y];
            const magmpc_real tol_v = tol / row.inv_scale, tol_y = tol * row.dual; /* the row's own units */
            const int at_hi = row.sides.hi && p[MAGMPC_IPM_POLISH_B] == row.hi;
            const int mode = (int)p[MAGMPC_IPM_POLISH_MODE];
            int next = mode;
            if (!row.sides.lo && !row.sides.hi) continue;
            if (mode == MAGMPC_IPM_ACTIVE) {
                if (!row.hard && MAGMPC_FABS(y) > row.weight) next = MAGMPC_IPM_FIXED;
                else if (row.lo != row.hi && (at_hi ? y < -tol_y : y > tol_y) && MAGMPC_FABS(y) / row.dual > worst) {
                    worst = MAGMPC_FABS(y) / row.dual;
                    release = p;
                }
            } else if (mode == MAGMPC_IPM_FREE) {
                if (row.sides.hi && v > row.hi + tol_v) {
                    next = row.hard ? MAGMPC_IPM_ACTIVE : MAGMPC_IPM_FIXED;
                    p[MAGMPC_IPM_POLISH_B] = row.hi;
                    p[MAGMPC_IPM_POLISH_Y] = row.hard ? MAGMPC_R(0.0) : row.weight;
                } else if (row.sides.lo && v < row.lo - tol_v) {
                    next = row.hard ? MAGMPC_IPM_ACTIVE : MAGMPC_IPM_FIXED;
                    p[MAGMPC_IPM_POLISH_B] = row.lo;
                    p[MAGMPC_IPM_POLISH_Y] = row.hard ? MAGMPC_R(0.0) : -row.weight;
                }
            } else if (y > MAGMPC_R(0.0) ? v < row.hi - tol_v : v > row.lo + tol_v) { /* fixed, and back inside */
                next = MAGMPC_IPM_ACTIVE;
                p[MAGMPC_IPM_POLISH_B] = y > MAGMPC_R(0.0) ? row.hi : row.lo;
            }
            if (next == MAGMPC_IPM_FIXED && mode == MAGMPC_IPM_ACTIVE) p[MAGMPC_IPM_POLISH_Y] = y > MAGMPC_R(0.0) ? row.weight : -row.weight;
            if (next == MAGMPC_IPM_FREE) p[MAGMPC_IPM_POLISH_Y] = MAGMPC_R(0.0);
            p[MAGMPC_IPM_POLISH_MODE] = (magmpc_real)next;
            changed |= next != mode;
        }
    }
    if (release) {
        release[MAGMPC_IPM_POLISH_MODE] = MAGMPC_IPM_FREE;
        release[MAGMPC_IPM_POLISH_Y] = MAGMPC_R(0.0);
        changed = 1;
    }
    return changed;
}

/*
 * Polishes the iterate (the interior-point iteration is done; its row scratch is free): the modes from the
 * iterate, the method of multipliers on them, up to MAGMPC_IPM_POLISH_ROUNDS with corrected modes. On success
 * the polished point is the iterate and *m its measures; otherwise the iterate is restored. Returns 1 when kept.
 */
MAGMPC_COLD static int magmpc_ipm_polish(MAGMPC_WS_T* w, const magmpc_qp_costs* c, const MAGMPC_SETTINGS_T* settings, int rounds,
                                         magmpc_ipm_check* m) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    int k, i, r, round, solved = 1, ok;
    m->rows_ok = 0;
    for (k = 0; k < N; ++k) {
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) {
            w->refine.keep_u[k][i] = w->iterate.u[k][i];
            w->refine.rhs_u[k][i] = MAGMPC_R(0.0);
        }
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->refine.keep_x[k][i] = w->iterate.x[k][i];
        for (r = 0; r < NCU + NCX; ++r) {
            const magmpc_ipm_row row = magmpc_ipm_row_at(w, c, k, r);
            magmpc_ipm_polish_row(&row);
        }
    }
    ok = 0;
    for (round = 0; solved && !ok && round < rounds; ++round) {
        if (round > 0 && !magmpc_ipm_polish_correct(w, c, settings->eps_abs)) break;
        solved = magmpc_ipm_polish_solve(w, c, settings, MAGMPC_IPM_POLISH_RHO);
        ok = solved && magmpc_ipm_polish_accept(w, c, settings, m);
    }
#if MAGMPC_REAL_IS_FLOAT
    if (solved && !ok && m->rows_ok && magmpc_is_finite(m->scale_d)) {
        /* The multipliers' rounding noise ρ·ε·|c z| against the dual tolerance: a few more steps at a lower ρ
           where that is what failed (not below MAGMPC_IPM_POLISH_RHO_FINAL: stiff rows would converge too slowly). */
        magmpc_real rho = (settings->eps_abs * w->scale.dual + settings->eps_rel * m->scale_d) /
                          (MAGMPC_R(16.0) * FLT_EPSILON * w->scale.dual * magmpc_max(MAGMPC_R(1.0), m->scale_p));
        rho = magmpc_max(rho, MAGMPC_IPM_POLISH_RHO_FINAL);
        ok = rho < MAGMPC_IPM_POLISH_RHO && magmpc_ipm_polish_solve(w, c, settings, rho) && magmpc_ipm_polish_accept(w, c, settings, m);
    }
#endif
    if (ok) return 1;
    for (k = 0; k < N; ++k) {
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) w->iterate.u[k][i] = w->refine.keep_u[k][i];
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->iterate.x[k][i] = w->refine.keep_x[k][i];
    }
    return 0;
}

#endif /* MAGMPC_IPM_POLISH_H */
