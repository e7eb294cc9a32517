#include "app.h"

#include <math.h>
#include <string.h>

#define APP_SAMPLE_MS ((uint32_t)(MAGMPC_MPC_SAMPLE_TIME * 1000.0 + 0.5))
#define APP_TICK_S (0.001f * (float)MAGMPC_APP_TICK_MS)
#define APP_MAX_BYTES_PER_POLL 1024 /* bounds the time one poll spends on received bytes */
#define APP_POSITION_LIMIT 1e4f     /* mm: anything beyond is not a pose of this robot */
#define APP_ANGLE_LIMIT 1e3f        /* rad */

typedef magmpc_mpc_real mpc_real;
typedef magmpc_mapping_real coil_real;

static int app_finite(float x) { return x == x && x <= 3.4e38f && x >= -3.4e38f; }

static int app_in_range(float x, float limit) { return app_finite(x) && x <= limit && x >= -limit; }

static void app_send(magmpc_app* app) {
    size_t n;
    app->frame.seq = app->tx_seq++;
    n = magmpc_link_encode(&app->frame, app->tx, sizeof app->tx);
    if (n > 0) app->hal->serial_write(app->hal->context, app->tx, n);
}

void magmpc_app_default_settings(magmpc_app_settings* settings) {
    settings->pose_timeout_ms = 200u;
    settings->replan_period_ms = 1000u;
    settings->telemetry_period_ms = 100u;
}

static void app_controller_settings(const magmpc_app* app, magmpc_controller_settings* s) {
    magmpc_controller_default_settings(s, (float)MAGMPC_MPC_SAMPLE_TIME);
    s->replan_period_ms = app->settings.replan_period_ms;
}

void magmpc_app_init(magmpc_app* app, const magmpc_hal* hal) {
    static const char banner[] = "magmpc coil driver";
    magmpc_controller_settings cs;
    memset(app, 0, sizeof *app);
    app->hal = hal;
    magmpc_app_default_settings(&app->settings);
    app_controller_settings(app, &cs);
    magmpc_controller_init(&app->ctl, &cs);
    magmpc_mpc_init(&app->mpc, 0);
    magmpc_mapping_init(&app->coils);
    magmpc_mapping_init(&app->plan[0]);
    magmpc_mapping_init(&app->plan[1]);
    magmpc_link_rx_init(&app->rx);
    hal->set_currents(hal->context, app->outputs.currents);
    app->last_tick_count = hal->counter(hal->context);
    app->frame.which_payload = magmpc_link_Frame_ready_tag;
    app->frame.payload.ready.protocol = MAGMPC_LINK_VERSION;
    memcpy(app->frame.payload.ready.firmware, banner, sizeof banner);
    app_send(app);
}

uint32_t magmpc_app_faults(const magmpc_app* app) { return app->tick_faults | app->loop_faults | app->flags; }

void magmpc_app_read_outputs(const magmpc_app* app, magmpc_app_outputs* out) {
    uint32_t seq;
    do {
        seq = app->outputs_seq;
        *out = app->outputs;
    } while ((seq & 1u) || seq != app->outputs_seq); /* a tick came in between: read again */
}

/* Currents to the HAL: every value finite and within its coil's limit, whatever computed it. */
void magmpc_app_output(magmpc_app* app, const float currents[MAGMPC_HAL_COILS]) {
    int e;
    for (e = 0; e < MAGMPC_HAL_COILS; ++e) {
        const float limit = e < MAGMPC_APP_COILS_N ? (float)magmpc_mapping_current_max(e) : 0.0f;
        float c = e < MAGMPC_APP_COILS_N ? currents[e] : 0.0f;
        if (!app_finite(c)) c = 0.0f;
        app->outputs.currents[e] = c > limit ? limit : (c < -limit ? -limit : c);
    }
    app->hal->set_currents(app->hal->context, app->outputs.currents);
}

/* No rolling field this tick: the currents ramp toward zero, nothing is reported as made. */
static void app_field_off(magmpc_app* app, coil_real I[MAGMPC_APP_COILS_N]) {
    magmpc_mapping_ramp_down(&app->coils, I);
    app->outputs.field[0] = app->outputs.field[1] = app->outputs.field[2] = 0.0f;
    app->outputs.frequency = app->outputs.amplitude = 0.0f;
}

