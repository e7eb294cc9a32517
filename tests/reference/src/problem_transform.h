// The chain of transformations between the user's QP and the form the interior-point iteration works on:
//
//   original QP ──presolve──> reduced QP ──Ruiz + cost scaling──> scaled QP ──slacks──> standard form
//
// presolve removes fixed variables and rows with no finite bound or no remaining entry; scaling equilibrates
// [P Aᵀ; A 0]; the standard form turns every inequality row into an equality with a bounded slack:
//
//   minimise ½ ξᵀ H ξ + gᵀ ξ   subject to  M ξ = b,  lo ≤ ξ ≤ hi,   ξ = (x̂, w).
//
// Every step keeps what is needed to map a standard-form iterate back to the original problem.
#pragma once

#include <string>
#include <vector>

#include "magmpc/reference/qp_problem.h"

namespace magmpc::reference::detail {

struct ReducedQp {
    QpProblem qp;               ///< without fixed variables and dropped rows
    std::vector<int> column;    ///< reduced column → original column
    std::vector<int> row;       ///< reduced row → original row
    Vector fixed_value;         ///< original size; value of each fixed variable (unused elsewhere)
    std::vector<bool> is_fixed; ///< original size
    std::string infeasible;     ///< non-empty when presolve already proved primal infeasibility
};

/// Removes fixed variables (lb = ub) and rows that constrain nothing (both bounds infinite, or no entry
/// left after fixing: those are checked for consistency instead).
ReducedQp presolve(const QpProblem& problem);

struct Scaling {
    Vector D;           ///< column scaling, x = D x̂
    Vector E;           ///< row scaling, Â = E A D
    double cost = 1.0;  ///< objective scaling, P̂ = cost·D P D
};

/// Ruiz equilibration of [P Aᵀ; A 0] (factors clamped to [min_factor, max_factor]) and cost scaling.
/// Returns the scaling and overwrites `qp` with the scaled problem.
Scaling equilibrate(QpProblem& qp, int passes, double min_factor, double max_factor);

struct StandardForm {
    SparseMatrix H;  ///< N×N
    SparseMatrix M;  ///< m×N
    Vector g, b, lo, hi;
    int num_x = 0;                 ///< the first num_x entries of ξ are x̂; the rest are slacks
    std::vector<int> slack_row;    ///< slack k (ξ index num_x + k) belongs to this row
    std::vector<int> row_slack;    ///< row → its slack index in ξ, or -1 for an equality row
};

StandardForm to_standard_form(const QpProblem& scaled);

}  // namespace magmpc::reference::detail
