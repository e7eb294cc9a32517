/*
 * magmpc runtime, interior point: the scales of a solve, from its own data, so that the iteration is the same
 * in any units. A change of units multiplies each row by a factor, each state and input component by another
 * and the cost by a third; Newton's method does not see it, but a start point, a penalty weight, a tolerance
 * or a regularisation written as a number in the spec's units does. So each of them is written in the units
 * of its own row or component instead:
 *   b_r  a row's bound scale: the largest of its finite bounds, their distance and its value at the start (the
 *        largest over the stages before the last: an offset near 0 at one stage is not the row's scale);
 *   h_r  its curvature, Σ_j c_rj² / H̃_j over the components it touches (H̃_j: the component's diagonal
 *        curvature — max(Q_jj, P_jj) for a state, R_jj + max_k Σ_i B_k,ij² H̃_i for an input, which reaches
 *        the cost through the dynamics when R = 0);
 *   κ    the cost's scale: the geometric mean of the smallest and the largest b_r²/h_r over the rows (the cost
 *        of moving a row by its bound scale; with linear cost terms at least b_r times their pull along the row,
 *        |Σ_j c_rj g_j / H̃_j| / h_r: a reference far away), the largest capped at MAGMPC_IPM_FAR_BOUND² times their median,
 *        so that a finite bound far from anything the problem does — 1e20 — does not set it;
 *   ρ_r  the row's scale: √(b_r·√(κ h_r)), the geometric mean of its bound scale (at most MAGMPC_IPM_FAR_BOUND
 *        times the other) and the distance that costs κ along it (b_r alone for a row with no curvature; either
 *        alone measured worse: a bound far from where the solution sits, or a weight that says little about
 *        the bounds);
 *   η_r = κ/ρ_r: the scale of its multipliers (cost per row unit) — one κ for all, so that every side of the
 *        start has the same slack · multiplier, and the start is centred.
 * The start puts every slack MAGMPC_IPM_START·ρ_r inside its side and every multiplier at MAGMPC_IPM_START·η_r;
 * a hard state row's elastic weight is MAGMPC_IPM_ELASTIC_WEIGHT·η_r (times a gain that grows when that is
 * not enough, magmpc/mpc_ipm_impl.h); the residuals of a row are measured relative to ρ_r; the Riccati step's
 * σ is MAGMPC_IPM_REGULARIZATION·H̃_j per component (one with no curvature takes the largest of its kind, or
 * 1); a row with no finite bound and a zero value has b = 1.
 */
#ifndef MAGMPC_IPM_SCALE_H
#define MAGMPC_IPM_SCALE_H

#include "magmpc/ipm/rows.h"
#include "magmpc/qp/problem.h"

/* The component curvatures H̃ of this solve (inputs', states') into cu, cx; the step's σ from them. */
static void magmpc_ipm_scale_components(MAGMPC_WS_T* w, const magmpc_qp_costs* c, magmpc_real regularization,
                                        magmpc_real* cu, magmpc_real* cx) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU };
    magmpc_real largest_x = MAGMPC_R(0.0), largest_u = MAGMPC_R(0.0);
    int k, i, j;
    for (i = 0; i < NX; ++i) {
        cx[i] = magmpc_max(MAGMPC_FABS(c->Q[i][i]), MAGMPC_FABS(c->P[i][i]));
        largest_x = magmpc_max(largest_x, cx[i]);
    }
    for (j = 0; j < NU; ++j) {
        magmpc_real through = MAGMPC_R(0.0);
        for (k = 0; k < N; ++k) {
            magmpc_real sum = MAGMPC_R(0.0);
            for (i = 0; i < NX; ++i) sum += w->qp.B[k][i][j] * w->qp.B[k][i][j] * cx[i];
            through = magmpc_max(through, sum);
        }
        cu[j] = MAGMPC_FABS(c->R[j][j]) + through;
        largest_u = magmpc_max(largest_u, cu[j]);
    }
    if (!(largest_x > MAGMPC_R(0.0))) largest_x = MAGMPC_R(1.0);
    if (!(largest_u > MAGMPC_R(0.0))) largest_u = largest_x;
    for (i = 0; i < NX; ++i) w->scale.sigma_x[i] = regularization * (cx[i] > MAGMPC_R(0.0) ? cx[i] : largest_x);
    for (j = 0; j < NU; ++j) w->scale.sigma_u[j] = regularization * (cu[j] > MAGMPC_R(0.0) ? cu[j] : largest_u);
}

/* A row's scale ρ (row units) from its bounds (the sides that exist) and its value v. */
static magmpc_real magmpc_ipm_row_scale(magmpc_ipm_sides sd, magmpc_real lo, magmpc_real hi, magmpc_real v) {
    magmpc_real s = MAGMPC_FABS(v);
    if (sd.lo) s = magmpc_max(s, MAGMPC_FABS(lo));
    if (sd.hi) s = magmpc_max(s, MAGMPC_FABS(hi));
    if (sd.lo && sd.hi) s = magmpc_max(s, hi - lo);
    return s;
}

/* A row's curvature h = Σ_j c_j² / H̃_j over the n components it touches with a curvature (0: none). */
static magmpc_real magmpc_ipm_row_curvature(int n, const magmpc_real* row, const magmpc_real* curvature) {
    magmpc_real h = MAGMPC_R(0.0);
    int j;
    for (j = 0; j < n; ++j)
        if (curvature[j] > MAGMPC_R(0.0)) h += row[j] * row[j] / curvature[j];
    return h;
}

#if MAGMPC_LINEAR_COST
/* Σ_j c_j g_j / H̃_j over the n components a row touches with a curvature: a gradient g's pull along the row. */
static magmpc_real magmpc_ipm_row_pull(int n, const magmpc_real* row, const magmpc_real* g, const magmpc_real* curvature) {
    magmpc_real s = MAGMPC_R(0.0);
    int j;
    for (j = 0; j < n; ++j)
        if (curvature[j] > MAGMPC_R(0.0)) s += row[j] * g[j] / curvature[j];
    return s;
}
#endif

/* A row's bound counts for its scale up to this many times the distance its curvature gives (√(κ h)). */
#define MAGMPC_IPM_FAR_BOUND MAGMPC_R(100.0)

/* The median of n > 0 values, which it sorts in place (n is a few rows). */
static magmpc_real magmpc_ipm_median(magmpc_real* v, int n) {
    int i, j;
    for (i = 1; i < n; ++i) {
        const magmpc_real x = v[i];
        for (j = i; j > 0 && v[j - 1] > x; --j) v[j] = v[j - 1];
        v[j] = x;
    }
    return n % 2 ? v[n / 2] : MAGMPC_SQRT(v[n / 2 - 1]) * MAGMPC_SQRT(v[n / 2]);
}

#endif /* MAGMPC_IPM_SCALE_H */
