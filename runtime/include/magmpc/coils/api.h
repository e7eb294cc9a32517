/*
 * magmpc runtime, the coil mapping: its entry points, written once for every instance. A generated .c
 * (templates/coils.c.mustache) holds the coil system's constant data and forwards each function of its header
 * to the one here of the same name, passing it. The info structs are the generated MAGMPC_COILS_RESULT_T and
 * MAGMPC_COILS_ROLL_INFO_T; the codes returned are MAGMPC_COILS_* (magmpc/coils_layout.h), the values of the
 * generated <PREFIX>_OK, _SATURATED, ….
 * A part of magmpc/coils_impl.h, which states the instance it needs and includes the parts in order.
 */
#ifndef MAGMPC_COILS_API_H
#define MAGMPC_COILS_API_H

#ifndef MAGMPC_COILS_IMPL_H
#error "include magmpc/coils_impl.h, not its parts"
#endif

static int magmpc_coils_finite3(const magmpc_real v[3]) {
    return magmpc_is_finite(v[0]) && magmpc_is_finite(v[1]) && magmpc_is_finite(v[2]);
}

/* Fault: ramp toward zero, report nothing achieved. */
static int magmpc_coils_fault(const magmpc_coils_data* d, magmpc_coils_ws* ws, int status, magmpc_real currents[],
                              MAGMPC_COILS_RESULT_T* result) {
    int r;
    magmpc_coils_ramp_down(d, ws, currents);
    if (result) {
        for (r = 0; r < 3; ++r) result->field[r] = 0;
        for (r = 0; r < 5; ++r) result->gradient[r] = 0;
        result->scale = 0;
        result->saturated = 0;
        result->used_null_space = 0;
    }
    return status;
}

static int magmpc_coils_api_init(magmpc_coils_ws* ws) {
    int e;
    if (!ws) return MAGMPC_COILS_BAD_INPUT;
    for (e = 0; e < MAGMPC_COILS_NC; ++e) ws->currents[e] = 0;
    ws->phase = 0;
    ws->plan_status = MAGMPC_COILS_BAD_INPUT; /* no plan yet: a tick ramps down */
    return MAGMPC_COILS_OK;
}

static int magmpc_coils_api_actuation_matrix(const magmpc_coils_data* d, magmpc_coils_ws* ws, const magmpc_real position[3],
                                             magmpc_real A[MAGMPC_COILS_ROWS][MAGMPC_COILS_NC]) {
    int r, e;
    if (!ws || !position || !A || !magmpc_coils_finite3(position)) return MAGMPC_COILS_BAD_INPUT;
    if (!magmpc_coils_inside(d, position)) return MAGMPC_COILS_OUTSIDE_WORKSPACE;
    magmpc_coils_model(d, ws, position, MAGMPC_COILS_ROWS);
    for (r = 0; r < MAGMPC_COILS_ROWS; ++r)
        for (e = 0; e < MAGMPC_COILS_NC; ++e) A[r][e] = ws->A[r][e];
    return MAGMPC_COILS_OK;
}

static int magmpc_coils_api_currents(const magmpc_coils_data* d, magmpc_coils_ws* ws, const magmpc_real position[3],
                                     const magmpc_real field[3], const magmpc_real gradient[5],
                                     magmpc_real currents[MAGMPC_COILS_NC], MAGMPC_COILS_RESULT_T* result) {
    magmpc_real target[MAGMPC_COILS_ROWS] = {0}, I[MAGMPC_COILS_NC], achieved[MAGMPC_COILS_ROWS];
    magmpc_real scale = 0;
    int r, status, null_space = 0;
    if (!ws || !currents) return MAGMPC_COILS_BAD_INPUT;
    if (!position || !field || !magmpc_coils_finite3(position) || !magmpc_coils_finite3(field))
        return magmpc_coils_fault(d, ws, MAGMPC_COILS_BAD_INPUT, currents, result);
    if (!magmpc_coils_inside(d, position)) return magmpc_coils_fault(d, ws, MAGMPC_COILS_OUTSIDE_WORKSPACE, currents, result);
    for (r = 0; r < 3; ++r) target[r] = field[r];
    if (MAGMPC_COILS_GRADIENT_REQUESTED && gradient)
        for (r = 0; r < 5; ++r) {
            if (!magmpc_is_finite(gradient[r])) return magmpc_coils_fault(d, ws, MAGMPC_COILS_BAD_INPUT, currents, result);
            target[MAGMPC_COILS_FIELD_ROWS + r] = gradient[r];
        }
    status = magmpc_coils_map(d, ws, position, target, I, &scale, &null_space);
    if (status == MAGMPC_COILS_SINGULAR) return magmpc_coils_fault(d, ws, MAGMPC_COILS_SINGULAR, currents, result);
    magmpc_coils_commit(d, ws, I, currents);
    if (result) {
        magmpc_coils_apply(ws, currents, MAGMPC_COILS_ROWS, achieved);
        for (r = 0; r < 3; ++r) result->field[r] = achieved[r];
        for (r = 0; r < 5; ++r) result->gradient[r] = achieved[MAGMPC_COILS_FIELD_ROWS + r];
        result->scale = scale;
        result->saturated = status == MAGMPC_COILS_SATURATED;
        result->used_null_space = null_space;
    }
    return status;
}