void magmpc_app_tick(magmpc_app* app) {
    const uint32_t now = app->hal->millis(app->hal->context);
    const uint32_t count = app->hal->counter(app->hal->context);
    const uint32_t period = app->hal->counter_hz / (1000u / MAGMPC_APP_TICK_MS);
    const uint32_t gap = count - app->last_tick_count;
    const uint32_t arm_seq = app->arm_seq;
    coil_real I[MAGMPC_APP_COILS_N];
    float out[MAGMPC_HAL_COILS] = {0};
    int e;
    ++app->outputs_seq; /* odd: writing */
    ++app->ticks;
    /* ticks skipped, by the HAL's counter rather than the tick's own clock (rounded to whole periods) */
    if (app->ticks > 1 && gap > period + period / 2u) app->missed_ticks += (gap + period / 2u) / period - 1u;
    app->last_tick_count = count;
    if (arm_seq != app->tick_arm_seq) { /* armed again: the latch is cleared, a plan of this arming awaited */
        app->tick_arm_seq = arm_seq;
        app->tick_faults = 0;
        app->tick_has_plan = 0;
    }
    if (app->armed && magmpc_controller_pose_age(&app->ctl, now) > app->settings.pose_timeout_ms)
        app->tick_faults |= MAGMPC_APP_FAULT_POSE_TIMEOUT;
    if (app->hal->coil_fault && app->hal->coil_fault(app->hal->context)) app->tick_faults |= MAGMPC_APP_FAULT_DRIVER;
    {
        const uint32_t seq = app->plan_seq;
        if (seq != app->adopted_plan_seq && app->plan_arm_seq[seq & 1u] == arm_seq) { /* a new plan: follow it */
            magmpc_mapping_roll_adopt(&app->coils, &app->plan[seq & 1u]);
            app->adopted_plan_seq = seq;
            app->tick_has_plan = 1;
        }
    }
    if (!app->armed || magmpc_app_faults(app) & 0x0Fu) {
        app_field_off(app, I);
        app->outputs.command_tick = 0;
    } else {
        const magmpc_controller_field f = magmpc_controller_tick(&app->ctl, APP_TICK_S);
        app->outputs.command[0] = f.x;
        app->outputs.command[1] = f.y;
        app->outputs.command[2] = f.v;
        app->outputs.command[3] = f.plane;
        app->outputs.command_tick = app->ticks;
        app->outputs.command_arm_seq = arm_seq;
        if (!app->tick_has_plan) { /* just armed: the loop plans this command, the field waits a tick */
            app_field_off(app, I);
        } else {
            magmpc_mapping_roll_info info;
            const int status = magmpc_mapping_roll_tick(&app->coils, I, &info);
            if (status != MAGMPC_COILS_OK && status != MAGMPC_COILS_SATURATED) app->tick_faults |= MAGMPC_APP_FAULT_COILS;
            app->outputs.field[0] = (float)info.field[0];
            app->outputs.field[1] = (float)info.field[1];
            app->outputs.field[2] = (float)info.field[2];
            app->outputs.frequency = (float)info.frequency;
            app->outputs.amplitude = (float)info.amplitude;
        }
    }
    /* a faulted amplifier is not ramped: every coil is released at once */
    if (!(app->tick_faults & MAGMPC_APP_FAULT_DRIVER))
        for (e = 0; e < MAGMPC_APP_COILS_N; ++e) out[e] = (float)I[e];
    magmpc_app_output(app, out);
    ++app->outputs_seq; /* even: done */
    app->tick_instructions = app->hal->counter(app->hal->context) - count;
    if (app->tick_instructions > app->tick_instructions_max) app->tick_instructions_max = app->tick_instructions;
}

/* Reference at time t_ms after the start, interpolated between samples; 0 when the ring does not hold it. */
static int app_reference_at(const magmpc_app* app, uint32_t t_ms, mpc_real out[3]) {
    const uint32_t k = t_ms / APP_SAMPLE_MS;
    const float w = (float)(t_ms - k * APP_SAMPLE_MS) / (float)APP_SAMPLE_MS;
    uint32_t i, a, b;
    int c;
    if (k < app->ring_first_index || k + 1u >= app->ring_first_index + app->ring_count) return 0;
    i = k - app->ring_first_index;
    a = (app->ring_head + i) % MAGMPC_APP_RING;
    b = (app->ring_head + i + 1u) % MAGMPC_APP_RING;
    for (c = 0; c < 3; ++c) out[c] = (mpc_real)(app->ring[a][c] + w * (app->ring[b][c] - app->ring[a][c]));
    return 1;
}

