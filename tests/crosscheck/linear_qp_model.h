// The linear-model MPC QP (ltv, lti) built on the host, independently of the generated C: stage-wise
// dynamics as equalities, bounds as rows, soft rows with slacks, and the terminal set. An ellipsoidal
// terminal set makes it a QCQP; solve_linear_reference() solves that through its Lagrangian (below).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "magmpc/reference/qp_problem.h"
#include "magmpc/reference/reference_solver.h"
#include "ellipsoid_reference.h"
#include "host_qp_model.h"
#include "problem_spec.h"

namespace magmpc::crosscheck {

/// Run-time bounds of one instance: per stage, inputs (N×nu) and states x_1..x_N (N×nx).
struct StageBounds {
    std::vector<std::vector<double>> u_lo, u_hi, x_lo, x_hi;
};

/// One linear MPC problem: what the board receives before a solve.
struct LinearInstance {
    std::vector<Eigen::MatrixXd> A, B;  ///< N of each (lti: the spec's, repeated)
    Eigen::VectorXd x0;
    std::optional<StageBounds> bounds;  ///< replaces the spec's when set
    std::optional<Eigen::VectorXd> u_prev;  ///< rate terms: the input in force (set_previous_input); none: forgotten
    std::vector<Eigen::VectorXd> x_ref, u_ref;  ///< tracking: x_r,0..N and u_r,0..N−1 (empty: zero)
    std::vector<Eigen::VectorXd> c;             ///< the affine term c_0..c_{N−1} (empty: zero; lti: the spec's)
    std::optional<Eigen::MatrixXd> Q, R, P, S;  ///< weights set at run time (none: the spec's; S the cross weight)
};

/// A general row of a group: lo ≤ Σ coefficient · z[index] ≤ hi, soft with `weight` (0: hard).
struct GeneralRow {
    std::vector<std::pair<int, double>> terms;
    double lo, hi;
    double weight;
};

struct LinearRow {
    int index;  ///< into z
    double lo, hi;
    double weight;  ///< 0: hard
};

/// A hard row on one step of one input: lo ≤ u_k,i − u_{k−1},i ≤ hi (for k = 0 the input in force is in the bounds).
struct RateRow {
    int index, previous;  ///< into z; previous = −1 for k = 0
    double lo, hi;
};

struct LinearQp {
    reference::QpProblem qp;  ///< variables u_0..u_{N-1} (N·nu), x_1..x_N (N·nx), then one slack per soft row
    int N = 0, nx = 0, nu = 0;
    std::vector<LinearRow> rows;  ///< every bound row on z (the terminal box intersected in)
    std::vector<RateRow> rate_rows;  ///< after `rows` in the QP's rows
    std::vector<GeneralRow> general_rows;  ///< the groups' rows, after the rate rows
    int terminal_index = 0;       ///< index of x_N in z
};

LinearQp build_linear_qp(const ProblemSpec& spec, const LinearInstance& instance);

/// The input in force the generated solver uses: the instance's clamped into the first stage's input bounds,
/// or without one zero clamped so (the header's rule, written again here on the independent side).
Eigen::VectorXd input_in_force(const ProblemSpec& spec, const LinearInstance& instance);

/// x_1..x_N rolled out exactly from x0 with inputs U (N·nu), as one vector (N·nx).
Eigen::VectorXd rollout(const LinearQp& host, const LinearInstance& in, const Eigen::VectorXd& U);

/// Largest violation of the hard bound rows (and of the hard terminal ellipsoid, in units of x̃ᵀPx̃ − α scaled
/// to √ form: √(x̃ᵀPx̃) − √α) when U is rolled out exactly.
double linear_violation(const ProblemSpec& spec, const LinearQp& host, const LinearInstance& in, const Eigen::VectorXd& U);

/// The reference answer: the reference QP solver, through solve_with_terminal_ellipsoid() when the spec has an
/// ellipsoidal terminal set.
LinearReference solve_linear_reference(const ProblemSpec& spec, const LinearQp& host);

}  // namespace magmpc::crosscheck
