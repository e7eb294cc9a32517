/*
 * magmpc runtime: the linear problem builder (see magmpc/linear.h). Included by generated .c files only,
 * after magmpc/mpc_admm_impl.h.
 */
#ifndef MAGMPC_LINEAR_IMPL_H
#define MAGMPC_LINEAR_IMPL_H

#include "magmpc/linear.h"

/* Spec constants of a linear problem (flash), fields as in magmpc/linear.h. */
typedef struct magmpc_linear_data {
    MAGMPC_LINEAR_DATA_TABLE(MAGMPC_DECLARE_FIELD, magmpc_real, MAGMPC_NX, MAGMPC_ELLIPSOID_ROWS_)
} magmpc_linear_data;

/* 1 when every value is finite. */
static int magmpc_linear_all_finite(int n, const magmpc_real* v) {
    int i;
    for (i = 0; i < n; ++i)
        if (!magmpc_is_finite(v[i])) return 0;
    return 1;
}

/*
 * Bounds check of n pairs: lo ≤ hi, neither NaN; ±Inf and magnitudes ≥ MAGMPC_INFINITY_BOUND mean "none" on
 * their own side (an upper bound of −Inf or a lower one of +Inf is refused).
 */
static int magmpc_linear_bounds_valid(int n, const magmpc_real* lo, const magmpc_real* hi) {
    int i;
    for (i = 0; i < n; ++i) {
        if (lo[i] != lo[i] || hi[i] != hi[i] || lo[i] > hi[i]) return 0;
        if (lo[i] >= MAGMPC_INFINITY_BOUND || hi[i] <= -MAGMPC_INFINITY_BOUND) return 0;
    }
    return 1;
}

static magmpc_real magmpc_linear_bound(magmpc_real b) {
    return magmpc_clamp(b, -MAGMPC_INFINITY_BOUND, MAGMPC_INFINITY_BOUND);
}

/* The constant rows: unit input and state rows on every stage, the ellipsoid rows on the last. */
static void magmpc_linear_set_rows(MAGMPC_WS_T* w, const magmpc_linear_data* d) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCX = MAGMPC_NCX };
    int k, r, i;
    for (k = 0; k < N; ++k) {
        for (r = 0; r < NU; ++r)
            for (i = 0; i < NU; ++i) w->qp.F[k][r][i] = r == i ? MAGMPC_R(1.0) : MAGMPC_R(0.0);
        for (r = 0; r < NCX; ++r)
            for (i = 0; i < NX; ++i) {
                magmpc_real g = r == i ? MAGMPC_R(1.0) : MAGMPC_R(0.0);
                if (r >= NX) g = k == N - 1 ? d->root_p[r - NX][i] : MAGMPC_R(0.0);
                w->qp.G[k][r][i] = g;
            }
    }
}

/*
 * Fills the QP's bounds and x0 from the workspace's bounds and the measured state. Returns 0 (nothing
 * changed) for a non-finite state.
 */
static int magmpc_linear_build(MAGMPC_WS_T* w, const magmpc_linear_data* d, const magmpc_qp_costs* c,
                               const magmpc_real x0[MAGMPC_NX]) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCX = MAGMPC_NCX };
    int k, i;
    if (!magmpc_linear_all_finite(NX, x0)) return 0;
    for (i = 0; i < NX; ++i) w->qp.x0[i] = x0[i];
    for (k = 0; k < N; ++k) {
        for (i = 0; i < NU; ++i) {
            w->qp.lu[k][i] = w->bound_u_lo[k][i];
            w->qp.uu[k][i] = w->bound_u_hi[k][i];
        }
        for (i = 0; i < NX; ++i) {
            w->qp.lx[k][i] = w->bound_x_lo[k][i];
            w->qp.ux[k][i] = w->bound_x_hi[k][i];
            if (k == N - 1) {
                w->qp.lx[k][i] = magmpc_max(w->qp.lx[k][i], -d->terminal[i]);
                w->qp.ux[k][i] = magmpc_min(w->qp.ux[k][i], d->terminal[i]);
            }
        }
        for (i = NX; i < NCX; ++i) {
            const magmpc_real radius = k == N - 1 ? c->ellipsoid_radius : MAGMPC_INFINITY_BOUND;
            w->qp.lx[k][i] = -radius;
            w->qp.ux[k][i] = radius;
        }
    }
    return 1;
}

/* The input to apply now, u_0 clamped into its bounds; the clamped zero input when the iterate is unusable. */
static void magmpc_linear_command(const MAGMPC_WS_T* w, int usable, magmpc_real* u) {
    int i;
    for (i = 0; i < MAGMPC_NU; ++i) {
        magmpc_real v = usable ? w->iterate.u[0][i] : MAGMPC_R(0.0);
        if (!magmpc_is_finite(v)) v = MAGMPC_R(0.0);
        u[i] = magmpc_clamp(v, w->bound_u_lo[0][i], w->bound_u_hi[0][i]);
    }
}

#endif /* MAGMPC_LINEAR_IMPL_H */
