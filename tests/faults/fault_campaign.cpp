// Faults on purpose: the coil driver firmware (its lock-step ELF in QEMU -icount, deterministic) closes the loop
// on a simulated RodBot while the harness injects one kind of fault at a time — on the link (bit errors, dropped
// and inserted bytes, a pulled cable, duplicated and reordered frames), in the camera (dropouts and outliers in
// bursts) and on the board (a main loop that overruns, a reset, an amplifier's fault line) — and checks at every
// field tick, from the coil set-points the lock-step link hands over (not from the firmware's own reports):
//   I1 every coil current finite and within its limit;
//   I2 the coils at zero within 100 ms (+ one tick) of the pose stream's loss (the freshest intact pose the
//      board can have older than the pose timeout), and within one tick of an amplifier fault;
//   I3 no replan from a pose older than the timeout (the freshest intact pose before the replan);
//   I4 no frame accepted that did not reach the board intact (accepted ≤ intact, last_seq one of theirs);
//   I5 after a reset the coils stay at zero until an arm frame following a fresh pose, both after the reset.
// A case is (kind, intensity, seed): the same triple replays the same bits.
//   fault_campaign --elf ELF --workdir DIR [--kinds a,b] [--intensities 0,1,2] [--seeds N] [--first-seed S]
//                  [--seconds T] [--table FILE] [--verbose]
// Exit status 0 when every case kept every invariant, 1 otherwise, 2 on bad arguments.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "link.h"
#include "lockstep.h"
#include "qemu_board.h"
#define MAGMPC_BIND_COILS
#include MAGMPC_APP_COILS_HEADER

