/*
 * magmpc runtime: the linear (ltv / lti) solver's entry points, written once for every instance. A generated
 * .c (templates/linear_solver.c.mustache) holds the instance's constants — the costs, the model's data, the
 * spec's bounds and, lti, its dynamics, the default settings — and forwards each function of its header to the
 * one here of the same name, passing them. Included after the method's implementation and
 * magmpc/linear_impl.h; returns MAGMPC_OK or MAGMPC_ERROR_* (magmpc/mpc_layout.h), the values of the generated
 * <PREFIX>_OK and <PREFIX>_ERROR_*. Sizes: MAGMPC_MODEL_NX the model's states (the API's), MAGMPC_NX the QP's.
 */
#ifndef MAGMPC_LINEAR_API_H
#define MAGMPC_LINEAR_API_H

#ifndef MAGMPC_LINEAR_IMPL_H
#error "magmpc/linear_api.h: include the method's implementation and magmpc/linear_impl.h first"
#endif

#include "magmpc/mpc_api.h"

/* The spec's bounds (±MAGMPC_INFINITY_BOUND: none) on every stage; with an lti model its A and B (row-major,
   NX × NX and NX × NU) and affine term c (NX, or NULL) on every stage, with an ltv one zero dynamics until
   set_dynamics (and a zero affine term until set_affine); zero references. */
static int magmpc_linear_api_init(MAGMPC_WS_T* ws, const MAGMPC_SETTINGS_T* settings, const MAGMPC_SETTINGS_T* defaults,
                                  const magmpc_linear_data* d, const magmpc_real u_lo[MAGMPC_NU],
                                  const magmpc_real u_hi[MAGMPC_NU], const magmpc_real x_lo[MAGMPC_MODEL_NX],
                                  const magmpc_real x_hi[MAGMPC_MODEL_NX], const magmpc_real* A, const magmpc_real* B,
                                  const magmpc_real* c, const magmpc_qp_costs* costs) {
    int k, i;
    (void)c;
    (void)costs;
#if MAGMPC_LINEAR_TIME_VARYING
    int j;
    (void)A;
    (void)B;
#endif
    if (!ws) return MAGMPC_ERROR_BAD_INPUT;
    if (settings && !MAGMPC_METHOD(settings_valid)(settings)) return MAGMPC_ERROR_BAD_INPUT;
    ws->settings = settings ? *settings : *defaults;
    ws->last_status = MAGMPC_STATUS_NOT_SOLVED;
    for (k = 0; k < MAGMPC_N; ++k) {
        for (i = 0; i < MAGMPC_NU; ++i) {
            ws->bound_u_lo[k][i] = u_lo[i];
            ws->bound_u_hi[k][i] = u_hi[i];
        }
        for (i = 0; i < MAGMPC_MODEL_NX; ++i) {
            ws->bound_x_lo[k][i] = x_lo[i];
            ws->bound_x_hi[k][i] = x_hi[i];
        }
#if MAGMPC_LINEAR_TIME_VARYING
        for (i = 0; i < MAGMPC_NX; ++i) {
            for (j = 0; j < MAGMPC_NX; ++j) ws->qp.A[k][i][j] = 0;
            for (j = 0; j < MAGMPC_NU; ++j) ws->qp.B[k][i][j] = 0;
        }
#else
        magmpc_rate_set_dynamics(ws, k, A, B);
#endif
    }
#if MAGMPC_LINEAR_TRACKING
    for (k = 0; k <= MAGMPC_N; ++k) {
        for (i = 0; i < MAGMPC_MODEL_NX; ++i) ws->reference_x[k][i] = 0;
        for (i = 0; i < MAGMPC_NU; ++i) ws->reference_u[k][i] = 0;
    }
#endif
#if MAGMPC_LINEAR_AFFINE
    for (k = 0; k < MAGMPC_N; ++k)
        for (i = 0; i < MAGMPC_MODEL_NX; ++i) ws->affine[k][i] = c ? c[i] : MAGMPC_R(0.0);
#endif
    magmpc_linear_default_row_bounds(ws, d);
#if MAGMPC_LINEAR_RUNTIME_WEIGHTS
    ws->weights = *costs; /* the spec's, until set_weights */
#endif
    for (i = 0; i < MAGMPC_NU; ++i) ws->previous_input[i] = 0;
    ws->has_previous_input = 0;
    ws->has_dynamics = !MAGMPC_LINEAR_TIME_VARYING;
    magmpc_linear_set_rows(ws, d);
    MAGMPC_METHOD(init)(ws, &ws->settings);
    return MAGMPC_OK;
}

