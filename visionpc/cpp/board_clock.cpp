#include "board_clock.h"

#include <algorithm>
#include <cmath>

namespace magmpc::link {

void BoardClock::observe(double host_ms, double board_ms) {
    samples_.push_back({host_ms, board_ms});
    while (samples_.size() > window_) samples_.pop_front();
    fit();
}

void BoardClock::fit() {
    const std::size_t n = samples_.size();
    if (n < 2 || samples_.back().host - samples_.front().host < 1000.0) return;  // too short a baseline: rate 1
    double mh = 0, mb = 0;
    for (const auto& s : samples_) {
        mh += s.host;
        mb += s.board;
    }
    mh /= static_cast<double>(n);
    mb /= static_cast<double>(n);
    double shh = 0, shb = 0;
    for (const auto& s : samples_) {
        shh += (s.host - mh) * (s.host - mh);
        shb += (s.host - mh) * (s.board - mb);
    }
    if (shh <= 0) return;
    rate_ = shb / shh;
    // the slope's spread from the residuals (the delays' jitter): how far off the carried bounds may be
    double sse = 0;
    for (const auto& s : samples_) {
        const double r = s.board - (mb + rate_ * (s.host - mh));
        sse += r * r;
    }
    rate_spread_ = n > 2 ? std::sqrt(sse / static_cast<double>(n - 2) / shh) : 0.0;
}

std::uint32_t BoardClock::board_now(double host_ms) const {
    if (samples_.empty()) return 0;
    double best = -1e300;
    const std::size_t from = samples_.size() > recent_ ? samples_.size() - recent_ : 0;
    for (std::size_t i = from; i < samples_.size(); ++i) {
        const Sample& s = samples_[i];
        // the lower bound carried at the rate (forward, or back to an earlier host time: a bound either way), less
        // three spreads of the rate over the carry
        const double carry = host_ms - s.host;
        best = std::max(best, s.board + rate_ * carry - 3.0 * rate_spread_ * std::abs(carry));
    }
    return static_cast<std::uint32_t>(std::max(0.0, std::floor(best)));
}

}  // namespace magmpc::link
