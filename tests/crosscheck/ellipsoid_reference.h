// The reference answer of an MPC QP with an ellipsoidal terminal set x_Nᵀ P x_N ≤ α (a QCQP, beyond the
// reference QP solver), through its Lagrangian: for μ ≥ 0 the QP with P(1 + μ) on x_N is solved, and μ is
// found by bisection where the ellipsoid holds with equality (x_Nᵀ P x_N decreases with μ; μ = 0 when the
// ellipsoid is inactive). Convex QCQP with a Slater point: this μ is the optimal multiplier, the QP's
// minimiser the QCQP's.
#pragma once

#include <Eigen/Dense>

#include "magmpc/reference/qp_problem.h"
#include "magmpc/reference/reference_solver.h"

namespace magmpc::crosscheck {

struct LinearReference {
    reference::Result result;
    double mu = 0.0;
    /// No μ ≤ 1e10 brings x_N inside while the QP itself is feasible: the ellipsoid cannot be reached together
    /// with the other constraints (result.status is then kPrimalInfeasible).
    bool ellipsoid_infeasible = false;
};

/// The reference solver at 1e-11 (its default tolerance if that is out of reach).
reference::Result solve_tight(const reference::QpProblem& qp);

/// `qp` with μ·P added to its cost on the nx variables from `terminal_index`: the Lagrangian's QP, whose KKT
/// conditions are the QCQP's at multiplier μ.
reference::QpProblem with_terminal_weight(const reference::QpProblem& qp, int terminal_index, const Eigen::MatrixXd& P, double mu);

/// `qp`'s cost ½ zᵀPz + qᵀz holds ½ x_Nᵀ P x_N on the nx variables from `terminal_index` (z's x_N). The
/// result's objective is `qp`'s own at the minimiser (without the μ term).
LinearReference solve_with_terminal_ellipsoid(const reference::QpProblem& qp, int terminal_index, const Eigen::MatrixXd& P,
                                              double alpha);

}  // namespace magmpc::crosscheck
