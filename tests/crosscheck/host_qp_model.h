// The RodBot MPC QP built on the host, independently of the generated C: from the spec, the reference
// samples, the obstacles and the measured state, with Eigen and the paper's equations written again here.
// The cross-check harness solves it with the reference solver and compares the generated solver with it.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "magmpc/reference/qp_problem.h"
#include "problem_spec.h"

namespace magmpc::crosscheck {

using Pose = std::array<double, 3>;      // x, y, θ
using Obstacle = std::array<double, 3>;  // centre x, y, radius

/// One MPC problem: what the board receives before a solve.
struct Instance {
    std::vector<Pose> reference;  ///< N+1 samples
    std::vector<Obstacle> obstacles;
    Pose state{};
    std::optional<std::array<double, 2>> previous_input;  ///< the command in force (v, ω), for the rate terms
};

/// A row of the QP on the deviation variables (before slacks): a·z ∈ [lo, hi], soft with `weight` > 0.
struct Row {
    std::vector<std::pair<int, double>> coefficients;  // (index into z, value)
    double lo, hi;
    double weight;      // 0: hard
    const char* group;  // v, w, cone, rate, workspace, obstacle, terminal
};

struct HostQp {
    reference::QpProblem qp;  ///< variables: ũ_0..ũ_{N-1} (2N), x̃_1..x̃_N (3N), then one slack per soft row
    int N = 0;
    Eigen::VectorXd u_ref;    ///< 2N: v_r,k, ω_r,k
    Eigen::Vector3d x0;       ///< measured deviation
    std::vector<Eigen::Matrix3d> A;
    std::vector<Eigen::Matrix<double, 3, 2>> B;
    std::vector<Row> rows;    ///< every inequality row of the QP, on z = (ũ, x̃)
};

HostQp build_host_qp(const ProblemSpec& spec, const Instance& instance);

/// The reference QP from its triplets and row bounds: n variables, of which those from num_free on are the
/// soft rows' slacks (≥ 0); every row's bounds in lo/hi (both host models end this way).
reference::QpProblem assemble_qp(int n, int num_free, const std::vector<Eigen::Triplet<double>>& P_triplets,
                                 const std::vector<Eigen::Triplet<double>>& A_triplets, const Eigen::VectorXd& q,
                                 std::vector<double> lo, std::vector<double> hi);

/// Largest violation of the hard rows when the deviation inputs U (2N) are rolled out exactly through the
/// linearised dynamics from x̃_0 (the QP's own model), in the rows' units (mm, rad, or rates).
double hard_violation(const HostQp& host, const Eigen::VectorXd& U);

/// z = (U, x̃_1..x̃_N, the soft rows' slacks) of the deviation inputs U, rolled out exactly.
Eigen::VectorXd rollout_point(const HostQp& host, const Eigen::VectorXd& U);

/// The QP's objective at rollout_point(U): the quadratic cost plus the soft rows' penalties.
double objective_of(const HostQp& host, const Eigen::VectorXd& U);

/// Feasibility truth of the hard rows: the largest margin m (capped at 1) by which some input sequence meets
/// every hard row, an LP solved by the reference solver. m ≥ 0: feasible; m < 0: no input sequence meets them.
double hard_margin(const reference::QpProblem& qp, const std::vector<int>& hard_rows, int num_dynamics_rows);

/// An independent KKT test of a primal point z of the QP: the stationarity residual ‖Pz + q + Aᵀy + w‖∞ with
/// the best multipliers that complementarity allows (y ≥ 0 only on rows at their upper bound within `active`,
/// y ≤ 0 only at their lower, free on equalities, 0 elsewhere; w likewise for the variable bounds), relative to
/// max(1, ‖Pz + q‖∞). Found by the reference solver as a bounded least-squares problem.
double kkt_residual(const reference::QpProblem& qp, const Eigen::VectorXd& z, double active);

/// Indices into qp's rows of the hard inequality rows of a host QP (after its 3N dynamics rows).
std::vector<int> hard_row_indices(const HostQp& host);

}  // namespace magmpc::crosscheck
