/*
 * magmpc runtime: the small dense kernels of the stage-wise QP solvers — matrix-vector products, the
 * Cholesky factorisation of a stage-sized block and its solve, the ∞-norm — and the test of a row without
 * bounds. Sizes are compile-time constants of the instantiation: the inner loops carry MAGMPC_UNROLL.
 */
#ifndef MAGMPC_QP_KERNELS_H
#define MAGMPC_QP_KERNELS_H

#include "magmpc/real.h"

static inline int magmpc_row_is_inert(magmpc_real lo, magmpc_real hi) {
    return lo <= -MAGMPC_INFINITY_BOUND && hi >= MAGMPC_INFINITY_BOUND;
}


/* out = Mᵀ v for an r×c row-major matrix M (r rows of length c). */
static inline void magmpc_mtv(int r, int c, const magmpc_real* M, const magmpc_real* v, magmpc_real* out) {
    int i, j;
    MAGMPC_UNROLL for (j = 0; j < c; ++j) out[j] = MAGMPC_R(0.0);
    MAGMPC_UNROLL for (i = 0; i < r; ++i)
        MAGMPC_UNROLL for (j = 0; j < c; ++j) out[j] += M[i * c + j] * v[i];
}


/* out = M v. */
static inline void magmpc_mv(int r, int c, const magmpc_real* M, const magmpc_real* v, magmpc_real* out) {
    int i, j;
    MAGMPC_UNROLL for (i = 0; i < r; ++i) {
        magmpc_real acc = MAGMPC_R(0.0);
        MAGMPC_UNROLL for (j = 0; j < c; ++j) acc += M[i * c + j] * v[j];
        out[i] = acc;
    }
}


/* In-place Cholesky of an n×n SPD matrix (lower factor). Returns 0 on a non-positive pivot. */
static inline int magmpc_cholesky(int n, magmpc_real* M) {
    int i, j, k;
    MAGMPC_UNROLL for (j = 0; j < n; ++j) {
        magmpc_real diag = M[j * n + j];
        for (k = 0; k < j; ++k) diag -= M[j * n + k] * M[j * n + k];
        if (!(diag > MAGMPC_R(0.0))) return 0;
        diag = MAGMPC_SQRT(diag);
        M[j * n + j] = diag;
        MAGMPC_UNROLL for (i = j + 1; i < n; ++i) {
            magmpc_real v = M[i * n + j];
            for (k = 0; k < j; ++k) v -= M[i * n + k] * M[j * n + k];
            M[i * n + j] = v / diag;
        }
        MAGMPC_UNROLL for (i = 0; i < j; ++i) M[i * n + j] = MAGMPC_R(0.0);
    }
    return 1;
}


/* b ← (L Lᵀ)⁻¹ b. */
static inline void magmpc_cholesky_solve(int n, const magmpc_real* L, magmpc_real* b) {
    int i, k;
    MAGMPC_UNROLL for (i = 0; i < n; ++i) {
        MAGMPC_UNROLL for (k = 0; k < i; ++k) b[i] -= L[i * n + k] * b[k];
        b[i] /= L[i * n + i];
    }
    MAGMPC_UNROLL for (i = n - 1; i >= 0; --i) {
        MAGMPC_UNROLL for (k = i + 1; k < n; ++k) b[i] -= L[k * n + i] * b[k];
        b[i] /= L[i * n + i];
    }
}


static inline magmpc_real magmpc_norm_inf(int n, const magmpc_real* v) {
    magmpc_real worst = MAGMPC_R(0.0);
    int i;
    MAGMPC_UNROLL for (i = 0; i < n; ++i) worst = magmpc_max(worst, MAGMPC_FABS(v[i]));
    return worst;
}

#endif /* MAGMPC_QP_KERNELS_H */
