#include "board_hal.h"

#include "timer.h"
#include "usart.h"

#define REG(addr) (*(volatile uint32_t*)(addr))
#define SYST_CSR REG(0xE000E010u)
#define SYST_RVR REG(0xE000E014u)
#define SYST_CVR REG(0xE000E018u)
#define IWDG_KR REG(0x40003000u)
#define IWDG_PR REG(0x40003004u)
#define IWDG_RLR REG(0x40003008u)

/* SysTick from the core clock. (QEMU 7.2 never raises it under a fixed -icount shift: run the firmware
   without -icount; the instruction counts in the benchmarks come from the programs without interrupts.) */
#define SYST_ENABLE_TICKINT_CORE 0x7u
#define TICK_RELOAD (BOARD_CORE_HZ / BOARD_TICK_HZ - 1u)

volatile float board_coil_setpoints[MAGMPC_HAL_COILS];
static volatile uint32_t board_ticks;
static void (*board_tick_fn)(void*);
static void* board_tick_arg;

static void board_set_currents(void* c, const float currents[MAGMPC_HAL_COILS]) {
    int e;
    (void)c;
    for (e = 0; e < MAGMPC_HAL_COILS; ++e) board_coil_setpoints[e] = currents[e];
}

/* Milliseconds: whole ticks plus the part of the current tick SysTick has counted down. */
static uint32_t board_millis(void* c) {
    uint32_t ticks, value;
    (void)c;
    do {
        ticks = board_ticks;
        value = SYST_CVR;
    } while (ticks != board_ticks);
    return ticks * (1000u / BOARD_TICK_HZ) + (TICK_RELOAD - value) / (BOARD_CORE_HZ / 1000u);
}

static int board_serial_read(void* c, uint8_t* byte) {
    (void)c;
    return usart1_read(byte);
}

static void board_serial_write(void* c, const uint8_t* data, size_t length) {
    (void)c;
    usart1_write(data, length);
}

static void board_watchdog_kick(void* c) {
    (void)c;
    IWDG_KR = 0xAAAAu;
}

static uint32_t board_counter(void* c) {
    (void)c;
    return timer_now();
}

/* TIM2 counts at 1 GHz in QEMU's model (84 MHz on a real STM32F405 with its APB1 timer clock). */
#define BOARD_COUNTER_HZ 1000000000u
static const magmpc_hal board_hal = {0, board_set_currents, board_millis, board_serial_read, board_serial_write,
                                     board_watchdog_kick, board_counter, BOARD_COUNTER_HZ};

const magmpc_hal* board_hal_init(void) {
    usart1_init(115200u, BOARD_CORE_HZ / 2u);
    timer_start();
    /* IWDG: 32 kHz / 32 = 1 kHz, reload 500: a stuck main loop resets the board after 0.5 s */
    IWDG_KR = 0xCCCCu;
    IWDG_KR = 0x5555u;
    IWDG_PR = 3u;
    IWDG_RLR = 500u;
    IWDG_KR = 0xAAAAu;
    return &board_hal;
}

void board_start_tick(void (*tick)(void*), void* arg) {
    board_tick_fn = tick;
    board_tick_arg = arg;
    SYST_RVR = TICK_RELOAD;
    SYST_CVR = 0u;
    SYST_CSR = SYST_ENABLE_TICKINT_CORE;
}

void magmpc_systick_handler(void) {
    ++board_ticks;
    if (board_tick_fn) board_tick_fn(board_tick_arg);
}
