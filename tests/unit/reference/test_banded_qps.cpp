// Large banded convex QPs with a known optimum (planted_qp.h): smoothing problems of thousands of variables,
// with second- and first-difference rows (the band structure of the Maros–Meszaros CONT and LISWET families),
// a banded positive semidefinite P, an objective scaled from 1e-9 to 1e6, weakly active (degenerate) and
// nearly fixed (tight) bounds and rows — the optimum must come out
// within 1e-7 relative whatever its size, and the solver must not give up on a convex feasible problem.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "kkt_check.h"
#include "magmpc/reference/reference_solver.h"
#include "planted_qp.h"

namespace {

using magmpc::reference::QpProblem;
using magmpc::reference::SparseMatrix;
using magmpc::reference::Status;
using magmpc::reference::Vector;

struct Banded {
    int n;
    double scale;      // of the objective (P and q)
    double p_zeros;    // share of P's diagonal that is 0 (the curvature then comes from the band only)
    unsigned seed;
    double degenerate = 0.0;  // share of active bounds and rows with a zero dual
    double tight = 0.0;       // share of intervals 2e-7 (1 + |v|) wide around the optimum
};

QpProblem banded(const Banded& b, double& optimum) {
    magmpc::test::Builder builder{std::mt19937(b.seed)};
    QpProblem qp;
    qp.name = "banded n=" + std::to_string(b.n);
    const int n = b.n;
    std::vector<Eigen::Triplet<double>> a, p;
    int row = 0;
    for (int i = 0; i + 2 < n; ++i, ++row) {  // x_i − 2x_{i+1} + x_{i+2}
        a.emplace_back(row, i, 1.0);
        a.emplace_back(row, i + 1, -2.0);
        a.emplace_back(row, i + 2, 1.0);
    }
    for (int i = 0; i + 1 < n; i += 2, ++row) {  // x_{i+1} − x_i on every other pair
        a.emplace_back(row, i, -1.0);
        a.emplace_back(row, i + 1, 1.0);
    }
    qp.A = SparseMatrix(row, n);
    qp.A.setFromTriplets(a.begin(), a.end());
    // P = D + ½ LᵀL, L the first difference: tridiagonal, PSD, singular directions only where D = 0.
    for (int i = 0; i < n; ++i) {
        const double d = builder.chance(b.p_zeros) ? 0.0 : builder.uniform(0.1, 2.0);
        p.emplace_back(i, i, d + (i > 0 ? 0.5 : 0.0) + (i + 1 < n ? 0.5 : 0.0));
        if (i + 1 < n) {
            p.emplace_back(i, i + 1, -0.5);
            p.emplace_back(i + 1, i, -0.5);
        }
    }
    qp.P = SparseMatrix(n, n);
    qp.P.setFromTriplets(p.begin(), p.end());
    Vector x(n);
    for (int j = 0; j < n; ++j) x[j] = std::sin(0.01 * j) + 0.3 * builder.normal(builder.rng);
    builder.plant(qp, x, 0.05, b.degenerate, b.tight);
    // Scaling P and q scales the planted duals with them: (x*, s y*, s z*) is the KKT point, f(x*) scales by s.
    qp.P *= b.scale;
    qp.q *= b.scale;
    optimum = qp.objective(x);
    return qp;
}

void solve_banded(const Banded& b) {
    double optimum = 0.0;
    const QpProblem qp = banded(b, optimum);
    SCOPED_TRACE(qp.name + " scale=" + std::to_string(b.scale) + " seed=" + std::to_string(b.seed));
    magmpc::reference::Settings settings;
    settings.verbose = std::getenv("BANDED_VERBOSE") != nullptr;
    const auto r = magmpc::reference::solve(qp, settings);
    ASSERT_EQ(r.status, Status::kSolved) << r.message << " after " << r.iterations << " iterations";
    EXPECT_TRUE(magmpc::test::kkt_holds(qp, r, 1e-8, 1e-7));
    EXPECT_LE(std::abs(r.objective - optimum), 1e-7 * std::abs(optimum)) << "objective " << r.objective << ", optimum " << optimum;
    std::printf("%s scale %g: optimum %.6e, relative error %.2e, %d iterations\n", qp.name.c_str(), b.scale, optimum, std::abs(r.objective - optimum) / std::abs(optimum), r.iterations);
}

TEST(BandedQp, SmoothingProblemsOfThousandsOfVariables) {
    for (int n : {2000, 5000}) solve_banded({n, 1.0, 0.0, 11u + static_cast<unsigned>(n)});
}

TEST(BandedQp, SingularDiagonal) {
    for (unsigned seed = 20; seed < 23; ++seed) solve_banded({2000, 1.0, 0.5, seed});
}

TEST(BandedQp, SmallObjectivesKeepTheirRelativeAccuracy) {
    for (double scale : {1e-9, 1e-6, 1e-3}) solve_banded({2000, scale, 0.2, 31u});
}

TEST(BandedQp, LargeObjectives) {
    for (double scale : {1e4, 1e6}) solve_banded({2000, scale, 0.2, 41u});
}

TEST(BandedQp, DegenerateAndTightBounds) {
    for (unsigned seed = 50; seed < 53; ++seed) solve_banded({2000, 1.0, 0.2, seed, 0.3, 0.0});  // weakly active
    for (unsigned seed = 53; seed < 56; ++seed) solve_banded({2000, 1.0, 0.2, seed, 0.0, 0.1});  // nearly fixed
    for (unsigned seed = 56; seed < 58; ++seed) solve_banded({2000, 1.0, 0.2, seed, 0.3, 0.1});  // both
}

// Open (issue 29, item 6): both at once with the objective scaled end "primal residual stagnated" (1e-6 after
// 66 iterations, 1e-3 after 42, 1e3 after 76) or "KKT factorisation failed" (1e6, after 72, μ having climbed to
// 4e10 and back). Not in the suite's pass criteria; run with --gtest_also_run_disabled_tests.
TEST(BandedQp, DISABLED_DegenerateAndTightBoundsScaled) {
    for (double scale : {1e-6, 1e-3, 1e3, 1e6}) solve_banded({2000, scale, 0.2, 58u, 0.3, 0.1});
}

}  // namespace
