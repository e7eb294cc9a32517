/*
 * magmpc runtime, interior point: polishing. Near the optimum the interior-point iterate tells the active set
 * apart (an active side's slack is far below its multiplier) long before its own digits run out: in float32
 * the row weights multiplier/slack grow past what the Riccati step can resolve, and the last iterations gain
 * nothing. So the equality-constrained QP on that active set is solved instead — a few method-of-multipliers
 * steps, each a Newton step of the augmented Lagrangian on the Riccati step with a moderate penalty on the
 * active rows (a violated soft row enters as its fixed multiplier ±w) — and its point is kept only when it
 * passes on its own: the hard rows met, every multiplier right for its row (magmpc/qp/optimality.h), the
 * reduced gradient within the tolerance. Why ADMM has a polisher of its own: magmpc/admm/polish.h.
 */
#ifndef MAGMPC_IPM_POLISH_H
#define MAGMPC_IPM_POLISH_H

#include <float.h>

#include "magmpc/ipm/stage.h"
#include "magmpc/qp/optimality.h"
#include "magmpc/qp/riccati.h"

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
/* A polished point is meant to be exact on its active set: its residuals must beat the tolerances by this factor
   (in float32 the tolerances already sit a few hundred roundings above the residuals' floor). */
#if MAGMPC_REAL_IS_FLOAT
#define MAGMPC_IPM_POLISH_ACCEPT MAGMPC_R(1.0)
#else
#define MAGMPC_IPM_POLISH_ACCEPT MAGMPC_R(0.1)
#endif
/* The first polish is tried once μ ≤ this · max(1, |objective|) (and the residuals within their tolerances):
   the active set is told apart by then, most digits of the iteration's end are not. */
#define MAGMPC_IPM_POLISH_FROM MAGMPC_R(1e-4)
/* Method-of-multipliers steps at most per round, and rounds at most (the first on the iterate's active set,
   the others after correcting it). */
#define MAGMPC_IPM_POLISH_ITERATIONS 10
#define MAGMPC_IPM_POLISH_ROUNDS 3

enum { MAGMPC_IPM_FREE = 0, MAGMPC_IPM_ACTIVE = 1, MAGMPC_IPM_FIXED = 2 };

/* What the polished point measures. */
typedef struct magmpc_ipm_check {
    magmpc_real primal;    /* largest violation of a hard row, or distance of an active row from its bound */
    magmpc_real dual;      /* ‖reduced gradient of the Lagrangian‖∞ */
    magmpc_real scale_p;   /* largest |row value| / ρ */
    magmpc_real scale_d;   /* largest entry of Hz and of Cᵀy */
    magmpc_real objective; /* ½zᵀHz + Σ w·dist(c z, [lo, hi]) over the soft rows */
    int rows_ok;           /* every row's multiplier right for its value */
} magmpc_ipm_check;

