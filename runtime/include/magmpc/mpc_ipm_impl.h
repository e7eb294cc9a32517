/*
 * magmpc runtime: the MPC QP solver by a primal-dual interior-point method (Mehrotra's predictor-corrector)
 * on the stage-wise QP of magmpc/qp/problem.h, whose Newton systems are solved by the Riccati recursion of
 * magmpc/qp/riccati.h — one factorisation and two solves per iteration, O(N) each, nothing precomputed
 * offline that depends on A_k, B_k.
 *
 * Each constraint row carries the interior-point variables of magmpc/ipm/rows.h; eliminating them leaves a
 * diagonal row weight on the Riccati step, so the iteration is: linearise every row (residuals, weights, the
 * predictor's right-hand side), factor, solve for the predictor, find its step length and Mehrotra's centring
 * σ = (μ_p/μ)³, solve again for the corrector (same factors), step a fraction to the boundary. The dynamics
 * hold exactly at every iterate (the start is a rollout, every step a Newton direction of them).
 *
 * Soft rows are their exact penalty w·t. Hard state rows are elastic with a large weight, so that every
 * problem has an interior and the iteration count stays bounded: at the optimum a hard row's t is 0 whenever
 * the hard problem is feasible (the weight is far above its multipliers), and a positive t reports
 * MAGMPC_STATUS_PRIMAL_INFEASIBLE. Input rows (bounds, turning cone) are always satisfiable and stay hard.
 * At the iteration cap the status is MAGMPC_STATUS_SOLVED_INACCURATE when the iterate meets the hard rows
 * within the tolerance (its command is usable), MAGMPC_STATUS_MAX_ITERATIONS otherwise (the stop command).
 *
 * Instantiation: as magmpc/mpc_admm_impl.h, with MAGMPC_WS_T a struct holding MAGMPC_IPM_FIELDS.
 */
#ifndef MAGMPC_MPC_IPM_IMPL_H
#define MAGMPC_MPC_IPM_IMPL_H

#define MAGMPC_INSTANCE_PART_SOLVER
#include "magmpc/instance.h"

/* The method's entry points (settings_valid, init, solve) under the name the models' APIs call. */
#define MAGMPC_METHOD(name) magmpc_ipm_##name

#include "magmpc/ipm/polish.h"
#include "magmpc/ipm/scale.h"
#include "magmpc/ipm/stage.h"
#include "magmpc/qp/riccati.h"

#if MAGMPC_ELLIPSOID_COUNT > 0
#error "magmpc/mpc_ipm_impl.h: a terminal ellipsoid needs solver.method admm_riccati"
#endif

/*
 * This solve's scales (magmpc/ipm/scale.h), at the start point: every row's bound scale b and curvature h (held,
 * with the row's value v for magmpc_ipm_start, in the scratch's residual slots until the first linearisation
 * writes them), the cost scale κ from them, then ρ (b where the row has no curvature), kept as 1/ρ; η = κ/ρ
 * follows (magmpc_ipm_row_at). Once per solve: compiled for size.
 */
