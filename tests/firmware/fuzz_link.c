/*
 * libFuzzer target: arbitrary bytes into the application's receiver (framing, COBS, CRC, protobuf decode,
 * value checks), with field ticks and polls in between. Invariants checked after every input: the coil
 * outputs finite and within their limits, every frame accounted for (accepted + rejected ≤ delimiters + 1),
 * and nothing out of bounds (ASan/UBSan). Built with clang in the sanitizer configuration.
 */
#include <stddef.h>
#include <stdint.h>

#include "app.h"
#include "host_hal.h"

static magmpc_host_hal hal;
static magmpc_app app;

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    size_t i, delimiters = 0;
    int e;
    magmpc_host_hal_init(&hal);
    magmpc_app_init(&app, &hal.hal);
    for (i = 0; i < size; ++i) {
        if (data[i] == 0) ++delimiters;
        magmpc_app_receive(&app, data[i]);
        if (i % 32u == 31u) {
            hal.now_ms += 10u;
            magmpc_app_tick(&app);
            hal.tx_length = 0; /* the telemetry is not what is fuzzed */
            magmpc_app_poll(&app);
        }
    }
    hal.now_ms += 10u;
    magmpc_app_tick(&app);
    for (e = 0; e < MAGMPC_HAL_COILS; ++e) {
        const float c = hal.currents[e];
        if (!(c == c) || c > 8.0f || c < -8.0f) __builtin_trap();
    }
    if (app.accepted_frames + app.rejected_frames > delimiters + 1u) __builtin_trap();
    return 0;
}
