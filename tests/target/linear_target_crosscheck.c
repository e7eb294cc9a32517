/*
 * The linear-model cross-check on the Cortex-M4F: reads instances from the host file "instances.bin" through
 * semihosting, loads each into the generated solver as a user would (set_dynamics for ltv, set_bounds when
 * the instance has run-time bounds, set_reference and set_affine when the solver has them, solve from x0, take
 * the input) and writes the inputs, the status and the
 * instruction count of the solve to "results.bin". The host harness (NAME_crosscheck --qemu, the linear one)
 * writes the instances, runs QEMU and compares.
 *
 * Compiled into every solver's target program with MAGMPC_CC_HEADER (the solver's header, whose descriptor
 * binds it);
 * the program when the generated header's model is ltv or lti.
 */
#include <stdint.h>

#define MAGMPC_BIND_MPC /* the solver under magmpc_mpc_* / MAGMPC_MPC_* (its header's descriptor) */
#include MAGMPC_CC_HEADER


/* The program for a linear solver (the generated header's <PREFIX>_MODEL); empty otherwise. */
#if MAGMPC_MPC_MODEL != MAGMPC_MODEL_UNICYCLE
#include "record_io.h"
#include "timer.h"

#define N MAGMPC_MPC_N
#define NX MAGMPC_MPC_NX
#define NU MAGMPC_MPC_NU
#define FILE_MAGIC 0x4c494e33u /* "LIN3": the records carry the input in force, references, affine terms */

typedef magmpc_mpc_real real;

/* One instance as the host writes it (float32 throughout; a missing bound is ±1e30). */
typedef struct {
    float cold_start; /* 1: init the workspace first (a new sequence) */
    float has_bounds; /* 1: call set_bounds with the bounds below */
    float has_previous_input; /* 1: set_previous_input(u_prev), 0: set_previous_input(NULL) */
    float has_reference; /* 1: set_reference(x_ref, u_ref) (a tracking solver) */
    float has_affine; /* 1: set_affine(c) (an ltv solver with an affine term) */
    float u_prev[NU];
    float x0[NX];
    float A[N][NX][NX]; /* ltv: the stage dynamics (ignored for lti) */
    float B[N][NX][NU];
    float u_lo[N][NU];
    float u_hi[N][NU];
    float x_lo[N][NX];
    float x_hi[N][NX];
    float x_ref[N + 1][NX];
    float u_ref[N][NU];
    float c[N][NX];
} instance_record;

typedef struct {
    float u[N][NU];    /* inputs of the horizon (get_trajectory) */
    float input[NU];   /* get_input */
    int32_t rc;        /* the first failing set_dynamics / set_bounds / solve code, 0 when all were accepted */
    int32_t status;
    int32_t iterations;
    int32_t polished;
    uint32_t solve_instructions; /* set_dynamics + set_bounds + set_reference + set_affine + set_previous_input
                                    + solve + get_input */
} result_record;

static magmpc_mpc_workspace workspace;
static instance_record in;
static result_record out;
static magmpc_mpc_settings settings;

