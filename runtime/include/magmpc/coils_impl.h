/*
 * magmpc runtime: coil-current mapping and rolling-field generation (shared/DESIGN.md §2), instantiated by a
 * generated coil file for its sizes and precision.
 *
 * Before including, the generated .c defines (the contract, checked: magmpc/instance.h):
 *   MAGMPC_REAL_IS_FLOAT     1 float32, 0 float64 (then includes magmpc/real.h)
 *   MAGMPC_COILS_NC          number of coils (3..16)
 *   MAGMPC_COILS_MODEL       the field model, MAGMPC_COILS_MODEL_DIPOLE, _POLY or _MULTIPOLE (coils_layout.h)
 *   MAGMPC_COILS_DEGREE      total degree of the polynomial model (POLY only)
 *   MAGMPC_COILS_NT          number of basis terms, (D+1)(D+2)(D+3)/6 (1 for the other models)
 *   MAGMPC_COILS_NS, _NO, _NK, _HAS_A   sources, orders, keep-out balls, any A term (MULTIPOLE only)
 *   MAGMPC_COILS_MAP_ROWS    rows the mapping satisfies: 3 (field only) or 8 (field and gradient)
 *   MAGMPC_COILS_ROLL_LARGEST  1: the roll's amplitude is the largest the null space holds (needs NC > MAP_ROWS);
 *                            0: the minimum-power turn scaled to fit
 *   MAGMPC_COILS_WS_T        the generated workspace type (fields: MAGMPC_COILS_FIELDS)
 *
 * Units: SI throughout — positions m, field T, gradient T/m, currents A, power W, time s.
 *
 * The mapping solves the weighted rows W A I = y for minimum power Σ R_e i_e² (all coils free: an LQ
 * factorisation of W A D^½, D = diag(1/R_e)). When a coil goes over its limit it uses the null space: the
 * offending coils are held at their limits and the rest re-solved (redistribution; at most NC rounds).
 * When even that fails, the whole request is scaled down — field direction kept — by bisection on the scale
 * (MAGMPC_COILS_BISECTIONS steps), starting from the exact scale of the plain minimum-power solution.
 */
#ifndef MAGMPC_COILS_IMPL_H
#define MAGMPC_COILS_IMPL_H

#include <string.h> /* memcpy: a planned turn adopted field by field */

#include "magmpc/coils_layout.h"

#define MAGMPC_INSTANCE_PART_COILS
#include "magmpc/instance.h"
#if MAGMPC_COILS_MAP_ROWS != 3 && MAGMPC_COILS_MAP_ROWS != 8
#error "MAGMPC_COILS_MAP_ROWS must be 3 or 8"
#endif
#if MAGMPC_COILS_NC < MAGMPC_COILS_MAP_ROWS
#error "the mapping needs at least as many coils as rows"
#endif

/* Bisection steps on the request's scale when the limits bind: the scale is found to 2^-12 of its bracket. */
#define MAGMPC_COILS_BISECTIONS 12

#if MAGMPC_COILS_ROLL_LARGEST && MAGMPC_COILS_NC <= MAGMPC_COILS_MAP_ROWS
#error "the largest roll needs more coils than mapping rows"
#endif
/* The largest roll's iterations stop when the amplitude is certified within this fraction of the optimum
   (a test sets 0 to run it to its cap: magmpc/instance.h)... */
#ifndef MAGMPC_COILS_ROLL_GAP
#define MAGMPC_COILS_ROLL_GAP MAGMPC_R(0.01)
#endif
/* ... or after this many re-weighted solves. */
#define MAGMPC_COILS_ROLL_ITERATIONS 30
/* Smallest coil weight relative to the largest: bounds the column scale's spread (the factorisation's rank test
   is relative to the largest row norm). */
#if MAGMPC_REAL_IS_FLOAT
#define MAGMPC_COILS_ROLL_WEIGHT_FLOOR MAGMPC_R(1e-4)
#else
#define MAGMPC_COILS_ROLL_WEIGHT_FLOOR MAGMPC_R(1e-8)
#endif

/* Complete unrolling of the largest roll's loops over the coils (their trip count is a compile-time constant):
   at -O2 GCC keeps them as loops, whose counting costs as much as their arithmetic. */
#if defined(__GNUC__) && !defined(__clang__)
#define MAGMPC_COILS_UNROLL _Pragma("GCC unroll 16")
#else
#define MAGMPC_COILS_UNROLL
#endif

#define MAGMPC_COILS_TWO_PI MAGMPC_R(6.283185307179586)

/* The algorithm, by concern. */
#include "magmpc/coils/model.h"
#include "magmpc/coils/solve.h"
#include "magmpc/coils/roll.h"
#include "magmpc/coils/api.h"

#endif /* MAGMPC_COILS_IMPL_H */
