/*
 * magmpc runtime: sine and cosine of a float, computed here from IEEE additions and multiplications only,
 * so that a float32 solver gives the same bits on every target (newlib's and glibc's sinf/cosf differ in
 * the last bit for some arguments, and a replay of the board's solves on the host must be exact).
 *
 * Range reduction by k = round(x · 2/π) with π/2 in three parts (Cody–Waite; each part has few enough bits
 * that k · part is exact for |x| < 8192), then minimax polynomials on [−π/4, π/4] (Cephes' sinf/cosf
 * coefficients); |x| ≥ 8192 is first reduced by fmodf (exact) modulo the float nearest 2π. Error: a few
 * float ulps (tests/runtime). Needs -ffp-contract=off, as the whole runtime (no fused multiply-adds).
 */
#ifndef MAGMPC_TRIG_H
#define MAGMPC_TRIG_H

#include <math.h>

/* One copy per solver, not one per call site: it runs a few times per stage and solve, and inlining it
   costs more code than calls cost time. */
#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline))
#endif
static void magmpc_sincosf(float x, float* s, float* c) {
    const float half_pi_1 = 1.5703125f, half_pi_2 = 4.837512969970703125e-4f, half_pi_3 = 7.54978995489188216e-8f;
    float r, z, ps, pc, k;
    int q;
    if (!(x == x) || x > 3.4e38f || x < -3.4e38f) { /* NaN, ±Inf: NaN, as sinf */
        *s = *c = x - x;
        return;
    }
    if (x >= 8192.0f || x <= -8192.0f) x = fmodf(x, 6.28318548f);
    k = x * 0.636619772f;
    k = k >= 0.0f ? (float)(int)(k + 0.5f) : (float)(int)(k - 0.5f);
    r = ((x - k * half_pi_1) - k * half_pi_2) - k * half_pi_3;
    z = r * r;
    ps = r + r * z * (-1.6666654611e-1f + z * (8.3321608736e-3f + z * -1.9515295891e-4f));
    pc = 1.0f - 0.5f * z + z * z * (4.166664568298827e-2f + z * (-1.388731625493765e-3f + z * 2.443315711809948e-5f));
    q = (int)k & 3;
    switch (q) {
        case 0: *s = ps; *c = pc; break;
        case 1: *s = pc; *c = -ps; break;
        case 2: *s = -ps; *c = -pc; break;
        default: *s = -pc; *c = ps; break;
    }
}

static inline float magmpc_sinf(float x) {
    float s, c;
    magmpc_sincosf(x, &s, &c);
    return s;
}

static inline float magmpc_cosf(float x) {
    float s, c;
    magmpc_sincosf(x, &s, &c);
    return c;
}

#endif /* MAGMPC_TRIG_H */
