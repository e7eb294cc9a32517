// The reference QP solver: a primal-dual interior-point method (Mehrotra predictor–corrector) on the
// regularised quasi-definite KKT system, factorised with SuiteSparse (AMD ordering once per problem,
// LDL numeric factorisation per iteration).
//
// It is the yardstick every generated solver is checked against, so it is built for accuracy, not speed:
// Ruiz equilibration, static and per-pivot regularisation with inertia checks, iterative refinement
// against the unregularised system, Farkas-certificate infeasibility detection, and all termination tests
// on the original (unscaled) problem.
//
// Dual sign convention (as OSQP and qpsolvers): the returned duals satisfy
//   P x + q + Aᵀ y + z = 0,
// with y_i > 0 when the upper row bound u_i is active and y_i < 0 when the lower bound l_i is; likewise
// z_j > 0 for an active upper variable bound ub_j and z_j < 0 for an active lower bound lb_j.
#pragma once

#include <string>

#include "magmpc/reference/qp_problem.h"

namespace magmpc::reference {

enum class Status {
    kSolved,
    kPrimalInfeasible,
    kDualInfeasible,
    kMaxIterations,
    kNumericalError,
    kInvalidProblem,
};

/// "solved", "primal_infeasible", "dual_infeasible", "max_iterations", "numerical_error", "invalid_problem".
const char* status_name(Status status);

struct Settings {
    int max_iterations = 200;
    double eps_abs = 1e-9;  ///< absolute tolerance on primal residual, dual residual and gap
    double eps_rel = 1e-9;  ///< relative tolerance (Clarabel-style normalisation, see Result)
    double eps_infeasible = 1e-9;  ///< tolerance of the Farkas certificate tests (normalised)
    int ruiz_passes = 15;
    double scaling_min = 1e-4;  ///< clamp of every Ruiz factor
    double scaling_max = 1e4;
    double static_regularization = 1e-8;      ///< δ, plus static_regularization_rel · max|diag K|
    double static_regularization_rel = 1e-13;
    double pivot_threshold = 1e-13;           ///< |D_kk| below this (relative) counts as a tiny pivot
    int max_refinement_steps = 10;
    double step_fraction = 0.99;  ///< fraction of the step to the boundary
    bool verbose = false;
    /// Internal: set on the elastic phase-1 problem that checks a stalled solve for infeasibility.
    bool phase_one = false;
};

struct Result {
    Status status = Status::kNumericalError;
    Vector x;  ///< primal solution, n
    Vector y;  ///< row duals, m (sign convention above)
    Vector z;  ///< variable-bound duals, n
    double objective = 0.0;  ///< ½xᵀPx + qᵀx + c at x
    int iterations = 0;
    int refactorizations = 0;  ///< extra factorisations caused by wrong inertia or tiny pivots

    // Absolute residuals as qpbenchmark defines them, on the original problem:
    double primal_residual = 0.0;  ///< r_p: largest violation of l ≤ Ax ≤ u and lb ≤ x ≤ ub
    double dual_residual = 0.0;    ///< r_d = ‖Px + q + Aᵀy + z‖∞
    double duality_gap = 0.0;      ///< r_g = |xᵀPx + qᵀx + Σ support terms of the bounds|
    // The relative measures the termination test used: each must be ≤ eps_rel, or (primal and dual residual)
    // the absolute one ≤ eps_abs — for the dual, eps_abs · min(1, max(‖q‖∞, max|P_ij|)), so that a small
    // objective keeps its relative accuracy:
    double primal_residual_rel = 0.0;  ///< r_p / max(1, ‖Ax‖∞, ‖x‖∞)
    double dual_residual_rel = 0.0;    ///< r_d / max(‖Px‖∞, ‖q‖∞, ‖Aᵀy‖∞, ‖z‖∞)
    /// r_g / max(min(|primal objective|, |dual objective|), 1e-4 · its largest term, 1e-3 · the data's size):
    /// relative to the objective however small it is (an optimum of 0 falls back to the floors)
    double duality_gap_rel = 0.0;

    double time_s = 0.0;  ///< wall time of solve()
    std::string message;  ///< human-readable detail (why it stopped)
};

/// Solves the QP. Never throws on a numerically hard problem; an ill-formed problem gives kInvalidProblem.
Result solve(const QpProblem& problem, const Settings& settings = {});

}  // namespace magmpc::reference
