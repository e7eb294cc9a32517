/*
 * magmpc runtime: sums that keep about twice the working precision, for the few residuals whose digits decide
 * the answer. Near an optimum the Lagrangian's gradient is a small difference of large terms (Hz against Cᵀy,
 * summed through the costates over the horizon): computed in float32 its rounding, ε·‖Hz‖·N, is what the
 * reduced gradient can be trusted to, and divided by the smallest curvature of an ill-conditioned problem it is
 * the error of the inputs. A residual computed wider and a step solved in the working precision (iterative
 * refinement) gain those digits back; no float64 arithmetic is needed for it.
 *
 * In float32 a wide value is an unevaluated sum hi + lo of two floats (double-float arithmetic: the exact
 * product by a fused multiply-add, the exact sum by Knuth's two-sum), about 44 bits; on a Cortex-M4F each
 * multiply-add is ten single-precision instructions. In float64 it is the double itself (lo stays 0).
 */
#ifndef MAGMPC_QP_WIDE_H
#define MAGMPC_QP_WIDE_H

#include "magmpc/real.h"

typedef struct magmpc_wide {
    magmpc_real hi, lo;
} magmpc_wide;

static MAGMPC_INLINE magmpc_wide magmpc_wide_of(magmpc_real a) {
    magmpc_wide r;
    r.hi = a;
    r.lo = MAGMPC_R(0.0);
    return r;
}

static MAGMPC_INLINE magmpc_real magmpc_wide_round(magmpc_wide a) { return a.hi + a.lo; }

#if MAGMPC_REAL_IS_FLOAT
/* a + b: the sum of the high parts exact (Knuth's two-sum), its error and the low parts added into lo — the
   compensated sum of Ogita, Rump and Oishi, as accurate as twice the precision would be, without renormalising
   at every term. */
static MAGMPC_INLINE magmpc_wide magmpc_wide_add_parts(magmpc_wide a, float b_hi, float b_lo) {
    magmpc_wide r;
    const float bb = (r.hi = a.hi + b_hi) - a.hi;
    r.lo = a.lo + b_lo + ((a.hi - (r.hi - bb)) + (b_hi - bb));
    return r;
}
/* The same value with |lo| ≤ ulp(hi)/2, hi its rounding to float (Dekker's fast two-sum): for what is kept. */
static MAGMPC_INLINE magmpc_wide magmpc_wide_normalise(magmpc_wide a) {
    magmpc_wide r;
    r.hi = a.hi + a.lo;
    r.lo = a.lo - (r.hi - a.hi);
    return r;
}
/* a + x·y, the product exact (x·y − p by one rounding-free fused multiply-add). The matrices these sums run
   over are mostly zeros (diagonal weights, a model's sparse A and B, rows on one or two variables), and a zero
   factor adds nothing: it is skipped, for a branch instead of ten operations. */
static MAGMPC_INLINE magmpc_wide magmpc_wide_mac(magmpc_wide a, float x, float y) {
    float p;
    if (x == 0.0f || y == 0.0f) return a;
    p = x * y;
    return magmpc_wide_add_parts(a, p, fmaf(x, y, -p));
}
/* a + x·y for a wide x. */
static MAGMPC_INLINE magmpc_wide magmpc_wide_mac_wide(magmpc_wide a, magmpc_wide x, float y) {
    float p;
    if (y == 0.0f) return a;
    p = x.hi * y;
    return magmpc_wide_add_parts(a, p, fmaf(x.hi, y, -p) + x.lo * y);
}
static MAGMPC_INLINE magmpc_wide magmpc_wide_add(magmpc_wide a, magmpc_wide b) { return magmpc_wide_add_parts(a, b.hi, b.lo); }
static MAGMPC_INLINE magmpc_wide magmpc_wide_add_real(magmpc_wide a, float b) { return magmpc_wide_add_parts(a, b, 0.0f); }
#else
static MAGMPC_INLINE magmpc_wide magmpc_wide_mac(magmpc_wide a, double x, double y) {
    a.hi += x * y;
    return a;
}
static MAGMPC_INLINE magmpc_wide magmpc_wide_mac_wide(magmpc_wide a, magmpc_wide x, double y) {
    a.hi += x.hi * y;
    return a;
}
static MAGMPC_INLINE magmpc_wide magmpc_wide_add(magmpc_wide a, magmpc_wide b) {
    a.hi += b.hi;
    return a;
}
static MAGMPC_INLINE magmpc_wide magmpc_wide_add_real(magmpc_wide a, double b) {
    a.hi += b;
    return a;
}
static MAGMPC_INLINE magmpc_wide magmpc_wide_normalise(magmpc_wide a) { return a; }
#endif

/* a − b */
static MAGMPC_INLINE magmpc_wide magmpc_wide_sub_real(magmpc_wide a, magmpc_real b) { return magmpc_wide_add_real(a, -b); }

#endif /* MAGMPC_QP_WIDE_H */
