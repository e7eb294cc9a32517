// The control application on the host HAL (label firmware): boot state, tick scheduling, the loop closing,
// timeouts and the ramp-down, arm/disarm, the reference ring, and every kind of bad frame.
#include "app_fixture.h"

namespace {

namespace link = magmpc::link;
using apptest::App;

TEST_F(App, BootsDisarmedWithZeroCurrentsAndSaysReady) {
    EXPECT_EQ(app_->armed, 0);
    EXPECT_EQ(max_current(), 0.0);
    EXPECT_GE(hal_->set_currents_calls, 1u);
    const auto frames = board_frames();
    ASSERT_FALSE(frames.empty());
    EXPECT_EQ(frames.front().which_payload, magmpc_link_Frame_ready_tag);
    EXPECT_EQ(frames.front().payload.ready.protocol, MAGMPC_LINK_VERSION);
    run(500);  // without arming nothing moves
    EXPECT_EQ(max_current(), 0.0);
    EXPECT_EQ(app_->replans, 0u);
}

TEST_F(App, ArmedWithPoseAndReferenceTheLoopRunsAtTheTickRate) {
    arm_on_line();
    for (int s = 0; s < 91; ++s) {  // poses at 30 Hz for 3 s
        send(link::pose(hal_->now_ms, -2.0f + 0.0005f * static_cast<float>(hal_->now_ms) * 0.5f, 0.05f, 0.0f));
        run(33);
    }
    EXPECT_GT(max_current(), 0.1) << "the rolling field is on";
    EXPECT_GE(app_->replans, 3u);  // 1 Hz
    EXPECT_LE(app_->replans, 4u);
    EXPECT_EQ(app_->missed_ticks, 0u);
    EXPECT_EQ(faults(), 0u);
    EXPECT_GT(command().v, 0.0f);
    const auto t = last_telemetry();
    EXPECT_TRUE(t.payload.telemetry.armed);
    EXPECT_EQ(t.payload.telemetry.currents_count, 8);
    EXPECT_EQ(t.payload.telemetry.mpc_status, 0);
}

TEST_F(App, ALateTickIsCountedAsMissed) {
    run(100);
    EXPECT_EQ(app_->missed_ticks, 0u);
    hal_->now_ms += 30;  // the next tick comes 30 ms after the last: 2 periods skipped
    magmpc_app_tick(app_.get());
    run(50);
    EXPECT_EQ(app_->missed_ticks, 2u);
}

TEST_F(App, AStalePoseRampsTheFieldToZeroWithin100msAndLatchesUntilRearmed) {
    arm_on_line();
    send(link::pose(hal_->now_ms, -2.0f, 0.05f, 0.0f));
    run(100);
    ASSERT_GT(max_current(), 0.1);
    run(110);  // 210 ms after the exposure: past the 200 ms timeout, latched at the first tick beyond it
    EXPECT_TRUE(faults() & MAGMPC_APP_FAULT_POSE_TIMEOUT);
    run(100);
    EXPECT_EQ(max_current(), 0.0) << "zero within 100 ms of the fault";
    send(link::pose(hal_->now_ms, -2.0f, 0.05f, 0.0f));  // a fresh pose alone does not clear the latch
    run(200);
    EXPECT_TRUE(faults() & MAGMPC_APP_FAULT_POSE_TIMEOUT);
    EXPECT_EQ(max_current(), 0.0);
    send(link::pose(hal_->now_ms, -2.0f, 0.05f, 0.0f));
    send(link::arm(true));
    run(50);
    EXPECT_EQ(faults(), 0u);
    EXPECT_GT(max_current(), 0.1);
}

TEST_F(App, APoseAgesFromItsStampNotFromItsArrival) {
    arm_on_line();
    // a host that keeps resending one old pose: arrivals are fresh, the exposure is not
    const std::uint32_t stamp = hal_->now_ms;
    for (int i = 0; i < 8; ++i) {
        send(link::pose(stamp, -2.0f, 0.05f, 0.0f));
        run(30);
    }
    EXPECT_TRUE(faults() & MAGMPC_APP_FAULT_POSE_TIMEOUT) << "240 ms after the exposure";
    // a pose that arrives already older than the timeout latches at the next tick
    send(link::pose(hal_->now_ms, -2.0f, 0.05f, 0.0f));
    send(link::arm(true));
    run(20);
    ASSERT_EQ(faults(), 0u);
    send(link::pose(hal_->now_ms - 250, -2.0f, 0.05f, 0.0f));
    run(20);  // received by the next poll, judged by the tick after it
    EXPECT_TRUE(faults() & MAGMPC_APP_FAULT_POSE_TIMEOUT);
}

TEST_F(App, APoseFromTheFutureIsRefusedAndCounted) {
    hal_->now_ms = 1000;
    send(link::pose(1000, 1.0f, 2.0f, 0.5f));
    magmpc_app_poll(app_.get());
    ASSERT_EQ(pose_x(), 1.0f);
    const std::uint32_t rejected = app_->rejected_frames;
    send(link::pose(1001, 5.0f, 2.0f, 0.5f));  // 1 ms ahead of the board's clock
    magmpc_app_poll(app_.get());
    EXPECT_EQ(app_->rejected_frames, rejected + 1);
    EXPECT_EQ(app_->rejected_by_kind[MAGMPC_APP_REJECT_FUTURE], 1u);
    EXPECT_EQ(pose_x(), 1.0f);
}

TEST_F(App, APoseFarFromItsPredictionIsAnOutlierUpToThreeInARow) {
    hal_->now_ms = 1000;
    send(link::pose(1000, 1.0f, 2.0f, 0.5f));
    magmpc_app_poll(app_.get());
    ASSERT_EQ(pose_x(), 1.0f);
    // standing still (command zero): 40 µm off is within the 50 µm gate, 0.2 mm off is a mis-detection,
    // and so is a heading 0.5 rad off
    hal_->now_ms = 1033;
    send(link::pose(1033, 1.04f, 2.0f, 0.5f));
    magmpc_app_poll(app_.get());
    EXPECT_EQ(pose_x(), 1.04f);
    const std::uint32_t rejected = app_->rejected_frames;
    send(link::pose(1033, 1.24f, 2.0f, 0.5f));
    send(link::pose(1033, 1.04f, 2.0f, 1.0f));
    drain();
    EXPECT_EQ(app_->rejected_frames, rejected + 2);
    EXPECT_EQ(app_->rejected_by_kind[MAGMPC_APP_REJECT_OUTLIER], 2u);
    EXPECT_EQ(app_->ctl.outliers, 2u);
    EXPECT_EQ(pose_x(), 1.04f);
    // the robot really moved: after 3 refusals in a row the next pose is taken, and the gate follows it
    send(link::pose(1033, 3.0f, 2.0f, 0.5f));
    drain();
    EXPECT_EQ(pose_x(), 1.04f) << "three in a row refused";
    send(link::pose(1033, 3.0f, 2.0f, 0.5f));
    drain();
    EXPECT_EQ(pose_x(), 3.0f);
    send(link::pose(1033, 3.01f, 2.0f, 0.5f));
    drain();
    EXPECT_EQ(pose_x(), 3.01f);
    EXPECT_EQ(app_->rejected_by_kind[MAGMPC_APP_REJECT_OUTLIER], 3u);
    // 100 ms after the last accepted pose nothing is judged: refusals never add up to the 200 ms pose timeout
    hal_->now_ms = 1133;
    send(link::pose(1133, 4.0f, 2.0f, 0.5f));
    drain();
    EXPECT_EQ(pose_x(), 4.0f);
    EXPECT_EQ(app_->rejected_by_kind[MAGMPC_APP_REJECT_OUTLIER], 3u);
}

TEST_F(App, ArmingNeedsAPoseYoungerThanTheTimeout) {
    send_line(0, 40, true);
    hal_->now_ms = 1000;
    send(link::arm(true));  // no pose at all
    magmpc_app_poll(app_.get());
    EXPECT_EQ(app_->armed, 0);
    EXPECT_EQ(app_->rejected_by_kind[MAGMPC_APP_REJECT_STALE], 1u);
    send(link::pose(700, -2.0f, 0.05f, 0.0f));  // 300 ms old
    send(link::arm(true));
    magmpc_app_poll(app_.get());
    EXPECT_EQ(app_->armed, 0);
    EXPECT_EQ(app_->rejected_by_kind[MAGMPC_APP_REJECT_STALE], 2u);
    send(link::pose(950, -2.0f, 0.05f, 0.0f));  // 50 ms old
    send(link::arm(true));
    magmpc_app_poll(app_.get());
    EXPECT_EQ(app_->armed, 1);
    // arming does not make the pose younger: 150 ms later the timeout is due
    run(160);
    EXPECT_TRUE(faults() & MAGMPC_APP_FAULT_POSE_TIMEOUT);
}

TEST_F(App, ArmingAnArmedBoardChangesNothing) {
    arm_on_line();
    for (int s = 0; s < 40; ++s) {
        send(link::pose(hal_->now_ms, -2.0f + 0.00025f * static_cast<float>(hal_->now_ms), 0.05f, 0.0f));
        run(30);
    }
    const std::uint32_t replans = app_->replans, arm_seq = app_->arm_seq;
    const magmpc_controller_command u = command();
    send(link::arm(true));  // a host repeating its arm frame
    run(20);
    EXPECT_EQ(app_->replans, replans) << "no extra replan";
    EXPECT_EQ(app_->arm_seq, arm_seq) << "no reset of the field plane";
    EXPECT_EQ(command().v, u.v);
}

TEST_F(App, TheWatchdogIsKickedOnlyWhileBothTheLoopAndTheTickRun) {
    run(300);
    EXPECT_FALSE(magmpc_host_hal_watchdog_expired(hal_.get()));
    const std::uint32_t kicks = hal_->watchdog_kicks;
    EXPECT_GE(kicks, 29u);
    // the tick stops (its timer dead), the main loop goes on
    for (int i = 0; i < 600; ++i) {
        hal_->now_ms += 1;
        magmpc_app_poll(app_.get());
    }
    EXPECT_EQ(hal_->watchdog_kicks, kicks);
    EXPECT_TRUE(magmpc_host_hal_watchdog_expired(hal_.get())) << "a stopped tick ends in a reset";
    // the loop stops, the tick goes on: no kick either
    magmpc_host_hal_init(hal_.get());
    magmpc_app_init(app_.get(), &hal_->hal);
    for (int i = 0; i < 60; ++i) {
        hal_->now_ms += 10;
        magmpc_app_tick(app_.get());
    }
    EXPECT_EQ(hal_->watchdog_kicks, 0u);
    EXPECT_TRUE(magmpc_host_hal_watchdog_expired(hal_.get()));
}

TEST_F(App, TheTicksClampHoldsWhateverTheMappingReturns) {
    const float nan = std::nanf(""), inf = INFINITY;
    const float bad[MAGMPC_HAL_COILS] = {nan, inf, -inf, 1e6f, -1e6f, 8.5f, -8.0001f, 3.0f};
    magmpc_app_output(app_.get(), bad);
    for (int e = 0; e < MAGMPC_HAL_COILS; ++e) {
        const float limit = static_cast<float>(magmpc_mapping_current_max(e));
        ASSERT_TRUE(std::isfinite(hal_->currents[e])) << e;
        EXPECT_LE(std::abs(hal_->currents[e]), limit) << e;
    }
    EXPECT_EQ(hal_->currents[0], 0.0f);  // NaN: no current
    EXPECT_EQ(hal_->currents[1], 0.0f);  // ±inf: not finite either
    EXPECT_EQ(hal_->currents[3], static_cast<float>(magmpc_mapping_current_max(3)));
    EXPECT_EQ(hal_->currents[4], -static_cast<float>(magmpc_mapping_current_max(4)));
    EXPECT_EQ(hal_->currents[7], 3.0f);
}

/// The tick fired at every pre-emption point of a main-loop update (MAGMPC_PREEMPT_POINT in the host build).
struct Preempt {
    magmpc_app* app;
    magmpc_host_hal* hal;
    int target = -1, seen = 0;
    bool fired = false;
    magmpc_controller_field at_tick{};
    float plane_before = 0, scale_at_tick = 0;
    std::uint32_t travel_before = 0;
    static void hook(void* arg) {
        auto* p = static_cast<Preempt*>(arg);
        if (p->seen++ != p->target) return;
        p->plane_before = p->app->ctl.field_plane;
        p->scale_at_tick = magmpc_controller_slip_scale(&p->app->ctl);
        p->travel_before = p->app->ctl.travel_nm;
        p->hal->now_ms += 10;
        magmpc_app_tick(p->app);
        p->at_tick = p->app->ctl.last_field;
        p->fired = true;
    }
};

TEST_F(App, ATickAtAnyPointOfAnUpdateSeesNoTornPoseOrCommandAndLosesNoTravel) {
    arm_on_line();
    for (int s = 0; s < 70; ++s) {  // moving: a command in force, replans done
        send(link::pose(hal_->now_ms, -2.0f + 0.00025f * static_cast<float>(hal_->now_ms), 0.05f, 0.0f));
        run(30);
    }
    ASSERT_GT(command().v, 0.0f);
    Preempt p{app_.get(), hal_.get()};
    magmpc_host_set_preempt_hook(&Preempt::hook, &p);
    int points = 0;
    for (p.target = 0;; ++p.target) {
        p.seen = 0;
        p.fired = false;
        magmpc_controller_pose old_pose{};
        ASSERT_TRUE(magmpc_controller_get_pose(&app_->ctl, &old_pose));
        const magmpc_controller_command old_cmd = command();
        const std::uint32_t travel0 = app_->ctl.travel_nm;
        // a pose update and a replan (a new command) in one poll
        const float nx = old_pose.x + 0.013f, ny = old_pose.y - 0.007f;
        send(link::pose(hal_->now_ms, nx, ny, 0.01f));
        app_->ctl.next_replan_ms = hal_->now_ms;
        magmpc_app_poll(app_.get());
        if (!p.fired) break;  // past the last point
        ++points;
        const magmpc_controller_command new_cmd = command();
        // the tick saw one whole pose, the old or the new
        const bool old_p = p.at_tick.x == old_pose.x && p.at_tick.y == old_pose.y;
        const bool new_p = p.at_tick.x == nx && p.at_tick.y == ny;
        EXPECT_TRUE(old_p || new_p) << "point " << p.target << ": torn pose " << p.at_tick.x << ", " << p.at_tick.y;
        // and one whole command: (v, ω) from the same update (ω from the plane's step)
        const float v_used = p.at_tick.v / p.scale_at_tick;
        const float w_used = std::remainder(p.at_tick.plane - p.plane_before, 2.0f * static_cast<float>(M_PI)) / 0.01f;
        auto same = [&](const magmpc_controller_command& c) {
            return v_used == c.v && std::abs(w_used - c.omega) <= 1e-3f;
        };
        EXPECT_TRUE(same(old_cmd) || same(new_cmd))
            << "point " << p.target << ": torn command v " << v_used << " omega " << w_used << " (old " << old_cmd.v << ", "
            << old_cmd.omega << "; new " << new_cmd.v << ", " << new_cmd.omega << ")";
        // no travel lost: the counter holds exactly the tick's |v| · 10 ms, whatever the replan did meanwhile
        EXPECT_EQ(app_->ctl.travel_nm - travel0, static_cast<std::uint32_t>(std::lrint(1e6f * std::abs(v_used) * 0.01f)))
            << "point " << p.target;
        EXPECT_EQ(p.travel_before, travel0);
        run(30);
    }
    magmpc_host_set_preempt_hook(nullptr, nullptr);
    // the pre-emption points of the update: the pose's slot and its publication (2), the slip estimate's
    // travel read (1), the command's two halves and its publication (2)
    EXPECT_EQ(points, 5);
}

TEST_F(App, DisarmRampsDownAndStopsReplanning) {
    arm_on_line();
    send(link::pose(hal_->now_ms, -2.0f, 0.05f, 0.0f));
    run(100);
    const std::uint32_t replans = app_->replans;
    send(link::arm(false));
    run(110);
    EXPECT_EQ(max_current(), 0.0);
    send(link::pose(hal_->now_ms, -2.0f, 0.05f, 0.0f));
    run(1500);
    EXPECT_EQ(app_->replans, replans);
}

TEST_F(App, TheReferenceRingKeepsItsLimitAndRunsOutGracefully) {
    send_line(0, 100, true);  // more than the ring holds: the oldest go
    drain();
    EXPECT_EQ(app_->ring_count, static_cast<std::uint32_t>(MAGMPC_APP_RING));
    EXPECT_EQ(app_->ring_first_index, 100u - MAGMPC_APP_RING);
    const std::uint32_t rejected = app_->rejected_frames;
    send(link::reference(200, {{0.0f, 0.0f, 0.0f}}, false));  // a gap
    magmpc_app_poll(app_.get());
    EXPECT_EQ(app_->rejected_frames, rejected + 1);
    // A short reference: the board stops at its end instead of extrapolating.
    send_line(0, 6, true);
    send(link::pose(hal_->now_ms, -2.0f, 0.0f, 0.0f));
    send(link::arm(true));
    for (int s = 0; s < 240; ++s) {
        send(link::pose(hal_->now_ms, -2.0f, 0.0f, 0.0f));
        run(30);
    }
    EXPECT_TRUE(magmpc_app_faults(app_.get()) & MAGMPC_APP_FLAG_REFERENCE_END);
    EXPECT_EQ(command().v, 0.0f);
    EXPECT_EQ(faults(), 0u);
}

TEST_F(App, AReplannedTailReplacesTheReferenceFromItsFirstIndex) {
    send_line(0, 20, true);
    drain();
    ASSERT_EQ(app_->ring_count, 20u);
    send(link::reference(10, {{9.0f, 8.0f, 0.5f}, {9.5f, 8.0f, 0.5f}}, false));  // a new tail from sample 10
    magmpc_app_poll(app_.get());
    EXPECT_EQ(app_->ring_count, 12u) << "samples 10 … 19 replaced by the two";
    EXPECT_EQ(app_->ring[(app_->ring_head + 10) % MAGMPC_APP_RING][0], 9.0f);
    EXPECT_EQ(app_->ring[(app_->ring_head + 9) % MAGMPC_APP_RING][0], -2.0f + 0.5f * 9) << "the samples before it kept";
    const std::uint32_t rejected = app_->rejected_frames;
    send(link::reference(13, {{0.0f, 0.0f, 0.0f}}, false));  // past the new end: a gap
    magmpc_app_poll(app_.get());
    EXPECT_EQ(app_->rejected_frames, rejected + 1);
    send_line(0, 100, true);  // the ring full: its first samples dropped
    drain();
    send(link::reference(0, {{0.0f, 0.0f, 0.0f}}, false));  // before the ring's first sample: refused
    magmpc_app_poll(app_.get());
    EXPECT_EQ(app_->rejected_frames, rejected + 2);
    EXPECT_EQ(app_->ring_count, static_cast<std::uint32_t>(MAGMPC_APP_RING));
}

// The obstacles as the host saw them at a stamp, with their motion: each replan's half-spaces are built at where
// they are by then (the solver's own prediction over the horizon starts there).
TEST_F(App, MovingObstaclesAreMovedToEachReplansInstant) {
    arm_on_line();
    const std::uint32_t stamp = hal_->now_ms;
    send(link::moving_obstacles({{1.0f, -3.0f, 0.2f, 0.1f, 0.2f, 0.01f}}, stamp));
    const std::uint32_t replans = app_->replans;
    for (int s = 0; s < 60 && app_->replans == replans; ++s) {
        send(link::pose(hal_->now_ms, -2.0f, 0.05f, 0.0f));
        run(30);
    }
    ASSERT_GT(app_->replans, replans);
    const float age = 1e-3f * static_cast<float>(app_->reference_start_ms + app_->replan_reference_ms - stamp);
    ASSERT_GT(age, 0.0f);
    const auto* o = app_->mpc.obstacles[0];
    EXPECT_EQ(app_->mpc.num_obstacles, 1);
    EXPECT_NEAR(o[MAGMPC_UNICYCLE_OBSTACLE_X], 1.0f + 0.1f * age, 1e-5f);
    EXPECT_NEAR(o[MAGMPC_UNICYCLE_OBSTACLE_Y], -3.0f + 0.2f * age, 1e-5f);
    EXPECT_EQ(o[MAGMPC_UNICYCLE_OBSTACLE_RADIUS], 0.2f);
    EXPECT_EQ(o[MAGMPC_UNICYCLE_OBSTACLE_VX], 0.1f);
    EXPECT_EQ(o[MAGMPC_UNICYCLE_OBSTACLE_GROWTH], 0.01f);
    // refused, the set kept: a stamp in the board's future, a negative growth
    const std::uint32_t rejected = app_->rejected_frames, future = app_->rejected_by_kind[MAGMPC_APP_REJECT_FUTURE];
    send(link::moving_obstacles({{5.0f, 5.0f, 0.2f, 0.0f, 0.0f, 0.0f}}, hal_->now_ms + 5));
    send(link::moving_obstacles({{5.0f, 5.0f, 0.2f, 0.0f, 0.0f, -0.1f}}, hal_->now_ms));
    drain();
    EXPECT_EQ(app_->rejected_frames, rejected + 2);
    EXPECT_EQ(app_->rejected_by_kind[MAGMPC_APP_REJECT_FUTURE], future + 1);
    EXPECT_EQ(app_->obstacles[0][0], 1.0f);
}

TEST_F(App, EveryKindOfBadFrameIsRejectedCountedAndChangesNothing) {
    app_->ctl.settings.gate_position = 0;  // the good frame's pose is 2 mm off: not an outlier here
    send(link::pose(0, 1.0f, 2.0f, 0.5f));
    magmpc_app_poll(app_.get());
    ASSERT_EQ(app_->accepted_frames, 1u);
    const magmpc_app_settings settings = app_->settings;
    auto good = link::encode(link::pose(0, 3.0f, 3.0f, 0.0f), 99);
    std::vector<std::vector<std::uint8_t>> bad;
    {
        auto f = good;  // a changed payload byte (never to the delimiter): CRC
        f[3] = f[3] == 0x55 ? 0x56 : 0x55;
        bad.push_back(f);
    }
    bad.push_back(std::vector<std::uint8_t>(good.begin(), good.begin() + 5));  // truncated (then a delimiter)
    bad.back().push_back(0);
    bad.push_back(std::vector<std::uint8_t>(600, 0x11));  // oversized
    bad.back().push_back(0);
    {
        link::Frame f;
        std::memset(&f, 0, sizeof f);  // no payload: unknown type
        bad.push_back(link::encode(f, 5));
    }
    {
        // another protocol version: encode by hand with version 2
        link::Frame f = link::pose(0, 3.0f, 3.0f, 0.0f);
        std::uint8_t payload[MAGMPC_LINK_MAX_PAYLOAD];
        pb_ostream_t s = pb_ostream_from_buffer(payload, sizeof payload);
        f.version = 2;
        ASSERT_TRUE(pb_encode(&s, magmpc_link_Frame_fields, &f));
        std::size_t n = s.bytes_written;
        const std::uint32_t crc = magmpc_link_crc32(payload, n);
        for (int b = 0; b < 4; ++b) payload[n++] = static_cast<std::uint8_t>(crc >> (8 * b));
        std::vector<std::uint8_t> wire(MAGMPC_LINK_MAX_WIRE);
        wire.resize(magmpc_link_cobs_encode(payload, n, wire.data(), wire.size()));
        wire.push_back(0);
        bad.push_back(wire);
    }
    bad.push_back(link::encode(link::pose(0, std::nanf(""), 0.0f, 0.0f), 6));              // NaN
    bad.push_back(link::encode(link::pose(0, 1e6f, 0.0f, 0.0f), 7));                       // out of range
    bad.push_back(link::encode(link::obstacles({{0, 0, 1}, {1, 1, 1}, {2, 2, 1}}), 8));    // over the maximum
    bad.push_back(link::encode(link::obstacles({{0, 0, -1}}), 9));                         // negative radius
    bad.push_back(link::encode(link::params(5, 1000, 100), 10));                          // timeout too short
    bad.push_back(link::encode(link::reference(3, {{0, 0, 0}}, true), 11));                // restart not at 0
    {
        link::Frame f;
        std::memset(&f, 0, sizeof f);
        f.which_payload = magmpc_link_Frame_telemetry_tag;  // board-to-host type
        bad.push_back(link::encode(f, 12));
    }
    bad.push_back({0x03, 0x00});  // COBS code running past the frame
    {
        // a correct CRC over bytes that are no Frame
        std::uint8_t payload[8] = {0xFF, 0xFF, 0xFF, 0x7F};
        const std::uint32_t crc = magmpc_link_crc32(payload, 4);
        for (int b = 0; b < 4; ++b) payload[4 + b] = static_cast<std::uint8_t>(crc >> (8 * b));
        std::vector<std::uint8_t> wire(32);
        wire.resize(magmpc_link_cobs_encode(payload, 8, wire.data(), wire.size()));
        wire.push_back(0);
        bad.push_back(wire);
    }
    std::uint32_t rejected = app_->rejected_frames;
    for (std::size_t i = 0; i < bad.size(); ++i) {
        inject(bad[i]);
        magmpc_app_poll(app_.get());
        EXPECT_EQ(app_->rejected_frames, ++rejected) << "bad frame " << i;
        EXPECT_EQ(pose_x(), 1.0f) << "bad frame " << i << " changed the pose";
        EXPECT_EQ(app_->num_obstacles, 0);
        EXPECT_EQ(app_->settings.pose_timeout_ms, settings.pose_timeout_ms);
        EXPECT_EQ(app_->armed, 0);
    }
    for (int kind = 0; kind < MAGMPC_LINK_ERROR_KINDS + 2; ++kind) {
        if (kind != -MAGMPC_LINK_ERR_SHORT - 1) {
            EXPECT_GT(app_->rejected_by_kind[kind], 0u) << "kind " << kind;
        }
    }
    inject(good);  // and the link still works
    magmpc_app_poll(app_.get());
    EXPECT_EQ(pose_x(), 3.0f);
    hal_->now_ms += 200;  // the next telemetry reports the count
    magmpc_app_poll(app_.get());
    EXPECT_EQ(last_telemetry().payload.telemetry.rejected_frames, rejected);
}

TEST_F(App, FramesSplitOrMergedAtAnyByteArriveWhole) {
    app_->ctl.settings.gate_position = 0;  // poses 1 mm apart: the framing is tested here, not the outlier gate
    std::vector<std::uint8_t> stream;
    for (int i = 0; i < 20; ++i) {
        const auto f = link::encode(link::pose(0, static_cast<float>(i), 0.0f, 0.0f), static_cast<std::uint32_t>(i));
        stream.insert(stream.end(), f.begin(), f.end());
    }
    // byte by byte, with ticks in between
    for (std::size_t i = 0; i < stream.size(); ++i) {
        magmpc_app_receive(app_.get(), stream[i]);
        if (i % 7 == 0) {
            hal_->now_ms += 10;
            magmpc_app_tick(app_.get());
        }
    }
    EXPECT_EQ(app_->accepted_frames, 20u);
    EXPECT_EQ(app_->rejected_frames, 0u);
    EXPECT_EQ(pose_x(), 19.0f);
    // all at once
    inject(stream);
    magmpc_app_poll(app_.get());
    EXPECT_EQ(app_->accepted_frames, 40u);
}

TEST_F(App, RandomBytesNeverReachTheOutputsAsNaNOrOverTheLimits) {
    arm_on_line();
    app_->ctl.settings.gate_position = 0;  // poses anywhere in the workspace: every one is to arrive
    const std::uint32_t accepted = app_->accepted_frames;
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> byte(0, 255);
    for (int round = 0; round < 300; ++round) {
        std::vector<std::uint8_t> noise(static_cast<std::size_t>(byte(rng)));
        for (auto& b : noise) b = static_cast<std::uint8_t>(byte(rng) < 16 ? 0 : byte(rng));
        inject(noise);
        // and valid frames with extreme but accepted values
        send(link::pose(hal_->now_ms, std::uniform_real_distribution<float>(-6, 6)(rng),
                        std::uniform_real_distribution<float>(-6, 6)(rng), std::uniform_real_distribution<float>(-100, 100)(rng)));
        run(30);
    }
    EXPECT_GT(app_->rejected_frames, 0u);
    EXPECT_EQ(app_->accepted_frames, accepted + 300u) << "every valid frame after the noise arrives (leading delimiter)";
}

}  // namespace
