// The control application on the host HAL, as the tests drive it: the fixture of test_app.cpp and
// test_app_faults.cpp (virtual time, injected bytes, ticks and polls as the board runs them).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>

#include "link.h"

extern "C" {
#include <pb_encode.h>

#include "app.h"
#include "host_hal.h"
}

namespace apptest {

namespace link = magmpc::link;

class App : public ::testing::Test {
protected:
    void SetUp() override {
        magmpc_host_hal_init(hal_.get());
        magmpc_app_init(app_.get(), &hal_->hal);
    }
    void send(const link::Frame& f) { inject(link::encode(f, seq_++)); }
    void inject(const std::vector<std::uint8_t>& bytes) {
        ASSERT_EQ(magmpc_host_hal_inject(hal_.get(), bytes.data(), bytes.size()), bytes.size());
    }
    /// Advances board time by `ms`, ticking every 10 ms and polling in between, as the board does.
    void run(std::uint32_t ms) {
        for (std::uint32_t t = 0; t < ms; t += 10) {
            hal_->now_ms += 10;
            magmpc_app_tick(app_.get());
            magmpc_app_poll(app_.get());
            check_outputs();
        }
    }
    /// Polls until every injected byte has been read.
    void drain() {
        while (hal_->rx_head != hal_->rx_tail) magmpc_app_poll(app_.get());
    }
    void check_outputs() const {
        for (int e = 0; e < MAGMPC_HAL_COILS; ++e) {
            ASSERT_TRUE(std::isfinite(hal_->currents[e]));
            ASSERT_LE(std::abs(hal_->currents[e]), 8.0f);
        }
    }
    std::uint32_t faults() const { return magmpc_app_faults(app_.get()) & 0x0Fu; }
    magmpc_controller_command command() const { return magmpc_controller_get_command(&app_->ctl); }
    float pose_x() const {
        magmpc_controller_pose p{};
        EXPECT_TRUE(magmpc_controller_get_pose(&app_->ctl, &p));
        return p.x;
    }
    double max_current() const {
        double m = 0;
        for (float c : hal_->currents) m = std::max(m, static_cast<double>(std::abs(c)));
        return m;
    }
    /// A straight reference along +x at 0.5 mm/s from (−2, 0), samples at 1 s.
    void send_line(std::uint32_t first, int count, bool restart) {
        for (int done = 0; done < count; done += 16) {
            std::vector<std::array<float, 3>> s;
            for (int i = done; i < std::min(count, done + 16); ++i)
                s.push_back({-2.0f + 0.5f * static_cast<float>(first + static_cast<std::uint32_t>(i)), 0.0f, 0.0f});
            send(link::reference(first + static_cast<std::uint32_t>(done), s, restart && done == 0));
        }
    }
    std::vector<link::Frame> board_frames() {
        link::Receiver rx;
        auto frames = rx.push(hal_->tx, hal_->tx_length);
        EXPECT_EQ(rx.rejected(), 0u) << "the board sent a malformed frame";
        return frames;
    }
    link::Frame last_telemetry() {
        const auto frames = board_frames();
        for (auto it = frames.rbegin(); it != frames.rend(); ++it)
            if (it->which_payload == magmpc_link_Frame_telemetry_tag) return *it;
        ADD_FAILURE() << "no telemetry";
        return {};
    }
    void arm_on_line() {
        send_line(0, 40, true);
        send(link::pose(0, -2.0f, 0.05f, 0.0f));
        send(link::arm(true));
        run(20);
    }

    std::unique_ptr<magmpc_host_hal> hal_ = std::make_unique<magmpc_host_hal>();
    std::unique_ptr<magmpc_app> app_ = std::make_unique<magmpc_app>();
    std::uint32_t seq_ = 1;
};

}  // namespace apptest