MAGMPC_COLD static void magmpc_ipm_scale_rows(MAGMPC_WS_T* w, const magmpc_qp_costs* c) {
    enum { N = MAGMPC_N, NU = MAGMPC_NU, NX = MAGMPC_NX, NCU = MAGMPC_NCU, NC = MAGMPC_NCU + MAGMPC_NCX };
    enum { B = MAGMPC_IPM_R_LO, H = MAGMPC_IPM_R_HI, V = MAGMPC_IPM_R_T, L = MAGMPC_IPM_D_LO };
    magmpc_real cu[MAGMPC_NCU], cx[MAGMPC_NCX], curv_u[NU], curv_x[NX], costs[2 * NC];
    int k, r, count = 0;
    magmpc_ipm_scale_components(w, c, MAGMPC_IPM_REGULARIZATION, curv_u, curv_x);
    for (k = 0; k < N; ++k) {
        magmpc_ipm_row_values(w, k, w->iterate.u[k], MAGMPC_QP_START(w->iterate.x, k, w->qp.x0), w->iterate.x[k], cu, cx);
        for (r = 0; r < NC; ++r) {
            const int is_u = r < NCU;
            const magmpc_real lo = is_u ? w->qp.lu[k][r] : w->qp.lx[k][r - NCU];
            const magmpc_real hi = is_u ? w->qp.uu[k][r] : w->qp.ux[k][r - NCU];
            const magmpc_ipm_sides sd = magmpc_ipm_row_sides(lo, hi, MAGMPC_R(0.0), 0);
            magmpc_real* p = is_u ? w->rows.u[k][r] : w->rows.x[k][r - NCU];
            p[V] = is_u ? cu[r] : cx[r - NCU];
            p[B] = magmpc_ipm_row_scale(sd, lo, hi, p[V]);
            p[H] = !(sd.lo || sd.hi) ? MAGMPC_R(0.0)
                 : is_u ? magmpc_ipm_row_curvature(NU, w->qp.F[k][r], curv_u) : magmpc_ipm_row_curvature(NX, w->qp.G[k][r - NCU], curv_x);
#if MAGMPC_CROSS
            if ((sd.lo || sd.hi) && is_u && r >= MAGMPC_COUPLED_U_FIRST && k > 0) /* x_k: a variable past stage 0 */
                p[H] += magmpc_ipm_row_curvature(NX, MAGMPC_QP_E(w, k, r), curv_x);
#endif
            p[L] = MAGMPC_R(0.0);
#if MAGMPC_LINEAR_COST
            /* With linear cost terms (a reference far away) moving the row costs also their first-order part: per
               unit of the row's value |Σ_j g_j c_j / H̃_j| / h along the cheapest direction that moves it */
            if (p[H] > MAGMPC_R(0.0))
                p[L] = MAGMPC_FABS(is_u ? magmpc_ipm_row_pull(NU, w->qp.F[k][r], w->qp.r[k], curv_u)
                                        : magmpc_ipm_row_pull(NX, w->qp.G[k][r - NCU], w->qp.q[k], curv_x)) / p[H];
#endif
        }
    }
    /* A row's b is its largest over the stages before the last (the same row in the same units: an offset that
       happens to be near 0 at one stage is not its scale); the last stage's rows (terminal) keep their own.
       A row's b counts at most MAGMPC_IPM_FAR_BOUND times its curvature's distance √(κ h). */
    for (r = 0; r < NC; ++r) {
        magmpc_real largest = MAGMPC_R(0.0);
        for (k = 0; k < N - 1; ++k) largest = magmpc_max(largest, r < NCU ? w->rows.u[k][r][B] : w->rows.x[k][r - NCU][B]);
        for (k = 0; k < N; ++k) {
            magmpc_real* p = r < NCU ? w->rows.u[k][r] : w->rows.x[k][r - NCU];
            if (k < N - 1) p[B] = largest;
            if (!(p[B] > MAGMPC_R(0.0))) p[B] = MAGMPC_R(1.0);
        }
        for (k = N - 2 < 0 ? 0 : N - 2; k < N; ++k) { /* a stage before the last, and the last */
            const magmpc_real* p = r < NCU ? w->rows.u[k][r] : w->rows.x[k][r - NCU];
            if (p[H] > MAGMPC_R(0.0)) costs[count++] = magmpc_max(p[B] / p[H] * p[B], p[B] * p[L]);
        }
    }
    /* κ: the geometric mean of the smallest and the largest b²/h, each b²/h first capped at MAGMPC_IPM_FAR_BOUND²
       times their median (a finite bound far from anything the problem does — 1e20 — must not set it). */
    if (count > 0) {
        const magmpc_real cap = MAGMPC_IPM_FAR_BOUND * MAGMPC_IPM_FAR_BOUND * magmpc_ipm_median(costs, count);
        w->scale.cost = MAGMPC_SQRT(costs[0]) * MAGMPC_SQRT(magmpc_min(costs[count - 1], cap)); /* sorted */
    } else {
        w->scale.cost = MAGMPC_R(1.0);
    }
    w->scale.gain = MAGMPC_R(1.0);
    w->scale.raises = 0;
    w->scale.dual = MAGMPC_R(0.0);
    for (k = 0; k < N; ++k)
        for (r = 0; r < NC; ++r) {
            const int is_u = r < NCU;
            magmpc_real* p = is_u ? w->rows.u[k][r] : w->rows.x[k][r - NCU];
            const magmpc_real reach = MAGMPC_SQRT(w->scale.cost) * MAGMPC_SQRT(p[H]); /* √(κ h) */
            const magmpc_real scale = p[H] > MAGMPC_R(0.0) ? MAGMPC_SQRT(magmpc_min(p[B], MAGMPC_IPM_FAR_BOUND * reach) * reach) : p[B];
            p[MAGMPC_IPM_INV_SCALE] = MAGMPC_R(1.0) / scale;
            w->scale.dual = magmpc_max(w->scale.dual, w->scale.cost / scale * (is_u ? magmpc_qp_input_row_norm(w, k, r) : magmpc_norm_inf(NX, w->qp.G[k][r - NCU])));
        }
    if (!(w->scale.dual > MAGMPC_R(0.0))) w->scale.dual = MAGMPC_R(1.0);
}

/*
 * The start of a solve: the inputs of the previous solution shifted by one stage (warm) or zero deviations
 * (cold), the states their rollout; this solve's scales (magmpc/ipm/scale.h); every row's variables a
 * distance inside its sides in its own units.
 */
