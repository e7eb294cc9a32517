/*
 * magmpc runtime, ADMM: residuals and termination. The primal residual is ‖Cz − v‖∞ over the rows that
 * constrain anything; the dual residual is the reduced gradient of the Lagrangian along the dynamics (an
 * adjoint recursion, so the dynamics' multipliers never need to be stored); both are tested against absolute
 * plus relative tolerances. Also the residual ratio the adaptive ρ rule uses, and the projection of an
 * iterate's rows that lets a point be judged on its own.
 */
#ifndef MAGMPC_ADMM_RESIDUALS_H
#define MAGMPC_ADMM_RESIDUALS_H

#include "magmpc/admm/iteration.h"

/* The cost and its gradient at z: returns ½zᵀHz (+ the linear terms' value), writes Hz (+ (r, q)) into (hu, hx). */
static magmpc_real magmpc_admm_cost(const MAGMPC_WS_T* w, const magmpc_qp_costs* c,
                                    magmpc_real hu[MAGMPC_N][MAGMPC_NU], magmpc_real hx[MAGMPC_N][MAGMPC_NX]) {
    magmpc_real total = MAGMPC_R(0.0);
    int k, i;
    for (k = 0; k < MAGMPC_N; ++k) {
        magmpc_mv(MAGMPC_NU, MAGMPC_NU, &c->R[0][0], w->iterate.u[k], hu[k]);
        magmpc_mv(MAGMPC_NX, MAGMPC_NX, k == MAGMPC_N - 1 ? &c->P[0][0] : &c->Q[0][0], w->iterate.x[k], hx[k]);
        MAGMPC_UNROLL for (i = 0; i < MAGMPC_NU; ++i) total += MAGMPC_R(0.5) * w->iterate.u[k][i] * hu[k][i];
        MAGMPC_UNROLL for (i = 0; i < MAGMPC_NX; ++i) total += MAGMPC_R(0.5) * w->iterate.x[k][i] * hx[k][i];
        /* the cross weight: Sᵀx_k into hu_k, S u_k into the stage before's hx (set already) */
        total += magmpc_qp_cross_cost(c, MAGMPC_QP_START(w->iterate.x, k, w->qp.x0), w->iterate.u[k], hu[k], k > 0 ? hx[k - 1] : 0);
#if MAGMPC_LINEAR_COST
        MAGMPC_UNROLL for (i = 0; i < MAGMPC_NU; ++i) {
            total += w->qp.r[k][i] * w->iterate.u[k][i];
            hu[k][i] += w->qp.r[k][i];
        }
        MAGMPC_UNROLL for (i = 0; i < MAGMPC_NX; ++i) {
            total += w->qp.q[k][i] * w->iterate.x[k][i];
            hx[k][i] += w->qp.q[k][i];
        }
#endif
    }
    return total;
}


/* ‖c − v‖∞ over the n rows of a group that constrain anything; *scale grows to max(|c|, |v|) over them.
   Rolled on purpose: it runs at checks only, where unrolling costs more flash than it saves instructions. */
static inline magmpc_real magmpc_admm_group_residual(int n, const magmpc_real* c, const magmpc_real* v, const magmpc_real* lo,
                                              const magmpc_real* hi, magmpc_real* scale) {
    magmpc_real worst = MAGMPC_R(0.0);
    int r;
    for (r = 0; r < n; ++r) {
        if (magmpc_row_is_inert(lo[r], hi[r])) continue;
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
        worst = magmpc_max(worst, magmpc_admm_group_residual(MAGMPC_NCU, cu, w->iterate.vu[k], w->qp.lu[k], w->qp.uu[k], scale));
        worst = magmpc_max(worst, magmpc_admm_group_residual(MAGMPC_NCX, cx, w->iterate.vx[k], w->qp.lx[k], w->qp.ux[k], scale));
    }
    return worst;
}


/*
 * Residuals of the current iterate into info; the scales of the relative tests into *scale_p, *scale_d.
 * Leaves Hz in scratch.grad.(hu, hx) and Hz + Cᵀy in scratch.grad.(gu, gx) (the scratch keeps the stack
 * independent of N).
 */
static void magmpc_admm_residuals(MAGMPC_WS_T* w, const magmpc_qp_costs* c, MAGMPC_INFO_T* info,
                                  magmpc_real* scale_p, magmpc_real* scale_d) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU };
    magmpc_real(*gu)[NU] = w->scratch.grad.gu;
    magmpc_real(*gx)[NX] = w->scratch.grad.gx;
    magmpc_real(*hu)[NU] = w->scratch.grad.hu;
    magmpc_real(*hx)[NX] = w->scratch.grad.hx;
    magmpc_real lambda1[NX];
    int k, i;
    info->primal_residual = magmpc_admm_primal_residual(w, scale_p);
    info->objective = magmpc_admm_cost(w, c, hu, hx);
    magmpc_qp_ct(w, &w->iterate.yu[0][0], &w->iterate.yx[0][0], &gu[0][0], &gx[0][0]);
    *scale_d = MAGMPC_R(0.0);
    for (k = 0; k < N; ++k) {
        *scale_d = magmpc_max(*scale_d, magmpc_max(magmpc_norm_inf(NU, hu[k]), magmpc_norm_inf(NX, hx[k])));
        *scale_d = magmpc_max(*scale_d, magmpc_max(magmpc_norm_inf(NU, gu[k]), magmpc_norm_inf(NX, gx[k])));
        for (i = 0; i < NU; ++i) gu[k][i] += hu[k][i];
        for (i = 0; i < NX; ++i) gx[k][i] += hx[k][i];
    }
    info->dual_residual = magmpc_qp_reduced_gradient(w, &gu[0][0], &gx[0][0], lambda1, 0);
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
        if (magmpc_row_is_inert(lo[r], hi[r]) || !(norm > MAGMPC_R(0.0))) continue;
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
 * magmpc_admm_residuals, whose gradients (scratch.grad) it reads.
 */
