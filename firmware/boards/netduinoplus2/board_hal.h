/* The magmpc HAL on the netduinoplus2: SysTick at 100 Hz as the time base and tick, USART1, the IWDG
   watchdog, TIM2 as the instruction counter, the coil set-points in memory (the amplifiers' interface). */
#ifndef MAGMPC_BOARD_HAL_H
#define MAGMPC_BOARD_HAL_H

#include "hal.h"

#define BOARD_CORE_HZ 168000000u
#define BOARD_TICK_HZ 100u

/* Sets up clocks of the peripherals, USART1 at 115200 Bd, the watchdog and TIM2, and returns the HAL. */
const magmpc_hal* board_hal_init(void);

/* Starts SysTick: from now on magmpc_systick_handler runs every 10 ms and calls `tick(arg)`. */
void board_start_tick(void (*tick)(void*), void* arg);

/* The last currents the application handed out (what the amplifiers are driven to) [A]. */
extern volatile float board_coil_setpoints[MAGMPC_HAL_COILS];

#endif