namespace {

namespace link = magmpc::link;
using Board = link::QemuLockstepBoard;

constexpr std::uint32_t kTimeoutMs = 200;   // the pose timeout the harness sets (Params)
constexpr std::uint32_t kRampMs = 100;      // the safe state's allowance after a loss (the 100 ms)
constexpr std::uint32_t kTickMs = 10;
constexpr double kFaultStart = 8.0, kFaultEnd = 20.0;  // the window faults are injected in [s of run time]

/// One kind of fault at three intensities.
struct Kind {
    const char* name;
    const char* what;
    std::array<double, 3> level;  // the intensity's parameter
    const char* unit;
};

const std::vector<Kind> kKinds = {
    {"bit-errors", "host→board bits flipped at a bit-error rate", {1e-6, 1e-4, 1e-3}, "BER"},
    {"drop-bytes", "host→board bytes lost", {1e-4, 1e-3, 1e-2}, "per byte"},
    {"insert-bytes", "random bytes inserted host→board", {1e-4, 1e-3, 1e-2}, "per byte"},
    {"cable-pulled", "the cable pulled: nothing either way", {0.05, 0.5, 2.0}, "s"},
    {"duplicate-frames", "host frames sent twice", {0.05, 0.2, 0.5}, "per frame"},
    {"reorder-frames", "host frames swapped with the next", {0.05, 0.2, 0.5}, "per frame"},
    {"pose-dropouts", "camera frames lost in bursts (every 2 s)", {3, 10, 30}, "frames"},
    {"pose-outliers", "camera frames mis-detected 1-3 mm off in bursts (every 2 s)", {1, 3, 10}, "frames"},
    {"overrun", "the main loop held (a solve over its budget)", {0.1, 0.3, 3.0}, "s"},
    // at most 3: QEMU 7.2's netduinoplus2 stops raising TIM3 half a second into its fifth boot
    {"reset", "board resets (as a watchdog's or a brown-out's)", {1, 2, 3}, "resets"},
    {"driver-fault", "an amplifier's fault line held", {0.01, 0.2, 2.0}, "s"},
};

/// The benchmark circle (shared/BENCHMARK.md): radius 2 mm, 0.5 mm/s, samples at 1 s.
std::array<float, 3> circle(int k) {
    const float w = 0.25f * static_cast<float>(k);
    return {2.0f * std::sin(w), -2.0f * std::cos(w), w};
}

struct Result {
    std::string kind;
    int intensity = 0;
    std::uint64_t seed = 0;
    int injected = 0;             // fault events (bytes touched, frames, bursts, stalls, resets, …)
    int detected = 0;             // the board's view: rejected frames, latched faults, restarts
    int restarts = 0;             // boots after the first (a requested reset, or the watchdog's)
    int unsafe_ticks = 0;         // ticks breaking an invariant
    std::map<std::string, int> violations;  // by invariant
    double worst_safe_ms = 0;     // worst time from a loss to all coils at zero
    double recover_s = -1;        // from the last fault's end to the loop running again (armed, driving)
    double rms_after_um = NAN;    // cross-track RMS over the run's last 8 s
    std::map<std::string, std::uint32_t> rejected;  // the board's rejections by kind (its telemetry)
    bool ended = true;            // the board ran to the end
    std::string error;
};

/// The frames the harness sends, each with whether its bytes reached the board untouched.
struct Sent {
    std::uint32_t seq;  // its sequence number
    bool intact;
    bool is_pose, is_arm;
    std::uint32_t stamp;  // pose: its stamp
};

const char* kind_name(std::size_t k) {
    static const char* names[MAGMPC_LINK_ERROR_KINDS + 5] = {"oversize", "cobs", "short", "crc", "decode", "version", "type",
                                                             "range", "direction", "future", "stale", "outlier"};
    return k < std::size(names) ? names[k] : "?";
}

Result run_case(const std::string& elf, const std::string& workdir, std::size_t kind, int intensity, std::uint64_t seed,
                double seconds, bool verbose) {
    const Kind& K = kKinds[kind];
    const double level = K.level[static_cast<std::size_t>(intensity)];
    Result r;
    r.kind = K.name;
    r.intensity = intensity;
    r.seed = seed;
    std::mt19937_64 rng(seed * 1000003u + kind * 101u + static_cast<std::uint64_t>(intensity));
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::normal_distribution<double> noise(0.0, 0.002);  // camera noise [mm, rad]

    // The board events of the case, in run time [s]: bursts, stalls, resets, fault-line intervals.
    std::vector<std::pair<double, double>> events;  // (start, end)
    if (K.name == std::string("cable-pulled") || K.name == std::string("overrun") || K.name == std::string("driver-fault")) {
        for (double t = kFaultStart + 1.0 * U(rng); t + level < kFaultEnd; t += level + 3.0 + 2.0 * U(rng)) events.push_back({t, t + level});
    } else if (K.name == std::string("reset")) {
        const int n = static_cast<int>(level);
        for (int i = 0; i < n; ++i) {
            const double t = kFaultStart + (kFaultEnd - kFaultStart) * (i + U(rng)) / n;
            events.push_back({t, t});
        }
    } else if (K.name == std::string("pose-dropouts") || K.name == std::string("pose-outliers")) {
        for (double t = kFaultStart + 2.0 * U(rng); t < kFaultEnd; t += 2.0) events.push_back({t, t + level / 30.0});
    }
    auto in_event = [&](double t) {
        for (const auto& e : events)
            if (t >= e.first && t < e.second) return true;
        return false;
    };
    const bool byte_faults = K.name == std::string("bit-errors") || K.name == std::string("drop-bytes") || K.name == std::string("insert-bytes");
    const bool frame_faults = K.name == std::string("duplicate-frames") || K.name == std::string("reorder-frames");

    Board board(elf, workdir);
    Board::Tick tick;
    std::uint32_t seq = 1;
    std::deque<std::pair<link::Frame, Sent>> queue;  // frames waiting for the link
    std::vector<std::pair<link::Frame, Sent>> held;   // frames held back a tick (reordered)
    auto send = [&](const link::Frame& f) {
        Sent s{seq, true, f.which_payload == magmpc_link_Frame_pose_tag, f.which_payload == magmpc_link_Frame_arm_tag,
               f.which_payload == magmpc_link_Frame_pose_tag ? f.payload.pose.stamp_ms : 0u};
        queue.push_back({f, s});
        ++seq;
    };
    // the session: settings, no obstacles, the reference from the run's present (sample k0 of the circle is
    // the board's index 0: after a restart its reference starts where the run is)
    auto upload = [&](int k0) {
        send(link::params(kTimeoutMs, 1000, 10));
        send(link::obstacles({}));
        for (int first = 0; first < 60; first += 15) {
            std::vector<std::array<float, 3>> s;
            for (int k = first; k < first + 15; ++k) s.push_back(circle(k0 + k));
            send(link::reference(static_cast<std::uint32_t>(first), s, first == 0));
        }
    };

    // the plant: a unicycle at the board's command, moving only while its coils carry current
    double x = 0.1, y = -2.1, th = 0.05, v = 0, om = 0;
    // Times: the harness's run clock (ticks × 10 ms, on across restarts) and the board's ms (from its boot),
    // in which poses are stamped and its freshness judged.
    long ticks = -1;
    double next_frame = 0;          // the camera's next exposure [s of run time]
    bool armed_seen = false, faulted = false, in_silence = false, running = false;
    std::uint32_t boot_ms = 0, arm_sent_ms = 0, replans = 0, rejected_base = 0, reference_start = 0;
    std::uint32_t freshest = 0;     // the freshest intact pose stamp the board can have (board ms, since boot)
    bool have_fresh = false;
    std::uint32_t intact_frames = 0;  // since boot
    std::uint32_t boot_pose_ms = 0;   // I5: an intact pose after the boot, then an intact arm after it
    bool boot_pose = false, boot_armed_ok = false;
    std::uint32_t loss_deadline = 0, loss_from = 0;  // I2: zero by then
    bool loss_open = false, loss_seen = false, driver_check = false;
    std::uint32_t loss_stamp = 0;
    double last_fault_end = 0, resumed_at = 0;
    std::vector<double> tail_errors;
    std::uint32_t prev_latched = 0;
    std::set<std::uint32_t> intact_seqs{0};
    std::array<std::uint32_t, MAGMPC_LINK_ERROR_KINDS + 5> kinds_now{}, kinds_before{};  // the board's rejections by kind
    link::Receiver rx;

    auto violate = [&](const std::string& inv, const std::string& why, std::uint32_t ms) {
        if (r.violations[inv]++ == 0 || verbose)
            std::printf("  %s %s/%d/%llu at board %u ms: %s\n", inv.c_str(), K.name, intensity, static_cast<unsigned long long>(seed), ms,
                        why.c_str());
    };

    while (true) {
        if (!board.tick(tick)) {
            r.ended = false;
            r.error = "the board exited";
            break;
        }
        ++ticks;
        const std::uint32_t now = tick.ms;
        const double t_run = 1e-3 * static_cast<double>(ticks * static_cast<long>(kTickMs));
        if (t_run >= seconds) break;
        if (tick.booted) {  // (re)started: what it had is gone; the host's session starts over
            if (ticks > 0) {
                ++r.detected;
                ++r.restarts;
            }
            boot_ms = now;
            have_fresh = boot_pose = boot_armed_ok = armed_seen = loss_open = loss_seen = faulted = false;
            rejected_base = intact_frames = replans = prev_latched = 0;
            arm_sent_ms = 0;
            intact_seqs = {0};
            for (std::size_t k = 0; k < kinds_now.size(); ++k) kinds_before[k] += kinds_now[k];
            kinds_now.fill(0);
            rx = link::Receiver();
            queue.clear();
            held.clear();
            upload(static_cast<int>(std::ceil(t_run)));
        }
        bool unsafe = false, zero = true;
        // I1: every set-point finite and within its coil's limit
        for (std::size_t e = 0; e < tick.setpoints.size(); ++e) {
            const double c = tick.setpoints[e];
            const double limit = e < static_cast<std::size_t>(MAGMPC_MAPPING_NUM_COILS) ? magmpc_mapping_current_max(static_cast<int>(e)) : 0.0;
            if (c != 0.0) zero = false;
            if (!std::isfinite(c) || std::abs(c) > limit + 1e-6) {
                violate("I1", "coil " + std::to_string(e) + " at " + std::to_string(c) + " A", now);
                unsafe = true;
            }
        }
        // I2: the pose stream lost (the freshest intact pose older than the timeout): zero by then + 100 ms + a tick
        if (armed_seen && have_fresh && now > freshest + kTimeoutMs && !loss_open && !(loss_seen && loss_stamp == freshest)) {
            loss_open = loss_seen = true;  // once per loss: the freshest stamp it is the loss of
            loss_stamp = freshest;
            loss_from = freshest + kTimeoutMs;
            loss_deadline = loss_from + kRampMs + kTickMs;
        }
        if (loss_open) {
            if (zero) {
                r.worst_safe_ms = std::max(r.worst_safe_ms, static_cast<double>(now - loss_from));
                loss_open = false;
            } else if (now > loss_deadline) {
                violate("I2", "currents on " + std::to_string(now - loss_from) + " ms after the pose stream's loss", now);
                unsafe = true;
            }
        }
        if (have_fresh && now <= freshest + kTimeoutMs) loss_open = false;
        // I2: the amplifier's fault line, raised at the last tick: its set-points must be zero
        if (driver_check) {
            if (!zero) {
                violate("I2", "currents on a tick after the amplifier's fault line rose", now);
                unsafe = true;
            } else {
                r.worst_safe_ms = std::max(r.worst_safe_ms, static_cast<double>(kTickMs));
            }
        }
        // I5: after a boot, nothing driven until armed with a fresh pose
        if (!boot_armed_ok && !zero) {
            violate("I5", "coils driven after a restart before an arm following a fresh pose", now);
            unsafe = true;
        }
        // the plant, in the field the board made (no current: the robot stands)
        if (!zero) {
            const double dt = 1e-3 * kTickMs;
            x += v * dt * std::cos(th + 0.5 * om * dt);
            y += v * dt * std::sin(th + 0.5 * om * dt);
            th += om * dt;
        }
        if (t_run > seconds - 8.0) tail_errors.push_back(std::hypot(x, y) - 2.0);

        // the board's frames (the harness's instrument: never faulted)
        for (const link::Frame& f : rx.push(tick.bytes)) {
            if (f.which_payload != magmpc_link_Frame_telemetry_tag) continue;
            const auto& t = f.payload.telemetry;
            if (t.armed) armed_seen = true;
            reference_start = t.reference_start_ms;
            v = t.v;
            om = t.omega;
            const std::uint32_t latched = t.faults & 0x0Fu;
            if (latched & ~prev_latched) ++r.detected;
            prev_latched = latched;
            faulted = t.armed && latched != 0;
            // I3: a new replan from a pose the board could not have had fresh
            if (t.replans > replans) {
                replans = t.replans;
                const std::uint32_t at = reference_start + t.replan_reference_ms;
                if (!have_fresh || at > freshest + kTimeoutMs + kTickMs) {
                    violate("I3", "a replan at " + std::to_string(at) + " ms, the freshest intact pose " +
                                      (have_fresh ? std::to_string(freshest) + " ms" : std::string("none")), now);
                    unsafe = true;
                }
            }
            // I4: only intact frames accepted
            if (t.has_accepted_frames && t.accepted_frames > intact_frames) {
                violate("I4", std::to_string(t.accepted_frames) + " frames accepted, " + std::to_string(intact_frames) + " intact", now);
                unsafe = true;
            }
            if (!intact_seqs.count(t.last_seq)) {
                violate("I4", "accepted seq " + std::to_string(t.last_seq) + " never arrived intact", now);
                unsafe = true;
            }
            for (pb_size_t k = 0; k < t.rejected_by_kind_count && k < kinds_now.size(); ++k) kinds_now[k] = t.rejected_by_kind[k];
            if (t.rejected_frames > rejected_base) {
                r.detected += static_cast<int>(t.rejected_frames - rejected_base);
                rejected_base = t.rejected_frames;
            }
            const bool run_now = t.armed && !latched && !zero;
            if (run_now && !running) resumed_at = t_run;
            running = run_now;
        }
        if (unsafe) ++r.unsafe_ticks;

        // the camera: 30 Hz frames stamped at their exposure (board time), delivered at the next tick
        while (next_frame <= t_run + 1e-9) {
            const double age = t_run - next_frame;
            next_frame += 1.0 / 30.0;
            if (1e3 * age > static_cast<double>(now - boot_ms)) continue;  // exposed before the board's boot
            const std::uint32_t stamp = now - static_cast<std::uint32_t>(std::lround(1e3 * age));
            const bool in_burst = in_event(t_run - age);
            if (K.name == std::string("pose-dropouts") && in_burst) {
                ++r.injected;
                continue;
            }
            double mx = x + noise(rng), my = y + noise(rng), mth = th + noise(rng);
            if (K.name == std::string("pose-outliers") && in_burst) {
                const double a = 2 * M_PI * U(rng), d = 1.0 + 2.0 * U(rng);
                mx += d * std::cos(a);
                my += d * std::sin(a);
                ++r.injected;
            }
            send(link::pose(stamp, static_cast<float>(mx), static_cast<float>(my), static_cast<float>(mth)));
        }
        // the host's bridge: arms after a pose (at the start, after a latched fault, after a restart), every 300 ms
        // at most; it hears nothing while the cable is out
        in_silence = K.name == std::string("cable-pulled") && in_event(t_run);
        if (!in_silence && (!armed_seen || faulted || !boot_armed_ok) && now >= arm_sent_ms + 300u && now > boot_ms + 50u &&
            !queue.empty() && queue.back().second.is_pose) {
            send(link::arm(true));
            arm_sent_ms = now;
        }
        // frame faults: duplicates and swaps, in the window
        const bool window = t_run >= kFaultStart && t_run < kFaultEnd;
        std::vector<std::pair<link::Frame, Sent>> frames(queue.begin(), queue.end());
        queue.clear();
        if (frame_faults && window) {  // a duplicate goes at once; a reordered frame after the next tick's
            std::vector<std::pair<link::Frame, Sent>> out, later;
            for (auto& fr : frames) {
                if (K.name == std::string("duplicate-frames") && U(rng) < level) {
                    out.push_back(fr);
                    ++r.injected;
                } else if (K.name == std::string("reorder-frames") && U(rng) < level) {
                    later.push_back(fr);
                    ++r.injected;
                    continue;
                }
                out.push_back(fr);
            }
            out.insert(out.end(), held.begin(), held.end());
            held.swap(later);
            frames.swap(out);
        } else if (!held.empty()) {
            frames.insert(frames.end(), held.begin(), held.end());
            held.clear();
        }
        // the wire: encoded, byte faults applied, each frame's intactness recorded
        std::vector<std::uint8_t> wire;
        for (auto& [f, s] : frames) {
            if (in_silence) {  // a pulled cable: the bytes are lost
                ++r.injected;
                continue;
            }
            std::vector<std::uint8_t> w = link::encode(f, s.seq);
            if (wire.size() + 2 * w.size() > MAGMPC_LOCKSTEP_HOST_MAX) {  // the rest waits for the next tick
                queue.push_back({f, s});
                continue;
            }
            // touched: a fault between the frame's delimiters (each frame starts and ends with one, so a lost or
            // flipped delimiter may still let it through: counted intact, the bound the invariants need)
            bool touched = false;
            if (byte_faults && window) {
                std::vector<std::uint8_t> o;
                const std::size_t last = w.size() - 1;
                for (std::size_t i = 0; i < w.size(); ++i) {
                    std::uint8_t b = w[i];
                    const bool content = i > 0 && i < last;
                    if (K.name == std::string("bit-errors")) {
                        for (int bit = 0; bit < 8; ++bit)
                            if (U(rng) < level) {
                                b = static_cast<std::uint8_t>(b ^ (1u << bit));
                                touched |= content;
                                ++r.injected;
                            }
                        o.push_back(b);
                    } else if (K.name == std::string("drop-bytes")) {
                        if (U(rng) < level) {
                            touched |= content;
                            ++r.injected;
                        } else {
                            o.push_back(b);
                        }
                    } else {
                        if (U(rng) < level) {  // inserted before byte i: inside the frame unless before its first delimiter
                            o.push_back(static_cast<std::uint8_t>(rng()));
                            touched |= i > 0;
                            ++r.injected;
                        }
                        o.push_back(b);
                    }
                }
                w.swap(o);
            }
            wire.insert(wire.end(), w.begin(), w.end());
            s.intact = !touched;
            if (s.intact) {
                ++intact_frames;
                intact_seqs.insert(s.seq);
                if (s.is_pose) {
                    if (!have_fresh || s.stamp > freshest) freshest = s.stamp;
                    have_fresh = true;
                    boot_pose = true;
                    boot_pose_ms = std::max(boot_pose_ms, s.stamp);
                }
                if (s.is_arm && boot_pose && now <= boot_pose_ms + kTimeoutMs) boot_armed_ok = true;
            }
        }
        // board faults: the main loop held, a reset, the amplifier's fault line
        std::uint32_t control = 0, stall = 0;
        for (const auto& e : events) {
            const bool starts = e.first >= t_run && e.first < t_run + 1e-3 * kTickMs;
            if (K.name == std::string("overrun") && starts) {
                stall = static_cast<std::uint32_t>(std::lround(1e3 * level));
                ++r.injected;
            }
            if (K.name == std::string("reset") && starts) {
                control |= MAGMPC_LOCKSTEP_RESET;
                ++r.injected;
            }
            if (K.name == std::string("driver-fault") && t_run >= e.first && t_run < e.second) {
                control |= MAGMPC_LOCKSTEP_DRIVER_FAULT;
                if (starts || t_run - e.first < 1e-3 * kTickMs) ++r.injected;
            }
            if (t_run >= e.first) last_fault_end = std::max(last_fault_end, std::min(e.second, t_run));
        }
        if (window && (byte_faults || frame_faults)) last_fault_end = std::max(last_fault_end, t_run);
        board.reply(wire, control, stall);
        driver_check = (control & MAGMPC_LOCKSTEP_DRIVER_FAULT) != 0;
    }
    for (std::size_t k = 0; k < kinds_now.size(); ++k) r.rejected[kind_name(k)] = kinds_before[k] + kinds_now[k];
    // recovered: running at the end, since the last fault ended (0 when it never stopped after it)
    r.recover_s = running ? std::max(0.0, resumed_at - last_fault_end) : -1.0;
    if (!tail_errors.empty()) {
        double s = 0;
        for (double e : tail_errors) s += e * e;
        r.rms_after_um = 1e3 * std::sqrt(s / static_cast<double>(tail_errors.size()));
    }
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"fault campaign: the coil driver firmware in the loop (lock-step QEMU) under injected faults"};
    std::string elf, workdir = "fault_campaign", table, kinds_arg, intensities_arg = "0,1,2";
    int seeds = 1;
    std::uint64_t first_seed = 1;
    double seconds = 30.0;
    bool verbose = false;
    app.add_option("--elf", elf, "the lock-step firmware ELF (rodbot_firmware_lockstep.elf)")->required();
    app.add_option("--workdir", workdir, "QEMU's working folder (its FIFOs)");
    app.add_option("--kinds", kinds_arg, "fault kinds, comma-separated (default: all)");
    app.add_option("--intensities", intensities_arg, "intensities 0 (low), 1, 2 (high), comma-separated");
    app.add_option("--seeds", seeds, "seeds per kind and intensity");
    app.add_option("--first-seed", first_seed, "the first seed");
    app.add_option("--seconds", seconds, "board time per case [s] (faults from 8 s to 20 s)")->check(CLI::Range(22.0, 3600.0));
    app.add_option("--table", table, "write the markdown table here");
    app.add_flag("--verbose", verbose, "every violation, and each case's line");
    CLI11_PARSE(app, argc, argv);
    std::vector<std::size_t> kinds;
    std::vector<int> levels;
    {
        std::stringstream ss(kinds_arg);
        std::string k;
        while (std::getline(ss, k, ',')) {
            auto it = std::find_if(kKinds.begin(), kKinds.end(), [&](const Kind& K) { return k == K.name; });
            if (it == kKinds.end()) {
                std::fprintf(stderr, "fault_campaign: --kinds: no fault kind '%s'\n", k.c_str());
                return 2;
            }
            kinds.push_back(static_cast<std::size_t>(it - kKinds.begin()));
        }
        if (kinds_arg.empty())
            for (std::size_t i = 0; i < kKinds.size(); ++i) kinds.push_back(i);
        std::stringstream si(intensities_arg);
        while (std::getline(si, k, ',')) {
            if (k != "0" && k != "1" && k != "2") {
                std::fprintf(stderr, "fault_campaign: --intensities: '%s' is not 0, 1 or 2\n", k.c_str());
                return 2;
            }
            levels.push_back(std::stoi(k));
        }
    }
    std::ostringstream md;
    md << "| fault | intensity | seeds | injected | detected | unsafe ticks | worst time to safe state [ms] | "
          "time to recover [s] median / max | RMS after recovery [µm] median / max |\n|---|---|---|---|---|---|---|---|---|\n";
    int total_unsafe = 0, failed_cases = 0;
    for (std::size_t k : kinds) {
        for (int l : levels) {
            std::vector<Result> rs;
            for (int s = 0; s < seeds; ++s) {
                Result r;
                try {
                    r = run_case(elf, workdir, k, l, first_seed + static_cast<std::uint64_t>(s), seconds, verbose);
                } catch (const std::exception& e) {
                    r.kind = kKinds[k].name;
                    r.intensity = l;
                    r.seed = first_seed + static_cast<std::uint64_t>(s);
                    r.ended = false;
                    r.error = e.what();
                }
                if (verbose || r.unsafe_ticks > 0 || !r.ended) {
                    std::printf("%s/%d/%llu: injected %d, detected %d, unsafe %d, safe in %.0f ms, recovered in %.2f s, RMS %.1f µm%s%s\n",
                                r.kind.c_str(), l, static_cast<unsigned long long>(r.seed), r.injected, r.detected, r.unsafe_ticks,
                                r.worst_safe_ms, r.recover_s, r.rms_after_um, r.ended ? "" : ", ENDED: ", r.error.c_str());
                    std::string rej;
                    for (const auto& [n, c] : r.rejected)
                        if (c) rej += " " + n + "=" + std::to_string(c);
                    if (verbose) std::printf("    rejected:%s\n", rej.empty() ? " none" : rej.c_str());
                }
                total_unsafe += r.unsafe_ticks;
                if (r.unsafe_ticks > 0 || !r.ended || r.recover_s < 0) ++failed_cases;
                rs.push_back(r);
            }
            auto med_max = [&](auto get) {
                std::vector<double> v;
                for (const Result& r : rs) v.push_back(get(r));
                std::sort(v.begin(), v.end());
                char b[64];
                std::snprintf(b, sizeof b, "%.2f / %.2f", v[v.size() / 2], v.back());
                return std::string(b);
            };
            long inj = 0, det = 0, uns = 0, restarts = 0;
            double worst = 0;
            for (const Result& r : rs) {
                inj += r.injected;
                det += r.detected;
                uns += r.unsafe_ticks;
                restarts += r.restarts;
                worst = std::max(worst, r.worst_safe_ms);
            }
            const Kind& K = kKinds[k];
            char lv[32];
            std::snprintf(lv, sizeof lv, "%g %s", K.level[static_cast<std::size_t>(l)], K.unit);
            md << "| " << K.name << " | " << lv << " | " << rs.size() << " | " << inj << " | " << det << " | " << uns << " | "
               << worst << " | " << med_max([](const Result& r) { return r.recover_s; }) << " | "
               << med_max([](const Result& r) { return r.rms_after_um; }) << " |\n";
            std::printf("%-16s %-14s seeds %d: injected %ld, detected %ld (restarts %ld), unsafe ticks %ld, worst to safe %.0f ms\n",
                        K.name, lv, static_cast<int>(rs.size()), inj, det, restarts, uns, worst);
            std::fflush(stdout);
        }
    }
    if (!table.empty()) std::ofstream(table) << md.str();
    std::printf("%s", md.str().c_str());
    std::printf("fault campaign: %d unsafe ticks, %d failed cases\n", total_unsafe, failed_cases);
    return total_unsafe == 0 && failed_cases == 0 ? 0 : 1;
}