static void magmpc_ipm_start(MAGMPC_WS_T* w, const magmpc_qp_costs* c, int warm) {
    enum { N = MAGMPC_N, NU = MAGMPC_NU, NC = MAGMPC_NCU + MAGMPC_NCX };
    int k, i, r;
    for (k = 0; k < N; ++k)
        for (i = 0; i < NU; ++i)
            w->iterate.u[k][i] = warm ? w->iterate.u[k + 1 < N ? k + 1 : N - 1][i] : MAGMPC_R(0.0);
    magmpc_ipm_rollout(w);
    magmpc_ipm_scale_rows(w, c);
    for (k = 0; k < N; ++k) {
        for (r = 0; r < NC; ++r) {
            const magmpc_ipm_row row = magmpc_ipm_row_at(w, c, k, r);
            const magmpc_real v = row.p[MAGMPC_IPM_R_T]; /* the row's value, from magmpc_ipm_scale_rows */
            const magmpc_real s0 = MAGMPC_IPM_START / row.inv_scale, z0 = MAGMPC_IPM_START * row.dual;
            magmpc_real* q = row.q;
            const magmpc_real violation = magmpc_max(row.sides.lo ? row.lo - v : MAGMPC_R(0.0), row.sides.hi ? v - row.hi : MAGMPC_R(0.0));
            /* An elastic row's z_t starts near its weight w (t's dual residual 0): its t so that t·z_t is the
               start's slack · multiplier of every other side too (a centred start; t = s0 would be w/η times it). */
            q[MAGMPC_IPM_T] = !row.sides.t ? MAGMPC_R(0.0)
                            : magmpc_max(violation, MAGMPC_R(0.0)) + (row.sides.elastic ? s0 * z0 / row.weight : s0);            q[MAGMPC_IPM_S_LO] = row.sides.lo ? magmpc_max(v - row.lo + q[MAGMPC_IPM_T], s0) : MAGMPC_R(1.0);
            q[MAGMPC_IPM_S_HI] = row.sides.hi ? magmpc_max(row.hi - v + q[MAGMPC_IPM_T], s0) : MAGMPC_R(1.0);
            /* a side far away (a finite bound far beyond the row's scale) starts centred: its multiplier such that
               slack · multiplier is every other side's, not a product that would set μ by itself */
            q[MAGMPC_IPM_Z_LO] = !row.sides.lo ? MAGMPC_R(0.0) : q[MAGMPC_IPM_S_LO] > MAGMPC_IPM_FAR_BOUND * s0 ? s0 * z0 / q[MAGMPC_IPM_S_LO] : z0;
            q[MAGMPC_IPM_Z_HI] = !row.sides.hi ? MAGMPC_R(0.0) : q[MAGMPC_IPM_S_HI] > MAGMPC_IPM_FAR_BOUND * s0 ? s0 * z0 / q[MAGMPC_IPM_S_HI] : z0;
            /* z_t = w − z_lo − z_hi (t's dual residual 0), at least the start value; an elastic row keeps w − z_t */
            {
                const magmpc_real z_t = magmpc_max(row.weight - q[MAGMPC_IPM_Z_LO] - q[MAGMPC_IPM_Z_HI], z0);
                q[MAGMPC_IPM_Z_T] = !row.sides.t ? MAGMPC_R(0.0)
                                  : row.sides.elastic ? q[MAGMPC_IPM_Z_LO] + q[MAGMPC_IPM_Z_HI] : z_t;
            }
        }
    }
}

/* What the linearisation of the iterate measures. */
typedef struct magmpc_ipm_measure {   /* row quantities relative to the row's scales ρ, η (magmpc/ipm/scale.h) */
    magmpc_real primal;          /* largest residual of a side / ρ */
    magmpc_real dual_t;          /* largest dual residual of a t / max(η, z_lo + z_hi) */
    magmpc_real complementarity; /* Σ slack · multiplier */
    int sides;
    magmpc_real hard_violation; /* of the hard rows by the iterate's row values (t not counted) / ρ */
    magmpc_real elastic;        /* the largest t / ρ of a hard state row */
    magmpc_real elastic_push;   /* that row's weight · ‖c‖∞: the largest gradient its penalty can oppose */
    magmpc_real elastic_free;   /* that row's z_t / w: 0 where its penalty is saturated (z_lo + z_hi = w) */
    magmpc_real cost_gradient;  /* the largest entry of Hz (+ the linear terms) */
    magmpc_real scale_p;        /* the largest |row value| / ρ of a constrained row (not its bounds: one may be far) */
    magmpc_real scale_d;        /* the largest entry of Hz and of Cᵀ(z_hi − z_lo): the dual residual's scale */
    magmpc_real objective;      /* ½zᵀHz (+ the linear terms) + Σ w t over the soft rows */
} magmpc_ipm_measure;

/*
 * Linearises every row at the iterate: residuals and ratios into the rows' scratch, the predictor's e terms,
 * the rows' weights for the factorisation, the Lagrangian's gradient (w->gradient) and the predictor's
 * linear terms (scratch.step.d, .s); fills m.
 */
