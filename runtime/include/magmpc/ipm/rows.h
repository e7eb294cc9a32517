/*
 * magmpc runtime, interior point: the algebra of one constraint row lo ≤ c z ≤ hi of the stage-wise QP.
 *
 * A row has up to three inequalities ("sides"), each with its slack and multiplier: the lower side
 * c z − lo + t − s_lo = 0, the upper side hi − c z + t − s_hi = 0, and t ≥ 0 for its elastic slack t, which
 * costs w·t (w: the exact-penalty weight of a soft row; a hard state row gets MAGMPC_IPM_ELASTIC_WEIGHT, so
 * that every problem has an interior; a hard input row has no t). A side without a finite bound does not
 * exist. The row's variables sit in q[MAGMPC_IPM_ROW_VARIABLES], what an iteration keeps of it in
 * p[MAGMPC_IPM_ROW_SCRATCH] (magmpc/mpc_layout.h).
 *
 * Eliminating the row's slacks, multipliers and t from the Newton system of the perturbed KKT conditions
 * leaves a weight W on c cᵀ in the Hessian of the Riccati step and a term c·h in its linear term, both scalars
 * per row; after the step, the row's own directions follow from Δv = c Δz. With D = multiplier / slack of a
 * side and e = (r_c + multiplier·r)/slack for the side's complementarity target r_c (s·z for the predictor,
 * s·z + Δs_pΔz_p − σμ for the corrector):
 *   W  = D_lo + D_hi − (D_lo − D_hi)² / (D_lo + D_hi + D_t)              (the second term only with a t)
 *   h  = e_lo − e_hi − (D_lo − D_hi)(r_t + e_lo + e_hi + e_t) / (D_lo + D_hi + D_t)
 *   Δt = −(r_t + e_lo + e_hi + e_t + (D_lo − D_hi) Δv) / (D_lo + D_hi + D_t)
 * with r_t = w − z_lo − z_hi − z_t, the dual residual of t (an elastic row keeps w − z_t, MAGMPC_IPM_Z_T).
 */
#ifndef MAGMPC_IPM_ROWS_H
#define MAGMPC_IPM_ROWS_H

#include "magmpc/mpc_layout.h"
#include "magmpc/real.h"

/* Which sides a row has, and whether its t is elastic (a hard row's, with a large weight). */
typedef struct magmpc_ipm_sides {
    int lo, hi, t, elastic;
} magmpc_ipm_sides;

static magmpc_ipm_sides magmpc_ipm_row_sides(magmpc_real lo, magmpc_real hi, magmpc_real weight, int elastic) {
    magmpc_ipm_sides s;
    s.lo = lo > -MAGMPC_INFINITY_BOUND;
    s.hi = hi < MAGMPC_INFINITY_BOUND;
    s.t = weight > MAGMPC_R(0.0) && (s.lo || s.hi);
    s.elastic = elastic && s.t;
    return s;
}

/* A step of every variable of a row. */
typedef struct magmpc_ipm_row_step {
    magmpc_real t, s_lo, s_hi, z_lo, z_hi, z_t;
} magmpc_ipm_row_step;

/* t's multiplier z_t (an elastic row keeps w − z_t). */
static magmpc_real magmpc_ipm_z_t(magmpc_ipm_sides sd, magmpc_real weight, const magmpc_real* q) {
    return sd.elastic ? weight - q[MAGMPC_IPM_Z_T] : q[MAGMPC_IPM_Z_T];
}

/* Residuals and ratios of the row at its value v, into p. */
static void magmpc_ipm_row_linearize(magmpc_ipm_sides sd, magmpc_real lo, magmpc_real hi, magmpc_real weight, magmpc_real v,
                                     const magmpc_real* q, magmpc_real* p) {
    p[MAGMPC_IPM_R_LO] = sd.lo ? v - lo + q[MAGMPC_IPM_T] - q[MAGMPC_IPM_S_LO] : MAGMPC_R(0.0);
    p[MAGMPC_IPM_R_HI] = sd.hi ? hi - v + q[MAGMPC_IPM_T] - q[MAGMPC_IPM_S_HI] : MAGMPC_R(0.0);
    p[MAGMPC_IPM_R_T] = !sd.t ? MAGMPC_R(0.0)
                       : sd.elastic ? q[MAGMPC_IPM_Z_T] - q[MAGMPC_IPM_Z_LO] - q[MAGMPC_IPM_Z_HI]
                                    : weight - q[MAGMPC_IPM_Z_LO] - q[MAGMPC_IPM_Z_HI] - q[MAGMPC_IPM_Z_T];
    p[MAGMPC_IPM_D_LO] = sd.lo ? q[MAGMPC_IPM_Z_LO] / q[MAGMPC_IPM_S_LO] : MAGMPC_R(0.0);
    p[MAGMPC_IPM_D_HI] = sd.hi ? q[MAGMPC_IPM_Z_HI] / q[MAGMPC_IPM_S_HI] : MAGMPC_R(0.0);
    p[MAGMPC_IPM_D_T] = sd.t ? magmpc_ipm_z_t(sd, weight, q) / q[MAGMPC_IPM_T] : MAGMPC_R(0.0);
    p[MAGMPC_IPM_INV_D_SUM] = sd.t ? MAGMPC_R(1.0) / (p[MAGMPC_IPM_D_LO] + p[MAGMPC_IPM_D_HI] + p[MAGMPC_IPM_D_T]) : MAGMPC_R(0.0);
}

