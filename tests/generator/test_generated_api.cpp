// The generated C API as a user calls it: two generated solvers (float32 rodbot_mpc, float64 gen_test)
// linked into one program, bad input, the command's bounds, and the manifest's sizes.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "gen_test.h"
#include "rodbot_mpc.h"

namespace {

const float kNan = std::numeric_limits<float>::quiet_NaN();

/// A straight reference along x at 0.5 mm/s.
void set_line(rodbot_mpc_workspace& ws) {
    float x[RODBOT_MPC_N + 1], y[RODBOT_MPC_N + 1], th[RODBOT_MPC_N + 1];
    for (int k = 0; k <= RODBOT_MPC_N; ++k) {
        x[k] = 0.5f * static_cast<float>(k);
        y[k] = 0.0f;
        th[k] = 0.0f;
    }
    ASSERT_EQ(rodbot_mpc_set_reference(&ws, x, y, th), RODBOT_MPC_OK);
}

TEST(GeneratedApi, SolvesAndTracks) {
    static rodbot_mpc_workspace ws;
    ASSERT_EQ(rodbot_mpc_init(&ws, nullptr), RODBOT_MPC_OK);
    set_line(ws);
    const float state[3] = {0.0f, 0.1f, 0.0f};  // 0.1 mm to the left of the line
    rodbot_mpc_info info;
    ASSERT_EQ(rodbot_mpc_solve(&ws, state, &info), RODBOT_MPC_OK);
    EXPECT_EQ(info.status, RODBOT_MPC_SOLVED);
    float u[2];
    ASSERT_EQ(rodbot_mpc_get_command(&ws, u), RODBOT_MPC_OK);
    EXPECT_GT(u[0], 0.0f);
    EXPECT_LT(u[1], 0.0f);  // turn right, back toward the line
    float xs[RODBOT_MPC_N + 1][3], us[RODBOT_MPC_N][2];
    ASSERT_EQ(rodbot_mpc_get_trajectory(&ws, xs, us), RODBOT_MPC_OK);
    EXPECT_FLOAT_EQ(xs[0][1], 0.1f);
    EXPECT_LT(std::abs(xs[RODBOT_MPC_N][1]), 0.1f);  // the predicted lateral error shrinks
}

TEST(GeneratedApi, BadInputGivesAStatusAndASafeCommand) {
    static rodbot_mpc_workspace ws;
    ASSERT_EQ(rodbot_mpc_init(&ws, nullptr), RODBOT_MPC_OK);
    const float state[3] = {0.0f, 0.0f, 0.0f};
    rodbot_mpc_info info;
    EXPECT_EQ(rodbot_mpc_solve(&ws, state, &info), RODBOT_MPC_ERROR_NO_REFERENCE);
    EXPECT_EQ(info.status, RODBOT_MPC_BAD_INPUT);
    set_line(ws);
    const float nan_state[3] = {0.0f, kNan, 0.0f};
    EXPECT_EQ(rodbot_mpc_solve(&ws, nan_state, &info), RODBOT_MPC_ERROR_BAD_INPUT);
    EXPECT_EQ(info.status, RODBOT_MPC_BAD_INPUT);
    float u[2] = {kNan, kNan};
    ASSERT_EQ(rodbot_mpc_get_command(&ws, u), RODBOT_MPC_OK);
    EXPECT_EQ(u[0], 0.0f);  // stop
    EXPECT_EQ(u[1], 0.0f);
    // A non-finite reference is refused and the previous one kept.
    float x[RODBOT_MPC_N + 1] = {0}, y[RODBOT_MPC_N + 1] = {0}, th[RODBOT_MPC_N + 1] = {0};
    x[2] = std::numeric_limits<float>::infinity();
    EXPECT_EQ(rodbot_mpc_set_reference(&ws, x, y, th), RODBOT_MPC_ERROR_BAD_INPUT);
    EXPECT_EQ(rodbot_mpc_solve(&ws, state, &info), RODBOT_MPC_OK);
    // Obstacle counts beyond the maximum, negative radii, NaN centres.
    const float cx[3] = {1, 2, 3}, cy[3] = {0, 0, 0}, r[3] = {0.1f, 0.1f, 0.1f};
    EXPECT_EQ(rodbot_mpc_set_obstacles(&ws, RODBOT_MPC_MAX_OBSTACLES + 1, cx, cy, r), RODBOT_MPC_ERROR_BAD_INPUT);
    EXPECT_EQ(rodbot_mpc_set_obstacles(&ws, -1, cx, cy, r), RODBOT_MPC_ERROR_BAD_INPUT);
    const float bad_r[1] = {-0.1f}, nan_c[1] = {kNan};
    EXPECT_EQ(rodbot_mpc_set_obstacles(&ws, 1, cx, cy, bad_r), RODBOT_MPC_ERROR_BAD_INPUT);
    EXPECT_EQ(rodbot_mpc_set_obstacles(&ws, 1, nan_c, cy, r), RODBOT_MPC_ERROR_BAD_INPUT);
    EXPECT_EQ(rodbot_mpc_set_obstacles(&ws, 0, nullptr, nullptr, nullptr), RODBOT_MPC_OK);
    EXPECT_EQ(rodbot_mpc_init(nullptr, nullptr), RODBOT_MPC_ERROR_BAD_INPUT);
    rodbot_mpc_settings bad;
    rodbot_mpc_default_settings(&bad);
    bad.eps_abs = -1.0f;
    EXPECT_EQ(rodbot_mpc_init(&ws, &bad), RODBOT_MPC_ERROR_BAD_INPUT);
}

TEST(GeneratedApi, CommandStaysInBoundsAfterOneIteration) {
    // The iteration cap at 1: far from converged, yet the command must respect the input bounds.
    static rodbot_mpc_workspace ws;
    rodbot_mpc_settings settings;
    rodbot_mpc_default_settings(&settings);
    settings.max_iterations = 1;
    settings.polish = 0;
    ASSERT_EQ(rodbot_mpc_init(&ws, &settings), RODBOT_MPC_OK);
    set_line(ws);
    for (float dy : {-3.0f, -1.0f, 1.0f, 3.0f}) {
        const float state[3] = {0.0f, dy, 2.5f};
        rodbot_mpc_info info;
        ASSERT_EQ(rodbot_mpc_solve(&ws, state, &info), RODBOT_MPC_OK);
        EXPECT_EQ(info.iterations, 1);
        float u[2];
        rodbot_mpc_get_command(&ws, u);
        EXPECT_GE(u[0], 0.0f);
        EXPECT_LE(u[0], 1.0f);
        EXPECT_LE(std::abs(u[1]), 0.39269909f);
    }
}

TEST(GeneratedApi, HardObstaclesAroundTheRobotAreInfeasibleAndGiveTheStopCommand) {
    static gen_test_workspace ws;
    ASSERT_EQ(gen_test_init(&ws, nullptr), GEN_TEST_OK);
    double x[GEN_TEST_N + 1], y[GEN_TEST_N + 1], th[GEN_TEST_N + 1];
    for (int k = 0; k <= GEN_TEST_N; ++k) {
        x[k] = 0.5 * k;
        y[k] = 0.0;
        th[k] = 0.0;
    }
    ASSERT_EQ(gen_test_set_reference(&ws, x, y, th), GEN_TEST_OK);
    // A large disc on the whole reference: no input sequence leaves its boundary within the horizon.
    const double cx[1] = {1.0}, cy[1] = {0.0}, r[1] = {2.5};
    ASSERT_EQ(gen_test_set_obstacles(&ws, 1, cx, cy, r), GEN_TEST_OK);
    const double state[3] = {0.0, 0.0, 0.0};
    gen_test_info info;
    ASSERT_EQ(gen_test_solve(&ws, state, &info), GEN_TEST_OK);
    EXPECT_EQ(info.status, GEN_TEST_PRIMAL_INFEASIBLE);
    double u[2];
    gen_test_get_command(&ws, u);
    EXPECT_EQ(u[0], 0.0) << "an infeasible solve gives the stop command";
    EXPECT_EQ(u[1], 0.0);
}

TEST(GeneratedApi, AMovingObstacleIsAvoidedWhereItWillBeNotWhereItIs) {
    // gen_test (hard obstacles, clearance 0.3 mm, T_s = 0.5 s): a straight reference along x at 0.5 mm/s and a
    // disc of radius 0.2 mm 0.8 mm to its right, going along with the reference and closing on it at 0.2 mm/s:
    // 3 s on (the last stage) it is 0.2 mm from the reference's sample. Given where it is only, the plan goes
    // straight through where it will be; given its motion, no planned position enters the disc predicted for
    // its instant.
    static gen_test_workspace ws;
    ASSERT_EQ(gen_test_init(&ws, nullptr), GEN_TEST_OK);
    const double T = GEN_TEST_SAMPLE_TIME;
    double x[GEN_TEST_N + 1], y[GEN_TEST_N + 1], th[GEN_TEST_N + 1];
    for (int k = 0; k <= GEN_TEST_N; ++k) {
        x[k] = 0.5 * T * k;
        y[k] = 0.0;
        th[k] = 0.0;
    }
    ASSERT_EQ(gen_test_set_reference(&ws, x, y, th), GEN_TEST_OK);
    const double cx[1] = {0.0}, cy[1] = {-0.8}, r[1] = {0.2}, vx[1] = {0.5}, vy[1] = {0.2}, growth[1] = {0.01};
    const double clearance = 0.25 + 0.05;
    const double state[3] = {0.0, 0.0, 0.0};
    gen_test_info info;
    double xs[GEN_TEST_N + 1][3], us[GEN_TEST_N][2];
    auto deepest = [&](double g) {  // the plan's deepest entry into the moving disc (growth g), over the stages
        double depth = -INFINITY;
        for (int k = 1; k <= GEN_TEST_N; ++k) {
            const double tau = k * T;
            depth = std::max(depth, r[0] + g * tau + clearance - std::hypot(xs[k][0] - cx[0] - vx[0] * tau, xs[k][1] - cy[0] - vy[0] * tau));
        }
        return depth;
    };
    ASSERT_EQ(gen_test_set_obstacles(&ws, 1, cx, cy, r), GEN_TEST_OK);
    ASSERT_EQ(gen_test_solve(&ws, state, &info), GEN_TEST_OK);
    ASSERT_EQ(info.status, GEN_TEST_SOLVED);
    ASSERT_EQ(gen_test_get_trajectory(&ws, xs, us), GEN_TEST_OK);
    EXPECT_GT(deepest(growth[0]), 0.3) << "standing still, the disc is not in the way";
    ASSERT_EQ(gen_test_set_moving_obstacles(&ws, 1, cx, cy, r, vx, vy, growth), GEN_TEST_OK);
    ASSERT_EQ(gen_test_solve(&ws, state, &info), GEN_TEST_OK);
    ASSERT_EQ(info.status, GEN_TEST_SOLVED);
    ASSERT_EQ(gen_test_get_trajectory(&ws, xs, us), GEN_TEST_OK);
    EXPECT_LE(deepest(growth[0]), 1e-6) << "moving, every stage keeps out of the disc predicted for it";
    // bad input keeps the set: a negative growth, a velocity with one component, a NaN velocity
    const double bad_growth[1] = {-0.01}, nan_v[1] = {std::numeric_limits<double>::quiet_NaN()};
    EXPECT_EQ(gen_test_set_moving_obstacles(&ws, 1, cx, cy, r, vx, vy, bad_growth), GEN_TEST_ERROR_BAD_INPUT);
    EXPECT_EQ(gen_test_set_moving_obstacles(&ws, 1, cx, cy, r, vx, nullptr, growth), GEN_TEST_ERROR_BAD_INPUT);
    EXPECT_EQ(gen_test_set_moving_obstacles(&ws, 1, cx, cy, r, nan_v, vy, growth), GEN_TEST_ERROR_BAD_INPUT);
    ASSERT_EQ(gen_test_solve(&ws, state, &info), GEN_TEST_OK);
    ASSERT_EQ(gen_test_get_trajectory(&ws, xs, us), GEN_TEST_OK);
    EXPECT_LE(deepest(growth[0]), 1e-6) << "the moving set was kept";
}

TEST(GeneratedApi, SoftObstaclesStillSteerARobotInsideOneOutward) {
    // rodbot_mpc's obstacles are soft (exact penalty): inside a disc the problem stays solvable and the
    // command turns away from the centre.
    static rodbot_mpc_workspace ws;
    ASSERT_EQ(rodbot_mpc_init(&ws, nullptr), RODBOT_MPC_OK);
    set_line(ws);
    const float cx[1] = {0.6f}, cy[1] = {-0.3f}, r[1] = {0.3f};  // the robot at the origin is within r + r_R
    ASSERT_EQ(rodbot_mpc_set_obstacles(&ws, 1, cx, cy, r), RODBOT_MPC_OK);
    const float state[3] = {0.0f, 0.0f, 0.0f};
    rodbot_mpc_info info;
    ASSERT_EQ(rodbot_mpc_solve(&ws, state, &info), RODBOT_MPC_OK);
    EXPECT_NE(info.status, RODBOT_MPC_PRIMAL_INFEASIBLE);
    float u[2];
    rodbot_mpc_get_command(&ws, u);
    EXPECT_TRUE(std::isfinite(u[0]) && std::isfinite(u[1]));
    EXPECT_GT(u[1], 0.0f) << "turn left, away from the obstacle on the right";
}

TEST(GeneratedApi, TwoSolversOfDifferentPrecisionInOneProgram) {
    static rodbot_mpc_workspace a;
    static gen_test_workspace b;
    ASSERT_EQ(rodbot_mpc_init(&a, nullptr), RODBOT_MPC_OK);
    ASSERT_EQ(gen_test_init(&b, nullptr), GEN_TEST_OK);
    static_assert(sizeof(gen_test_real) == 8, "gen_test is float64");
    static_assert(sizeof(rodbot_mpc_real) == 4, "rodbot_mpc is float32");
    double x[GEN_TEST_N + 1], y[GEN_TEST_N + 1], th[GEN_TEST_N + 1];
    for (int k = 0; k <= GEN_TEST_N; ++k) {
        x[k] = 0.2 * k;
        y[k] = 0;
        th[k] = 0;
    }
    ASSERT_EQ(gen_test_set_reference(&b, x, y, th), GEN_TEST_OK);
    const double state[3] = {0.0, 0.05, 0.0};
    gen_test_info info;
    ASSERT_EQ(gen_test_solve(&b, state, &info), GEN_TEST_OK);
    EXPECT_EQ(info.status, GEN_TEST_SOLVED);
    double u[2];
    gen_test_get_command(&b, u);
    EXPECT_LE(std::abs(u[1]), 4.0 * u[0] + 1e-12);  // the turning constraint |ω| ≤ κ v of gen_test
}

TEST(GeneratedApi, ManifestSizesMatchTheCompiler) {
    for (const auto& [file, size] : {std::pair<std::string, std::size_t>{RODBOT_MPC_MANIFEST, sizeof(rodbot_mpc_workspace)},
                                     {GEN_TEST_MANIFEST, sizeof(gen_test_workspace)}}) {
        std::ifstream in(file);
        ASSERT_TRUE(in) << file;
        const auto manifest = nlohmann::json::parse(in);
        EXPECT_EQ(manifest["static_objects_bytes"]["workspace (RAM, one per solver instance)"].get<std::size_t>(), size)
            << file;
    }
}

}  // namespace