#if MAGMPC_LINEAR_TIME_VARYING
static int magmpc_linear_api_set_dynamics(MAGMPC_WS_T* ws, const magmpc_real A[MAGMPC_N][MAGMPC_MODEL_NX][MAGMPC_MODEL_NX],
                                          const magmpc_real B[MAGMPC_N][MAGMPC_MODEL_NX][MAGMPC_NU]) {
    int k;
    if (!ws || !A || !B) return MAGMPC_ERROR_BAD_INPUT;
    if (!magmpc_linear_all_finite(MAGMPC_N * MAGMPC_MODEL_NX * MAGMPC_MODEL_NX, &A[0][0][0]) ||
        !magmpc_linear_all_finite(MAGMPC_N * MAGMPC_MODEL_NX * MAGMPC_NU, &B[0][0][0]))
        return MAGMPC_ERROR_BAD_INPUT;
    for (k = 0; k < MAGMPC_N; ++k) magmpc_rate_set_dynamics(ws, k, &A[k][0][0], &B[k][0][0]);
    ws->has_dynamics = 1;
    return MAGMPC_OK;
}
#endif

#if MAGMPC_LINEAR_TRACKING
/* The references: x_r[0..N] (x_r[0] unused: x_0 is measured) and u_r[0..N−1]; a NULL one is zero. */
static int magmpc_linear_api_set_reference(MAGMPC_WS_T* ws, const magmpc_real x_r[MAGMPC_N + 1][MAGMPC_MODEL_NX],
                                           const magmpc_real u_r[MAGMPC_N][MAGMPC_NU]) {
    int k, i;
    if (!ws) return MAGMPC_ERROR_BAD_INPUT;
    if ((x_r && !magmpc_linear_all_finite((MAGMPC_N + 1) * MAGMPC_MODEL_NX, &x_r[0][0])) ||
        (u_r && !magmpc_linear_all_finite(MAGMPC_N * MAGMPC_NU, &u_r[0][0])))
        return MAGMPC_ERROR_BAD_INPUT;
    for (k = 0; k <= MAGMPC_N; ++k) {
        for (i = 0; i < MAGMPC_MODEL_NX; ++i) ws->reference_x[k][i] = x_r ? x_r[k][i] : MAGMPC_R(0.0);
        for (i = 0; i < MAGMPC_NU; ++i) ws->reference_u[k][i] = u_r && k < MAGMPC_N ? u_r[k][i] : MAGMPC_R(0.0);
    }
    return MAGMPC_OK;
}
#endif

/* The costs a solve uses: the spec's (flash), or with run-time weights the workspace's copy of them. */
static const magmpc_qp_costs* magmpc_linear_api_costs(const MAGMPC_WS_T* ws, const magmpc_qp_costs* spec) {
#if MAGMPC_LINEAR_RUNTIME_WEIGHTS
    return ws ? &ws->weights : spec;
#else
    (void)ws;
    return spec;
#endif
}

#if MAGMPC_LINEAR_AFFINE && MAGMPC_LINEAR_TIME_VARYING
/* The affine term c_k of the dynamics, k = 0..N−1; NULL is zero. */
static int magmpc_linear_api_set_affine(MAGMPC_WS_T* ws, const magmpc_real c[MAGMPC_N][MAGMPC_MODEL_NX]) {
    int k, i;
    if (!ws) return MAGMPC_ERROR_BAD_INPUT;
    if (c && !magmpc_linear_all_finite(MAGMPC_N * MAGMPC_MODEL_NX, &c[0][0])) return MAGMPC_ERROR_BAD_INPUT;
    for (k = 0; k < MAGMPC_N; ++k)
        for (i = 0; i < MAGMPC_MODEL_NX; ++i) ws->affine[k][i] = c ? c[k][i] : MAGMPC_R(0.0);
    return MAGMPC_OK;
}
#endif