static void magmpc_ipm_linearize(MAGMPC_WS_T* w, const magmpc_qp_costs* c, magmpc_ipm_measure* m) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    /* gy and h: the input rows' then the state rows' (one array each: written in one loop, gcc sees them filled) */
    magmpc_real cu[NCU], cx[NCX], gy[NCU + NCX], h_row[NCU + NCX], tmp_u[NU], tmp_x[NX];
    int k, i, r;
    m->primal = m->dual_t = m->complementarity = m->hard_violation = m->elastic = m->elastic_push = m->elastic_free = m->cost_gradient = m->scale_p =
        m->scale_d = m->objective = MAGMPC_R(0.0);
    m->sides = 0;
    /* ∇_z ½zᵀHz + (q, r) first: the cross weight adds to the stage before's state gradient */
    for (k = 0; k < N; ++k) {
        magmpc_mv(NU, NU, &c->R[0][0], w->iterate.u[k], w->gradient.u[k]);
        magmpc_mv(NX, NX, k == N - 1 ? &c->P[0][0] : &c->Q[0][0], w->iterate.x[k], w->gradient.x[k]);
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) m->objective += MAGMPC_R(0.5) * w->iterate.u[k][i] * w->gradient.u[k][i];
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) m->objective += MAGMPC_R(0.5) * w->iterate.x[k][i] * w->gradient.x[k][i];
        m->objective += magmpc_qp_cross_cost(c, MAGMPC_QP_START(w->iterate.x, k, w->qp.x0), w->iterate.u[k], w->gradient.u[k],
                                             k > 0 ? w->gradient.x[k - 1] : 0);
#if MAGMPC_LINEAR_COST
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) {
            m->objective += w->qp.r[k][i] * w->iterate.u[k][i];
            w->gradient.u[k][i] += w->qp.r[k][i];
        }
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) {
            m->objective += w->qp.q[k][i] * w->iterate.x[k][i];
            w->gradient.x[k][i] += w->qp.q[k][i];
        }
#endif
    }
    for (k = 0; k < N; ++k)
        m->cost_gradient = magmpc_max(m->cost_gradient, magmpc_max(magmpc_norm_inf(NU, w->gradient.u[k]), magmpc_norm_inf(NX, w->gradient.x[k])));
    m->scale_d = m->cost_gradient;
    for (k = 0; k < N; ++k) {
        magmpc_ipm_row_values(w, k, w->iterate.u[k], MAGMPC_QP_START(w->iterate.x, k, w->qp.x0), w->iterate.x[k], cu, cx);
        for (r = 0; r < NCU + NCX; ++r) {
            const magmpc_ipm_row row = magmpc_ipm_row_at(w, c, k, r);
            const magmpc_real v = r < NCU ? cu[r] : cx[r - NCU];
            const magmpc_real* q = row.q;
            magmpc_real* p = row.p;
            magmpc_real weight = MAGMPC_R(0.0);
            gy[r] = h_row[r] = MAGMPC_R(0.0);
            if (row.sides.lo || row.sides.hi) {
                const magmpc_ipm_row_step none = {0, 0, 0, 0, 0, 0};
                magmpc_ipm_row_linearize(row.sides, row.lo, row.hi, row.weight, v, q, p);
                magmpc_ipm_row_set_e(row.sides, q, q[MAGMPC_IPM_S_LO] * q[MAGMPC_IPM_Z_LO], q[MAGMPC_IPM_S_HI] * q[MAGMPC_IPM_Z_HI],
                                     q[MAGMPC_IPM_T] * magmpc_ipm_z_t(row.sides, row.weight, q), p);
                weight = magmpc_ipm_row_weight(row.sides, p);
                gy[r] = q[MAGMPC_IPM_Z_HI] - q[MAGMPC_IPM_Z_LO];
                h_row[r] = magmpc_ipm_row_h(p);
                const magmpc_real inv_scale = row.inv_scale;
                m->primal = magmpc_max(m->primal, magmpc_max(MAGMPC_FABS(p[MAGMPC_IPM_R_LO]), MAGMPC_FABS(p[MAGMPC_IPM_R_HI])) * inv_scale);
                /* t's dual residual relative to the terms it balances: z_lo + z_hi near w on a saturated row, z_t near w
                   on a soft row that holds (w − z_t − z_lo − z_hi then carries the rounding of w, not of η) */
                if (row.sides.t)
                    m->dual_t = magmpc_max(m->dual_t, MAGMPC_FABS(p[MAGMPC_IPM_R_T]) /
                                                          magmpc_max(magmpc_max(row.dual, q[MAGMPC_IPM_Z_LO] + q[MAGMPC_IPM_Z_HI]),
                                                                     row.sides.elastic ? MAGMPC_R(0.0) : q[MAGMPC_IPM_Z_T]));
                m->complementarity += magmpc_ipm_row_complementarity(row.sides, row.weight, q, &none, MAGMPC_R(0.0));
                m->sides += row.sides.lo + row.sides.hi + row.sides.t;
                m->scale_p = magmpc_max(m->scale_p, MAGMPC_FABS(v) * inv_scale); /* an active bound is v */
                if (row.hard) {
                    m->hard_violation = magmpc_max(m->hard_violation, (row.sides.lo ? row.lo - v : MAGMPC_R(0.0)) * inv_scale);
                    m->hard_violation = magmpc_max(m->hard_violation, (row.sides.hi ? v - row.hi : MAGMPC_R(0.0)) * inv_scale);
                    if (row.sides.t && q[MAGMPC_IPM_T] * inv_scale > m->elastic) {
                        m->elastic = q[MAGMPC_IPM_T] * inv_scale;
                        m->elastic_push = row.weight * (r < NCU ? magmpc_qp_input_row_norm(w, k, r) : magmpc_norm_inf(NX, w->qp.G[k][r - NCU]));
                        m->elastic_free = magmpc_ipm_z_t(row.sides, row.weight, q) / row.weight;
                    }
                } else if (row.sides.t) {
                    m->objective += row.weight * q[MAGMPC_IPM_T];
                }
            }
            if (r < NCU) w->factors.weight_u[k][r] = weight;
            else w->factors.weight_x[k][r - NCU] = weight;
        }
        /* ∇_z L = Hz + (q, r) + Cᵀ(z_hi − z_lo); the predictor's linear term adds Cᵀh. */
        magmpc_mtv(NCU, NU, &w->qp.F[k][0][0], gy, tmp_u);
        magmpc_mtv(NCX, NX, &w->qp.G[k][0][0], gy + NCU, tmp_x);
        m->scale_d = magmpc_max(m->scale_d, magmpc_max(magmpc_norm_inf(NU, tmp_u), magmpc_norm_inf(NX, tmp_x)));
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) w->gradient.u[k][i] += tmp_u[i];
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->gradient.x[k][i] += tmp_x[i];
        magmpc_mtv(NCU, NU, &w->qp.F[k][0][0], h_row, tmp_u);
        magmpc_mtv(NCX, NX, &w->qp.G[k][0][0], h_row + NCU, tmp_x);
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) w->scratch.step.d[k][i] = w->gradient.u[k][i] + tmp_u[i];
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->scratch.step.s[k][i] = w->gradient.x[k][i] + tmp_x[i];
#if MAGMPC_CROSS
        /* the coupled rows' part on x_k: the stage before's state (set there already) */
        if (k > 0) {
            magmpc_qp_cross_rows_t(w, k, gy, w->gradient.x[k - 1]);
            MAGMPC_UNROLL for (i = 0; i < NCU; ++i) h_row[i] += gy[i];
            magmpc_qp_cross_rows_t(w, k, h_row, w->scratch.step.s[k - 1]);
        }
