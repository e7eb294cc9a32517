/*
 * The HAL on the host, for tests: virtual milliseconds the test advances, a receive queue the test fills,
 * the transmitted bytes and the last currents recorded, a watchdog that counts kicks, the amplifiers' fault line.
 */
#ifndef MAGMPC_HOST_HAL_H
#define MAGMPC_HOST_HAL_H

#include "hal.h"

#define MAGMPC_HOST_HAL_RX 8192
#define MAGMPC_HOST_HAL_TX 65536

typedef struct magmpc_host_hal {
    magmpc_hal hal;
    uint32_t now_ms;
    uint8_t rx[MAGMPC_HOST_HAL_RX];
    size_t rx_head, rx_tail;
    uint8_t tx[MAGMPC_HOST_HAL_TX];
    size_t tx_length;
    float currents[MAGMPC_HAL_COILS];
    uint32_t set_currents_calls, watchdog_kicks, counter;
    uint32_t watchdog_deadline_ms; /* the IWDG fake: a kick restarts a 500 ms countdown */
    int coil_fault;                /* the amplifiers' fault line, as the test sets it */
} magmpc_host_hal;

#define MAGMPC_HOST_HAL_WATCHDOG_MS 500u

/* The IWDG fake: 1 when the countdown has run out (the board would have reset). */
int magmpc_host_hal_watchdog_expired(const magmpc_host_hal* h);

/* Pre-emption points (MAGMPC_PREEMPT_POINT() in the host builds of the application and controller): the
   hook runs there, e.g. the tick, so that a test can fire it at every point of a main-loop update. One hook
   per process (tests run one at a time); NULL removes it. */
void magmpc_host_set_preempt_hook(void (*hook)(void* arg), void* arg);
void magmpc_host_preempt_point(void);

void magmpc_host_hal_init(magmpc_host_hal* h);

/* Queues bytes as if received on the serial port; returns how many fitted. */
size_t magmpc_host_hal_inject(magmpc_host_hal* h, const uint8_t* data, size_t length);

#endif /* MAGMPC_HOST_HAL_H */
