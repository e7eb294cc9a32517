/*
 * The controller around the MPC solver, written once (C99, float, no allocation, no solver dependency): the
 * coil driver application (firmware/app) and the closed-loop simulation (examples/rodbot/sim) both run it, so
 * the simulation measures what is flashed.
 *   - poses: the age from the exposure stamp (board time), always; a stamp from the future is refused; a pose
 *     too far from the last one rolled forward with the command in force is an outlier (a mis-detection of
 *     the tracker) and refused, up to gate_max_rejects in a row and within gate_window_ms of the last accepted
 *     pose — after that the robot really is there;
 *   - replans: when due, the state to plan from is the last pose rolled forward over its age with the command
 *     in force, its heading unwrapped next to the reference's; the slip estimate is corrected from the travel
 *     measured since the previous replan against the commanded one; a failed solve stops the robot;
 *   - the field tick: the field's rotation plane integrates the commanded ω; the speed asked of the field is
 *     the command times the slip scale.
 *
 * Two contexts use it: the main loop (poses, arming, replans) and the tick (an interrupt that pre-empts the
 * main loop on the board). Each field below has one writer; what crosses goes by hand-off:
 *   - pose and command: double buffers; the main loop writes the slot the tick does not read, then publishes
 *     it with one 32-bit index write (the tick cannot interrupt itself, so it never sees a half-written slot);
 *   - arming's field-plane reset: the main loop writes the plane, then bumps a sequence number the tick
 *     compares with the last one it applied;
 *   - commanded travel: a wrapping nanometre counter only the tick adds to; the main loop keeps the value it
 *     saw at the last replan and takes differences (no increment is lost to a reset).
 * MAGMPC_PREEMPT_POINT() marks the places between the main loop's steps where the tick may fire; a host test
 * build defines MAGMPC_PREEMPT_HOOK (a void(void) function) to run the tick there.
 */
#ifndef MAGMPC_CONTROLLER_H
#define MAGMPC_CONTROLLER_H

#include <stdint.h>

#ifdef MAGMPC_PREEMPT_HOOK
void MAGMPC_PREEMPT_HOOK(void);
#define MAGMPC_PREEMPT_POINT() MAGMPC_PREEMPT_HOOK()
#else
#define MAGMPC_PREEMPT_POINT() ((void)0)
#endif

typedef struct magmpc_controller_settings {
    float sample_time_s;      /* the solver's T_s: reference samples are this far apart */
    uint32_t replan_period_ms;
    float slip_min_travel;    /* mm of commanded travel before the slip estimate is corrected */
    float slip_scale_min, slip_scale_max; /* the field is asked for v · scale; scale = η_c / η̂ */
    int estimate_slip;        /* 0: the scale stays 1 */
    int compensate_latency;   /* 0: plan from the pose as measured */
    float gate_position;      /* mm a pose may be off its prediction, plus the distance predicted; 0: no gate */
    float gate_heading;       /* rad the same for the heading, plus the turn predicted */
    uint32_t gate_max_rejects; /* poses refused in a row before one is taken whatever it says */
    uint32_t gate_window_ms;  /* a pose this long or longer after the last accepted one is not judged */
} magmpc_controller_settings;

/* Defaults: replan 1 s, 0.1 mm, scale in [0.5, 3], both corrections on; the gate at 0.05 mm (10 σ of the
   vision's position noise) and 0.35 rad (20 σ of its heading noise), at most 3 in a row, and only against a pose
   less than 100 ms older: with the 50 ms latency the last accepted pose stays younger than the board's 200 ms
   pose timeout, which refusals alone must never reach. */
void magmpc_controller_default_settings(magmpc_controller_settings* s, float sample_time_s);

typedef struct magmpc_controller_pose {
    float x, y, theta;  /* mm, mm, rad */
    uint32_t stamp_ms;  /* board time of the exposure */
} magmpc_controller_pose;

typedef struct magmpc_controller_command {
    float v, omega;     /* mm/s, rad/s */
} magmpc_controller_command;

/* What one tick asks of the field. */
typedef struct magmpc_controller_field {
    float x, y;         /* the robot's position for the coil mapping [mm] */
    float v;            /* speed to ask the rolling field for [mm/s]: command × slip scale */
    float plane;        /* heading of the field's rotation plane [rad] */
} magmpc_controller_field;

typedef struct magmpc_controller {
    magmpc_controller_settings settings;
    /* main loop writes */
    magmpc_controller_pose pose_slot[2];
    volatile uint32_t pose_index;     /* the slot the tick reads */
    volatile int have_pose;
    uint32_t outliers;                /* poses refused by the gate */
    uint32_t outlier_run;             /* in a row, since the last accepted pose */
    magmpc_controller_command command_slot[2];
    volatile uint32_t command_index;
    volatile float slip_scale;
    float arm_plane;
    volatile uint32_t arm_seq;
    float replan_pose[2];
    int have_replan_pose;
    uint32_t travel_at_replan_nm;
    uint32_t next_replan_ms;
    /* tick writes */
    float field_plane;
    uint32_t tick_arm_seq;
    volatile uint32_t travel_nm;      /* commanded travel, wrapping [nm] */
    magmpc_controller_field last_field;
} magmpc_controller;

typedef enum magmpc_controller_status {
    MAGMPC_CONTROLLER_OK = 0,
    MAGMPC_CONTROLLER_FUTURE_STAMP = 1, /* a pose stamped after the board's now: refused */
    MAGMPC_CONTROLLER_OUTLIER = 2       /* a pose the gate refused (counted in outliers) */
} magmpc_controller_status;

void magmpc_controller_init(magmpc_controller* c, const magmpc_controller_settings* settings);

/* Main loop. */
int magmpc_controller_take_pose(magmpc_controller* c, uint32_t now_ms, const magmpc_controller_pose* pose);
/* The last accepted pose (a copy); 0 when there is none. */
int magmpc_controller_get_pose(const magmpc_controller* c, magmpc_controller_pose* out);
/* The pose's age at now [ms]; UINT32_MAX without a pose. */
uint32_t magmpc_controller_pose_age(const magmpc_controller* c, uint32_t now_ms);
/* Arming: the field plane to the measured heading (at the next tick), the command zero, a replan due now. */
void magmpc_controller_arm(magmpc_controller* c, uint32_t now_ms);
/* Stops the robot (command zero), e.g. when the reference runs out; the next replan stays scheduled. */
void magmpc_controller_stop(magmpc_controller* c, uint32_t now_ms);
int magmpc_controller_replan_due(const magmpc_controller* c, uint32_t now_ms);
/* Starts a replan: corrects the slip estimate and gives the state to plan from (x, y, θ unwrapped next to
   theta_ref, the reference's heading at the first stage). */
void magmpc_controller_begin_replan(magmpc_controller* c, uint32_t now_ms, float theta_ref, float state[3]);
/* Ends it: the solver's command when solved (non-finite parts become 0), the stop command when not. */
void magmpc_controller_end_replan(magmpc_controller* c, int solved, float v, float omega);
magmpc_controller_command magmpc_controller_get_command(const magmpc_controller* c);
float magmpc_controller_slip_scale(const magmpc_controller* c);

/* Tick: advances the field plane and the commanded travel over dt_s and says what to ask of the field. */
magmpc_controller_field magmpc_controller_tick(magmpc_controller* c, float dt_s);

#endif /* MAGMPC_CONTROLLER_H */
