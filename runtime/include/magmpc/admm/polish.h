/*
 * magmpc runtime, ADMM: solution polishing. The active set is guessed from the iterate (z, y), and the
 * equality-constrained QP on it is solved by a few method-of-multipliers steps that reuse the Riccati step
 * with a large penalty on the active rows (a violated soft row enters as its fixed multiplier ±weight).
 * Between rounds the guess is corrected as in a primal-dual active-set method; an active terminal ellipsoid
 * is linearised on its tangent plane. A polished point is kept only when it meets the complementarity of its
 * hard rows, the penalty's subdifferential on its soft rows, and beats the ADMM tolerance by far.
 *
 * Two polishers, one per method, on purpose: what they share — the optimality tests of a candidate on its
 * active set (magmpc/qp/optimality.h) and the Riccati factorisation and solve each multiplier step runs on
 * (magmpc/qp/riccati.h) — is written once; the rest follows the method's iterate and rows. ADMM guesses the active set from (z, y) by OSQP's rule on bounds
 * it holds as lo/hi pairs, from an iterate only good to its loose tolerance, so it must beat that tolerance by
 * far before a point is kept; the interior point reads it from slacks against multipliers on rows whose sides
 * it knows (magmpc/ipm/rows.h), from an iterate already near the optimum, and its acceptance is its own
 * termination test. Their penalties and acceptance factors are tuned for those iterates, and named for their
 * method (MAGMPC_ADMM_POLISH_*, MAGMPC_IPM_POLISH_*).
 */
#ifndef MAGMPC_ADMM_POLISH_H
#define MAGMPC_ADMM_POLISH_H

#include "magmpc/admm/residuals.h"
#include "magmpc/qp/optimality.h"

/* Penalty on the active rows. float32 keeps it lower (its Riccati pivots lose digits as the penalty grows)
   and tries a rejected polish once more at a lower one still, where the steps keep more digits at the price of
   slower multiplier steps. */
#if MAGMPC_REAL_IS_FLOAT
#define MAGMPC_ADMM_POLISH_RHO MAGMPC_R(1e4)
#define MAGMPC_ADMM_POLISH_RHO_RETRY MAGMPC_R(1e2)
#define MAGMPC_ADMM_POLISH_ACCEPT_SCALE MAGMPC_R(0.1)
#else
#define MAGMPC_ADMM_POLISH_ACCEPT_SCALE MAGMPC_R(1e-3)
#define MAGMPC_ADMM_POLISH_RHO MAGMPC_R(1e6)
#endif
/* Method-of-multipliers steps per round at most. */
#define MAGMPC_ADMM_POLISH_ITERATIONS 8
/* Polishing rounds at most (each a factorisation and multiplier steps): the first on the guessed active set,
   the others after correcting it (wrong-sign multipliers released, violated rows fixed) or re-linearising an
   active ellipsoid's tangent plane. */
#define MAGMPC_ADMM_POLISH_ROUNDS 3

/*
 * Active-set guess of one row (OSQP's rule): lower if c − lo < −y, upper if hi − c < y. Sets the row's
 * bounds for polishing: an equality at the active bound, or no bound at all (and y = 0); a violated soft row
 * keeps its multiplier ±weight and no bound. Returns 1 (every row can be polished).
 */