/* The obstacles moved from their stamp to the replan's instant, for the solver. */
static int app_set_obstacles(magmpc_app* app, uint32_t now) {
    mpc_real cx[MAGMPC_APP_MAX_OBSTACLES + 1], cy[MAGMPC_APP_MAX_OBSTACLES + 1], r[MAGMPC_APP_MAX_OBSTACLES + 1];
    mpc_real vx[MAGMPC_APP_MAX_OBSTACLES + 1], vy[MAGMPC_APP_MAX_OBSTACLES + 1], growth[MAGMPC_APP_MAX_OBSTACLES + 1];
    const float age = 1e-3f * (float)(now - app->obstacles_stamp_ms);
    int j;
    for (j = 0; j < app->num_obstacles; ++j) {
        const float* o = app->obstacles[j];
        cx[j] = (mpc_real)(o[MAGMPC_UNICYCLE_OBSTACLE_X] + o[MAGMPC_UNICYCLE_OBSTACLE_VX] * age);
        cy[j] = (mpc_real)(o[MAGMPC_UNICYCLE_OBSTACLE_Y] + o[MAGMPC_UNICYCLE_OBSTACLE_VY] * age);
        r[j] = (mpc_real)o[MAGMPC_UNICYCLE_OBSTACLE_RADIUS];
        vx[j] = (mpc_real)o[MAGMPC_UNICYCLE_OBSTACLE_VX];
        vy[j] = (mpc_real)o[MAGMPC_UNICYCLE_OBSTACLE_VY];
        growth[j] = (mpc_real)o[MAGMPC_UNICYCLE_OBSTACLE_GROWTH];
    }
    return magmpc_mpc_set_moving_obstacles(&app->mpc, app->num_obstacles, cx, cy, r, vx, vy, growth) == MAGMPC_OK;
}

static void app_replan(magmpc_app* app, uint32_t now) {
    mpc_real x[MAGMPC_APP_N + 1], y[MAGMPC_APP_N + 1], th[MAGMPC_APP_N + 1], u[2], r[3], state[3], in_force[2];
    float s[3];
    uint32_t t0;
    int k, solved;
    for (k = 0; k <= MAGMPC_APP_N; ++k) {
        if (!app_reference_at(app, now - app->reference_start_ms + (uint32_t)k * APP_SAMPLE_MS, r)) {
            app->flags |= MAGMPC_APP_FLAG_REFERENCE_END; /* run out: stop where we are, field held */
            magmpc_controller_stop(&app->ctl, now);
            return;
        }
        x[k] = r[0];
        y[k] = r[1];
        th[k] = r[2];
    }
    app->flags &= ~MAGMPC_APP_FLAG_REFERENCE_END;
    {
        const magmpc_controller_command c = magmpc_controller_get_command(&app->ctl);
        in_force[0] = (mpc_real)c.v;
        in_force[1] = (mpc_real)c.omega;
    }
    magmpc_controller_begin_replan(&app->ctl, now, (float)th[0], s);
    for (k = 0; k < 3; ++k) {
        state[k] = (mpc_real)s[k];
        app->replan_state[k] = s[k];
    }
    app->replan_reference_ms = now - app->reference_start_ms;
    t0 = app->hal->counter(app->hal->context);
    solved = app_set_obstacles(app, now) && magmpc_mpc_set_reference(&app->mpc, x, y, th) == MAGMPC_OK &&
             magmpc_mpc_set_previous_input(&app->mpc, in_force) == MAGMPC_OK &&
             magmpc_mpc_solve(&app->mpc, state, &app->info) == MAGMPC_OK;
    if (!solved) app->loop_faults |= MAGMPC_APP_FAULT_SOLVER;
    magmpc_mpc_get_command(&app->mpc, u);
    app->solve_instructions = app->hal->counter(app->hal->context) - t0;
    if (app->solve_instructions > app->solve_instructions_max) app->solve_instructions_max = app->solve_instructions;
    ++app->replans;
    /* get_command is the stop command unless the status says the command may move the robot */
    magmpc_controller_end_replan(&app->ctl, solved, (float)u[0], (float)u[1]);
}

