/*
 * magmpc runtime: the linear problem builder (see magmpc/linear.h). Included by generated .c files only,
 * after the solver's implementation.
 */
#ifndef MAGMPC_LINEAR_IMPL_H
#define MAGMPC_LINEAR_IMPL_H

#include "magmpc/linear.h"
#include "magmpc/qp/rate.h"

/* MAGMPC_MODEL_NX: the model's states (the API's); MAGMPC_NX is the QP's: these plus the input in force with
   rate terms (magmpc/instance.h, magmpc/qp/rate.h). */
#define MAGMPC_INSTANCE_PART_LINEAR
#include "magmpc/instance.h"
#if MAGMPC_NCX != MAGMPC_LINEAR_NCX(MAGMPC_MODEL_NX, MAGMPC_ELLIPSOID_COUNT, MAGMPC_NU, MAGMPC_LINEAR_ROWS_X, MAGMPC_LINEAR_ROWS_U, MAGMPC_RATE)
#error "magmpc/linear_impl.h: MAGMPC_NCX must be MAGMPC_LINEAR_NCX of this layout"
#endif
#if MAGMPC_NCU != MAGMPC_LINEAR_NCU(MAGMPC_NU, MAGMPC_LINEAR_ROWS_U, MAGMPC_LINEAR_ROWS_XU, MAGMPC_RATE)
#error "magmpc/linear_impl.h: MAGMPC_NCU must be MAGMPC_LINEAR_NCU of this layout"
#endif
#if MAGMPC_COUPLED_U_FIRST != MAGMPC_LINEAR_FIRST_COUPLED(MAGMPC_NU, MAGMPC_LINEAR_ROWS_U, MAGMPC_RATE)
#error "magmpc/linear_impl.h: MAGMPC_COUPLED_U_FIRST must be MAGMPC_LINEAR_FIRST_COUPLED of this layout"
#endif
#if MAGMPC_LINEAR_ROWS_XU > 0 && !MAGMPC_CROSS
#error "magmpc/linear_impl.h: coupled rows need MAGMPC_CROSS"
#endif
enum {
    MAGMPC_LINEAR_INPUT0_ = MAGMPC_LINEAR_FIRST_INPUT(MAGMPC_MODEL_NX, MAGMPC_ELLIPSOID_COUNT, MAGMPC_LINEAR_ROWS_X,
                                                      MAGMPC_LINEAR_ROWS_U, MAGMPC_RATE),
    MAGMPC_LINEAR_GROUP_ROWS_ = MAGMPC_LINEAR_ROWS_X + MAGMPC_LINEAR_ROWS_U + MAGMPC_LINEAR_ROWS_XU,
    MAGMPC_LINEAR_NR_ = MAGMPC_LINEAR_GROUP_ROWS_ > 0 ? MAGMPC_LINEAR_GROUP_ROWS_ : 1
};

