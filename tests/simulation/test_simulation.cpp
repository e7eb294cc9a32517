// The closed-loop simulation as a user relies on it (label simulation): convergence without disturbances,
// obstacles never entered, safe behaviour inside an obstacle boundary, bounds always kept, no NaN.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstring>
#include <thread>

#include <cmath>

#include "actuation.h"
#include "detour.h"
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
        ASSERT_LE(std::abs(r.omega), static_cast<double>(static_cast<float>(M_PI / 8)));  // the float32 bound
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

/// Seeds 1–3 of a scenario on the harsher plant (the default): each run sane, and the means.
struct Means {
    double rms = 0, peak = 0, reversals = 0, variation = 0, min_clearance = INFINITY;
    int at_cap = 0;
};
Means run_seeds(const rodbot::Scenario& s) {
    Means m;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const auto run = rodbot::simulate(s, seed);
        expect_sane(run);
        m.rms += run.metrics.rms_error / 3;
        m.peak += run.metrics.peak_lateral / 3;
        m.reversals += run.metrics.omega_reversals_per_minute / 3;
        m.variation += run.metrics.omega_variation_per_second / 3;
        m.min_clearance = std::min(m.min_clearance, run.metrics.min_clearance);
        m.at_cap += run.metrics.replans_at_cap;
    }
    return m;
}

// Regression bounds at about 1.5× the means measured over seeds 1–3 on the harsher plant (docs/simulation.md
// has the 20-seed table): a real loss of accuracy or a return of the chatter fails them.
TEST(ClosedLoop, TheLoopOnTheHarsherPlantAtOneAndTenHertz) {
    const Means slow = run_seeds(scenario("loop.yaml"));
    EXPECT_LT(slow.rms, 0.049) << "measured 32.6 µm";
    EXPECT_LT(slow.peak, 0.079) << "measured 52.5 µm";
    EXPECT_EQ(slow.at_cap, 0);
    const Means fast = run_seeds(scenario("loop_fast.yaml"));
    EXPECT_LT(fast.rms, 0.0183) << "measured 12.2 µm";
    EXPECT_LT(fast.peak, 0.053) << "measured 35.4 µm";
    EXPECT_LE(fast.reversals, 0.75) << "measured 0.5 per minute (one in a run)";
    EXPECT_LT(fast.variation, 0.86) << "measured 0.57 rad/s²";
    EXPECT_EQ(fast.at_cap, 0);
    EXPECT_GT(slow.rms / fast.rms, 1.5) << "the 10 Hz loop at least 1.5× better (measured 2.7×)";
}

TEST(ClosedLoop, TheObstacleOnTheHarsherPlantBothFormulations) {
    rodbot::Scenario s = scenario("obstacle.yaml");
    const Means reference = run_seeds(s);
    EXPECT_LT(reference.rms, 0.546) << "measured 364 µm";
    EXPECT_GE(reference.min_clearance, 0.0) << "never entered (measured ≥ 74 µm)";
    EXPECT_EQ(reference.reversals, 0.0);
    s.obstacles_at_prediction = true;
    const Means prediction = run_seeds(s);
    EXPECT_LT(prediction.rms, 1.197) << "measured 798 µm";
    EXPECT_GE(prediction.min_clearance, 0.0) << "measured ≥ 71 µm";
    rodbot::Scenario f = scenario("obstacle_fast.yaml");
    const Means fast = run_seeds(f);
    EXPECT_LT(fast.rms, 0.459) << "measured 306 µm";
    EXPECT_GE(fast.min_clearance, 0.0) << "measured ≥ 27 µm";
    EXPECT_LT(fast.reversals, 1.0) << "measured 0: no reversal in a run";
    EXPECT_LT(fast.variation, 0.93) << "measured 0.62 rad/s²";
    EXPECT_EQ(fast.at_cap, 0);
    f.obstacles_at_prediction = true;
    const Means fast_prediction = run_seeds(f);
    EXPECT_LT(fast_prediction.rms, 0.516) << "measured 344 µm";
    EXPECT_GE(fast_prediction.min_clearance, 0.0) << "measured ≥ 3.0 µm";
}

