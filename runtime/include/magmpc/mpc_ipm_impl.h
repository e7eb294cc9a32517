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
#include "magmpc/ipm/stage.h"
#include "magmpc/qp/riccati.h"

#if MAGMPC_ELLIPSOID_COUNT > 0
#error "magmpc/mpc_ipm_impl.h: a terminal ellipsoid needs solver.method admm_riccati"
#endif

/*
 * The start of a solve: the inputs of the previous solution shifted by one stage (warm) or zero deviations
 * (cold), the states their rollout, and every row's variables a fixed distance inside its sides.
 */
static void magmpc_ipm_start(MAGMPC_WS_T* w, const magmpc_qp_costs* c, int warm) {
    enum { N = MAGMPC_N, NU = MAGMPC_NU, NC = MAGMPC_NCU + MAGMPC_NCX };
    magmpc_real cu[MAGMPC_NCU], cx[MAGMPC_NCX];
    int k, i, r;
    for (k = 0; k < N; ++k)
        for (i = 0; i < NU; ++i)
            w->iterate.u[k][i] = warm ? w->iterate.u[k + 1 < N ? k + 1 : N - 1][i] : MAGMPC_R(0.0);
    magmpc_ipm_rollout(w);
    for (k = 0; k < N; ++k) {
        magmpc_ipm_row_values(w, k, w->iterate.u[k], w->iterate.x[k], cu, cx);
        for (r = 0; r < NC; ++r) {
            const magmpc_ipm_row row = magmpc_ipm_row_at(w, c, k, r);
            const magmpc_real v = r < MAGMPC_NCU ? cu[r] : cx[r - MAGMPC_NCU];
            magmpc_real* q = row.q;
            const magmpc_real violation = magmpc_max(row.sides.lo ? row.lo - v : MAGMPC_R(0.0), row.sides.hi ? v - row.hi : MAGMPC_R(0.0));
            q[MAGMPC_IPM_T] = row.sides.t ? magmpc_max(violation, MAGMPC_R(0.0)) + MAGMPC_IPM_START : MAGMPC_R(0.0);
            q[MAGMPC_IPM_S_LO] = row.sides.lo ? magmpc_max(v - row.lo + q[MAGMPC_IPM_T], MAGMPC_IPM_START) : MAGMPC_R(1.0);
            q[MAGMPC_IPM_S_HI] = row.sides.hi ? magmpc_max(row.hi - v + q[MAGMPC_IPM_T], MAGMPC_IPM_START) : MAGMPC_R(1.0);
            q[MAGMPC_IPM_Z_LO] = row.sides.lo ? MAGMPC_IPM_START : MAGMPC_R(0.0);
            q[MAGMPC_IPM_Z_HI] = row.sides.hi ? MAGMPC_IPM_START : MAGMPC_R(0.0);
            /* z_t = w − z_lo − z_hi (t's dual residual 0), at least the start value; an elastic row keeps w − z_t */
            {
                const magmpc_real z_t = magmpc_max(row.weight - q[MAGMPC_IPM_Z_LO] - q[MAGMPC_IPM_Z_HI], MAGMPC_IPM_START);
                q[MAGMPC_IPM_Z_T] = !row.sides.t ? MAGMPC_R(0.0)
                                  : row.sides.elastic ? q[MAGMPC_IPM_Z_LO] + q[MAGMPC_IPM_Z_HI] : z_t;
            }
        }
    }
}

