#include "ellipsoid_reference.h"

#include <cmath>
#include <vector>

namespace magmpc::crosscheck {

reference::Result solve_tight(const reference::QpProblem& qp) {
    reference::Settings settings;
    settings.eps_abs = settings.eps_rel = 1e-11;
    auto r = reference::solve(qp, settings);
    if (r.status == reference::Status::kSolved || r.status == reference::Status::kPrimalInfeasible) return r;
    return reference::solve(qp);
}

reference::QpProblem with_terminal_weight(const reference::QpProblem& base, int terminal_index, const Eigen::MatrixXd& P, double mu) {
    reference::QpProblem qp = base;
    const auto nx = static_cast<int>(P.rows());
    std::vector<Eigen::Triplet<double>> extra;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < nx; ++j)
            if (P(i, j) != 0) extra.emplace_back(terminal_index + i, terminal_index + j, mu * P(i, j));
    reference::SparseMatrix add(qp.P.rows(), qp.P.cols());
    add.setFromTriplets(extra.begin(), extra.end());
    qp.P = qp.P + add;
    return qp;
}

LinearReference solve_with_terminal_ellipsoid(const reference::QpProblem& base, int terminal_index, const Eigen::MatrixXd& P,
                                              double alpha) {
    LinearReference out;
    const auto nx = static_cast<int>(P.rows());
    // Solves the QP with P(1 + μ) on x_N; returns x_Nᵀ P x_N − α (+inf when the QP itself is infeasible).
    auto excess = [&](double mu, reference::Result& r) {
        r = solve_tight(with_terminal_weight(base, terminal_index, P, mu));
        if (r.status != reference::Status::kSolved) return reference::kInfinity;
        const Eigen::VectorXd xN = r.x.segment(terminal_index, nx);
        return xN.dot(P * xN) - alpha;
    };
    reference::Result r;
    if (excess(0.0, r) <= 0.0 || r.status != reference::Status::kSolved) {
        out.result = r;  // the ellipsoid is inactive, or the rest is already infeasible
        return out;
    }
    double lo = 0.0, hi = 1e-3;
    reference::Result r_hi;
    while (excess(hi, r_hi) > 0.0) {
        lo = hi;
        hi *= 10.0;
        if (hi > 1e10) {
            out.ellipsoid_infeasible = true;
            out.result = r_hi;
            out.result.status = reference::Status::kPrimalInfeasible;
            return out;
        }
    }
    // Bisection (geometric while the bracket spans decades) to a relative 1e-12 on μ.
    for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; ++it) {
        const double mid = lo > 0 && hi / lo > 4.0 ? std::sqrt(lo * hi) : 0.5 * (lo + hi);
        reference::Result r_mid;
        if (excess(mid, r_mid) > 0.0) {
            lo = mid;
        } else {
            hi = mid;
            r_hi = r_mid;
        }
    }
    out.mu = hi;
    out.result = r_hi;
    out.result.objective = base.objective(r_hi.x);
    return out;
}

}  // namespace magmpc::crosscheck
