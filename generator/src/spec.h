// The problem spec a control engineer writes (YAML), parsed and validated: an MPC problem (model, horizon,
// weights, constraints, solver) or a coil system (`coils:`, see coil_spec.h).
//
// Every error names the file, line and column of the offending node: "FILE:LINE:COL: error: …".
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "coil_spec.h"
#include "spec_types.h"

namespace magmpc::gen {

enum class ModelType { kUnicycle, kLtv, kLti };
enum class TerminalSet { kNone, kBox, kEllipsoid };

/// What a spec file describes; each kind generates its own files.
enum class SpecKind { kMpc, kCoils };

// Default iteration of the first polishing try (solver.polish_after): on the benchmark sequence the active set is
// right after 3 ADMM iterations in every QP (BENCHMARKS.md); a wrong guess costs a few factorisations.
constexpr int kPolishAfter = 3;
// Default Ruiz passes of the on-board diagonal preconditioner (solver.scaling_iterations). Off for the
// unicycle: its rows act on the position and the inputs, whose scales the spec's mm/rad units already balance
// (measured on BENCHMARK.md's sequence: the same ADMM iterations, 30 % more instructions on the M4F). On for
// ltv/lti, whose state scales are the user's (measured on the double-integrator example: 164 → 41 mean
// iterations on the degenerate instances). One pass already reaches the fixed point for diagonal weights.
inline constexpr int kUnicycleScalingIterations = 0;
inline constexpr int kLinearScalingIterations = 2;

struct Spec {
    std::string file;     ///< path as given
    std::string text;     ///< the spec's bytes (hashed into the generated files)
    std::string name;     ///< C prefix
    SpecKind kind = SpecKind::kMpc;
    CoilSpec coils;       ///< kind == kCoils
    Precision precision = Precision::kFloat32;
    std::string length_unit = "mm";
    ModelType model = ModelType::kUnicycle;
    int nx = 3;  ///< state dimension (3 for the unicycle)
    int nu = 2;  ///< input dimension (2 for the unicycle)
    Matrix A, B; ///< lti: the dynamics x_{k+1} = A x_k + B u_k (nx×nx, nx×nu)
    int horizon = 4;
    double sample_time = 1.0;
    Matrix Q, R, P;
    bool P_from_riccati = false;  ///< lti with `P: riccati`: P solves the discrete algebraic Riccati equation

    Interval v{0.0, 1.0};
    Interval omega{-0.39269908169872414, 0.39269908169872414};
    double soft_input = 0.0;  ///< 0: hard
    std::optional<double> kappa;  ///< turning constraint |ω| ≤ κ v
    std::optional<Interval> workspace_x, workspace_y;
    double soft_workspace = 0.0;
    int max_obstacles = 0;
    double robot_radius = 0.0;
    double safety_margin = 0.0;
    double soft_obstacles = 0.0;
    TerminalSet terminal = TerminalSet::kNone;
    std::vector<double> terminal_half_widths;  ///< box: one per state
    double terminal_alpha = 0.0;               ///< ellipsoid: x̃ᵀ P x̃ ≤ α
    double soft_terminal = 0.0;

    // Linear models (ltv, lti): bounds on every input and state (±infinity where there is none).
    std::vector<double> u_lo, u_hi, x_lo, x_hi;
    double soft_state = 0.0;

    // Solver.
    std::string method = "admm_riccati";
    int max_iterations = 200;
    double eps_abs = 1e-5;
    double eps_rel = 1e-5;
    double rho = 0.1;
    double sigma = 1e-6;
    double alpha = 1.6;
    bool warm_start = true;
    bool adaptive_rho = true;
    bool polish = true;
    int check_every = 5;
    int scaling_iterations = kUnicycleScalingIterations;  // Ruiz passes of the on-board preconditioner (0: none)
    int polish_after = kPolishAfter;  // iteration of the first polishing try (0: only near convergence)

    bool has_workspace() const { return workspace_x.has_value(); }
    bool is_linear() const { return model != ModelType::kUnicycle; }
};

/// Parses and validates a spec file. Throws SpecError.
/// Calibration files named in a coil spec are read relative to `data_dir`, or to the spec's folder when it
/// is empty.
Spec load_spec(const std::string& path, const std::string& data_dir = "");

/// Parses and validates spec text; `file` names it in errors.
Spec parse_spec(const std::string& text, const std::string& file, const std::string& data_dir = "");

}  // namespace magmpc::gen
