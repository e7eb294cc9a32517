/*
 * magmpc runtime, ADMM: the iteration (OSQP's splitting, Stellato et al. 2020, with the dynamics kept as hard
 * equalities) on the stage-wise QP of magmpc/qp/problem.h:
 *   z̃ = argmin ½zᵀHz + σ/2‖z − z‖² + Σ_i ρ_i/2 (c_iᵀz − v_i + y_i/ρ_i)²   s.t. dynamics   (Riccati)
 *   z ← αz̃ + (1−α)z,  v ← Π(αCz̃ + (1−α)v + y/ρ),  y ← y + ρ(αCz̃ + (1−α)v_old − v)
 * Soft rows replace the projection Π by the proximal map of the exact penalty w·dist(·, [l, u]); the
 * terminal ellipsoid's rows are projected as a group onto the ball ‖v‖ ≤ √α. Rows with no finite bound get
 * ρ_i = 0 and are skipped; equality rows get ρ_i = 1e3·ρ. Also here: warm start (the shifted previous
 * solution), cold start, and the bookkeeping of the duals between checks.
 */
#ifndef MAGMPC_ADMM_ITERATION_H
#define MAGMPC_ADMM_ITERATION_H

#include "magmpc/admm/scaling.h"
#include "magmpc/qp/cross.h"
#include "magmpc/qp/riccati.h"

/* Ratio of the ρ of an equality row to that of an inequality row (as OSQP). */
#define MAGMPC_RHO_EQUALITY_SCALE MAGMPC_R(1e3)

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


/* ρ of one row for the penalty ρ: 0 for a row without bounds (inert), 1e3·ρ for an equality row. */
static magmpc_real magmpc_admm_row_rho(magmpc_real rho, magmpc_real lo, magmpc_real hi) {
    if (magmpc_row_is_inert(lo, hi)) return MAGMPC_R(0.0);
    return lo == hi ? MAGMPC_RHO_EQUALITY_SCALE * rho : rho;
}


/* ρ_r of every row of stage k for the current ρ and bounds; `weighted` applies the preconditioner's E_r²
   (the ellipsoid group shares its smallest: the ball projection needs one ρ). */
static void magmpc_admm_stage_rho(MAGMPC_WS_T* w, int k, int weighted) {
    int r;
    for (r = 0; r < MAGMPC_NCU; ++r) w->factors.weight_u[k][r] = magmpc_admm_row_rho(w->iterate.rho, w->qp.lu[k][r], w->qp.uu[k][r]);
    for (r = 0; r < MAGMPC_NCX; ++r) w->factors.weight_x[k][r] = magmpc_admm_row_rho(w->iterate.rho, w->qp.lx[k][r], w->qp.ux[k][r]);
    if (MAGMPC_SCALING_ITERATIONS == 0 || !weighted) return;
    {
        magmpc_real group = MAGMPC_INFINITY_BOUND;
        for (r = 0; r < MAGMPC_NCU; ++r) w->factors.weight_u[k][r] *= magmpc_admm_input_row_weight(w, k, r);
        for (r = 0; r < MAGMPC_NCX; ++r) {
            const magmpc_real weight = magmpc_admm_row_weight(MAGMPC_NX, w->qp.G[k][r], w->scaling.x);
            if (magmpc_qp_is_ellipsoid_row(k, r)) group = magmpc_min(group, weight);
            else w->factors.weight_x[k][r] *= weight;
        }
        for (r = 0; r < MAGMPC_NCX; ++r)
            if (magmpc_qp_is_ellipsoid_row(k, r)) w->factors.weight_x[k][r] *= group;
    }
}


/* Linear terms of stage k's step: ru = r_k − σu_k + Fᵀ(y − ρv), qx = q_k − σx_{k+1} + Gᵀ(y − ρv) (r, q: the cost's). Inert rows (ρ = 0)
   skip unless they carry a fixed multiplier (a violated soft row while polishing: its y = ±weight). */
