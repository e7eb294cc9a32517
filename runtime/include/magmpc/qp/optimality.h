/*
 * magmpc runtime: whether a point's multipliers are right for its row values — the tests both solvers apply to
 * the point they return, trusting none of their own bookkeeping: a hard row's multiplier has the sign its
 * active bound allows (complementarity), a soft row's lies in the subdifferential of its exact penalty
 * weight·dist(c z, [lo, hi]). Multipliers y enter the Lagrangian as + yᵀ(C z): y > 0 pushes the row down.
 */
#ifndef MAGMPC_QP_OPTIMALITY_H
#define MAGMPC_QP_OPTIMALITY_H

#include "magmpc/qp/problem.h"

/* A soft row's multiplier at its weight (within the rounding of the step that put it there): the row is
   violated. */
#define MAGMPC_SOFT_SATURATION_TOL MAGMPC_R(1e-3)
static inline int magmpc_qp_soft_saturated(magmpc_real y, magmpc_real weight) {
    return MAGMPC_FABS(y) >= (MAGMPC_R(1.0) - MAGMPC_SOFT_SATURATION_TOL) * weight;
}


/* A hard row's optimality (complementarity with the dual's sign): y > 0 only at the upper
   bound, y < 0 only at the lower one (within tol). A sign test alone would pass a two-sided row whose
   multiplier pushes away from the bound it sits at — a wrong active set with tiny residuals. */
static inline int magmpc_qp_hard_row_ok(magmpc_real cz, magmpc_real y, magmpc_real lo, magmpc_real hi, magmpc_real tol) {
    if (y > tol && cz < hi - tol) return 0;
    if (y < -tol && cz > lo + tol) return 0;
    return 1;
}

/* A soft row's optimality: y in the subdifferential of weight·dist(cz, [lo, hi]) — |y| ≤ weight;
   y > 0 only at or above hi and y < 0 only at or below lo; beyond a bound, y at ±weight. */
static inline int magmpc_qp_soft_row_ok(magmpc_real cz, magmpc_real y, magmpc_real lo, magmpc_real hi, magmpc_real weight,
                                   magmpc_real tol) {
    if (MAGMPC_FABS(y) > (MAGMPC_R(1.0) + MAGMPC_SOFT_SATURATION_TOL) * weight) return 0;
    if (y > tol && cz < hi - tol) return 0;
    if (y < -tol && cz > lo + tol) return 0;
    if (cz > hi + tol && !magmpc_qp_soft_saturated(y, weight)) return 0;
    if (cz < lo - tol && !magmpc_qp_soft_saturated(y, weight)) return 0;
    return 1;
}


/* The dual test of a row: complementarity for a hard row, the
   subdifferential for a soft one. */
static inline int magmpc_qp_row_dual_ok(magmpc_real cz, magmpc_real y, magmpc_real lo, magmpc_real hi, magmpc_real weight,
                                       magmpc_real tol) {
    return MAGMPC_SOFT_ROWS && weight > MAGMPC_R(0.0) ? magmpc_qp_soft_row_ok(cz, y, lo, hi, weight, tol)
                                                      : magmpc_qp_hard_row_ok(cz, y, lo, hi, tol);
}


#endif /* MAGMPC_QP_OPTIMALITY_H */
