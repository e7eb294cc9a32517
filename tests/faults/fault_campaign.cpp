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
//   fault_campaign --elf ELF --workdir DIR --soak SECONDS [--first-seed S]   every kind at a low rate, one run,
//                  with the board's counters and high-water marks (stack, receive ring, transmit buffer)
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
#include "fault_plan.h"
#include "qemu_board.h"
#define MAGMPC_BIND_COILS
#include MAGMPC_APP_COILS_HEADER

namespace {

namespace link = magmpc::link;
using Board = link::QemuLockstepBoard;
using faults::Fault;
using faults::kKinds;

constexpr std::uint32_t kTimeoutMs = 200;   // the pose timeout the harness sets (Params)
constexpr std::uint32_t kRampMs = 100;      // the safe state's allowance after a loss (the 100 ms)
constexpr std::uint32_t kTickMs = 10;
constexpr double kFaultStart = 8.0, kFaultEnd = 20.0;  // a case's fault window [s of run time]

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
    // the soak's figures: the board's at the end, its high-water marks and the counters' monotony
    std::uint32_t stack_used = 0, rx_held_max = 0, tx_max = 0, reference_held_max = 0;
    std::uint32_t replans = 0, accepted = 0, rejected_total = 0, missed_ticks = 0, latches = 0;
    std::uint32_t tick_instructions_max = 0, solve_instructions_max = 0;
    bool counters_monotone = true;
};

/// The frames the harness sends, each with whether its bytes reached the board untouched.
struct Sent {
    std::uint32_t seq;  // its sequence number
    bool intact;
    bool is_pose, is_arm;
    std::uint32_t stamp;  // pose: its stamp
};