/* The row's weight W on c cᵀ in the step's Hessian, written without the cancellation of the form above:
   W = (4 D_lo D_hi + (D_lo + D_hi) D_t) / (D_lo + D_hi + D_t) with a t, D_lo + D_hi without. */
static magmpc_real magmpc_ipm_row_weight(magmpc_ipm_sides sd, const magmpc_real* p) {
    const magmpc_real a = p[MAGMPC_IPM_D_LO], b = p[MAGMPC_IPM_D_HI];
    if (!sd.t) return a + b;
    return (MAGMPC_R(4.0) * a * b + (a + b) * p[MAGMPC_IPM_D_T]) * p[MAGMPC_IPM_INV_D_SUM];
}

/* The e terms for complementarity targets c_lo, c_hi, c_t, into p. */
static void magmpc_ipm_row_set_e(magmpc_ipm_sides sd, const magmpc_real* q, magmpc_real c_lo, magmpc_real c_hi, magmpc_real c_t,
                                 magmpc_real* p) {
    p[MAGMPC_IPM_E_LO] = sd.lo ? (c_lo + q[MAGMPC_IPM_Z_LO] * p[MAGMPC_IPM_R_LO]) / q[MAGMPC_IPM_S_LO] : MAGMPC_R(0.0);
    p[MAGMPC_IPM_E_HI] = sd.hi ? (c_hi + q[MAGMPC_IPM_Z_HI] * p[MAGMPC_IPM_R_HI]) / q[MAGMPC_IPM_S_HI] : MAGMPC_R(0.0);
    p[MAGMPC_IPM_E_T] = sd.t ? c_t / q[MAGMPC_IPM_T] : MAGMPC_R(0.0);
}

/* h: the row's term in the step's linear term (times c). */
static magmpc_real magmpc_ipm_row_h(const magmpc_real* p) {
    const magmpc_real e_sum = p[MAGMPC_IPM_R_T] + p[MAGMPC_IPM_E_LO] + p[MAGMPC_IPM_E_HI] + p[MAGMPC_IPM_E_T];
    return p[MAGMPC_IPM_E_LO] - p[MAGMPC_IPM_E_HI] - (p[MAGMPC_IPM_D_LO] - p[MAGMPC_IPM_D_HI]) * e_sum * p[MAGMPC_IPM_INV_D_SUM];
}

/* Δt for the row step Δv (0 without a t: INV_D_SUM is 0). */
static magmpc_real magmpc_ipm_row_dt(const magmpc_real* p, magmpc_real dv) {
    const magmpc_real e_sum = p[MAGMPC_IPM_R_T] + p[MAGMPC_IPM_E_LO] + p[MAGMPC_IPM_E_HI] + p[MAGMPC_IPM_E_T];
    return -(e_sum + (p[MAGMPC_IPM_D_LO] - p[MAGMPC_IPM_D_HI]) * dv) * p[MAGMPC_IPM_INV_D_SUM];
}

/* Every direction of the row for its step Δv, Δt (p[MAGMPC_IPM_DV], p[MAGMPC_IPM_DT]); missing sides stay 0.
   The multipliers' steps follow from their complementarity, Δz = −e − D·Δs — except, on a row with a t, for
   the side of the largest D: its Δz is the rest of t's linearised dual equation Δz_lo + Δz_hi + Δz_t = r_t.
   That side's D·Δs multiplies a Δs that is a small difference of Δv and Δt (a violated soft row: s_hi → 0
   with z_hi → w; a hard row: t → 0 with z_t → w), so the equation gives its Δz in moderate numbers, while
   the complementarity form would pass Δs's rounding, times D, to the small multiplier of another side. */
static magmpc_ipm_row_step magmpc_ipm_row_directions(magmpc_ipm_sides sd, const magmpc_real* p) {
    const magmpc_real dv = p[MAGMPC_IPM_DV], dt = p[MAGMPC_IPM_DT];
    const magmpc_real d_lo = p[MAGMPC_IPM_D_LO], d_hi = p[MAGMPC_IPM_D_HI], d_t = p[MAGMPC_IPM_D_T];
    magmpc_ipm_row_step d;
    d.t = dt;
    d.s_lo = sd.lo ? p[MAGMPC_IPM_R_LO] + dv + dt : MAGMPC_R(0.0);
    d.s_hi = sd.hi ? p[MAGMPC_IPM_R_HI] - dv + dt : MAGMPC_R(0.0);
    d.z_lo = sd.lo ? -p[MAGMPC_IPM_E_LO] - d_lo * (dv + dt) : MAGMPC_R(0.0);
    d.z_hi = sd.hi ? -p[MAGMPC_IPM_E_HI] - d_hi * (dt - dv) : MAGMPC_R(0.0);
    d.z_t = sd.t ? -p[MAGMPC_IPM_E_T] - d_t * dt : MAGMPC_R(0.0);
    if (sd.t) {
        if (d_t >= d_lo && d_t >= d_hi) d.z_t = p[MAGMPC_IPM_R_T] - d.z_lo - d.z_hi;
        else if (d_lo >= d_hi) d.z_lo = p[MAGMPC_IPM_R_T] - d.z_hi - d.z_t;
        else d.z_hi = p[MAGMPC_IPM_R_T] - d.z_lo - d.z_t;
    }
    return d;
}