static int magmpc_admm_polish_row(magmpc_real cz, magmpc_real weight, magmpc_real* lo, magmpc_real* hi, magmpc_real* y) {
    const magmpc_real inf = MAGMPC_INFINITY_BOUND;
    if (magmpc_row_is_inert(*lo, *hi)) return 1;
    if (MAGMPC_SOFT_ROWS && weight > MAGMPC_R(0.0) && magmpc_qp_soft_saturated(*y, weight)) {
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


/*
 * One hard row's active-set correction between polishing rounds (the guess from the ADMM iterate refined as in
 * a primal-dual active-set method): an active row whose multiplier has the wrong sign is released, an inactive
 * row the polished point violates is fixed at the bound it crosses. lo0, hi0: the row's own bounds; lo, hi,
 * y, v: the polishing's. Returns 1 when the row changed.
 */
static int magmpc_admm_refine_row(magmpc_real cz, magmpc_real lo0, magmpc_real hi0, magmpc_real tol, magmpc_real* lo,
                                  magmpc_real* hi, magmpc_real* y, magmpc_real* v) {
    const magmpc_real inf = MAGMPC_INFINITY_BOUND;
    if (lo0 == hi0 || magmpc_row_is_inert(lo0, hi0)) return 0; /* an equality, or no row at all */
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
static int magmpc_admm_refine_active_set(MAGMPC_WS_T* w, const magmpc_qp_costs* c, magmpc_real tol) {
    magmpc_real cu[MAGMPC_NCU];
    magmpc_real cx[MAGMPC_NCX];
    int k, r, changed = 0;
    for (k = 0; k < MAGMPC_N; ++k) {
        magmpc_admm_row_values(w, k, cu, cx);
        for (r = 0; r < MAGMPC_NCU; ++r)
            if (c->soft_u[r] == MAGMPC_R(0.0))
                changed |= magmpc_admm_refine_row(cu[r], w->polish.lu[k][r], w->polish.uu[k][r], tol, &w->qp.lu[k][r], &w->qp.uu[k][r],
                                                  &w->iterate.yu[k][r], &w->iterate.vu[k][r]);
        for (r = 0; r < MAGMPC_NCX; ++r)
            if (c->soft_x[r] == MAGMPC_R(0.0) && !magmpc_qp_is_ellipsoid_row(k, r))
                changed |= magmpc_admm_refine_row(cx[r], w->polish.lx[k][r], w->polish.ux[k][r], tol, &w->qp.lx[k][r], &w->qp.ux[k][r],
                                                  &w->iterate.yx[k][r], &w->iterate.vx[k][r]);
    }
    return changed;
}


/* 1 when the ellipsoid looks active at the iterate (OSQP's active-set rule for the group): ‖y‖ > radius − ‖Gx‖.
   Reads y from the polish copy (pyx), which holds it while the rows' bounds are changed. */
static int magmpc_admm_ellipsoid_active(const MAGMPC_WS_T* w, const magmpc_qp_costs* c) {
    magmpc_real cx[MAGMPC_NCX];
    magmpc_real gx2 = MAGMPC_R(0.0), y2 = MAGMPC_R(0.0);
    int i;
    if (MAGMPC_ELLIPSOID_COUNT == 0) return 0;
    magmpc_mv(MAGMPC_NCX, MAGMPC_NX, &w->qp.G[MAGMPC_N - 1][0][0], w->iterate.x[MAGMPC_N - 1], cx);
    for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i) {
        const magmpc_real y = w->polish.yx[MAGMPC_N - 1][MAGMPC_ELLIPSOID_FIRST + i];
        gx2 += cx[MAGMPC_ELLIPSOID_FIRST + i] * cx[MAGMPC_ELLIPSOID_FIRST + i];
        y2 += y * y;
    }
    return MAGMPC_SQRT(y2) > c->ellipsoid_radius - MAGMPC_SQRT(gx2);
}


/*
 * An active ellipsoid is polished on its tangent plane: the group's first row becomes nᵀG (n = Gx_N/‖Gx_N‖
 * at the current x_N, from the rows kept in `rows`) held at the radius as an equality, the others inert.
 * `first` sets the row's multiplier from the group's (nᵀy) and keeps the rows; later calls re-linearise at
 * the new x_N. Returns 0 when x_N sits at the centre (no tangent).
 */
static int magmpc_admm_tangent_row(MAGMPC_WS_T* w, const magmpc_qp_costs* c, magmpc_real rows[][MAGMPC_NX], int first) {
    enum { K = MAGMPC_N - 1, E0 = MAGMPC_ELLIPSOID_FIRST };
    magmpc_real n[MAGMPC_ELLIPSOID_ROWS_];
    magmpc_real norm2 = MAGMPC_R(0.0), y = MAGMPC_R(0.0), norm;
    int i, j;
    if (first)
        for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i)
            for (j = 0; j < MAGMPC_NX; ++j) rows[i][j] = w->qp.G[K][E0 + i][j];
    magmpc_mv(MAGMPC_ELLIPSOID_COUNT, MAGMPC_NX, &rows[0][0], w->iterate.x[K], n);
    for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i) norm2 += n[i] * n[i];
    if (!(norm2 > MAGMPC_R(1e-12) * c->ellipsoid_radius * c->ellipsoid_radius)) return 0;
    norm = MAGMPC_SQRT(norm2);
    for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i) {
        n[i] /= norm;
        y += n[i] * w->polish.yx[K][E0 + i];
    }
    for (j = 0; j < MAGMPC_NX; ++j) {
        magmpc_real g = MAGMPC_R(0.0);
        for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i) g += n[i] * rows[i][j];
        w->qp.G[K][E0][j] = g;
        for (i = 1; i < MAGMPC_ELLIPSOID_COUNT; ++i) w->qp.G[K][E0 + i][j] = MAGMPC_R(0.0);
    }
    w->qp.lx[K][E0] = w->qp.ux[K][E0] = w->iterate.vx[K][E0] = c->ellipsoid_radius;
    if (first) w->iterate.yx[K][E0] = y;
    return 1;
}


