/*
 * Timers of the netduinoplus2. Instruction counter under QEMU: TIM2 runs at 1 GHz of virtual time, and with
 * -icount shift=0 one instruction is one nanosecond, so its count is the number of retired instructions
 * (not cycles: a real M4F at 168 MHz takes about 1–1.5 cycles per instruction).
 */
#ifndef MAGMPC_TIMER_H
#define MAGMPC_TIMER_H

#include <stdint.h>

void timer_start(void);
uint32_t timer_now(void);

/* TIM3: an update interrupt (IRQ 29, magmpc_tim3_handler) every 1/hz s. QEMU models it on its virtual clock,
   so it fires under -icount too (SysTick does not, in QEMU 7.2). */
void tick_timer_start(uint32_t hz);
/* Acknowledges the update interrupt (in the handler). */
void tick_timer_ack(void);

#endif
