/*
 * magmpc runtime: the unicycle solver's entry points, written once for every instance. A generated .c
 * (templates/unicycle_solver.c.mustache) holds the instance's constants — the costs, the model's data, the
 * default settings — and forwards each function of its header to the one here of the same name, passing them.
 * Included after the method's implementation and magmpc/unicycle_impl.h; returns MAGMPC_OK or MAGMPC_ERROR_*
 * (magmpc/mpc_layout.h), the values of the generated <PREFIX>_OK and <PREFIX>_ERROR_*.
 */
#ifndef MAGMPC_UNICYCLE_API_H
#define MAGMPC_UNICYCLE_API_H

#ifndef MAGMPC_UNICYCLE_IMPL_H
#error "magmpc/unicycle_api.h: include the method's implementation and magmpc/unicycle_impl.h first"
#endif

#include "magmpc/mpc_api.h"

static int magmpc_unicycle_api_init(MAGMPC_WS_T* ws, const MAGMPC_SETTINGS_T* settings, const MAGMPC_SETTINGS_T* defaults,
                                    const magmpc_unicycle_data* d) {
    if (!ws) return MAGMPC_ERROR_BAD_INPUT;
    if (settings && !MAGMPC_METHOD(settings_valid)(settings)) return MAGMPC_ERROR_BAD_INPUT;
    ws->settings = settings ? *settings : *defaults;
    ws->num_obstacles = 0;
    ws->has_reference = 0;
    ws->has_prediction = 0;
    ws->obstacles_at_prediction = d->obstacles_at_prediction;
    ws->has_previous_input = 0;
    ws->last_status = MAGMPC_STATUS_NOT_SOLVED;
    MAGMPC_METHOD(init)(ws, &ws->settings);
    return MAGMPC_OK;
}

static int magmpc_unicycle_api_set_reference(MAGMPC_WS_T* ws, const magmpc_real x_ref[MAGMPC_N + 1],
                                             const magmpc_real y_ref[MAGMPC_N + 1], const magmpc_real theta_ref[MAGMPC_N + 1]) {
    int k;
    if (!ws || !x_ref || !y_ref || !theta_ref) return MAGMPC_ERROR_BAD_INPUT;
    for (k = 0; k <= MAGMPC_N; ++k)
        if (!magmpc_is_finite(x_ref[k]) || !magmpc_is_finite(y_ref[k]) || !magmpc_is_finite(theta_ref[k]) ||
            MAGMPC_FABS(theta_ref[k]) > MAGMPC_MAX_ANGLE)
            return MAGMPC_ERROR_BAD_INPUT;
    for (k = 0; k <= MAGMPC_N; ++k) {
        ws->reference[k][0] = x_ref[k];
        ws->reference[k][1] = y_ref[k];
        ws->reference[k][2] = theta_ref[k];
    }
    ws->has_reference = 1;
    return MAGMPC_OK;
}

/* vx, vy, growth may be NULL (the obstacles stand still, their discs keep their size). A growth below zero
   would shrink a disc over the horizon below what was measured: refused. */
static int magmpc_unicycle_api_set_moving_obstacles(MAGMPC_WS_T* ws, int count, const magmpc_real* cx, const magmpc_real* cy,
                                                    const magmpc_real* r, const magmpc_real* vx, const magmpc_real* vy,
                                                    const magmpc_real* growth) {
    int j;
    if (!ws || count < 0 || count > MAGMPC_MAX_OBSTACLES) return MAGMPC_ERROR_BAD_INPUT;
    if (count > 0 && (!cx || !cy || !r || (!vx) != (!vy))) return MAGMPC_ERROR_BAD_INPUT;
    for (j = 0; j < count; ++j)
        if (!magmpc_is_finite(cx[j]) || !magmpc_is_finite(cy[j]) || !magmpc_is_finite(r[j]) || r[j] < 0 ||
            (vx && (!magmpc_is_finite(vx[j]) || !magmpc_is_finite(vy[j]))) ||
            (growth && (!magmpc_is_finite(growth[j]) || growth[j] < 0)))
            return MAGMPC_ERROR_BAD_INPUT;
    for (j = 0; j < count; ++j) {
        magmpc_real* o = ws->obstacles[j];
        o[MAGMPC_UNICYCLE_OBSTACLE_X] = cx[j];
        o[MAGMPC_UNICYCLE_OBSTACLE_Y] = cy[j];
        o[MAGMPC_UNICYCLE_OBSTACLE_RADIUS] = r[j];
        o[MAGMPC_UNICYCLE_OBSTACLE_VX] = vx ? vx[j] : MAGMPC_R(0.0);
        o[MAGMPC_UNICYCLE_OBSTACLE_VY] = vy ? vy[j] : MAGMPC_R(0.0);
        o[MAGMPC_UNICYCLE_OBSTACLE_GROWTH] = growth ? growth[j] : MAGMPC_R(0.0);
    }
    ws->num_obstacles = count;
    return MAGMPC_OK;
}

