/*
 * The lock-step transport of the firmware in the loop (QEMU -icount): the words the board
 * (firmware/boards/netduinoplus2/board_hal.c) and the host driver (visionpc/cpp/qemu_board.cpp) must agree on.
 * At every tick, through semihosting on two FIFOs in QEMU's working directory:
 *   board → host: u32 MAGMPC_LOCKSTEP_MAGIC, u32 board ms, u32 flags (MAGMPC_LOCKSTEP_BOOTED),
 *                 f32 × MAGMPC_LOCKSTEP_COILS the coil set-points in force (the amplifiers' inputs, written by
 *                 the previous tick), u32 × MAGMPC_LOCKSTEP_GAUGES the board's high-water marks since boot (stack
 *                 bytes used, receive-ring bytes held, transmit bytes between two ticks), u32 n, n bytes
 *                 (n ≤ MAGMPC_LOCKSTEP_TX_CAPACITY);
 *   host → board: u32 control (MAGMPC_LOCKSTEP_RESET, MAGMPC_LOCKSTEP_DRIVER_FAULT), u32 stall ms, u32 n,
 *                 n bytes (n ≤ MAGMPC_LOCKSTEP_HOST_MAX).
 * The set-points are the harness's view of the coils, independent of what the firmware reports; control and
 * stall are the harness's faults: a reset (as a watchdog's or a brown-out's), an amplifier's fault line held,
 * and the main loop held for `stall` ms at its next pre-emption point (as a solve that overruns). The board
 * also models the IWDG QEMU lacks: MAGMPC_LOCKSTEP_WATCHDOG_MS without a kick resets it. A reset ends QEMU
 * with MAGMPC_LOCKSTEP_RESET_EXIT; the host starts the board again on new FIFOs (QemuLockstepBoard::restart).
 * The board opens MAGMPC_LOCKSTEP_TO_HOST first, then MAGMPC_LOCKSTEP_TO_BOARD; the host opens them in that
 * order too (each open waits for the other end). The host ends the run by closing its FIFO.
 */
#ifndef MAGMPC_LOCKSTEP_H
#define MAGMPC_LOCKSTEP_H

#define MAGMPC_LOCKSTEP_MAGIC 0x3354534Cu            /* "LST3", little endian: the layout above */
#define MAGMPC_LOCKSTEP_COILS 8u                      /* set-points per tick (MAGMPC_HAL_COILS) */
#define MAGMPC_LOCKSTEP_GAUGES 3u                     /* stack used, receive ring held, transmit per tick */
#define MAGMPC_LOCKSTEP_HEADER_WORDS (3u + MAGMPC_LOCKSTEP_COILS + MAGMPC_LOCKSTEP_GAUGES + 1u)
#define MAGMPC_LOCKSTEP_BOOTED 0x1u                   /* flags: the first tick since the board (re)started */
#define MAGMPC_LOCKSTEP_RESET 0x1u                    /* control: reset the board after this tick's bytes */
#define MAGMPC_LOCKSTEP_DRIVER_FAULT 0x2u             /* control: the amplifiers' fault line, held this tick */
#define MAGMPC_LOCKSTEP_WATCHDOG_MS 500u              /* the IWDG's reload (board_hal.c programs the same) */
#define MAGMPC_LOCKSTEP_RESET_EXIT 3                  /* QEMU's exit status for a reset: the host boots it again */
#define MAGMPC_LOCKSTEP_TO_HOST "lockstep.out"        /* the board writes, the host reads */
#define MAGMPC_LOCKSTEP_TO_BOARD "lockstep.in"        /* the host writes, the board reads */
#define MAGMPC_LOCKSTEP_TX_CAPACITY 8192u             /* bytes the board buffers between two ticks */
#define MAGMPC_LOCKSTEP_RX_RING 2048u                 /* the board's receive ring (one slot stays free) */
/* What the host may send in one tick: the ring's capacity less a margin for bytes the main loop has not
   yet taken. */
#define MAGMPC_LOCKSTEP_HOST_MAX 2000u

#endif /* MAGMPC_LOCKSTEP_H */
