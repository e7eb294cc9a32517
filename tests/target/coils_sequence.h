/*
 * The fixed workload of the coil-mapping runs on the target and the host (identical on both): 1000 rolling-
 * field ticks along a circle of 3 mm radius in the z = 0 plane at 0.8 mm/s, the heading turning with the
 * path and stepping every 100 ticks, then 1000 mapping calls at pseudo-random positions of the 10 mm cube
 * with fields up to 20 mT (most of them beyond what the coils can hold, to exercise the saturation path).
 */
#ifndef MAGMPC_COILS_SEQUENCE_H
#define MAGMPC_COILS_SEQUENCE_H

#include <math.h>
#include <stdint.h>

#define COILS_SEQ_ROLL_TICKS 1000
#define COILS_SEQ_MAP_CALLS 1000
#define COILS_SEQ_MAGIC 0x434f4c31u /* "COL1" */

/* Deterministic uniform numbers in [0, 1) (32-bit LCG), the same on every platform. */
static inline float coils_seq_uniform(uint32_t* state) {
    *state = *state * 1664525u + 1013904223u;
    return (float)(*state >> 8) * (1.0f / 16777216.0f);
}

typedef struct {
    float position[3]; /* m */
    float v;           /* m/s */
    float theta;       /* rad */
} coils_roll_input;

typedef struct {
    float position[3]; /* m */
    float field[3];    /* T */
} coils_map_input;

static inline coils_roll_input coils_seq_roll(int tick) {
    coils_roll_input in;
    const float t = 0.01f * (float)tick, omega = 0.8e-3f / 3e-3f;
    in.position[0] = 3e-3f * cosf(omega * t);
    in.position[1] = 3e-3f * sinf(omega * t);
    in.position[2] = 0.0f;
    in.v = 0.8e-3f;
    in.theta = omega * t + 1.5707963f + 0.2f * (float)((tick / 100) % 3 - 1);
    return in;
}

static inline coils_map_input coils_seq_map(uint32_t* rng) {
    coils_map_input in;
    int i;
    float norm = 0.0f, scale;
    for (i = 0; i < 3; ++i) in.position[i] = -5e-3f + 1e-2f * coils_seq_uniform(rng);
    for (i = 0; i < 3; ++i) {
        in.field[i] = coils_seq_uniform(rng) - 0.5f;
        norm += in.field[i] * in.field[i];
    }
    scale = 0.02f * coils_seq_uniform(rng) / (sqrtf(norm) + 1e-6f);
    for (i = 0; i < 3; ++i) in.field[i] *= scale;
    return in;
}

#endif
