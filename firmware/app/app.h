/*
 * The coil driver's control application, board-independent (C99, static storage, no allocation):
 *   - field tick at 100 Hz (magmpc_app_tick, from the board's timer interrupt): the command in force → the
 *     rolling field's next phase of the current plan → coil currents → HAL; safety checks every tick;
 *   - background (magmpc_app_poll, the main loop): received frames, the rolling field's plan for the tick's
 *     latest command (the mapping's solve for a whole turn, handed to the tick), the MPC replan when due,
 *     telemetry.
 * The tick pre-empts the background, so neither a long solve nor the mapping delays a tick; the tick itself
 * is the controller's step and the plan's phase step.
 *
 * Safety: boots disarmed with zero currents; a pose older than the timeout (default 200 ms) or a fault
 * latches MAGMPC_APP_FAULT_* and ramps the field to zero (the mapping's fault ramp, 100 ms); re-arming
 * clears the latch. Currents are clamped to their limits after every computation and are never NaN.
 *
 * Built with MAGMPC_APP_MPC_HEADER (the header of a generated unicycle solver, "<prefix>.h") and
 * MAGMPC_APP_COILS_HEADER (that of a generated coil mapping): each header's descriptor binds it under the names
 * magmpc_mpc_* / MAGMPC_MPC_* and magmpc_mapping_* / MAGMPC_MAPPING_* (MAGMPC_BIND_MPC, MAGMPC_BIND_COILS).
 */
#ifndef MAGMPC_APP_H
#define MAGMPC_APP_H

#include <stdint.h>

#include "controller.h"
#include "hal.h"
#include "link_frame.h"
#define MAGMPC_BIND_MPC
#include MAGMPC_APP_MPC_HEADER
#define MAGMPC_BIND_COILS
#include MAGMPC_APP_COILS_HEADER

#if MAGMPC_MPC_MODEL != MAGMPC_MODEL_UNICYCLE
#error "the coil driver application runs a unicycle solver (a spec with model: unicycle)"
#endif
#define MAGMPC_APP_N MAGMPC_MPC_N
#define MAGMPC_APP_COILS_N MAGMPC_MAPPING_NUM_COILS
/* The board drives MAGMPC_HAL_COILS amplifiers: a mapping with more coils cannot be flashed on it (its last
   coils would never be driven). C99 has no _Static_assert: an array of negative size stops the build. */
typedef char magmpc_app_mapping_fits_the_hal[(MAGMPC_APP_COILS_N <= MAGMPC_HAL_COILS) ? 1 : -1];
#define MAGMPC_APP_MAX_OBSTACLES MAGMPC_MPC_MAX_OBSTACLES
#define MAGMPC_APP_RING 64         /* reference samples held (the horizon needs N + 1) */
#define MAGMPC_APP_TICK_MS 10u     /* field tick period */

/* Latched faults and conditions (bits): the link's table of them (protocol/magmpc_link.proto, enum Fault), so
   that the board and the vision PC read the same bits. */
#define MAGMPC_APP_FAULT_POSE_TIMEOUT ((uint32_t)magmpc_link_Fault_FAULT_POSE_TIMEOUT) /* latched */
#define MAGMPC_APP_FAULT_COILS ((uint32_t)magmpc_link_Fault_FAULT_COILS)               /* latched */
#define MAGMPC_APP_FAULT_SOLVER ((uint32_t)magmpc_link_Fault_FAULT_SOLVER)             /* latched */
#define MAGMPC_APP_FAULT_DRIVER ((uint32_t)magmpc_link_Fault_FAULT_DRIVER)             /* latched */
#define MAGMPC_APP_FLAG_REFERENCE_END ((uint32_t)magmpc_link_Fault_FLAG_REFERENCE_END) /* a condition, not latched */

/* Rejection kinds (index into rejected_by_kind, as telemetry reports them): the link layer's errors
   (MAGMPC_LINK_ERR_*, at −err − 1), then the application's. */
#define MAGMPC_APP_REJECT_RANGE (MAGMPC_LINK_ERROR_KINDS)         /* a value out of range or not finite */
#define MAGMPC_APP_REJECT_DIRECTION (MAGMPC_LINK_ERROR_KINDS + 1) /* a board-to-host message sent to the board */
#define MAGMPC_APP_REJECT_FUTURE (MAGMPC_LINK_ERROR_KINDS + 2)    /* a pose or obstacles stamped after the board's now */
#define MAGMPC_APP_REJECT_STALE (MAGMPC_LINK_ERROR_KINDS + 3)     /* arming without a pose younger than the timeout */
#define MAGMPC_APP_REJECT_OUTLIER (MAGMPC_LINK_ERROR_KINDS + 4)   /* a pose the controller's gate refused */
#define MAGMPC_APP_REJECT_KINDS (MAGMPC_LINK_ERROR_KINDS + 5)
/* Telemetry carries every kind (magmpc_link.options sizes its array). */
typedef char magmpc_app_reject_kinds_fit_telemetry[(sizeof(((magmpc_link_Telemetry*)0)->rejected_by_kind) ==
                                                    MAGMPC_APP_REJECT_KINDS * sizeof(uint32_t)) ? 1 : -1];

typedef struct magmpc_app_settings {
    uint32_t pose_timeout_ms;     /* default 200 */
    uint32_t replan_period_ms;    /* default 1000 (the paper's 1 Hz); at least 33 */
    uint32_t telemetry_period_ms; /* default 100 */
} magmpc_app_settings;

