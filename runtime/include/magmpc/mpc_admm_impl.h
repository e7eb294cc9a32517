/*
 * magmpc runtime: the MPC QP solver by ADMM — an operator-splitting primal-dual first-order method whose
 * equality-constrained step is a stage-wise Riccati recursion, factored on the board once per solve (and again
 * when ρ adapts). The parts, each in its own header:
 *   magmpc/qp/problem.h, magmpc/qp/riccati.h   the stage-wise QP and its Riccati step (shared by the models)
 *   magmpc/admm/scaling.h                      the on-board diagonal preconditioner
 *   magmpc/admm/iteration.h                    the splitting iteration, warm and cold start
 *   magmpc/admm/residuals.h                    residuals and termination
 *   magmpc/admm/infeasibility.h                the primal infeasibility certificate
 *   magmpc/admm/polish.h                       polishing on the guessed active set
 * and here the solve itself: iterate, check, adapt ρ, polish, certify.
 *
 * Instantiation (only the generated .c includes this file): the defines of magmpc/instance.h (parts QP,
 * SOLVER and ADMM), with MAGMPC_WS_T a struct holding MAGMPC_ADMM_FIELDS of magmpc/mpc_layout.h and
 * MAGMPC_SETTINGS_T / MAGMPC_INFO_T the generated settings and info structs, whose field names the runtime uses. All functions are static: each generated solver gets its
 * own copy, sized at compile time.
 */
#ifndef MAGMPC_MPC_ADMM_IMPL_H
#define MAGMPC_MPC_ADMM_IMPL_H

#define MAGMPC_INSTANCE_PART_SOLVER
#define MAGMPC_INSTANCE_PART_ADMM
#include "magmpc/instance.h"

/* The method's entry points (settings_valid, init, solve) under the name the models' APIs call. */
#define MAGMPC_METHOD(name) magmpc_admm_##name

#include "magmpc/admm/infeasibility.h"
#include "magmpc/admm/polish.h"

/* Adaptive ρ: refactorise only when the suggested ρ differs by more than this factor. */
#define MAGMPC_RHO_ADAPT_FACTOR MAGMPC_R(5.0)
#define MAGMPC_RHO_MIN MAGMPC_R(1e-6)
#define MAGMPC_RHO_MAX MAGMPC_R(1e6)
/* Before convergence, polishing is tried once at MAGMPC_FIRST_POLISH (the generator's solver.polish_after; the
   active set is often right after a few iterations; 0: no such try), then from MAGMPC_EARLY_POLISH_START on, at
   twice the iteration of each rejected try, whenever the residuals are within MAGMPC_EARLY_POLISH_SCALE of the
   tolerance. */
#define MAGMPC_EARLY_POLISH_START 50
#define MAGMPC_EARLY_POLISH_SCALE MAGMPC_R(100.0)
/* A rejected polish tightens the ADMM tolerance tenfold, down to this fraction of the settings' one. */
#define MAGMPC_TIGHTEST_TOLERANCE_SCALE MAGMPC_R(1e-3)

/* The settings in range (ρ, σ > 0, α in (0, 2), tolerances ≥ 0, caps ≥ 1). */
static inline int magmpc_admm_settings_valid(const MAGMPC_SETTINGS_T* s) {
    return s->rho > 0 && s->sigma > 0 && s->alpha > 0 && s->alpha < 2 && s->eps_abs >= 0 && s->eps_rel >= 0 &&
           s->max_iterations > 0 && s->check_every > 0;
}

/* A workspace before its first solve: no previous solution, the settings' ρ. */
MAGMPC_COLD static inline void magmpc_admm_init(MAGMPC_WS_T* w, const MAGMPC_SETTINGS_T* s) {
    w->iterate.rho = s->rho;
    w->iterate.warm = 0;
    magmpc_admm_cold_start(w);
}

/*
 * Solves the QP held in w. settings: rho, sigma, alpha, max_iterations, eps_abs, eps_rel, check_every,
 * warm_start, adaptive_rho, polish. Fills info (status, iterations, residuals, objective, rho, polished). The caller has
 * validated the data (finite, lo ≤ hi).
 */
