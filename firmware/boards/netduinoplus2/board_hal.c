#include "board_hal.h"

#include <string.h>

#include "lockstep.h"
#include "mmio.h"
#include "semihosting.h"
#include "stack.h"
#include "timer.h"
#include "usart.h"

#define SYST_CSR MMIO32(0xE000E010u)
#define SYST_RVR MMIO32(0xE000E014u)
#define SYST_CVR MMIO32(0xE000E018u)
#define IWDG_KR MMIO32(0x40003000u)
#define IWDG_PR MMIO32(0x40003004u)
#define IWDG_RLR MMIO32(0x40003008u)
/* the IWDG's reload in its 1 kHz counts (32 kHz / 32): a main loop that stops kicking resets the board */
#define BOARD_WATCHDOG_MS MAGMPC_LOCKSTEP_WATCHDOG_MS

volatile float board_coil_setpoints[MAGMPC_HAL_COILS];
static volatile uint32_t board_ticks;
static void (*board_tick_fn)(void*);
static void* board_tick_arg;

static void board_set_currents(void* c, const float currents[MAGMPC_HAL_COILS]) {
    int e;
    (void)c;
    for (e = 0; e < MAGMPC_HAL_COILS; ++e) board_coil_setpoints[e] = currents[e];
}

/*
 * The tick: on the real link SysTick from the core clock (QEMU raises it on time in real-time runs); in
 * lock-step TIM3's update interrupt, which QEMU models on its virtual clock and so fires under -icount
 * (SysTick does not, in QEMU 7.2).
 */
#define SYST_ENABLE_TICKINT_CORE 0x7u
#define TICK_RELOAD (BOARD_CORE_HZ / BOARD_TICK_HZ - 1u)

#if MAGMPC_BOARD_LOCKSTEP
static volatile uint32_t board_tick_started; /* TIM2 (ns of virtual time) at the last tick */
#endif

/* Microseconds the current tick has run. */
static uint32_t board_tick_us(void) {
#if MAGMPC_BOARD_LOCKSTEP
    /* from TIM2 rather than TIM3's count, which QEMU's model does not wrap at the reload value */
    const uint32_t us = (timer_now() - board_tick_started) / 1000u;
    return us < 1000000u / BOARD_TICK_HZ ? us : 1000000u / BOARD_TICK_HZ - 1u;
#else
    return (TICK_RELOAD - SYST_CVR) / (BOARD_CORE_HZ / 1000000u);
#endif
}

/* Milliseconds: whole ticks plus the part of the current tick. */
static uint32_t board_millis(void* c) {
    uint32_t ticks, us;
    (void)c;
    do {
        ticks = board_ticks;
        us = board_tick_us();
    } while (ticks != board_ticks);
    return ticks * (1000u / BOARD_TICK_HZ) + us / 1000u;
}

#if MAGMPC_BOARD_LOCKSTEP
/*
 * Lock-step serial link (firmware-in-the-loop under QEMU -icount): instead of USART1, at every tick the board
 * hands the host what it wrote since the last tick and takes what the host has for it, through semihosting
 * on two FIFOs the host created in QEMU's working directory. The vCPU stands still during the calls, so the
 * board's virtual time and everything it computes depend only on its instructions and these bytes: two runs
 * give the same bits whatever else the machine does. The words of the exchange: protocol/lockstep.h. The host
 * ends the run by closing its FIFO: the board exits (status 0).
 */
#define LOCKSTEP_TX MAGMPC_LOCKSTEP_TX_CAPACITY
#define LOCKSTEP_RX MAGMPC_LOCKSTEP_RX_RING
static uint8_t lockstep_tx[LOCKSTEP_TX];
static uint32_t lockstep_tx_length, lockstep_tx_dropped;
static uint8_t lockstep_rx[LOCKSTEP_RX];
static volatile uint32_t lockstep_rx_head, lockstep_rx_tail; /* head: the main loop; tail: the tick */
static int lockstep_out = -1, lockstep_in = -1;
static uint32_t lockstep_flags = MAGMPC_LOCKSTEP_BOOTED;
static volatile uint32_t lockstep_driver_fault, lockstep_stall_ms, lockstep_kicked_tick;
static uint32_t lockstep_rx_max, lockstep_tx_max; /* high-water marks of the two buffers */