/* What the plan in ws says, at the current phase (for the info structs). */
static void magmpc_coils_roll_report(const magmpc_coils_ws* ws, const magmpc_real field[3], MAGMPC_COILS_ROLL_INFO_T* info) {
    const int planned = ws->plan_status == MAGMPC_COILS_OK || ws->plan_status == MAGMPC_COILS_SATURATED;
    int r;
    for (r = 0; r < 3; ++r) info->field[r] = field ? field[r] : 0;
    info->amplitude = planned ? ws->plan_amplitude : 0;
    info->amplitude_bound = planned ? ws->plan_amplitude_bound : 0;
    info->iterations = planned ? ws->plan_iterations : 0;
    info->frequency = planned ? ws->plan_frequency : 0;
    info->phase = ws->phase;
    info->saturated = planned && (ws->plan_flags & 1);
    info->frequency_capped = planned && (ws->plan_flags & 2);
}

static int magmpc_coils_api_roll_plan(const magmpc_coils_data* d, magmpc_coils_ws* ws, const magmpc_real position[3],
                                      magmpc_real v, magmpc_real theta, MAGMPC_COILS_ROLL_INFO_T* info) {
    int status;
    if (!ws) return MAGMPC_COILS_BAD_INPUT;
    if (!position || !magmpc_coils_finite3(position) || !magmpc_is_finite(v) || !magmpc_is_finite(theta) ||
        MAGMPC_FABS(theta) > MAGMPC_R(1e6))
        status = ws->plan_status = MAGMPC_COILS_BAD_INPUT;
    else if (!magmpc_coils_inside(d, position))
        status = ws->plan_status = MAGMPC_COILS_OUTSIDE_WORKSPACE;
    else
        status = magmpc_coils_roll_plan(d, ws, position, v, theta);
    if (info) magmpc_coils_roll_report(ws, 0, info);
    return status;
}

static int magmpc_coils_api_roll_tick(const magmpc_coils_data* d, magmpc_coils_ws* ws, magmpc_real currents[MAGMPC_COILS_NC],
                                      MAGMPC_COILS_ROLL_INFO_T* info) {
    magmpc_real field[3];
    int status;
    if (!ws || !currents) return MAGMPC_COILS_BAD_INPUT;
    status = magmpc_coils_roll_tick(d, ws, currents, field);
    if (info) magmpc_coils_roll_report(ws, field, info);
    return status;
}

/* A plan and its first tick, in one call. */
static int magmpc_coils_api_roll(const magmpc_coils_data* d, magmpc_coils_ws* ws, const magmpc_real position[3], magmpc_real v,
                                 magmpc_real theta, magmpc_real currents[MAGMPC_COILS_NC], MAGMPC_COILS_ROLL_INFO_T* info) {
    if (!ws || !currents) return MAGMPC_COILS_BAD_INPUT;
    magmpc_coils_api_roll_plan(d, ws, position, v, theta, 0);
    return magmpc_coils_api_roll_tick(d, ws, currents, info);
}

/* The plan's fields (MAGMPC_COILS_PLAN_TABLE) of a workspace planned elsewhere; the phase stays this one's. */
static int magmpc_coils_api_roll_adopt(magmpc_coils_ws* ws, const magmpc_coils_ws* planned) {
    if (!ws || !planned) return MAGMPC_COILS_BAD_INPUT;
#define MAGMPC_COILS_ADOPT_FIELD(type, name, extent) memcpy(&ws->name, &planned->name, sizeof ws->name);
    MAGMPC_COILS_PLAN_TABLE(MAGMPC_COILS_ADOPT_FIELD, magmpc_real, MAGMPC_COILS_NC)
#undef MAGMPC_COILS_ADOPT_FIELD
    return ws->plan_status;
}

static int magmpc_coils_api_field(const magmpc_coils_data* d, magmpc_coils_ws* ws, const magmpc_real position[3],
                                  const magmpc_real currents[MAGMPC_COILS_NC], magmpc_real field[3], magmpc_real gradient[5]) {
    magmpc_real out[MAGMPC_COILS_ROWS];
    int r, e;
    if (!ws || !position || !currents || !field || !magmpc_coils_finite3(position)) return MAGMPC_COILS_BAD_INPUT;
    for (e = 0; e < MAGMPC_COILS_NC; ++e)
        if (!magmpc_is_finite(currents[e])) return MAGMPC_COILS_BAD_INPUT;
    if (!magmpc_coils_inside(d, position)) return MAGMPC_COILS_OUTSIDE_WORKSPACE;
    magmpc_coils_model(d, ws, position, MAGMPC_COILS_ROWS);
    magmpc_coils_apply(ws, currents, MAGMPC_COILS_ROWS, out);
    for (r = 0; r < 3; ++r) field[r] = out[r];
    if (gradient)
        for (r = 0; r < 5; ++r) gradient[r] = out[MAGMPC_COILS_FIELD_ROWS + r];
    return MAGMPC_COILS_OK;
}

static int magmpc_coils_api_ramp_down(const magmpc_coils_data* d, magmpc_coils_ws* ws, magmpc_real currents[MAGMPC_COILS_NC]) {
    if (!ws || !currents) return MAGMPC_COILS_BAD_INPUT;
    magmpc_coils_ramp_down(d, ws, currents);
    return MAGMPC_COILS_OK;
}

static void magmpc_coils_api_workspace_box(const magmpc_coils_data* d, magmpc_real lo[3], magmpc_real hi[3]) {
    int i;
    for (i = 0; i < 3; ++i) {
        if (lo) lo[i] = d->ws_min[i];
        if (hi) hi[i] = d->ws_max[i];
    }
}

static magmpc_real magmpc_coils_api_current_max(const magmpc_coils_data* d, int e) {
    return e >= 0 && e < MAGMPC_COILS_NC ? d->current_max[e] : 0;
}

#endif /* MAGMPC_COILS_API_H */