#if MAGMPC_LINEAR_ROWS_X + MAGMPC_LINEAR_ROWS_U + MAGMPC_LINEAR_ROWS_XU > 0
/* One group's bounds: group g of `groups` (its rows first[g] .. first[g] + rows[g] − 1); lo, hi hold N × rows[g]
   bounds, stage-major (QP stage k: x_{k+1} for a state group, u_k for an input or a coupled group; ignored on stages the
   group does not name). */
static int magmpc_linear_api_set_row_bounds(MAGMPC_WS_T* ws, int g, int groups, const int* first_row, const int* rows,
                                            const magmpc_real* lo, const magmpc_real* hi) {
    int k, i, first, count;
    if (!ws || !lo || !hi || g < 0 || g >= groups) return MAGMPC_ERROR_BAD_INPUT;
    first = first_row[g];
    count = rows[g];
    if (first < 0 || count <= 0 || first + count > MAGMPC_LINEAR_GROUP_ROWS_) return MAGMPC_ERROR_BAD_INPUT;
    if (!magmpc_linear_bounds_valid(MAGMPC_N * count, lo, hi)) return MAGMPC_ERROR_BAD_INPUT;
    for (k = 0; k < MAGMPC_N; ++k)
        for (i = 0; i < count; ++i) {
            ws->bound_row_lo[k][first + i] = magmpc_linear_bound(lo[k * count + i]);
            ws->bound_row_hi[k][first + i] = magmpc_linear_bound(hi[k * count + i]);
        }
    return MAGMPC_OK;
}
#endif

/*
 * 1 when the n × n matrix M is finite, symmetric and positive semidefinite, to the precision's rounding: its
 * Cholesky factorisation exists after a shift of MAGMPC_LINEAR_PSD_SHIFT times its largest diagonal entry.
 * `scratch` holds n × n values.
 */
#if MAGMPC_LINEAR_RUNTIME_WEIGHTS
#define MAGMPC_LINEAR_PSD_SHIFT (MAGMPC_REAL_IS_FLOAT ? MAGMPC_R(1e-5) : MAGMPC_R(1e-10))
static int magmpc_linear_psd(int n, const magmpc_real* M, magmpc_real* scratch) {
    magmpc_real top = MAGMPC_R(0.0);
    int i, j;
    if (!magmpc_linear_all_finite(n * n, M)) return 0;
    for (i = 0; i < n; ++i) {
        top = magmpc_max(top, MAGMPC_FABS(M[i * n + i]));
        for (j = 0; j < i; ++j)
            if (MAGMPC_FABS(M[i * n + j] - M[j * n + i]) > MAGMPC_LINEAR_PSD_SHIFT * (MAGMPC_FABS(M[i * n + j]) + MAGMPC_FABS(M[j * n + i])))
                return 0;
    }
    if (!(top > MAGMPC_R(0.0))) top = MAGMPC_R(1.0);
    for (i = 0; i < n * n; ++i) scratch[i] = M[i];
    for (i = 0; i < n; ++i) scratch[i * n + i] += MAGMPC_LINEAR_PSD_SHIFT * top;
    return magmpc_cholesky(n, scratch);
}
#endif

/*
 * New weights for the next solves, in the model's terms: Q and P (NX × NX, P NULL: kept) on the states, R (NU × NU)
 * on the inputs — each finite, symmetric and positive semidefinite — and with MAGMPC_CROSS the cross weight S
 * (NX × NU, NULL: kept; [[Q, S], [Sᵀ, R]] checked as one), written into the workspace's `weights` (a field of
 * MAGMPC_COSTS_T the generated workspace has with MAGMPC_LINEAR_RUNTIME_WEIGHTS) as the QP holds them (with rate
 * terms the blocks of Q' = diag(Q, R), P' = diag(P, R); the rate weight stays the spec's). Returns
 * MAGMPC_ERROR_BAD_INPUT and keeps every weight when one is refused.
 */
