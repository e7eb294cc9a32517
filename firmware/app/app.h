/*
 * The coil driver's control application, board-independent (C99, static storage, no allocation):
 *   - field tick at 100 Hz (magmpc_app_tick, from the board's timer interrupt): rolling field for the command
 *     in force → coil currents through the generated mapping → HAL; safety checks every tick;
 *   - background (magmpc_app_poll, the main loop): received frames, the MPC replan when due, telemetry.
 * The tick pre-empts the background, so a long solve never delays a tick.
 *
 * Safety: boots disarmed with zero currents; a pose older than the timeout (default 200 ms) or a fault
 * latches MAGMPC_APP_FAULT_* and ramps the field to zero (the mapping's fault ramp, 100 ms); re-arming
 * clears the latch. Currents are clamped to their limits after every computation and are never NaN.
 *
 * Built with MAGMPC_APP_MPC=<prefix of a generated unicycle solver> and MAGMPC_APP_COILS=<prefix of a
 * generated coil mapping> (with the upper-case forms MAGMPC_APP_MPC_U / MAGMPC_APP_COILS_U and headers
 * MAGMPC_APP_MPC_HEADER / MAGMPC_APP_COILS_HEADER).
 */
#ifndef MAGMPC_APP_H
#define MAGMPC_APP_H

#include <stdint.h>

#include "hal.h"
#include "link_frame.h"
#include MAGMPC_APP_MPC_HEADER
#include MAGMPC_APP_COILS_HEADER

#define MAGMPC_APP_CAT2(a, b) a##b
#define MAGMPC_APP_CAT(a, b) MAGMPC_APP_CAT2(a, b)
#define MAGMPC_APP_M(name) MAGMPC_APP_CAT(MAGMPC_APP_MPC, name)
#define MAGMPC_APP_MU(name) MAGMPC_APP_CAT(MAGMPC_APP_MPC_U, name)
#define MAGMPC_APP_C(name) MAGMPC_APP_CAT(MAGMPC_APP_COILS, name)
#define MAGMPC_APP_CU(name) MAGMPC_APP_CAT(MAGMPC_APP_COILS_U, name)

#define MAGMPC_APP_N MAGMPC_APP_MU(_N)
#define MAGMPC_APP_COILS_N MAGMPC_APP_CU(_NUM_COILS)
#define MAGMPC_APP_MAX_OBSTACLES MAGMPC_APP_MU(_MAX_OBSTACLES)
#define MAGMPC_APP_RING 64         /* reference samples held (the horizon needs N + 1) */
#define MAGMPC_APP_TICK_MS 10u     /* field tick period */

/* Latched faults (bits). */
#define MAGMPC_APP_FAULT_POSE_TIMEOUT 0x01u /* no pose for pose_timeout_ms while armed */
#define MAGMPC_APP_FAULT_COILS 0x02u        /* the coil mapping reported a fault (outside workspace, …) */
#define MAGMPC_APP_FAULT_SOLVER 0x04u       /* the solver returned bad input or a numerical error */
/* Conditions (not latched). */
#define MAGMPC_APP_FLAG_REFERENCE_END 0x10u /* the reference ran out: stopped at its end */
#define MAGMPC_APP_FLAG_NO_POSE 0x20u       /* armed, waiting for the first pose */

typedef struct magmpc_app_settings {
    uint32_t pose_timeout_ms;     /* default 200 */
    uint32_t replan_period_ms;    /* default 1000 (the paper's 1 Hz); at least 33 */
    uint32_t telemetry_period_ms; /* default 100 */
} magmpc_app_settings;

typedef struct magmpc_app {
    const magmpc_hal* hal;
    magmpc_app_settings settings;
    /* state shared with the tick (written by one side only, 32-bit values) */
    volatile int armed;
    volatile uint32_t faults;
    volatile uint32_t flags;
    volatile float v_cmd, omega_cmd;  /* command in force [mm/s, rad/s] */
    volatile float pose[3];           /* last accepted pose [mm, mm, rad] */
    volatile uint32_t pose_ms;        /* board time it arrived */
    volatile int have_pose;
    float field_plane;                /* heading of the field's rotation plane [rad] (tick only) */
    volatile float pose_age_ms;       /* age of the last pose when it arrived (from its stamp) [ms] */
    /* slip estimate: the field is asked for v · slip_scale so that the robot makes v; at each replan the
       measured travel since the previous replan against the commanded travel corrects it */
    float slip_scale;
    volatile float commanded_travel;  /* [mm] since the last replan (tick) */
    float replan_pose[2];
    int have_replan_pose;
    float currents[MAGMPC_HAL_COILS]; /* last currents handed to the HAL [A] */
    float field[3];
    float frequency, amplitude;       /* of the last tick's rolling field [Hz, T] */
    uint32_t ticks, missed_ticks, last_tick_count; /* late ticks, by the HAL's independent counter */
    /* reference ring: sample index first_index + i at ring[(head + i) % RING] */
    float ring[MAGMPC_APP_RING][3];
    uint32_t ring_head, ring_count, ring_first_index;
    uint32_t reference_start_ms;      /* board time of reference index 0 */
    int have_reference;
    float obstacles[MAGMPC_APP_MAX_OBSTACLES > 0 ? MAGMPC_APP_MAX_OBSTACLES : 1][3];
    int num_obstacles;
    /* solver and mapping */
    MAGMPC_APP_M(_workspace) mpc;
    MAGMPC_APP_M(_info) info;
    MAGMPC_APP_C(_workspace) coils;
    uint32_t solve_instructions, replans, next_replan_ms, next_telemetry_ms;
    float replan_state[3];            /* the last replan's state and its time since the reference start */
    uint32_t replan_reference_ms;
    /* link */
    magmpc_link_rx rx;
    magmpc_link_Frame frame;          /* scratch for a received or sent frame */
    uint8_t tx[MAGMPC_LINK_MAX_WIRE];
    uint32_t tx_seq, last_seq;
    uint32_t accepted_frames, rejected_frames;
    uint32_t rejected_by_kind[MAGMPC_LINK_ERROR_KINDS + 2]; /* link errors, then out-of-range values, wrong type */
} magmpc_app;

/* Rejection kinds beyond the link layer's (index into rejected_by_kind). */
#define MAGMPC_APP_REJECT_RANGE (MAGMPC_LINK_ERROR_KINDS)         /* a value out of range or not finite */
#define MAGMPC_APP_REJECT_DIRECTION (MAGMPC_LINK_ERROR_KINDS + 1) /* a board-to-host message sent to the board */

void magmpc_app_default_settings(magmpc_app_settings* settings);

/* Boots: disarmed, zero currents (written to the HAL), no reference, no pose; sends the ready frame. */
void magmpc_app_init(magmpc_app* app, const magmpc_hal* hal);

/* The 100 Hz field tick (timer interrupt). */
void magmpc_app_tick(magmpc_app* app);

/* The background: drains received bytes, replans when due, sends telemetry, kicks the watchdog. */
void magmpc_app_poll(magmpc_app* app);

/* Feeds one received byte (magmpc_app_poll calls it for the HAL's bytes; tests may call it directly). */
void magmpc_app_receive(magmpc_app* app, uint8_t byte);

#endif /* MAGMPC_APP_H */
