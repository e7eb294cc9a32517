#include "fault_plan.h"

#include <algorithm>
#include <cmath>

namespace faults {

const std::array<Kind, kFaultKinds> kKinds = {{
    {Fault::bit_errors, "bit-errors", "host→board bits flipped at a bit-error rate", {1e-6, 1e-4, 1e-3}, "BER"},
    {Fault::drop_bytes, "drop-bytes", "host→board bytes lost", {1e-4, 1e-3, 1e-2}, "per byte"},
    {Fault::insert_bytes, "insert-bytes", "random bytes inserted host→board", {1e-4, 1e-3, 1e-2}, "per byte"},
    {Fault::cable, "cable-pulled", "the cable pulled: nothing either way", {0.05, 0.5, 2.0}, "s"},
    {Fault::duplicate, "duplicate-frames", "host frames sent twice", {0.05, 0.2, 0.5}, "per frame"},
    {Fault::reorder, "reorder-frames", "host frames held back a tick (after the next tick's)", {0.05, 0.2, 0.5}, "per frame"},
    {Fault::dropout, "pose-dropouts", "camera frames lost in bursts (every 2 s)", {3, 10, 30}, "frames"},
    {Fault::outlier, "pose-outliers", "camera frames mis-detected 1-3 mm off in bursts (every 2 s)", {1, 3, 10}, "frames"},
    {Fault::overrun, "overrun", "the main loop held (a solve over its budget; beyond 0.5 s the watchdog resets)", {0.1, 0.3, 3.0}, "s"},
    {Fault::reset, "reset", "board resets (as a watchdog's or a brown-out's)", {1, 2, 4}, "resets"},
    {Fault::driver, "driver-fault", "an amplifier's fault line held", {0.01, 0.2, 2.0}, "s"},
}};

bool Plan::active(Fault f, double t) const {
    for (const Event& e : events)
        if (e.fault == f && t >= e.start && t < e.end) return true;
    return false;
}

const Event* Plan::starting(Fault f, long t_ms, long dt_ms) const {
    for (const Event& e : events) {
        const long start = std::lround(1e3 * e.start);  // whole ms: a start falls in exactly one tick
        if (e.fault == f && start >= t_ms && start < t_ms + dt_ms) return &e;
    }
    return nullptr;
}

double Plan::last_end(double t) const {
    double last = 0;
    for (const Event& e : events)
        if (e.start <= t) last = std::max(last, std::min(e.end, t));
    bool rates = false;
    for (double r : rate) rates |= r > 0;
    if (rates && t >= window_start) last = std::max(last, std::min(t, window_end));
    return last;
}

Plan case_plan(std::size_t kind, int intensity, double window_start, double window_end, std::mt19937_64& rng) {
    const Kind& K = kKinds[kind];
    const double level = K.level[static_cast<std::size_t>(intensity)];
    std::uniform_real_distribution<double> U(0.0, 1.0);
    Plan p;
    p.window_start = window_start;
    p.window_end = window_end;
    switch (K.fault) {
        case Fault::bit_errors:
        case Fault::drop_bytes:
        case Fault::insert_bytes:
        case Fault::duplicate:
        case Fault::reorder: p.rate[static_cast<std::size_t>(K.fault)] = level; break;
        case Fault::cable:
        case Fault::overrun:
        case Fault::driver:  // held for `level` s, 3-5 s apart
            for (double t = window_start + U(rng); t + level < window_end; t += level + 3.0 + 2.0 * U(rng))
                p.events.push_back({K.fault, t, t + level});
            break;
        case Fault::reset: {
            const int n = static_cast<int>(level);
            for (int i = 0; i < n; ++i) {
                const double t = window_start + (window_end - window_start) * (i + U(rng)) / n;
                p.events.push_back({K.fault, t, t});
            }
            break;
        }
        case Fault::dropout:
        case Fault::outlier:  // `level` camera frames every 2 s
            for (double t = window_start + 2.0 * U(rng); t < window_end; t += 2.0) p.events.push_back({K.fault, t, t + level / 30.0});
            break;
    }
    return p;
}

Plan soak_plan(double seconds, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> U(0.0, 1.0);
    Plan p;
    p.window_start = 30.0;
    p.window_end = seconds - 30.0;
    p.rate[static_cast<std::size_t>(Fault::bit_errors)] = 1e-6;
    p.rate[static_cast<std::size_t>(Fault::drop_bytes)] = 1e-5;
    p.rate[static_cast<std::size_t>(Fault::insert_bytes)] = 1e-5;
    p.rate[static_cast<std::size_t>(Fault::duplicate)] = 0.01;
    p.rate[static_cast<std::size_t>(Fault::reorder)] = 0.01;
    auto every = [&](Fault f, double period, double length, double phase) {
        for (double t = p.window_start + phase + period * U(rng) * 0.5; t + length < p.window_end; t += period)
            p.events.push_back({f, t, t + length});
    };
    every(Fault::dropout, 60.0, 3 / 30.0, 0.0);
    every(Fault::outlier, 60.0, 1 / 30.0, 30.0);
    every(Fault::cable, 600.0, 0.5, 100.0);
    every(Fault::overrun, 600.0, 0.3, 400.0);
    every(Fault::driver, 900.0, 0.2, 250.0);
    for (double t = 1200.0; t < p.window_end; t += 1200.0) p.events.push_back({Fault::reset, t, t});
    std::sort(p.events.begin(), p.events.end(), [](const Event& a, const Event& b) { return a.start < b.start; });
    return p;
}

bool apply_byte_faults(const Plan& plan, double t, std::vector<std::uint8_t>& w, std::mt19937_64& rng, int& injected) {
    const double ber = plan.rate_of(Fault::bit_errors, t), drop = plan.rate_of(Fault::drop_bytes, t),
                 insert = plan.rate_of(Fault::insert_bytes, t);
    if (ber == 0 && drop == 0 && insert == 0) return false;
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::vector<std::uint8_t> o;
    bool touched = false;
    const std::size_t last = w.size() - 1;
    for (std::size_t i = 0; i < w.size(); ++i) {
        std::uint8_t b = w[i];
        const bool content = i > 0 && i < last;
        if (insert > 0 && U(rng) < insert) {  // before byte i: inside the frame unless before its first delimiter,
            const auto extra = static_cast<std::uint8_t>(rng());  // or a delimiter next to one (an empty frame)
            o.push_back(extra);
            touched |= i > 0 && !(extra == 0 && (i == 1 || i == last));
            ++injected;
        }
        if (drop > 0 && U(rng) < drop) {
            touched |= content;
            ++injected;
            continue;
        }
        if (ber > 0)
            for (int bit = 0; bit < 8; ++bit)
                if (U(rng) < ber) {
                    b = static_cast<std::uint8_t>(b ^ (1u << bit));
                    touched |= content;
                    ++injected;
                }
        o.push_back(b);
    }
    w.swap(o);
    return touched;
}

}  // namespace faults