static void magmpc_admm_linear_terms(const MAGMPC_WS_T* w, magmpc_real sigma, int k, magmpc_real* ru,
                                     magmpc_real* qx) {
    int i, r;
    MAGMPC_UNROLL for (i = 0; i < MAGMPC_NU; ++i) ru[i] = -sigma * w->iterate.u[k][i];
    MAGMPC_UNROLL for (i = 0; i < MAGMPC_NX; ++i) qx[i] = -sigma * w->iterate.x[k][i];
#if MAGMPC_LINEAR_COST
    MAGMPC_UNROLL for (i = 0; i < MAGMPC_NU; ++i) ru[i] += w->qp.r[k][i];
    MAGMPC_UNROLL for (i = 0; i < MAGMPC_NX; ++i) qx[i] += w->qp.q[k][i];
#endif
    MAGMPC_UNROLL for (r = 0; r < MAGMPC_NCU; ++r) {
        const magmpc_real rho = w->factors.weight_u[k][r];
        if (rho == MAGMPC_R(0.0) && (!MAGMPC_SOFT_ROWS || w->iterate.yu[k][r] == MAGMPC_R(0.0))) continue;
        MAGMPC_UNROLL for (i = 0; i < MAGMPC_NU; ++i) ru[i] += w->qp.F[k][r][i] * (w->iterate.yu[k][r] - rho * w->iterate.vu[k][r]);
    }
    MAGMPC_UNROLL for (r = 0; r < MAGMPC_NCX; ++r) {
        const magmpc_real rho = w->factors.weight_x[k][r];
        if (rho == MAGMPC_R(0.0) && (!MAGMPC_SOFT_ROWS || w->iterate.yx[k][r] == MAGMPC_R(0.0))) continue;
        MAGMPC_UNROLL for (i = 0; i < MAGMPC_NX; ++i) qx[i] += w->qp.G[k][r][i] * (w->iterate.yx[k][r] - rho * w->iterate.vx[k][r]);
    }
}


/* The step's factorisation for the current ρ: each row's ρ_r, then the Riccati factors. `weighted`: the rows' ρ
   carry the preconditioner's weights (not while polishing). Returns 0 on failure. */
static int magmpc_admm_factor(MAGMPC_WS_T* w, const magmpc_qp_costs* c, magmpc_real sigma, int weighted) {
    magmpc_real sigma_u[MAGMPC_NU], sigma_x[MAGMPC_NX];
    int k;
    for (k = 0; k < MAGMPC_NU; ++k) sigma_u[k] = sigma;
    for (k = 0; k < MAGMPC_NX; ++k) sigma_x[k] = sigma;
    for (k = 0; k < MAGMPC_N; ++k) magmpc_admm_stage_rho(w, k, weighted);
    return magmpc_riccati_factor(w, c, sigma_u, sigma_x);
}

/* The equality-constrained step z̃: the linear terms of every stage, then the Riccati solve. */
MAGMPC_NOINLINE static void magmpc_admm_step(MAGMPC_WS_T* w, magmpc_real sigma) {
    int k;
    for (k = 0; k < MAGMPC_N; ++k) magmpc_admm_linear_terms(w, sigma, k, w->scratch.step.d[k], w->scratch.step.s[k]);
#if MAGMPC_CROSS
    /* a coupled row's E_kᵀ(y − ρv) is the linear term of x_k: the stage before's state (x_0's is data) */
    for (k = 1; k < MAGMPC_N; ++k) {
        magmpc_real t[MAGMPC_NCU];
        int r;
        for (r = 0; r < MAGMPC_NCU; ++r) t[r] = w->iterate.yu[k][r] - w->factors.weight_u[k][r] * w->iterate.vu[k][r];
        magmpc_qp_cross_rows_t(w, k, t, w->scratch.step.s[k - 1]);
    }
#endif
    magmpc_riccati_solve(w, 1);
}