#endif
    }
}

/* After a Riccati solve (the step in scratch.step): every row's Δv and Δt into its scratch; returns the largest
   step ≤ 1 that keeps every slack and multiplier nonnegative. With `sums` (the predictor), also Σ s z, Σ (s Δz +
   z Δs) and Σ Δs Δz over the sides (the complementarity after a step α is their polynomial in α), and each
   side's Δs Δz into the row's scratch for the corrector. */
static magmpc_real magmpc_ipm_row_steps(MAGMPC_WS_T* w, const magmpc_qp_costs* c, magmpc_real* sums) {
    enum { N = MAGMPC_N, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    magmpc_real du[NCU], dx[NCX];
    magmpc_real limit = MAGMPC_R(1.0);
    int k, r;
    for (k = 0; k < N; ++k) {
        magmpc_ipm_row_values(w, k, w->scratch.step.u[k], MAGMPC_QP_START(w->scratch.step.x, k, 0), w->scratch.step.x[k], du, dx);
        for (r = 0; r < NCU + NCX; ++r) {
            const magmpc_ipm_row row = magmpc_ipm_row_at(w, c, k, r);
            magmpc_real* p = row.p;
            magmpc_ipm_row_step d;
            if (!row.sides.lo && !row.sides.hi) continue;
            p[MAGMPC_IPM_DV] = r < NCU ? du[r] : dx[r - NCU];
            p[MAGMPC_IPM_DT] = magmpc_ipm_row_dt(p, p[MAGMPC_IPM_DV]);
            d = magmpc_ipm_row_directions(row.sides, p);
            limit = magmpc_ipm_row_step_limit(row.sides, row.weight, row.q, &d, limit);
            if (sums) magmpc_ipm_row_predictor_terms(row.sides, row.weight, row.q, &d, p, sums);
        }
    }
    return limit;
}

/* The corrector's right-hand side: targets s·z + Δs_pΔz_p − σμ from the predictor's directions, their e terms,
   and the linear terms ∇_z L + Cᵀh into scratch.step (and refine.rhs, for the refinement of its solve). */
static void magmpc_ipm_corrector(MAGMPC_WS_T* w, const magmpc_qp_costs* c, magmpc_real sigma_mu) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NU = MAGMPC_NU, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    magmpc_real h_row[NCU + NCX], tmp_u[NU], tmp_x[NX]; /* the input rows' h, then the state rows' */
    int k, i, r;
    for (k = 0; k < N; ++k) {
        for (r = 0; r < NCU + NCX; ++r) {
            const magmpc_ipm_row row = magmpc_ipm_row_at(w, c, k, r);
            const magmpc_real* q = row.q;
            magmpc_real* p = row.p;
            magmpc_real h = MAGMPC_R(0.0);
            if (row.sides.lo || row.sides.hi) {
                magmpc_ipm_row_set_e(row.sides, q, q[MAGMPC_IPM_S_LO] * q[MAGMPC_IPM_Z_LO] + p[MAGMPC_IPM_DSDZ_LO] - sigma_mu,
                                     q[MAGMPC_IPM_S_HI] * q[MAGMPC_IPM_Z_HI] + p[MAGMPC_IPM_DSDZ_HI] - sigma_mu,
                                     q[MAGMPC_IPM_T] * magmpc_ipm_z_t(row.sides, row.weight, q) + p[MAGMPC_IPM_DSDZ_T] - sigma_mu, p);
                h = magmpc_ipm_row_h(p);
            }
            h_row[r] = h;
        }
        magmpc_mtv(NCU, NU, &w->qp.F[k][0][0], h_row, tmp_u);
        magmpc_mtv(NCX, NX, &w->qp.G[k][0][0], h_row + NCU, tmp_x);
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) w->scratch.step.d[k][i] = w->refine.rhs_u[k][i] = w->gradient.u[k][i] + tmp_u[i];
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->scratch.step.s[k][i] = w->refine.rhs_x[k][i] = w->gradient.x[k][i] + tmp_x[i];
#if MAGMPC_CROSS
        if (k > 0) { /* the coupled rows' h on x_k (the gradient has their multipliers' part already) */
            magmpc_qp_cross_rows_t(w, k, h_row, w->scratch.step.s[k - 1]);
            magmpc_qp_cross_rows_t(w, k, h_row, w->refine.rhs_x[k - 1]);
        }
#endif
    }
}

