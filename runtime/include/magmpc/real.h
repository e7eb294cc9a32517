/*
 * magmpc runtime: the scalar type of one instantiation.
 *
 * The runtime is instantiated by each generated solver for its own sizes and precision: the generated .c
 * defines MAGMPC_REAL_IS_FLOAT (1 for float32, 0 for float64) before including the runtime's
 * implementation headers. Everything in them is static, so two solvers of different precision and size
 * link into one binary.
 */
#ifndef MAGMPC_REAL_H
#define MAGMPC_REAL_H

#include <math.h>

#include "magmpc/mpc_layout.h"

#ifndef MAGMPC_REAL_IS_FLOAT
#error "define MAGMPC_REAL_IS_FLOAT to 1 (float32) or 0 (float64) before including magmpc/real.h"
#endif

#if MAGMPC_REAL_IS_FLOAT
#include "trig.h"
typedef float magmpc_real;
#define MAGMPC_SQRT(x) sqrtf(x)
#define MAGMPC_FABS(x) fabsf(x)
#define MAGMPC_SIN(x) magmpc_sinf(x) /* the same bits on every target (trig.h) */
#define MAGMPC_COS(x) magmpc_cosf(x)
#define MAGMPC_R(x) (x##f)
#define MAGMPC_REAL_MAX 3.402823466e+38f
#define MAGMPC_REAL_EPSILON 1.192092896e-07f
#else
typedef double magmpc_real;
#define MAGMPC_SQRT(x) sqrt(x)
#define MAGMPC_FABS(x) fabs(x)
#define MAGMPC_SIN(x) sin(x)
#define MAGMPC_COS(x) cos(x)
#define MAGMPC_R(x) (x)
#define MAGMPC_REAL_MAX 1.7976931348623157e+308
#define MAGMPC_REAL_EPSILON 2.2204460492503131e-16
#endif

/*
 * Loops over a stage's rows and columns have compile-time trip counts of 2 to a few dozen; unrolling them
 * fully removes the loop overhead that otherwise costs as much as the arithmetic on a Cortex-M4 (figures in
 * BENCHMARKS.md), at a fraction of -O3's code growth. Only these loops
 * are marked; the stage loops stay rolled, so code size does not grow with N.
 */
#if defined(__GNUC__) && !defined(__clang__) && (__GNUC__ >= 8)
#define MAGMPC_UNROLL _Pragma("GCC unroll 16")
#elif defined(__clang__)
#define MAGMPC_UNROLL _Pragma("clang loop unroll(full)")
#else
#define MAGMPC_UNROLL
#endif

/* Functions that run a few times per solve at most (setting up and finishing a polish): GCC and clang
   optimise them for size, which keeps the solver's code small without touching the iteration's loops. */
#if defined(__GNUC__) || defined(__clang__)
#define MAGMPC_COLD __attribute__((cold))
#else
#define MAGMPC_COLD
#endif

/* A function that stays one function: its callees of a single call site are inlined into it, and it is not
   copied into each of its own callers (keeps the hot step in one piece, and the code small). */
#if defined(__GNUC__) || defined(__clang__)
#define MAGMPC_NOINLINE __attribute__((noinline))
#else
#define MAGMPC_NOINLINE
#endif

/* A small accessor inlined at every use (its struct result then costs nothing: the caller keeps the fields it
   reads in registers). */
#if defined(__GNUC__) || defined(__clang__)
#define MAGMPC_INLINE inline __attribute__((always_inline))
#else
#define MAGMPC_INLINE inline
#endif

/* Bounds at or beyond this magnitude are "no bound" (MAGMPC_NO_BOUND, magmpc/mpc_layout.h). */
#define MAGMPC_INFINITY_BOUND ((magmpc_real)MAGMPC_NO_BOUND)

/* 1 when x is neither NaN nor ±Inf, without calling isfinite (not in every freestanding libm). */
static inline int magmpc_is_finite(magmpc_real x) {
    return x == x && x <= MAGMPC_REAL_MAX && x >= -MAGMPC_REAL_MAX;
}

static inline magmpc_real magmpc_min(magmpc_real a, magmpc_real b) { return a < b ? a : b; }
static inline magmpc_real magmpc_max(magmpc_real a, magmpc_real b) { return a > b ? a : b; }
static inline magmpc_real magmpc_clamp(magmpc_real x, magmpc_real lo, magmpc_real hi) {
    return x < lo ? lo : (x > hi ? hi : x);
}

#endif /* MAGMPC_REAL_H */
