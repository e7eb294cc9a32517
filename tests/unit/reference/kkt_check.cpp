#include "kkt_check.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace magmpc::test {

namespace {
/// Sign and complementarity of one dual against its interval [lo, hi] at activity a.
void check_dual(double lo, double hi, double a, double dual, KktReport& r) {
    // dual > 0 pushes against the upper bound, dual < 0 against the lower one.
    if (dual > 0) {
        if (!std::isfinite(hi)) r.sign_violation = std::max(r.sign_violation, dual);
        else r.complementarity = std::max(r.complementarity, dual * std::abs(hi - a));
    } else if (dual < 0) {
        if (!std::isfinite(lo)) r.sign_violation = std::max(r.sign_violation, -dual);
        else r.complementarity = std::max(r.complementarity, -dual * std::abs(a - lo));
    }
}
}  // namespace

std::string KktReport::describe() const {
    std::ostringstream s;
    s << "primal violation " << primal_violation << ", stationarity " << stationarity << ", sign violation "
      << sign_violation << ", complementarity " << complementarity;
    return s.str();
}

KktReport check_kkt(const reference::QpProblem& qp, const reference::Result& res) {
    KktReport r;
    const Eigen::VectorXd Ax = qp.A * res.x;
    for (int i = 0; i < Ax.size(); ++i) {
        r.primal_violation = std::max({r.primal_violation, Ax[i] - qp.u[i], qp.l[i] - Ax[i]});
        check_dual(qp.l[i], qp.u[i], Ax[i], res.y[i], r);
    }
    for (int j = 0; j < res.x.size(); ++j) {
        r.primal_violation = std::max({r.primal_violation, res.x[j] - qp.ub[j], qp.lb[j] - res.x[j]});
        check_dual(qp.lb[j], qp.ub[j], res.x[j], res.z[j], r);
    }
    const Eigen::VectorXd grad = qp.P * res.x + qp.q + qp.A.transpose() * res.y + res.z;
    const double qn = qp.q.size() ? qp.q.lpNorm<Eigen::Infinity>() : 0.0;
    r.stationarity = (grad.size() ? grad.lpNorm<Eigen::Infinity>() : 0.0) / (1.0 + qn);
    return r;
}

::testing::AssertionResult kkt_holds(const reference::QpProblem& qp, const reference::Result& r, double primal_tol,
                                     double dual_tol) {
    const KktReport kkt = check_kkt(qp, r);
    const double scale = 1.0 + (r.x.size() ? r.x.lpNorm<Eigen::Infinity>() : 0.0);
    if (kkt.primal_violation <= primal_tol * scale && kkt.stationarity <= dual_tol && kkt.sign_violation <= dual_tol)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "KKT conditions fail: " << kkt.describe();
}

}  // namespace magmpc::test