/* The step: z and every row's variables move α along the directions (slacks and multipliers stay positive). */
static void magmpc_ipm_update(MAGMPC_WS_T* w, const magmpc_qp_costs* c, magmpc_real alpha) {
    int k, i, r;
    for (k = 0; k < MAGMPC_N; ++k) {
        MAGMPC_UNROLL for (i = 0; i < MAGMPC_NU; ++i) w->iterate.u[k][i] += alpha * w->scratch.step.u[k][i];
        MAGMPC_UNROLL for (i = 0; i < MAGMPC_NX; ++i) w->iterate.x[k][i] += alpha * w->scratch.step.x[k][i];
        for (r = 0; r < MAGMPC_NCU + MAGMPC_NCX; ++r) {
            const magmpc_ipm_row row = magmpc_ipm_row_at(w, c, k, r);
            magmpc_real* q = row.q;
            magmpc_ipm_row_step d;
            if (!row.sides.lo && !row.sides.hi) continue;
            d = magmpc_ipm_row_directions(row.sides, row.p);
            if (row.sides.lo) {
                q[MAGMPC_IPM_S_LO] = magmpc_max(q[MAGMPC_IPM_S_LO] + alpha * d.s_lo, MAGMPC_IPM_TINY);
                q[MAGMPC_IPM_Z_LO] = magmpc_max(q[MAGMPC_IPM_Z_LO] + alpha * d.z_lo, MAGMPC_IPM_TINY);
            }
            if (row.sides.hi) {
                q[MAGMPC_IPM_S_HI] = magmpc_max(q[MAGMPC_IPM_S_HI] + alpha * d.s_hi, MAGMPC_IPM_TINY);
                q[MAGMPC_IPM_Z_HI] = magmpc_max(q[MAGMPC_IPM_Z_HI] + alpha * d.z_hi, MAGMPC_IPM_TINY);
            }
            if (row.sides.t) {
                q[MAGMPC_IPM_T] = magmpc_max(q[MAGMPC_IPM_T] + alpha * d.t, MAGMPC_IPM_TINY);
                if (row.sides.elastic) q[MAGMPC_IPM_Z_T] = magmpc_min(q[MAGMPC_IPM_Z_T] - alpha * d.z_t, row.weight - MAGMPC_IPM_TINY);
                else q[MAGMPC_IPM_Z_T] = magmpc_max(q[MAGMPC_IPM_Z_T] + alpha * d.z_t, MAGMPC_IPM_TINY);
            }
        }
    }
}

/* The step's factorisation. Where a pivot is lost (the weights multiplier/slack of the active rows grow without
   bound as μ → 0, past what the working precision resolves), again with σ raised MAGMPC_IPM_SIGMA_STEP-fold, at
   most MAGMPC_IPM_SIGMA_RAISES times in a solve: a damped step still makes progress, the refinement of the
   corrector takes back most of the damping, and the polish does not depend on it. Returns 0 when none holds. */
