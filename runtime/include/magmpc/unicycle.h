/*
 * magmpc runtime: the RodBot's unicycle model and its MPC problem on the board.
 *
 * From N+1 reference samples (x_r, y_r, θ_r) it computes the reference inputs (paper eqs. 4–5),
 *   v_r,k = ‖p_r,k+1 − p_r,k‖ / T,   ω_r,k = wrap(θ_r,k+1 − θ_r,k) / T,
 * the exact discretisation of the linearisation about the reference (paper eq. 3), and the stage-wise
 * constraint rows of the stage-wise QP (magmpc/qp/problem.h) in deviation form:
 *   input rows  (per stage):  v box, ω box, and optionally the turning pair ±ω − κ v ≤ 0 (no turning on the
 *                              spot), each row scaled to unit norm;
 *   state rows  (per stage):  workspace box on x and y, one half-space per obstacle slot (paper eqs. 7–9,
 *                              tangent to the boundary at the point nearest the reference sample, or (obstacles_at_prediction)
 *                              nearest the previous solution's position for that instant; a moving obstacle's
 *                              disc where it is predicted at that instant),
 *                              the terminal box on the last stage, then the terminal ellipsoid's rows
 *                              (MAGMPC_ELLIPSOID_COUNT of them, non-zero on the last stage only).
 *
 * Input-rate terms (MAGMPC_RATE = 1; the lifting is magmpc/qp/rate.h's): the QP's state is augmented with the
 * input in force, x'_k = (x̃_k, ũ_{k-1}), and its input is the input's step w_k = ũ_k − ũ_{k-1}:
 *   x'_{k+1} = [A_k B_k; 0 I] x'_k + [B_k; I] w_k,   x'_0 = (x̃_0, u_{-1} − u_r,0),
 * u_{-1} the command in force (set_previous_input). The stage is then still the QP of magmpc/qp/problem.h: the
 * weight on ũ_k becomes a state weight on x'_{k+1} (Q' = diag(Q, R), P' = diag(P, R)), the rate weight S the
 * input weight (R' = S), and the rows on ũ_k state rows of x'_{k+1}:
 *   input rows  (per stage):  the rate box T·Δu_min ≤ Δu_k ≤ T·Δu_max on (Δv, Δω), Δu_k = w_k + Δu_r,k exactly
 *                              (Δu_r,k = u_r,k − u_r,k-1, and Δu_r,0 = 0: w_0 is the first command's step);
 *   state rows  (per stage):  the groups above, then the input rows above (v, ω, turning pair) on ũ_k.
 * The weight S acts on w_k: on the first step Δu_0 itself, on later ones the step relative to the
 * reference's own (a linear cost term would be needed for Δu_k there, and the QP has none).
 *
 * The algorithm is in magmpc/unicycle_impl.h, instantiated by the generated .c after the method's implementation
 * (magmpc/mpc_ipm_impl.h or magmpc/mpc_admm_impl.h) with the defines of magmpc/instance.h: MAGMPC_NX =
 * MAGMPC_UNICYCLE_NX(rate), MAGMPC_NU = 2, and MAGMPC_NCU, MAGMPC_NCX as MAGMPC_UNICYCLE_NCU/NCX give.
 */
#ifndef MAGMPC_UNICYCLE_H
#define MAGMPC_UNICYCLE_H

#include "magmpc/mpc_layout.h"

/* Where the obstacles' half-spaces are linearised (set_obstacle_linearization; the generated
   <PREFIX>_OBSTACLES_AT_* are these). */
#define MAGMPC_UNICYCLE_OBSTACLES_AT_REFERENCE 0
#define MAGMPC_UNICYCLE_OBSTACLES_AT_PREDICTION 1

/* An obstacle slot (set_moving_obstacles): its disc at the instant of the state the next solve is given, and
   how it moves from there. Stage k's half-space (on p_{k+1}, τ = (k+1)·T_s later) is built at the disc
   centre + velocity·τ, radius + growth·τ (the growth: the prediction's uncertainty as margin). */
#define MAGMPC_UNICYCLE_OBSTACLE_X 0
#define MAGMPC_UNICYCLE_OBSTACLE_Y 1
#define MAGMPC_UNICYCLE_OBSTACLE_RADIUS 2
#define MAGMPC_UNICYCLE_OBSTACLE_VX 3
#define MAGMPC_UNICYCLE_OBSTACLE_VY 4
#define MAGMPC_UNICYCLE_OBSTACLE_GROWTH 5
#define MAGMPC_UNICYCLE_OBSTACLE_FIELDS 6

/* The row layout above: the rows on the input v, ω, then the turning pair (input rows, or with rate terms state
   rows from MAGMPC_UNICYCLE_FIRST_INPUT on); state rows by group, each group's first row. */
