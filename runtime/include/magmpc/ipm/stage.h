/*
 * magmpc runtime, interior point: the rows of a stage as the IPM workspace holds them (bounds, weights, the
 * row's interior-point variables and scratch), their values, and the rollout of the inputs. Constants of the
 * method that the iteration and its polish share live here too.
 */
#ifndef MAGMPC_IPM_STAGE_H
#define MAGMPC_IPM_STAGE_H

#include "magmpc/ipm/rows.h"
#include "magmpc/qp/cross.h"
#include "magmpc/qp/problem.h"

/* The penalty on the elastic slack of a hard state row, in units of its multipliers' scale η (magmpc/ipm/scale.h):
   far above the multipliers of a feasible problem, and raised by MAGMPC_IPM_GAIN_STEP, up to MAGMPC_IPM_GAIN_MAX
   times, while a converged point still leans on an elastic slack (an exact penalty is exact only above the
   largest multiplier, which no scale estimate bounds). */
#define MAGMPC_IPM_ELASTIC_WEIGHT MAGMPC_R(1e5)
#define MAGMPC_IPM_GAIN_STEP MAGMPC_R(100.0)
#define MAGMPC_IPM_GAIN_MAX MAGMPC_R(1e4)
/* ... and only while the cost's gradient is at least this fraction of the penalty's (magmpc/mpc_ipm_impl.h). */
#define MAGMPC_IPM_GAIN_PUSH MAGMPC_R(0.1)
/* An elastic row's penalty is saturated once its z_t is below this fraction of its weight. */
#define MAGMPC_IPM_SATURATED MAGMPC_R(1e-3)
/* Fraction of the step to the boundary. */
#define MAGMPC_IPM_STEP_FRACTION MAGMPC_R(0.995)
/* The Riccati step's σ: only keeps its pivots positive (every row already adds a positive weight). */
#if MAGMPC_REAL_IS_FLOAT
#define MAGMPC_IPM_REGULARIZATION MAGMPC_R(1e-7)
#define MAGMPC_IPM_TINY MAGMPC_R(1e-30)
#else
#define MAGMPC_IPM_REGULARIZATION MAGMPC_R(1e-10)
#define MAGMPC_IPM_TINY MAGMPC_R(1e-200)
#endif
/* σ's raise where the factorisation loses a pivot, and how many a solve may make (magmpc/mpc_ipm_impl.h). */
#define MAGMPC_IPM_SIGMA_STEP MAGMPC_R(100.0)
#define MAGMPC_IPM_SIGMA_RAISES 2
/* A step shorter than this makes no progress. */
#define MAGMPC_IPM_MIN_STEP MAGMPC_R(1e-10)
/* Slacks and multipliers of a start, in units of their row's scales ρ and η (magmpc/ipm/scale.h). */
#define MAGMPC_IPM_START MAGMPC_R(0.3)

/* State rows from this index on need no elastic slack: rows that the model keeps satisfiable whatever the state
   (a unicycle's rows on the input in force with rate terms: holding the command meets them). Hard, like the
   input rows. The instance sets it (magmpc/instance.h): MAGMPC_NCX when there are none. */

/* One row of stage k: its bounds, the weight of its t, its variables and its scratch. r < NCU: an input row;
   then the state rows. */
typedef struct magmpc_ipm_row {
    magmpc_real lo, hi, weight;
    magmpc_real inv_scale, dual; /* 1/ρ and η of magmpc/ipm/scale.h: the row's units and its multipliers' */
    int hard; /* a hard row (a violation of it makes the problem infeasible) */
    magmpc_real* q;
    magmpc_real* p;
    magmpc_ipm_sides sides;
} magmpc_ipm_row;

static MAGMPC_INLINE magmpc_ipm_row magmpc_ipm_row_at(MAGMPC_WS_T* w, const magmpc_qp_costs* c, int k, int r) {
    magmpc_ipm_row row;
    if (r < MAGMPC_NCU) {
        row.lo = w->qp.lu[k][r];
        row.hi = w->qp.uu[k][r];
        row.hard = !(c->soft_u[r] > MAGMPC_R(0.0));
        row.q = w->iterate.ru[k][r];
        row.p = w->rows.u[k][r];
        row.inv_scale = row.p[MAGMPC_IPM_INV_SCALE];
        row.dual = w->scale.cost * row.inv_scale;
        /* a hard row coupled with x_k is elastic, as a state row is (x_k may leave it no point) */
        row.weight = !row.hard ? c->soft_u[r]
                   : r >= MAGMPC_COUPLED_U_FIRST ? MAGMPC_IPM_ELASTIC_WEIGHT * w->scale.gain * row.dual
                                                 : MAGMPC_R(0.0);
    } else {
        const int j = r - MAGMPC_NCU;
        row.lo = w->qp.lx[k][j];
        row.hi = w->qp.ux[k][j];
        row.hard = !(c->soft_x[j] > MAGMPC_R(0.0));
        row.q = w->iterate.rx[k][j];
        row.p = w->rows.x[k][j];
        row.inv_scale = row.p[MAGMPC_IPM_INV_SCALE];
        row.dual = w->scale.cost * row.inv_scale;
        row.weight = !row.hard ? c->soft_x[j]
                   : j < MAGMPC_INELASTIC_X_FIRST ? MAGMPC_IPM_ELASTIC_WEIGHT * w->scale.gain * row.dual
                                                  : MAGMPC_R(0.0);
    }
    row.sides = magmpc_ipm_row_sides(row.lo, row.hi, row.weight, r >= MAGMPC_COUPLED_U_FIRST && row.hard);
    return row;
}

/* The row values of stage k: cu = F_k u (+ E_k x_k), cx = G_k x (of the iterate, or of a step: xk from
   MAGMPC_QP_START, NULL for a step's x_0). */
static void magmpc_ipm_row_values(const MAGMPC_WS_T* w, int k, const magmpc_real* u, const magmpc_real* xk, const magmpc_real* x,
                                  magmpc_real* cu, magmpc_real* cx) {
    magmpc_mv(MAGMPC_NCU, MAGMPC_NU, &w->qp.F[k][0][0], u, cu);
    magmpc_qp_cross_rows(w, k, xk, cu);
    magmpc_mv(MAGMPC_NCX, MAGMPC_NX, &w->qp.G[k][0][0], x, cx);
}

/* x ← the rollout of the iterate's inputs from x0 (the dynamics, exactly). */
static void magmpc_ipm_rollout(MAGMPC_WS_T* w) {
    magmpc_real bu[MAGMPC_NX];
    const magmpc_real* prev = w->qp.x0;
    int k, i;
    for (k = 0; k < MAGMPC_N; ++k) {
        magmpc_mv(MAGMPC_NX, MAGMPC_NX, &w->qp.A[k][0][0], prev, w->iterate.x[k]);
        magmpc_mv(MAGMPC_NX, MAGMPC_NU, &w->qp.B[k][0][0], w->iterate.u[k], bu);
        MAGMPC_UNROLL for (i = 0; i < MAGMPC_NX; ++i) w->iterate.x[k][i] += bu[i];
        prev = w->iterate.x[k];
    }
}

#endif /* MAGMPC_IPM_STAGE_H */
