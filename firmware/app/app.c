#include "app.h"

#include <math.h>
#include <string.h>

#define APP_SAMPLE_MS ((uint32_t)(MAGMPC_APP_MU(_SAMPLE_TIME) * 1000.0 + 0.5))
#define APP_TICK_S (0.001f * (float)MAGMPC_APP_TICK_MS)
#define APP_MAX_BYTES_PER_POLL 1024 /* bounds the time one poll spends on received bytes */
#define APP_POSITION_LIMIT 1e4f     /* mm: anything beyond is not a pose of this robot */
#define APP_ANGLE_LIMIT 1e3f        /* rad */
#define APP_MAX_POSE_AGE_MS 500.0f  /* older stamps are not believed: no latency compensation beyond this */
#define APP_SLIP_MIN_TRAVEL 0.1f    /* mm of commanded travel before the slip estimate is updated */
#define APP_SLIP_SCALE_MIN 0.5f
#define APP_SLIP_SCALE_MAX 3.0f

typedef MAGMPC_APP_M(_real) mpc_real;
typedef MAGMPC_APP_C(_real) coil_real;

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

void magmpc_app_init(magmpc_app* app, const magmpc_hal* hal) {
    static const char banner[] = "magmpc coil driver";
    memset(app, 0, sizeof *app);
    app->hal = hal;
    magmpc_app_default_settings(&app->settings);
    MAGMPC_APP_M(_init)(&app->mpc, 0);
    MAGMPC_APP_C(_init)(&app->coils);
    magmpc_link_rx_init(&app->rx);
    app->slip_scale = 1.0f;
    hal->set_currents(hal->context, app->currents);
    app->last_tick_count = hal->counter(hal->context);
    app->frame.which_payload = magmpc_link_Frame_ready_tag;
    app->frame.payload.ready.protocol = MAGMPC_LINK_VERSION;
    memcpy(app->frame.payload.ready.firmware, banner, sizeof banner);
    app_send(app);
}

/* Currents to the HAL: every value finite and within its coil's limit, whatever computed it. */
static void app_output(magmpc_app* app, const coil_real* I) {
    int e;
    for (e = 0; e < MAGMPC_HAL_COILS; ++e) {
        const float limit = e < MAGMPC_APP_COILS_N ? (float)MAGMPC_APP_C(_current_max)(e) : 0.0f;
        float c = e < MAGMPC_APP_COILS_N ? (float)I[e] : 0.0f;
        if (!app_finite(c)) c = 0.0f;
        app->currents[e] = c > limit ? limit : (c < -limit ? -limit : c);
    }
    app->hal->set_currents(app->hal->context, app->currents);
}