/* What the linearisation of the iterate measures. */
typedef struct magmpc_ipm_measure {
    magmpc_real primal;          /* largest residual of a side */
    magmpc_real dual_t;          /* largest dual residual of a t */
    magmpc_real complementarity; /* Σ slack · multiplier */
    int sides;
    magmpc_real hard_violation; /* of the hard rows by the iterate's row values (t not counted) */
    magmpc_real elastic;        /* the largest t of a hard state row */
    magmpc_real scale_p;        /* the largest |row value| or finite bound of a constrained row */
    magmpc_real scale_d;        /* the largest entry of Hz and of Cᵀ(z_hi − z_lo): the dual residual's scale */
    magmpc_real objective;      /* ½zᵀHz + Σ w t over the soft rows */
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
    m->primal = m->dual_t = m->complementarity = m->hard_violation = m->elastic = m->scale_p = m->scale_d = m->objective =
        MAGMPC_R(0.0);
    m->sides = 0;
    for (k = 0; k < N; ++k) {
        magmpc_ipm_row_values(w, k, w->iterate.u[k], w->iterate.x[k], cu, cx);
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
                m->primal = magmpc_max(m->primal, magmpc_max(MAGMPC_FABS(p[MAGMPC_IPM_R_LO]), MAGMPC_FABS(p[MAGMPC_IPM_R_HI])));
                m->dual_t = magmpc_max(m->dual_t, MAGMPC_FABS(p[MAGMPC_IPM_R_T]));
                m->complementarity += magmpc_ipm_row_complementarity(row.sides, row.weight, q, &none, MAGMPC_R(0.0));
                m->sides += row.sides.lo + row.sides.hi + row.sides.t;
                m->scale_p = magmpc_max(m->scale_p, MAGMPC_FABS(v));
                if (row.sides.lo) m->scale_p = magmpc_max(m->scale_p, MAGMPC_FABS(row.lo));
                if (row.sides.hi) m->scale_p = magmpc_max(m->scale_p, MAGMPC_FABS(row.hi));
                if (row.hard) {
                    m->hard_violation = magmpc_max(m->hard_violation, row.sides.lo ? row.lo - v : MAGMPC_R(0.0));
                    m->hard_violation = magmpc_max(m->hard_violation, row.sides.hi ? v - row.hi : MAGMPC_R(0.0));
                    if (row.sides.t) m->elastic = magmpc_max(m->elastic, q[MAGMPC_IPM_T]);
                } else if (row.sides.t) {
                    m->objective += row.weight * q[MAGMPC_IPM_T];
                }
            }
            if (r < NCU) w->factors.weight_u[k][r] = weight;
            else w->factors.weight_x[k][r - NCU] = weight;
        }
        /* ∇_z L = Hz + Cᵀ(z_hi − z_lo); the predictor's linear term adds Cᵀh. */
        magmpc_mv(NU, NU, &c->R[0][0], w->iterate.u[k], w->gradient.u[k]);
        magmpc_mv(NX, NX, k == N - 1 ? &c->P[0][0] : &c->Q[0][0], w->iterate.x[k], w->gradient.x[k]);
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) m->objective += MAGMPC_R(0.5) * w->iterate.u[k][i] * w->gradient.u[k][i];
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) m->objective += MAGMPC_R(0.5) * w->iterate.x[k][i] * w->gradient.x[k][i];
        magmpc_mtv(NCU, NU, &w->qp.F[k][0][0], gy, tmp_u);
        magmpc_mtv(NCX, NX, &w->qp.G[k][0][0], gy + NCU, tmp_x);
        m->scale_d = magmpc_max(m->scale_d, magmpc_max(magmpc_norm_inf(NU, w->gradient.u[k]), magmpc_norm_inf(NX, w->gradient.x[k])));
        m->scale_d = magmpc_max(m->scale_d, magmpc_max(magmpc_norm_inf(NU, tmp_u), magmpc_norm_inf(NX, tmp_x)));
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) w->gradient.u[k][i] += tmp_u[i];
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->gradient.x[k][i] += tmp_x[i];
        magmpc_mtv(NCU, NU, &w->qp.F[k][0][0], h_row, tmp_u);
        magmpc_mtv(NCX, NX, &w->qp.G[k][0][0], h_row + NCU, tmp_x);
        MAGMPC_UNROLL for (i = 0; i < NU; ++i) w->scratch.step.d[k][i] = w->gradient.u[k][i] + tmp_u[i];
        MAGMPC_UNROLL for (i = 0; i < NX; ++i) w->scratch.step.s[k][i] = w->gradient.x[k][i] + tmp_x[i];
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
        magmpc_ipm_row_values(w, k, w->scratch.step.u[k], w->scratch.step.x[k], du, dx);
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
        magmpc_ipm_linearize(w, c, &m);
        dual = magmpc_max(magmpc_qp_reduced_gradient(w, &w->gradient.u[0][0], &w->gradient.x[0][0], lambda1, 0), m.dual_t);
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
        tol_p = settings->eps_abs + settings->eps_rel * m.scale_p;
        tol_d = settings->eps_abs + settings->eps_rel * m.scale_d;
        tol_mu = settings->eps_mu * magmpc_max(MAGMPC_R(1.0), MAGMPC_FABS(m.objective));
        if (m.primal <= tol_p && dual <= tol_d && mu <= tol_mu) {
            /* A hard row held only by its elastic slack: the hard problem has no solution. */
            info->status = m.elastic > tol_p ? MAGMPC_STATUS_PRIMAL_INFEASIBLE : MAGMPC_STATUS_SOLVED;
            break;
        }
        /* Close enough to tell the active set: polish once (a rejected polish leaves the iterate as it was). */
        if (settings->polish && polish_tried < 0 && m.primal <= tol_p && dual <= tol_d && m.elastic <= tol_p &&
            mu <= MAGMPC_IPM_POLISH_FROM * magmpc_max(MAGMPC_R(1.0), MAGMPC_FABS(m.objective))) {
            polish_tried = it;
            if (magmpc_ipm_polish(w, c, settings, &polished)) {
                info->status = MAGMPC_STATUS_SOLVED;
                info->polished = 1;
                break;
            }
            magmpc_ipm_linearize(w, c, &m); /* the polish used the rows' scratch and weights */
        }
        /* At the cap, or where the Newton system cannot be factored any more (the multipliers of the active rows
           grow without bound as μ → 0, which only the last digits of the iterate notice): the point as it is. */
        if (it >= settings->max_iterations || !magmpc_riccati_factor(w, c, MAGMPC_IPM_REGULARIZATION)) {
            info->status = m.hard_violation <= tol_p ? MAGMPC_STATUS_SOLVED_INACCURATE : MAGMPC_STATUS_MAX_ITERATIONS;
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
        magmpc_riccati_refine(w, c, MAGMPC_IPM_REGULARIZATION, &w->refine.rhs_u[0][0], &w->refine.rhs_x[0][0],
                              &w->refine.keep_u[0][0], &w->refine.keep_x[0][0]);
        alpha = magmpc_min(MAGMPC_R(1.0), MAGMPC_IPM_STEP_FRACTION * magmpc_ipm_row_steps(w, c, 0));
        if (!(alpha > MAGMPC_IPM_MIN_STEP)) { /* no progress left: the point as it is */
            info->status = m.hard_violation <= tol_p ? MAGMPC_STATUS_SOLVED_INACCURATE : MAGMPC_STATUS_MAX_ITERATIONS;
            break;
        }
        magmpc_ipm_update(w, c, alpha);
    }
    /* A point that stopped short, or one the early polish did not improve: polish (again) where it moved since. */
    if (settings->polish && !info->polished && polish_tried != it &&
        (info->status == MAGMPC_STATUS_SOLVED || info->status == MAGMPC_STATUS_SOLVED_INACCURATE) &&
        magmpc_ipm_polish(w, c, settings, &polished)) {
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