// The detour planned on the reference (detour.h): the robot goes round the obstacle on a trajectory of its own
// model instead of waiting at the boundary; errors are still against the scenario's path.
TEST(ClosedLoop, TheDetourGoesRoundTheObstacle) {
    rodbot::Scenario f = scenario("obstacle_fast.yaml");
    f.detour.enabled = true;
    const Means fast = run_seeds(f);
    std::printf("detour 10 Hz: RMS %.1f µm, peak %.1f µm, clearance %.1f µm, reversals %.2f / min, variation %.3f\n",
                1e3 * fast.rms, 1e3 * fast.peak, 1e3 * fast.min_clearance, fast.reversals, fast.variation);
    EXPECT_LT(fast.rms, 0.290) << "measured 195 µm (without the detour 306)";
    EXPECT_LT(fast.peak, 0.64) << "measured 427 µm";
    EXPECT_GE(fast.min_clearance, 0.0) << "never entered (measured ≥ 8.7 µm)";
    EXPECT_LE(fast.reversals, 2.0) << "the target, ≤ 2 a minute; measured 1.33 (four in three runs)";
    EXPECT_LT(fast.variation, 0.89) << "measured 0.59 rad/s²";
    EXPECT_EQ(fast.at_cap, 0);
    rodbot::Scenario s = scenario("obstacle.yaml");
    s.detour.enabled = true;
    const Means slow = run_seeds(s);
    std::printf("detour 1 Hz: RMS %.1f µm, peak %.1f µm, clearance %.1f µm\n", 1e3 * slow.rms, 1e3 * slow.peak, 1e3 * slow.min_clearance);
    EXPECT_LT(slow.rms, 0.386) << "measured 257 µm (without the detour 364)";
    EXPECT_GE(slow.min_clearance, 0.0) << "measured ≥ 172 µm";
}

