// Random convex QPs with a known optimum (planted_qp.h); the returned solution is checked independently
// (kkt_check).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kkt_check.h"
#include "planted_qp.h"
#include "magmpc/reference/reference_solver.h"

namespace {

using magmpc::reference::kInfinity;
using magmpc::reference::QpProblem;
using magmpc::reference::Status;
using magmpc::test::Builder;
using magmpc::test::Shape;

void solve_and_check(const Shape& shape, unsigned seed) {
    Builder b{std::mt19937(seed)};
    double optimum = 0.0;
    const QpProblem qp = b.build(shape, optimum);
    const auto r = magmpc::reference::solve(qp);
    SCOPED_TRACE("n=" + std::to_string(shape.n) + " m=" + std::to_string(shape.m) + " seed=" + std::to_string(seed));
    ASSERT_EQ(r.status, Status::kSolved) << r.message;
    EXPECT_TRUE(magmpc::test::kkt_holds(qp, r));
    const auto kkt = magmpc::test::check_kkt(qp, r);
    EXPECT_LE(kkt.complementarity, 1e-6 * (1.0 + r.x.lpNorm<Eigen::Infinity>())) << kkt.describe();
    EXPECT_NEAR(r.objective, optimum, 1e-7 * (1.0 + std::abs(optimum)));
}

TEST(RandomQp, SmallDense) {
    for (unsigned seed = 1; seed <= 60; ++seed) {
        const int n = 1 + static_cast<int>(seed % 12);
        solve_and_check({n, static_cast<int>(seed % 7), 1.0, n, seed % 2 == 0, false}, seed);
    }
}

TEST(RandomQp, SingularPDense) {
    // R = 0-style: P has rank below n (as the MPC's Hessian with R = 0), including P = 0 (LPs).
    for (unsigned seed = 100; seed < 140; ++seed) {
        const int n = 2 + static_cast<int>(seed % 30);
        const int rank = static_cast<int>(seed % 3) * n / 3;
        solve_and_check({n, n / 2, 1.0, rank, true, false}, seed);
    }
}

TEST(RandomQp, SparseMedium) {
    for (unsigned seed = 200; seed < 220; ++seed) {
        const int n = 20 + static_cast<int>(seed % 5) * 45;  // 20 … 200
        solve_and_check({n, n / 2 + 3, 4.0 / n, n / 2, true, false}, seed);
    }
}

TEST(RandomQp, DependentEqualityRows) {
    for (unsigned seed = 300; seed < 320; ++seed) {
        const int n = 5 + static_cast<int>(seed % 40);
        solve_and_check({n, n / 3 + 2, 0.5, n, true, true}, seed);
    }
}

TEST(RandomQp, InfeasibleByContradictingRow) {
    // A feasible random QP plus a copy of one of its rows whose interval lies beyond the original's:
    // primal infeasible, and the solver must say so (not time out).
    for (unsigned seed = 400; seed < 420; ++seed) {
        Builder b{std::mt19937(seed)};
        double optimum = 0.0;
        const int n = 3 + static_cast<int>(seed % 25);
        QpProblem qp = b.build({n, n / 2 + 2, 0.6, static_cast<int>(seed % 2) * n, true, false}, optimum);
        const int m = qp.num_constraints();
        Eigen::MatrixXd A = Eigen::MatrixXd(qp.A);
        Eigen::MatrixXd extended(m + 1, n);
        extended << A, A.row(0);
        qp.A = extended.sparseView();
        qp.l.conservativeResize(m + 1);
        qp.u.conservativeResize(m + 1);
        // Row 0 is an equality (the builder makes rows 0 and 1 equalities): ask for at least 1 more.
        qp.l[m] = qp.u[0] + 1.0;
        qp.u[m] = kInfinity;
        const auto r = magmpc::reference::solve(qp);
        EXPECT_EQ(r.status, Status::kPrimalInfeasible) << "seed " << seed << ": " << r.message;
    }
}

TEST(RandomQp, LargestSize) {
    solve_and_check({200, 200, 0.02, 100, true, true}, 777);
    solve_and_check({200, 150, 1.0, 200, true, false}, 778);
}

}  // namespace