static void app_send_telemetry(magmpc_app* app, uint32_t now) {
    magmpc_link_Telemetry* t = &app->frame.payload.telemetry;
    magmpc_app_outputs o;
    const magmpc_controller_command u = magmpc_controller_get_command(&app->ctl);
    int e;
    magmpc_app_read_outputs(app, &o);
    memset(&app->frame, 0, sizeof app->frame);
    app->frame.which_payload = magmpc_link_Frame_telemetry_tag;
    t->time_ms = now;
    t->armed = app->armed != 0;
    t->faults = magmpc_app_faults(app);
    t->currents_count = MAGMPC_HAL_COILS;
    for (e = 0; e < MAGMPC_HAL_COILS; ++e) t->currents[e] = o.currents[e];
    t->field_count = 3;
    for (e = 0; e < 3; ++e) t->field[e] = o.field[e];
    t->mpc_status = app->info.status;
    t->iterations = app->info.iterations;
    t->primal_residual = (float)app->info.primal_residual;
    t->solve_instructions = app->solve_instructions;
    t->rejected_frames = app->rejected_frames;
    t->has_accepted_frames = 1;
    t->accepted_frames = app->accepted_frames;
    t->rejected_by_kind_count = MAGMPC_APP_REJECT_KINDS;
    for (e = 0; e < MAGMPC_APP_REJECT_KINDS; ++e) t->rejected_by_kind[e] = app->rejected_by_kind[e];
    t->reference_available = app->ring_count;
    t->has_reference_next = 1;
    t->reference_next = app->ring_first_index + app->ring_count;
    t->v = u.v;
    t->omega = u.omega;
    t->replans = app->replans;
    t->missed_ticks = app->missed_ticks;
    t->last_seq = app->last_seq;
    t->replan_state_count = 3;
    for (e = 0; e < 3; ++e) t->replan_state[e] = app->replan_state[e];
    t->replan_reference_ms = app->replan_reference_ms;
    t->reference_start_ms = app->reference_start_ms;
    t->frequency = o.frequency;
    t->amplitude = o.amplitude;
    t->slip_scale = magmpc_controller_slip_scale(&app->ctl);
    t->has_tick_instructions_max = t->has_solve_instructions_max = true;
    t->tick_instructions_max = app->tick_instructions_max;
    t->solve_instructions_max = app->solve_instructions_max;
    app_send(app);
}

static int app_take_reference(magmpc_app* app, const magmpc_link_ReferenceSegment* seg, uint32_t now) {
    pb_size_t i;
    for (i = 0; i < seg->samples_count; ++i)
        if (!app_in_range(seg->samples[i].x, APP_POSITION_LIMIT) || !app_in_range(seg->samples[i].y, APP_POSITION_LIMIT) ||
            !app_in_range(seg->samples[i].theta, APP_ANGLE_LIMIT))
            return 0;
    if (seg->has_restart && seg->restart) {
        if (seg->first_index != 0) return 0;
        app->ring_head = app->ring_count = app->ring_first_index = 0;
        app->reference_start_ms = now;
        app->have_reference = 1;
    } else if (!app->have_reference || seg->first_index < app->ring_first_index ||
               seg->first_index > app->ring_first_index + app->ring_count) {
        return 0; /* segments continue the reference without a gap, or replace its samples from first_index on */
    } else {
        app->ring_count = seg->first_index - app->ring_first_index; /* a replanned tail: the old one goes */
    }
    for (i = 0; i < seg->samples_count; ++i) {
        uint32_t slot;
        if (app->ring_count == MAGMPC_APP_RING) { /* full: the oldest sample goes */
            app->ring_head = (app->ring_head + 1u) % MAGMPC_APP_RING;
            ++app->ring_first_index;
            --app->ring_count;
        }
        slot = (app->ring_head + app->ring_count) % MAGMPC_APP_RING;
        app->ring[slot][0] = seg->samples[i].x;
        app->ring[slot][1] = seg->samples[i].y;
        app->ring[slot][2] = seg->samples[i].theta;
        ++app->ring_count;
    }
    return 1;
}

