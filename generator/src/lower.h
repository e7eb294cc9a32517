// The spec lowered to the stage-wise QP the runtime solves (magmpc/qp/problem.h): the rows of a stage in the
// runtime's order with their exact-penalty weights, the terminal ellipsoid as rows, the costs as the QP sees them
// and the bounds as the runtime reads them. The layout, the manifest and the templates' contexts all start here.
#pragma once

#include <vector>

#include "magmpc/mpc_layout.h"
#include "spec.h"

namespace magmpc::gen {

/// "No bound" as the runtime reads it (magmpc/mpc_layout.h).
inline constexpr double kNoBound = MAGMPC_NO_BOUND;

/// The ellipsoidal terminal set x̃ᵀPx̃ ≤ α as ‖G x̃‖ ≤ radius: G's rows √λ_i v_iᵀ over P's non-zero
/// eigenpairs, all divided by the largest row norm (rows of norm ≤ 1, as every other row), and the radius √α
/// divided by the same.
struct EllipsoidRows {
    Matrix G;
    double radius = 0.0;
};

EllipsoidRows ellipsoid_rows(const MpcSpec& s);

/// The rows of one stage in the runtime's order (magmpc/unicycle.h, magmpc/linear.h): their counts, each
/// row's exact-penalty weight, and where the ellipsoid's rows start.
struct StageRows {
    int ncu = 0, ncx = 0;
    std::vector<double> soft_u, soft_x;
    int ellipsoid_first = 0, ellipsoid_count = 0;
    int input_first = 0;  ///< with rate terms: the first state row on the input in force
    int coupled_first = 0;  ///< the first input row coupled with x_k (ncu when none)
    /// A linear model's group rows, in the spec's order: each one's place among the stage's rows (0..ncu−1 an
    /// input row, ncu + i state row i).
    std::vector<int> group_slot;
};

StageRows stage_rows(const MpcSpec& s);

/// The cost matrices as the QP sees them: the spec's, or with rate terms (magmpc/unicycle.h) the state weights
/// with R on the input in force appended, Q' = diag(Q, R) and P' = diag(P, R), and the rate weight as R' = S.
struct QpCosts {
    Matrix Q, P, R;
};

QpCosts qp_costs(const MpcSpec& s);

/// A bound as a C literal: ±MAGMPC_INFINITY_BOUND's value where there is none.
std::vector<double> finite_bounds(const std::vector<double>& b);

}  // namespace magmpc::gen