/* Ends a tangent polish: the rows back, the tangent multiplier spread along n of the polished x_N.
   Returns 0 when that multiplier has the wrong sign (the ellipsoid pushes outward: not active after all). */
static int magmpc_admm_tangent_end(MAGMPC_WS_T* w, magmpc_real rows[][MAGMPC_NX], magmpc_real tol) {
    enum { K = MAGMPC_N - 1, E0 = MAGMPC_ELLIPSOID_FIRST };
    const magmpc_real y = w->iterate.yx[K][E0];
    magmpc_real n[MAGMPC_ELLIPSOID_ROWS_];
    magmpc_real norm2 = MAGMPC_R(0.0);
    int i, j;
    for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i)
        for (j = 0; j < MAGMPC_NX; ++j) w->qp.G[K][E0 + i][j] = rows[i][j];
    magmpc_mv(MAGMPC_ELLIPSOID_COUNT, MAGMPC_NX, &rows[0][0], w->iterate.x[K], n);
    for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i) norm2 += n[i] * n[i];
    if (!(norm2 > MAGMPC_R(0.0))) return 0;
    for (i = 0; i < MAGMPC_ELLIPSOID_COUNT; ++i) w->iterate.yx[K][E0 + i] = y * n[i] / MAGMPC_SQRT(norm2);
    return y >= -tol;
}


/*
 * Solution polishing: guess the active set from (z, y), then solve the equality-constrained QP on it by a
 * few method-of-multipliers steps that reuse the Riccati step with a large penalty on the active rows.
 * Accepted only when the polished point is at least as good in both residuals and its duals are right (the
 * complementarity for hard rows, the penalty's subdifferential for soft ones); otherwise the ADMM iterate is
 * restored. Returns 1 when accepted.
 */
