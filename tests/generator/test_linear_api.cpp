// The generated linear-model API as a user calls it: dint (lti, float32, ellipsoidal terminal set) and
// lateral (ltv, float64) linked into one program, bad input refused with the workspace unchanged, the input
// to apply always inside its bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dint.h"
#include "lateral.h"

namespace {

TEST(LinearApi, LtiSolvesAndKeepsTheInputInsideItsBounds) {
    static dint_workspace ws;
    ASSERT_EQ(dint_init(&ws, nullptr), DINT_OK);
    const dint_real x0[DINT_NX] = {0.5f, -0.2f};
    dint_info info;
    ASSERT_EQ(dint_solve(&ws, x0, &info), DINT_OK);
    EXPECT_EQ(info.status, DINT_SOLVED);
    dint_real u[DINT_NU];
    ASSERT_EQ(dint_get_input(&ws, u), DINT_OK);
    EXPECT_LE(std::abs(u[0]), 1.0f);
    EXPECT_LT(u[0], 0.0f);  // pushes the positive position back
    dint_real x[DINT_N + 1][DINT_NX];
    dint_real us[DINT_N][DINT_NU];
    ASSERT_EQ(dint_get_trajectory(&ws, x, us), DINT_OK);
    EXPECT_EQ(x[0][0], x0[0]);
    // The predicted trajectory follows the spec's dynamics (A = [[1, .1], [0, 1]], B = [.005, .1]).
    for (int k = 0; k < DINT_N; ++k) {
        EXPECT_NEAR(x[k + 1][0], x[k][0] + 0.1f * x[k][1] + 0.005f * us[k][0], 2e-4);
        EXPECT_NEAR(x[k + 1][1], x[k][1] + 0.1f * us[k][0], 2e-4);
    }
}

TEST(LinearApi, AColdStartIsColdInEverything) {
    // warm_start 0: the same problem solved twice does the same work twice — the adapted ADMM penalty of the
    // first solve does not carry over (dint is ADMM: its terminal set is an ellipsoid).
    dint_settings settings;
    dint_default_settings(&settings);
    settings.warm_start = 0;
    static dint_workspace ws;
    ASSERT_EQ(dint_init(&ws, &settings), DINT_OK);
    const dint_real x0[DINT_NX] = {-2.0f, 1.4f};  // a solve that adapts ρ (0.1 → 0.63, 105 iterations)
    dint_info first, second;
    ASSERT_EQ(dint_solve(&ws, x0, &first), DINT_OK);
    ASSERT_EQ(dint_solve(&ws, x0, &second), DINT_OK);
    EXPECT_EQ(first.status, DINT_SOLVED);
    EXPECT_EQ(second.status, first.status);
    EXPECT_EQ(second.iterations, first.iterations);
    EXPECT_EQ(second.rho, first.rho);
    EXPECT_NE(first.rho, settings.rho);  // the first solve adapted its penalty
}

TEST(LinearApi, BadInputIsRefusedAndTheCommandStaysSafe) {
    static dint_workspace ws;
    ASSERT_EQ(dint_init(&ws, nullptr), DINT_OK);
    const dint_real bad[DINT_NX] = {std::numeric_limits<float>::quiet_NaN(), 0.0f};
    dint_info info;
    EXPECT_EQ(dint_solve(&ws, bad, &info), DINT_ERROR_BAD_INPUT);
    EXPECT_EQ(info.status, DINT_BAD_INPUT);
    dint_real u[DINT_NU] = {5.0f};
    ASSERT_EQ(dint_get_input(&ws, u), DINT_OK);
    EXPECT_EQ(u[0], 0.0f);  // the clamped zero input

    static dint_real ul[DINT_N][DINT_NU], uh[DINT_N][DINT_NU], xl[DINT_N][DINT_NX], xh[DINT_N][DINT_NX];
    for (int k = 0; k < DINT_N; ++k) {
        ul[k][0] = -0.5f;
        uh[k][0] = 0.5f;
        xl[k][0] = xl[k][1] = -DINT_NO_BOUND;
        xh[k][0] = xh[k][1] = DINT_NO_BOUND;
    }
    ul[3][0] = 0.7f;  // lo > hi
    EXPECT_EQ(dint_set_bounds(&ws, ul, uh, nullptr, nullptr), DINT_ERROR_BAD_INPUT);
    ul[3][0] = -0.5f;
    EXPECT_EQ(dint_set_bounds(&ws, ul, nullptr, nullptr, nullptr), DINT_ERROR_BAD_INPUT);  // half a pair
    xh[0][1] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(dint_set_bounds(&ws, ul, uh, xl, xh), DINT_ERROR_BAD_INPUT);
    xh[0][1] = DINT_NO_BOUND;
    ASSERT_EQ(dint_set_bounds(&ws, ul, uh, xl, xh), DINT_OK);
    const dint_real far[DINT_NX] = {5.0f, 0.0f};
    ASSERT_EQ(dint_solve(&ws, far, &info), DINT_OK);
    ASSERT_EQ(dint_get_input(&ws, u), DINT_OK);
    EXPECT_GE(u[0], -0.5f);  // the run-time bound, not the spec's ±1
    EXPECT_LE(u[0], 0.5f);
}

TEST(LinearApi, LtvNeedsDynamicsAndRefusesNonFiniteOnes) {
    static lateral_workspace ws;
    ASSERT_EQ(lateral_init(&ws, nullptr), LATERAL_OK);
    const lateral_real x0[LATERAL_NX] = {0.3, 0.05, 0.0};
    lateral_info info;
    EXPECT_EQ(lateral_solve(&ws, x0, &info), LATERAL_ERROR_NO_DYNAMICS);
    static lateral_real A[LATERAL_N][LATERAL_NX][LATERAL_NX], B[LATERAL_N][LATERAL_NX][LATERAL_NU];
    for (int k = 0; k < LATERAL_N; ++k) {
        // Lateral offset ← heading error ← its rate ← steering rate; the trim moves the offset directly.
        const double T = LATERAL_SAMPLE_TIME, v = 1.0 + 0.05 * k;
        const double a[3][3] = {{1, v * T, 0}, {0, 1, T}, {0, 0, 1}};
        const double b[3][2] = {{0, T}, {0, 0}, {T, 0}};
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) A[k][i][j] = a[i][j];
            for (int j = 0; j < 2; ++j) B[k][i][j] = b[i][j];
        }
    }
    A[2][1][1] = std::numeric_limits<double>::infinity();
    EXPECT_EQ(lateral_set_dynamics(&ws, A, B), LATERAL_ERROR_BAD_INPUT);
    EXPECT_EQ(lateral_solve(&ws, x0, &info), LATERAL_ERROR_NO_DYNAMICS);  // nothing was taken
    A[2][1][1] = 1.0;
    ASSERT_EQ(lateral_set_dynamics(&ws, A, B), LATERAL_OK);
    ASSERT_EQ(lateral_solve(&ws, x0, &info), LATERAL_OK);
    EXPECT_EQ(info.status, LATERAL_SOLVED);
    lateral_real x[LATERAL_N + 1][LATERAL_NX];
    lateral_real u[LATERAL_N][LATERAL_NU];
    ASSERT_EQ(lateral_get_trajectory(&ws, x, u), LATERAL_OK);
    for (int i = 0; i < LATERAL_NX; ++i) EXPECT_LE(std::abs(x[LATERAL_N][i]), (i == 0 ? 0.5 : i == 1 ? 0.3 : 1.0) + 1e-6);
}

}  // namespace