static int magmpc_unicycle_api_set_obstacles(MAGMPC_WS_T* ws, int count, const magmpc_real* cx, const magmpc_real* cy,
                                             const magmpc_real* r) {
    return magmpc_unicycle_api_set_moving_obstacles(ws, count, cx, cy, r, 0, 0, 0);
}

static int magmpc_unicycle_api_set_obstacle_linearization(MAGMPC_WS_T* ws, int at) {
    if (!ws || (at != MAGMPC_UNICYCLE_OBSTACLES_AT_REFERENCE && at != MAGMPC_UNICYCLE_OBSTACLES_AT_PREDICTION))
        return MAGMPC_ERROR_BAD_INPUT;
    ws->obstacles_at_prediction = at == MAGMPC_UNICYCLE_OBSTACLES_AT_PREDICTION;
    return MAGMPC_OK;
}

static int magmpc_unicycle_api_set_previous_input(MAGMPC_WS_T* ws, const magmpc_real u[2], const magmpc_unicycle_data* d) {
    if (!ws) return MAGMPC_ERROR_BAD_INPUT;
    if (!u) {
        ws->has_previous_input = 0;
        return MAGMPC_OK;
    }
    if (!magmpc_is_finite(u[0]) || !magmpc_is_finite(u[1])) return MAGMPC_ERROR_BAD_INPUT;
    magmpc_unicycle_clamp_input(d, u[0], u[1], ws->previous_input);
    ws->has_previous_input = 1;
    return MAGMPC_OK;
}

static int magmpc_unicycle_api_solve(MAGMPC_WS_T* ws, const magmpc_real state[3], MAGMPC_INFO_T* info,
                                     const magmpc_unicycle_data* d, const magmpc_qp_costs* c) {
    MAGMPC_INFO_T local;
    MAGMPC_INFO_T* out = magmpc_mpc_api_info(info, &local);
    if (!ws || !state) return MAGMPC_ERROR_BAD_INPUT;
    if (!ws->has_reference) return magmpc_mpc_api_refuse(ws, MAGMPC_ERROR_NO_REFERENCE, 0);
    if (!magmpc_unicycle_build(ws, d, c, state)) {
        ws->has_prediction = 0;
        return magmpc_mpc_api_refuse(ws, MAGMPC_ERROR_BAD_INPUT, 1);
    }
    ws->last_status = MAGMPC_METHOD(solve)(ws, c, &ws->settings, out);
    magmpc_unicycle_keep_prediction(ws, ws->last_status);
    return MAGMPC_OK;
}

static int magmpc_unicycle_api_get_command(const MAGMPC_WS_T* ws, magmpc_real u[2], const magmpc_unicycle_data* d) {
    if (!ws || !u) return MAGMPC_ERROR_BAD_INPUT;
    /* No usable iterate (an infeasible problem's iterate heads anywhere, and one stopped at the cap away from
       the hard constraints too): the stop command. */
    if (ws->last_status != MAGMPC_STATUS_SOLVED && ws->last_status != MAGMPC_STATUS_SOLVED_INACCURATE) {
        u[0] = magmpc_clamp(0, d->v_min, d->v_max);
        u[1] = magmpc_clamp(0, d->omega_min, d->omega_max);
        return MAGMPC_OK;
    }
    magmpc_unicycle_command(ws, d, u);
    return MAGMPC_OK;
}

static int magmpc_unicycle_api_get_trajectory(const MAGMPC_WS_T* ws, magmpc_real x[MAGMPC_N + 1][3], magmpc_real u[MAGMPC_N][2]) {
    int k, i;
    if (!ws || !x || !u) return MAGMPC_ERROR_BAD_INPUT;
    for (i = 0; i < 3; ++i) x[0][i] = ws->reference[0][i] + ws->qp.x0[i];
    for (k = 0; k < MAGMPC_N; ++k) {
        for (i = 0; i < 3; ++i) x[k + 1][i] = ws->reference[k + 1][i] + ws->iterate.x[k][i];
        for (i = 0; i < 2; ++i) u[k][i] = ws->u_ref[k][i] + magmpc_rate_input(ws, k, i);
    }
    return MAGMPC_OK;
}

#endif /* MAGMPC_UNICYCLE_API_H */