MAGMPC_COLD static int magmpc_admm_polish_at(MAGMPC_WS_T* w, const magmpc_qp_costs* c, const MAGMPC_SETTINGS_T* settings,
                                 MAGMPC_INFO_T* info, magmpc_real scale_p_admm, magmpc_real scale_d_admm,
                                 magmpc_real polish_rho) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    const magmpc_real rho_saved = w->iterate.rho;
    const magmpc_real primal_before = info->primal_residual;
    const magmpc_real dual_before = info->dual_residual;
    magmpc_real cu[NCU];
    magmpc_real cx[NCX];
    magmpc_real scale_p, scale_d;
    magmpc_real ellipsoid_rows[MAGMPC_ELLIPSOID_ROWS_][NX];
    int k, i, r, it, round, ellipsoid_active, ok = 1;
    for (k = 0; k < N; ++k) {
        for (i = 0; i < NU; ++i) w->polish.u[k][i] = w->iterate.u[k][i];
        for (i = 0; i < NX; ++i) w->polish.x[k][i] = w->iterate.x[k][i];
        magmpc_admm_row_values(w, k, cu, cx);
        for (r = 0; r < NCU; ++r) {
            w->polish.yu[k][r] = w->iterate.yu[k][r];
            w->polish.lu[k][r] = w->qp.lu[k][r];
            w->polish.uu[k][r] = w->qp.uu[k][r];
            ok = ok && magmpc_admm_polish_row(cu[r], c->soft_u[r], &w->qp.lu[k][r], &w->qp.uu[k][r], &w->iterate.yu[k][r]);
            w->iterate.vu[k][r] = w->qp.lu[k][r];
        }
        for (r = 0; r < NCX; ++r) {
            w->polish.yx[k][r] = w->iterate.yx[k][r];
            w->polish.lx[k][r] = w->qp.lx[k][r];
            w->polish.ux[k][r] = w->qp.ux[k][r];
            if (magmpc_qp_is_ellipsoid_row(k, r)) {
                /* Inactive (decided for the group below): no bound while polishing. */
                w->qp.lx[k][r] = -MAGMPC_INFINITY_BOUND;
                w->qp.ux[k][r] = MAGMPC_INFINITY_BOUND;
                w->iterate.yx[k][r] = MAGMPC_R(0.0);
            } else {
                ok = ok && magmpc_admm_polish_row(cx[r], c->soft_x[r], &w->qp.lx[k][r], &w->qp.ux[k][r], &w->iterate.yx[k][r]);
            }
            w->iterate.vx[k][r] = w->qp.lx[k][r];
        }
    }
    /* The ellipsoid is not polyhedral: active (the rows' rule for the group, radius − ‖Gx‖ < ‖y‖), it is
       polished on its tangent plane, re-linearised a few times; inactive, it is left out. */
    ellipsoid_active = magmpc_admm_ellipsoid_active(w, c);
    if (ellipsoid_active) ok = ok && magmpc_admm_tangent_row(w, c, ellipsoid_rows, 1);
    w->iterate.rho = polish_rho / MAGMPC_RHO_EQUALITY_SCALE; /* active rows are equalities: they get polish_rho */
    for (round = 0; ok && round < MAGMPC_ADMM_POLISH_ROUNDS; ++round) {
        if (round > 0) { /* another round only for a corrected active set or a re-linearised tangent */
            const int refined = magmpc_admm_refine_active_set(w, c, settings->eps_abs);
            if (!refined && !ellipsoid_active) break;
            if (ellipsoid_active) ok = magmpc_admm_tangent_row(w, c, ellipsoid_rows, 0);
        }
        ok = ok && magmpc_admm_factor(w, c, settings->sigma, 0);
        for (it = 0; ok && it < MAGMPC_ADMM_POLISH_ITERATIONS; ++it) {
            magmpc_real gap;
            magmpc_admm_step(w, settings->sigma);
            /* α = 1 and v fixed at the bound: the update is y ← y + ρ(Cz̃ − b), the method of multipliers,
               done once the active rows are met far inside the tolerance. */
            gap = magmpc_admm_update(w, c, MAGMPC_R(1.0));
            if (it > 0 && gap <= MAGMPC_R(0.01) * MAGMPC_ADMM_POLISH_ACCEPT_SCALE * settings->eps_abs) break;
        }
    }
    if (ellipsoid_active) ok = magmpc_admm_tangent_end(w, ellipsoid_rows, settings->eps_abs) && ok;
    for (k = 0; k < N; ++k) {
        for (r = 0; r < NCU; ++r) {
            w->qp.lu[k][r] = w->polish.lu[k][r];
            w->qp.uu[k][r] = w->polish.uu[k][r];
        }
        for (r = 0; r < NCX; ++r) {
            w->qp.lx[k][r] = w->polish.lx[k][r];
            w->qp.ux[k][r] = w->polish.ux[k][r];
        }
    }
    w->iterate.rho = rho_saved;
    if (ok) {
        magmpc_admm_project_rows(w, c);
        magmpc_admm_residuals(w, c, info, &scale_p, &scale_d);
        for (k = 0; k < N && ok; ++k) {
            magmpc_admm_row_values(w, k, cu, cx);
            for (r = 0; r < NCU; ++r)
                ok = ok && magmpc_qp_row_dual_ok(cu[r], w->iterate.yu[k][r], w->qp.lu[k][r], w->qp.uu[k][r], c->soft_u[r], settings->eps_abs);
            for (r = 0; r < NCX; ++r)
                ok = ok && (magmpc_qp_is_ellipsoid_row(k, r) ||
                            magmpc_qp_row_dual_ok(cx[r], w->iterate.yx[k][r], w->qp.lx[k][r], w->qp.ux[k][r], c->soft_x[r], settings->eps_abs));
        }
        ok = ok && magmpc_is_finite(info->primal_residual) && magmpc_is_finite(info->dual_residual) &&
             info->primal_residual <= magmpc_max(primal_before, settings->eps_abs) &&
             info->dual_residual <= magmpc_max(dual_before, settings->eps_abs);
        /* A polished point is meant to be exact on its active set: it must beat the tolerance by far, measured
           on the smaller of its own scales and the ADMM iterate's (either can be large: the polished duals, or
           those of an early, rough iterate; the larger would loosen a relative test). */
        scale_p = magmpc_min(scale_p, scale_p_admm);
        scale_d = magmpc_min(scale_d, scale_d_admm);
        if (ok && info->primal_residual <= MAGMPC_ADMM_POLISH_ACCEPT_SCALE * (settings->eps_abs + settings->eps_rel * scale_p) &&
            info->dual_residual <= MAGMPC_ADMM_POLISH_ACCEPT_SCALE * (settings->eps_abs + settings->eps_rel * scale_d))
            return 1;
        ok = 0;
    }
    /* Rejected: back to the ADMM iterate. */
    for (k = 0; k < N; ++k) {
        for (i = 0; i < NU; ++i) w->iterate.u[k][i] = w->polish.u[k][i];
        for (i = 0; i < NX; ++i) w->iterate.x[k][i] = w->polish.x[k][i];
        for (r = 0; r < NCU; ++r) w->iterate.yu[k][r] = w->polish.yu[k][r];
        for (r = 0; r < NCX; ++r) w->iterate.yx[k][r] = w->polish.yx[k][r];
    }
    magmpc_admm_project_rows(w, c);
    magmpc_admm_residuals(w, c, info, &scale_p, &scale_d);
    return 0;
}


