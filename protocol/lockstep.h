/*
 * The lock-step transport of the firmware in the loop (QEMU -icount): the words the board
 * (firmware/boards/netduinoplus2/board_hal.c) and the host driver (visionpc/cpp/qemu_board.cpp) must agree on.
 * At every tick, through semihosting on two FIFOs in QEMU's working directory:
 *   board → host: u32 MAGMPC_LOCKSTEP_MAGIC, u32 board ms, u32 n, n bytes (n ≤ MAGMPC_LOCKSTEP_TX_CAPACITY);
 *   host → board: u32 n, n bytes (n ≤ MAGMPC_LOCKSTEP_HOST_MAX).
 * The board opens MAGMPC_LOCKSTEP_TO_HOST first, then MAGMPC_LOCKSTEP_TO_BOARD; the host opens them in that
 * order too (each open waits for the other end). The host ends the run by closing its FIFO.
 */
#ifndef MAGMPC_LOCKSTEP_H
#define MAGMPC_LOCKSTEP_H

#define MAGMPC_LOCKSTEP_MAGIC 0x5054534Cu            /* "LSTP", little endian */
#define MAGMPC_LOCKSTEP_TO_HOST "lockstep.out"        /* the board writes, the host reads */
#define MAGMPC_LOCKSTEP_TO_BOARD "lockstep.in"        /* the host writes, the board reads */
#define MAGMPC_LOCKSTEP_TX_CAPACITY 8192u             /* bytes the board buffers between two ticks */
#define MAGMPC_LOCKSTEP_RX_RING 2048u                 /* the board's receive ring (one slot stays free) */
/* What the host may send in one tick: the ring's capacity less a margin for bytes the main loop has not
   yet taken. */
#define MAGMPC_LOCKSTEP_HOST_MAX 2000u

#endif /* MAGMPC_LOCKSTEP_H */
