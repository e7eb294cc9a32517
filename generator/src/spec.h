// The problem spec a control engineer writes (YAML), parsed and validated: a common part (name, precision)
// and either an MPC problem — horizon, weights, terminal set and solver settings common to every model, plus
// one variant per model kind (the unicycle, a linear model) — or a coil system (`coils:`, see coil_spec.h).
//
// Every check is made here, while the YAML nodes are at hand: every error names the file, line and column of
// the offending node ("FILE:LINE:COL: error: …"), and a spec that parses generates.
#pragma once

#include <magmpc/yaml.h>

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "coil_spec.h"
#include "spec_types.h"

namespace magmpc::gen {

enum class TerminalKind { kNone, kBox, kEllipsoid };

/// The terminal set on x̃_N: none, a box of half-widths, or the ellipsoid x̃ᵀPx̃ ≤ alpha (hard only).
struct Terminal {
    TerminalKind kind = TerminalKind::kNone;
    std::vector<double> half_widths;  ///< box: one per state
    double alpha = 0.0;               ///< ellipsoid
    double soft = 0.0;                ///< exact-penalty weight of a box (0: hard)
};

enum class SolverMethod {
    kAdmm,  ///< admm_riccati: ADMM with a Riccati step, polishing (runtime/include/magmpc/mpc_admm_impl.h)
    kIpm,   ///< ipm_riccati: Mehrotra's primal-dual interior point with a Riccati step (mpc_ipm_impl.h)
};

/// The `solver:` settings (docs/solver.md). Common keys, then those of one method (the parser refuses the
/// other method's).
struct SolverSettings {
    /// The default method, as the parser chooses when the spec names none: the interior point, or ADMM for an
    /// ellipsoid terminal set (its second-order cone rows are ADMM's).
    SolverMethod method = SolverMethod::kIpm;
    int max_iterations = 200;
    double eps_abs = 1e-5;
    double eps_rel = 1e-5;
    bool warm_start = true;
    // ADMM
    double rho = 0.1;
    double sigma = 1e-6;
    double alpha = 1.6;
    bool adaptive_rho = true;
    bool polish = true;
    int check_every = 5;
    int scaling_iterations = 0;  ///< Ruiz passes of the on-board preconditioner (0: none)
    int polish_after = 3;        ///< iteration of the first polishing try (0: only near convergence)
    // IPM
    double eps_mu = 1e-6;        ///< the barrier parameter's tolerance (mean slack · multiplier)
};

/// The RodBot's unicycle (paper eqs. 3–9): the board linearises about the reference.
struct UnicycleModel {
    std::string length_unit = "mm";
    Interval v{0.0, 1.0};
    Interval omega{-0.39269908169872414, 0.39269908169872414};
    double soft_input = 0.0;          ///< 0: hard
    std::optional<double> kappa;      ///< turning constraint |ω| ≤ κ v
    std::optional<Interval> workspace_x, workspace_y;
    double soft_workspace = 0.0;
    int max_obstacles = 0;
    double robot_radius = 0.0;
    double safety_margin = 0.0;
    double soft_obstacles = 0.0;
    /// Half-spaces tangent at the point nearest the reference sample (the paper) or the previous solution's
    /// position for the same instant (`linearize_at: prediction`).
    bool obstacles_at_prediction = false;
    /// Input-rate terms (`weights.rate`, `constraints.input_rate`): the QP's state carries the input in force
    /// (magmpc/unicycle.h). Bounds on Δu per second, ±infinity where there is none.
    bool rate = false;
    Interval rate_v{-kInfinity, kInfinity}, rate_omega{-kInfinity, kInfinity};