/* Polishing at MAGMPC_ADMM_POLISH_RHO, and for float32 once more at MAGMPC_ADMM_POLISH_RHO_RETRY. Returns 1 when accepted. */
static int magmpc_admm_polish(MAGMPC_WS_T* w, const magmpc_qp_costs* c, const MAGMPC_SETTINGS_T* settings,
                              MAGMPC_INFO_T* info, magmpc_real scale_p_admm, magmpc_real scale_d_admm) {
    if (magmpc_admm_polish_at(w, c, settings, info, scale_p_admm, scale_d_admm, MAGMPC_ADMM_POLISH_RHO)) return 1;
#ifdef MAGMPC_ADMM_POLISH_RHO_RETRY
    if (magmpc_admm_polish_at(w, c, settings, info, scale_p_admm, scale_d_admm, MAGMPC_ADMM_POLISH_RHO_RETRY)) return 1;
#endif
    return 0;
}

/*
 * The iterate judged on its own, without the splitting variable v: every hard row met within tol (the ellipsoid
 * as ‖Gx‖ ≤ radius), and each row's multiplier right for its value (magmpc_qp_row_dual_ok). The residuals
 * check the rest (the dual residual is computed from z and y alone). Returns 1 when the point passes.
 */
static int magmpc_admm_point_ok(const MAGMPC_WS_T* w, const magmpc_qp_costs* c, magmpc_real tol) {
    magmpc_real cu[MAGMPC_NCU];
    magmpc_real cx[MAGMPC_NCX];
    int k, r;
    for (k = 0; k < MAGMPC_N; ++k) {
        magmpc_admm_row_values(w, k, cu, cx);
        for (r = 0; r < MAGMPC_NCU; ++r) {
            const magmpc_real lo = w->qp.lu[k][r], hi = w->qp.uu[k][r];
            if (magmpc_row_is_inert(lo, hi)) continue;
            if (!(c->soft_u[r] > MAGMPC_R(0.0)) && (cu[r] > hi + tol || cu[r] < lo - tol)) return 0;
            if (!magmpc_qp_row_dual_ok(cu[r], w->iterate.yu[k][r], lo, hi, c->soft_u[r], tol)) return 0;
        }
        for (r = 0; r < MAGMPC_NCX; ++r) {
            const magmpc_real lo = w->qp.lx[k][r], hi = w->qp.ux[k][r];
            if (magmpc_row_is_inert(lo, hi) || magmpc_qp_is_ellipsoid_row(k, r)) continue;
            if (!(c->soft_x[r] > MAGMPC_R(0.0)) && (cx[r] > hi + tol || cx[r] < lo - tol)) return 0;
            if (!magmpc_qp_row_dual_ok(cx[r], w->iterate.yx[k][r], lo, hi, c->soft_x[r], tol)) return 0;
        }
        if (MAGMPC_ELLIPSOID_COUNT > 0 && k == MAGMPC_N - 1) {
            magmpc_real norm2 = MAGMPC_R(0.0);
            for (r = 0; r < MAGMPC_ELLIPSOID_COUNT; ++r) norm2 += cx[MAGMPC_ELLIPSOID_FIRST + r] * cx[MAGMPC_ELLIPSOID_FIRST + r];
            if (MAGMPC_SQRT(norm2) > c->ellipsoid_radius + tol) return 0;
        }
    }
    return 1;
}