static int magmpc_admm_solve(MAGMPC_WS_T* w, const magmpc_qp_costs* c, const MAGMPC_SETTINGS_T* settings,
                             MAGMPC_INFO_T* info) {
    const magmpc_real sigma = settings->sigma;
    const int check_every = settings->check_every > 0 ? settings->check_every : 1;
    magmpc_real tolerance_scale = MAGMPC_R(1.0);
    int next_polish = MAGMPC_FIRST_POLISH > 0 ? MAGMPC_FIRST_POLISH : MAGMPC_EARLY_POLISH_START;
    magmpc_real last_scale_p = MAGMPC_R(0.0), last_scale_d = MAGMPC_R(0.0);
    int it;
    info->status = MAGMPC_STATUS_MAX_ITERATIONS;
    info->polished = 0;
    /* A cold start is cold in everything: the adapted ρ of the last solve goes too (warm_start 0 solving the
       same problem twice must do the same work twice). */
    if (settings->warm_start && w->iterate.warm) {
        magmpc_admm_shift(w);
    } else {
        magmpc_admm_cold_start(w);
        w->iterate.rho = settings->rho;
    }
    if (MAGMPC_SOFT_ROWS) magmpc_admm_clear_inert_duals(w); /* (without soft rows the update keeps them 0) */
    magmpc_admm_snapshot_duals(w);
    if (MAGMPC_SCALING_ITERATIONS > 0) magmpc_admm_equilibrate(w, c);
    if (!(w->iterate.rho > MAGMPC_R(0.0))) w->iterate.rho = settings->rho;
    if (!settings->adaptive_rho) w->iterate.rho = settings->rho;
    if (!magmpc_admm_factor(w, c, sigma, 1)) {
        info->status = MAGMPC_STATUS_NUMERICAL_ERROR;
        w->iterate.warm = 0;
        return info->status;
    }
    for (it = 1; it <= settings->max_iterations; ++it) {
        /* A termination check, or only an early polishing try (that one leaves the tolerance schedule alone). */
        const int check = it % check_every == 0 || it == settings->max_iterations;
        const int polish_try = settings->polish && it == next_polish;
        magmpc_real scale_p, scale_d, scaled_ratio = MAGMPC_R(1.0);
        magmpc_admm_step(w, sigma);
        magmpc_admm_update(w, c, settings->alpha);
        if (!check && !polish_try) continue;
        magmpc_admm_residuals(w, c, info, &scale_p, &scale_d);
        if (MAGMPC_SCALING_ITERATIONS > 0 && settings->adaptive_rho)
            scaled_ratio = magmpc_admm_scaled_ratio(w); /* for the ρ rule below, before the scratch is reused */
        last_scale_p = scale_p;
        last_scale_d = scale_d;
        info->iterations = it;
        if (!magmpc_is_finite(info->primal_residual) || !magmpc_is_finite(info->dual_residual)) {
            info->status = MAGMPC_STATUS_NUMERICAL_ERROR;
            break;
        }
        if (check && magmpc_admm_converged(info, settings, tolerance_scale * scale_p, tolerance_scale * scale_d)) {
            /* Converged at the current tolerance: polish; if the active set was not yet right, go on with a
               tighter tolerance (the ADMM iterate is then accurate on its own at the tightest level). */
            info->status = MAGMPC_STATUS_SOLVED;
            if (!settings->polish) break;
            if (magmpc_admm_polish(w, c, settings, info, scale_p, scale_d)) {
                info->polished = 1;
                break;
            }
            if (tolerance_scale <= MAGMPC_TIGHTEST_TOLERANCE_SCALE) break;
            tolerance_scale *= MAGMPC_R(0.1);
            info->status = MAGMPC_STATUS_MAX_ITERATIONS;
            if (!magmpc_admm_factor(w, c, sigma, 1)) {
                info->status = MAGMPC_STATUS_NUMERICAL_ERROR;
                break;
            }
            continue;
        }
        if (settings->polish && ((MAGMPC_FIRST_POLISH > 0 && it == MAGMPC_FIRST_POLISH) ||
                                 (it >= next_polish && magmpc_admm_converged(info, settings, MAGMPC_EARLY_POLISH_SCALE * scale_p,
                                                                             MAGMPC_EARLY_POLISH_SCALE * scale_d)))) {
            /* The active set is often right long before ADMM converges: try it, backing off geometrically. */
            if (magmpc_admm_polish(w, c, settings, info, scale_p, scale_d)) {
                info->polished = 1;
                info->status = MAGMPC_STATUS_SOLVED;
                break;
            }
            next_polish = it < MAGMPC_EARLY_POLISH_START ? MAGMPC_EARLY_POLISH_START : 2 * it;
            if (!magmpc_admm_factor(w, c, sigma, 1)) {
                info->status = MAGMPC_STATUS_NUMERICAL_ERROR;
                break;
            }
        }
        if (!check) continue;
        if (magmpc_admm_primal_infeasible(w, c, &w->scratch.grad.gu[0][0], &w->scratch.grad.gx[0][0])) {
            info->status = MAGMPC_STATUS_PRIMAL_INFEASIBLE;
            break;
        }
        magmpc_admm_snapshot_duals(w);
        if (settings->adaptive_rho && it < settings->max_iterations) {
            const magmpc_real tiny = MAGMPC_R(1e-10);
            const magmpc_real ratio = MAGMPC_SCALING_ITERATIONS > 0
                                          ? scaled_ratio
                                          : (info->primal_residual / magmpc_max(scale_p, tiny)) /
                                                magmpc_max(info->dual_residual / magmpc_max(scale_d, tiny), tiny);
            const magmpc_real suggested = magmpc_clamp(w->iterate.rho * MAGMPC_SQRT(ratio), MAGMPC_RHO_MIN, MAGMPC_RHO_MAX);
            if (suggested > MAGMPC_RHO_ADAPT_FACTOR * w->iterate.rho || suggested * MAGMPC_RHO_ADAPT_FACTOR < w->iterate.rho) {
                /* y stays; the scaled dual y/ρ changes with ρ, as in OSQP. */
                w->iterate.rho = suggested;
                if (!magmpc_admm_factor(w, c, sigma, 1)) {
                    info->status = MAGMPC_STATUS_NUMERICAL_ERROR;
                    break;
                }
            }
        }
    }
    if (info->status == MAGMPC_STATUS_MAX_ITERATIONS && settings->polish &&
        magmpc_admm_polish(w, c, settings, info, last_scale_p, last_scale_d)) {
        info->polished = 1;
        info->status = MAGMPC_STATUS_SOLVED;
    }
    /* The tightened tolerances are only a means to a polish: meeting the settings' own is success — but an
       unpolished point is solved only when it passes as a point of its own (its hard rows met, every multiplier
       right for its row), not by the splitting's bookkeeping. */
    if (info->status == MAGMPC_STATUS_MAX_ITERATIONS && magmpc_admm_converged(info, settings, last_scale_p, last_scale_d))
        info->status = MAGMPC_STATUS_SOLVED;
    if (info->status == MAGMPC_STATUS_SOLVED && !info->polished &&
        !magmpc_admm_point_ok(w, c, settings->eps_abs + settings->eps_rel * last_scale_p))
        info->status = MAGMPC_STATUS_MAX_ITERATIONS;
    /* At the cap, the command is usable only from a point that meets the hard rows. */
    if (info->status == MAGMPC_STATUS_MAX_ITERATIONS &&
        magmpc_admm_hard_violation(w, c) <= settings->eps_abs + settings->eps_rel * last_scale_p)
        info->status = MAGMPC_STATUS_SOLVED_INACCURATE;
    info->rho = w->iterate.rho;
    w->iterate.warm = info->status == MAGMPC_STATUS_SOLVED || info->status == MAGMPC_STATUS_SOLVED_INACCURATE;
    return info->status;
}

#endif /* MAGMPC_MPC_ADMM_IMPL_H */
