// The control application on the host HAL under faults (label firmware): the amplifiers' fault line, and a
// stream of good and bad frames counted the same however its bytes arrive.
#include "app_fixture.h"

namespace {

namespace link = magmpc::link;
using apptest::App;

TEST_F(App, TheAmplifiersFaultLineReleasesEveryCoilAtOnceAndLatchesUntilRearmed) {
    arm_on_line();
    send(link::pose(hal_->now_ms, -2.0f, 0.05f, 0.0f));
    run(50);
    ASSERT_GT(max_current(), 0.1);
    hal_->coil_fault = 1;
    hal_->now_ms += 10;
    magmpc_app_tick(app_.get());  // the tick that sees the line: zero in it, no ramp
    EXPECT_EQ(max_current(), 0.0);
    EXPECT_TRUE(faults() & MAGMPC_APP_FAULT_DRIVER);
    hal_->coil_fault = 0;  // the line falls: the latch holds until the host arms again
    for (int i = 0; i < 5; ++i) {
        send(link::pose(hal_->now_ms, -2.0f, 0.05f, 0.0f));
        run(30);
    }
    EXPECT_TRUE(faults() & MAGMPC_APP_FAULT_DRIVER);
    EXPECT_EQ(max_current(), 0.0);
    EXPECT_TRUE(last_telemetry().payload.telemetry.faults & MAGMPC_APP_FAULT_DRIVER);
    hal_->coil_fault = 1;  // armed again while the line is still up: latched again at the next tick
    send(link::pose(hal_->now_ms, -2.0f, 0.05f, 0.0f));
    send(link::arm(true));
    run(30);
    EXPECT_TRUE(faults() & MAGMPC_APP_FAULT_DRIVER);
    EXPECT_EQ(max_current(), 0.0);
    hal_->coil_fault = 0;
    send(link::pose(hal_->now_ms, -2.0f, 0.05f, 0.0f));
    send(link::arm(true));
    run(50);
    EXPECT_EQ(faults(), 0u);
    EXPECT_GT(max_current(), 0.1);
}

/// Good and bad frames in one stream (the end-to-end test's five bad ones among poses), fed in every chunk
/// size, split at every byte into two, and in 200 random chunkings, with polls and ticks between the chunks:
/// the board's counts by kind are the same every time.
TEST_F(App, ABadStreamIsCountedTheSameInEveryChunking) {
    std::vector<std::uint8_t> stream;
    std::uint32_t seq = 1;
    auto add = [&](const std::vector<std::uint8_t>& w) { stream.insert(stream.end(), w.begin(), w.end()); };
    for (int i = 0; i < 6; ++i) {
        add(link::encode(link::pose(0, 0.1f * static_cast<float>(i), 0.0f, 0.0f), seq++));
        switch (i) {
            case 0: {
                auto crc = link::encode(link::pose(0, 1, 1, 0), seq++);
                crc[4] = crc[4] == 0x55 ? 0x56 : 0x55;
                add(crc);
                break;
            }
            case 1: {
                auto cut = link::encode(link::pose(0, 1, 1, 0), seq++);
                cut.resize(6);
                cut.push_back(0);
                add(cut);
                break;
            }
            case 2: {
                link::Frame none;
                std::memset(&none, 0, sizeof none);
                add(link::encode(none, seq++));
                break;
            }
            case 3: add(link::encode(link::pose(0, std::nanf(""), 0, 0), seq++)); break;
            case 4: add(link::encode(link::obstacles({{0, 0, -1}}), seq++)); break;
            default: break;
        }
    }
    std::vector<std::uint32_t> want;
    auto feed = [&](const std::vector<std::size_t>& cuts) {
        magmpc_host_hal_init(hal_.get());
        magmpc_app_init(app_.get(), &hal_->hal);
        app_->ctl.settings.gate_position = 0;
        std::size_t from = 0;
        for (std::size_t to : cuts) {
            inject(std::vector<std::uint8_t>(stream.begin() + static_cast<long>(from), stream.begin() + static_cast<long>(to)));
            drain();
            hal_->now_ms += 10;
            magmpc_app_tick(app_.get());
            from = to;
        }
        std::vector<std::uint32_t> got(app_->rejected_by_kind, app_->rejected_by_kind + MAGMPC_APP_REJECT_KINDS);
        got.push_back(app_->accepted_frames);
        return got;
    };
    want = feed({stream.size()});
    EXPECT_EQ(want[-MAGMPC_LINK_ERR_CRC - 1], 1u);
    EXPECT_EQ(want[-MAGMPC_LINK_ERR_COBS - 1], 1u);
    EXPECT_EQ(want[-MAGMPC_LINK_ERR_TYPE - 1], 1u);
    EXPECT_EQ(want[MAGMPC_APP_REJECT_RANGE], 2u);
    EXPECT_EQ(want.back(), 6u);
    for (std::size_t size = 1; size < stream.size(); ++size) {
        std::vector<std::size_t> cuts;
        for (std::size_t c = size; c < stream.size(); c += size) cuts.push_back(c);
        cuts.push_back(stream.size());
        ASSERT_EQ(feed(cuts), want) << "chunks of " << size;
    }
    for (std::size_t at = 1; at < stream.size(); ++at) ASSERT_EQ(feed({at, stream.size()}), want) << "split at " << at;
    std::mt19937 rng(29);
    for (int r = 0; r < 200; ++r) {
        std::vector<std::size_t> cuts;
        for (std::size_t c = 1 + rng() % 40; c < stream.size(); c += 1 + rng() % 40) cuts.push_back(c);
        cuts.push_back(stream.size());
        ASSERT_EQ(feed(cuts), want) << "random chunking " << r;
    }
}

}  // namespace
