/*
 * The coil mapping on the Cortex-M4F: runs the workload of coils_sequence.h through a generated mapping
 * (MAGMPC_CC_HEADER, whose descriptor binds it), counts instructions per call with TIM2 under -icount, checks
 * on the board that no current is NaN or over its limit, and writes every current to "coils_results.bin" for the
 * host to compare with its own build of the same mapping (tests/coils/coils_target_check).
 */
#include <stdint.h>

#include "coils_sequence.h"
#include "semihosting.h"
#include "timer.h"
#define MAGMPC_BIND_COILS /* the mapping under magmpc_mapping_* / MAGMPC_MAPPING_* (its header's descriptor) */
#include MAGMPC_CC_HEADER

#define NC MAGMPC_MAPPING_NUM_COILS

typedef magmpc_mapping_real real;

typedef struct {
    float currents[NC];
    int32_t status;
    uint32_t instructions;
} coils_record;

static magmpc_mapping_workspace ws;
static coils_record record;

static int check(const real I[NC]) {
    int e, bad = 0;
    for (e = 0; e < NC; ++e)
        if (!(I[e] == I[e]) || I[e] > magmpc_mapping_current_max(e) || I[e] < -magmpc_mapping_current_max(e)) bad = 1;
    return bad;
}

static void put_uint(const char* label, uint32_t v) {
    char buf[64];
    int n = 0, i;
    char digits[12];
    for (i = 0; label[i] && n < 48; ++i) buf[n++] = label[i];
    i = 0;
    do {
        digits[i++] = (char)('0' + v % 10u);
        v /= 10u;
    } while (v && i < 11);
    while (i > 0) buf[n++] = digits[--i];
    buf[n++] = '\n';
    buf[n] = '\0';
    semihosting_write0(buf);
}

static void emit(int file, const real I[NC], int status, uint32_t instructions) {
    int e;
    for (e = 0; e < NC; ++e) record.currents[e] = (float)I[e];
    record.status = status;
    record.instructions = instructions;
    semihosting_write(file, &record, sizeof record);
}

int main(void) {
    const uint32_t magic = COILS_SEQ_MAGIC;
    uint32_t rng = 12345u, roll_max = 0, map_max = 0, plan_max = 0, tick_max = 0;
    uint64_t roll_sum = 0, map_sum = 0, plan_sum = 0, tick_sum = 0;
    int violations = 0, k;
    real I[NC];
    const int file = semihosting_open("coils_results.bin", "wb");
    if (file < 0) semihosting_exit(2);
    semihosting_write(file, &magic, sizeof magic);
    timer_start();
    magmpc_mapping_init(&ws);
    for (k = 0; k < COILS_SEQ_ROLL_TICKS; ++k) {
        const coils_roll_input in = coils_seq_roll(k);
        const real p[3] = {(real)in.position[0], (real)in.position[1], (real)in.position[2]};
        uint32_t t0, dt;
        int status;
        t0 = timer_now();
        status = magmpc_mapping_roll(&ws, p, (real)in.v, (real)in.theta, I, 0);
        dt = timer_now() - t0;
        roll_sum += dt;
        if (dt > roll_max) roll_max = dt;
        violations += check(I);
        emit(file, I, status, dt);
    }
    /* the same sequence split: a plan and a tick per step (each timed), from a fresh workspace */
    magmpc_mapping_init(&ws);
    for (k = 0; k < COILS_SEQ_ROLL_TICKS; ++k) {
        const coils_roll_input in = coils_seq_roll(k);
        const real p[3] = {(real)in.position[0], (real)in.position[1], (real)in.position[2]};
        uint32_t t0, dt;
        t0 = timer_now();
        magmpc_mapping_roll_plan(&ws, p, (real)in.v, (real)in.theta, 0);
        dt = timer_now() - t0;
        plan_sum += dt;
        if (dt > plan_max) plan_max = dt;
        t0 = timer_now();
        magmpc_mapping_roll_tick(&ws, I, 0);
        dt = timer_now() - t0;
        tick_sum += dt;
        if (dt > tick_max) tick_max = dt;
        violations += check(I);
    }
    for (k = 0; k < COILS_SEQ_MAP_CALLS; ++k) {
        const coils_map_input in = coils_seq_map(&rng);
        const real p[3] = {(real)in.position[0], (real)in.position[1], (real)in.position[2]};
        const real B[3] = {(real)in.field[0], (real)in.field[1], (real)in.field[2]};
        uint32_t t0, dt;
        int status;
        t0 = timer_now();
        status = magmpc_mapping_currents(&ws, p, B, 0, I, 0);
        dt = timer_now() - t0;
        map_sum += dt;
        if (dt > map_max) map_max = dt;
        violations += check(I);
        emit(file, I, status, dt);
    }
    semihosting_close(file);
    put_uint("roll tick, mean instructions: ", (uint32_t)(roll_sum / COILS_SEQ_ROLL_TICKS));
    put_uint("roll tick, max instructions: ", roll_max);
    put_uint("roll plan, mean instructions: ", (uint32_t)(plan_sum / COILS_SEQ_ROLL_TICKS));
    put_uint("roll plan, max instructions: ", plan_max);
    put_uint("roll tick alone, mean instructions: ", (uint32_t)(tick_sum / COILS_SEQ_ROLL_TICKS));
    put_uint("roll tick alone, max instructions: ", tick_max);
    put_uint("mapping call, mean instructions: ", (uint32_t)(map_sum / COILS_SEQ_MAP_CALLS));
    put_uint("mapping call, max instructions: ", map_max);
    put_uint("currents out of limits or NaN: ", (uint32_t)violations);
    semihosting_exit(violations == 0 ? 0 : 1);
}
