/*
 * Instruction counter of the netduinoplus2 under QEMU: TIM2 runs at 1 GHz of virtual time, and with
 * -icount shift=0 one instruction is one nanosecond, so its count is the number of retired instructions
 * (not cycles: a real M4F at 168 MHz takes about 1–1.5 cycles per instruction).
 */
#ifndef MAGMPC_TIMER_H
#define MAGMPC_TIMER_H

#include <stdint.h>

void timer_start(void);
uint32_t timer_now(void);

#endif