/* Kept as received; a stamp in the board's future refused (kind FUTURE), as a pose's. */
static int app_take_obstacles(magmpc_app* app, const magmpc_link_Obstacles* o, uint32_t now, int* kind) {
    pb_size_t j;
    if (o->obstacles_count > MAGMPC_APP_MAX_OBSTACLES) return 0;
    for (j = 0; j < o->obstacles_count; ++j) {
        const magmpc_link_Obstacle* d = &o->obstacles[j];
        if (!app_in_range(d->x, APP_POSITION_LIMIT) || !app_in_range(d->y, APP_POSITION_LIMIT) ||
            !app_in_range(d->radius, APP_POSITION_LIMIT) || d->radius < 0.0f ||
            (d->has_vx && !app_in_range(d->vx, APP_POSITION_LIMIT)) || (d->has_vy && !app_in_range(d->vy, APP_POSITION_LIMIT)) ||
            (d->has_growth && (!app_in_range(d->growth, APP_POSITION_LIMIT) || d->growth < 0.0f)))
            return 0;
    }
    if (o->has_stamp_ms && (int32_t)(o->stamp_ms - now) > 0) {
        *kind = MAGMPC_APP_REJECT_FUTURE;
        return 0;
    }
    for (j = 0; j < o->obstacles_count; ++j) {
        const magmpc_link_Obstacle* d = &o->obstacles[j];
        float* slot = app->obstacles[j];
        slot[MAGMPC_UNICYCLE_OBSTACLE_X] = d->x;
        slot[MAGMPC_UNICYCLE_OBSTACLE_Y] = d->y;
        slot[MAGMPC_UNICYCLE_OBSTACLE_RADIUS] = d->radius;
        slot[MAGMPC_UNICYCLE_OBSTACLE_VX] = d->has_vx ? d->vx : 0.0f;
        slot[MAGMPC_UNICYCLE_OBSTACLE_VY] = d->has_vy ? d->vy : 0.0f;
        slot[MAGMPC_UNICYCLE_OBSTACLE_GROWTH] = d->has_growth ? d->growth : 0.0f;
    }
    app->num_obstacles = (int)o->obstacles_count;
    app->obstacles_stamp_ms = o->has_stamp_ms ? o->stamp_ms : now;
    return 1;
}

static int app_take_params(magmpc_app* app, const magmpc_link_Params* p) {
    magmpc_app_settings s = app->settings;
    if (p->has_pose_timeout_ms) s.pose_timeout_ms = p->pose_timeout_ms;
    if (p->has_replan_period_ms) s.replan_period_ms = p->replan_period_ms;
    if (p->has_telemetry_period_ms) s.telemetry_period_ms = p->telemetry_period_ms;
    if (s.pose_timeout_ms < 20u || s.pose_timeout_ms > 5000u || s.replan_period_ms < 33u || s.replan_period_ms > 10000u ||
        s.telemetry_period_ms < 10u || s.telemetry_period_ms > 10000u)
        return 0;
    app->settings = s;
    app->ctl.settings.replan_period_ms = s.replan_period_ms;
    return 1;
}

/* Arming needs a pose younger than the timeout; it clears the latched faults (the tick's at its next run).
   Arming an armed board without a latched fault changes nothing (a host may repeat it). */
static int app_arm(magmpc_app* app, int armed, uint32_t now) {
    if (armed && app->armed && !(magmpc_app_faults(app) & 0x0Fu)) return 1; /* already armed: nothing to do */
    if (armed) {
        if (magmpc_controller_pose_age(&app->ctl, now) > app->settings.pose_timeout_ms) return 0;
        app->loop_faults = 0;
        magmpc_controller_arm(&app->ctl, now);
        ++app->arm_seq;
        MAGMPC_PREEMPT_POINT();
    } else {
        magmpc_controller_stop(&app->ctl, now);
    }
    app->armed = armed;
    return 1;
}

