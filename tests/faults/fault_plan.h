// What a fault case injects and when: the kinds of fault at their three intensities, a case's plan (one kind
// in the fault window) or the soak's (every kind at a low rate for the whole run), and the byte faults applied
// to one frame's wire bytes. Seeded: the same seed gives the same plan and the same faults.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <vector>

namespace faults {

enum class Fault { bit_errors, drop_bytes, insert_bytes, cable, duplicate, reorder, dropout, outlier, overrun, reset, driver };
constexpr std::size_t kFaultKinds = 11;

struct Kind {
    Fault fault;
    const char* name;
    const char* what;
    std::array<double, 3> level;  // at intensity 0, 1, 2: a rate, a duration [s] or a count
    const char* unit;
};
extern const std::array<Kind, kFaultKinds> kKinds;

/// One fault in time [s of run time]: a burst, a cable pull, a hold of the main loop, a reset (end = start), a
/// raised fault line.
struct Event {
    Fault fault;
    double start, end;
};

struct Plan {
    double window_start = 0, window_end = 0;    // where the rates apply
    std::array<double, kFaultKinds> rate{};     // per bit, byte or frame, for the rate kinds
    std::vector<Event> events;                  // for the event kinds, in time order
    double rate_of(Fault f, double t) const {
        return t >= window_start && t < window_end ? rate[static_cast<std::size_t>(f)] : 0.0;
    }
    /// Within an event of that kind at t.
    bool active(Fault f, double t) const;
    /// An event of that kind starts in [t, t + dt) [ms of run time].
    const Event* starting(Fault f, long t_ms, long dt_ms) const;
    /// The end of the last fault that began before t (the rates' window counts to t while it lasts).
    double last_end(double t) const;
};

/// One kind at one intensity between window_start and window_end.
Plan case_plan(std::size_t kind, int intensity, double window_start, double window_end, std::mt19937_64& rng);

/// Every kind at a low rate from 30 s to 30 s before the end: bit errors 1e-6, dropped and inserted bytes 1e-5,
/// duplicated and reordered frames 1 %, a 3-frame dropout and a 1-frame outlier a minute, a 0.5 s cable pull
/// and a 0.3 s hold of the main loop every 10 minutes, a 0.2 s amplifier fault every 15, a reset every 20.
Plan soak_plan(double seconds, std::mt19937_64& rng);

/// Applies the plan's byte faults at t to one frame's wire bytes (each frame starts and ends with a
/// delimiter). Returns whether a byte between the delimiters was touched: a frame whose delimiter alone was
/// lost or flipped may still arrive, so it counts as intact (the bound the invariants need). `injected`
/// counts the faults.
bool apply_byte_faults(const Plan& plan, double t, std::vector<std::uint8_t>& wire, std::mt19937_64& rng, int& injected);

}  // namespace faults
