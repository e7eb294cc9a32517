// The cross-check harness's own reading of an MPC spec: the problem the host QP models are built from. It is
// written apart from the generator's parser on purpose — a spec the generator misread would otherwise be
// misread the same way by both sides of the comparison. It trusts that the generator validated the spec
// (the solver it checks could not have been built otherwise) and reads only what the QP depends on, with
// the defaults the spec format documents. `P: riccati` is solved here too, by another method than the
// generator's (the structured doubling algorithm).
#pragma once

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

namespace magmpc::crosscheck {

enum class ModelType { kUnicycle, kLtv, kLti };
enum class TerminalSet { kNone, kBox, kEllipsoid };

using Matrix = std::vector<std::vector<double>>;  // row-major

struct Interval {
    double lo, hi;
};

/// A group of general rows of a linear spec: lo ≤ C x_k ≤ hi (stages 1..N) or lo ≤ D u_k ≤ hi (stages 0..N−1),
/// on stages first..last of its own numbering.
struct RowGroupSpec {
    std::string name;
    bool on_state = true;  // C only
    bool coupled = false;  // C x_k + D u_k: coefficients are C, input_coefficients D
    Matrix coefficients;
    Matrix input_coefficients;
    std::vector<double> lo, hi;
    double soft = 0;
    int first = 0, last = 0;
};

struct ProblemSpec {
    std::string file, name;
    bool float32 = true;
    ModelType model = ModelType::kUnicycle;
    int nx = 3, nu = 2;
    int horizon = 0;
    double sample_time = 0;
    Matrix Q, R, P;
    bool P_from_riccati = false;
    TerminalSet terminal = TerminalSet::kNone;
    std::vector<double> terminal_half_widths;
    double terminal_alpha = 0, soft_terminal = 0;
    double eps_abs = 1e-5, eps_rel = 1e-5;
    // unicycle
    Interval v{0, 0}, omega{0, 0};
    double soft_input = 0;
    std::optional<double> kappa;
    std::optional<Interval> workspace_x, workspace_y;
    double soft_workspace = 0;
    int max_obstacles = 0;
    double robot_radius = 0, safety_margin = 0, soft_obstacles = 0;
    // input-rate terms: weight S on ũ_k − ũ_{k-1}, bounds on (u_k − u_{k-1}) / T
    bool rate = false;
    Matrix S;
    Matrix cross;  // linear: weights.S, the cross weight (x_k − x_r,k)ᵀ S (u_k − u_r,k), nx × nu (empty: none)
    Interval rate_v{-1e300, 1e300}, rate_omega{-1e300, 1e300};
    // linear
    Matrix A, B;
    std::vector<double> u_lo, u_hi, x_lo, x_hi;
    double soft_state = 0;
    std::vector<double> rate_lo, rate_hi;  // linear with rate terms: bounds on (u_k − u_{k-1}) / T per input
    bool tracking = false;              // references set at run time
    bool affine = false;                // an affine term in the dynamics (lti: c below; ltv: at run time)
    std::vector<double> c;              // lti's affine term
    std::vector<RowGroupSpec> groups;   // constraints.rows

    bool has_workspace() const { return workspace_x.has_value(); }
    bool is_linear() const { return model != ModelType::kUnicycle; }
};

/// Reads a spec the generator accepted; throws std::runtime_error on anything it does not understand.
ProblemSpec read_problem_spec(const std::string& path);

/// The stabilising solution of the discrete algebraic Riccati equation P = Q + AᵀPA − AᵀPB(R + BᵀPB)⁻¹BᵀPA, by
/// the structured doubling algorithm (needs R ≻ 0). Throws std::runtime_error when it does not converge.
Eigen::MatrixXd solve_dare_doubling(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                                    const Eigen::MatrixXd& R);

/// ‖Q + AᵀPA − AᵀPB(R + BᵀPB)⁻¹BᵀPA − P‖∞ / max(1, ‖P‖∞): how well P solves the equation.
double dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                     const Eigen::MatrixXd& P);

Eigen::MatrixXd to_eigen(const Matrix& m);

}  // namespace magmpc::crosscheck