/* A row's polishing mode, multiplier and bound from the iterate, into its scratch. */
static void magmpc_ipm_polish_row(const magmpc_ipm_row* row) {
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

/* The gradient of the augmented Lagrangian ½zᵀHz + Σ_active (y (c z − b) + ρ/2 (c z − b)²) + Σ_fixed y c z at
   the iterate, into scratch.step (d, s): a Riccati solve of it is the Newton step to the minimiser (one step
   for a quadratic, and each step corrects the rounding of the last). */
static void magmpc_ipm_polish_gradient(MAGMPC_WS_T* w, const magmpc_qp_costs* c) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    magmpc_real cu[NCU], cx[NCX], yu[NCU], yx[NCX], tmp_u[NU], tmp_x[NX];
    int k, i, r;
    for (k = 0; k < N; ++k) {
        magmpc_ipm_row_values(w, k, w->iterate.u[k], w->iterate.x[k], cu, cx);
        for (r = 0; r < NCU + NCX; ++r) {
            const magmpc_ipm_row row = magmpc_ipm_row_at(w, c, k, r);
            const magmpc_real* p = row.p;
            const magmpc_real mode = p[MAGMPC_IPM_POLISH_MODE];
            const magmpc_real v = r < NCU ? cu[r] : cx[r - NCU];
            const magmpc_real y = mode == MAGMPC_IPM_ACTIVE   ? p[MAGMPC_IPM_POLISH_Y] + p[MAGMPC_IPM_POLISH_RHO_ROW] * (v - p[MAGMPC_IPM_POLISH_B])
                                  : mode == MAGMPC_IPM_FIXED ? p[MAGMPC_IPM_POLISH_Y]
                                                              : MAGMPC_R(0.0);
            if (r < NCU) yu[r] = y;
            else yx[r - NCU] = y;
        }
        magmpc_mv(NU, NU, &c->R[0][0], w->iterate.u[k], w->scratch.step.d[k]);
        magmpc_mv(NX, NX, k == N - 1 ? &c->P[0][0] : &c->Q[0][0], w->iterate.x[k], w->scratch.step.s[k]);
        magmpc_mtv(NCU, NU, &w->qp.F[k][0][0], yu, tmp_u);
        magmpc_mtv(NCX, NX, &w->qp.G[k][0][0], yx, tmp_x);
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) w->scratch.step.d[k][i] += tmp_u[i];
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->scratch.step.s[k][i] += tmp_x[i];
    }
}

/* The point (u, x) judged on its own with the rows' polishing multipliers: see magmpc_ipm_check. tol: the
   multipliers' and rows' tolerance. */
static void magmpc_ipm_polish_check(MAGMPC_WS_T* w, const magmpc_qp_costs* c, magmpc_real tol, magmpc_ipm_check* m) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    magmpc_real cu[NCU], cx[NCX], yu[NCU], yx[NCX], tmp_u[NU], tmp_x[NX], lambda1[NX];
    int k, i, r;
    m->primal = m->scale_p = m->scale_d = m->objective = MAGMPC_R(0.0);
    m->rows_ok = 1;
    for (k = 0; k < N; ++k) {
        magmpc_ipm_row_values(w, k, w->iterate.u[k], w->iterate.x[k], cu, cx);
        for (r = 0; r < NCU + NCX; ++r) {
            const magmpc_ipm_row row = magmpc_ipm_row_at(w, c, k, r);
            const magmpc_real v = r < NCU ? cu[r] : cx[r - NCU];
            const magmpc_real* p = row.p;
            const magmpc_real y = p[MAGMPC_IPM_POLISH_Y];
            if (r < NCU) yu[r] = y;
            else yx[r - NCU] = y;
            if (!row.sides.lo && !row.sides.hi) continue;
            {
                /* the row in its own units (ρ, η: magmpc/ipm/scale.h) */
                const magmpc_real inv_scale = row.inv_scale, inv_dual = MAGMPC_R(1.0) / row.dual;
                m->scale_p = magmpc_max(m->scale_p, MAGMPC_FABS(v) * inv_scale); /* an active bound is v */
                if (p[MAGMPC_IPM_POLISH_MODE] == MAGMPC_IPM_ACTIVE)
                    m->primal = magmpc_max(m->primal, MAGMPC_FABS(v - p[MAGMPC_IPM_POLISH_B]) * inv_scale);
                if (row.hard)
                    m->primal = magmpc_max(m->primal, magmpc_max(row.sides.lo ? row.lo - v : MAGMPC_R(0.0), row.sides.hi ? v - row.hi : MAGMPC_R(0.0)) *
                                                          inv_scale);
                m->rows_ok = m->rows_ok &&
                             magmpc_qp_row_dual_ok(v * inv_scale, y * inv_dual, row.sides.lo ? row.lo * inv_scale : -MAGMPC_INFINITY_BOUND,
                                                   row.sides.hi ? row.hi * inv_scale : MAGMPC_INFINITY_BOUND,
                                                   row.hard ? MAGMPC_R(0.0) : row.weight * inv_dual, tol);
            }
            if (!row.hard) {
                m->objective += row.weight * magmpc_max(MAGMPC_R(0.0), magmpc_max(row.sides.lo ? row.lo - v : MAGMPC_R(0.0),
                                                                                   row.sides.hi ? v - row.hi : MAGMPC_R(0.0)));
            }
        }
        /* ∇_z L = Hz + Cᵀy. */
        magmpc_mv(NU, NU, &c->R[0][0], w->iterate.u[k], w->gradient.u[k]);
        magmpc_mv(NX, NX, k == N - 1 ? &c->P[0][0] : &c->Q[0][0], w->iterate.x[k], w->gradient.x[k]);
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) m->objective += MAGMPC_R(0.5) * w->iterate.u[k][i] * w->gradient.u[k][i];
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) m->objective += MAGMPC_R(0.5) * w->iterate.x[k][i] * w->gradient.x[k][i];
        magmpc_mtv(NCU, NU, &w->qp.F[k][0][0], yu, tmp_u);
        magmpc_mtv(NCX, NX, &w->qp.G[k][0][0], yx, tmp_x);
        m->scale_d = magmpc_max(m->scale_d, magmpc_max(magmpc_norm_inf(NU, w->gradient.u[k]), magmpc_norm_inf(NX, w->gradient.x[k])));
        m->scale_d = magmpc_max(m->scale_d, magmpc_max(magmpc_norm_inf(NU, tmp_u), magmpc_norm_inf(NX, tmp_x)));
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) w->gradient.u[k][i] += tmp_u[i];
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->gradient.x[k][i] += tmp_x[i];
    }
    m->dual = magmpc_qp_reduced_gradient(w, &w->gradient.u[0][0], &w->gradient.x[0][0], lambda1, 0);
}

