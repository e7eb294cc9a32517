#include "controller.h"

#include <math.h>

#define CONTROLLER_TWO_PI 6.28318530717958647692f

static int controller_finite(float x) { return x == x && x <= 3.4e38f && x >= -3.4e38f; }

void magmpc_controller_default_settings(magmpc_controller_settings* s, float sample_time_s) {
    s->sample_time_s = sample_time_s;
    s->replan_period_ms = 1000u;
    s->slip_min_travel = 0.1f;
    s->slip_scale_min = 0.5f;
    s->slip_scale_max = 3.0f;
    s->estimate_slip = 1;
    s->compensate_latency = 1;
    s->gate_position = 0.05f;
    s->gate_heading = 0.35f;
    s->gate_max_rejects = 3u;
    s->gate_window_ms = 100u;
}

void magmpc_controller_init(magmpc_controller* c, const magmpc_controller_settings* settings) {
    magmpc_controller zero = {0};
    *c = zero;
    c->settings = *settings;
    c->slip_scale = 1.0f;
}

/* The gate: is the pose consistent with the last accepted one rolled forward with the command in force? The
   robot may have gone anywhere between standing still (stalled, stepped out) and twice the command, so the
   allowance grows with the whole predicted travel and turn; against a pose the window or more older nothing is
   judged (so that refusals never add up to the pose timeout). */
static int controller_plausible(const magmpc_controller* c, const magmpc_controller_pose* pose) {
    const magmpc_controller_pose last = c->pose_slot[c->pose_index];
    const magmpc_controller_command u = c->command_slot[c->command_index];
    const int32_t age_ms = (int32_t)(pose->stamp_ms - last.stamp_ms);
    if (age_ms >= (int32_t)c->settings.gate_window_ms) return 1;
    {
        const float dt = age_ms > 0 ? 1e-3f * (float)age_ms : 0.0f;
        const float turn = u.omega * dt, mid = last.theta + 0.5f * turn, travel = fabsf(u.v) * dt;
        const float dx = pose->x - (last.x + u.v * dt * cosf(mid)), dy = pose->y - (last.y + u.v * dt * sinf(mid));
        const float dth = remainderf(pose->theta - (last.theta + turn), CONTROLLER_TWO_PI);
        const float reach = c->settings.gate_position + travel;
        return dx * dx + dy * dy <= reach * reach && fabsf(dth) <= c->settings.gate_heading + fabsf(turn);
    }
}

int magmpc_controller_take_pose(magmpc_controller* c, uint32_t now_ms, const magmpc_controller_pose* pose) {
    const uint32_t slot = c->pose_index ^ 1u;
    if ((int32_t)(pose->stamp_ms - now_ms) > 0) return MAGMPC_CONTROLLER_FUTURE_STAMP;
    if (c->have_pose && c->settings.gate_position > 0.0f && !controller_plausible(c, pose)) {
        if (c->outlier_run < c->settings.gate_max_rejects) {
            ++c->outlier_run;
            ++c->outliers;
            return MAGMPC_CONTROLLER_OUTLIER;
        }
    }
    c->outlier_run = 0;
    c->pose_slot[slot] = *pose; /* the slot the tick does not read */
    MAGMPC_PREEMPT_POINT();
    c->pose_index = slot;       /* published */
    MAGMPC_PREEMPT_POINT();
    c->have_pose = 1;
    return MAGMPC_CONTROLLER_OK;
}

int magmpc_controller_get_pose(const magmpc_controller* c, magmpc_controller_pose* out) {
    if (!c->have_pose) return 0;
    *out = c->pose_slot[c->pose_index];
    return 1;
}

uint32_t magmpc_controller_pose_age(const magmpc_controller* c, uint32_t now_ms) {
    if (!c->have_pose) return UINT32_MAX;
    return now_ms - c->pose_slot[c->pose_index].stamp_ms;
}

static void controller_set_command(magmpc_controller* c, float v, float omega) {
    const uint32_t slot = c->command_index ^ 1u;
    c->command_slot[slot].v = v;
    MAGMPC_PREEMPT_POINT();
    c->command_slot[slot].omega = omega;
    MAGMPC_PREEMPT_POINT();
    c->command_index = slot;
}

void magmpc_controller_arm(magmpc_controller* c, uint32_t now_ms) {
    c->arm_plane = c->have_pose ? c->pose_slot[c->pose_index].theta : 0.0f;
    MAGMPC_PREEMPT_POINT();
    ++c->arm_seq; /* after the plane: the tick applies the plane it finds with this number */
    controller_set_command(c, 0.0f, 0.0f);
    c->next_replan_ms = now_ms;
    c->have_replan_pose = 0;
}