/* Acts on a well-formed frame; 0 and the rejection kind when its content is refused. */
static int app_handle(magmpc_app* app, uint32_t now, int* kind) {
    const magmpc_link_Frame* f = &app->frame;
    *kind = MAGMPC_APP_REJECT_RANGE;
    switch (f->which_payload) {
        case magmpc_link_Frame_pose_tag: {
            const magmpc_link_Pose* p = &f->payload.pose;
            magmpc_controller_pose pose;
            if (!app_in_range(p->x, APP_POSITION_LIMIT) || !app_in_range(p->y, APP_POSITION_LIMIT) ||
                !app_in_range(p->theta, APP_ANGLE_LIMIT))
                return 0;
            pose.x = p->x;
            pose.y = p->y;
            pose.theta = p->theta;
            pose.stamp_ms = p->stamp_ms; /* board time of the exposure: the pose's age, always */
            switch (magmpc_controller_take_pose(&app->ctl, now, &pose)) {
                case MAGMPC_CONTROLLER_OK: return 1;
                case MAGMPC_CONTROLLER_OUTLIER: *kind = MAGMPC_APP_REJECT_OUTLIER; return 0;
                default: *kind = MAGMPC_APP_REJECT_FUTURE; return 0;
            }
        }
        case magmpc_link_Frame_reference_tag: return app_take_reference(app, &f->payload.reference, now);
        case magmpc_link_Frame_obstacles_tag: return app_take_obstacles(app, &f->payload.obstacles, now, kind);
        case magmpc_link_Frame_arm_tag: *kind = MAGMPC_APP_REJECT_STALE; return app_arm(app, f->payload.arm.armed, now);
        case magmpc_link_Frame_params_tag: return app_take_params(app, &f->payload.params);
        default: *kind = MAGMPC_APP_REJECT_DIRECTION; return 0; /* telemetry or ready: board-to-host only */
    }
}

void magmpc_app_receive(magmpc_app* app, uint8_t byte) {
    const magmpc_link_event event = magmpc_link_rx_push(&app->rx, byte, &app->frame);
    int kind = 0;
    if (event == MAGMPC_LINK_PENDING) return;
    if (event == MAGMPC_LINK_FRAME && app_handle(app, app->hal->millis(app->hal->context), &kind)) {
        ++app->accepted_frames;
        app->last_seq = app->frame.seq;
        return;
    }
    if (event != MAGMPC_LINK_FRAME) kind = -(int)event - 1;
    ++app->rejected_frames;
    ++app->rejected_by_kind[kind];
}

/* The rolling field's plan for the tick's latest command, made here (the mapping's whole-turn solve) and handed
   to the tick, which only steps its phase: the tick's cost does not depend on the coil model. */
static void app_plan_field(magmpc_app* app) {
    magmpc_app_outputs o;
    uint32_t slot;
    if (!app->armed) return;
    magmpc_app_read_outputs(app, &o);
    if (o.command_tick == 0 || o.command_tick == app->planned_tick || o.command_arm_seq != app->arm_seq) return;
    slot = (app->plan_seq + 1u) & 1u; /* the slot the tick does not follow */
    {
        const coil_real p[3] = {(coil_real)(1e-3f * o.command[0]), (coil_real)(1e-3f * o.command[1]), 0};
        magmpc_mapping_roll_plan(&app->plan[slot], p, (coil_real)(1e-3f * o.command[2]), (coil_real)o.command[3], 0);
    }
    app->plan_arm_seq[slot] = o.command_arm_seq;
    MAGMPC_PREEMPT_POINT();
    app->plan_seq = app->plan_seq + 1u; /* published */
    app->planned_tick = o.command_tick;
}

void magmpc_app_poll(magmpc_app* app) {
    uint8_t byte;
    uint32_t now, ticks;
    int n = 0;
    while (n++ < APP_MAX_BYTES_PER_POLL && app->hal->serial_read(app->hal->context, &byte)) magmpc_app_receive(app, byte);
    app_plan_field(app);
    now = app->hal->millis(app->hal->context);
    if (app->armed && !(magmpc_app_faults(app) & 0x0Fu) && app->ctl.have_pose && app->have_reference &&
        magmpc_controller_replan_due(&app->ctl, now))
        app_replan(app, now);
    if ((int32_t)(now - app->next_telemetry_ms) >= 0) {
        app->next_telemetry_ms = now + app->settings.telemetry_period_ms;
        app_send_telemetry(app, now);
    }
    /* the main loop is here; the tick has run if its count moved: only then the watchdog gets its kick, so
       a stopped tick (coils frozen at their last set-points) ends in a reset like a stuck loop */
    ticks = app->ticks;
    if (ticks != app->kicked_at_tick) {
        app->kicked_at_tick = ticks;
        app->hal->watchdog_kick(app->hal->context);
    }
}
