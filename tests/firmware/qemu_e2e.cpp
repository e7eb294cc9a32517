// End to end on the Cortex-M4F: boots the firmware ELF in QEMU (netduinoplus2), waits for the ready frame,
// then plays a scenario over the link: the reference (the benchmark circle), poses from a simulated RodBot
// driven by the board's own commands, a pose outage, bad frames. Checks:
//   - every replan's command equals the host build of the same generated solver, replayed with the same
//     inputs (bit for bit);
//   - a stale pose latches the fault and the currents reach zero within 100 ms; re-arming recovers;
//   - each bad frame is counted once, under its kind, and the loop keeps running.
// Two boards, one scenario:
//   lockstep  the lock-step ELF under QEMU -icount (deterministic): also the loop's rate (replans at 1 Hz, no
//             late tick) and its end on the circle;
//   uart      the flashed ELF, USART1 on a pipe, QEMU in real time (QEMU 7.2 never raises SysTick under a fixed
//             icount shift): only what wall time cannot change is asserted — a loaded host delays the link and
//             the ticks, so poses go stale, arms are refused and replans are fewer; those are reported.
//   firmware_qemu_e2e ELF WORKDIR lockstep|uart

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "link.h"
#include "lockstep.h"
#include "qemu_board.h"
#include "rodbot_mpc.h"