/* The row values of stage k at the iterate: cu = F_k u_k (+ E_k x_k), cx = G_k x_{k+1}. */
static inline void magmpc_admm_row_values(const MAGMPC_WS_T* w, int k, magmpc_real* cu, magmpc_real* cx) {
    magmpc_mv(MAGMPC_NCU, MAGMPC_NU, &w->qp.F[k][0][0], w->iterate.u[k], cu);
    magmpc_qp_cross_rows(w, k, MAGMPC_QP_START(w->iterate.x, k, w->qp.x0), cu);
    magmpc_mv(MAGMPC_NCX, MAGMPC_NX, &w->qp.G[k][0][0], w->iterate.x[k], cx);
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
static void magmpc_admm_update_ellipsoid(MAGMPC_WS_T* w, const magmpc_qp_costs* c, const magmpc_real* cx,
                                         magmpc_real alpha, magmpc_real* gap) {
    enum { E0 = MAGMPC_ELLIPSOID_FIRST, NE = MAGMPC_ELLIPSOID_COUNT > 0 ? MAGMPC_ELLIPSOID_COUNT : 1 };
    const int k = MAGMPC_N - 1;
    const magmpc_real rho = w->factors.weight_x[k][E0];
    magmpc_real t[NE];
    int i;
    if (rho == MAGMPC_R(0.0)) return;
    for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i)
        t[i] = alpha * cx[E0 + i] + (MAGMPC_R(1.0) - alpha) * w->iterate.vx[k][E0 + i] + w->iterate.yx[k][E0 + i] / rho;
    magmpc_admm_ball_update(t, c->ellipsoid_radius, rho, &w->iterate.vx[k][E0], &w->iterate.yx[k][E0]);
    for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i) *gap = magmpc_max(*gap, MAGMPC_FABS(cx[E0 + i] - w->iterate.vx[k][E0 + i]));
}


/* z ← αz̃ + (1−α)z and the splitting/dual update of every row. Returns max |Cz̃ − v| over the rows. */
static magmpc_real magmpc_admm_update(MAGMPC_WS_T* w, const magmpc_qp_costs* c, magmpc_real alpha) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    const magmpc_real beta = MAGMPC_R(1.0) - alpha;
    magmpc_real cu[NCU];
    magmpc_real cx[NCX];
    magmpc_real gap = MAGMPC_R(0.0);
    int k, i, r;
    /* The input and the state rows are written out separately rather than through one helper: this is
       the innermost loop of every iteration, and the helper costs instructions on the M4F (BENCHMARKS.md). */
    for (k = 0; k < N; ++k) {
        magmpc_mv(NCU, NU, &w->qp.F[k][0][0], w->scratch.step.u[k], cu);
        magmpc_qp_cross_rows(w, k, MAGMPC_QP_START(w->scratch.step.x, k, w->qp.x0), cu); /* z̃'s x_k (x_0: data) */
        magmpc_mv(NCX, NX, &w->qp.G[k][0][0], w->scratch.step.x[k], cx);
        MAGMPC_UNROLL for (r = 0; r < NCU; ++r) {
            const magmpc_real rho = w->factors.weight_u[k][r];
            if (rho == MAGMPC_R(0.0)) {
                w->iterate.vu[k][r] = cu[r]; /* y stays: 0, or a violated soft row's fixed ±weight while polishing */
                if (!MAGMPC_SOFT_ROWS) w->iterate.yu[k][r] = MAGMPC_R(0.0); /* (without soft rows: kept 0 here) */
            } else {
                magmpc_admm_update_row(alpha * cu[r] + beta * w->iterate.vu[k][r], w->qp.lu[k][r], w->qp.uu[k][r], rho, c->soft_u[r],
                                       &w->iterate.vu[k][r], &w->iterate.yu[k][r]);
                gap = magmpc_max(gap, MAGMPC_FABS(cu[r] - w->iterate.vu[k][r]));
            }
        }
        MAGMPC_UNROLL for (r = 0; r < NCX; ++r) {
            const magmpc_real rho = w->factors.weight_x[k][r];
            if (magmpc_qp_is_ellipsoid_row(k, r)) continue; /* a group, below */
            if (rho == MAGMPC_R(0.0)) {
                w->iterate.vx[k][r] = cx[r];
                if (!MAGMPC_SOFT_ROWS) w->iterate.yx[k][r] = MAGMPC_R(0.0);
            } else {
                magmpc_admm_update_row(alpha * cx[r] + beta * w->iterate.vx[k][r], w->qp.lx[k][r], w->qp.ux[k][r], rho, c->soft_x[r],
                                       &w->iterate.vx[k][r], &w->iterate.yx[k][r]);
                gap = magmpc_max(gap, MAGMPC_FABS(cx[r] - w->iterate.vx[k][r]));
            }
        }
        if (MAGMPC_ELLIPSOID_COUNT > 0 && k == N - 1) magmpc_admm_update_ellipsoid(w, c, cx, alpha, &gap);
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) w->iterate.u[k][i] = alpha * w->scratch.step.u[k][i] + beta * w->iterate.u[k][i];
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->iterate.x[k][i] = alpha * w->scratch.step.x[k][i] + beta * w->iterate.x[k][i];
    }
    return gap;
}