/* Spec constants of a linear problem (flash), fields as in magmpc/linear.h. */
typedef struct magmpc_linear_data {
    MAGMPC_LINEAR_DATA_TABLE(MAGMPC_DECLARE_FIELD, magmpc_real, MAGMPC_MODEL_NX, MAGMPC_NU, MAGMPC_ELLIPSOID_ROWS_, MAGMPC_LINEAR_NR_)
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

/* The constant rows: unit input rows on every stage (on u_k, or on Δu_k with rate terms), unit rows on the
   model's states, the ellipsoid rows on the last stage, the groups' rows (C on x_{k+1}; D on u_k: an input row,
   or with rate terms a state row on the input in force; C on x_k and D on u_k: a coupled input row), and with
   rate terms unit rows on the input in force. */
static void magmpc_linear_set_rows(MAGMPC_WS_T* w, const magmpc_linear_data* d) {
    enum { N = MAGMPC_N, NXM = MAGMPC_MODEL_NX, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    int k, r, i;
    for (k = 0; k < N; ++k) {
        for (r = 0; r < NCU; ++r)
            for (i = 0; i < NU; ++i) w->qp.F[k][r][i] = r == i ? MAGMPC_R(1.0) : MAGMPC_R(0.0);
        for (r = 0; r < NCX; ++r)
            for (i = 0; i < NX; ++i) {
                magmpc_real g = r == i ? MAGMPC_R(1.0) : MAGMPC_R(0.0);
                if (r >= NXM && r < NXM + MAGMPC_ELLIPSOID_COUNT)
                    g = k == N - 1 && i < NXM ? d->root_p[r - NXM][i] : MAGMPC_R(0.0);
                else if (r >= NXM && r < MAGMPC_LINEAR_INPUT0_) g = MAGMPC_R(0.0); /* a group's row: below */
                if (r >= MAGMPC_LINEAR_INPUT0_) g = i == NXM + (r - MAGMPC_LINEAR_INPUT0_) ? MAGMPC_R(1.0) : MAGMPC_R(0.0);
                w->qp.G[k][r][i] = g;
            }
#if MAGMPC_CROSS
        for (r = 0; r < NCU; ++r)
            for (i = 0; i < NX; ++i) MAGMPC_QP_E(w, k, r)[i] = MAGMPC_R(0.0);
#endif
        for (r = 0; r < MAGMPC_LINEAR_GROUP_ROWS_; ++r) {
            const int slot = d->row_slot[r];
            if (slot < NCU) { /* an input row: D u_k (D Δu_k with rate terms) */
                for (i = 0; i < NU; ++i) w->qp.F[k][slot][i] = d->row_d[r][i];
#if MAGMPC_CROSS
                if (slot >= MAGMPC_COUPLED_U_FIRST) { /* + C x_k (+ D u_{k−1} on the tail with rate terms) */
                    for (i = 0; i < NXM; ++i) MAGMPC_QP_E(w, k, slot)[i] = d->row_c[r][i];
                    for (i = NXM; i < NX; ++i) MAGMPC_QP_E(w, k, slot)[i] = d->row_d[r][i - NXM];
                }
#endif
            } else if (d->row_is_state[r]) {
                for (i = 0; i < NXM; ++i) w->qp.G[k][slot - NCU][i] = d->row_c[r][i]; /* C x_{k+1} */
            } else {
                for (i = 0; i < NU; ++i) w->qp.G[k][slot - NCU][NX - NU + i] = d->row_d[r][i]; /* D u_k on the tail */
            }
        }
    }
}

/* The groups' rows on every stage: the spec's bounds on the stages each names, none elsewhere. */
static void magmpc_linear_default_row_bounds(MAGMPC_WS_T* w, const magmpc_linear_data* d) {
    int k, r;
    for (k = 0; k < MAGMPC_N; ++k)
        for (r = 0; r < MAGMPC_LINEAR_NR_; ++r) {
            w->bound_row_lo[k][r] = -MAGMPC_INFINITY_BOUND;
            w->bound_row_hi[k][r] = MAGMPC_INFINITY_BOUND;
            if (r < MAGMPC_LINEAR_GROUP_ROWS_) {
                w->bound_row_lo[k][r] = d->row_lo[r];
                w->bound_row_hi[k][r] = d->row_hi[r];
            }
        }
}

/* 1 when group row r holds on QP stage k (x_{k+1} for a state row, u_k for an input row). */
static int magmpc_linear_row_holds(const magmpc_linear_data* d, int r, int k) {
    const int stage = d->row_is_state[r] ? k + 1 : k;
    return stage >= d->row_first_stage[r] && stage <= d->row_last_stage[r];
}

#if MAGMPC_LINEAR_AFFINE
/* The part of a row's value the affine term's shift holds: row · d over the model's states. */
static magmpc_real magmpc_linear_shift_part(const magmpc_real* row, const magmpc_real* d) {
    magmpc_real v = MAGMPC_R(0.0);
    int i;
    for (i = 0; i < MAGMPC_MODEL_NX; ++i) v += row[i] * d[i];
    return v;
}
#endif

/* State row `slot` of stage k at the shift d_{k+1}: G x with x = (d_{k+1}, 0). */
static magmpc_real magmpc_linear_row_shift(const MAGMPC_WS_T* w, int k, int slot) {
#if MAGMPC_LINEAR_AFFINE
    return magmpc_linear_shift_part(w->qp.G[k][slot], w->shift[k]);
#else
    (void)w;
    (void)k;
    (void)slot;
    return MAGMPC_R(0.0);
#endif
}

/* Coupled input row `slot` of stage k at the shift d_k: C d_k (d_0 = 0). */
static magmpc_real magmpc_linear_coupled_shift(const MAGMPC_WS_T* w, int k, int slot) {
#if MAGMPC_LINEAR_AFFINE && MAGMPC_CROSS
    return k == 0 || slot < MAGMPC_COUPLED_U_FIRST ? MAGMPC_R(0.0) : magmpc_linear_shift_part(MAGMPC_QP_E(w, k, slot), w->shift[k - 1]);
#else
    (void)w;
    (void)k;
    (void)slot;
    return MAGMPC_R(0.0);
#endif
}

/* A bound moved by `by`, kept "none" when it is none. */
static magmpc_real magmpc_linear_moved(magmpc_real b, magmpc_real by) {
    return MAGMPC_FABS(b) >= MAGMPC_INFINITY_BOUND ? b : b - by;
}

#if MAGMPC_LINEAR_AFFINE
/* The shift of the affine term: d_0 = 0, d_{k+1} = A_k d_k + c_k (the model's block of A_k). */
static void magmpc_linear_shift(MAGMPC_WS_T* w) {
    enum { N = MAGMPC_N, NXM = MAGMPC_MODEL_NX };
    int k, i, j;
    for (k = 0; k < N; ++k)
        for (i = 0; i < NXM; ++i) {
            magmpc_real v = w->affine[k][i];
            if (k > 0)
                for (j = 0; j < NXM; ++j) v += w->qp.A[k][i][j] * w->shift[k - 1][j];
            w->shift[k][i] = v;
        }
}
#endif

#if MAGMPC_LINEAR_COST
/* The cost's linear terms: q_k = W'_k (d_{k+1} − x_r,k+1, −u_r,k on the tail with rate terms), r_k = −R u_r,k
   without (W' the QP's state weight of stage k, magmpc/linear.h). */
static void magmpc_linear_cost_terms(MAGMPC_WS_T* w, const magmpc_qp_costs* c) {
    enum { N = MAGMPC_N, NXM = MAGMPC_MODEL_NX, NX = MAGMPC_NX, NU = MAGMPC_NU };
    magmpc_real e[NX], eu[NU];
    int k, i;
    for (k = 0; k < N; ++k) {
        for (i = 0; i < NXM; ++i) {
            e[i] = MAGMPC_R(0.0);
#if MAGMPC_LINEAR_AFFINE
            e[i] += w->shift[k][i];
#endif
#if MAGMPC_LINEAR_TRACKING
            e[i] -= w->reference_x[k + 1][i];
#endif
        }
        for (i = 0; i < NU; ++i) {
#if MAGMPC_LINEAR_TRACKING
            eu[i] = -w->reference_u[k][i];
#else
            eu[i] = MAGMPC_R(0.0);
#endif
        }
#if MAGMPC_RATE
        for (i = 0; i < NU; ++i) e[NXM + i] = eu[i];
        for (i = 0; i < NU; ++i) w->qp.r[k][i] = MAGMPC_R(0.0);
#else
        magmpc_mv(NU, NU, &c->R[0][0], eu, w->qp.r[k]);
#endif
        magmpc_mv(NX, NX, k == N - 1 ? &c->P[0][0] : &c->Q[0][0], e, w->qp.q[k]);
    }
#if MAGMPC_CROSS
    /* The cross weight (x_k − x_r,k)ᵀ S (u_k − u_r,k) about x̂_k = x_k − d_k (no rate terms: the spec refuses S
       with them): r_k += Sᵀ(d_k − x_r,k), q_{k−1} −= S u_r,k (x_0 is no QP variable; d_0 = 0). */
    for (k = 0; k < N; ++k) {
        int j;
        for (i = 0; i < NXM; ++i) {
            e[i] = MAGMPC_R(0.0);
#if MAGMPC_LINEAR_AFFINE
            if (k > 0) e[i] += w->shift[k - 1][i];
#endif
#if MAGMPC_LINEAR_TRACKING
            e[i] -= w->reference_x[k][i];
#endif
        }
        for (j = 0; j < NU; ++j)
            for (i = 0; i < NXM; ++i) w->qp.r[k][j] += c->S[i][j] * e[i];
#if MAGMPC_LINEAR_TRACKING
        if (k > 0)
            for (i = 0; i < NXM; ++i)
                for (j = 0; j < NU; ++j) w->qp.q[k - 1][i] -= c->S[i][j] * w->reference_u[k][j];
#endif
    }
#endif
}
#endif

/*
 * Fills the QP's bounds, linear terms and x0 from the workspace's bounds, references and affine term and the
 * measured state. Returns 0 (nothing changed) for a non-finite state.
 */
static int magmpc_linear_build(MAGMPC_WS_T* w, const magmpc_linear_data* d, const magmpc_qp_costs* c,
                               const magmpc_real x0[MAGMPC_MODEL_NX]) {
    enum { N = MAGMPC_N, NXM = MAGMPC_MODEL_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU };
    int k, i;
    if (!magmpc_linear_all_finite(NXM, x0)) return 0;
    for (i = 0; i < NXM; ++i) w->qp.x0[i] = x0[i];
#if MAGMPC_RATE
    /* x'_0's tail: the input in force; when none was set, zero brought inside the first stage's bounds (held,
       it meets every row on the input: the inelastic rows stay satisfiable). */
    for (i = 0; i < NU; ++i)
        w->qp.x0[NXM + i] = w->has_previous_input ? w->previous_input[i]
                                                  : magmpc_clamp(MAGMPC_R(0.0), w->bound_u_lo[0][i], w->bound_u_hi[0][i]);
#endif
#if MAGMPC_LINEAR_AFFINE
    magmpc_linear_shift(w);
#endif
#if MAGMPC_LINEAR_COST
    magmpc_linear_cost_terms(w, c);
#endif
    for (k = 0; k < N; ++k) {
        for (i = 0; i < NU; ++i) {
#if MAGMPC_RATE
            w->qp.lu[k][i] = d->step_lo[i];
            w->qp.uu[k][i] = d->step_hi[i];
            w->qp.lx[k][MAGMPC_LINEAR_INPUT0_ + i] = w->bound_u_lo[k][i];
            w->qp.ux[k][MAGMPC_LINEAR_INPUT0_ + i] = w->bound_u_hi[k][i];
#else
            w->qp.lu[k][i] = w->bound_u_lo[k][i];
            w->qp.uu[k][i] = w->bound_u_hi[k][i];
#endif
        }
        for (i = 0; i < NXM; ++i) {
            magmpc_real lo = w->bound_x_lo[k][i], hi = w->bound_x_hi[k][i];
            if (k == N - 1) {
                lo = magmpc_max(lo, -d->terminal[i]);
                hi = magmpc_min(hi, d->terminal[i]);
            }
            {
                const magmpc_real by = magmpc_linear_row_shift(w, k, i);
                w->qp.lx[k][i] = magmpc_linear_moved(lo, by);
                w->qp.ux[k][i] = magmpc_linear_moved(hi, by);
            }
        }
        for (i = NXM; i < NXM + MAGMPC_ELLIPSOID_COUNT; ++i) {
            const magmpc_real radius = k == N - 1 ? c->ellipsoid_radius : MAGMPC_INFINITY_BOUND;
            w->qp.lx[k][i] = -radius;
            w->qp.ux[k][i] = radius;
        }
        for (i = 0; i < MAGMPC_LINEAR_GROUP_ROWS_; ++i) {
            const int slot = d->row_slot[i];
            const int holds = magmpc_linear_row_holds(d, i, k);
            const magmpc_real lo = holds ? w->bound_row_lo[k][i] : -MAGMPC_INFINITY_BOUND;
            const magmpc_real hi = holds ? w->bound_row_hi[k][i] : MAGMPC_INFINITY_BOUND;
            if (slot < NCU) {
                const magmpc_real by = magmpc_linear_coupled_shift(w, k, slot);
                w->qp.lu[k][slot] = magmpc_linear_moved(lo, by);
                w->qp.uu[k][slot] = magmpc_linear_moved(hi, by);
            } else {
                const magmpc_real by = magmpc_linear_row_shift(w, k, slot - NCU);
                w->qp.lx[k][slot - NCU] = magmpc_linear_moved(lo, by);
                w->qp.ux[k][slot - NCU] = magmpc_linear_moved(hi, by);
            }
        }
    }
    return 1;
}

#if MAGMPC_RATE
/*
 * With rate terms the inputs alone can be infeasible: per-stage input bounds that the steps' box cannot follow
 * from the input in force. The interior point cannot certify that (the input bounds are inelastic rows, see
 * magmpc/linear.h), so it is decided here, exactly and before any iteration: each input's reachable interval,
 * [u_{-1}] then (R_{k-1} + T·[lower, upper]) ∩ [u_lo,k, u_hi,k], must stay non-empty. Call after the build.
 * Returns 1 when every stage is reachable.
 */
static int magmpc_linear_inputs_reachable(const MAGMPC_WS_T* w, const magmpc_linear_data* d) {
    int k, i;
    for (i = 0; i < MAGMPC_NU; ++i) {
        magmpc_real lo = w->qp.x0[MAGMPC_MODEL_NX + i], hi = lo;
        for (k = 0; k < MAGMPC_N; ++k) {
            lo = magmpc_max(lo + d->step_lo[i], w->bound_u_lo[k][i]); /* ±MAGMPC_INFINITY_BOUND saturate: no bound */
            hi = magmpc_min(hi + d->step_hi[i], w->bound_u_hi[k][i]);
            if (lo > hi) return 0;
        }
    }
    return 1;
}
#endif

/* The input to apply now, u_0 clamped into its bounds; the clamped zero input when the iterate is unusable. */
static void magmpc_linear_command(const MAGMPC_WS_T* w, int usable, magmpc_real* u) {
    int i;
    for (i = 0; i < MAGMPC_NU; ++i) {
        magmpc_real v = usable ? magmpc_rate_input(w, 0, i) : MAGMPC_R(0.0);
        if (!magmpc_is_finite(v)) v = MAGMPC_R(0.0);
        u[i] = magmpc_clamp(v, w->bound_u_lo[0][i], w->bound_u_hi[0][i]);
    }
}

#endif /* MAGMPC_LINEAR_IMPL_H */