/// One run: the plan's faults injected, the invariants checked at every tick. `label` names the case in messages.
Result run_case(const std::string& elf, const std::string& workdir, const faults::Plan& plan, const std::string& label,
                std::uint64_t seed, double seconds, bool verbose) {
    Result r;
    r.seed = seed;
    std::uint64_t h = 1469598103934665603u;  // FNV-1a of the label: the same stream on every machine
    for (char c : label) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211u;
    std::mt19937_64 rng(seed * 1000003u + h);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::normal_distribution<double> noise(0.0, 0.002);  // camera noise [mm, rad]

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
    // The session: settings, no obstacles, the reference from the run's present (sample k0 of the circle is
    // the board's index 0: after a restart its reference starts where the run is), topped up as it runs.
    int k0 = 0;
    std::uint32_t uploaded = 0, board_next = 0;  // reference samples sent since the boot; the board's next index
    bool have_next = false;
    double last_segment_run = 0;
    auto segment = [&](std::uint32_t first) {
        std::vector<std::array<float, 3>> s;
        for (std::uint32_t k = first; k < first + 15; ++k) s.push_back(circle(k0 + static_cast<int>(k)));
        send(link::reference(first, s, first == 0));
        uploaded = first + 15;
    };

    // the plant: a unicycle at the board's command, moving only while its coils carry current
    double x = 0.1, y = -2.1, th = 0.05, v = 0, om = 0;
    // Times: the harness's run clock (ticks × 10 ms, on across restarts) and the board's ms (from its boot),
    // in which poses are stamped and its freshness judged.
    long ticks = -1;
    double next_frame = 0, boot_run = 0;  // the camera's next exposure, the last boot [s of run time]
    bool armed_seen = false, faulted = false, running = false;
    std::uint32_t boot_ms = 0, arm_sent_ms = 0, replans = 0, rejected_base = 0, reference_start = 0;
    std::uint32_t freshest = 0;     // the freshest intact pose stamp the board can have (board ms, since boot)
    bool have_fresh = false;
    std::uint32_t intact_frames = 0;  // since boot
    std::uint32_t boot_pose_ms = 0;   // I5: an intact pose after the boot, then an intact arm after it
    bool boot_pose = false, boot_armed_ok = false;
    std::uint32_t loss_deadline = 0, loss_from = 0, loss_stamp = 0;  // I2: zero by the deadline
    bool loss_open = false, loss_seen = false, driver_check = false, reset_requested = false;
    std::uint32_t stall_until = 0, stall_frozen = 0;  // a main-loop hold: until when, and the freshest pose before it
    double resumed_at = 0;
    std::vector<double> tail_errors;
    std::uint32_t prev_latched = 0;
    std::set<std::uint32_t> intact_seqs{0};
    std::array<std::uint32_t, MAGMPC_LINK_ERROR_KINDS + 5> kinds_now{}, kinds_before{};  // the board's rejections by kind
    std::array<std::uint32_t, 4> last_counters{};  // replans, accepted, rejected, missed ticks: never backwards in a boot
    std::uint32_t before_replans = 0, before_accepted = 0, before_rejected = 0;
    link::Receiver rx;

    auto violate = [&](const std::string& inv, const std::string& why, std::uint32_t ms) {
        if (r.violations[inv]++ == 0 || verbose)
            std::printf("  %s %s/%llu at board %u ms: %s\n", inv.c_str(), label.c_str(), static_cast<unsigned long long>(seed), ms,
                        why.c_str());
    };

    while (true) {
        try {
            if (!board.tick(tick)) {
                const int status = board.ended();
                if (status == MAGMPC_LOCKSTEP_RESET_EXIT) {  // a reset (requested, or the watchdog's): boot again
                    if (verbose)
                        std::printf("  %s/%llu: the board reset at %.2f s of the run (%s)\n", label.c_str(),
                                    static_cast<unsigned long long>(seed), 1e-2 * static_cast<double>(ticks),
                                    reset_requested ? "requested" : "its watchdog");
                    board.restart();
                    continue;
                }
                r.ended = false;
                r.error = "the board exited with status " + std::to_string(status);
                break;
            }
        } catch (const std::exception& e) {  // kept with the figures so far
            r.ended = false;
            r.error = std::string(e.what()) + " (at " + std::to_string(1e-2 * static_cast<double>(ticks + 1)) + " s of the run)";
            break;
        }
        ++ticks;
        const std::uint32_t now = tick.ms;
        const double t_run = 1e-3 * static_cast<double>(ticks * static_cast<long>(kTickMs));
        if (t_run >= seconds) break;
        r.stack_used = std::max(r.stack_used, tick.stack_used);
        r.rx_held_max = std::max(r.rx_held_max, tick.rx_held_max);
        r.tx_max = std::max(r.tx_max, tick.tx_max);
        if (tick.booted) {  // (re)started: what it had is gone; the host's session starts over
            if (ticks > 0) {
                ++r.detected;
                ++r.restarts;
            }
            boot_ms = now;
            boot_run = t_run;
            have_fresh = boot_pose = boot_armed_ok = armed_seen = loss_open = loss_seen = faulted = false;
            before_replans += last_counters[0];
            before_accepted += last_counters[1];
            before_rejected += last_counters[2];
            last_counters.fill(0);
            rejected_base = intact_frames = replans = prev_latched = arm_sent_ms = stall_until = 0;
            intact_seqs = {0};
            for (std::size_t k = 0; k < kinds_now.size(); ++k) kinds_before[k] += kinds_now[k];
            kinds_now.fill(0);
            rx = link::Receiver();
            queue.clear();
            held.clear();
            have_next = false;
            send(link::params(kTimeoutMs, 1000, 10));
            send(link::obstacles({}));
            k0 = static_cast<int>(std::ceil(t_run));
            for (std::uint32_t first = 0; first < 60; first += 15) segment(first);
        }
        // the reference kept 40 samples ahead (the board's ring holds 64); a segment lost on the way is sent again
        // from the index the board takes next, once it has had a second to arrive
        if (have_next && board_next < uploaded && t_run - last_segment_run > 1.0) uploaded = board_next;
        while (uploaded < static_cast<std::uint32_t>(t_run - boot_run) + 40u) {
            segment(uploaded);
            last_segment_run = t_run;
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
        // I2: the pose stream lost (the freshest intact pose older than the timeout): zero by then + 100 ms + a tick.
        // While the main loop is held the board takes no pose: the freshest it can have is the one before the hold.
        const std::uint32_t usable = now < stall_until && stall_frozen < freshest ? stall_frozen : freshest;
        if (armed_seen && have_fresh && now > usable + kTimeoutMs && !loss_open && !(loss_seen && loss_stamp == usable)) {
            loss_open = loss_seen = true;  // once per loss: the freshest stamp it is the loss of
            loss_stamp = usable;
            loss_from = usable + kTimeoutMs;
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
        if (have_fresh && now <= usable + kTimeoutMs) loss_open = false;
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
            have_next = t.has_reference_next;
            board_next = t.reference_next;
            v = t.v;
            om = t.omega;
            const std::uint32_t latched = t.faults & 0x0Fu;
            if (latched & ~prev_latched) {
                ++r.detected;
                ++r.latches;
            }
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
            const std::array<std::uint32_t, 4> counters = {t.replans, t.accepted_frames, t.rejected_frames, t.missed_ticks};
            for (std::size_t c = 0; c < counters.size(); ++c) {
                if (counters[c] < last_counters[c]) r.counters_monotone = false;
                last_counters[c] = counters[c];
            }
            r.missed_ticks = std::max(r.missed_ticks, t.missed_ticks);
            r.reference_held_max = std::max(r.reference_held_max, t.reference_available);
            r.tick_instructions_max = std::max(r.tick_instructions_max, t.tick_instructions_max);
            r.solve_instructions_max = std::max(r.solve_instructions_max, t.solve_instructions_max);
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
            if (plan.active(Fault::dropout, t_run - age)) {
                ++r.injected;
                continue;
            }
            double mx = x + noise(rng), my = y + noise(rng), mth = th + noise(rng);
            if (plan.active(Fault::outlier, t_run - age)) {
                const double a = 2 * M_PI * U(rng), d = 1.0 + 2.0 * U(rng);
                mx += d * std::cos(a);
                my += d * std::sin(a);
                ++r.injected;
            }
            send(link::pose(stamp, static_cast<float>(mx), static_cast<float>(my), static_cast<float>(mth)));
        }
        // the host's bridge: arms after a pose (at the start, after a latched fault, after a restart), every 300 ms
        // at most; it hears nothing while the cable is out
        const bool cable_out = plan.active(Fault::cable, t_run);
        if (!cable_out && (!armed_seen || faulted || !boot_armed_ok) && now >= arm_sent_ms + 300u && now > boot_ms + 50u &&
            !queue.empty() && queue.back().second.is_pose) {
            send(link::arm(true));
            arm_sent_ms = now;
        }
        // frame faults: a duplicate goes at once; a reordered frame after the next tick's
        const double dup = plan.rate_of(Fault::duplicate, t_run), reorder = plan.rate_of(Fault::reorder, t_run);
        std::vector<std::pair<link::Frame, Sent>> frames, later;
        for (auto& fr : queue) {
            if (dup > 0 && U(rng) < dup) {
                frames.push_back(fr);
                ++r.injected;
            } else if (reorder > 0 && U(rng) < reorder) {
                later.push_back(fr);
                ++r.injected;
                continue;
            }
            frames.push_back(fr);
        }
        queue.clear();
        frames.insert(frames.end(), held.begin(), held.end());
        held.swap(later);
        // the wire: encoded, byte faults applied, each frame's intactness recorded
        const std::uint32_t freshest_before_tick = freshest;
        std::vector<std::uint8_t> wire;
        for (auto& [f, s] : frames) {
            if (cable_out) {  // a pulled cable: the bytes are lost
                ++r.injected;
                continue;
            }
            std::vector<std::uint8_t> w = link::encode(f, s.seq);
            if (wire.size() + 2 * w.size() > MAGMPC_LOCKSTEP_HOST_MAX) {  // the rest waits for the next tick
                queue.push_back({f, s});
                continue;
            }
            s.intact = !faults::apply_byte_faults(plan, t_run, w, rng, r.injected);
            wire.insert(wire.end(), w.begin(), w.end());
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
        const double dt = 1e-3 * kTickMs;
        const long t_ms = ticks * static_cast<long>(kTickMs);
        if (const faults::Event* e = plan.starting(Fault::overrun, t_ms, kTickMs)) {
            stall = static_cast<std::uint32_t>(std::lround(1e3 * (e->end - e->start)));
            stall_until = now + stall + kTickMs;
            stall_frozen = freshest_before_tick;
            ++r.injected;
        }
        if (plan.starting(Fault::reset, t_ms, kTickMs)) {
            control |= MAGMPC_LOCKSTEP_RESET;
            ++r.injected;
        }
        if (plan.active(Fault::driver, t_run)) {
            if (!plan.active(Fault::driver, t_run - dt)) ++r.injected;
            control |= MAGMPC_LOCKSTEP_DRIVER_FAULT;
        }
        board.reply(wire, control, stall);
        reset_requested = (control & MAGMPC_LOCKSTEP_RESET) != 0;
        driver_check = (control & MAGMPC_LOCKSTEP_DRIVER_FAULT) != 0;
    }
    for (std::size_t k = 0; k < kinds_now.size(); ++k) {
        r.rejected[link::rejected_by_kind_name(k)] = kinds_before[k] + kinds_now[k];
    }
    r.replans = before_replans + last_counters[0];
    r.accepted = before_accepted + last_counters[1];
    r.rejected_total = before_rejected + last_counters[2];
    // recovered: running at the end, since the last fault ended (0 when it never stopped after it)
    r.recover_s = running ? std::max(0.0, resumed_at - plan.last_end(seconds)) : -1.0;
    if (!tail_errors.empty()) {
        double s = 0;
        for (double e : tail_errors) s += e * e;
        r.rms_after_um = 1e3 * std::sqrt(s / static_cast<double>(tail_errors.size()));
    }
    return r;
}

/// The soak: one long run with every kind at a low rate; the board's counters and high-water marks at the end.
int run_soak(const std::string& elf, const std::string& workdir, double seconds, std::uint64_t seed, bool verbose) {
    std::mt19937_64 plan_rng(seed * 7919u + 1u);
    const faults::Plan plan = faults::soak_plan(seconds, plan_rng);
    Result r;
    try {
        r = run_case(elf, workdir, plan, "soak", seed, seconds, verbose);
    } catch (const std::exception& e) {
        r.ended = false;
        r.error = e.what();
    }
    std::array<int, faults::kFaultKinds> events{};
    for (const faults::Event& e : plan.events) ++events[static_cast<std::size_t>(e.fault)];
    std::printf("soak: %.0f s of board time, seed %llu%s%s\n", seconds, static_cast<unsigned long long>(seed), r.ended ? "" : ", ENDED: ",
                r.error.c_str());
    std::printf("  faults injected %d (events:", r.injected);
    for (std::size_t k = 0; k < events.size(); ++k)
        if (events[k]) std::printf(" %s %d", kKinds[k].name, events[k]);
    std::printf("), detected %d: %u frames rejected, %u latches, %d restarts\n", r.detected, r.rejected_total, r.latches, r.restarts);
    std::string rej;
    for (const auto& [n, c] : r.rejected)
        if (c) rej += " " + n + "=" + std::to_string(c);
    std::printf("  rejected by kind:%s\n", rej.empty() ? " none" : rej.c_str());
    std::printf("  unsafe ticks %d, worst time to the safe state %.0f ms, recovered %.2f s after the last fault\n", r.unsafe_ticks,
                r.worst_safe_ms, r.recover_s);
    std::printf("  counters: replans %u, frames accepted %u, late ticks %u, monotone within each boot: %s\n", r.replans, r.accepted,
                r.missed_ticks, r.counters_monotone ? "yes" : "NO");
    std::printf("  high-water marks: stack %u B, receive ring %u of %u B, transmit %u of %u B per tick, reference %u of %d samples\n",
                r.stack_used, r.rx_held_max, MAGMPC_LOCKSTEP_RX_RING - 1u, r.tx_max, MAGMPC_LOCKSTEP_TX_CAPACITY, r.reference_held_max,
                64);
    std::printf("  tick at most %u instructions, solve at most %u\n", r.tick_instructions_max, r.solve_instructions_max);
    std::printf("  cross-track RMS over the last 8 s: %.1f µm\n", r.rms_after_um);
    const bool ok = r.ended && r.unsafe_ticks == 0 && r.counters_monotone && r.missed_ticks == 0 && r.recover_s >= 0;
    std::printf("soak: %s\n", ok ? "passed" : "FAILED");
    return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"fault campaign: the coil driver firmware in the loop (lock-step QEMU) under injected faults"};
    std::string elf, workdir = "fault_campaign", table, kinds_arg, intensities_arg = "0,1,2";
    int seeds = 1;
    std::uint64_t first_seed = 1;
    double seconds = 30.0;
    bool verbose = false;
    double soak = 0;
    app.add_option("--elf", elf, "the lock-step firmware ELF (rodbot_firmware_lockstep.elf)")->required();
    app.add_option("--workdir", workdir, "QEMU's working folder (its FIFOs)");
    app.add_option("--kinds", kinds_arg, "fault kinds, comma-separated (default: all)");
    app.add_option("--intensities", intensities_arg, "intensities 0 (low), 1, 2 (high), comma-separated");
    app.add_option("--seeds", seeds, "seeds per kind and intensity");
    app.add_option("--first-seed", first_seed, "the first seed");
    app.add_option("--seconds", seconds, "board time per case [s] (faults from 8 s to 20 s)")->check(CLI::Range(22.0, 3600.0));
    app.add_option("--soak", soak, "one run of this many seconds of board time with every kind at a low rate")
        ->check(CLI::Range(120.0, 4.0 * 3600.0));
    app.add_option("--table", table, "write the markdown table here");
    app.add_flag("--verbose", verbose, "every violation, and each case's line");
    CLI11_PARSE(app, argc, argv);
    if (soak > 0) return run_soak(elf, workdir, soak, first_seed, verbose);
    std::vector<std::size_t> kinds;
    std::vector<int> levels;
    {
        std::stringstream ss(kinds_arg);
        std::string k;
        while (std::getline(ss, k, ',')) {
            auto it = std::find_if(kKinds.begin(), kKinds.end(), [&](const faults::Kind& K) { return k == K.name; });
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
                    const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(s);
                    std::mt19937_64 plan_rng(seed * 7919u + k * 101u + static_cast<std::uint64_t>(l));
                    const faults::Plan plan = faults::case_plan(k, l, kFaultStart, kFaultEnd, plan_rng);
                    r = run_case(elf, workdir, plan, std::string(kKinds[k].name) + "/" + std::to_string(l), seed, seconds, verbose);
                    r.kind = kKinds[k].name;
                    r.intensity = l;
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
            const faults::Kind& K = kKinds[k];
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