/* The stack's high-water mark (stack.h); the search goes on from the last mark. */
static uint32_t* lockstep_stack_low;
static uint32_t board_stack_used(void) {
    uint32_t* p = lockstep_stack_low ? lockstep_stack_low : &_stack_top;
    while (p > &_bss_end && p[-1] != BOARD_STACK_PAINT) --p;
    lockstep_stack_low = p;
    return (uint32_t)((uintptr_t)&_stack_top - (uintptr_t)p);
}

static void lockstep_read_all(void* buffer, size_t size) {
    uint8_t* b = (uint8_t*)buffer;
    while (size > 0) {
        const size_t n = semihosting_read(lockstep_in, b, size);
        if (n == 0) semihosting_exit(0); /* the host closed the link: the run is over */
        b += n;
        size -= n;
    }
}

/* SYS_WRITE returns the bytes it did not write: the rest is written again (a short write would put the two
   sides out of step); a host that has gone ends the run, as a closed input does. */
static void lockstep_write_all(const void* buffer, size_t size) {
    const uint8_t* b = (const uint8_t*)buffer;
    while (size > 0) {
        const int left = semihosting_write(lockstep_out, b, size);
        /* nothing written (EPIPE: QEMU ignores SIGPIPE) or an error: the host went away, the run is over */
        if (left < 0 || (size_t)left >= size) semihosting_exit(0);
        b += size - (size_t)left;
        size = (size_t)left;
    }
}

static void lockstep_reset(void) { semihosting_exit(MAGMPC_LOCKSTEP_RESET_EXIT); }

static void lockstep_exchange(uint32_t now_ms) {
    uint32_t header[MAGMPC_LOCKSTEP_HEADER_WORDS], reply[3], n, i;
    uint8_t chunk[256];
    header[0] = MAGMPC_LOCKSTEP_MAGIC;
    header[1] = now_ms;
    header[2] = lockstep_flags;
    for (i = 0; i < MAGMPC_LOCKSTEP_COILS; ++i) {
        const float f = board_coil_setpoints[i];
        memcpy(&header[3 + i], &f, sizeof f);
    }
    if (lockstep_tx_length > lockstep_tx_max) lockstep_tx_max = lockstep_tx_length;
    header[3 + MAGMPC_LOCKSTEP_COILS] = board_stack_used();
    header[4 + MAGMPC_LOCKSTEP_COILS] = lockstep_rx_max;
    header[5 + MAGMPC_LOCKSTEP_COILS] = lockstep_tx_max;
    header[MAGMPC_LOCKSTEP_HEADER_WORDS - 1u] = lockstep_tx_length;
    lockstep_flags = 0;
    lockstep_write_all(header, sizeof header);
    if (lockstep_tx_length > 0) lockstep_write_all(lockstep_tx, lockstep_tx_length);
    lockstep_tx_length = 0;
    lockstep_read_all(reply, sizeof reply);
    lockstep_driver_fault = reply[0] & MAGMPC_LOCKSTEP_DRIVER_FAULT;
    if (reply[1] > 0) lockstep_stall_ms = reply[1];
    n = reply[2];
    while (n > 0) {
        const uint32_t k = n < sizeof chunk ? n : (uint32_t)sizeof chunk;
        lockstep_read_all(chunk, k);
        for (i = 0; i < k; ++i) {
            const uint32_t next = (lockstep_rx_tail + 1u) % LOCKSTEP_RX;
            if (next == lockstep_rx_head) break; /* full: the host sends at most what fits */
            lockstep_rx[lockstep_rx_tail] = chunk[i];
            lockstep_rx_tail = next;
            {
                const uint32_t held = (lockstep_rx_tail + LOCKSTEP_RX - lockstep_rx_head) % LOCKSTEP_RX;
                if (held > lockstep_rx_max) lockstep_rx_max = held;
            }
        }
        n -= k;
    }
    if (reply[0] & MAGMPC_LOCKSTEP_RESET) lockstep_reset();
}

/* The harness's overrun: the main loop held at its next pre-emption point (MAGMPC_PREEMPT_HOOK of the
   lock-step build) for the requested time, the ticks running on. */
void board_preempt_point(void) {
    const uint32_t stall = lockstep_stall_ms;
    uint32_t until;
    if (stall == 0) return;
    lockstep_stall_ms = 0;
    until = board_millis(0) + stall;
    while ((int32_t)(board_millis(0) - until) < 0) __asm volatile("wfi");
}

static int board_coil_fault(void* c) {
    (void)c;
    return lockstep_driver_fault != 0;
}

