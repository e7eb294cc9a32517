/*
 * magmpc runtime: the RodBot's unicycle model and its MPC problem on the board.
 *
 * From N+1 reference samples (x_r, y_r, θ_r) it computes the reference inputs (paper eqs. 4–5),
 *   v_r,k = ‖p_r,k+1 − p_r,k‖ / T,   ω_r,k = wrap(θ_r,k+1 − θ_r,k) / T,
 * the exact discretisation of the linearisation about the reference (paper eq. 3), and the stage-wise
 * constraint rows of magmpc/mpc_admm.h in deviation form:
 *   input rows  (per stage):  v box, ω box, and optionally the turning pair ±ω − κ v ≤ 0 (no turning on the
 *                              spot), each row scaled to unit norm;
 *   state rows  (per stage):  workspace box on x and y, one half-space per obstacle slot (paper eqs. 7–9),
 *                              the terminal box on the last stage, then the terminal ellipsoid's rows
 *                              (MAGMPC_ELLIPSOID_COUNT of them, non-zero on the last stage only).
 *
 * The algorithm is in magmpc/unicycle_impl.h, instantiated by the generated .c after magmpc/mpc_admm_impl.h, with MAGMPC_UNICYCLE_TURNING (0/1),
 * MAGMPC_UNICYCLE_WORKSPACE (0/1), MAGMPC_MAX_OBSTACLES (≥ 0) and MAGMPC_UNICYCLE_TERMINAL_BOX (0/1)
 * defined, with MAGMPC_NX = 3, MAGMPC_NU = 2 and MAGMPC_NCU, MAGMPC_NCX as MAGMPC_UNICYCLE_NCU/NCX give.
 */
#ifndef MAGMPC_UNICYCLE_H
#define MAGMPC_UNICYCLE_H

/* Row counts of the layout above (a stage needs at least one row of each kind: C99 has no empty arrays). */
#define MAGMPC_UNICYCLE_NCU(turning) (2 + 2 * (turning))
#define MAGMPC_UNICYCLE_NCX_RAW(workspace, obstacles, terminal, ellipsoid) \
    (2 * (workspace) + (obstacles) + 3 * (terminal) + (ellipsoid))
#define MAGMPC_UNICYCLE_NCX(workspace, obstacles, terminal, ellipsoid)              \
    (MAGMPC_UNICYCLE_NCX_RAW(workspace, obstacles, terminal, ellipsoid) > 0          \
         ? MAGMPC_UNICYCLE_NCX_RAW(workspace, obstacles, terminal, ellipsoid) : 1)

/* The reference, the obstacles and what the solve derived from them, as a workspace field list. */
#define MAGMPC_UNICYCLE_FIELDS(real, N, MAX_OBSTACLES)                                                     \
    real reference[(N) + 1][3];  /* x_r [length], y_r [length], θ_r [rad] */                            \
    real u_ref[N][2];            /* v_r [length/s], ω_r [rad/s] derived from the reference */            \
    real obstacles[(MAX_OBSTACLES) > 0 ? (MAX_OBSTACLES) : 1][3]; /* centre x, y, radius [length] */      \
    int num_obstacles;                                                                                     \
    int has_reference;                                                                                     \
    int last_status; /* MAGMPC_STATUS_* of the last solve */

#endif /* MAGMPC_UNICYCLE_H */