/* What the tick hands to telemetry (written by the tick inside the sequence lock). */
typedef struct magmpc_app_outputs {
    float currents[MAGMPC_HAL_COILS]; /* last currents handed to the HAL [A] */
    float field[3];
    float frequency, amplitude;       /* of the last tick's rolling field [Hz, T] */
    float command[4];                 /* what the tick asked of the field: x, y [mm], v [mm/s], plane [rad] */
    uint32_t command_tick;            /* the tick count of that command; 0: none */
    uint32_t command_arm_seq;         /* the arming it belongs to */
} magmpc_app_outputs;

typedef struct magmpc_app {
    const magmpc_hal* hal;
    magmpc_controller ctl;            /* the controller (its own hand-offs, controller.h) */
    /* main loop writes */
    magmpc_app_settings settings;
    volatile int armed;
    volatile uint32_t arm_seq;        /* bumped on arming: the tick clears its latched faults */
    uint32_t loop_faults;             /* MAGMPC_APP_FAULT_SOLVER */
    uint32_t flags;
    uint32_t kicked_at_tick;          /* the tick count at the last watchdog kick */
    /* rolling-field plans (main loop): the tick follows slot plan_seq & 1; the loop writes the other slot,
       then publishes it by bumping plan_seq (one 32-bit write: the tick never sees a half-written plan) */
    magmpc_mapping_workspace plan[2];
    uint32_t plan_arm_seq[2];         /* the arming each slot's plan was made for */
    volatile uint32_t plan_seq;
    uint32_t planned_tick;            /* command_tick of the last plan made */
    /* tick writes */
    volatile uint32_t tick_faults;    /* MAGMPC_APP_FAULT_POSE_TIMEOUT, MAGMPC_APP_FAULT_COILS */
    uint32_t tick_arm_seq;
    uint32_t adopted_plan_seq;        /* the plan the tick follows (plan_seq when adopted) */
    int tick_has_plan;                /* a plan of this arming has been adopted */
    volatile uint32_t ticks;
    uint32_t missed_ticks, last_tick_count; /* late ticks, by the HAL's independent counter */
    uint32_t tick_instructions, tick_instructions_max; /* the tick's own cost, by the HAL's counter */
    volatile uint32_t outputs_seq;    /* odd while the tick writes `outputs` */
    magmpc_app_outputs outputs;
    /* reference ring (main loop): sample index first_index + i at ring[(head + i) % RING] */
    float ring[MAGMPC_APP_RING][3];
    uint32_t ring_head, ring_count, ring_first_index;
    uint32_t reference_start_ms;      /* board time of reference index 0 */
    int have_reference;
    /* the obstacles as last received (main loop), at obstacles_stamp_ms, in the solver's slot layout
       (MAGMPC_UNICYCLE_OBSTACLE_*); each replan moves them to its own instant */
    float obstacles[MAGMPC_APP_MAX_OBSTACLES > 0 ? MAGMPC_APP_MAX_OBSTACLES : 1][MAGMPC_UNICYCLE_OBSTACLE_FIELDS];
    int num_obstacles;
    uint32_t obstacles_stamp_ms;
    /* solver (main loop) and mapping (tick) */
    magmpc_mpc_workspace mpc;
    magmpc_mpc_info info;
    magmpc_mapping_workspace coils;
    uint32_t solve_instructions, solve_instructions_max, replans, next_telemetry_ms;
    float replan_state[3];            /* the last replan's state and its time since the reference start */
    uint32_t replan_reference_ms;
    /* link (main loop) */
    magmpc_link_rx rx;
    magmpc_link_Frame frame;          /* scratch for a received or sent frame */
    uint8_t tx[MAGMPC_LINK_MAX_WIRE];
    uint32_t tx_seq, last_seq;
    uint32_t accepted_frames, rejected_frames;
    uint32_t rejected_by_kind[MAGMPC_APP_REJECT_KINDS]; /* link errors, then the application's kinds */
} magmpc_app;


void magmpc_app_default_settings(magmpc_app_settings* settings);

/* Boots: disarmed, zero currents (written to the HAL), no reference, no pose; sends the ready frame. */
void magmpc_app_init(magmpc_app* app, const magmpc_hal* hal);

/* The 100 Hz field tick (timer interrupt). */
void magmpc_app_tick(magmpc_app* app);

/* The background: drains received bytes, replans when due, sends telemetry, kicks the watchdog. */
void magmpc_app_poll(magmpc_app* app);

/* Feeds one received byte (magmpc_app_poll calls it for the HAL's bytes; tests may call it directly). */
void magmpc_app_receive(magmpc_app* app, uint8_t byte);

/* The latched faults and conditions (the bits above), as telemetry reports them. */
uint32_t magmpc_app_faults(const magmpc_app* app);

/* A consistent copy of the tick's outputs (retries while a tick writes them). */
void magmpc_app_read_outputs(const magmpc_app* app, magmpc_app_outputs* out);

/* The tick's last step: every value finite and within its coil's limit, whatever the mapping returned (the
   tick calls it; exposed so that tests can hand it out-of-range values). */
void magmpc_app_output(magmpc_app* app, const float currents[MAGMPC_HAL_COILS]);

#endif /* MAGMPC_APP_H */
