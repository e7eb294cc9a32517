#include "timer.h"

#define RCC_APB1ENR (*(volatile uint32_t*)0x40023840u)
#define RCC_APB1ENR_TIM2EN (1u << 0)
#define TIM2_CR1 (*(volatile uint32_t*)0x40000000u)
#define TIM2_EGR (*(volatile uint32_t*)0x40000014u)
#define TIM2_CNT (*(volatile uint32_t*)0x40000024u)
#define TIM2_PSC (*(volatile uint32_t*)0x40000028u)
#define TIM2_ARR (*(volatile uint32_t*)0x4000002Cu)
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
