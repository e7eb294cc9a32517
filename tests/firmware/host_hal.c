#include "host_hal.h"

#include <string.h>

static void host_set_currents(void* c, const float currents[MAGMPC_HAL_COILS]) {
    magmpc_host_hal* h = (magmpc_host_hal*)c;
    memcpy(h->currents, currents, sizeof h->currents);
    ++h->set_currents_calls;
}

static int host_coil_fault(void* c) { return ((magmpc_host_hal*)c)->coil_fault; }

static uint32_t host_millis(void* c) { return ((magmpc_host_hal*)c)->now_ms; }

static int host_serial_read(void* c, uint8_t* byte) {
    magmpc_host_hal* h = (magmpc_host_hal*)c;
    if (h->rx_head == h->rx_tail) return 0;
    *byte = h->rx[h->rx_head];
    h->rx_head = (h->rx_head + 1u) % MAGMPC_HOST_HAL_RX;
    return 1;
}

static void host_serial_write(void* c, const uint8_t* data, size_t length) {
    magmpc_host_hal* h = (magmpc_host_hal*)c;
    size_t i;
    for (i = 0; i < length && h->tx_length < MAGMPC_HOST_HAL_TX; ++i) h->tx[h->tx_length++] = data[i];
}

static void host_watchdog_kick(void* c) {
    magmpc_host_hal* h = (magmpc_host_hal*)c;
    ++h->watchdog_kicks;
    h->watchdog_deadline_ms = h->now_ms + MAGMPC_HOST_HAL_WATCHDOG_MS;
}

int magmpc_host_hal_watchdog_expired(const magmpc_host_hal* h) {
    return (int32_t)(h->now_ms - h->watchdog_deadline_ms) > 0;
}

static void (*host_preempt_hook)(void*);
static void* host_preempt_arg;

void magmpc_host_set_preempt_hook(void (*hook)(void* arg), void* arg) {
    host_preempt_hook = hook;
    host_preempt_arg = arg;
}

void magmpc_host_preempt_point(void) {
    if (host_preempt_hook) host_preempt_hook(host_preempt_arg);
}

/* microseconds of virtual time, plus what a test adds (a solve that "takes" time) */
static uint32_t host_counter(void* c) {
    const magmpc_host_hal* h = (const magmpc_host_hal*)c;
    return h->now_ms * 1000u + h->counter;
}

void magmpc_host_hal_init(magmpc_host_hal* h) {
    memset(h, 0, sizeof *h);
    h->hal.context = h;
    h->hal.set_currents = host_set_currents;
    h->hal.coil_fault = host_coil_fault;
    h->hal.millis = host_millis;
    h->hal.serial_read = host_serial_read;
    h->hal.serial_write = host_serial_write;
    h->hal.watchdog_kick = host_watchdog_kick;
    h->hal.counter = host_counter;
    h->hal.counter_hz = 1000000u;
    h->watchdog_deadline_ms = MAGMPC_HOST_HAL_WATCHDOG_MS;
}

size_t magmpc_host_hal_inject(magmpc_host_hal* h, const uint8_t* data, size_t length) {
    size_t i;
    for (i = 0; i < length; ++i) {
        const size_t next = (h->rx_tail + 1u) % MAGMPC_HOST_HAL_RX;
        if (next == h->rx_head) break;
        h->rx[h->rx_tail] = data[i];
        h->rx_tail = next;
    }
    return i;
}