/* Measures the polished point (*m) and returns 1 when it passes: every row's multiplier right, the residuals
   within MAGMPC_IPM_POLISH_ACCEPT times their tolerances. */
static int magmpc_ipm_polish_accept(MAGMPC_WS_T* w, const magmpc_qp_costs* c, const MAGMPC_SETTINGS_T* settings, magmpc_ipm_check* m) {
    magmpc_ipm_polish_check(w, c, settings->eps_abs, m);
    return m->rows_ok && magmpc_is_finite(m->dual) && magmpc_is_finite(m->objective) &&
           m->primal <= MAGMPC_IPM_POLISH_ACCEPT * (settings->eps_abs + settings->eps_rel * m->scale_p) &&
           m->dual <= MAGMPC_IPM_POLISH_ACCEPT * (settings->eps_abs * w->scale.dual + settings->eps_rel * m->scale_d);
}

/*
 * Polishes the iterate (the interior-point iteration is done; its row scratch is free). On success the
 * polished point is the iterate and *m its measures; otherwise the iterate is restored. Returns 1 when kept.
 */
/* The rows' penalty weights: each active row's own ρ, 0 elsewhere. */
static void magmpc_ipm_polish_weights(MAGMPC_WS_T* w, const magmpc_qp_costs* c) {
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
    magmpc_real cu[NCU], cx[NCX], lambda1[NX];
    magmpc_real gap = MAGMPC_INFINITY_BOUND, grad_prev = MAGMPC_INFINITY_BOUND;
    int k, i, r, it, stiff = 1;
    for (k = 0; k < N; ++k)
        for (r = 0; r < NCU + NCX; ++r) {
            const magmpc_ipm_row row = magmpc_ipm_row_at(w, c, k, r);
            row.p[MAGMPC_IPM_POLISH_RHO_ROW] = rho * row.dual * row.inv_scale; /* ρ in the row's units: η/ρ */
            row.p[MAGMPC_IPM_POLISH_GAP] = MAGMPC_INFINITY_BOUND;
        }
    for (it = 0; it < MAGMPC_IPM_POLISH_ITERATIONS; ++it) {
        magmpc_real grad;
        if (stiff) {
            magmpc_ipm_polish_weights(w, c);
            if (!magmpc_riccati_factor(w, c, w->scale.sigma_u, w->scale.sigma_x)) return 0;
            stiff = 0;
        }
        magmpc_ipm_polish_gradient(w, c);
        grad = magmpc_qp_reduced_gradient(w, &w->scratch.step.d[0][0], &w->scratch.step.s[0][0], lambda1, 0);
        if (!magmpc_is_finite(grad)) return 0;
        if (gap <= MAGMPC_R(0.01) * settings->eps_abs && !(grad < MAGMPC_R(0.5) * grad_prev)) break;
        grad_prev = grad;
        magmpc_riccati_solve(w, 0);
        for (k = 0; k < N; ++k) {
            MAGMPC_UNROLL for (i = 0; i < NU; ++i) w->iterate.u[k][i] += w->scratch.step.u[k][i];
            MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->iterate.x[k][i] += w->scratch.step.x[k][i];
        }
        gap = MAGMPC_R(0.0);
        for (k = 0; k < N; ++k) {
            magmpc_ipm_row_values(w, k, w->iterate.u[k], w->iterate.x[k], cu, cx);
            for (r = 0; r < NCU + NCX; ++r) {
                const magmpc_ipm_row row = magmpc_ipm_row_at(w, c, k, r);
                magmpc_real* p = row.p;
                const magmpc_real d = (r < NCU ? cu[r] : cx[r - NCU]) - p[MAGMPC_IPM_POLISH_B], g = d * row.inv_scale;
                if (p[MAGMPC_IPM_POLISH_MODE] != MAGMPC_IPM_ACTIVE) continue;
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
    }
    return 1;
}

/*
 * Corrects the modes from the polished point, as a primal-dual active-set method does: an active row whose
 * multiplier pushes away from its bound is released (a soft one whose multiplier passed ±w is fixed there), a
 * free row the point violates is held at the bound it crosses (a soft one gets its fixed multiplier), a fixed
 * soft row the point no longer violates is held at its bound. Returns 1 when a mode changed.
 */
static int magmpc_ipm_polish_correct(MAGMPC_WS_T* w, const magmpc_qp_costs* c, magmpc_real tol) {
    magmpc_real cu[MAGMPC_NCU], cx[MAGMPC_NCX];
    int k, r, changed = 0;
    for (k = 0; k < MAGMPC_N; ++k) {
        magmpc_ipm_row_values(w, k, w->iterate.u[k], w->iterate.x[k], cu, cx);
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
                else if (row.lo != row.hi && (at_hi ? y < -tol_y : y > tol_y)) next = MAGMPC_IPM_FREE;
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
    return changed;
}

/*
 * Polishes the iterate (the interior-point iteration is done; its row scratch is free): the modes from the
 * iterate, the method of multipliers on them, up to MAGMPC_IPM_POLISH_ROUNDS with corrected modes. On success
 * the polished point is the iterate and *m its measures; otherwise the iterate is restored. Returns 1 when kept.
 */
MAGMPC_COLD static int magmpc_ipm_polish(MAGMPC_WS_T* w, const magmpc_qp_costs* c, const MAGMPC_SETTINGS_T* settings,
                                         magmpc_ipm_check* m) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    int k, i, r, round, solved = 1, ok;
    m->rows_ok = 0;
    for (k = 0; k < N; ++k) {
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) w->refine.keep_u[k][i] = w->iterate.u[k][i];
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->refine.keep_x[k][i] = w->iterate.x[k][i];
        for (r = 0; r < NCU + NCX; ++r) {
            const magmpc_ipm_row row = magmpc_ipm_row_at(w, c, k, r);
            magmpc_ipm_polish_row(&row);
        }
    }
    for (round = 0; solved && round < MAGMPC_IPM_POLISH_ROUNDS; ++round) {
        if (round > 0 && !magmpc_ipm_polish_correct(w, c, settings->eps_abs)) break;
        solved = magmpc_ipm_polish_solve(w, c, settings, MAGMPC_IPM_POLISH_RHO);
    }
    ok = solved && magmpc_ipm_polish_accept(w, c, settings, m);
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
