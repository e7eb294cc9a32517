/*
 * magmpc runtime: what the entry points of every MPC model share (magmpc/unicycle_api.h, magmpc/linear_api.h).
 * Included by them, after the method's implementation.
 */
#ifndef MAGMPC_MPC_API_H
#define MAGMPC_MPC_API_H

#ifndef MAGMPC_METHOD
#error "magmpc/mpc_api.h: include the method's implementation (magmpc/mpc_ipm_impl.h or mpc_admm_impl.h) first"
#endif

static void magmpc_mpc_api_default_settings(MAGMPC_SETTINGS_T* settings, const MAGMPC_SETTINGS_T* defaults) {
    if (settings) *settings = *defaults;
}

/* The info a solve fills: the caller's, or `local` when the caller passed none; every field 0 and the status
   BAD_INPUT until the solve says otherwise. */
static MAGMPC_INFO_T* magmpc_mpc_api_info(MAGMPC_INFO_T* info, MAGMPC_INFO_T* local) {
    static const MAGMPC_INFO_T cleared; /* every field 0 */
    MAGMPC_INFO_T* out = info ? info : local;
    *out = cleared;
    out->status = MAGMPC_STATUS_BAD_INPUT;
    return out;
}

/* A solve refused before the method runs: the workspace keeps a bad-input outcome (its command is the stop
   command until a solve runs), and a failed build also drops the warm start. Returns `error`. */
static int magmpc_mpc_api_refuse(MAGMPC_WS_T* ws, int error, int drop_warm_start) {
    ws->last_status = MAGMPC_STATUS_BAD_INPUT;
    if (drop_warm_start) ws->iterate.warm = 0;
    return error;
}

#endif /* MAGMPC_MPC_API_H */
