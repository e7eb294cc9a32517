/*
 * The cross-check on the Cortex-M4F: reads instances from the host file "instances.bin" through
 * semihosting, runs the generated solver on each as the board would per replan (set the reference, the
 * obstacles and the command in force, solve, take the command), and writes inputs, status and instruction counts to
 * "results.bin". The host harness (NAME_crosscheck --qemu) writes the instances, runs QEMU and compares.
 *
 * Compiled into every solver's target program with MAGMPC_CC_HEADER (the solver's header, whose descriptor
 * binds it);
 * the program when the generated header's model is the unicycle.
 */
#include <stdint.h>

#define MAGMPC_BIND_MPC /* the solver under magmpc_mpc_* / MAGMPC_MPC_* (its header's descriptor) */
#include MAGMPC_CC_HEADER


/* The program for a unicycle solver (the generated header's <PREFIX>_MODEL); empty otherwise. */
#if MAGMPC_MPC_MODEL == MAGMPC_MODEL_UNICYCLE
#include "record_io.h"
#include "timer.h"

#define N MAGMPC_MPC_N
#define MAX_OBS (MAGMPC_MPC_MAX_OBSTACLES > 0 ? MAGMPC_MPC_MAX_OBSTACLES : 1)
#define FILE_MAGIC 0x4d504332u /* "MPC2" */

typedef magmpc_mpc_real real;

/* One instance as the host writes it (float32 throughout, whatever the solver's precision). */
typedef struct {
    float cold_start; /* 1: init the workspace first (a new sequence) */
    float reference[N + 1][3];
    float num_obstacles;
    float obstacles[MAX_OBS][3];
    float state[3];
    float has_previous_input; /* 1: previous_input is the command in force (set_previous_input), 0: none */
    float previous_input[2];
} instance_record;

typedef struct {
    float u[N][2]; /* absolute inputs of the horizon */
    float command[2];
    int32_t status;
    int32_t iterations;
    int32_t polished;
    uint32_t replan_instructions; /* set_reference + set_obstacles + set_previous_input + solve + get_command */
    uint32_t solve_instructions;
} result_record;

static magmpc_mpc_workspace workspace;
static instance_record in;
static result_record out;

/* Settings for a cold start: the spec's, or a fixed iteration count for per-iteration measurements
   (flags bit 0: no polishing and tolerances of 0, so exactly max_iterations iterations run), or another cap
   (the budget's check). */
static magmpc_mpc_settings settings;

static void replan(void) {
    real xr[N + 1], yr[N + 1], tr[N + 1];
    real cx[MAX_OBS], cy[MAX_OBS], r[MAX_OBS];
    real state[3], u[2], previous[2];
    real xs[N + 1][3], us[N][2];
    magmpc_mpc_info info;
    uint32_t t0, t1, t2;
    int k, j;
    const int count = (int)in.num_obstacles;
    for (k = 0; k <= N; ++k) {
        xr[k] = (real)in.reference[k][0];
        yr[k] = (real)in.reference[k][1];
        tr[k] = (real)in.reference[k][2];
    }
    for (j = 0; j < count && j < MAX_OBS; ++j) {
        cx[j] = (real)in.obstacles[j][0];
        cy[j] = (real)in.obstacles[j][1];
        r[j] = (real)in.obstacles[j][2];
    }
    for (k = 0; k < 3; ++k) state[k] = (real)in.state[k];
    previous[0] = (real)in.previous_input[0];
    previous[1] = (real)in.previous_input[1];
    if (in.cold_start != 0.0f) magmpc_mpc_init(&workspace, &settings);
    t0 = timer_now();
    magmpc_mpc_set_reference(&workspace, xr, yr, tr);
    magmpc_mpc_set_obstacles(&workspace, count, cx, cy, r);
    magmpc_mpc_set_previous_input(&workspace, in.has_previous_input != 0.0f ? previous : 0);
    t1 = timer_now();
    magmpc_mpc_solve(&workspace, state, &info);
    t2 = timer_now();
    magmpc_mpc_get_command(&workspace, u);
    out.replan_instructions = timer_now() - t0;
    out.solve_instructions = t2 - t1;
    magmpc_mpc_get_trajectory(&workspace, xs, us);
    for (k = 0; k < N; ++k) {
        out.u[k][0] = (float)us[k][0];
        out.u[k][1] = (float)us[k][1];
    }
    out.command[0] = (float)u[0];
    out.command[1] = (float)u[1];
    out.status = info.status;
    out.iterations = info.iterations;
    out.polished = info.polished;
}

int main(void) {
    uint32_t header[6]; /* magic, count, N, obstacle slots, max_iterations override (0: none), flags */
    record_files files;
    int rc;
    timer_start();
    rc = record_open(&files, "target_crosscheck", header, 6, FILE_MAGIC);
    if (rc != 0) return rc;
    if (header[2] != (uint32_t)N || header[3] != (uint32_t)MAX_OBS)
        return record_fail(&files, ": instances.bin does not match this solver\n", 3);
    magmpc_mpc_default_settings(&settings);
    if (header[4] > 0) settings.max_iterations = (int)header[4];
    if (header[5] & 1u) {
#if MAGMPC_MPC_METHOD == MAGMPC_METHOD_ADMM
        settings.polish = 0;
#else
        settings.eps_mu = 0;
#endif
        settings.eps_abs = 0;
        settings.eps_rel = 0;
    }
    return record_run(&files, header[1], &in, sizeof in, &out, sizeof out, replan);
}

#else
typedef int magmpc_target_unicycle_unused; /* C99 has no empty translation unit */
#endif
