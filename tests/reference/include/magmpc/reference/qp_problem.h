// A convex quadratic program in the form the reference solver accepts:
//
//   minimise   ½ xᵀ P x + qᵀ x + c
//   subject to l  ≤ A x ≤ u        (rows: equalities l = u, ranges, one-sided, free rows)
//              lb ≤  x  ≤ ub       (variables: bounded, one-sided, free, fixed)
//
// Infinite bounds are ±kInfinity. P is stored with both triangles (symmetric).
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <limits>
#include <string>

namespace magmpc::reference {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Vector = Eigen::VectorXd;

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct QpProblem {
    std::string name;
    SparseMatrix P;  ///< n×n, symmetric positive semidefinite, both triangles stored
    Vector q;        ///< n
    double c = 0.0;  ///< constant term of the objective
    SparseMatrix A;  ///< m×n
    Vector l, u;     ///< m, row bounds (±kInfinity allowed)
    Vector lb, ub;   ///< n, variable bounds (±kInfinity allowed)

    int num_variables() const { return static_cast<int>(q.size()); }
    int num_constraints() const { return static_cast<int>(l.size()); }

    /// ½ xᵀ P x + qᵀ x + c.
    double objective(const Vector& x) const;

    /// Empty when the problem is well formed (sizes agree, no NaN, l ≤ u, lb ≤ ub, P symmetric);
    /// otherwise a sentence naming what is wrong.
    std::string validate() const;
};

}  // namespace magmpc::reference
