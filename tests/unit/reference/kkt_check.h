// An independent check of a QP solution: the KKT conditions computed from the problem data with Eigen,
// not with any code of the reference solver.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "magmpc/reference/qp_problem.h"
#include "magmpc/reference/reference_solver.h"

namespace magmpc::test {

struct KktReport {
    double primal_violation = 0;   ///< max violation of l ≤ Ax ≤ u, lb ≤ x ≤ ub
    double stationarity = 0;       ///< ‖Px + q + Aᵀy + z‖∞ / (1 + ‖q‖∞)
    double sign_violation = 0;     ///< duals of the wrong sign for the side they sit on (≥ 0)
    double complementarity = 0;    ///< max |dual|·distance to its bound
    std::string describe() const;
};

KktReport check_kkt(const reference::QpProblem& qp, const reference::Result& r);

/// Success when the KKT conditions hold: primal violation ≤ primal_tol·(1 + ‖x‖∞), stationarity and dual
/// sign violations ≤ dual_tol; use as EXPECT_TRUE(kkt_holds(qp, r)).
::testing::AssertionResult kkt_holds(const reference::QpProblem& qp, const reference::Result& r,
                                     double primal_tol = 1e-8, double dual_tol = 1e-7);

}  // namespace magmpc::test
