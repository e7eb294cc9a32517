// Convex QPs with a known optimum, built from a chosen KKT point: pick x*, the active sides of every bound and
// row, duals of the right sign, then q = −(P x* + Aᵀ y* + z*). For a convex QP a KKT point is optimal, so
// f(x*) is the optimal value.
#pragma once

#include <random>
#include <vector>

#include "magmpc/reference/qp_problem.h"

namespace magmpc::test {

using reference::kInfinity;
using reference::QpProblem;
using reference::SparseMatrix;
using reference::Vector;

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

    /// A random sparse QP of the given shape.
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

    /// Degeneracy and tightness planted on one interval around v: with `degenerate` an active bound keeps a
    /// zero dual (weakly active: strict complementarity fails); with `tight` the interval is 2e-7 (1 + |v|)
    /// wide around v, inactive (a nearly fixed variable or row, its slacks tiny from the start).
    void degrade(double v, double degenerate, double tight, double& lo, double& hi, double& dual) {
        if ((lo == v || hi == v) && chance(degenerate)) dual = 0.0;
        if (lo != hi && chance(tight)) {
            const double w = 1e-7 * (1.0 + std::abs(v));
            lo = v - w;
            hi = v + w;
            dual = 0.0;
        }
    }

    /// Rows, bounds, duals and q around a chosen x* for the given P and A; returns the optimum f(x*).
    double plant(QpProblem& qp, const Vector& x, double fixed_share = 0.0, double degenerate = 0.0, double tight = 0.0) {
        const int n = static_cast<int>(x.size()), m = static_cast<int>(qp.A.rows());
        const Vector Ax = qp.A * x;
        qp.l.resize(m);
        qp.u.resize(m);
        Vector y = Vector::Zero(m);
        for (int i = 0; i < m; ++i) {
            bounds_and_dual(Ax[i], false, chance(fixed_share), qp.l[i], qp.u[i], y[i]);
            degrade(Ax[i], degenerate, tight, qp.l[i], qp.u[i], y[i]);
        }
        qp.lb.resize(n);
        qp.ub.resize(n);
        Vector z = Vector::Zero(n);
        for (int j = 0; j < n; ++j) {
            bounds_and_dual(x[j], true, false, qp.lb[j], qp.ub[j], z[j]);
            degrade(x[j], degenerate, tight, qp.lb[j], qp.ub[j], z[j]);
        }
        qp.q = -(qp.P * x + qp.A.transpose() * y + z);
        return qp.objective(x);
    }
};

}  // namespace magmpc::test