#define MAGMPC_UNICYCLE_ROW_V 0
#define MAGMPC_UNICYCLE_ROW_OMEGA 1
#define MAGMPC_UNICYCLE_ROW_TURN_LEFT 2  /* ω − κ v ≤ 0 */
#define MAGMPC_UNICYCLE_ROW_TURN_RIGHT 3 /* −ω − κ v ≤ 0 */
#define MAGMPC_UNICYCLE_INPUT_ROWS(turning) (2 + 2 * (turning))
#define MAGMPC_UNICYCLE_NX(rate) (3 + 2 * (rate))
/* With rate terms the input rows are the rate box on (Δv, Δω). */
#define MAGMPC_UNICYCLE_ROW_RATE_V 0
#define MAGMPC_UNICYCLE_ROW_RATE_OMEGA 1
#define MAGMPC_UNICYCLE_NCU(turning, rate) ((rate) ? 2 : MAGMPC_UNICYCLE_INPUT_ROWS(turning))
#define MAGMPC_UNICYCLE_FIRST_WORKSPACE 0 /* x, then y */
#define MAGMPC_UNICYCLE_FIRST_OBSTACLE(workspace) (2 * (workspace))
#define MAGMPC_UNICYCLE_FIRST_TERMINAL(workspace, obstacles) (MAGMPC_UNICYCLE_FIRST_OBSTACLE(workspace) + (obstacles))
#define MAGMPC_UNICYCLE_FIRST_ELLIPSOID(workspace, obstacles, terminal) \
    (MAGMPC_UNICYCLE_FIRST_TERMINAL(workspace, obstacles) + 3 * (terminal))
#define MAGMPC_UNICYCLE_NCX_RAW(workspace, obstacles, terminal, ellipsoid) \
    (MAGMPC_UNICYCLE_FIRST_ELLIPSOID(workspace, obstacles, terminal) + (ellipsoid))
/* A stage needs at least one row of each kind (C99 has no empty arrays): one inert row then. */
#define MAGMPC_UNICYCLE_NCX_MODEL(workspace, obstacles, terminal, ellipsoid)        \
    (MAGMPC_UNICYCLE_NCX_RAW(workspace, obstacles, terminal, ellipsoid) > 0          \
         ? MAGMPC_UNICYCLE_NCX_RAW(workspace, obstacles, terminal, ellipsoid) : 1)
/* With rate terms the rows on ũ_k follow the state rows (the inert row is not needed then). */
#define MAGMPC_UNICYCLE_FIRST_INPUT(workspace, obstacles, terminal, ellipsoid) \
    MAGMPC_UNICYCLE_NCX_RAW(workspace, obstacles, terminal, ellipsoid)
#define MAGMPC_UNICYCLE_NCX(workspace, obstacles, terminal, ellipsoid, turning, rate)                                \
    ((rate) ? MAGMPC_UNICYCLE_NCX_RAW(workspace, obstacles, terminal, ellipsoid) + MAGMPC_UNICYCLE_INPUT_ROWS(turning) \
            : MAGMPC_UNICYCLE_NCX_MODEL(workspace, obstacles, terminal, ellipsoid))

/* The reference, the obstacles and what the solve derived from them, as a field table (see mpc_layout.h). */
#define MAGMPC_UNICYCLE_TABLE(field_, real, N, MAX_OBSTACLES)                                              \
    field_(real, reference, [(N) + 1][3])  /* x_r [length], y_r [length], θ_r [rad] */                     \
    field_(real, u_ref, [N][2])            /* v_r [length/s], ω_r [rad/s] derived from the reference */     \
    field_(real, obstacles, [(MAX_OBSTACLES) > 0 ? (MAX_OBSTACLES) : 1][MAGMPC_UNICYCLE_OBSTACLE_FIELDS]) /* above */ \
    field_(int, num_obstacles, )                                                                           \
    field_(int, has_reference, )                                                                           \
    field_(real, prediction, [N][2])       /* the last solution's positions x_1 … x_N [length] (absolute) */ \
    field_(int, has_prediction, )          /* 1: prediction holds a solved (or inaccurate) solution */        \
    field_(int, obstacles_at_prediction, ) /* 1: half-spaces touch where the prediction is (spec default) */ \
    field_(real, previous_input, [2])      /* u_{-1}, the command in force (v, ω), for the rate terms */     \
    field_(int, has_previous_input, )      /* 0: none set, u_{-1} = u_r,0 */                                  \
    field_(int, last_status, )             /* MAGMPC_STATUS_* of the last solve */

/* Spec constants of the unicycle problem (flash). Lengths in the spec's unit, angles in rad, time in s. */
#define MAGMPC_UNICYCLE_DATA_TABLE(field_, real, ELLIPSOID_ROWS)                                           \
    field_(real, sample_time, )            /* T_s [s] */                                                   \
    field_(real, v_min, ) field_(real, v_max, )         /* forward speed bounds [length/s] */              \
    field_(real, omega_min, ) field_(real, omega_max, ) /* turn-rate bounds [rad/s] */                     \
    field_(real, kappa, )                  /* |ω| ≤ κ v, κ = 1 / minimum turning radius [1/length] */       \
    field_(real, x_min, ) field_(real, x_max, ) field_(real, y_min, ) field_(real, y_max, ) /* workspace */ \
    field_(real, clearance, )              /* robot radius + safety margin [length] */                     \
    field_(int, obstacles_at_prediction, ) /* the spec's linearize_at: 0 reference, 1 prediction */        \
    field_(real, rate_min, [2]) field_(real, rate_max, [2]) /* Δu bounds per second (rate terms only) */   \
    field_(real, terminal, [3])            /* terminal box half-widths on the deviation [length, length, rad] */ \
    field_(real, root_p, [ELLIPSOID_ROWS][3]) /* terminal ellipsoid rows */

#define MAGMPC_UNICYCLE_FIELDS(real, N, MAX_OBSTACLES) MAGMPC_UNICYCLE_TABLE(MAGMPC_DECLARE_FIELD, real, N, MAX_OBSTACLES)

#endif /* MAGMPC_UNICYCLE_H */