    bool has_workspace() const { return workspace_x.has_value(); }
};

/// A named group of general rows of a linear model: lo ≤ C x_k ≤ hi (a state group, stages 1..N),
/// lo ≤ D u_k ≤ hi (an input group, stages 0..N−1) or lo ≤ C x_k + D u_k ≤ hi (a coupled group, stages
/// 0..N−1), on the stages first..last of its numbering; soft with an exact-penalty weight, or hard.
struct RowGroup {
    std::string name;
    bool on_state = true;  ///< C only
    bool coupled = false;  ///< C and D
    Matrix coefficients;  ///< rows × nx (C) or rows × nu (D); a coupled group's C
    Matrix input_coefficients;  ///< a coupled group's D (rows × nu), else empty
    std::vector<double> lo, hi;  ///< ±infinity where there is none
    double soft = 0.0;
    int first_stage = 0, last_stage = 0;
};

/// A linear model: `ltv` (A_k, B_k at run time) or `lti` (A, B in the spec), regulated to the origin or
/// tracking references set at run time.
struct LinearModel {
    bool time_varying = true;
    int nx = 0, nu = 0;
    Matrix A, B;                  ///< lti: x_{k+1} = A x_k + B u_k; ltv: the nominal dynamics of `P: riccati` (or empty)
    bool P_from_riccati = false;  ///< lti with `P: riccati`
    std::vector<double> u_lo, u_hi, x_lo, x_hi;  ///< ±infinity where there is none
    double soft_input = 0.0;
    double soft_state = 0.0;
    /// Input-rate terms (`weights.rate`, `constraints.input_rate`): the QP's state carries the input in force
    /// (magmpc/linear.h). Bounds on Δu per second, one per input, ±infinity where there is none.
    bool rate = false;
    std::vector<double> rate_lo, rate_hi;
    /// `tracking: true`: references x_r (N + 1) and u_r (N) set at run time (magmpc/linear.h).
    bool tracking = false;
    /// An affine term c in the dynamics: lti's constant `c:` in `model`, or ltv's `model.affine: true` (set at run time).
    bool affine = false;
    std::vector<double> c;  ///< lti: the constant (nx); empty for ltv
    std::vector<RowGroup> groups;  ///< `constraints.rows`, in the spec's order
    /// `weights.run_time: true`: Q, R, P settable at run time (set_weights); the spec's are the start.
    bool runtime_weights = false;
    /// `weights.S`: the cross weight (x_k − x_r,k)ᵀ S (u_k − u_r,k), nx × nu; empty without.
    Matrix S;
    int rows_x() const { return count_rows(1); }
    int rows_u() const { return count_rows(0); }
    int rows_xu() const { return count_rows(2); }
    /// The QP couples x_k and u_k (magmpc/qp/cross.h): a cross weight or a coupled group.
    bool cross() const { return !S.empty() || rows_xu() > 0; }

private:
    int count_rows(int kind) const {  // 1: state groups, 0: input groups, 2: coupled groups
        int n = 0;
        for (const auto& g : groups)
            n += (g.coupled ? 2 : g.on_state ? 1 : 0) == kind ? static_cast<int>(g.coefficients.size()) : 0;
        return n;
    }
};

/// `solver.max_workspace_bytes` and where the spec gives it (layout.h's check_budgets refuses a spec over it).
struct WorkspaceBudget {
    long bytes = 0;
    int line = 0, column = 0;
};

struct MpcSpec {
    int horizon = 4;
    double sample_time = 1.0;
    Matrix Q, R, P;
    Matrix S;  ///< the input-rate weight (with rate terms): on each step of the input, diagonal
    Terminal terminal;
    SolverSettings solver;
    std::optional<WorkspaceBudget> workspace_budget;
    std::variant<UnicycleModel, LinearModel> model;

    const UnicycleModel* unicycle() const { return std::get_if<UnicycleModel>(&model); }
    const LinearModel* linear() const { return std::get_if<LinearModel>(&model); }
    int nx() const { return linear() ? linear()->nx : 3; }
    int nu() const { return linear() ? linear()->nu : 2; }
    /// The QP's state: the model's, with the input in force appended when there are rate terms.
    int qp_nx() const { return nx() + (has_rate() ? nu() : 0); }
    bool has_rate() const { return unicycle() ? unicycle()->rate : linear()->rate; }
};

struct Spec {
    std::string file;  ///< path as given
    std::string text;  ///< the spec's bytes (hashed into the generated files)
    std::string name;  ///< C prefix
    Precision precision = Precision::kFloat32;
    std::variant<MpcSpec, CoilSpec> body;

    const MpcSpec* mpc() const { return std::get_if<MpcSpec>(&body); }
    const CoilSpec* coils() const { return std::get_if<CoilSpec>(&body); }
};

/// Parses and validates a spec file. Throws SpecError.
/// Calibration files named in a coil spec are read relative to `data_dir`, or to the spec's folder when it
/// is empty.
Spec load_spec(const std::string& path, const std::string& data_dir = "");

/// Parses and validates spec text; `file` names it in errors.
Spec parse_spec(const std::string& text, const std::string& file, const std::string& data_dir = "");

}  // namespace magmpc::gen