static magmpc_real magmpc_admm_scaled_ratio(const MAGMPC_WS_T* w) {
    const magmpc_real tiny = MAGMPC_R(1e-10);
    magmpc_real lambda1[MAGMPC_NX];
    magmpc_real primal = MAGMPC_R(0.0), scale_p = MAGMPC_R(0.0), scale_d = MAGMPC_R(0.0), dual;
    int k;
    for (k = 0; k < MAGMPC_N; ++k) {
#if MAGMPC_CROSS
        { /* the input rows' values with their part on x_k, each weighted as magmpc_admm_input_row_weight */
            magmpc_real cu[MAGMPC_NCU], cx[MAGMPC_NCX];
            int r;
            magmpc_admm_row_values(w, k, cu, cx);
            for (r = 0; r < MAGMPC_NCU; ++r) {
                const magmpc_real e = MAGMPC_SQRT(magmpc_admm_input_row_weight(w, k, r)); /* 1/‖c_r ⊙ D‖∞ */
                if (magmpc_row_is_inert(w->qp.lu[k][r], w->qp.uu[k][r])) continue;
                primal = magmpc_max(primal, MAGMPC_FABS(cu[r] - w->iterate.vu[k][r]) * e);
                scale_p = magmpc_max(scale_p, magmpc_max(MAGMPC_FABS(cu[r]), MAGMPC_FABS(w->iterate.vu[k][r])) * e);
            }
        }
#else
        primal = magmpc_max(primal, magmpc_admm_scaled_group(MAGMPC_NCU, MAGMPC_NU, &w->qp.F[k][0][0], w->iterate.u[k], w->iterate.vu[k], w->qp.lu[k],
                                                             w->qp.uu[k], w->scaling.u, &scale_p));
#endif
        primal = magmpc_max(primal, magmpc_admm_scaled_group(MAGMPC_NCX, MAGMPC_NX, &w->qp.G[k][0][0], w->iterate.x[k], w->iterate.vx[k], w->qp.lx[k],
                                                             w->qp.ux[k], w->scaling.x, &scale_p));
        scale_d = magmpc_max(scale_d, magmpc_admm_scaled_parts(MAGMPC_NU, w->scratch.grad.hu[k], w->scratch.grad.gu[k], w->scaling.u));
        scale_d = magmpc_max(scale_d, magmpc_admm_scaled_parts(MAGMPC_NX, w->scratch.grad.hx[k], w->scratch.grad.gx[k], w->scaling.x));
    }
    dual = magmpc_qp_reduced_gradient(w, &w->scratch.grad.gu[0][0], &w->scratch.grad.gx[0][0], lambda1, w->scaling.u);
    return (primal / magmpc_max(scale_p, tiny)) / magmpc_max(dual / magmpc_max(scale_d, tiny), tiny);
}


static int magmpc_admm_converged(const MAGMPC_INFO_T* info, const MAGMPC_SETTINGS_T* s, magmpc_real scale_p,
                                 magmpc_real scale_d) {
    return info->primal_residual <= s->eps_abs + s->eps_rel * scale_p &&
           info->dual_residual <= s->eps_abs + s->eps_rel * scale_d;
}


/* v ← Π(Cz): the splitting variable of an iterate whose z is to be judged on its own. */
MAGMPC_COLD static void magmpc_admm_project_rows(MAGMPC_WS_T* w, const magmpc_qp_costs* c) {
    magmpc_real cu[MAGMPC_NCU];
    magmpc_real cx[MAGMPC_NCX];
    int k, r;
    for (k = 0; k < MAGMPC_N; ++k) {
        magmpc_admm_row_values(w, k, cu, cx);
        /* A soft row constrains nothing (its penalty is in the cost): v = cz. */
        for (r = 0; r < MAGMPC_NCU; ++r)
            w->iterate.vu[k][r] = MAGMPC_SOFT_ROWS && c->soft_u[r] > MAGMPC_R(0.0) ? cu[r] : magmpc_clamp(cu[r], w->qp.lu[k][r], w->qp.uu[k][r]);
        for (r = 0; r < MAGMPC_NCX; ++r)
            w->iterate.vx[k][r] = MAGMPC_SOFT_ROWS && c->soft_x[r] > MAGMPC_R(0.0) ? cx[r] : magmpc_clamp(cx[r], w->qp.lx[k][r], w->qp.ux[k][r]);
    }
    if (MAGMPC_ELLIPSOID_COUNT > 0) {
        k = MAGMPC_N - 1;
        magmpc_mv(MAGMPC_NCX, MAGMPC_NX, &w->qp.G[k][0][0], w->iterate.x[k], cx);
        magmpc_admm_ball_update(cx + MAGMPC_ELLIPSOID_FIRST, c->ellipsoid_radius, MAGMPC_R(1.0),
                                &w->iterate.vx[k][MAGMPC_ELLIPSOID_FIRST], 0);
    }
}

#endif /* MAGMPC_ADMM_RESIDUALS_H */