#if MAGMPC_LINEAR_RUNTIME_WEIGHTS
static int magmpc_linear_api_set_weights(MAGMPC_WS_T* ws, const magmpc_real* Q, const magmpc_real* R, const magmpc_real* S,
                                         const magmpc_real* P) {
    enum { NXM = MAGMPC_MODEL_NX, NU = MAGMPC_NU, NS = MAGMPC_CROSS ? NXM + NU : NXM > NU ? NXM : NU };
    magmpc_real scratch[NS * NS];
    magmpc_qp_costs* costs;
    int i, j;
    if (!ws || !Q || !R) return MAGMPC_ERROR_BAD_INPUT;
    costs = &ws->weights;
    if (!magmpc_linear_psd(NXM, Q, scratch) || !magmpc_linear_psd(NU, R, scratch) || (P && !magmpc_linear_psd(NXM, P, scratch)))
        return MAGMPC_ERROR_BAD_INPUT;
#if MAGMPC_CROSS
    {
        /* the stage cost [[Q, S], [Sᵀ, R]] as one (S NULL: the one kept), into the scratch's second half */
        magmpc_real H[NS * NS];
        if (S && !magmpc_linear_all_finite(NXM * NU, S)) return MAGMPC_ERROR_BAD_INPUT;
        for (i = 0; i < NS; ++i)
            for (j = 0; j < NS; ++j) {
                const int a = i < NXM ? i : j, b = i < NXM ? j - NXM : i - NXM; /* the S entry of an off-diagonal block */
                H[i * NS + j] = i < NXM && j < NXM   ? Q[i * NXM + j]
                              : i >= NXM && j >= NXM ? R[(i - NXM) * NU + (j - NXM)]
                              : S                    ? S[a * NU + b]
                                                     : costs->S[a][b];
            }
        if (!magmpc_linear_psd(NS, H, scratch)) return MAGMPC_ERROR_BAD_INPUT;
        if (S)
            for (i = 0; i < NXM; ++i)
                for (j = 0; j < NU; ++j) costs->S[i][j] = S[i * NU + j];
    }
#else
    (void)S;
#endif
    for (i = 0; i < NXM; ++i)
        for (j = 0; j < NXM; ++j) {
            costs->Q[i][j] = Q[i * NXM + j];
            if (P) costs->P[i][j] = P[i * NXM + j];
        }
    for (i = 0; i < NU; ++i)
        for (j = 0; j < NU; ++j) {
#if MAGMPC_RATE
            costs->Q[NXM + i][NXM + j] = costs->P[NXM + i][NXM + j] = R[i * NU + j];
#else
            costs->R[i][j] = R[i * NU + j];
#endif
        }
    return MAGMPC_OK;
}
#endif

/* 1 when the last stage's state box meets the terminal box (so no run-time bound empties the set). */
static int magmpc_linear_meets_terminal(const magmpc_linear_data* d, const magmpc_real lo[MAGMPC_MODEL_NX],
                                        const magmpc_real hi[MAGMPC_MODEL_NX]) {
    int i;
    for (i = 0; i < MAGMPC_MODEL_NX; ++i)
        if (lo[i] > d->terminal[i] || hi[i] < -d->terminal[i]) return 0;
    return 1;
}

static int magmpc_linear_api_set_bounds(MAGMPC_WS_T* ws, const magmpc_real u_lo[MAGMPC_N][MAGMPC_NU],
                                        const magmpc_real u_hi[MAGMPC_N][MAGMPC_NU],
                                        const magmpc_real x_lo[MAGMPC_N][MAGMPC_MODEL_NX],
                                        const magmpc_real x_hi[MAGMPC_N][MAGMPC_MODEL_NX], const magmpc_linear_data* d) {
    int k, i;
    if (!ws || !u_lo != !u_hi || !x_lo != !x_hi) return MAGMPC_ERROR_BAD_INPUT;
    if (u_lo && !magmpc_linear_bounds_valid(MAGMPC_N * MAGMPC_NU, &u_lo[0][0], &u_hi[0][0])) return MAGMPC_ERROR_BAD_INPUT;
    if (x_lo && (!magmpc_linear_bounds_valid(MAGMPC_N * MAGMPC_MODEL_NX, &x_lo[0][0], &x_hi[0][0]) ||
                 !magmpc_linear_meets_terminal(d, x_lo[MAGMPC_N - 1], x_hi[MAGMPC_N - 1])))
        return MAGMPC_ERROR_BAD_INPUT;
    for (k = 0; k < MAGMPC_N; ++k) {
        for (i = 0; u_lo && i < MAGMPC_NU; ++i) {
            ws->bound_u_lo[k][i] = magmpc_linear_bound(u_lo[k][i]);
            ws->bound_u_hi[k][i] = magmpc_linear_bound(u_hi[k][i]);
        }
        for (i = 0; x_lo && i < MAGMPC_MODEL_NX; ++i) {
            ws->bound_x_lo[k][i] = magmpc_linear_bound(x_lo[k][i]);
            ws->bound_x_hi[k][i] = magmpc_linear_bound(x_hi[k][i]);
        }
    }
    return MAGMPC_OK;
}