static int magmpc_ipm_factor(MAGMPC_WS_T* w, const magmpc_qp_costs* c) {
    int i;
    while (!magmpc_riccati_factor(w, c, w->scale.sigma_u, w->scale.sigma_x)) {
        if (w->scale.raises >= MAGMPC_IPM_SIGMA_RAISES) return 0;
        ++w->scale.raises;
        for (i = 0; i < MAGMPC_NU; ++i) w->scale.sigma_u[i] *= MAGMPC_IPM_SIGMA_STEP;
        for (i = 0; i < MAGMPC_NX; ++i) w->scale.sigma_x[i] *= MAGMPC_IPM_SIGMA_STEP;
    }
    return 1;
}

/* The solve's settings in range: tolerances nonnegative, a cap of at least one iteration. */
static inline int magmpc_ipm_settings_valid(const MAGMPC_SETTINGS_T* s) {
    return s->eps_abs >= 0 && s->eps_rel >= 0 && s->eps_mu >= 0 && s->max_iterations > 0;
}

/* A workspace before its first solve: no previous solution. */
MAGMPC_COLD static inline void magmpc_ipm_init(MAGMPC_WS_T* w, const MAGMPC_SETTINGS_T* s) {
    (void)s;
    w->iterate.warm = 0;
    w->iterate.mu = MAGMPC_R(0.0);
}

/*
 * Solves the QP held in w. settings: max_iterations, eps_abs, eps_rel, eps_mu, warm_start, polish. Converged:
 * the sides' residuals within eps_abs + eps_rel·(largest row value or bound), the dual residual within eps_abs +
 * eps_rel·(largest entry of Hz and Cᵀz), and μ within eps_mu·max(1, |objective|) — or, with polish, a polished
 * point that passes its own test (magmpc/ipm/polish.h), tried once when μ ≤ MAGMPC_IPM_POLISH_FROM·max(1,
 * |objective|) and once more at the end. Fills info (status, iterations, residuals, objective, mu, polished).
 * The caller has validated the data (finite, lo ≤ hi).
 */
