// End to end on the Cortex-M4F: boots the firmware ELF in QEMU (netduinoplus2, USART1 on a pipe), waits
// for the ready frame, then plays a scenario over the serial link: the reference (the benchmark circle),
// poses from a simulated RodBot driven by the board's own commands, a pose outage, bad frames. Checks:
//   - the loop closes (the robot converges onto the reference, the coils carry current);
//   - every replan's command equals the host build of the same generated solver, replayed with the same
//     inputs (float tolerance);
//   - a stale pose latches the fault and the currents reach zero within 100 ms; re-arming recovers;
//   - each bad frame is counted exactly once and the loop keeps running.
// QEMU runs without -icount here: QEMU 7.2 never raises SysTick under a fixed icount shift.
//   firmware_qemu_e2e ELF WORKDIR

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "link.h"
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

using Board = link::QemuBoard;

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

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: firmware_qemu_e2e ELF WORKDIR\n");
        return 2;
    }
    try {
        Board board(argv[1], argv[2]);
        link::Frame f;
        const bool ready = board.wait_ready(20000);
        check(ready, "the firmware boots and sends its ready frame");
        if (!ready) return 1;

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
                // An arm frame that found the pose stale (QEMU runs in real time here: a loaded host delays the
                // link) was refused: arm again right after this fresh pose, as a host does.
                if ((!t.armed || (outage_done && (t.faults & kPoseTimeoutFault))) && t.time_ms >= arm_sent_ms + 300u) {
                    board.send(link::arm(true));
                    arm_sent_ms = t.time_ms;
                }
            }
            if (t.time_ms > 24000) {
                final_error = std::abs(std::hypot(x, y) - 2.0);  // cross-track: off the circle
                check(t.rejected_frames == rejected_at_bad + 5, "each of the 5 bad frames counted once (" +
                                                                    std::to_string(t.rejected_frames - rejected_at_bad) + ")");
                check(t.replans > replans_at_bad + 5, "the loop kept running after the bad frames");
                // QEMU runs in real time here: when the host deschedules it, ticks come late in wall time —
                // emulation, not the firmware (whose tick pre-empts the solve; the counting is tested on the
                // host HAL). Reported, not asserted: 0–3 of ~2 400 on an idle 2-core host, hundreds under load.
                std::printf("info field ticks late by a period or more: %u of %u\n", static_cast<unsigned>(t.missed_ticks),
                            static_cast<unsigned>(t.time_ms / 10u));
                check(t.replans >= 23 && t.replans <= 26, "replans at 1 Hz: " + std::to_string(t.replans) + " in 24 s");
                break;
            }
        }
        check(replays >= 20, "replans replayed on the host: " + std::to_string(replays));
        check(worst_command == 0.0, "board command = host build of the same solver, bit for bit (worst difference " +
                                        std::to_string(worst_command) + ")");
        check(zero_frames >= 3 && nonzero_after_latch == 0,
              "every telemetry frame from 100 ms after the latch carries zero current and the fault (" +
                  std::to_string(zero_frames) + " frames, " + std::to_string(nonzero_after_latch) + " not)");
        check(max_current > 0.5, "the coils carried current (max " + std::to_string(max_current) + " A)");
        check(fault_seen, "the pose outage latched the pose-timeout fault");
        check(final_error < 0.03, "the robot is on the reference circle at the end (cross-track " + std::to_string(final_error) + " mm)");
        check(board.rejected_from_board() == 0, "every board frame well-formed");
    } catch (const std::exception& e) {
        std::printf("FAIL %s\n", e.what());
        return 1;
    }
    std::printf("%s\n", failures == 0 ? "firmware end to end: all checks passed" : "firmware end to end: FAILED");
    return failures == 0 ? 0 : 1;
}
