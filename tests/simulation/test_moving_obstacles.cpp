// Obstacles that move (label simulation): their true paths, the vision PC's tracker of them, the detour
// replanned online round them, and the closed loop keeping out of them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "detour.h"
#include "moving_obstacles.h"
#include "online_detour.h"
#include "scenario.h"
#include "simulation.h"

namespace {

rodbot::Scenario scenario(const char* name) { return rodbot::load_scenario(std::string(RODBOT_SCENARIOS) + "/" + name); }

rodbot::Scenario one_obstacle(double vx, double vy, double walk) {
    rodbot::Scenario s = scenario("moving_walk.yaml");
    s.obstacles = {rodbot::Obstacle{1.0, -1.0, 0.25}};
    s.obstacles[0].vx = vx;
    s.obstacles[0].vy = vy;
    s.obstacles[0].walk = walk;
    return s;
}

TEST(MovingObstacles, TheTruthDriftsStopsAppearsAndWalksTheSeedsOwnWay) {
    rodbot::Scenario s = one_obstacle(0.2, -0.1, 0.0);
    s.obstacles[0].appear_at = 2.0;
    s.obstacles[0].stop_at = 7.0;
    const rodbot::ObstacleTruth drift(s, 1, 20.0);
    EXPECT_FALSE(drift.present(0, 1.9));
    EXPECT_TRUE(drift.present(0, 2.0));
    const auto at5 = drift.at(0, 5.0), at9 = drift.at(0, 9.0);
    EXPECT_NEAR(at5[0], 1.0 + 0.2 * 3.0, 1e-12);
    EXPECT_NEAR(at5[1], -1.0 - 0.1 * 3.0, 1e-12);
    EXPECT_NEAR(at9[0], 1.0 + 0.2 * 5.0, 1e-12) << "stopped at 7 s";
    EXPECT_NEAR(drift.clearance(5.0, at5[0] + 1.0, at5[1], 0.25), 1.0 - 0.5, 1e-12);
    // the walk: the same seed the same path, another seed another; its spread σ √t per axis (200 seeds)
    const rodbot::Scenario w = one_obstacle(0, 0, 0.03);
    EXPECT_EQ(rodbot::ObstacleTruth(w, 7, 30).at(0, 25.0), rodbot::ObstacleTruth(w, 7, 30).at(0, 25.0));
    EXPECT_NE(rodbot::ObstacleTruth(w, 7, 30).at(0, 25.0), rodbot::ObstacleTruth(w, 8, 30).at(0, 25.0));
    double msd = 0;
    for (std::uint64_t seed = 1; seed <= 200; ++seed) {
        const auto p = rodbot::ObstacleTruth(w, seed, 30).at(0, 25.0);
        msd += (std::pow(p[0] - 1.0, 2) + std::pow(p[1] + 1.0, 2)) / 200;
    }
    EXPECT_NEAR(std::sqrt(msd / 2), 0.03 * 5.0, 0.015) << "per-axis spread at 25 s: 150 µm";
}

// The tracker's prediction 4 s ahead (the board's horizon) against where the obstacle really is: the error small
// for one that drifts, and inside the margin it states (its margin at t plus the growth over the 4 s) about as
// often as 2 σ in two dimensions are (1 − e⁻² = 86 %) for one that walks as its model assumes.
TEST(MovingObstacles, TheTrackerPredictsWithinTheMarginItStates) {
    for (const bool walking : {false, true}) {
        const rodbot::Scenario s = walking ? one_obstacle(0, 0, 0.03) : one_obstacle(0.3, -0.2, 0.0);
        int inside = 0, total = 0;
        double err2 = 0;
        for (std::uint64_t seed = 1; seed <= 100; ++seed) {
            const rodbot::ObstacleTruth truth(s, seed, 30.0);
            rodbot::ObstacleVision vision(s, seed);
            for (double t = 0; t <= 10.0 + 1e-9; t += 1.0 / 30) {
                vision.frame(t, truth);
                vision.deliver(t);
            }
            const auto known = vision.known(10.0, 4.0, truth);
            ASSERT_EQ(known.size(), 1u);
            const rodbot::ObstacleDisc& d = known[0];
            const auto real = truth.at(0, 14.0);
            const double miss = std::hypot(d.x + 4.0 * d.vx - real[0], d.y + 4.0 * d.vy - real[1]);
            err2 += miss * miss;
            inside += miss <= d.radius - 0.25 + 4.0 * d.growth;
            ++total;
        }
        const double rms = std::sqrt(err2 / total), coverage = static_cast<double>(inside) / total;
        std::printf("%s: 4 s ahead RMS %.1f µm, within the stated margin %.0f %%\n", walking ? "walking" : "drifting", 1e3 * rms, 1e2 * coverage);
        if (walking) {
            EXPECT_GT(coverage, 0.80) << "measured 91 %";
            EXPECT_LT(coverage, 0.97) << "measured 91 %: a margin that always covers is larger than it need be";
        } else {
            EXPECT_LT(rms, 0.012) << "a drift at 0.36 mm/s predicted 4 s on: measured 7.9 µm";
            EXPECT_GT(coverage, 0.97) << "measured 100 % (the model's walks are more than a drift has)";
        }
    }
}

// Online, with the obstacles' motion known exactly: the plan keeps out of where they will be and goes round a gap
// the two close (not between them).
TEST(OnlineDetour, ThePlanKeepsOutOfWhereTheObstaclesWillBe) {
    for (const char* name : {"moving_cross.yaml", "moving_gap.yaml"}) {
        const rodbot::Scenario s = scenario(name);
        const rodbot::ReferencePath path(s.path, 100.0);
        rodbot::OnlineDetour planner(path, s.robot_radius, s.detour);
        const rodbot::ObstacleTruth truth(s, 1, 100.0);
        double worst = INFINITY;
        for (double t = 0; t < 40.0; t += 1.0) {
            std::vector<rodbot::ObstacleDisc> now;
            for (std::size_t j = 0; j < truth.size(); ++j) {
                if (!truth.present(j, t)) continue;
                const rodbot::Obstacle& o = truth.spec(j);
                const bool moving = t < o.stop_at;
                const auto p = truth.at(j, t);
                now.push_back({p[0], p[1], o.radius, moving ? o.vx : 0.0, moving ? o.vy : 0.0, 0.0});
            }
            planner.update(t, now);
            // until the next update, the plan against where each obstacle truly is
            for (std::size_t j = 0; j < truth.size(); ++j)
                for (double u = t; u < t + 1.0; u += 0.01)
                    if (truth.present(j, u)) {
                        const rodbot::PathSample q = planner.tracked().at(u);
                        const auto c = truth.at(j, u);
                        worst = std::min(worst, std::hypot(q.x - c[0], q.y - c[1]) - truth.spec(j).radius - s.robot_radius);
                    }
        }
        const rodbot::OnlineDetourStats& st = planner.stats();
        std::printf("%s: plan clearance %.1f µm (margin %.0f µm), %d replans (%d round both sides), wall p99 %.1f ms\n", name,
                    1e3 * worst, 1e3 * s.detour.margin, st.replans, st.cold, rodbot::quantile(st.wall_ms, 0.99));
        EXPECT_GE(worst, s.detour.margin - 0.005) << name << ": the margin, less the penalty's residual";
        EXPECT_GE(st.cold, 1) << name;  // (the wall time is printed, not judged: BENCHMARKS.md has it, measured idle)
    }
}

// The window's plan is a minimum of its least squares: no input nudged either way lowers its cost (the
// Gauss–Newton steps of the Riccati recursion converged, where the inputs are inside their bounds).
TEST(OnlineDetour, TheWindowsPlanIsALocalMinimumOfItsCost) {
    const rodbot::Scenario s = scenario("obstacle_fast.yaml");
    const rodbot::ReferencePath path(s.path, 70.0);
    rodbot::DetourSpec spec = s.detour;
    spec.enabled = true;
    const auto& table = path.table();
    std::vector<rodbot::MovingDisc> discs{rodbot::boundary_disc(s.obstacles[0].x, s.obstacles[0].y, s.obstacles[0].radius, s.robot_radius, spec)};
    const std::size_t i0 = 300;  // 3 s: the window to 15 s holds the first pass (about 6 to 8 s)
    const int n = 60;
    const rodbot::WindowPlan best = rodbot::plan_window(table, i0, n, table[i0], discs, spec, {}, nullptr, rodbot::PlanEffort{});
    const rodbot::PlanEffort none{0, 0, 1};  // no iteration: the cost of the guess as it is
    const double at_best = rodbot::plan_window(table, i0, n, table[i0], discs, spec, best.inputs, nullptr, none).cost;
    EXPECT_NEAR(at_best, best.cost, 1e-12 * (1 + best.cost));
    int inside_bounds = 0;
    for (std::size_t i = 0; i < best.inputs.size(); ++i) {
        const double lo = i % 2 == 0 ? 0.0 : spec.omega_min, hi = i % 2 == 0 ? spec.speed_max : spec.omega_max;
        if (best.inputs[i] < lo + 1e-3 || best.inputs[i] > hi - 1e-3) continue;
        ++inside_bounds;
        for (const double step : {-1e-4, 1e-4}) {
            std::vector<double> nudged = best.inputs;
            nudged[i] += step;
            const double c = rodbot::plan_window(table, i0, n, table[i0], discs, spec, nudged, nullptr, none).cost;
            EXPECT_GE(c, best.cost - 1e-9 * (1 + best.cost)) << "input " << i << " nudged by " << step;
        }
    }
    EXPECT_GT(inside_bounds, 60) << "most inputs are free";
}

// The closed loop at 1 Hz round obstacles crossing the path, and at 10 Hz round the gap two of them close: never
// inside a boundary (where the obstacles truly are), the command within its bounds, no replan at the cap.
TEST(ClosedLoopMoving, NoEntryRoundCrossingObstaclesAndAClosingGap) {
    struct Case {
        const char* name;
        double rms_max;  // mm: 1.5× the measured
        const char* measured;
    };
    for (const Case& c : {Case{"moving_cross.yaml", 0.477, "318.1 µm (planner's best 177.3), clearance 274.3 µm"},
                          Case{"moving_gap_fast.yaml", 0.854, "569.3 µm (planner's best 310.7), clearance 63.1 µm"}}) {
        rodbot::Scenario s = scenario(c.name);
        s.planner_best = false;  // not judged here (its cost under the sanitizers)
        const rodbot::RunResult run = rodbot::simulate(s, 1);
        const rodbot::Metrics& m = run.metrics;
        std::printf("%s: RMS %.1f µm, clearance %.1f µm, reversals %.2f / min, %d detour replans\n", c.name, 1e3 * m.rms_error,
                    1e3 * m.min_clearance, m.omega_reversals_per_minute, m.detour_replans);
        EXPECT_TRUE(m.finite) << c.name;
        EXPECT_EQ(m.input_violations, 0) << c.name;
        EXPECT_GT(m.min_clearance, 0.0) << c.name << ": never entered; measured " << c.measured;
        EXPECT_EQ(m.replans_at_cap, 0) << c.name;
        EXPECT_GT(m.detour_replans, 0) << c.name;
        EXPECT_LT(m.rms_error, c.rms_max) << c.name << ": measured " << c.measured;
    }
}

#ifdef RODBOT_LOCKSTEP_ELF
/// The board round obstacles crossing the path: the host sends them as its tracker predicts them (stamped, with
/// their motion) and replaces the reference's tail the board holds whenever the detour is replanned; the board's
/// own half-spaces move with the obstacles.
TEST(FirmwareInTheLoopMoving, GoesRoundCrossingObstaclesOnTheReplannedDetour) {
    rodbot::Scenario s = scenario("moving_cross.yaml");
    s.planner_best = false;
    const rodbot::RunResult run = rodbot::simulate_with_firmware(s, 1, RODBOT_LOCKSTEP_ELF, ::testing::TempDir() + "/fil_moving");
    const rodbot::Metrics& m = run.metrics;
    std::printf("firmware, moving_cross: RMS %.1f µm, clearance %.1f µm, %d detour replans\n", 1e3 * m.rms_error, 1e3 * m.min_clearance,
                m.detour_replans);
    EXPECT_GT(m.detour_replans, 0);
    EXPECT_EQ(m.missed_ticks, 0u);
    EXPECT_EQ(m.firmware_faults, 0);
    EXPECT_EQ(m.input_violations, 0);
    EXPECT_GT(m.min_clearance, 0.0) << "never entered (measured 270.6 µm)";
    EXPECT_LT(m.rms_error, 0.606) << "measured 403.9 µm";
}
#endif

TEST(MovingObstacles, ABadObstacleNamesItsLine) {
    const std::string dir = std::string(RODBOT_TEST_DATA) + "/";
    for (const auto& [file, field] : {std::pair<const char*, const char*>{"bad_obstacle_speed.yaml", "obstacles[0].velocity"},
                                      {"bad_obstacle_stop.yaml", "obstacles[0].stop_at"}}) {
        try {
            rodbot::load_scenario(dir + file);
            ADD_FAILURE() << file << ": no error";
        } catch (const std::exception& e) {
            EXPECT_NE(std::string(e.what()).find(std::string(file) + ":9:"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
        }
    }
}

}  // namespace
