/* The magmpc HAL on the netduinoplus2: a 100 Hz tick as the time base (SysTick; TIM3 in lock-step), USART1
   (or, built with MAGMPC_BOARD_LOCKSTEP=1, the lock-step link of the firmware-in-the-loop, board_hal.c), the
   IWDG watchdog, TIM2 as the instruction counter, the coil set-points in memory (the amplifiers'
   interface). */
#ifndef MAGMPC_BOARD_HAL_H
#define MAGMPC_BOARD_HAL_H

#include "hal.h"

#ifndef MAGMPC_BOARD_LOCKSTEP
#define MAGMPC_BOARD_LOCKSTEP 0
#endif

#define BOARD_CORE_HZ 168000000u
#define BOARD_TICK_HZ 100u

/* Sets up clocks of the peripherals, USART1 at 115200 Bd, the watchdog and TIM2, and returns the HAL. */
const magmpc_hal* board_hal_init(void);

/* Starts the tick: from now on its interrupt runs every 10 ms and calls `tick(arg)`. */
void board_start_tick(void (*tick)(void*), void* arg);

/* The main loop's pause between polls: none on the real link (USART1 is polled); in lock-step, wait for the
   next tick (its bytes come with it). */
void board_idle(void);

#if MAGMPC_BOARD_LOCKSTEP
/* The lock-step build's MAGMPC_PREEMPT_HOOK: where the harness's main-loop stall takes effect. */
void board_preempt_point(void);
#endif

/* The last currents the application handed out (what the amplifiers are driven to) [A]. */
extern volatile float board_coil_setpoints[MAGMPC_HAL_COILS];

#endif
