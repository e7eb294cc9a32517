// The harness's own reading of specs (problem_spec.cpp), checked on its own: the terminal weight of
// `P: riccati` by the structured doubling algorithm solves the DARE to rounding, and agrees with the
// generator's (a different algorithm: value iteration, then Newton's method) — two independent computations
// of the same P. With R = 0 (the doubling needs R ≻ 0) the generator's P is checked against the equation.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

#include "problem_spec.h"
#include "spec.h"

namespace {

using magmpc::crosscheck::dare_residual;
using magmpc::crosscheck::solve_dare_doubling;
using magmpc::crosscheck::to_eigen;

TEST(Dare, DoublingSolvesTheEquationForRandomStabilisablePairs) {
    std::mt19937 rng(5);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int trial = 0; trial < 40; ++trial) {
        const int nx = 1 + trial % 5, nu = 1 + trial % 3;
        Eigen::MatrixXd A(nx, nx), B(nx, nu), F(nx, nx);
        for (int i = 0; i < nx; ++i)
            for (int j = 0; j < nx; ++j) A(i, j) = 0.6 * normal(rng);  // often unstable
        for (int i = 0; i < nx; ++i)
            for (int j = 0; j < nu; ++j) B(i, j) = normal(rng);
        for (int i = 0; i < nx; ++i)
            for (int j = 0; j < nx; ++j) F(i, j) = normal(rng);
        const Eigen::MatrixXd Q = F.transpose() * F + 1e-3 * Eigen::MatrixXd::Identity(nx, nx);
        const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(nu, nu) * (0.1 + trial % 4);
        const Eigen::MatrixXd P = solve_dare_doubling(A, B, Q, R);
        EXPECT_LE(dare_residual(A, B, Q, R, P), 1e-12) << "trial " << trial;
        EXPECT_LE((P - P.transpose()).lpNorm<Eigen::Infinity>(), 1e-12 * P.lpNorm<Eigen::Infinity>());
        EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P).eigenvalues().minCoeff(), 0.0) << "trial " << trial;
        // Stabilising: the closed loop A − B K has its eigenvalues inside the unit circle.
        const Eigen::MatrixXd K = (R + B.transpose() * P * B).ldlt().solve(B.transpose() * P * A);
        EXPECT_LT(Eigen::EigenSolver<Eigen::MatrixXd>(A - B * K).eigenvalues().cwiseAbs().maxCoeff(), 1.0) << "trial " << trial;
    }
}

TEST(Dare, TheGeneratorsTerminalWeightIsTheHarnesssOwn) {
    const std::string spec = MAGMPC_EXAMPLES "/linear/double_integrator.yaml";  // weights.P: riccati
    const auto ours = magmpc::crosscheck::read_problem_spec(spec);
    ASSERT_TRUE(ours.P_from_riccati);
    const auto generator = magmpc::gen::load_spec(spec);
    const Eigen::MatrixXd P_ours = to_eigen(ours.P), P_gen = to_eigen(generator.mpc()->P);
    EXPECT_LE((P_ours - P_gen).lpNorm<Eigen::Infinity>(), 1e-9 * P_ours.lpNorm<Eigen::Infinity>());
    const auto* lm = generator.mpc()->linear();
    ASSERT_NE(lm, nullptr);
    EXPECT_LE(dare_residual(to_eigen(lm->A), to_eigen(lm->B), to_eigen(ours.Q), to_eigen(ours.R), P_ours), 1e-12);
    EXPECT_LE(dare_residual(to_eigen(lm->A), to_eigen(lm->B), to_eigen(ours.Q), to_eigen(ours.R), P_gen), 1e-9);
}

// A stabilisable and detectable pair with R = 0 whose LQR closed loop has a pole near 1: the value iteration
// alone converges at that pole's square and ran into its 200 000-step cap (a finding of the spec mutation
// campaign); Newton's method from the first stabilising gain solves it.
TEST(Dare, GeneratorSolvesAnRZeroPairWithASlowClosedLoop) {
    const std::string path = ::testing::TempDir() + "/magmpc_dare_r0.yaml";
    {
        std::ofstream out(path);
        out << "name: r0\nmodel:\n  type: lti\n  A: [[2, 41], [0, 1]]\n  B: [[4.0045], [-0.1]]\nhorizon: 4\n"
               "sample_time: 1\nweights:\n  Q: [1, 0.1]\n  R: [0]\n  P: riccati\n";
    }
    const auto spec = magmpc::gen::load_spec(path);
    std::remove(path.c_str());
    const auto* lm = spec.mpc()->linear();
    ASSERT_NE(lm, nullptr);
    const Eigen::MatrixXd A = to_eigen(lm->A), B = to_eigen(lm->B), P = to_eigen(spec.mpc()->P);
    const Eigen::MatrixXd Q = to_eigen(spec.mpc()->Q), R = to_eigen(spec.mpc()->R);
    EXPECT_LE(dare_residual(A, B, Q, R, P), 1e-10);
    const Eigen::MatrixXd K = (R + B.transpose() * P * B).ldlt().solve(B.transpose() * P * A);
    EXPECT_LT(Eigen::EigenSolver<Eigen::MatrixXd>(A - B * K).eigenvalues().cwiseAbs().maxCoeff(), 1.0);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P).eigenvalues().minCoeff(), 0.0);
}

}  // namespace
