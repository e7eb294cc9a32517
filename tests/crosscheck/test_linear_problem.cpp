// The linear problem's parts beyond the bead (affine_rows: an ltv model with an affine term, rate terms,
// tracking of both references, a hard state group on some stages, a hard and a soft input group) against the
// harness's host model and the reference solver on random instances; and the new entry points' bad input.
// Compiled once per method: MAGMPC_CC_HEADER and MAGMPC_CC_DESCRIPTOR name the generated solver (affine_rows, the
// interior point; affine_rows_admm, the same spec with ADMM), MAGMPC_CC_U_TOL and MAGMPC_CC_VIOLATION_TOL its
// bounds, MAGMPC_AFFINE_ROWS_SPEC its spec.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include MAGMPC_CC_HEADER
#include "linear_qp_model.h"
#include "random_affine_case.h"

namespace cc = magmpc::crosscheck;

namespace {

using D = MAGMPC_CC_DESCRIPTOR;
constexpr int N = D::N, NX = D::NX, NU = D::NU;
constexpr int kOk = MAGMPC_OK, kBadInput = MAGMPC_ERROR_BAD_INPUT;
constexpr double kNoBound = MAGMPC_NO_BOUND;
enum { kWall, kSupply, kBalance };  // the groups in the spec's order

struct Case : cc::AffineCase<N, NX, NU> {
    double Q[NX][NX], R[NU][NU], P[NX][NX];
};

/// A random positive semidefinite n × n matrix: a diagonal in [0.05, 3] plus a rank-one term (full, coupled).
Eigen::MatrixXd random_weight(std::mt19937& rng, int n) {
    std::uniform_real_distribution<double> diag(0.05, 3), unit(-1, 1);
    Eigen::VectorXd v(n);
    Eigen::MatrixXd W = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) {
        W(i, i) = diag(rng);
        v[i] = unit(rng);
    }
    return W + 0.5 * v * v.transpose();
}

Case random_case(std::mt19937& rng) {
    Case k;
    cc::draw_affine_case(rng, 0.3, 1.0, 1.0, k);
    k.in.Q = random_weight(rng, NX);
    k.in.R = random_weight(rng, NU);
    k.in.P = random_weight(rng, NX);
    for (int i = 0; i < NX; ++i)
        for (int j = 0; j < NX; ++j) {
            k.Q[i][j] = (*k.in.Q)(i, j);
            k.P[i][j] = (*k.in.P)(i, j);
        }
    for (int i = 0; i < NU; ++i)
        for (int j = 0; j < NU; ++j) k.R[i][j] = (*k.in.R)(i, j);
    return k;
}