static int magmpc_ipm_solve(MAGMPC_WS_T* w, const magmpc_qp_costs* c, const MAGMPC_SETTINGS_T* settings, MAGMPC_INFO_T* info) {
    magmpc_ipm_measure m;
    magmpc_ipm_check polished;
    magmpc_real lambda1[MAGMPC_NX];
    int it, polish_tried = -1;
    info->status = MAGMPC_STATUS_MAX_ITERATIONS;
    info->iterations = 0;
    info->polished = 0;
    magmpc_ipm_start(w, c, settings->warm_start && w->iterate.warm);
    for (it = 0;; ++it) {
        magmpc_real mu, dual, alpha, mu_p, sigma, tol_p, tol_d, tol_mu, sums[3];
        int converged;
        magmpc_ipm_linearize(w, c, &m);
        dual = magmpc_qp_reduced_gradient(w, &w->gradient.u[0][0], &w->gradient.x[0][0], lambda1, 0);
        mu = m.sides > 0 ? m.complementarity / (magmpc_real)m.sides : MAGMPC_R(0.0);
        info->iterations = it;
        info->primal_residual = m.primal;
        info->dual_residual = dual;
        info->mu = mu;
        info->objective = m.objective;
        if (!magmpc_is_finite(m.primal) || !magmpc_is_finite(dual) || !magmpc_is_finite(mu)) {
            info->status = MAGMPC_STATUS_NUMERICAL_ERROR;
            break;
        }
        /* Every test in the problem's own units: rows relative to their ρ, t's dual residual to η, the reduced
           gradient to the multipliers' scale through their rows, μ to the cost's scale (magmpc/ipm/scale.h). */
        tol_p = settings->eps_abs + settings->eps_rel * m.scale_p;
        tol_d = settings->eps_abs * w->scale.dual + settings->eps_rel * m.scale_d;
        tol_mu = settings->eps_mu * magmpc_max(w->scale.cost, MAGMPC_FABS(m.objective));
        converged = m.primal <= tol_p && dual <= tol_d && m.dual_t <= settings->eps_abs + settings->eps_rel;
        /* A converged point that still leans on a hard row's elastic slack: the hard problem has no solution — or
           the weight is below the row's multiplier. The cost's gradient tells them apart: where it is far below the
           penalty, the rows' saturated multipliers balance among themselves, a certificate that no point meets
           them — infeasible, without waiting for μ once the penalty is saturated (z_lo + z_hi = w: μ on such a row
           stalls at t·ε·w in float32). Where it is as large as the penalty it pushes against, the weights are
           raised (t's dual residual w − z_t − z_lo − z_hi is kept as it is, z_t grows) once μ has converged, and
           the iteration goes on; at the largest gain, infeasible. */
        if (converged && m.elastic > tol_p) {
            const int balanced = m.cost_gradient < MAGMPC_IPM_GAIN_PUSH * m.elastic_push;
            if (balanced && (m.elastic_free <= MAGMPC_IPM_SATURATED || mu <= tol_mu)) {
                info->status = MAGMPC_STATUS_PRIMAL_INFEASIBLE;
                break;
            }
            if (mu <= tol_mu) {
                if (!(w->scale.gain < MAGMPC_IPM_GAIN_MAX)) {
                    info->status = MAGMPC_STATUS_PRIMAL_INFEASIBLE;
                    break;
                }
                w->scale.gain *= MAGMPC_IPM_GAIN_STEP;
                magmpc_ipm_linearize(w, c, &m);
            }
        } else if (converged && mu <= tol_mu) {
            info->status = MAGMPC_STATUS_SOLVED;
            break;
        }
        /* Close enough to tell the active set: polish once (a rejected polish leaves the iterate as it was). */
        if (settings->polish && polish_tried < 0 && converged && m.elastic <= tol_p &&
            mu <= MAGMPC_IPM_POLISH_FROM * magmpc_max(w->scale.cost, MAGMPC_FABS(m.objective))) {
            polish_tried = it;
            if (magmpc_ipm_polish(w, c, settings, MAGMPC_IPM_POLISH_EARLY_ROUNDS, &polished)) {
                info->status = MAGMPC_STATUS_SOLVED;
                info->polished = 1;
                break;
            }
            magmpc_ipm_linearize(w, c, &m); /* the polish used the rows' scratch and weights */
        }
        /* At the cap, or where the Newton system cannot be factored any more (the multipliers of the active rows
           grow without bound as μ → 0, which only the last digits of the iterate notice): the point as it is. */
        if (it >= settings->max_iterations) {
            info->status = m.hard_violation <= tol_p ? MAGMPC_STATUS_SOLVED_INACCURATE : MAGMPC_STATUS_MAX_ITERATIONS;
            break;
        }
        if (!magmpc_ipm_factor(w, c)) {
            info->status = m.hard_violation <= tol_p ? MAGMPC_STATUS_SOLVED_INACCURATE : MAGMPC_STATUS_NUMERICAL_ERROR;
            break;
        }
        /* Predictor (affine scaling), Mehrotra's centring, corrector (its Riccati solve refined once). */
        magmpc_riccati_solve(w, 0);
        sums[0] = sums[1] = sums[2] = MAGMPC_R(0.0);
        alpha = magmpc_ipm_row_steps(w, c, sums);
        mu_p = m.sides > 0 ? (sums[0] + alpha * (sums[1] + alpha * sums[2])) / (magmpc_real)m.sides : MAGMPC_R(0.0);
        sigma = mu > MAGMPC_R(0.0) ? mu_p / mu : MAGMPC_R(0.0);
        sigma = magmpc_clamp(sigma * sigma * sigma, MAGMPC_R(0.0), MAGMPC_R(1.0));
        magmpc_ipm_corrector(w, c, sigma * mu);
        magmpc_riccati_solve(w, 0);
        magmpc_riccati_refine(w, c, w->scale.sigma_u, w->scale.sigma_x, &w->refine.rhs_u[0][0], &w->refine.rhs_x[0][0],
                              &w->refine.keep_u[0][0], &w->refine.keep_x[0][0]);
        alpha = magmpc_min(MAGMPC_R(1.0), MAGMPC_IPM_STEP_FRACTION * magmpc_ipm_row_steps(w, c, 0));
        if (!(alpha > MAGMPC_IPM_MIN_STEP)) { /* no progress left: the point as it is */
            info->status = m.hard_violation <= tol_p ? MAGMPC_STATUS_SOLVED_INACCURATE : MAGMPC_STATUS_NUMERICAL_ERROR;
            break;
        }
        magmpc_ipm_update(w, c, alpha);
    }
    /* A point that stopped short (at the cap, or where the step could not be factored or made no progress: a
       polished point is judged on its own, so even one the iteration left short of the hard rows may pass), or
       one the early polish did not improve: polish (again) where it moved since. */
    if (settings->polish && !info->polished && polish_tried != it &&
        (info->status == MAGMPC_STATUS_SOLVED || info->status == MAGMPC_STATUS_SOLVED_INACCURATE ||
         (info->status == MAGMPC_STATUS_NUMERICAL_ERROR && magmpc_is_finite(m.primal) && magmpc_is_finite(m.objective))) &&
        magmpc_ipm_polish(w, c, settings, MAGMPC_IPM_POLISH_ROUNDS, &polished)) {
        info->status = MAGMPC_STATUS_SOLVED;
        info->polished = 1;
    }
    if (info->polished) {
        info->primal_residual = polished.primal;
        info->dual_residual = polished.dual;
        info->objective = polished.objective;
    }
    w->iterate.mu = info->mu;
    w->iterate.warm = info->status == MAGMPC_STATUS_SOLVED || info->status == MAGMPC_STATUS_SOLVED_INACCURATE;
    return info->status;
}

#endif /* MAGMPC_MPC_IPM_IMPL_H */
