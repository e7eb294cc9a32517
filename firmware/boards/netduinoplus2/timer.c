#include "timer.h"
#include "mmio.h"

#define RCC_APB1ENR MMIO32(0x40023840u)
#define RCC_APB1ENR_TIM2EN (1u << 0)
#define RCC_APB1ENR_TIM3EN (1u << 1)
#define TIM3_CR1 MMIO32(0x40000400u)
#define TIM3_DIER MMIO32(0x4000040Cu)
#define TIM3_SR MMIO32(0x40000410u)
#define TIM3_EGR MMIO32(0x40000414u)
#define TIM3_CNT MMIO32(0x40000424u)
#define TIM3_PSC MMIO32(0x40000428u)
#define TIM3_ARR MMIO32(0x4000042Cu)
#define NVIC_ISER0 MMIO32(0xE000E100u)
#define TIM3_IRQ 29u
#define TIM_DIER_UIE (1u << 0)
/* The timers' input clock: 1 GHz in QEMU's model (84 MHz on a real STM32F405's APB1 timers). */
#define TIMER_CLOCK_HZ 1000000000u
#define TIM2_CR1 MMIO32(0x40000000u)
#define TIM2_EGR MMIO32(0x40000014u)
#define TIM2_CNT MMIO32(0x40000024u)
#define TIM2_PSC MMIO32(0x40000028u)
#define TIM2_ARR MMIO32(0x4000002Cu)
#define TIM_CR1_CEN (1u << 0)
#define TIM_EGR_UG (1u << 0)

void timer_start(void) {
    RCC_APB1ENR |= RCC_APB1ENR_TIM2EN;
    TIM2_PSC = 0;           /* no prescaler: one count per tick of the timer clock */
    TIM2_ARR = 0xFFFFFFFFu; /* free-running 32-bit */
    TIM2_EGR = TIM_EGR_UG;  /* load PSC and ARR */
    TIM2_CNT = 0;
    TIM2_CR1 = TIM_CR1_CEN;
}

uint32_t timer_now(void) { return TIM2_CNT; }

void tick_timer_start(uint32_t hz) {
    RCC_APB1ENR |= RCC_APB1ENR_TIM3EN;
    TIM3_PSC = TIMER_CLOCK_HZ / 1000000u - 1u; /* 1 MHz */
    TIM3_ARR = 1000000u / hz - 1u;
    TIM3_EGR = TIM_EGR_UG;
    TIM3_SR = 0;
    TIM3_CNT = 0;
    TIM3_DIER = TIM_DIER_UIE;
    NVIC_ISER0 = 1u << TIM3_IRQ;
    TIM3_CR1 = TIM_CR1_CEN;
}

void tick_timer_ack(void) { TIM3_SR = 0; }