static int board_serial_read(void* c, uint8_t* byte) {
    (void)c;
    if (lockstep_rx_head == lockstep_rx_tail) return 0;
    *byte = lockstep_rx[lockstep_rx_head];
    lockstep_rx_head = (lockstep_rx_head + 1u) % LOCKSTEP_RX;
    return 1;
}

/* From the main loop only (the application sends from its poll): the tick reads the buffer between polls. */
static void board_serial_write(void* c, const uint8_t* data, size_t length) {
    size_t i;
    (void)c;
    for (i = 0; i < length; ++i) {
        if (lockstep_tx_length < LOCKSTEP_TX) lockstep_tx[lockstep_tx_length++] = data[i];
        else ++lockstep_tx_dropped;
    }
}
#else
static int board_serial_read(void* c, uint8_t* byte) {
    (void)c;
    return usart1_read(byte);
}

static void board_serial_write(void* c, const uint8_t* data, size_t length) {
    (void)c;
    usart1_write(data, length);
}
#endif

static void board_watchdog_kick(void* c) {
    (void)c;
    IWDG_KR = 0xAAAAu;
#if MAGMPC_BOARD_LOCKSTEP
    lockstep_kicked_tick = board_ticks;
#endif
}

static uint32_t board_counter(void* c) {
    (void)c;
    return timer_now();
}

/* TIM2 counts at 1 GHz in QEMU's model (84 MHz on a real STM32F405 with its APB1 timer clock). */
#define BOARD_COUNTER_HZ 1000000000u
static const magmpc_hal board_hal = {
    .context = 0,
    .set_currents = board_set_currents,
#if MAGMPC_BOARD_LOCKSTEP
    .coil_fault = board_coil_fault,
#else
    .coil_fault = 0, /* the netduinoplus2 has no amplifiers: a driver board wires its fault line here */
#endif
    .millis = board_millis,
    .serial_read = board_serial_read,
    .serial_write = board_serial_write,
    .watchdog_kick = board_watchdog_kick,
    .counter = board_counter,
    .counter_hz = BOARD_COUNTER_HZ,
};

const magmpc_hal* board_hal_init(void) {
#if MAGMPC_BOARD_LOCKSTEP
    lockstep_out = semihosting_open(MAGMPC_LOCKSTEP_TO_HOST, "wb"); /* the host opens them in the same order */
    lockstep_in = semihosting_open(MAGMPC_LOCKSTEP_TO_BOARD, "rb");
    if (lockstep_out < 0 || lockstep_in < 0) {
        semihosting_write0("lockstep: cannot open " MAGMPC_LOCKSTEP_TO_HOST " / " MAGMPC_LOCKSTEP_TO_BOARD "\n");
        semihosting_exit(98);
    }
#else
    usart1_init(115200u, BOARD_CORE_HZ / 2u);
#endif
    timer_start();
    /* IWDG: 32 kHz / 32 = 1 kHz, reload 500: a stuck main loop resets the board after 0.5 s */
    IWDG_KR = 0xCCCCu;
    IWDG_KR = 0x5555u;
    IWDG_PR = 3u;
    IWDG_RLR = BOARD_WATCHDOG_MS;
    IWDG_KR = 0xAAAAu;
    return &board_hal;
}

void board_start_tick(void (*tick)(void*), void* arg) {
    board_tick_fn = tick;
    board_tick_arg = arg;
#if MAGMPC_BOARD_LOCKSTEP
    tick_timer_start(BOARD_TICK_HZ);
#else
    SYST_RVR = TICK_RELOAD;
    SYST_CVR = 0u;
    SYST_CSR = SYST_ENABLE_TICKINT_CORE;
#endif
}

void board_idle(void) {
#if MAGMPC_BOARD_LOCKSTEP
    __asm volatile("wfi"); /* until the next tick: under -icount sleep=off, virtual time skips ahead */
#endif
}

#if MAGMPC_BOARD_LOCKSTEP
void magmpc_tim3_handler(void) {
    tick_timer_ack();
    board_tick_started = timer_now();
    ++board_ticks;
    lockstep_exchange(board_ticks * (1000u / BOARD_TICK_HZ));
    /* the IWDG QEMU's netduinoplus2 lacks: as long without a kick, the same reset */
    if ((board_ticks - lockstep_kicked_tick) * (1000u / BOARD_TICK_HZ) > BOARD_WATCHDOG_MS) lockstep_reset();
    if (board_tick_fn) board_tick_fn(board_tick_arg);
}
#else
void magmpc_systick_handler(void) {
    ++board_ticks;
    if (board_tick_fn) board_tick_fn(board_tick_arg);
}
#endif
