// The input-rate terms as a user meets them (weights.rate, constraints.input_rate; magmpc/unicycle.h): the
// generated solver of tests/crosscheck/specs/rate.yaml.in at N = 4 (float64) against the paper's rodbot_mpc
// on the same instance — the rate box holds at every stage, the first step is measured from the command in
// force, and set_previous_input refuses and clamps what it should. The cross-check (crosscheck_rate_*)
// compares the solutions with the reference solver's on a host model written without the augmentation.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "rate_n4_f64.h"
#include "rate_weight_f64.h"
#include "rodbot_mpc.h"

namespace {

constexpr double kStepV = 0.25, kStepOmega = 0.2;  // the spec's bounds per second × T = 1 s

template <class Real, int N>
void line(Real (&x)[N], Real (&y)[N], Real (&th)[N]) {
    for (int k = 0; k < N; ++k) {
        x[k] = static_cast<Real>(0.5 * k);
        y[k] = 0;
        th[k] = 0;
    }
}

/// 0.5 mm left of a straight reference at 0.5 mm/s, heading 0.3 rad away from it: the paper's MPC turns at
/// its bound at once.
struct Instance {
    double state[3] = {0.0, 0.5, 0.3};
    double previous[2] = {0.5, 0.0};
};

TEST(RateTerms, WithoutThemTheFirstCommandJumpsToTheBound) {
    static rodbot_mpc_workspace ws;
    ASSERT_EQ(rodbot_mpc_init(&ws, nullptr), RODBOT_MPC_OK);
    float x[RODBOT_MPC_N + 1], y[RODBOT_MPC_N + 1], th[RODBOT_MPC_N + 1];
    line(x, y, th);
    ASSERT_EQ(rodbot_mpc_set_reference(&ws, x, y, th), RODBOT_MPC_OK);
    const Instance in;
    const float s[3] = {static_cast<float>(in.state[0]), static_cast<float>(in.state[1]), static_cast<float>(in.state[2])};
    const float previous[2] = {0.5f, 0.0f};
    ASSERT_EQ(rodbot_mpc_set_previous_input(&ws, previous), RODBOT_MPC_OK);  // no effect here: no rate terms
    rodbot_mpc_info info;
    ASSERT_EQ(rodbot_mpc_solve(&ws, s, &info), RODBOT_MPC_OK);
    ASSERT_EQ(info.status, RODBOT_MPC_SOLVED);
    float u[2];
    ASSERT_EQ(rodbot_mpc_get_command(&ws, u), RODBOT_MPC_OK);
    EXPECT_LT(u[1], -kStepOmega - 0.1);  // the jump the rate box forbids
}

TEST(RateTerms, TheRateBoxHoldsFromTheCommandInForceAtEveryStage) {
    static rate_n4_f64_workspace ws;
    ASSERT_EQ(rate_n4_f64_init(&ws, nullptr), RATE_N4_F64_OK);
    EXPECT_EQ(RATE_N4_F64_NX, 3);     // the model's state (x, y, θ), as a linear header names it
    EXPECT_EQ(RATE_N4_F64_QP_NX, 5);  // the QP's: and the input in force
    double x[RATE_N4_F64_N + 1], y[RATE_N4_F64_N + 1], th[RATE_N4_F64_N + 1];
    line(x, y, th);
    ASSERT_EQ(rate_n4_f64_set_reference(&ws, x, y, th), RATE_N4_F64_OK);
    for (const double w_prev : {0.0, 0.3, -0.3}) {
        const Instance in;
        const double previous[2] = {in.previous[0], w_prev};
        ASSERT_EQ(rate_n4_f64_set_previous_input(&ws, previous), RATE_N4_F64_OK);
        rate_n4_f64_info info;
        ASSERT_EQ(rate_n4_f64_solve(&ws, in.state, &info), RATE_N4_F64_OK);
        ASSERT_EQ(info.status, RATE_N4_F64_SOLVED) << "ω_-1 = " << w_prev;
        double xs[RATE_N4_F64_N + 1][3], us[RATE_N4_F64_N][2], u[2];
        ASSERT_EQ(rate_n4_f64_get_trajectory(&ws, xs, us), RATE_N4_F64_OK);
        ASSERT_EQ(rate_n4_f64_get_command(&ws, u), RATE_N4_F64_OK);
        EXPECT_NEAR(u[0], us[0][0], 1e-12);
        EXPECT_NEAR(u[1], us[0][1], 1e-12);
        double worst = 0;  // how far the box binds: some stage steps by (nearly) its bound
        for (int k = 0; k < RATE_N4_F64_N; ++k) {
            const double* before = k == 0 ? previous : us[k - 1];
            const double dv = us[k][0] - before[0], dw = us[k][1] - before[1];
            EXPECT_LE(std::abs(dv), kStepV + 1e-7) << "stage " << k << ", ω_-1 = " << w_prev;
            EXPECT_LE(std::abs(dw), kStepOmega + 1e-7) << "stage " << k << ", ω_-1 = " << w_prev;
            worst = std::max(worst, std::abs(dw));
        }
        EXPECT_GT(worst, kStepOmega - 1e-6) << "ω_-1 = " << w_prev;  // the turn is rate-limited somewhere
        if (w_prev >= 0) {  // turning straight or the wrong way: the first step is the largest turn right allowed
            EXPECT_NEAR(u[1], w_prev - kStepOmega, 1e-6) << "ω_-1 = " << w_prev;
        }
    }
}

TEST(RateTerms, SetPreviousInputRefusesNonFiniteAndClampsIntoTheBounds) {
    static rate_n4_f64_workspace ws;
    ASSERT_EQ(rate_n4_f64_init(&ws, nullptr), RATE_N4_F64_OK);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double bad[2] = {nan, 0.0};
    EXPECT_EQ(rate_n4_f64_set_previous_input(nullptr, bad), RATE_N4_F64_ERROR_BAD_INPUT);
    EXPECT_EQ(rate_n4_f64_set_previous_input(&ws, bad), RATE_N4_F64_ERROR_BAD_INPUT);
    EXPECT_EQ(ws.has_previous_input, 0);
    const double over[2] = {5.0, -3.0};  // v ≤ 1, |ω| ≤ π/8 and inside the cone |ω| ≤ 2 v
    ASSERT_EQ(rate_n4_f64_set_previous_input(&ws, over), RATE_N4_F64_OK);
    EXPECT_EQ(ws.previous_input[0], 1.0);
    EXPECT_NEAR(ws.previous_input[1], -0.39269908169872414, 1e-15);
    ASSERT_EQ(rate_n4_f64_set_previous_input(&ws, nullptr), RATE_N4_F64_OK);  // forgotten
    EXPECT_EQ(ws.has_previous_input, 0);
    // With none set, the first step is measured from the reference's first input: on a line at 0.5 mm/s
    // the robot on the reference stays at it.
    double x[RATE_N4_F64_N + 1], y[RATE_N4_F64_N + 1], th[RATE_N4_F64_N + 1];
    line(x, y, th);
    ASSERT_EQ(rate_n4_f64_set_reference(&ws, x, y, th), RATE_N4_F64_OK);
    const double on[3] = {0.0, 0.0, 0.0};
    rate_n4_f64_info info;
    ASSERT_EQ(rate_n4_f64_solve(&ws, on, &info), RATE_N4_F64_OK);
    double u[2];
    ASSERT_EQ(rate_n4_f64_get_command(&ws, u), RATE_N4_F64_OK);
    EXPECT_NEAR(u[0], 0.5, 1e-6);
    EXPECT_NEAR(u[1], 0.0, 1e-6);
}

TEST(RateTerms, AWeightAloneLeavesTheRateRowsOpenAndDampsTheFirstStep) {
    static rate_weight_f64_workspace ws;
    ASSERT_EQ(rate_weight_f64_init(&ws, nullptr), RATE_WEIGHT_F64_OK);
    double x[RATE_WEIGHT_F64_N + 1], y[RATE_WEIGHT_F64_N + 1], th[RATE_WEIGHT_F64_N + 1];
    line(x, y, th);
    ASSERT_EQ(rate_weight_f64_set_reference(&ws, x, y, th), RATE_WEIGHT_F64_OK);
    const Instance in;
    ASSERT_EQ(rate_weight_f64_set_previous_input(&ws, in.previous), RATE_WEIGHT_F64_OK);
    rate_weight_f64_info info;
    ASSERT_EQ(rate_weight_f64_solve(&ws, in.state, &info), RATE_WEIGHT_F64_OK);
    ASSERT_EQ(info.status, RATE_WEIGHT_F64_SOLVED);
    EXPECT_LE(info.iterations, 15);
    for (int k = 0; k < RATE_WEIGHT_F64_N; ++k)
        for (int r = 0; r < RATE_WEIGHT_F64_NCU; ++r) {  // open: not T·1e30, which would pass for a bound
            EXPECT_LE(ws.qp.lu[k][r], -1e30) << k << ", " << r;
            EXPECT_GE(ws.qp.uu[k][r], 1e30) << k << ", " << r;
        }
    double u[2];
    ASSERT_EQ(rate_weight_f64_get_command(&ws, u), RATE_WEIGHT_F64_OK);
    EXPECT_LT(u[1], 0.0);  // turning back toward the line
    EXPECT_GT(u[1], -0.39269908169872414 + 0.05);  // but not at once to the bound, as rodbot_mpc does
}

TEST(RateTerms, TheManifestStatesThem) {
    std::ifstream in(RATE_MANIFEST);
    ASSERT_TRUE(in) << RATE_MANIFEST;
    const auto m = nlohmann::json::parse(in);
    EXPECT_EQ(m["dimensions"]["nx"], 5);
    EXPECT_EQ(m["dimensions"]["input_rows_per_stage"], 2);  // the rate box
    EXPECT_EQ(m["input_rate"]["weight"], nlohmann::json::array({2.0, 20.0}));
    EXPECT_EQ(m["input_rate"]["omega_per_s"], nlohmann::json::array({-0.2, 0.2}));
    EXPECT_EQ(m["m4f_instructions"]["model"].get<std::string>().rfind("none", 0), 0u);  // not fitted for nx = 5
}

}  // namespace
