/* USART1 of the STM32F405 (PA9 TX, PA10 RX, AF7), polled: QEMU's netduinoplus2 maps it to the first -serial. */
#ifndef MAGMPC_USART_H
#define MAGMPC_USART_H

#include <stddef.h>
#include <stdint.h>

void usart1_init(uint32_t baud, uint32_t pclk2_hz);
/* 1 and *byte when a byte has been received, 0 otherwise. */
int usart1_read(uint8_t* byte);
/* Blocks until every byte is in the transmit register. */
void usart1_write(const uint8_t* data, size_t length);

#endif
