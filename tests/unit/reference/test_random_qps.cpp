// Random convex QPs with a known optimum, built from a chosen KKT point: pick x*, the active sides of every
// bound and row, duals of the right sign, then q = −(P x* + Aᵀ y* + z*). For a convex QP a KKT point is
// optimal, so f(x*) is the optimal value. The returned solution is checked independently (kkt_check).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kkt_check.h"
#include "magmpc/reference/reference_solver.h"

namespace {

using magmpc::reference::kInfinity;
using magmpc::reference::QpProblem;
using magmpc::reference::SparseMatrix;
using magmpc::reference::Status;
using magmpc::reference::Vector;

struct Shape {
    int n;
    int m;
    double density;  // of A and of the factor of P
    int rank_p;      // rank of P (0: an LP; < n: singular, "R = 0"-style)
    bool equalities;
    bool dependent_rows;
};

/// Draws one side choice for an interval: 0 inactive, 1 lower active, 2 upper active.
struct Builder {
    std::mt19937 rng;
    std::uniform_real_distribution<double> unit{0.0, 1.0};
    std::normal_distribution<double> normal{0.0, 1.0};

    double uniform(double a, double b) { return a + (b - a) * unit(rng); }
    bool chance(double p) { return unit(rng) < p; }

    SparseMatrix random_sparse(int rows, int cols, double density) {
        std::vector<Eigen::Triplet<double>> t;
        for (int j = 0; j < cols; ++j)
            for (int i = 0; i < rows; ++i)
                if (chance(density)) t.emplace_back(i, j, normal(rng));
        // Every row gets at least one entry so that no row is empty by accident.
        for (int i = 0; i < rows && cols > 0; ++i) t.emplace_back(i, static_cast<int>(rng() % static_cast<unsigned>(cols)), normal(rng));
        SparseMatrix m(rows, cols);
        m.setFromTriplets(t.begin(), t.end());
        return m;
    }

    /// Bounds [lo, hi] around the value v and a dual of the right sign (z > 0 at an active upper bound).
    void bounds_and_dual(double v, bool allow_free, bool allow_fixed, double& lo, double& hi, double& dual) {
        const double kind = unit(rng);
        dual = 0.0;
        lo = -kInfinity;
        hi = kInfinity;
        if (allow_free && kind < 0.15) return;  // free
        if (allow_fixed && kind < 0.2) {        // fixed / equality
            lo = hi = v;
            dual = normal(rng);
            return;
        }
        const int side = static_cast<int>(rng() % 3u);  // 0 inactive, 1 lower active, 2 upper active
        const bool two_sided = chance(0.5);
        lo = side == 1 ? v : v - uniform(0.1, 2.0);
        hi = side == 2 ? v : v + uniform(0.1, 2.0);
        if (!two_sided) {
            if (side == 1) hi = kInfinity;
            else if (side == 2) lo = -kInfinity;
            else if (chance(0.5)) hi = kInfinity;
            else lo = -kInfinity;
        }
        if (side == 1) dual = -uniform(0.1, 3.0);
        if (side == 2) dual = uniform(0.1, 3.0);
    }

    QpProblem build(const Shape& s, double& optimum) {
        QpProblem qp;
        const int n = s.n;
        const SparseMatrix F = random_sparse(s.rank_p, n, s.density);
        qp.P = SparseMatrix(F.transpose()) * F;
        qp.P.resize(n, n);
        qp.P = SparseMatrix(F.transpose() * F);
        int m = s.m;
        SparseMatrix A = random_sparse(m, n, s.density);
        if (s.dependent_rows && m >= 2) {
            // Append a copy of row 0 and the sum of rows 0 and 1: rank-deficient equalities.
            Eigen::MatrixXd dense = Eigen::MatrixXd(A);
            Eigen::MatrixXd extra(m + 2, n);
            extra << dense, dense.row(0), dense.row(0) + dense.row(1);
            A = extra.sparseView();
            m += 2;
        }
        qp.A = A;
        Vector x(n);
        for (int j = 0; j < n; ++j) x[j] = normal(rng);
        const Vector Ax = qp.A * x;
        qp.l.resize(m);
        qp.u.resize(m);
        Vector y = Vector::Zero(m);
        for (int i = 0; i < m; ++i) {
            const bool dependent = s.dependent_rows && i >= s.m;
            if (dependent || (s.equalities && (i < 2 || chance(0.2)))) {
                qp.l[i] = qp.u[i] = Ax[i];
                // Rows that repeat others carry no extra dual (any split of the dual would do).
                y[i] = dependent ? 0.0 : normal(rng);
            } else {
                bounds_and_dual(Ax[i], false, false, qp.l[i], qp.u[i], y[i]);
            }
        }
        if (s.dependent_rows && s.m >= 2) {
            // Rows 0 and 1 become equalities too, so the appended ones are consistent with them.
            for (int i = 0; i < 2; ++i) qp.l[i] = qp.u[i] = Ax[i];
        }
        qp.lb.resize(n);
        qp.ub.resize(n);
        Vector z = Vector::Zero(n);
        for (int j = 0; j < n; ++j) bounds_and_dual(x[j], true, true, qp.lb[j], qp.ub[j], z[j]);
        qp.q = -(qp.P * x + qp.A.transpose() * y + z);
        qp.c = normal(rng);
        optimum = qp.objective(x);
        return qp;
    }
};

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
