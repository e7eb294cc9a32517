// The closed-loop simulation as a user relies on it (label simulation): convergence without disturbances,
// obstacles never entered, safe behaviour inside an obstacle boundary, bounds always kept, no NaN.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <thread>

#include <cmath>

#include "scenario.h"
#include "simulation.h"

namespace {

rodbot::Scenario scenario(const char* name) { return rodbot::load_scenario(std::string(RODBOT_SCENARIOS) + "/" + name); }

void expect_sane(const rodbot::RunResult& run) {
    EXPECT_TRUE(run.metrics.finite);
    EXPECT_EQ(run.metrics.input_violations, 0);
    for (const auto& r : run.replans) {
        ASSERT_GE(r.v, 0.0);
        ASSERT_LE(r.v, 1.0);
        ASSERT_LE(std::abs(r.omega), 0.39269909);
    }
}

/// Largest error over the last `seconds` of the run [mm].
double final_error(const rodbot::RunResult& run, double seconds) {
    const double end = run.samples.back().t;
    double worst = 0;
    for (const auto& q : run.samples)
        if (q.t >= end - seconds) worst = std::max(worst, q.error);
    return worst;
}

TEST(Simulation, WithoutDisturbancesTheLoopErrorConvergesToNearZero) {
    const auto run = rodbot::simulate(rodbot::ideal(scenario("loop.yaml")), 1);
    expect_sane(run);
    EXPECT_LT(run.metrics.rms_error, 0.02) << "RMS after the transient [mm]";
    EXPECT_LT(final_error(run, 30), 0.03);
    EXPECT_EQ(run.metrics.not_solved, 0);
}

TEST(Simulation, WithoutDisturbancesTheObstacleIsNeverEnteredAndTheErrorConverges) {
    for (const char* name : {"obstacle.yaml", "obstacle_fast.yaml"}) {
        const auto run = rodbot::simulate(rodbot::ideal(scenario(name)), 1);
        expect_sane(run);
        EXPECT_GE(run.metrics.min_clearance, 0.0) << name;
        // the obstacle is passed about every 25 s: the error shrinks again between passes
        double settled = INFINITY;
        for (const auto& q : run.samples)
            if (q.t > 15 && q.t < 28) settled = std::min(settled, q.error);
        EXPECT_LT(settled, 0.05) << name;
    }
}

TEST(Simulation, WithTheDefaultDisturbancesBoundsHoldAndObstaclesStayOutside) {
    for (const char* name : {"loop.yaml", "obstacle.yaml"})
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            const auto run = rodbot::simulate(scenario(name), seed);
            expect_sane(run);
            EXPECT_LT(run.metrics.rms_error, 1.0) << name << " seed " << seed << ": the robot lost the reference";
            if (!run.replans.empty() && std::string(name) == "obstacle.yaml") {
                EXPECT_GE(run.metrics.min_clearance, 0.0) << "seed " << seed;
            }
        }
}

TEST(Simulation, StartingInsideTheObstacleBoundaryTheRobotIsSteeredOut) {
    rodbot::Scenario s = scenario("obstacle.yaml");
    // the first reference point is at (0, −2); put the obstacle on it
    s.obstacles = {{0.1, -2.0, 0.25, 0.0}};
    s.initial_offset[0] = s.initial_offset[1] = s.initial_offset[2] = 0;
    const auto run = rodbot::simulate(s, 1);
    expect_sane(run);
    EXPECT_LT(run.samples.front().clearance, 0.0);
    EXPECT_GT(run.metrics.inside_boundary_replans, 0) << "the event is reported";
    EXPECT_GT(run.samples.back().clearance, 0.0) << "and the robot left the boundary";
}

TEST(Simulation, AnObstacleAppearingOnTopOfTheRobotIsLeft) {
    rodbot::Scenario s = rodbot::ideal(scenario("obstacle.yaml"));
    // where the robot is at t = 40 s (half-way between two passes of the static obstacle)
    const rodbot::ReferencePath path(s.path, s.duration);
    const auto at = path.at(40.0);
    s.obstacles.push_back({at.x, at.y, 0.2, 40.0});
    const auto run = rodbot::simulate(s, 1);
    expect_sane(run);
    EXPECT_GT(run.metrics.inside_boundary_replans, 0);
    double clearance_at_end = INFINITY;
    for (const auto& q : run.samples)
        if (q.t > 55) clearance_at_end = std::min(clearance_at_end, q.clearance);
    EXPECT_GT(clearance_at_end, 0.0) << "out of the new obstacle's boundary within 15 s";
}

#ifdef RODBOT_LOCKSTEP_ELF
/// The firmware in the loop under QEMU -icount, lock-step: two runs give the same bits, also with the other
/// core busy; no tick late; the loop as good as the host controller's (the same controller code).
TEST(FirmwareInTheLoop, IsDeterministicWithoutLateTicksAndFollowsTheLoop) {
    const rodbot::Scenario s = rodbot::load_scenario(std::string(RODBOT_SCENARIOS) + "/loop.yaml");
    const std::string dir = ::testing::TempDir() + "/fil";
    const rodbot::RunResult a = rodbot::simulate_with_firmware(s, 1, RODBOT_LOCKSTEP_ELF, dir + "/a");
    std::atomic<bool> stop{false};
    std::thread hog([&] {  // a CPU-bound process beside it
        volatile double x = 0;
        while (!stop) x = x + 1.0;
    });
    const rodbot::RunResult b = rodbot::simulate_with_firmware(s, 1, RODBOT_LOCKSTEP_ELF, dir + "/b");
    stop = true;
    hog.join();
    ASSERT_EQ(a.samples.size(), b.samples.size());
    ASSERT_GT(a.samples.size(), 5000u);
    EXPECT_EQ(std::memcmp(a.samples.data(), b.samples.data(), a.samples.size() * sizeof a.samples[0]), 0)
        << "the two runs' time series differ";
    EXPECT_EQ(a.metrics.missed_ticks, 0u);
    EXPECT_EQ(a.metrics.firmware_faults, 0);
    EXPECT_EQ(a.metrics.input_violations, 0);
    // measured 19.2 µm RMS and 46 µm peak lateral (the host controller's row: 19 / 45 over 20 seeds)
    EXPECT_LT(a.metrics.rms_error, 0.030);
    EXPECT_LT(a.metrics.peak_lateral, 0.070);
    // the board's timing: a tick within its 10 ms and a solve within its 1 s at 168 MHz, by instruction count
    EXPECT_GT(a.metrics.tick_instructions_max, 0u);
    EXPECT_LT(a.metrics.tick_instructions_max, 1680000u);
    EXPECT_GT(a.metrics.solve_instructions_max, 0u);
    EXPECT_LT(a.metrics.solve_instructions_max, 168000000u);
}
#endif

TEST(Simulation, ABadScenarioNamesFileLineAndField) {
    try {
        rodbot::load_scenario(std::string(RODBOT_TEST_DATA) + "/bad_scenario.yaml");
        FAIL() << "no error";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("bad_scenario.yaml:4:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("path.speed"), std::string::npos) << e.what();
    }
}

}  // namespace