/* The largest α ≤ limit with q + α·Δq ≥ 0 for every variable of the row's sides. */
static magmpc_real magmpc_ipm_step_limit(magmpc_real x, magmpc_real dx, magmpc_real limit) {
    return dx < MAGMPC_R(0.0) && -x > limit * dx ? -x / dx : limit;
}
static magmpc_real magmpc_ipm_row_step_limit(magmpc_ipm_sides sd, magmpc_real weight, const magmpc_real* q,
                                             const magmpc_ipm_row_step* d, magmpc_real limit) {
    if (sd.lo) {
        limit = magmpc_ipm_step_limit(q[MAGMPC_IPM_S_LO], d->s_lo, limit);
        limit = magmpc_ipm_step_limit(q[MAGMPC_IPM_Z_LO], d->z_lo, limit);
    }
    if (sd.hi) {
        limit = magmpc_ipm_step_limit(q[MAGMPC_IPM_S_HI], d->s_hi, limit);
        limit = magmpc_ipm_step_limit(q[MAGMPC_IPM_Z_HI], d->z_hi, limit);
    }
    if (sd.t) {
        limit = magmpc_ipm_step_limit(q[MAGMPC_IPM_T], d->t, limit);
        limit = magmpc_ipm_step_limit(magmpc_ipm_z_t(sd, weight, q), d->z_t, limit);
    }
    return limit;
}

/* The predictor's terms of the row: sums[0..2] += Σ s z, Σ (s Δz + z Δs), Σ Δs Δz over its sides, and each side's
   Δs Δz into p (MAGMPC_IPM_DSDZ_LO, _HI, _T: the corrector's second-order terms). */
static void magmpc_ipm_row_predictor_terms(magmpc_ipm_sides sd, magmpc_real weight, const magmpc_real* q, const magmpc_ipm_row_step* d,
                                           magmpc_real* p, magmpc_real* sums) {
    p[MAGMPC_IPM_DSDZ_LO] = p[MAGMPC_IPM_DSDZ_HI] = p[MAGMPC_IPM_DSDZ_T] = MAGMPC_R(0.0);
    if (sd.lo) {
        p[MAGMPC_IPM_DSDZ_LO] = d->s_lo * d->z_lo;
        sums[0] += q[MAGMPC_IPM_S_LO] * q[MAGMPC_IPM_Z_LO];
        sums[1] += q[MAGMPC_IPM_S_LO] * d->z_lo + q[MAGMPC_IPM_Z_LO] * d->s_lo;
        sums[2] += p[MAGMPC_IPM_DSDZ_LO];
    }
    if (sd.hi) {
        p[MAGMPC_IPM_DSDZ_HI] = d->s_hi * d->z_hi;
        sums[0] += q[MAGMPC_IPM_S_HI] * q[MAGMPC_IPM_Z_HI];
        sums[1] += q[MAGMPC_IPM_S_HI] * d->z_hi + q[MAGMPC_IPM_Z_HI] * d->s_hi;
        sums[2] += p[MAGMPC_IPM_DSDZ_HI];
    }
    if (sd.t) {
        const magmpc_real z_t = magmpc_ipm_z_t(sd, weight, q);
        p[MAGMPC_IPM_DSDZ_T] = d->t * d->z_t;
        sums[0] += q[MAGMPC_IPM_T] * z_t;
        sums[1] += q[MAGMPC_IPM_T] * d->z_t + z_t * d->t;
        sums[2] += p[MAGMPC_IPM_DSDZ_T];
    }
}

/* Σ slack·multiplier over the row's sides after a step α·d (α = 0: now). */
static magmpc_real magmpc_ipm_row_complementarity(magmpc_ipm_sides sd, magmpc_real weight, const magmpc_real* q,
                                                  const magmpc_ipm_row_step* d, magmpc_real alpha) {
    magmpc_real sum = MAGMPC_R(0.0);
    if (sd.lo) sum += (q[MAGMPC_IPM_S_LO] + alpha * d->s_lo) * (q[MAGMPC_IPM_Z_LO] + alpha * d->z_lo);
    if (sd.hi) sum += (q[MAGMPC_IPM_S_HI] + alpha * d->s_hi) * (q[MAGMPC_IPM_Z_HI] + alpha * d->z_hi);
    if (sd.t) sum += (q[MAGMPC_IPM_T] + alpha * d->t) * (magmpc_ipm_z_t(sd, weight, q) + alpha * d->z_t);
    return sum;
}

#endif /* MAGMPC_IPM_ROWS_H */