TEST(Detour, ThePlanIsTheUnicyclesOwnTrajectoryOutsideTheBoundaryWithinItsBounds) {
    const rodbot::Scenario s = scenario("obstacle_fast.yaml");
    const rodbot::ReferencePath path(s.path, 70.0);
    rodbot::DetourSpec spec = s.detour;
    spec.enabled = true;
    rodbot::DetourInfo info;
    const auto plan = rodbot::plan_detour(path.table(), s.obstacles, s.robot_radius, spec, &info);
    ASSERT_EQ(plan.size(), path.table().size());
    EXPECT_EQ(info.windows, 3) << "three passes in 70 s";
    const rodbot::Obstacle& o = s.obstacles.front();
    double changed = 0, depth2 = 0, offset2 = 0;
    int count = 0;
    for (std::size_t i = 0; i + 1 < plan.size(); ++i) {
        const rodbot::PathSample &a = plan[i], &b = plan[i + 1], &r = path.table()[i];
        const double dt = b.t - a.t;
        ASSERT_GE(a.v, 0.0);
        ASSERT_LE(a.v, spec.speed_max);
        ASSERT_GE(a.omega, spec.omega_min - 1e-12) << "t " << a.t;
        ASSERT_LE(a.omega, std::max(spec.omega_max, r.omega) + 1e-12);
        ASSERT_GE(std::hypot(a.x - o.x, a.y - o.y) - o.radius - s.robot_radius, spec.margin) << "t " << a.t;
        const bool planned = a.x != r.x || a.y != r.y;
        if (planned && plan[i + 1].x != path.table()[i + 1].x) {
            // the unicycle over 10 ms with the plan's inputs: an arc
            const double chord = a.v * 2 / a.omega * std::sin(0.5 * a.omega * dt);
            EXPECT_NEAR(b.theta - a.theta, a.omega * dt, 1e-12) << "t " << a.t;
            EXPECT_NEAR(b.x - a.x, chord * std::cos(a.theta + 0.5 * a.omega * dt), 1e-12) << "t " << a.t;
            EXPECT_NEAR(b.y - a.y, chord * std::sin(a.theta + 0.5 * a.omega * dt), 1e-12) << "t " << a.t;
        }
        changed = std::max(changed, std::hypot(a.x - r.x, a.y - r.y));
        if (a.t >= s.transient && a.t <= s.duration) {
            const double d = std::max(0.0, o.radius + s.robot_radius - std::hypot(r.x - o.x, r.y - o.y));
            depth2 += d * d;
            offset2 += std::pow(a.x - r.x, 2) + std::pow(a.y - r.y, 2);
            ++count;
        }
    }
    EXPECT_GT(changed, 0.4) << "the plan leaves the path by more than the boundary's depth";
    EXPECT_LT(info.max_splice, 2e-3) << "the windows join the path again (measured 0.5 µm)";
    const double bound = std::sqrt(depth2 / count), offset = std::sqrt(offset2 / count);
    std::printf("plan: RMS off the path over the scenario's window %.1f µm (pointwise bound %.1f µm), clearance %.1f µm, "
                "%d iterations\n", 1e3 * offset, 1e3 * bound, 1e3 * info.min_clearance, info.iterations);
    EXPECT_GT(offset, bound);
    EXPECT_LT(offset, 0.2) << "measured 190 µm";
    // With the robot's own bounds, no margin and ω free to reverse: the least error the planner finds for any
    // robot that does not enter the boundary (a local optimum; the pointwise bound ignores the dynamics)
    spec.speed_max = 1.0;
    spec.omega_max = M_PI / 8;
    spec.omega_min = -M_PI / 8;
    spec.margin = 0;
    const auto best = rodbot::plan_detour(path.table(), s.obstacles, s.robot_radius, spec, &info);
    offset2 = 0;
    for (std::size_t i = 0; i < best.size(); ++i)
        if (best[i].t >= s.transient && best[i].t <= s.duration)
            offset2 += std::pow(best[i].x - path.table()[i].x, 2) + std::pow(best[i].y - path.table()[i].y, 2);
    const double floor = std::sqrt(offset2 / count);
    std::printf("plan with the robot's bounds, no margin: RMS %.1f µm, clearance %.1f µm\n", 1e3 * floor, 1e3 * info.min_clearance);
    EXPECT_GE(info.min_clearance, 0.0);
    EXPECT_GT(floor, bound);
    EXPECT_LT(floor, 0.139) << "measured 132 µm (with 0.1 s steps 128)";
}