/* The calls of one instance; returns the first failing one's code (0: all accepted). */
static int load_and_solve(magmpc_mpc_info * info) {
    real x0[NX];
    int k, i, rc;
#if MAGMPC_MPC_MODEL == MAGMPC_MODEL_LTV
    static real A[N][NX][NX], B[N][NX][NU];
    int j;
    for (k = 0; k < N; ++k)
        for (i = 0; i < NX; ++i) {
            for (j = 0; j < NX; ++j) A[k][i][j] = (real)in.A[k][i][j];
            for (j = 0; j < NU; ++j) B[k][i][j] = (real)in.B[k][i][j];
        }
    rc = magmpc_mpc_set_dynamics(&workspace, (const real(*)[NX][NX])A, (const real(*)[NX][NU])B);
    if (rc != 0) return rc;
#endif
    if (in.has_bounds != 0.0f) {
        static real ul[N][NU], uh[N][NU], xl[N][NX], xh[N][NX];
        for (k = 0; k < N; ++k) {
            for (i = 0; i < NU; ++i) {
                ul[k][i] = (real)in.u_lo[k][i];
                uh[k][i] = (real)in.u_hi[k][i];
            }
            for (i = 0; i < NX; ++i) {
                xl[k][i] = (real)in.x_lo[k][i];
                xh[k][i] = (real)in.x_hi[k][i];
            }
        }
        /* C99 does not add const to a pointer to array rows implicitly: the casts a C caller writes. */
        rc = magmpc_mpc_set_bounds(&workspace, (const real(*)[NU])ul, (const real(*)[NU])uh, (const real(*)[NX])xl,
                             (const real(*)[NX])xh);
        if (rc != 0) return rc;
    }
#ifdef magmpc_mpc_set_reference
    if (in.has_reference != 0.0f) {
        static real xr[N + 1][NX], ur[N][NU];
        for (k = 0; k <= N; ++k) {
            for (i = 0; i < NX; ++i) xr[k][i] = (real)in.x_ref[k][i];
            for (i = 0; i < NU && k < N; ++i) ur[k][i] = (real)in.u_ref[k][i];
        }
        rc = magmpc_mpc_set_reference(&workspace, (const real(*)[NX])xr, (const real(*)[NU])ur);
        if (rc != 0) return rc;
    }
#endif
#ifdef magmpc_mpc_set_affine
    if (in.has_affine != 0.0f) {
        static real c[N][NX];
        for (k = 0; k < N; ++k)
            for (i = 0; i < NX; ++i) c[k][i] = (real)in.c[k][i];
        rc = magmpc_mpc_set_affine(&workspace, (const real(*)[NX])c);
        if (rc != 0) return rc;
    }
#endif
    {
        real up[NU];
        for (i = 0; i < NU; ++i) up[i] = (real)in.u_prev[i];
        rc = magmpc_mpc_set_previous_input(&workspace, in.has_previous_input != 0.0f ? up : NULL);
        if (rc != 0) return rc;
    }
    for (i = 0; i < NX; ++i) x0[i] = (real)in.x0[i];
    return magmpc_mpc_solve(&workspace, x0, info);
}

static void run_instance(void) {
    real x[N + 1][NX], u[N][NU], input[NU];
    magmpc_mpc_info info;
    uint32_t t0;
    int k, i;
    if (in.cold_start != 0.0f) magmpc_mpc_init(&workspace, &settings);
    info.status = 0;
    info.iterations = 0;
    t0 = timer_now();
    out.rc = load_and_solve(&info);
    magmpc_mpc_get_input(&workspace, input);
    out.solve_instructions = timer_now() - t0;
    magmpc_mpc_get_trajectory(&workspace, x, u);
    for (k = 0; k < N; ++k)
        for (i = 0; i < NU; ++i) out.u[k][i] = (float)u[k][i];
    for (i = 0; i < NU; ++i) out.input[i] = (float)input[i];
    out.status = info.status;
    out.iterations = info.iterations;
#if MAGMPC_MPC_METHOD == MAGMPC_METHOD_ADMM
    out.polished = info.polished;
#else
    out.polished = 0;
#endif
}

int main(void) {
    uint32_t header[5]; /* magic, count, N, NX, NU */
    record_files files;
    int rc;
    timer_start();
    rc = record_open(&files, "linear_target_crosscheck", header, 5, FILE_MAGIC);
    if (rc != 0) return rc;
    if (header[2] != (uint32_t)N || header[3] != (uint32_t)NX || header[4] != (uint32_t)NU)
        return record_fail(&files, ": instances.bin does not match this solver\n", 3);
    magmpc_mpc_default_settings(&settings);
    return record_run(&files, header[1], &in, sizeof in, &out, sizeof out, run_instance);
}

#else
typedef int magmpc_target_linear_unused; /* C99 has no empty translation unit */
#endif