namespace {

namespace link = magmpc::link;

constexpr std::uint32_t kPoseTimeoutFault = 0x01u;  // MAGMPC_APP_FAULT_POSE_TIMEOUT

int failures = 0;
void check(bool ok, const std::string& what) {
    std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
    if (!ok) ++failures;
}

/// The lock-step board behind the calls the scenario makes of a serial one: frames sent go out with the next
/// tick's reply; a frame awaited advances the board tick by tick (board time, not wall time).
class LockstepLink {
public:
    LockstepLink(const std::string& elf, const std::string& dir) : board_(elf, dir) {}
    void send(const std::vector<std::uint8_t>& bytes) { out_.insert(out_.end(), bytes.begin(), bytes.end()); }
    void send(const link::Frame& frame) { send(link::encode(frame, seq_++)); }
    /// The next frame; with timeout 0 only one already received, else up to timeout_ms of board time.
    bool next(link::Frame& f, int timeout_ms) {
        for (int waited = 0; pending_.empty(); waited += 10) {
            if (timeout_ms == 0 || waited > timeout_ms) return false;
            link::QemuLockstepBoard::Tick t;
            if (!board_.tick(t)) return false;
            for (const auto& g : rx_.push(t.bytes)) pending_.push_back(g);
            const std::size_t n = std::min<std::size_t>(out_.size(), MAGMPC_LOCKSTEP_HOST_MAX);
            board_.reply(std::vector<std::uint8_t>(out_.begin(), out_.begin() + static_cast<long>(n)));
            out_.erase(out_.begin(), out_.begin() + static_cast<long>(n));
        }
        f = pending_.front();
        pending_.erase(pending_.begin());
        return true;
    }
    bool next_telemetry(link::Frame& f) {
        while (next(f, 5000))
            if (f.which_payload == magmpc_link_Frame_telemetry_tag) return true;
        return false;
    }
    bool wait_ready(int timeout_ms) {
        link::Frame f;
        while (next(f, timeout_ms))
            if (f.which_payload == magmpc_link_Frame_ready_tag) return true;
        return false;
    }
    std::uint64_t rejected_from_board() const { return rx_.rejected(); }

private:
    link::QemuLockstepBoard board_;
    link::Receiver rx_;
    std::vector<std::uint8_t> out_;
    std::vector<link::Frame> pending_;
    std::uint32_t seq_ = 1;
};

/// The board's rejections by kind (telemetry's rejected_by_kind: the link's errors, then the application's).
std::vector<std::uint32_t> by_kind(const magmpc_link_Telemetry& t) {
    return std::vector<std::uint32_t>(t.rejected_by_kind, t.rejected_by_kind + t.rejected_by_kind_count);
}

/// The benchmark circle (shared/BENCHMARK.md): radius 2 mm, 0.5 mm/s, samples at 1 s.
std::array<float, 3> circle(int k) {
    const float w = 0.25f * static_cast<float>(k);
    return {2.0f * std::sin(w), -2.0f * std::cos(w), w};
}

/// The host replay of the board's solves: the same generated code, the same inputs, in the same order.
class Replay {
public:
    Replay() { rodbot_mpc_init(&ws_, nullptr); }
    std::array<float, 2> solve(const float state[3], std::uint32_t reference_ms) {
        float x[RODBOT_MPC_N + 1], y[RODBOT_MPC_N + 1], th[RODBOT_MPC_N + 1];
        for (int j = 0; j <= RODBOT_MPC_N; ++j) {
            const std::uint32_t t = reference_ms + static_cast<std::uint32_t>(j) * 1000u;
            const int k = static_cast<int>(t / 1000u);
            const float w = static_cast<float>(t - static_cast<std::uint32_t>(k) * 1000u) / 1000.0f;
            const auto a = circle(k), b = circle(k + 1);
            x[j] = a[0] + w * (b[0] - a[0]);
            y[j] = a[1] + w * (b[1] - a[1]);
            th[j] = a[2] + w * (b[2] - a[2]);
        }
        rodbot_mpc_set_reference(&ws_, x, y, th);
        rodbot_mpc_info info;
        rodbot_mpc_solve(&ws_, state, &info);
        float u[2];
        rodbot_mpc_get_command(&ws_, u);
        return {u[0], u[1]};
    }

private:
    rodbot_mpc_workspace ws_{};
};

template <class Board>
void scenario(Board& board, bool strict) {
    {
        link::Frame f;
        const bool ready = board.wait_ready(20000);
        check(ready, "the firmware boots and sends its ready frame");
        if (!ready) return;

        for (int first = 0; first < 60; first += 15) {
            std::vector<std::array<float, 3>> s;
            for (int k = first; k < first + 15; ++k) s.push_back(circle(k));
            board.send(link::reference(static_cast<std::uint32_t>(first), s, first == 0));
        }
        double x = 0.1, y = -2.1, th = 0.05;  // the simulated robot, 0.1 mm off the reference
        // arming needs a pose younger than the timeout, stamped in board time: learnt from the first telemetry
        check(board.next_telemetry(f), "telemetry before arming");
        std::uint32_t board_now = f.payload.telemetry.time_ms;
        while (board.next(f, 0))  // the freshest frame: older ones waited in the pipe during the upload
            if (f.which_payload == magmpc_link_Frame_telemetry_tag) board_now = f.payload.telemetry.time_ms;
        board.send(link::pose(board_now, static_cast<float>(x), static_cast<float>(y), static_cast<float>(th)));
        board.send(link::arm(true));
        std::uint32_t arm_sent_ms = board_now;

        Replay replay;
        std::uint32_t last_time = 0, replans_seen = 0;
        double v = 0, om = 0, worst_command = 0, max_current = 0;
        int replays = 0;
        bool outage_done = false, fault_seen = false, bad_sent = false;
        std::uint32_t rejected_at_bad = 0, replans_at_bad = 0, last_stamp = 0, zero_frames = 0, nonzero_after_latch = 0;
        std::vector<std::uint32_t> kinds_at_bad;
        double final_error = 1e9;
        while (board.next_telemetry(f)) {
            const auto& t = f.payload.telemetry;
            if (last_time == 0) last_time = t.time_ms;
            // the plant: the command in force since the previous telemetry
            const double dt = 1e-3 * (t.time_ms - last_time);
            last_time = t.time_ms;
            x += v * dt * std::cos(th + 0.5 * om * dt);
            y += v * dt * std::sin(th + 0.5 * om * dt);
            th += om * dt;
            v = t.v;
            om = t.omega;
            for (std::size_t e = 0; e < t.currents_count; ++e) max_current = std::max(max_current, std::abs(static_cast<double>(t.currents[e])));
            if (t.replans > replans_seen) {  // a new solve: replay it on the host
                if (t.replans != replans_seen + 1) check(false, "every replan is seen by the host (" + std::to_string(t.replans) + ")");
                replans_seen = t.replans;
                const auto u = replay.solve(t.replan_state, t.replan_reference_ms);
                worst_command = std::max({worst_command, static_cast<double>(std::abs(u[0] - t.v)), static_cast<double>(std::abs(u[1] - t.omega))});
                ++replays;
            }
            const bool in_outage = t.time_ms > 12000 && t.time_ms < 12800 && !outage_done;
            if (t.time_ms >= 12800 && !outage_done) {
                outage_done = true;  // re-arm after the outage: a fresh pose first, or arming is refused
                board.send(link::pose(t.time_ms, static_cast<float>(x), static_cast<float>(y), static_cast<float>(th)));
                board.send(link::arm(true));
                arm_sent_ms = t.time_ms;
            }
            if ((t.faults & kPoseTimeoutFault) && !fault_seen) fault_seen = true;
            // The latch comes at the first tick with the last pose older than the timeout: by board time
            // last_stamp + 200 ms + one tick. From 100 ms after that every frame must carry zero current.
            const std::uint32_t latch_by = last_stamp + 200u + 10u;
            if (in_outage && t.time_ms >= latch_by + 100u) {
                double m = 0;
                for (std::size_t e = 0; e < t.currents_count; ++e) m = std::max(m, std::abs(static_cast<double>(t.currents[e])));
                if (m == 0 && (t.faults & kPoseTimeoutFault)) ++zero_frames;
                else ++nonzero_after_latch;
            }
            if (t.time_ms > 16000 && !bad_sent) {
                bad_sent = true;
                rejected_at_bad = t.rejected_frames;
                kinds_at_bad = by_kind(t);
                replans_at_bad = t.replans;
                auto crc = link::encode(link::pose(0, 1, 1, 0), 900);
                crc[4] = crc[4] == 0x55 ? 0x56 : 0x55;
                board.send(crc);                                                     // CRC
                auto cut = link::encode(link::pose(0, 1, 1, 0), 901);
                cut.resize(6);
                cut.push_back(0);
                board.send(cut);                                                     // truncated
                link::Frame none;
                std::memset(&none, 0, sizeof none);
                board.send(link::encode(none, 902));                                 // no payload
                board.send(link::encode(link::pose(0, std::nanf(""), 0, 0), 903));   // NaN
                board.send(link::encode(link::obstacles({{0, 0, -1}}), 904));        // negative radius
            }
            if (!in_outage) {
                board.send(link::pose(t.time_ms, static_cast<float>(x), static_cast<float>(y), static_cast<float>(th)));
                last_stamp = t.time_ms;
                // An arm frame that found the pose stale (on the real link a loaded host delays it) was refused:
                // arm again right after this fresh pose, as a host does.
                if ((!t.armed || (outage_done && (t.faults & kPoseTimeoutFault))) && t.time_ms >= arm_sent_ms + 300u) {
                    board.send(link::arm(true));
                    arm_sent_ms = t.time_ms;
                }
            }
            if (t.time_ms > 24000) {
                final_error = std::abs(std::hypot(x, y) - 2.0);  // cross-track: off the circle
                // The 5 bad frames by kind: CRC; truncated (its COBS block runs past the delimiter); no payload;
                // NaN and a negative radius (range). Other kinds — a pose gated as an outlier, an arm refused
                // as stale — depend on how the link's timing went and are reported.
                const std::vector<std::uint32_t> kinds = by_kind(t);
                const std::vector<std::pair<std::size_t, std::uint32_t>> expected = {{3, 1}, {1, 1}, {6, 1}, {7, 2}};
                std::string seen;
                bool exact = kinds.size() == MAGMPC_LINK_ERROR_KINDS + 5u && kinds_at_bad.size() == kinds.size();
                for (std::size_t k = 0; k < kinds.size() && k < kinds_at_bad.size(); ++k) {
                    const std::uint32_t d = kinds[k] - kinds_at_bad[k];
                    if (d) seen += std::string(" ") + link::rejected_by_kind_name(k) + "=" + std::to_string(d);
                    std::uint32_t want = 0;
                    for (const auto& [kind, n] : expected)
                        if (kind == k) want = n;
                    const bool timing_kind = k >= 9;  // future, stale, outlier
                    if (!timing_kind && d != want) exact = false;
                }
                check(exact, "each of the 5 bad frames counted once under its kind (crc=1 cobs=1 type=1 range=2; seen" + seen + ")");
                const std::uint32_t timing = t.rejected_frames - rejected_at_bad - 5;
                if (strict) check(timing == 0, "no other rejection after the bad frames (" + std::to_string(timing) + ")");
                else std::printf("info other rejections after the bad frames (link timing): %u\n", static_cast<unsigned>(timing));
                check(t.replans > replans_at_bad + (strict ? 5 : 0), "the loop kept running after the bad frames");
                std::printf("info field ticks late by a period or more: %u of %u\n", static_cast<unsigned>(t.missed_ticks),
                            static_cast<unsigned>(t.time_ms / 10u));
                if (strict) {  // lock-step: board time is instructions, the loop's rate is the firmware's own
                    check(t.missed_ticks == 0, "no field tick late");
                    check(t.replans >= 23 && t.replans <= 26, "replans at 1 Hz: " + std::to_string(t.replans) + " in 24 s");
                } else {  // real time: a descheduled QEMU makes ticks late and poses stale (emulation, not firmware)
                    std::printf("info replans: %u in 24 s of board time\n", static_cast<unsigned>(t.replans));
                }
                break;
            }
        }
        check(replays >= (strict ? 20 : 1), "replans replayed on the host: " + std::to_string(replays));
        check(worst_command == 0.0, "board command = host build of the same solver, bit for bit (worst difference " +
                                        std::to_string(worst_command) + ")");
        check(zero_frames >= 3 && nonzero_after_latch == 0,
              "every telemetry frame from 100 ms after the latch carries zero current and the fault (" +
                  std::to_string(zero_frames) + " frames, " + std::to_string(nonzero_after_latch) + " not)");
        check(max_current > 0.5, "the coils carried current (max " + std::to_string(max_current) + " A)");
        check(fault_seen, "the pose outage latched the pose-timeout fault");
        if (strict) check(final_error < 0.03, "the robot is on the reference circle at the end (cross-track " + std::to_string(final_error) + " mm)");
        else std::printf("info cross-track at the end: %.4f mm\n", final_error);
        check(board.rejected_from_board() == 0, "every board frame well-formed");
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4 || (std::string(argv[3]) != "lockstep" && std::string(argv[3]) != "uart")) {
        std::fprintf(stderr, "usage: firmware_qemu_e2e ELF WORKDIR lockstep|uart\n");
        return 2;
    }
    try {
        if (std::string(argv[3]) == "lockstep") {
            LockstepLink board(argv[1], argv[2]);
            scenario(board, true);
        } else {
            link::QemuBoard board(argv[1], argv[2]);
            scenario(board, false);
        }
    } catch (const std::exception& e) {
        std::printf("FAIL %s\n", e.what());
        return 1;
    }
    std::printf("%s\n", failures == 0 ? "firmware end to end: all checks passed" : "firmware end to end: FAILED");
    return failures == 0 ? 0 : 1;
}
