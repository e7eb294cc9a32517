#include "usart.h"
#include "mmio.h"

#define RCC_AHB1ENR MMIO32(0x40023830u)
#define RCC_APB2ENR MMIO32(0x40023844u)
#define GPIOA_MODER MMIO32(0x40020000u)
#define GPIOA_AFRH MMIO32(0x40020024u)
#define USART1_SR MMIO32(0x40011000u)
#define USART1_DR MMIO32(0x40011004u)
#define USART1_BRR MMIO32(0x40011008u)
#define USART1_CR1 MMIO32(0x4001100Cu)

#define SR_RXNE (1u << 5)
#define SR_TXE (1u << 7)
#define CR1_UE (1u << 13)
#define CR1_TE (1u << 3)
#define CR1_RE (1u << 2)

void usart1_init(uint32_t baud, uint32_t pclk2_hz) {
    RCC_AHB1ENR |= 1u << 0; /* GPIOA */
    RCC_APB2ENR |= 1u << 4; /* USART1 */
    /* PA9, PA10: alternate function 7 */
    GPIOA_MODER = (GPIOA_MODER & ~((3u << 18) | (3u << 20))) | (2u << 18) | (2u << 20);
    GPIOA_AFRH = (GPIOA_AFRH & ~((0xFu << 4) | (0xFu << 8))) | (7u << 4) | (7u << 8);
    USART1_BRR = (pclk2_hz + baud / 2u) / baud;
    USART1_CR1 = CR1_UE | CR1_TE | CR1_RE;
}

int usart1_read(uint8_t* byte) {
    if (!(USART1_SR & SR_RXNE)) return 0;
    *byte = (uint8_t)(USART1_DR & 0xFFu);
    return 1;
}

void usart1_write(const uint8_t* data, size_t length) {
    size_t i;
    for (i = 0; i < length; ++i) {
        while (!(USART1_SR & SR_TXE)) {
        }
        USART1_DR = data[i];
    }
}