void magmpc_controller_stop(magmpc_controller* c, uint32_t now_ms) {
    controller_set_command(c, 0.0f, 0.0f);
    c->next_replan_ms = now_ms + c->settings.replan_period_ms;
}

int magmpc_controller_replan_due(const magmpc_controller* c, uint32_t now_ms) {
    return (int32_t)(now_ms - c->next_replan_ms) >= 0;
}

/* The slip estimate: the measured travel since the previous replan against the commanded one. */
static void controller_update_slip(magmpc_controller* c, const magmpc_controller_pose* p) {
    const uint32_t travel_now = c->travel_nm;
    const float commanded = 1e-6f * (float)(travel_now - c->travel_at_replan_nm);
    const float dx = p->x - c->replan_pose[0], dy = p->y - c->replan_pose[1];
    if (c->settings.estimate_slip && c->have_replan_pose && commanded > c->settings.slip_min_travel) {
        float ratio = sqrtf(dx * dx + dy * dy) / commanded, scale = c->slip_scale;
        ratio = ratio < 0.5f ? 0.5f : (ratio > 1.5f ? 1.5f : ratio);
        scale /= sqrtf(ratio); /* half the correction at a time: noise averages out */
        if (scale < c->settings.slip_scale_min) scale = c->settings.slip_scale_min;
        if (scale > c->settings.slip_scale_max) scale = c->settings.slip_scale_max;
        c->slip_scale = scale;
    }
    MAGMPC_PREEMPT_POINT(); /* ticks add travel from here on: counted from travel_now, not lost */
    if (commanded > c->settings.slip_min_travel || !c->have_replan_pose) {
        c->replan_pose[0] = p->x;
        c->replan_pose[1] = p->y;
        c->have_replan_pose = 1;
        c->travel_at_replan_nm = travel_now;
    }
}

void magmpc_controller_begin_replan(magmpc_controller* c, uint32_t now_ms, float theta_ref, float state[3]) {
    const magmpc_controller_pose p = c->pose_slot[c->pose_index];
    const magmpc_controller_command u = c->command_slot[c->command_index];
    float x = p.x, y = p.y, th = p.theta;
    c->next_replan_ms = now_ms + c->settings.replan_period_ms;
    controller_update_slip(c, &p);
    if (c->settings.compensate_latency) { /* rolled forward over its age with the command in force */
        const float age = 1e-3f * (float)(now_ms - p.stamp_ms);
        const float th_now = th + u.omega * age, mid = 0.5f * (th + th_now);
        x += u.v * age * cosf(mid);
        y += u.v * age * sinf(mid);
        th = th_now;
    }
    state[0] = x;
    state[1] = y;
    state[2] = theta_ref + remainderf(th - theta_ref, CONTROLLER_TWO_PI); /* unwrapped next to the reference */
}

void magmpc_controller_end_replan(magmpc_controller* c, int solved, float v, float omega) {
    if (!solved || !controller_finite(v) || !controller_finite(omega)) v = omega = 0.0f;
    controller_set_command(c, v, omega);
}

magmpc_controller_command magmpc_controller_get_command(const magmpc_controller* c) {
    return c->command_slot[c->command_index];
}

float magmpc_controller_slip_scale(const magmpc_controller* c) { return c->slip_scale; }

magmpc_controller_field magmpc_controller_tick(magmpc_controller* c, float dt_s) {
    const magmpc_controller_command u = c->command_slot[c->command_index];
    const magmpc_controller_pose p = c->pose_slot[c->pose_index];
    const uint32_t seq = c->arm_seq;
    magmpc_controller_field f;
    if (seq != c->tick_arm_seq) {
        c->tick_arm_seq = seq;
        c->field_plane = c->arm_plane;
    }
    c->field_plane += u.omega * dt_s;
    /* keep the plane within ±π: float resolution does not decay over a long run */
    if (c->field_plane > 0.5f * CONTROLLER_TWO_PI || c->field_plane < -0.5f * CONTROLLER_TWO_PI)
        c->field_plane = remainderf(c->field_plane, CONTROLLER_TWO_PI);
    c->travel_nm += (uint32_t)lrintf(1e6f * fabsf(u.v) * dt_s); /* distance, as the pose measures it */
    f.x = p.x;
    f.y = p.y;
    f.v = u.v * c->slip_scale;
    f.plane = c->field_plane;
    c->last_field = f;
    return f;
}
