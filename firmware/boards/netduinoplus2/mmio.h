/* Memory-mapped registers of the STM32F405 on the netduinoplus2: one definition of the access, every
   register of the board's drivers written MMIO32(address). */
#ifndef MAGMPC_BOARD_MMIO_H
#define MAGMPC_BOARD_MMIO_H

#include <stdint.h>

#define MMIO32(addr) (*(volatile uint32_t*)(addr))

#endif /* MAGMPC_BOARD_MMIO_H */