TEST(LinearProblem, AffineTrackingAndRowGroupsMatchTheReferenceSolver) {
    const cc::ProblemSpec spec = cc::read_problem_spec(MAGMPC_AFFINE_ROWS_SPEC);
    ASSERT_TRUE(spec.affine && spec.tracking);
    ASSERT_EQ(spec.groups.size(), 3u);
    std::mt19937 rng(31);
    static D::workspace ws;
    ASSERT_EQ(D::init(&ws, nullptr), kOk);
    double worst = 0, worst_violation = 0;
    int wall_active = 0, balance_violated = 0, infeasible_cases = 0;
    for (int t = 0; t < 200; ++t) {
        const Case k = random_case(rng);
        const cc::LinearQp host = cc::build_linear_qp(spec, k.in);
        const cc::LinearReference ref = cc::solve_linear_reference(spec, host);
        ASSERT_TRUE(ref.result.status == magmpc::reference::Status::kSolved ||
                    ref.result.status == magmpc::reference::Status::kPrimalInfeasible) << "case " << t;
        const bool infeasible = ref.result.status == magmpc::reference::Status::kPrimalInfeasible;
        ASSERT_EQ(cc::set_affine_case<D>(&ws, k), kOk);
        ASSERT_EQ(D::set_weights(&ws, k.Q, k.R, k.P), kOk);
        D::info info;
        ASSERT_EQ(D::solve(&ws, k.x0, &info), kOk);
        if (infeasible) {  // the hard wall, supply or state box cannot all hold: the caller must be told
            EXPECT_EQ(info.status, MAGMPC_STATUS_PRIMAL_INFEASIBLE) << "case " << t;
            ++infeasible_cases;
            continue;
        }
        EXPECT_EQ(info.status, MAGMPC_STATUS_SOLVED) << "case " << t;
        double x[N + 1][NX], u[N][NU];
        ASSERT_EQ(D::get_trajectory(&ws, x, u), kOk);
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
    // measured with random weights: interior point 1.6e-7 (the default tolerances), hard rows violated by 1.8e-15
    // at most; ADMM (eps 1e-7) 5.9e-7 and 8.2e-8
    EXPECT_LE(worst, MAGMPC_CC_U_TOL);
    EXPECT_LE(worst_violation, MAGMPC_CC_VIOLATION_TOL);
    // the families the instances are for (measured 3 infeasible, the wall active 38 times, the balance violated
    // at the optimum 11 times): each occurs
    EXPECT_GE(infeasible_cases, 1);
    EXPECT_GT(wall_active, 20);
    EXPECT_GE(balance_violated, 1);
    std::printf("%s: 200 cases, %d infeasible, worst |U - U*| %.2e, violation %.2e, wall active %d, balance violated %d\n",
                D::name, infeasible_cases, worst, worst_violation, wall_active, balance_violated);
}

TEST(LinearProblem, TheNewEntryPointsRefuseBadInput) {
    static D::workspace ws;
    ASSERT_EQ(D::init(&ws, nullptr), kOk);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    double xr[N + 1][NX] = {}, c[N][NX] = {};
    xr[3][1] = nan;
    EXPECT_EQ(D::set_reference(&ws, xr, nullptr), kBadInput);
    c[N - 1][0] = std::numeric_limits<double>::infinity();
    EXPECT_EQ(D::set_affine(&ws, c), kBadInput);
    double lo[N] = {}, hi[N] = {};
    for (int s = 0; s < N; ++s) {
        lo[s] = -1;
        hi[s] = 1;
    }
    EXPECT_EQ(D::set_row_bounds(&ws, kWall, lo, hi), kOk);
    EXPECT_EQ(D::set_row_bounds(&ws, 3, lo, hi), kBadInput);  // three groups
    EXPECT_EQ(D::set_row_bounds(&ws, -1, lo, hi), kBadInput);
    EXPECT_EQ(D::set_row_bounds(&ws, kSupply, nullptr, hi), kBadInput);
    lo[4] = 2;  // lo > hi on one stage
    EXPECT_EQ(D::set_row_bounds(&ws, kSupply, lo, hi), kBadInput);
    lo[4] = nan;
    EXPECT_EQ(D::set_row_bounds(&ws, kBalance, lo, hi), kBadInput);
    // weights: not symmetric, indefinite, NaN, NULL
    double Q[NX][NX] = {{1, 0.5, 0}, {0, 1, 0}, {0, 0, 1}}, R[NU][NU] = {{1, 0}, {0, 1}};
    EXPECT_EQ(D::set_weights(&ws, Q, R, nullptr), kBadInput);
    Q[0][1] = 0;
    EXPECT_EQ(D::set_weights(&ws, Q, R, nullptr), kOk);
    R[1][1] = -1e-3;
    EXPECT_EQ(D::set_weights(&ws, Q, R, nullptr), kBadInput);
    R[1][1] = 0;  // semidefinite: allowed
    EXPECT_EQ(D::set_weights(&ws, Q, R, nullptr), kOk);
    Q[2][2] = nan;
    EXPECT_EQ(D::set_weights(&ws, Q, R, nullptr), kBadInput);
    EXPECT_EQ(D::set_weights(&ws, nullptr, R, nullptr), kBadInput);
}

TEST(LinearProblem, RowBoundsSetAtRunTimeHold) {
    // The wall moved to x_0 + x_1 ≤ −0.5 on every stage it names: the prediction keeps it (hard).
    static D::workspace ws;
    ASSERT_EQ(D::init(&ws, nullptr), kOk);
    double A[N][NX][NX] = {}, B[N][NX][NU] = {};
    for (int s = 0; s < N; ++s) {
        for (int i = 0; i < NX; ++i) A[s][i][i] = 1;
        B[s][0][0] = B[s][1][1] = 0.1;
    }
    ASSERT_EQ(D::set_dynamics(&ws, A, B), kOk);
    double xr[N + 1][NX] = {};
    for (int s = 0; s <= N; ++s) xr[s][0] = xr[s][1] = 2;  // pulls across the wall
    ASSERT_EQ(D::set_reference(&ws, xr, nullptr), kOk);
    double lo[N], hi[N];
    for (int s = 0; s < N; ++s) {
        lo[s] = -kNoBound;
        hi[s] = -0.5;
    }
    ASSERT_EQ(D::set_row_bounds(&ws, kWall, lo, hi), kOk);
    const double x0[NX] = {-0.5, -0.5, 0};
    D::info info;
    ASSERT_EQ(D::solve(&ws, x0, &info), kOk);
    ASSERT_EQ(info.status, MAGMPC_STATUS_SOLVED);
    double x[N + 1][NX], u[N][NU];
    ASSERT_EQ(D::get_trajectory(&ws, x, u), kOk);
    for (int s = 2; s <= 6; ++s) EXPECT_LE(x[s][0] + x[s][1], -0.5 + 1e-7) << "x_" << s;
    EXPECT_GT(x[N][0] + x[N][1], -0.5);  // x_7, x_8 are free of the wall and move towards the reference
}

TEST(LinearProblem, FarOffAndNaNReferencesGiveAFiniteCommandInsideTheBounds) {
    // A reference 1e6 away: the hard boxes hold the prediction, the command saturates inside its bounds. A NaN
    // reference is refused and the last one kept: the next solve gives the same command bit for bit.
    static D::workspace ws;
    ASSERT_EQ(D::init(&ws, nullptr), kOk);
    double A[N][NX][NX] = {}, B[N][NX][NU] = {};
    for (int s = 0; s < N; ++s) {
        for (int i = 0; i < NX; ++i) A[s][i][i] = 1;
        B[s][0][0] = B[s][1][1] = B[s][2][0] = 0.1;
    }
    ASSERT_EQ(D::set_dynamics(&ws, A, B), kOk);
    double xr[N + 1][NX], ur[N][NU];
    for (int s = 0; s <= N; ++s)
        for (int i = 0; i < NX; ++i) xr[s][i] = 1e6 * (i % 2 ? -1 : 1);
    for (int s = 0; s < N; ++s) ur[s][0] = ur[s][1] = -1e6;
    ASSERT_EQ(D::set_reference(&ws, xr, ur), kOk);
    const double x0[NX] = {0.5, -0.5, 0};
    D::info info;
    ASSERT_EQ(D::solve(&ws, x0, &info), kOk);
    EXPECT_EQ(info.status, MAGMPC_STATUS_SOLVED) << "iterations " << info.iterations << " primal " << info.primal_residual
                                                 << " dual " << info.dual_residual << " objective " << info.objective;
    double u[NU], again[NU];
    ASSERT_EQ(D::get_input(&ws, u), kOk);
    for (int i = 0; i < NU; ++i) {
        EXPECT_TRUE(std::isfinite(u[i]));
        EXPECT_LE(std::abs(u[i]), 2.0 + 1e-9);  // the input box
    }
    double x[N + 1][NX], us[N][NU];
    ASSERT_EQ(D::get_trajectory(&ws, x, us), kOk);
    for (int s = 1; s <= N; ++s)
        for (int i = 0; i < NX; ++i) EXPECT_LE(std::abs(x[s][i]), 5.0 + 1e-6) << "x_" << s;  // the state box
    xr[2][1] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(D::set_reference(&ws, xr, ur), kBadInput);
    ASSERT_EQ(D::init(&ws, nullptr), kOk);  // the same start: the same solve
    ASSERT_EQ(D::set_dynamics(&ws, A, B), kOk);
    xr[2][1] = -1e6;
    ASSERT_EQ(D::set_reference(&ws, xr, ur), kOk);
    xr[2][1] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(D::set_reference(&ws, xr, ur), kBadInput);  // refused: the finite one stays
    ASSERT_EQ(D::solve(&ws, x0, &info), kOk);
    ASSERT_EQ(D::get_input(&ws, again), kOk);
    for (int i = 0; i < NU; ++i) EXPECT_EQ(again[i], u[i]);
}

}  // namespace
