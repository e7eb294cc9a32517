/* The stack's high-water mark on the netduinoplus2: start-up (startup.c) paints the free RAM between the
   static data (the linker's _bss_end, netduinoplus2.ld) and the stack with a word; the lowest word that no
   longer holds it is as deep as the stack has been (board_hal.c reports it on the lock-step link). */
#ifndef MAGMPC_BOARD_STACK_H
#define MAGMPC_BOARD_STACK_H

#include <stdint.h>

#define BOARD_STACK_PAINT 0x5AA5C33Cu

extern uint32_t _bss_end, _stack_top;

#endif
