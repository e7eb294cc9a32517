/*
 * The board interface the control application needs: 8 coil current outputs and their amplifiers' fault
 * line, a millisecond time base
 * (the periodic 100 Hz tick calls magmpc_app_tick from the board's timer interrupt), a serial port, a
 * watchdog and an instruction/cycle counter. One implementation per board (boards/<board>/), one for host
 * tests (tests/firmware/host_hal.*).
 */
#ifndef MAGMPC_HAL_H
#define MAGMPC_HAL_H

#include <stddef.h>
#include <stdint.h>

#define MAGMPC_HAL_COILS 8

typedef struct magmpc_hal {
    void* context;
    /* Drives the coil amplifiers [A]; called from the tick only, values already within the limits. */
    void (*set_currents)(void* context, const float currents[MAGMPC_HAL_COILS]);
    /* Nonzero while an amplifier reports a fault (over-temperature, open coil, supply); called from the tick.
       NULL: the board's amplifiers report none. */
    int (*coil_fault)(void* context);
    /* Milliseconds since boot (wraps after 49 days). */
    uint32_t (*millis)(void* context);
    /* Non-blocking: 1 and *byte when a received byte is waiting, 0 otherwise. */
    int (*serial_read)(void* context, uint8_t* byte);
    /* Queues bytes for transmission (may block until they are sent). */
    void (*serial_write)(void* context, const uint8_t* data, size_t length);
    /* Restarts the watchdog countdown; a loop that stops calling it resets the board. */
    void (*watchdog_kick)(void* context);
    /* Free-running counter of instructions (QEMU -icount), nanoseconds (QEMU) or cycles, independent of the
       tick: for the solve-time telemetry and to detect a late tick. */
    uint32_t (*counter)(void* context);
    uint32_t counter_hz; /* counts per second of `counter` (wall time) */
} magmpc_hal;

#endif /* MAGMPC_HAL_H */