/* The largest violation of a hard row by the iterate (row values against the bounds; the ellipsoid as
   ‖Gx‖ − radius): whether a point stopped at the cap still gives a usable command. */
static magmpc_real magmpc_admm_hard_violation(const MAGMPC_WS_T* w, const magmpc_qp_costs* c) {
    magmpc_real cu[MAGMPC_NCU];
    magmpc_real cx[MAGMPC_NCX];
    magmpc_real worst = MAGMPC_R(0.0);
    int k, r;
    for (k = 0; k < MAGMPC_N; ++k) {
        magmpc_admm_row_values(w, k, cu, cx);
        for (r = 0; r < MAGMPC_NCU; ++r)
            if (!(c->soft_u[r] > MAGMPC_R(0.0)))
                worst = magmpc_max(worst, magmpc_max(cu[r] - w->qp.uu[k][r], w->qp.lu[k][r] - cu[r]));
        for (r = 0; r < MAGMPC_NCX; ++r)
            if (!(c->soft_x[r] > MAGMPC_R(0.0)) && !magmpc_qp_is_ellipsoid_row(k, r))
                worst = magmpc_max(worst, magmpc_max(cx[r] - w->qp.ux[k][r], w->qp.lx[k][r] - cx[r]));
        if (MAGMPC_ELLIPSOID_COUNT > 0 && k == MAGMPC_N - 1) {
            magmpc_real norm2 = MAGMPC_R(0.0);
            for (r = 0; r < MAGMPC_ELLIPSOID_COUNT; ++r) norm2 += cx[MAGMPC_ELLIPSOID_FIRST + r] * cx[MAGMPC_ELLIPSOID_FIRST + r];
            worst = magmpc_max(worst, MAGMPC_SQRT(norm2) - c->ellipsoid_radius);
        }
    }
    return worst;
}

#endif /* MAGMPC_ADMM_POLISH_H */
