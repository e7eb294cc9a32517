// Rows that couple x_k and u_k (C x_k + D u_k) and the cross weight S, against the harness's host model (which
// writes them in the original variables) and the reference solver on random instances: coupled_rows (an affine ltv
// model tracking both references, S, a hard and a soft coupled group beside a state and an input group; with the
// interior point and, coupled_rows_admm, with ADMM) and coupled_rate (the same rows with input-rate terms). Compiled once per spec: MAGMPC_CC_HEADER and
// MAGMPC_CC_DESCRIPTOR name the generated solver, MAGMPC_CC_SPEC its spec, MAGMPC_CC_U_TOL and
// MAGMPC_CC_VIOLATION_TOL its bounds (on ‖U − U*‖∞ and on the hard rows' violation),
// MAGMPC_CC_RUNTIME_S 1 when its weights (S among them) are drawn per instance and set at run time.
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
constexpr int kOk = MAGMPC_OK;
enum { kLimit, kPower, kWall, kSupply };  // the groups in the spec's order

struct Case : cc::AffineCase<N, NX, NU> {
    double Q[NX][NX], R[NU][NU], S[NX][NU], P[NX][NX];
};

/// A random positive definite (NX + NU) square: a diagonal in [0.05, 3] plus a rank-one term, whose blocks are Q,
/// S, R (so [[Q, S], [Sᵀ, R]] ⪰ 0 by construction); P another one's state block.
void random_weights(std::mt19937& rng, Case& k) {
    std::uniform_real_distribution<double> diag(0.05, 3), unit(-1, 1);
    const auto draw = [&] {
        Eigen::VectorXd v(NX + NU);
        Eigen::MatrixXd H = Eigen::MatrixXd::Zero(NX + NU, NX + NU);
        for (int i = 0; i < NX + NU; ++i) {
            H(i, i) = diag(rng);
            v[i] = unit(rng);
        }
        return Eigen::MatrixXd(H + 0.8 * v * v.transpose());
    };
    const Eigen::MatrixXd H = draw(), G = draw();
    k.in.Q = H.topLeftCorner(NX, NX);
    k.in.R = H.bottomRightCorner(NU, NU);
    k.in.S = H.topRightCorner(NX, NU);
    k.in.P = G.topLeftCorner(NX, NX);
    for (int i = 0; i < NX; ++i) {
        for (int j = 0; j < NX; ++j) {
            k.Q[i][j] = (*k.in.Q)(i, j);
            k.P[i][j] = (*k.in.P)(i, j);
        }
        for (int j = 0; j < NU; ++j) k.S[i][j] = (*k.in.S)(i, j);
    }
    for (int i = 0; i < NU; ++i)
        for (int j = 0; j < NU; ++j) k.R[i][j] = (*k.in.R)(i, j);
}

Case random_case(std::mt19937& rng) {
    Case k;
    cc::draw_affine_case(rng, 0.4, 2.0, 3.0, k);  // x_2 up to 3: the limit can be infeasible at u_0
    if (MAGMPC_CC_RUNTIME_S) random_weights(rng, k);
    return k;
}

TEST(CoupledRows, RowsOnStateAndInputAndTheCrossWeightMatchTheReferenceSolver) {
    const cc::ProblemSpec spec = cc::read_problem_spec(MAGMPC_CC_SPEC);
    ASSERT_EQ(spec.groups.size(), 4u);
    ASSERT_TRUE(spec.groups[kLimit].coupled && spec.groups[kPower].coupled);
    std::mt19937 rng(32);
    static D::workspace ws;
    ASSERT_EQ(D::init(&ws, nullptr), kOk);
    double worst = 0, worst_violation = 0;
    int limit_active = 0, power_violated = 0, infeasible_cases = 0, solved_cases = 0;
    for (int t = 0; t < 300; ++t) {
        const Case k = random_case(rng);
        const cc::LinearQp host = cc::build_linear_qp(spec, k.in);
        const cc::LinearReference ref = cc::solve_linear_reference(spec, host);
        ASSERT_TRUE(ref.result.status == magmpc::reference::Status::kSolved ||
                    ref.result.status == magmpc::reference::Status::kPrimalInfeasible) << "case " << t;
        const bool infeasible = ref.result.status == magmpc::reference::Status::kPrimalInfeasible;
        ASSERT_EQ(cc::set_affine_case<D>(&ws, k), kOk);
#if MAGMPC_CC_RUNTIME_S
        ASSERT_EQ(D::set_weights(&ws, k.Q, k.R, k.S, k.P), kOk);
#endif
        D::info info;
        ASSERT_EQ(D::solve(&ws, k.x0, &info), kOk);
        if (infeasible) {  // the hard limit (or a box, the wall, the supply) cannot hold: the caller must be told
            EXPECT_EQ(info.status, MAGMPC_STATUS_PRIMAL_INFEASIBLE) << "case " << t;
            ++infeasible_cases;
            continue;
        }
        ++solved_cases;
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
        for (int s = 0; s < N; ++s) {  // the hard limit |u_0 − 0.5 x_2| ≤ 1 on the generated solver's own prediction
            const double v = u[s][0] - 0.5 * x[s][2];
            EXPECT_LE(std::abs(v), 1 + 1e-7) << "case " << t << " stage " << s;
            limit_active += std::abs(std::abs(v) - 1) <= 1e-6;
            if (s <= 5) power_violated += x[s][0] + u[s][1] > 0.8 + 1e-6;
        }
    }
    EXPECT_LE(worst, MAGMPC_CC_U_TOL);
    std::printf("%s: 300 cases, %d infeasible, worst |U - U*| %.2e, violation %.2e, limit active %d, power violated %d\n",
                D::name, infeasible_cases, worst, worst_violation, limit_active, power_violated);
    EXPECT_LE(worst_violation, MAGMPC_CC_VIOLATION_TOL);
    // the families the instances are for: infeasible from x_0, the coupled limit active, the soft row violated
    EXPECT_GE(infeasible_cases, 1);
    EXPECT_GE(solved_cases, 150);
    EXPECT_GT(limit_active, 20);
    EXPECT_GE(power_violated, 1);
}

#if MAGMPC_CC_RUNTIME_S
TEST(CoupledRows, RunTimeCrossWeightsAreCheckedAsOneStageCost) {
    static D::workspace ws;
    ASSERT_EQ(D::init(&ws, nullptr), MAGMPC_OK);
    double Q[NX][NX] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, R[NU][NU] = {{1, 0}, {0, 1}}, S[NX][NU] = {{0.5, 0}, {0, 0.5}, {0, 0}};
    EXPECT_EQ(D::set_weights(&ws, Q, R, S, nullptr), MAGMPC_OK);
    S[0][0] = 1.2;  // Q and R each fine, [[Q, S], [Sᵀ, R]] indefinite (1 − 1.2² < 0)
    EXPECT_EQ(D::set_weights(&ws, Q, R, S, nullptr), MAGMPC_ERROR_BAD_INPUT);
    EXPECT_EQ(ws.weights.S[0][0], 0.5);  // refused: the last one kept
    S[0][0] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(D::set_weights(&ws, Q, R, S, nullptr), MAGMPC_ERROR_BAD_INPUT);
    R[0][0] = 0.2;  // S kept (NULL) is checked against the new R: 0.5² > 1 · 0.2
    EXPECT_EQ(D::set_weights(&ws, Q, R, nullptr, nullptr), MAGMPC_ERROR_BAD_INPUT);
    R[0][0] = 0.3;
    EXPECT_EQ(D::set_weights(&ws, Q, R, nullptr, nullptr), MAGMPC_OK);
}
#endif

}  // namespace
