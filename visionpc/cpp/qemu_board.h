// A firmware ELF running in QEMU (netduinoplus2, USART1 on a pipe pair), driven over the magmpc link:
// for the end-to-end tests and for running a simulation with the firmware in the loop. QEMU runs without
// -icount (QEMU 7.2 never raises SysTick under a fixed icount shift), so board time follows wall time.
#pragma once

#include <sys/types.h>

#include <array>
#include <string>
#include <vector>

#include "link.h"
#include "lockstep.h"

namespace magmpc::link {

class QemuBoard {
public:
    /// Starts QEMU on `elf` with its serial pipes in `workdir`; throws when that fails.
    QemuBoard(const std::string& elf, const std::string& workdir);
    ~QemuBoard();
    QemuBoard(const QemuBoard&) = delete;
    QemuBoard& operator=(const QemuBoard&) = delete;

    void send(const std::vector<std::uint8_t>& bytes);
    void send(const Frame& frame) { send(encode(frame, seq_++)); }
    /// The next frame from the board; false after `timeout_ms` of wall time without one.
    bool next(Frame& out, int timeout_ms);
    /// The next telemetry frame (skipping others); false after 5 s without one.
    bool next_telemetry(Frame& out);
    /// Waits for the ready frame; false after `timeout_ms`.
    bool wait_ready(int timeout_ms);
    std::uint64_t rejected_from_board() const { return rx_.rejected(); }

private:
    pid_t pid_ = -1;
    int wr_ = -1, rd_ = -1;
    std::uint32_t seq_ = 1;
    Receiver rx_;
    std::vector<Frame> pending_;
};

/// A firmware ELF in QEMU with its USART on a pseudo-terminal (-serial pty): the board as a serial device, as
/// a user's tracker would open a real one (SerialPort, the bridge, the Python package). QEMU's messages go to
/// `log`; the device is read from the line QEMU prints there.
class QemuPtyBoard {
public:
    QemuPtyBoard(const std::string& elf, const std::string& log);
    ~QemuPtyBoard();
    QemuPtyBoard(const QemuPtyBoard&) = delete;
    QemuPtyBoard& operator=(const QemuPtyBoard&) = delete;
    /// The pseudo-terminal's device (/dev/pts/N).
    const std::string& device() const { return device_; }
    pid_t pid() const { return pid_; }

private:
    pid_t pid_ = -1;
    std::string device_;
};

/// A firmware ELF built with the lock-step link (MAGMPC_BOARD_LOCKSTEP, firmware/boards/netduinoplus2/board_hal.c;
/// the words both sides use: protocol/lockstep.h) in QEMU under -icount shift=0,align=off,sleep=off: virtual
/// time counts instructions and the board stands still while the host answers a tick, so a run is deterministic (the same bits, whatever else the machine does).
/// Each tick: tick() gives the board's time and the bytes it wrote since the last tick; reply() hands it the
/// bytes it reads before its next poll.
class QemuLockstepBoard {
public:
    struct Tick {
        std::uint32_t ms = 0;                     // board time
        bool booted = false;                      // the first tick since the board (re)started
        std::array<float, MAGMPC_LOCKSTEP_COILS> setpoints{};  // the coil set-points in force [A]
        std::uint32_t stack_used = 0, rx_held_max = 0, tx_max = 0;  // the board's high-water marks [bytes]
        std::vector<std::uint8_t> bytes;          // what the board wrote since its last tick
    };
public:
    QemuLockstepBoard(const std::string& elf, const std::string& workdir);
    ~QemuLockstepBoard();
    QemuLockstepBoard(const QemuLockstepBoard&) = delete;
    QemuLockstepBoard& operator=(const QemuLockstepBoard&) = delete;
    /// The next tick; false when the board ended (QEMU exited). Throws when it does not answer within 60 s.
    bool tick(Tick& out);
    bool tick(std::uint32_t& board_ms, std::vector<std::uint8_t>& from_board);
    /// The bytes the board reads before its next poll, and the harness's faults for this tick: `control`
    /// MAGMPC_LOCKSTEP_RESET / _DRIVER_FAULT, `stall_ms` the main loop held at its next pre-emption point.
    void reply(const std::vector<std::uint8_t>& to_board, std::uint32_t control = 0, std::uint32_t stall_ms = 0);
    /// After tick() returned false: QEMU's exit status (MAGMPC_LOCKSTEP_RESET_EXIT: the board reset itself).
    int ended();
    /// Boots the board again in a new QEMU, as after a power cycle (its next tick says `booted`).
    void restart();

private:
    void start();
    void stop();
    pid_t pid_ = -1;
    int from_ = -1, to_ = -1, exit_status_ = -1;
    std::string elf_, dir_;
};

}  // namespace magmpc::link
