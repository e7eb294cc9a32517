/*
 * netduinoplus2 (STM32F405, Cortex-M4F) start-up: vector table, .data copy, .bss clear, FPU enable, main.
 * Faults end the program through semihosting so that an emulator run never hangs.
 */
#include <stdint.h>

#include "semihosting.h"
#include "mmio.h"
#include "stack.h"

extern uint32_t _data_load, _data_start, _data_end, _bss_start, _bss_end;
int main(void);
void magmpc_reset_handler(void);
void magmpc_fault_handler(void);
/* The 100 Hz tick of an application: SysTick or TIM3 (IRQ 29), defined by the program that enables it. */
void magmpc_systick_handler(void) __attribute__((weak, alias("magmpc_fault_handler")));
void magmpc_tim3_handler(void) __attribute__((weak, alias("magmpc_fault_handler")));

/* CPACR: full access to CP10 and CP11 (the single-precision FPU). */
#define SCB_CPACR MMIO32(0xE000ED88u)
#define CPACR_FPU_FULL_ACCESS (0xFu << 20)
/* Exit status of a fault, distinct from any test's own. */
#define FAULT_EXIT_STATUS 99

typedef void (*vector_t)(void);

#define IRQ_TIM3 29
#define F magmpc_fault_handler
__attribute__((section(".isr_vector"), used)) static const vector_t vectors[16 + IRQ_TIM3 + 1] = {
    (vector_t)(uintptr_t)&_stack_top, /* initial stack pointer */
    magmpc_reset_handler,
    magmpc_fault_handler, /* NMI */
    magmpc_fault_handler, /* HardFault */
    magmpc_fault_handler, /* MemManage */
    magmpc_fault_handler, /* BusFault */
    magmpc_fault_handler, /* UsageFault */
    0, 0, 0, 0,
    magmpc_fault_handler, /* SVCall */
    magmpc_fault_handler, /* DebugMonitor */
    0,
    magmpc_fault_handler, /* PendSV */
    magmpc_systick_handler, /* SysTick */
    /* IRQ 0-28: not enabled by any program here */
    F, F, F, F, F, F, F, F, F, F, F, F, F, F, F, F, F, F, F, F, F, F, F, F, F, F, F, F, F,
    magmpc_tim3_handler, /* IRQ 29: TIM3 */
};
#undef F

void magmpc_reset_handler(void) {
    uint32_t* src = &_data_load;
    uint32_t* dst;
    for (dst = &_data_start; dst < &_data_end;) *dst++ = *src++;
    for (dst = &_bss_start; dst < &_bss_end;) *dst++ = 0;
    {   /* the free RAM below the stack painted (up to a little under this frame): the stack's high-water mark */
        uint32_t* sp;
        __asm volatile("mov %0, sp" : "=r"(sp));
        for (dst = &_bss_end; dst + 16 < sp; ++dst) *dst = BOARD_STACK_PAINT;
    }
    SCB_CPACR |= CPACR_FPU_FULL_ACCESS;
    __asm volatile("dsb\n isb" ::: "memory");
    semihosting_exit(main());
}

void magmpc_fault_handler(void) {
    semihosting_write0("fault: exiting\n");
    semihosting_exit(FAULT_EXIT_STATUS);
}