void magmpc_app_tick(magmpc_app* app) {
    const uint32_t now = app->hal->millis(app->hal->context);
    const uint32_t count = app->hal->counter(app->hal->context);
    const uint32_t period = app->hal->counter_hz / (1000u / MAGMPC_APP_TICK_MS);
    const uint32_t gap = count - app->last_tick_count;
    coil_real I[MAGMPC_APP_COILS_N];
    ++app->ticks;
    /* ticks skipped, by the HAL's counter rather than the tick's own clock (rounded to whole periods) */
    if (app->ticks > 1 && gap > period + period / 2u) app->missed_ticks += (gap + period / 2u) / period - 1u;
    app->last_tick_count = count;
    if (app->armed && app->have_pose && now - app->pose_ms > app->settings.pose_timeout_ms)
        app->faults |= MAGMPC_APP_FAULT_POSE_TIMEOUT;
    if (app->armed && !app->have_pose) app->flags |= MAGMPC_APP_FLAG_NO_POSE;
    else app->flags &= ~MAGMPC_APP_FLAG_NO_POSE;
    if (!app->armed || app->faults || !app->have_pose) {
        MAGMPC_APP_C(_ramp_down)(&app->coils, I);
        app->field[0] = app->field[1] = app->field[2] = 0.0f;
        app->frequency = app->amplitude = 0.0f;
    } else {
        const coil_real p[3] = {(coil_real)(1e-3f * app->pose[0]), (coil_real)(1e-3f * app->pose[1]), 0};
        MAGMPC_APP_C(_roll_info) info;
        int status;
        app->field_plane += app->omega_cmd * APP_TICK_S;
        app->commanded_travel += app->v_cmd * APP_TICK_S;
        status = MAGMPC_APP_C(_roll)(&app->coils, p, (coil_real)(1e-3f * app->v_cmd * app->slip_scale),
                                     (coil_real)app->field_plane, I, &info);
        if (status != MAGMPC_APP_CU(_OK) && status != MAGMPC_APP_CU(_SATURATED)) app->faults |= MAGMPC_APP_FAULT_COILS;
        app->field[0] = (float)info.field[0];
        app->field[1] = (float)info.field[1];
        app->field[2] = (float)info.field[2];
        app->frequency = (float)info.frequency;
        app->amplitude = (float)info.amplitude;
    }
    app_output(app, I);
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

/* The slip estimate: the measured travel since the previous replan against the commanded one. */
static void app_update_slip(magmpc_app* app) {
    const float dx = app->pose[0] - app->replan_pose[0], dy = app->pose[1] - app->replan_pose[1];
    if (app->have_replan_pose && app->commanded_travel > APP_SLIP_MIN_TRAVEL) {
        float ratio = sqrtf(dx * dx + dy * dy) / app->commanded_travel;
        ratio = ratio < 0.5f ? 0.5f : (ratio > 1.5f ? 1.5f : ratio);
        app->slip_scale /= sqrtf(ratio); /* half the correction at a time: noise averages out */
        if (app->slip_scale < APP_SLIP_SCALE_MIN) app->slip_scale = APP_SLIP_SCALE_MIN;
        if (app->slip_scale > APP_SLIP_SCALE_MAX) app->slip_scale = APP_SLIP_SCALE_MAX;
    }
    if (app->commanded_travel > APP_SLIP_MIN_TRAVEL || !app->have_replan_pose) {
        app->replan_pose[0] = app->pose[0];
        app->replan_pose[1] = app->pose[1];
        app->have_replan_pose = 1;
        app->commanded_travel = 0.0f;
    }
}

/* The state to plan from: the last pose rolled forward over its age with the command in force. */
static void app_current_state(const magmpc_app* app, uint32_t now, mpc_real state[3]) {
    const float age = 1e-3f * (app->pose_age_ms + (float)(now - app->pose_ms));
    const float th = app->pose[2] + app->omega_cmd * age;
    const float mid = 0.5f * (app->pose[2] + th);
    state[0] = (mpc_real)(app->pose[0] + app->v_cmd * age * cosf(mid));
    state[1] = (mpc_real)(app->pose[1] + app->v_cmd * age * sinf(mid));
    state[2] = (mpc_real)th;
}

static void app_replan(magmpc_app* app, uint32_t now) {
    mpc_real x[MAGMPC_APP_N + 1], y[MAGMPC_APP_N + 1], th[MAGMPC_APP_N + 1], u[2], r[3], state[3];
    uint32_t t0;
    int k;
    app->next_replan_ms = now + app->settings.replan_period_ms;
    for (k = 0; k <= MAGMPC_APP_N; ++k) {
        if (!app_reference_at(app, now - app->reference_start_ms + (uint32_t)k * APP_SAMPLE_MS, r)) {
            app->flags |= MAGMPC_APP_FLAG_REFERENCE_END; /* run out: stop where we are, field held */
            app->v_cmd = 0.0f;
            app->omega_cmd = 0.0f;
            return;
        }
        x[k] = r[0];
        y[k] = r[1];
        th[k] = r[2];
    }
    app->flags &= ~MAGMPC_APP_FLAG_REFERENCE_END;
    app_update_slip(app);
    app_current_state(app, now, state);
    for (k = 0; k < 3; ++k) app->replan_state[k] = (float)state[k];
    app->replan_reference_ms = now - app->reference_start_ms;
    t0 = app->hal->counter(app->hal->context);
    if (MAGMPC_APP_M(_set_reference)(&app->mpc, x, y, th) != MAGMPC_APP_MU(_OK) ||
        MAGMPC_APP_M(_solve)(&app->mpc, state, &app->info) != MAGMPC_APP_MU(_OK)) {
        app->faults |= MAGMPC_APP_FAULT_SOLVER;
    }
    MAGMPC_APP_M(_get_command)(&app->mpc, u);
    app->solve_instructions = app->hal->counter(app->hal->context) - t0;
    ++app->replans;
    app->v_cmd = app_finite((float)u[0]) ? (float)u[0] : 0.0f;
    app->omega_cmd = app_finite((float)u[1]) ? (float)u[1] : 0.0f;
}

static void app_send_telemetry(magmpc_app* app, uint32_t now) {
    magmpc_link_Telemetry* t = &app->frame.payload.telemetry;
    int e;
    memset(&app->frame, 0, sizeof app->frame);
    app->frame.which_payload = magmpc_link_Frame_telemetry_tag;
    t->time_ms = now;
    t->armed = app->armed != 0;
    t->faults = app->faults | app->flags;
    t->currents_count = MAGMPC_HAL_COILS;
    for (e = 0; e < MAGMPC_HAL_COILS; ++e) t->currents[e] = app->currents[e];
    t->field_count = 3;
    for (e = 0; e < 3; ++e) t->field[e] = app->field[e];
    t->mpc_status = app->info.status;
    t->iterations = app->info.iterations;
    t->primal_residual = (float)app->info.primal_residual;
    t->solve_instructions = app->solve_instructions;
    t->rejected_frames = app->rejected_frames;
    t->reference_available = app->ring_count;
    t->v = app->v_cmd;
    t->omega = app->omega_cmd;
    t->replans = app->replans;
    t->missed_ticks = app->missed_ticks;
    t->last_seq = app->last_seq;
    t->replan_state_count = 3;
    for (e = 0; e < 3; ++e) t->replan_state[e] = app->replan_state[e];
    t->replan_reference_ms = app->replan_reference_ms;
    t->reference_start_ms = app->reference_start_ms;
    t->frequency = app->frequency;
    t->amplitude = app->amplitude;
    t->slip_scale = app->slip_scale;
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
    } else if (!app->have_reference || seg->first_index != app->ring_first_index + app->ring_count) {
        return 0; /* segments must continue the reference without a gap */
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

static int app_take_obstacles(magmpc_app* app, const magmpc_link_Obstacles* o) {
    mpc_real cx[MAGMPC_APP_MAX_OBSTACLES + 1], cy[MAGMPC_APP_MAX_OBSTACLES + 1], r[MAGMPC_APP_MAX_OBSTACLES + 1];
    pb_size_t j;
    if (o->obstacles_count > MAGMPC_APP_MAX_OBSTACLES) return 0;
    for (j = 0; j < o->obstacles_count; ++j) {
        if (!app_in_range(o->obstacles[j].x, APP_POSITION_LIMIT) || !app_in_range(o->obstacles[j].y, APP_POSITION_LIMIT) ||
            !app_in_range(o->obstacles[j].radius, APP_POSITION_LIMIT) || o->obstacles[j].radius < 0.0f)
            return 0;
        cx[j] = (mpc_real)o->obstacles[j].x;
        cy[j] = (mpc_real)o->obstacles[j].y;
        r[j] = (mpc_real)o->obstacles[j].radius;
    }
    return MAGMPC_APP_M(_set_obstacles)(&app->mpc, (int)o->obstacles_count, cx, cy, r) == MAGMPC_APP_MU(_OK);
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
    return 1;
}

static void app_arm(magmpc_app* app, int armed, uint32_t now) {
    if (armed) {
        app->faults = 0;
        app->field_plane = app->have_pose ? app->pose[2] : 0.0f;
        app->next_replan_ms = now;
        if (app->have_pose) app->pose_ms = now; /* the timeout counts from arming */
    }
    app->v_cmd = app->omega_cmd = 0.0f;
    app->armed = armed;
}

/* Acts on a well-formed frame; 0 and the rejection kind when its content is refused. */
static int app_handle(magmpc_app* app, uint32_t now, int* kind) {
    const magmpc_link_Frame* f = &app->frame;
    *kind = MAGMPC_APP_REJECT_RANGE;
    switch (f->which_payload) {
        case magmpc_link_Frame_pose_tag: {
            const magmpc_link_Pose* p = &f->payload.pose;
            if (!app_in_range(p->x, APP_POSITION_LIMIT) || !app_in_range(p->y, APP_POSITION_LIMIT) ||
                !app_in_range(p->theta, APP_ANGLE_LIMIT))
                return 0;
            app->pose[0] = p->x;
            app->pose[1] = p->y;
            app->pose[2] = p->theta;
            app->pose_ms = now;
            /* a stamp in the past (board time of the exposure) tells the pose's age; otherwise none */
            app->pose_age_ms = p->stamp_ms != 0 && p->stamp_ms <= now && (float)(now - p->stamp_ms) < APP_MAX_POSE_AGE_MS
                                   ? (float)(now - p->stamp_ms)
                                   : 0.0f;
            if (!app->have_pose) app->field_plane = p->theta;
            app->have_pose = 1;
            return 1;
        }
        case magmpc_link_Frame_reference_tag: return app_take_reference(app, &f->payload.reference, now);
        case magmpc_link_Frame_obstacles_tag: return app_take_obstacles(app, &f->payload.obstacles);
        case magmpc_link_Frame_arm_tag: app_arm(app, f->payload.arm.armed, now); return 1;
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

void magmpc_app_poll(magmpc_app* app) {
    uint8_t byte;
    uint32_t now;
    int n = 0;
    while (n++ < APP_MAX_BYTES_PER_POLL && app->hal->serial_read(app->hal->context, &byte)) magmpc_app_receive(app, byte);
    now = app->hal->millis(app->hal->context);
    if (app->armed && !app->faults && app->have_pose && app->have_reference && (int32_t)(now - app->next_replan_ms) >= 0)
        app_replan(app, now);
    if ((int32_t)(now - app->next_telemetry_ms) >= 0) {
        app->next_telemetry_ms = now + app->settings.telemetry_period_ms;
        app_send_telemetry(app, now);
    }
    app->hal->watchdog_kick(app->hal->context);
}
