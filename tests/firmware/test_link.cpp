// The vision PC's link library apart from the serial line: the fault bits by the protocol's names, and the
// board's clock the bridge stamps poses with (label firmware).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>

#include "board_clock.h"
#include "link.h"

namespace {

// The names and bits of the .proto's enum Fault, which the board's bits are (firmware/app/app.h); the Python
// side names them the same (tests/python/test_framing.py).
TEST(Link, FaultBitsByTheProtocolsNames) {
    EXPECT_EQ(magmpc::link::fault_names(0), "none");
    EXPECT_EQ(magmpc::link::fault_names(1), "FAULT_POSE_TIMEOUT");
    EXPECT_EQ(magmpc::link::fault_names(1 | 2 | 4), "FAULT_POSE_TIMEOUT|FAULT_COILS|FAULT_SOLVER");
    EXPECT_EQ(magmpc::link::fault_names(16), "FLAG_REFERENCE_END");
    EXPECT_EQ(magmpc::link::fault_names(8 | 2), "FAULT_COILS|FAULT_DRIVER");
    EXPECT_EQ(magmpc::link::fault_names(32 | 2), "FAULT_COILS|bit 5");
}

TEST(Link, RejectionKindsByTelemetrysIndex) {  // the link's 7, then the application's 5 (firmware/app/app.h)
    EXPECT_STREQ(magmpc::link::rejected_by_kind_name(0), "oversize");
    EXPECT_STREQ(magmpc::link::rejected_by_kind_name(3), "crc");
    EXPECT_STREQ(magmpc::link::rejected_by_kind_name(7), "range");
    EXPECT_STREQ(magmpc::link::rejected_by_kind_name(11), "outlier");
    EXPECT_STREQ(magmpc::link::rejected_by_kind_name(12), "?");
}

/// The board's clock seen through telemetry every 100 ms of host time, its crystal at `rate` × the host's, each
/// frame delayed 1 ms + a jitter of up to 20 ms (every 13th up to 80 ms): the estimate is never ahead of the
/// board, and once 2 s of frames are in, at most `lag_ms` behind. Returns the largest lag seen after 2 s.
double clock_lag(double rate, double lag_ms) {
    magmpc::link::BoardClock clock;
    std::uint32_t lcg = 12345;
    auto uniform = [&] {
        lcg = lcg * 1664525u + 1013904223u;
        return static_cast<double>(lcg >> 8) / 16777216.0;
    };
    auto board = [&](double host) { return 1000.0 + rate * host; };
    double worst = 0;
    for (int i = 0; i < 300; ++i) {
        const double sent = 100.0 * i;
        const double delay = 1.0 + (i % 13 == 0 ? 80.0 : 20.0) * uniform();
        clock.observe(sent + delay, std::floor(board(sent)));
        for (int q = 0; q < 4; ++q) {
            const double t = sent + delay + 100.0 * uniform();
            const double est = clock.board_now(t), truth = board(t);
            EXPECT_LE(est, truth) << "rate " << rate << ", frame " << i << ": a stamp in the board's future";
            if (sent >= 2000.0) {
                worst = std::max(worst, truth - est);
                EXPECT_LE(truth - est, lag_ms) << "rate " << rate << ", frame " << i;
            }
        }
    }
    return worst;
}

// The offset and the drift of the board's clock (BoardClock, the bridge's stamps): at a board crystal 15 % slow
// or fast, as an emulated board runs on a loaded machine, and at the same rate as the host.
TEST(BoardClock, NeverAheadOfTheBoardAtAnyDriftAndCloseBehindIt) {
    for (const double rate : {0.85, 1.0, 1.15}) {
        const double worst = clock_lag(rate, 18.0);  // measured: 10.9, 12.9 and 15.8 ms
        EXPECT_GT(worst, 0.0) << rate;
        std::cout << "BoardClock at rate " << rate << ": at most " << worst << " ms behind the board\n";
    }
}

}  // namespace