/* Rows that constrain nothing in this solve carry no multiplier: a warm start can bring one from a solve in
   which they did (an obstacle slot now empty, a bound removed), and an inert row with y ≠ 0 would act as a
   fixed multiplier in the step. */
static void magmpc_admm_clear_inert_duals(MAGMPC_WS_T* w) {
    int k, r;
    for (k = 0; k < MAGMPC_N; ++k) {
        for (r = 0; r < MAGMPC_NCU; ++r)
            if (magmpc_row_is_inert(w->qp.lu[k][r], w->qp.uu[k][r])) w->iterate.yu[k][r] = MAGMPC_R(0.0);
        for (r = 0; r < MAGMPC_NCX; ++r)
            if (magmpc_row_is_inert(w->qp.lx[k][r], w->qp.ux[k][r])) w->iterate.yx[k][r] = MAGMPC_R(0.0);
    }
}


/* Keeps y for the next check's dual step. */
static void magmpc_admm_snapshot_duals(MAGMPC_WS_T* w) {
    int k, r;
    for (k = 0; k < MAGMPC_N; ++k) {
        for (r = 0; r < MAGMPC_NCU; ++r) w->certificate.yu[k][r] = w->iterate.yu[k][r];
        for (r = 0; r < MAGMPC_NCX; ++r) w->certificate.yx[k][r] = w->iterate.yx[k][r];
    }
}


/* Shifts the previous solution one stage forward (warm start); the last stage repeats. */
static void magmpc_admm_shift(MAGMPC_WS_T* w) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    int k, i;
    for (k = 0; k + 1 < N; ++k) {
        for (i = 0; i < NU; ++i) w->iterate.u[k][i] = w->iterate.u[k + 1][i];
        for (i = 0; i < NX; ++i) w->iterate.x[k][i] = w->iterate.x[k + 1][i];
        for (i = 0; i < NCU; ++i) {
            w->iterate.vu[k][i] = w->iterate.vu[k + 1][i];
            w->iterate.yu[k][i] = w->iterate.yu[k + 1][i];
        }
        for (i = 0; i < NCX; ++i) {
            w->iterate.vx[k][i] = w->iterate.vx[k + 1][i];
            w->iterate.yx[k][i] = w->iterate.yx[k + 1][i];
        }
    }
}


MAGMPC_COLD static void magmpc_admm_cold_start(MAGMPC_WS_T* w) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    int k, i;
    for (k = 0; k < N; ++k) {
        for (i = 0; i < NU; ++i) w->iterate.u[k][i] = MAGMPC_R(0.0);
        for (i = 0; i < NX; ++i) w->iterate.x[k][i] = MAGMPC_R(0.0);
        for (i = 0; i < NCU; ++i) w->iterate.vu[k][i] = w->iterate.yu[k][i] = w->certificate.yu[k][i] = MAGMPC_R(0.0);
        for (i = 0; i < NCX; ++i) w->iterate.vx[k][i] = w->iterate.yx[k][i] = w->certificate.yx[k][i] = MAGMPC_R(0.0);
    }
}

#endif /* MAGMPC_ADMM_ITERATION_H */
