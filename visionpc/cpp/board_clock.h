// The board's clock as the vision PC sees it: from the telemetry's board time and the host time each frame
// arrived, an estimate of the board's time now that is never ahead of the board (a pose stamped with it is in
// the board's past by construction), whatever the board's crystal drift and the link's latency jitter.
//
// A frame sent at board time b arrives at host time h after a delay d ≥ 0, so b is a lower bound of the board's
// time at h. The rate (board ms per host ms) is the least-squares slope of b over h in a window of frames; the
// board's time at host time t is then the largest of the recent lower bounds carried forward at that rate,
// b_i + rate·(t − h_i) — the frame of least delay wins (the minimum-delay filter of NTP and PTP estimators),
// and a frame only a few hundred ms old is carried forward, so an error of the rate costs little. A margin
// keeps the estimate behind the board by the rate's uncertainty over that carry.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>

namespace magmpc::link {

class BoardClock {
public:
    /// window: frames of the rate's fit; recent: frames whose lower bounds are carried forward.
    explicit BoardClock(std::size_t window = 64, std::size_t recent = 8) : window_(window), recent_(recent) {}
    /// A telemetry frame stamped board_ms that arrived at host_ms.
    void observe(double host_ms, double board_ms);
    /// The board's time at host time host_ms (0 before any frame): never ahead of the board.
    std::uint32_t board_now(double host_ms) const;

private:
    struct Sample {
        double host, board;
    };
    std::size_t window_, recent_;
    std::deque<Sample> samples_;
    // Until a second of frames gives a fit, the rate is taken anywhere in 1 ± 0.5 (three spreads of 1/6): an
    // emulated board under load runs 10–20 % off, a crystal a few tens of ppm.
    double rate_ = 1.0, rate_spread_ = 0.5 / 3.0;
    void fit();
};

}  // namespace magmpc::link
