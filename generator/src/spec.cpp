#include "spec.h"

#include <Eigen/Dense>
#include <cfloat>
#include <cmath>
#include <filesystem>

#include "coil_spec.h"
#include "m4f_cost.h"
#include "magmpc/unicycle.h"
#include "spec_parts.h"

namespace magmpc::gen {

namespace detail {

void parse_horizon(const Reader& r, const YAML::Node& root, MpcSpec& s) {
    s.horizon = r.integer(r.required(root, "horizon", ""), "horizon", 1, 500);
    s.sample_time = r.number(r.required(root, "sample_time", ""), "sample_time");
    if (!(s.sample_time > 0)) r.fail(root["sample_time"], "'sample_time' must be positive");
}

Matrix parse_weight(const Reader& r, const YAML::Node& node, const std::string& path, int n, bool allow_zero) {
    Matrix m(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(n), 0.0));
    if (!node.IsSequence() || node.size() != static_cast<std::size_t>(n))
        r.fail(node, "'" + path + "' must be " + std::to_string(n) + " diagonal entries or a " + std::to_string(n) + "x" +
                         std::to_string(n) + " matrix");
    const bool full = node[0].IsSequence();
    for (int i = 0; i < n; ++i) {
        const auto row = static_cast<std::size_t>(i);
        if (full) {
            const auto values = r.numbers(node[row], path + "[" + std::to_string(i) + "]", static_cast<std::size_t>(n));
            for (int j = 0; j < n; ++j) m[row][static_cast<std::size_t>(j)] = values[static_cast<std::size_t>(j)];
        } else {
            m[row][row] = r.number(node[row], path + "[" + std::to_string(i) + "]");
            if (m[row][row] < 0) r.fail(node[row], "'" + path + "' has a negative weight " + Reader::number_text(m[row][row]));
        }
    }
    Eigen::MatrixXd e(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) e(i, j) = m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    const double scale = std::max(1.0, e.cwiseAbs().maxCoeff());
    if ((e - e.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) r.fail(node, "'" + path + "' is not symmetric");
    const double min_eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(e).eigenvalues().minCoeff();
    if (min_eig < -1e-12 * scale)
        r.fail(node, "'" + path + "' is not positive semidefinite (smallest eigenvalue " + Reader::number_text(min_eig) + ")");
    if (!allow_zero && min_eig <= 0) r.fail(node, "'" + path + "' must be positive definite");
    return m;
}

double parse_soft(const Reader& r, const YAML::Node& group, const std::string& path) {
    const YAML::Node soft = group["soft"];
    if (!soft) return 0.0;
    r.check_keys(soft, path + ".soft", {"weight"});
    const double w = r.number(r.required(soft, "weight", path + ".soft"), path + ".soft.weight");
    if (!(w > 0)) r.fail(soft["weight"], "'" + path + ".soft.weight' must be positive");
    return w;
}

void parse_terminal(const Reader& r, const YAML::Node& constraints, int nx, MpcSpec& s) {
    const YAML::Node t = constraints["terminal"];
    if (!t) return;
    r.check_keys(t, "constraints.terminal", {"type", "half_widths", "alpha", "soft"});
    const std::string type = r.choice(r.required(t, "type", "constraints.terminal"), "constraints.terminal.type",
                                      {"none", "box", "ellipsoid"});
    auto refuse = [&](const char* key, const char* why) {
        if (t[key]) r.fail(t[key], std::string("'constraints.terminal.") + key + "' " + why);
    };
    Terminal& term = s.terminal;
    if (type == "box") {
        term.kind = TerminalKind::kBox;
        refuse("alpha", "belongs to an ellipsoid terminal set");
        const auto hw = r.numbers(r.required(t, "half_widths", "constraints.terminal"), "constraints.terminal.half_widths",
                                  static_cast<std::size_t>(nx));
        for (double h : hw)
            if (!(h > 0)) r.fail(t["half_widths"], "'constraints.terminal.half_widths' must be positive");
        term.half_widths = hw;
    } else if (type == "ellipsoid") {
        term.kind = TerminalKind::kEllipsoid;
        refuse("half_widths", "belongs to a box terminal set");
        term.alpha = r.number(r.required(t, "alpha", "constraints.terminal"), "constraints.terminal.alpha");
        if (!(term.alpha > 0))
            r.fail(t["alpha"], "'constraints.terminal.alpha' must be positive: the set is x̃ᵀ P x̃ ≤ alpha");
        double top = 0;
        for (std::size_t i = 0; i < s.P.size(); ++i) top = std::max(top, s.P[i][i]);
        if (!(top > 0)) r.fail(t["type"], "a terminal ellipsoid x̃ᵀ P x̃ ≤ alpha needs P ≠ 0");
    } else {
        refuse("half_widths", "needs 'type: box'");
        refuse("alpha", "needs 'type: ellipsoid'");
    }
    term.soft = parse_soft(r, t, "constraints.terminal");
    if (term.kind == TerminalKind::kEllipsoid && term.soft > 0)
        r.fail(t["soft"], "'constraints.terminal.soft' is not available for an ellipsoid (only hard ellipsoids are "
                          "verified against the reference solver): use a box, or a hard ellipsoid");
}

void parse_solver(const Reader& r, const YAML::Node& root, Precision precision, TerminalKind terminal, SolverSettings& s) {
    const YAML::Node n = root["solver"] ? root["solver"] : YAML::Node(YAML::NodeType::Map);
    static const std::vector<std::string> common = {"method", "max_iterations", "max_instructions", "max_workspace_bytes",
                                                    "eps_abs", "eps_rel", "warm_start", "polish"};
    static const std::vector<std::string> admm = {"rho", "sigma", "alpha", "adaptive_rho", "polish_after",
                                                  "check_every", "scaling_iterations"};
    static const std::vector<std::string> ipm = {"eps_mu"};
    std::vector<std::string> all = common;
    all.insert(all.end(), admm.begin(), admm.end());
    all.insert(all.end(), ipm.begin(), ipm.end());
    r.check_keys(n, "solver", all);
    s.method = terminal == TerminalKind::kEllipsoid ? SolverMethod::kAdmm : SolverMethod::kIpm;
    if (n["method"])
        s.method = r.choice(n["method"], "solver.method", {"admm_riccati", "ipm_riccati"}) == "ipm_riccati" ? SolverMethod::kIpm
                                                                                                          : SolverMethod::kAdmm;
    const std::vector<std::string>& other = s.method == SolverMethod::kIpm ? admm : ipm;
    for (const auto& key : other)
        if (n[key])
            r.fail(n[key], "'solver." + key + "' belongs to solver.method " +
                               (s.method == SolverMethod::kIpm ? "admm_riccati" : "ipm_riccati") + ", not " +
                               (s.method == SolverMethod::kIpm ? "ipm_riccati" : "admm_riccati"));
    if (s.method == SolverMethod::kIpm) {
        // The interior point's defaults: its tolerances are reached in a few more iterations, not many.
        s.max_iterations = 40;
        s.eps_abs = s.eps_rel = precision == Precision::kFloat32 ? 1e-5 : 1e-8;
        s.eps_mu = precision == Precision::kFloat32 ? 1e-8 : 1e-11;
    }
    if (n["max_iterations"]) s.max_iterations = r.integer(n["max_iterations"], "solver.max_iterations", 1, 1000000);
    s.eps_abs = r.positive(n, "eps_abs", "solver", s.eps_abs);
    s.eps_rel = r.positive(n, "eps_rel", "solver", s.eps_rel);
    if (precision == Precision::kFloat32 && s.eps_abs < 1e-6 && s.eps_rel < 1e-6)
        r.fail(n["eps_abs"] ? n["eps_abs"] : n, "'solver.eps_abs' and 'solver.eps_rel' below 1e-6 cannot be met in float32 "
                                               "(about 1e-7 relative resolution); use float64 or a larger tolerance");
    if (n["warm_start"]) s.warm_start = r.boolean(n["warm_start"], "solver.warm_start");
    s.eps_mu = r.positive(n, "eps_mu", "solver", s.eps_mu);
    s.rho = r.positive(n, "rho", "solver", s.rho);
    s.sigma = r.positive(n, "sigma", "solver", s.sigma);
    s.alpha = r.positive(n, "alpha", "solver", s.alpha);
    if (s.alpha >= 2) r.fail(n["alpha"], "'solver.alpha' must be in (0, 2)");
    if (n["adaptive_rho"]) s.adaptive_rho = r.boolean(n["adaptive_rho"], "solver.adaptive_rho");
    if (n["polish"]) s.polish = r.boolean(n["polish"], "solver.polish");
    if (n["polish_after"]) {
        s.polish_after = r.integer(n["polish_after"], "solver.polish_after", 0, 1000000);
        if (s.polish_after > s.max_iterations)
            r.fail(n["polish_after"], "'solver.polish_after' must be 0..max_iterations (0: no early try)");
    }
    if (n["check_every"]) s.check_every = r.integer(n["check_every"], "solver.check_every", 1, 1000000);
    if (n["scaling_iterations"]) s.scaling_iterations = r.integer(n["scaling_iterations"], "solver.scaling_iterations", 0, 50);
}

void check_method(const Reader& r, const YAML::Node& root, const MpcSpec& s) {
    if (s.solver.method == SolverMethod::kIpm && s.terminal.kind == TerminalKind::kEllipsoid)
        r.fail(root["solver"]["method"], "'solver.method: ipm_riccati' has no terminal ellipsoid: use admm_riccati, or a box");
}

}  // namespace detail

namespace {

using detail::Reader;

void parse_unicycle_constraints(const Reader& r, const YAML::Node& c, UnicycleModel& m) {
    r.check_keys(c, "constraints", {"input", "input_rate", "turning", "workspace", "obstacles", "terminal"});
    const YAML::Node input = r.required(c, "input", "constraints");
    r.check_keys(input, "constraints.input", {"v", "omega", "soft"});
    m.v = r.interval(r.required(input, "v", "constraints.input"), "constraints.input.v");
    m.omega = r.interval(r.required(input, "omega", "constraints.input"), "constraints.input.omega");
    if (m.v.lo < 0) r.fail(input["v"], "'constraints.input.v' must not go below 0: the RodBot rolls forward only");
    if (!(m.omega.lo <= 0 && m.omega.hi >= 0)) r.fail(input["omega"], "'constraints.input.omega' must contain 0");
    m.soft_input = detail::parse_soft(r, input, "constraints.input");

    if (const YAML::Node rate = c["input_rate"]) {
        r.check_keys(rate, "constraints.input_rate", {"v", "omega"});
        if (!rate["v"] && !rate["omega"])
            r.fail(rate, "'constraints.input_rate' bounds v or omega (or both): [lo, hi] per second");
        auto bound = [&](const char* key, Interval& out) {
            if (!rate[key]) return;
            const std::string path = std::string("constraints.input_rate.") + key;
            out = r.interval(rate[key], path);
            if (!(out.lo <= 0 && out.hi >= 0))
                r.fail(rate[key], "'" + path + "' must contain 0 (holding the input in force is always allowed)");
        };
        bound("v", m.rate_v);
        bound("omega", m.rate_omega);
        m.rate = true;
    }
    if (const YAML::Node t = c["turning"]) {
        r.check_keys(t, "constraints.turning", {"kappa"});
        const double kappa = r.number(r.required(t, "kappa", "constraints.turning"), "constraints.turning.kappa");
        if (!(kappa > 0)) r.fail(t["kappa"], "'constraints.turning.kappa' must be positive (1 / minimum turning radius)");
        m.kappa = kappa;
    }
    if (const YAML::Node w = c["workspace"]) {
        r.check_keys(w, "constraints.workspace", {"x", "y", "soft"});
        m.workspace_x = r.interval(r.required(w, "x", "constraints.workspace"), "constraints.workspace.x");
        m.workspace_y = r.interval(r.required(w, "y", "constraints.workspace"), "constraints.workspace.y");
        if (m.workspace_x->lo == m.workspace_x->hi) r.fail(w["x"], "'constraints.workspace.x' is empty");
        if (m.workspace_y->lo == m.workspace_y->hi) r.fail(w["y"], "'constraints.workspace.y' is empty");
        m.soft_workspace = detail::parse_soft(r, w, "constraints.workspace");
    }
    if (const YAML::Node o = c["obstacles"]) {
        r.check_keys(o, "constraints.obstacles", {"max", "robot_radius", "safety_margin", "linearize_at", "soft"});
        m.max_obstacles = r.integer(r.required(o, "max", "constraints.obstacles"), "constraints.obstacles.max", 0, 64);
        m.robot_radius = r.non_negative(o, "robot_radius", "constraints.obstacles", 0.0);
        m.safety_margin = r.non_negative(o, "safety_margin", "constraints.obstacles", 0.0);
        m.soft_obstacles = detail::parse_soft(r, o, "constraints.obstacles");
        if (o["linearize_at"])
            m.obstacles_at_prediction =
                r.choice(o["linearize_at"], "constraints.obstacles.linearize_at", {"reference", "prediction"}) == "prediction";
    }
}

void parse_unicycle(const Reader& r, const YAML::Node& root, Precision precision, MpcSpec& s) {
    if (root["tracking"])
        r.fail(root["tracking"], "'tracking' belongs to the linear models: the unicycle always follows its reference (set_reference)");
    r.check_keys(root["model"], "model", {"type"});
    UnicycleModel m;
    if (root["length_unit"]) m.length_unit = r.choice(root["length_unit"], "length_unit", {"m", "mm"});
    detail::parse_horizon(r, root, s);
    const YAML::Node w = r.required(root, "weights", "");
    r.check_keys(w, "weights", {"Q", "R", "P", "rate"});
    s.Q = detail::parse_weight(r, r.required(w, "Q", "weights"), "weights.Q", 3, true);
    s.R = w["R"] ? detail::parse_weight(r, w["R"], "weights.R", 2, true) : Matrix(2, std::vector<double>(2, 0.0));
    s.P = w["P"] ? detail::parse_weight(r, w["P"], "weights.P", 3, true) : s.Q;
    s.S = Matrix(2, std::vector<double>(2, 0.0));
    if (const YAML::Node rate = w["rate"]) {  // a weight per input (its steps do not couple v and ω)
        const auto d = r.numbers(rate, "weights.rate", 2);
        for (std::size_t i = 0; i < 2; ++i) {
            if (d[i] < 0) r.fail(rate[i], "'weights.rate' must not be negative");
            s.S[i][i] = d[i];
        }
    }
    const YAML::Node c = r.required(root, "constraints", "");
    parse_unicycle_constraints(r, c, m);
    if (w["rate"]) m.rate = true;
    // In float32 an input whose steps have no bound loses the interior point's Newton pivots: the barrier weight of
    // its bound (a state row on the input in force) cancels in the Riccati recursion (docs/solver.md).
    if (m.rate && precision == Precision::kFloat32) {
        const YAML::Node rate = c["input_rate"];
        for (const auto& [key, b] : {std::pair<const char*, const Interval*>{"v", &m.rate_v}, {"omega", &m.rate_omega}})
            if (std::isinf(b->lo) && std::isinf(b->hi))
                r.fail(rate ? rate : w["rate"], std::string("a float32 spec with input-rate terms bounds every input's steps: give "
                                                            "'constraints.input_rate.") + key + "' (float64 does not need it)");
    }
    detail::parse_terminal(r, c, 3, s);
    s.model = m;
    detail::parse_solver(r, root, precision, s.terminal.kind, s.solver);
    detail::check_method(r, root, s);
    // An instruction budget per replan on the M4F becomes the iteration cap (m4f_cost.h).
    if (const YAML::Node b = root["solver"] ? root["solver"]["max_instructions"] : YAML::Node(YAML::NodeType::Undefined)) {
        if (root["solver"]["max_iterations"])
            r.fail(b, "give 'solver.max_instructions' or 'solver.max_iterations', not both");
        const int turning = m.kappa ? 1 : 0, workspace = m.has_workspace() ? 1 : 0;
        const int box = s.terminal.kind == TerminalKind::kBox ? 1 : 0;
        const int rate = m.rate ? 1 : 0;
        const int rows = MAGMPC_UNICYCLE_NCU(turning, rate) + MAGMPC_UNICYCLE_NCX(workspace, m.max_obstacles, box, 0, turning, rate);
        const auto cost = m4f_cost(!m.rate, s.solver.method == SolverMethod::kIpm, precision == Precision::kFloat32, s.horizon, rows);
        if (!cost)
            r.fail(b, "'solver.max_instructions' needs the M4F cost model, which covers the unicycle without rate terms, "
                      "float32, solver.method ipm_riccati only: give 'solver.max_iterations' instead");
        const long budget = r.integer(b, "solver.max_instructions", 1, 2000000000);
        s.solver.max_iterations = cost->cap_within(budget);
        if (s.solver.max_iterations < 1)
            r.fail(b, "'solver.max_instructions' " + std::to_string(budget) + " does not cover one iteration and the polish: "
                      "the cost model's bound for that is " + std::to_string(cost->at_cap(1)) + " instructions on the M4F");
    }
}

}  // namespace

namespace {

Spec parse_spec_document(const std::string& text, const std::string& file, const std::string& data_dir) {
    const yaml::Document doc = yaml::parse(text, file);
    const YAML::Node& root = doc.root;
    Reader r(file);
    Spec s;
    s.file = file;
    s.text = text;
    const bool coils = static_cast<bool>(root["coils"]);
    if (coils) {
        if (root["model"])
            r.fail(root["model"], "a spec describes an MPC problem ('model', …) or a coil system ('coils'), not both: "
                                  "put the coil system in its own spec");
        r.check_keys(root, "", {"name", "precision", "coils"});
    } else {
        r.check_keys(root, "", {"name", "precision", "length_unit", "model", "horizon", "sample_time", "weights",
                                "constraints", "tracking", "solver"});
    }
    const YAML::Node name = r.required(root, "name", "");
    if (!name.IsScalar() || !yaml::is_prefix_name(name.Scalar()))
        r.fail(name, "'name' must be a C identifier prefix: lower case letter, then up to 30 of [a-z0-9_]");
    s.name = name.Scalar();
    if (root["precision"])
        s.precision = r.choice(root["precision"], "precision", {"float32", "float64"}) == "float32" ? Precision::kFloat32
                                                                                                 : Precision::kFloat64;
    // Every number of a float32 spec must survive as a float literal.
    if (s.precision == Precision::kFloat32) r.set_number_range(FLT_MAX, FLT_MIN);
    if (coils) {
        const std::string dir = !data_dir.empty() ? data_dir : std::filesystem::path(file).parent_path().string();
        CoilSpec c;
        parse_coils(r, root["coils"], dir, s.precision, c);
        s.body = std::move(c);
        return s;
    }
    const YAML::Node model = r.required(root, "model", "");
    r.expect_map(model, "model");
    const std::string type = r.choice(r.required(model, "type", "model"), "model.type", {"unicycle", "ltv", "lti"});
    MpcSpec mpc;
    if (type == "unicycle") parse_unicycle(r, root, s.precision, mpc);
    else detail::parse_linear(r, root, type == "ltv", s.precision, mpc);
    s.body = std::move(mpc);
    // A RAM budget for the workspace (one solver instance, static), checked against the layout (check_budgets).
    if (const YAML::Node b = root["solver"] ? root["solver"]["max_workspace_bytes"] : YAML::Node(YAML::NodeType::Undefined)) {
        MpcSpec& m = std::get<MpcSpec>(s.body);
        m.workspace_budget = WorkspaceBudget{r.integer(b, "solver.max_workspace_bytes", 1, 2000000000), b.Mark().line + 1,
                                             b.Mark().column + 1};
    }
    return s;
}

}  // namespace

Spec parse_spec(const std::string& text, const std::string& file, const std::string& data_dir) {
    try {
        return parse_spec_document(text, file, data_dir);
    } catch (const YAML::Exception& e) {
        // A node of the wrong kind reached by a path the checks above missed (a found defect: each gets its own
        // check with a clear message) still ends as a located spec error.
        throw SpecError(file, e.mark.is_null() ? 0 : e.mark.line + 1, e.mark.is_null() ? 0 : e.mark.column + 1, e.msg);
    }
}

Spec load_spec(const std::string& path, const std::string& data_dir) {
    return parse_spec(yaml::read_text(path), path, data_dir);
}

}  // namespace magmpc::gen