static int magmpc_linear_api_set_previous_input(MAGMPC_WS_T* ws, const magmpc_real u[MAGMPC_NU]) {
    int i;
    if (!ws) return MAGMPC_ERROR_BAD_INPUT;
    if (!u) {
        ws->has_previous_input = 0;
        return MAGMPC_OK;
    }
    if (!magmpc_linear_all_finite(MAGMPC_NU, u)) return MAGMPC_ERROR_BAD_INPUT;
    for (i = 0; i < MAGMPC_NU; ++i) ws->previous_input[i] = magmpc_clamp(u[i], ws->bound_u_lo[0][i], ws->bound_u_hi[0][i]);
    ws->has_previous_input = 1;
    return MAGMPC_OK;
}

static int magmpc_linear_api_solve(MAGMPC_WS_T* ws, const magmpc_real x0[MAGMPC_MODEL_NX], MAGMPC_INFO_T* info,
                                   const magmpc_linear_data* d, const magmpc_qp_costs* c) {
    MAGMPC_INFO_T local;
    MAGMPC_INFO_T* out = magmpc_mpc_api_info(info, &local);
    if (!ws || !x0) return MAGMPC_ERROR_BAD_INPUT;
    if (!ws->has_dynamics) return magmpc_mpc_api_refuse(ws, MAGMPC_ERROR_NO_DYNAMICS, 0);
    if (!magmpc_linear_build(ws, d, c, x0)) return magmpc_mpc_api_refuse(ws, MAGMPC_ERROR_BAD_INPUT, 1);
#if MAGMPC_RATE
    if (!magmpc_linear_inputs_reachable(ws, d)) { /* certified without iterating */
        ws->iterate.warm = 0;
        out->status = ws->last_status = MAGMPC_STATUS_PRIMAL_INFEASIBLE;
        return MAGMPC_OK;
    }
#endif
    ws->last_status = MAGMPC_METHOD(solve)(ws, c, &ws->settings, out);
    return MAGMPC_OK;
}

static int magmpc_linear_api_get_input(const MAGMPC_WS_T* ws, magmpc_real u[MAGMPC_NU]) {
    if (!ws || !u) return MAGMPC_ERROR_BAD_INPUT;
    /* No usable iterate (an infeasible problem's iterate heads anywhere, and one stopped at the cap away from
       the hard constraints too): the clamped zero input. */
    magmpc_linear_command(ws, ws->last_status == MAGMPC_STATUS_SOLVED || ws->last_status == MAGMPC_STATUS_SOLVED_INACCURATE, u);
    return MAGMPC_OK;
}

static int magmpc_linear_api_get_trajectory(const MAGMPC_WS_T* ws, magmpc_real x[MAGMPC_N + 1][MAGMPC_MODEL_NX],
                                            magmpc_real u[MAGMPC_N][MAGMPC_NU]) {
    int k, i;
    if (!ws || !x || !u) return MAGMPC_ERROR_BAD_INPUT;
    for (i = 0; i < MAGMPC_MODEL_NX; ++i) x[0][i] = ws->qp.x0[i];
    for (k = 0; k < MAGMPC_N; ++k) {
        for (i = 0; i < MAGMPC_MODEL_NX; ++i) {
            x[k + 1][i] = ws->iterate.x[k][i];
#if MAGMPC_LINEAR_AFFINE
            x[k + 1][i] += ws->shift[k][i]; /* x = x̂ + d */
#endif
        }
        for (i = 0; i < MAGMPC_NU; ++i) u[k][i] = magmpc_rate_input(ws, k, i);
    }
    return MAGMPC_OK;
}

#endif /* MAGMPC_LINEAR_API_H */
