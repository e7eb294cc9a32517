// The linear problem's parts beyond the bead (affine_rows: an ltv model with an affine term, rate terms,
// tracking of both references, a hard state group on some stages, a hard and a soft input group) against the
// harness's host model and the reference solver on random instances; and the new entry points' bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "affine_rows.h"
#include "linear_qp_model.h"

namespace cc = magmpc::crosscheck;

namespace {

constexpr int N = AFFINE_ROWS_N, NX = AFFINE_ROWS_NX, NU = AFFINE_ROWS_NU;

struct Case {
    cc::LinearInstance in;
    double A[N][NX][NX], B[N][NX][NU], c[N][NX], xr[N + 1][NX], ur[N][NU], x0[NX], u_prev[NU];
};

Case random_case(std::mt19937& rng) {
    std::uniform_real_distribution<double> small(-0.2, 0.2), unit(-1, 1), state(-3, 3);
    Case k;
    for (int s = 0; s < N; ++s) {
        Eigen::MatrixXd A = Eigen::MatrixXd::Identity(NX, NX), B(NX, NU);
        Eigen::VectorXd c(NX);
        for (int i = 0; i < NX; ++i) {
            for (int j = 0; j < NX; ++j) A(i, j) += 0.5 * small(rng);
            for (int j = 0; j < NU; ++j) B(i, j) = unit(rng) * 0.3;
            c[i] = small(rng);
        }
        for (int i = 0; i < NX; ++i) {
            for (int j = 0; j < NX; ++j) k.A[s][i][j] = A(i, j);
            for (int j = 0; j < NU; ++j) k.B[s][i][j] = B(i, j);
            k.c[s][i] = c[i];
        }
        k.in.A.push_back(A);
        k.in.B.push_back(B);
        k.in.c.push_back(c);
    }
    for (int s = 0; s <= N; ++s) {
        Eigen::VectorXd r(NX), u(NU);
        for (int i = 0; i < NX; ++i) k.xr[s][i] = r[i] = state(rng);  // far-off samples: the rows bind
        k.in.x_ref.push_back(r);
        if (s < N) {
            for (int i = 0; i < NU; ++i) k.ur[s][i] = u[i] = unit(rng);
            k.in.u_ref.push_back(u);
        }
    }
    k.in.x0 = Eigen::VectorXd(NX);
    for (int i = 0; i < NX; ++i) k.x0[i] = k.in.x0[i] = unit(rng);
    k.in.u_prev = Eigen::VectorXd(NU);
    for (int i = 0; i < NU; ++i) k.u_prev[i] = (*k.in.u_prev)[i] = 0.6 * unit(rng);
    return k;
}

TEST(LinearProblem, AffineTrackingAndRowGroupsMatchTheReferenceSolver) {
    const cc::ProblemSpec spec = cc::read_problem_spec(MAGMPC_AFFINE_ROWS_SPEC);
    ASSERT_TRUE(spec.affine && spec.tracking);
    ASSERT_EQ(spec.groups.size(), 3u);
    std::mt19937 rng(31);
    static affine_rows_workspace ws;
    ASSERT_EQ(affine_rows_init(&ws, nullptr), AFFINE_ROWS_OK);
    double worst = 0, worst_violation = 0;
    int wall_active = 0, balance_violated = 0, infeasible_cases = 0;
    for (int t = 0; t < 200; ++t) {
        const Case k = random_case(rng);
        const cc::LinearQp host = cc::build_linear_qp(spec, k.in);
        const cc::LinearReference ref = cc::solve_linear_reference(spec, host);
        ASSERT_TRUE(ref.result.status == magmpc::reference::Status::kSolved ||
                    ref.result.status == magmpc::reference::Status::kPrimalInfeasible) << "case " << t;
        const bool infeasible = ref.result.status == magmpc::reference::Status::kPrimalInfeasible;
        ASSERT_EQ(affine_rows_set_dynamics(&ws, k.A, k.B), AFFINE_ROWS_OK);
        ASSERT_EQ(affine_rows_set_affine(&ws, k.c), AFFINE_ROWS_OK);
        ASSERT_EQ(affine_rows_set_reference(&ws, k.xr, k.ur), AFFINE_ROWS_OK);
        ASSERT_EQ(affine_rows_set_previous_input(&ws, k.u_prev), AFFINE_ROWS_OK);
        affine_rows_info info;
        ASSERT_EQ(affine_rows_solve(&ws, k.x0, &info), AFFINE_ROWS_OK);
        if (infeasible) {  // the hard wall, supply or state box cannot all hold: the caller must be told
            EXPECT_EQ(info.status, AFFINE_ROWS_PRIMAL_INFEASIBLE) << "case " << t;
            ++infeasible_cases;
            continue;
        }
        EXPECT_EQ(info.status, AFFINE_ROWS_SOLVED) << "case " << t;
        double x[N + 1][NX], u[N][NU];
        ASSERT_EQ(affine_rows_get_trajectory(&ws, x, u), AFFINE_ROWS_OK);
        Eigen::VectorXd U(N * NU);
        for (int s = 0; s < N; ++s)
            for (int i = 0; i < NU; ++i) {
                U[s * NU + i] = u[s][i];
                worst = std::max(worst, std::abs(u[s][i] - ref.result.x[s * NU + i]));
            }
        worst_violation = std::max(worst_violation, cc::linear_violation(spec, host, k.in, U));
        // the predicted states are the model's, the affine term included
        for (int s = 0; s < N; ++s)
            for (int i = 0; i < NX; ++i) {
                double v = k.c[s][i];
                for (int j = 0; j < NX; ++j) v += k.A[s][i][j] * x[s][j];
                for (int j = 0; j < NU; ++j) v += k.B[s][i][j] * u[s][j];
                EXPECT_NEAR(x[s + 1][i], v, 1e-9) << "case " << t << " stage " << s;
            }
        const Eigen::VectorXd& z = ref.result.x;
        for (int s = 2; s <= 6; ++s)  // the wall on x_2..x_6 (z's x_k at N·nu + nx·(k − 1))
            wall_active += std::abs(z[N * NU + NX * (s - 1)] + z[N * NU + NX * (s - 1) + 1] - 1) <= 1e-6;
        for (int s = 1; s < N; ++s) balance_violated += z[s * NU] - z[s * NU + 1] > 0.5 + 1e-6;
    }
    // measured: 2.8e-7 (the default tolerances), hard rows violated by 3.9e-10 at most
    EXPECT_LE(worst, 1e-6);
    EXPECT_LE(worst_violation, 1e-9);
    // the families the instances are for (measured 5 infeasible, the wall active 43 times, the balance violated
    // at the optimum 4 times): each occurs
    EXPECT_GE(infeasible_cases, 1);
    EXPECT_GT(wall_active, 20);
    EXPECT_GE(balance_violated, 1);
    std::printf("affine_rows: 200 cases, %d infeasible, worst |U - U*| %.2e, violation %.2e, wall active %d, balance violated %d\n",
                infeasible_cases, worst, worst_violation, wall_active, balance_violated);
}

TEST(LinearProblem, TheNewEntryPointsRefuseBadInput) {
    static affine_rows_workspace ws;
    ASSERT_EQ(affine_rows_init(&ws, nullptr), AFFINE_ROWS_OK);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    double xr[N + 1][NX] = {}, c[N][NX] = {};
    xr[3][1] = nan;
    EXPECT_EQ(affine_rows_set_reference(&ws, xr, nullptr), AFFINE_ROWS_ERROR_BAD_INPUT);
    c[N - 1][0] = std::numeric_limits<double>::infinity();
    EXPECT_EQ(affine_rows_set_affine(&ws, c), AFFINE_ROWS_ERROR_BAD_INPUT);
    double lo[N] = {}, hi[N] = {};
    for (int s = 0; s < N; ++s) {
        lo[s] = -1;
        hi[s] = 1;
    }
    EXPECT_EQ(affine_rows_set_row_bounds(&ws, AFFINE_ROWS_ROWS_WALL, lo, hi), AFFINE_ROWS_OK);
    EXPECT_EQ(affine_rows_set_row_bounds(&ws, 3, lo, hi), AFFINE_ROWS_ERROR_BAD_INPUT);  // three groups
    EXPECT_EQ(affine_rows_set_row_bounds(&ws, -1, lo, hi), AFFINE_ROWS_ERROR_BAD_INPUT);
    EXPECT_EQ(affine_rows_set_row_bounds(&ws, AFFINE_ROWS_ROWS_SUPPLY, nullptr, hi), AFFINE_ROWS_ERROR_BAD_INPUT);
    lo[4] = 2;  // lo > hi on one stage
    EXPECT_EQ(affine_rows_set_row_bounds(&ws, AFFINE_ROWS_ROWS_SUPPLY, lo, hi), AFFINE_ROWS_ERROR_BAD_INPUT);
    lo[4] = nan;
    EXPECT_EQ(affine_rows_set_row_bounds(&ws, AFFINE_ROWS_ROWS_BALANCE, lo, hi), AFFINE_ROWS_ERROR_BAD_INPUT);
    static_assert(AFFINE_ROWS_ROWS_WALL_COUNT == 1 && AFFINE_ROWS_ROWS_BALANCE == 2, "the groups in the spec's order");
}

TEST(LinearProblem, RowBoundsSetAtRunTimeHold) {
    // The wall moved to x_0 + x_1 ≤ −0.5 on every stage it names: the prediction keeps it (hard).
    static affine_rows_workspace ws;
    ASSERT_EQ(affine_rows_init(&ws, nullptr), AFFINE_ROWS_OK);
    double A[N][NX][NX] = {}, B[N][NX][NU] = {};
    for (int s = 0; s < N; ++s) {
        for (int i = 0; i < NX; ++i) A[s][i][i] = 1;
        B[s][0][0] = B[s][1][1] = 0.1;
    }
    ASSERT_EQ(affine_rows_set_dynamics(&ws, A, B), AFFINE_ROWS_OK);
    double xr[N + 1][NX] = {};
    for (int s = 0; s <= N; ++s) xr[s][0] = xr[s][1] = 2;  // pulls across the wall
    ASSERT_EQ(affine_rows_set_reference(&ws, xr, nullptr), AFFINE_ROWS_OK);
    double lo[N], hi[N];
    for (int s = 0; s < N; ++s) {
        lo[s] = -AFFINE_ROWS_NO_BOUND;
        hi[s] = -0.5;
    }
    ASSERT_EQ(affine_rows_set_row_bounds(&ws, AFFINE_ROWS_ROWS_WALL, lo, hi), AFFINE_ROWS_OK);
    const double x0[NX] = {-0.5, -0.5, 0};
    affine_rows_info info;
    ASSERT_EQ(affine_rows_solve(&ws, x0, &info), AFFINE_ROWS_OK);
    ASSERT_EQ(info.status, AFFINE_ROWS_SOLVED);
    double x[N + 1][NX], u[N][NU];
    ASSERT_EQ(affine_rows_get_trajectory(&ws, x, u), AFFINE_ROWS_OK);
    for (int s = 2; s <= 6; ++s) EXPECT_LE(x[s][0] + x[s][1], -0.5 + 1e-7) << "x_" << s;
    EXPECT_GT(x[N][0] + x[N][1], -0.5);  // x_7, x_8 are free of the wall and move towards the reference
}

}  // namespace
