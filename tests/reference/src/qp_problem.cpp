#include "magmpc/reference/qp_problem.h"

#include <cmath>
#include <sstream>

namespace magmpc::reference {

double QpProblem::objective(const Vector& x) const {
    return 0.5 * x.dot(P * x) + q.dot(x) + c;
}

namespace {

bool has_nan(const Vector& v) { return v.hasNaN(); }

bool all_finite_values(const SparseMatrix& m) {
    for (int k = 0; k < m.outerSize(); ++k)
        for (SparseMatrix::InnerIterator it(m, k); it; ++it)
            if (!std::isfinite(it.value())) return false;
    return true;
}

}  // namespace

std::string QpProblem::validate() const {
    std::ostringstream why;
    const int n = num_variables();
    const int m = num_constraints();
    if (P.rows() != n || P.cols() != n) why << "P is " << P.rows() << "x" << P.cols() << ", expected " << n << "x" << n;
    else if (A.rows() != m || A.cols() != n) why << "A is " << A.rows() << "x" << A.cols() << ", expected " << m << "x" << n;
    else if (u.size() != m) why << "u has " << u.size() << " entries, expected " << m;
    else if (lb.size() != n || ub.size() != n) why << "lb/ub have " << lb.size() << "/" << ub.size() << " entries, expected " << n;
    else if (!q.allFinite() || !std::isfinite(c)) why << "q or c is not finite";
    else if (!all_finite_values(P) || !all_finite_values(A)) why << "P or A has a non-finite entry";
    else if (has_nan(l) || has_nan(u) || has_nan(lb) || has_nan(ub)) why << "a bound is NaN";
    else {
        for (int i = 0; i < m && why.tellp() == 0; ++i)
            if (l[i] > u[i] || l[i] == kInfinity || u[i] == -kInfinity) why << "row " << i << " has l > u or an impossible bound";
        for (int j = 0; j < n && why.tellp() == 0; ++j)
            if (lb[j] > ub[j] || lb[j] == kInfinity || ub[j] == -kInfinity)
                why << "variable " << j << " has lb > ub or an impossible bound";
        if (why.tellp() == 0) {
            const SparseMatrix asym = SparseMatrix(P.transpose()) - P;
            double worst = 0.0;
            for (int k = 0; k < asym.outerSize(); ++k)
                for (SparseMatrix::InnerIterator it(asym, k); it; ++it) worst = std::max(worst, std::abs(it.value()));
            if (worst > 1e-12 * (1.0 + (P.nonZeros() ? Eigen::Map<const Vector>(P.valuePtr(), P.nonZeros()).cwiseAbs().maxCoeff() : 0.0)))
                why << "P is not symmetric (largest |P - Pᵀ| entry " << worst << ")";
        }
    }
    return why.str();
}

}  // namespace magmpc::reference