TEST(Detour, ABadDetourSettingNamesItsLine) {
    const std::string file = ::testing::TempDir() + "/bad_detour.yaml";
    std::FILE* f = std::fopen(file.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("name: bad\npath: {type: circle}\ndetour:\n  margin: 0.01\n  omega_min: 0.5\n", f);
    std::fclose(f);
    try {
        rodbot::load_scenario(file);
        FAIL() << "accepted omega_min above omega_max";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("bad_detour.yaml:5:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("detour.omega_min"), std::string::npos) << e.what();
    }
}

// The 10 Hz spec with input-rate terms (rodbot_mpc_fast_rate.yaml): as accurate as rodbot_mpc_fast, ω's variation
// less than half of its (measured 0.57 / 0.62 rad/s² there), the obstacle never entered.
TEST(ClosedLoop, TheRateTermsAtTenHertzSmoothTheCommand) {
    const Means loop = run_seeds(scenario("loop_fast_rate.yaml"));
    EXPECT_LT(loop.rms, 0.0183) << "measured 12.2 µm";
    EXPECT_LT(loop.peak, 0.056) << "measured 37.3 µm";
    EXPECT_LE(loop.reversals, 0.75) << "measured 0.5 per minute (one in a run)";
    EXPECT_LT(loop.variation, 0.36) << "measured 0.237 rad/s²";
    EXPECT_EQ(loop.at_cap, 0);
    const Means obstacle = run_seeds(scenario("obstacle_fast_rate.yaml"));
    EXPECT_LT(obstacle.rms, 0.456) << "measured 304 µm";
    EXPECT_GE(obstacle.min_clearance, 0.0) << "measured ≥ 22 µm";
    EXPECT_LT(obstacle.reversals, 1.0) << "measured 0";
    EXPECT_LT(obstacle.variation, 0.38) << "measured 0.254 rad/s²";
    EXPECT_EQ(obstacle.at_cap, 0);
}

TEST(ClosedLoop, TheHarsherPlantIsNotTheControllersModel) {
    const rodbot::Scenario s = scenario("loop.yaml");
    // the patches: η within ±20 % of 0.7 everywhere, and different from place to place and over time
    rodbot::Plant plant(s, 1, 0, 0, 0);
    double lo = INFINITY, hi = 0;
    for (int i = 0; i < 400; ++i) {
        const double x = -5 + 0.025 * i, y = 3 - 0.015 * i, t = 0.3 * i;
        lo = std::min(lo, plant.slip_at(x, y, t));
        hi = std::max(hi, plant.slip_at(x, y, t));
    }
    EXPECT_GE(lo, 0.7 * 0.8 - 1e-12);
    EXPECT_LE(hi, 0.7 * 1.2 + 1e-12);
    EXPECT_GT(hi - lo, 0.1) << "patches vary by more than ±7 %";
    EXPECT_DOUBLE_EQ(rodbot::Plant(rodbot::simple_plant(s), 1, 0, 0, 0).slip_at(1, 2, 3), 0.7);
    // the heading drifts off a fixed field plane: the random walk (0.02 rad/√s) over 100 s
    rodbot::Scenario calm = s;
    calm.plant.slip_patch = 0;
    rodbot::Plant walker(calm, 1, 0, 0, 0);
    double drift = 0;
    for (int i = 0; i < 100000; ++i) {
        walker.step(0.0, 10.0, 0.0, 1e-3);
        drift = std::max(drift, std::abs(walker.theta));
    }
    EXPECT_GT(drift, 0.02);
    EXPECT_LT(drift, 1.0);
    // step-out at 80 % of the frequency the driver assumes: at 9 Hz (its cap at 10 mT) the robot slips
    rodbot::Plant rotor(rodbot::simple_plant(s), 1, 0, 0, 0), harsh(calm, 1, 0, 0, 0);
    rotor.step(9.0, 10.0, 0.0, 1.0);
    harsh.step(9.0, 10.0, 0.0, 1.0);
    EXPECT_NEAR(rotor.x, 0.7 * 0.22 * 9.0, 1e-9) << "synchronous below step-out";
    EXPECT_NEAR(harsh.x, 0.7 * 0.22 * (9.0 - std::sqrt(81.0 - 64.0)), 0.01) << "the rotor's mean rate above it";
    // the camera loses 5 % of the frames and mis-detects 1 % of the rest
    rodbot::Camera camera(s.vision, 1);
    int lost = 0;
    double mx, my, mt;
    for (int i = 0; i < 20000; ++i) lost += camera.shoot(0, 0, 0, mx, my, mt) ? 0 : 1;
    EXPECT_NEAR(lost / 20000.0, 0.05, 0.006);
    EXPECT_NEAR(camera.outliers / 19000.0, 0.01, 0.003);
    // and the controller's gate refuses nearly all of them in the loop
    const auto run = rodbot::simulate(s, 1);
    EXPECT_GE(run.metrics.pose_outliers_rejected, run.metrics.frames_outliers * 9 / 10);
    EXPECT_LE(run.metrics.pose_outliers_rejected, run.metrics.frames_outliers + 5);
}

TEST(ClosedLoop, TheCoilsFieldIsFeltFromTheCurrentsByTheHostModel) {
    // The coil driver's field, judged by the independent host model of the coil system, against the ideal
    // field the mapping was asked for: the same rotation, plane and amplitude to the model's agreement.
    const rodbot::Scenario s = scenario("loop_coils.yaml");
    const auto coils = rodbot::make_coil_field(s.field_tick);
    const auto ideal = rodbot::make_ideal_field(s);
    const rodbot::ReferencePath path(s.path, s.duration);
    double df = 0, dplane = 0, damp = 0, f_sum = 0, plane_sum = 0;
    for (int i = 0; i < 6000; ++i) {  // 60 s along the loop, a tick every 10 ms
        const rodbot::PathSample p = path.at(0.01 * i);
        const double v = 0.3 + 0.0003 * i;
        const rodbot::FieldTick c = coils->tick(p.x, p.y, v, p.theta, p.x, p.y), r = ideal->tick(p.x, p.y, v, p.theta, p.x, p.y);
        ASSERT_EQ(c.status, 0) << "tick " << i;
        const double asked = r.plane;
        if (i == 0) continue;  // the first tick has no rotation to measure
        df = std::max(df, std::abs(c.frequency - r.frequency) / r.frequency);
        dplane = std::max(dplane, std::abs(std::remainder(c.plane - asked, 2 * M_PI)));
        plane_sum += std::remainder(c.plane - asked, 2 * M_PI);
        damp = std::max(damp, std::abs(c.amplitude - r.amplitude));
        f_sum += c.frequency;
    }
    EXPECT_GT(f_sum, 0) << "forward rolling turns the field forward";
    // measured: frequency 4.4e-5 relative, amplitude 4.2e-4 mT, plane (the field's horizontal direction) 3.2e-3 rad
    // at most and −8.3e-5 rad on average
    EXPECT_LT(df, 1e-4);
    EXPECT_LT(damp, 1e-3);
    EXPECT_LT(dplane, 5e-3);
    EXPECT_LT(std::abs(plane_sum / 5999), 1.5e-4);
    std::printf("coil field felt vs asked: frequency %.2e relative, plane %.2e rad (mean %.2e), amplitude %.2e mT\n", df,
                dplane, plane_sum / 5999, damp);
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
    // on the harsher plant, seed 1: measured 31.1 µm RMS and 62.6 µm peak lateral (20 seeds: 33.9 / 66.2)
    EXPECT_LT(a.metrics.rms_error, 0.047);
    EXPECT_LT(a.metrics.peak_lateral, 0.094);
    // the board's timing: a tick within its 10 ms and a solve within its 1 s at 168 MHz, by instruction count
    EXPECT_GT(a.metrics.tick_instructions_max, 0u);
    EXPECT_LT(a.metrics.tick_instructions_max, 1680000u);
    EXPECT_GT(a.metrics.solve_instructions_max, 0u);
    EXPECT_LT(a.metrics.solve_instructions_max, 168000000u);
}

/// The board round the obstacle: the detour planned on the host is the reference it is sent; its own solver and
/// half-spaces (at that reference) do the rest.
TEST(FirmwareInTheLoop, GoesRoundTheObstacleOnTheDetour) {
    rodbot::Scenario s = rodbot::load_scenario(std::string(RODBOT_SCENARIOS) + "/obstacle.yaml");
    s.detour.enabled = true;
    const rodbot::RunResult run = rodbot::simulate_with_firmware(s, 1, RODBOT_LOCKSTEP_ELF, ::testing::TempDir() + "/fil_detour");
    EXPECT_GT(run.detour.windows, 0);
    EXPECT_EQ(run.metrics.missed_ticks, 0u);
    EXPECT_EQ(run.metrics.firmware_faults, 0);
    EXPECT_EQ(run.metrics.input_violations, 0);
    EXPECT_GE(run.metrics.min_clearance, 0.0) << "never entered (measured ≥ 217 µm)";
    EXPECT_LT(run.metrics.rms_error, 0.395) << "measured 263.5 µm (the host controller's 20-seed mean 250.8)";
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
