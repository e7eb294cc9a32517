#include "emit.h"
#include "m4f_cost.h"

#include <algorithm>

#include <kainjow/mustache.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "c_layout.h"
#include "emit_util.h"
#include "templates.h"

namespace magmpc::gen {

namespace {

namespace fs = std::filesystem;
constexpr double kNoBound = 1e30;  // MAGMPC_INFINITY_BOUND
using kainjow::mustache::data;
using kainjow::mustache::mustache;

std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
    return out;
}

data matrix_rows(const Matrix& m, Precision p) {
    data rows{data::type::list};
    for (std::size_t i = 0; i < m.size(); ++i) {
        std::vector<std::string> values;
        for (double v : m[i]) values.push_back(c_literal(v, p));
        data row;
        row.set("row", join(values));
        row.set("last", i + 1 == m.size());
        rows.push_back(row);
    }
    return rows;
}

/// The ellipsoidal terminal set x̃ᵀPx̃ ≤ α as ‖G x̃‖ ≤ radius: G's rows √λ_i v_iᵀ over P's non-zero
/// eigenpairs, all divided by the largest row norm (rows of norm ≤ 1, as every other row), and the radius √α
/// divided by the same.
struct EllipsoidRows {
    Matrix G;
    double radius = 0.0;
};

EllipsoidRows ellipsoid_rows(const MpcSpec& s) {
    EllipsoidRows e;
    if (s.terminal.kind != TerminalKind::kEllipsoid) return e;
    const auto n = static_cast<Eigen::Index>(s.nx());
    Eigen::MatrixXd P(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) P(i, j) = s.P[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(P);
    const double top = eig.eigenvalues().maxCoeff();
    const double scale = std::sqrt(top);
    for (Eigen::Index i = n - 1; i >= 0; --i) {
        const double lambda = eig.eigenvalues()[i];
        if (!(lambda > 1e-12 * top)) continue;
        std::vector<double> row;
        for (Eigen::Index j = 0; j < n; ++j) row.push_back(std::sqrt(lambda) * eig.eigenvectors()(j, i) / scale);
        e.G.push_back(row);
    }
    e.radius = std::sqrt(s.terminal.alpha) / scale;
    return e;
}

/// The rows of one stage in the runtime's order (magmpc/unicycle.h, magmpc/linear.h): their counts, each
/// row's exact-penalty weight, and where the ellipsoid's rows start.
struct StageRows {
    int ncu = 0, ncx = 0;
    std::vector<double> soft_u, soft_x;
    int ellipsoid_first = 0, ellipsoid_count = 0;
    int input_first = 0;  ///< with rate terms: the first state row on the input in force
};

StageRows stage_rows(const MpcSpec& s) {
    StageRows rows;
    const int e = static_cast<int>(ellipsoid_rows(s).G.size());
    rows.ellipsoid_count = e;
    if (const LinearModel* m = s.linear()) {
        const int rate = m->rate ? 1 : 0;
        rows.ncu = MAGMPC_LINEAR_NCU(m->nu);
        rows.ncx = MAGMPC_LINEAR_NCX(m->nx, e, m->nu, rate);
        rows.ellipsoid_first = MAGMPC_LINEAR_FIRST_ELLIPSOID(m->nx);
        rows.soft_x.assign(static_cast<std::size_t>(rows.ncx), m->soft_state);
        std::fill(rows.soft_x.begin() + rows.ellipsoid_first, rows.soft_x.begin() + rows.ellipsoid_first + e, s.terminal.soft);
        if (rate) {  // the rate box is hard; the input bounds are the state rows on the input in force, last
            rows.soft_u.assign(static_cast<std::size_t>(rows.ncu), 0.0);
            rows.input_first = MAGMPC_LINEAR_FIRST_INPUT(m->nx, e);
            std::fill(rows.soft_x.begin() + rows.input_first, rows.soft_x.end(), m->soft_input);
        } else {
            rows.soft_u.assign(static_cast<std::size_t>(rows.ncu), m->soft_input);
        }
        return rows;
    }
    const UnicycleModel& m = *s.unicycle();
    const int turning = m.kappa ? 1 : 0, workspace = m.has_workspace() ? 1 : 0, rate = m.rate ? 1 : 0;
    const int box = s.terminal.kind == TerminalKind::kBox ? 1 : 0;
    rows.ncu = MAGMPC_UNICYCLE_NCU(turning, rate);
    rows.ncx = MAGMPC_UNICYCLE_NCX(workspace, m.max_obstacles, box, e, turning, rate);
    rows.ellipsoid_first = MAGMPC_UNICYCLE_FIRST_ELLIPSOID(workspace, m.max_obstacles, box);
    rows.soft_x.assign(static_cast<std::size_t>(rows.ncx), 0.0);  // (one inert row when there is none)
    auto fill = [&](int first, int count, double w) {
        std::fill(rows.soft_x.begin() + first, rows.soft_x.begin() + first + count, w);
    };
    if (rate) {  // the rate box is hard; the rows on ũ_k (v, ω, the turning pair) follow the state rows
        rows.soft_u.assign(static_cast<std::size_t>(rows.ncu), 0.0);
        rows.input_first = MAGMPC_UNICYCLE_FIRST_INPUT(workspace, m.max_obstacles, box, e);
        fill(rows.input_first, MAGMPC_UNICYCLE_INPUT_ROWS(turning), m.soft_input);
    } else {
        rows.soft_u.assign(static_cast<std::size_t>(rows.ncu), m.soft_input);  // the turning pair is an input row too
    }
    fill(MAGMPC_UNICYCLE_FIRST_WORKSPACE, 2 * workspace, m.soft_workspace);
    fill(MAGMPC_UNICYCLE_FIRST_OBSTACLE(workspace), m.max_obstacles, m.soft_obstacles);
    fill(MAGMPC_UNICYCLE_FIRST_TERMINAL(workspace, m.max_obstacles), 3 * box, s.terminal.soft);
    fill(rows.ellipsoid_first, e, s.terminal.soft);
    return rows;
}

/// The cost matrices as the QP sees them: the spec's, or with rate terms (magmpc/unicycle.h) the state weights
/// with R on the input in force appended, Q' = diag(Q, R) and P' = diag(P, R), and the rate weight as R' = S.
struct QpCosts {
    Matrix Q, P, R;
};

QpCosts qp_costs(const MpcSpec& s) {
    if (s.qp_nx() == s.nx()) return {s.Q, s.P, s.R};
    auto block = [&](const Matrix& top) {
        const std::size_t n = top.size(), m = s.R.size();
        Matrix out(n + m, std::vector<double>(n + m, 0.0));
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j) out[i][j] = top[i][j];
        for (std::size_t i = 0; i < m; ++i)
            for (std::size_t j = 0; j < m; ++j) out[n + i][n + j] = s.R[i][j];
        return out;
    };
    return {block(s.Q), block(s.P), s.S};
}

/// A field of the generated settings or info struct: what the header declares, the template fills and the
/// layout measures, in the struct's order.
struct ApiField {
    bool real;
    std::string name;
    std::string doc;
    std::string value;  ///< settings: the default, as a C literal
};

std::vector<ApiField> settings_fields(const MpcSpec& s, Precision p) {
    const SolverSettings& v = s.solver;
    auto real = [&](const char* name, double x, const char* doc) { return ApiField{true, name, doc, c_literal(x, p)}; };
    auto integer = [](const char* name, long x, const char* doc) { return ApiField{false, name, doc, std::to_string(x)}; };
    if (v.method == SolverMethod::kIpm)
        return {
            real("eps_abs", v.eps_abs, "absolute tolerance on the primal and dual residuals"),
            real("eps_rel", v.eps_rel, "relative tolerance on the primal residual"),
            real("eps_mu", v.eps_mu, "tolerance on the barrier parameter (mean slack · multiplier)"),
            integer("max_iterations", v.max_iterations, "hard cap: bounds the worst-case solve time"),
            integer("warm_start", v.warm_start, "1: start from the previous solution shifted by one step"),
            integer("polish", v.polish, "1: solve the QP on the active set the iteration found, keep it if it checks"),
        };
    return {
        real("rho", v.rho, "ADMM penalty, initial value [-]"),
        real("sigma", v.sigma, "proximal term on the primal variables [-]"),
        real("alpha", v.alpha, "over-relaxation, in (0, 2) [-]"),
        real("eps_abs", v.eps_abs, "absolute tolerance on the primal and dual residuals"),
        real("eps_rel", v.eps_rel, "relative tolerance on the primal and dual residuals"),
        integer("max_iterations", v.max_iterations, "hard cap: bounds the worst-case solve time"),
        integer("check_every", v.check_every, "termination test every this many iterations"),
        integer("warm_start", v.warm_start, "1: start from the previous solution shifted by one step"),
        integer("adaptive_rho", v.adaptive_rho, "1: rescale rho from the residual ratio at each check"),
        integer("polish", v.polish, "1: refine the solution on its active set after ADMM stops"),
    };
}

std::vector<ApiField> info_fields(const MpcSpec& s, const std::string& prefix, const std::string& residual_units) {
    std::vector<ApiField> f = {
        {false, "status", "the outcome, a " + prefix + "_status", ""},
        {false, "iterations", "iterations of this solve", ""},
        {true, "primal_residual", "largest constraint residual [" + residual_units + "]", ""},
        {true, "dual_residual", "reduced-gradient ‖·‖∞ of the Lagrangian", ""},
        {true, "objective", "½ Σ x̃ᵀQx̃ + ũᵀRũ over stages 1..N (x̃_0's term excluded), plus the soft rows' penalties", ""},
    };
    if (s.solver.method == SolverMethod::kIpm) {
        f.push_back({true, "mu", "final barrier parameter (mean slack · multiplier)", ""});
    } else {
        f.push_back({true, "rho", "final ADMM penalty", ""});
    }
    f.push_back({false, "polished", "1 when the polished solution was kept", ""});
    return f;
}

/// The list a template renders: the declaration padded to one comment column, the doc, the value.
data api_context(const std::vector<ApiField>& fields, const std::string& prefix) {
    std::vector<std::string> declarations;
    std::size_t column = 0;
    for (const auto& f : fields) {
        declarations.push_back((f.real ? prefix + "_real " : std::string("int ")) + f.name + ";");
        column = std::max(column, declarations.back().size() + 1);
    }
    data list{data::type::list};
    for (std::size_t i = 0; i < fields.size(); ++i) {
        data d;
        d.set("name", fields[i].name);
        d.set("declaration", declarations[i] + std::string(column - declarations[i].size(), ' '));
        d.set("doc", fields[i].doc);
        d.set("value", fields[i].value);
        list.push_back(d);
    }
    return list;
}

std::size_t struct_bytes(const std::vector<ApiField>& fields, std::size_t r) {
    CLayout layout(r);
    for (const auto& f : fields) layout.field(f.real ? r : 4, 1);
    return layout.size();
}

std::string residual_units(const MpcSpec& s) {
    return s.unicycle() ? s.unicycle()->length_unit + ", rad, or their rates" : "the units of the bounded quantity";
}

}  // namespace

std::string fnv1a64(const std::string& text) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char c : text) {
        h ^= c;
        h *= 0x100000001b3ULL;
    }
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

Layout layout_of(const Spec& spec) {
    const MpcSpec& s = *spec.mpc();
    const StageRows rows = stage_rows(s);
    Layout l{};
    l.N = s.horizon;
    l.NX = s.qp_nx();
    l.NU = s.nu();
    l.NCU = rows.ncu;
    l.NCX = rows.ncx;
    const std::size_t r = spec.precision == Precision::kFloat32 ? 4 : 8;
    const long n = l.N, nx = l.NX, nu = l.NU, ncu = l.NCU, ncx = l.NCX;
    const long ellipsoid = std::max(1, rows.ellipsoid_count);
    using RealT = RealType;
    {
        // The generated workspace: the solver's fields, the model's, then the settings.
        CLayout layout(r);
        if (s.solver.method == SolverMethod::kIpm) {
            MAGMPC_IPM_TABLE(MAGMPC_GEN_GROUP, MAGMPC_GEN_FIELD, RealT, n, nx, nu, ncu, ncx)
        } else {
            MAGMPC_ADMM_TABLE(MAGMPC_GEN_GROUP, MAGMPC_GEN_FIELD, RealT, n, nx, nu, ncu, ncx)
        }
        if (s.linear()) {
            const long model_nx = s.nx();  // the API's bounds are in the model's states
            MAGMPC_LINEAR_TABLE(MAGMPC_GEN_FIELD, RealT, n, model_nx, nu)
        } else {
            const long obstacles = s.unicycle()->max_obstacles;
            MAGMPC_UNICYCLE_TABLE(MAGMPC_GEN_FIELD, RealT, n, obstacles)
        }
        layout.member(struct_bytes(settings_fields(s, spec.precision), r), r);
        l.workspace_bytes = layout.size();
    }
    {
        // The constants: costs, the model's data (and an lti model's dynamics and the spec's bounds), defaults.
        CLayout costs(r), model(r);
        {
            CLayout& layout = costs;
            MAGMPC_QP_COSTS_TABLE(MAGMPC_GEN_FIELD, RealT, nx, nu, ncu, ncx)
        }
        std::size_t extra = 0;
        if (const LinearModel* m = s.linear()) {
            CLayout& layout = model;
            const long model_nx = m->nx;
            MAGMPC_LINEAR_DATA_TABLE(MAGMPC_GEN_FIELD, RealT, model_nx, nu, ellipsoid)
            // the spec's bounds, and an lti model's A and B
            extra = r * static_cast<std::size_t>(2 * nu + 2 * model_nx + (m->time_varying ? 0 : model_nx * model_nx + model_nx * nu));
        } else {
            CLayout& layout = model;
            MAGMPC_UNICYCLE_DATA_TABLE(MAGMPC_GEN_FIELD, RealT, ellipsoid)
        }
        l.constant_bytes = costs.size() + model.size() + extra + struct_bytes(settings_fields(s, spec.precision), r);
    }
    const long step = ncu * nu + ncx * nx + nu + nx        // linear terms
                      + nx * nu + nu * nu + nx * nx + nu * nx  // backward pass
                      + nu * nx + nx * nx + nx * nu;         // forward rollout
    const long update = ncu * nu + ncx * nx + 6 * (ncu + ncx) + 2 * (nu + nx);
    l.flops_per_iteration = 2 * n * (step + update);
    l.flops_per_check = 2 * n * (2 * (ncu * nu + ncx * nx) + nu * nu + nx * nx + 2 * (nx * nu + nx * nx) + 2 * (ncu + ncx));
    return l;
}

namespace {

/// The M4F cost of a solve (m4f_cost.h): per iteration, and at the iteration cap — or why there is none.
nlohmann::ordered_json m4f_manifest(const MpcSpec& s, Precision p, const Layout& l) {
    const auto cost = m4f_cost(s.unicycle() && !s.unicycle()->rate, s.solver.method == SolverMethod::kIpm, p == Precision::kFloat32,
                               l.N, l.NCU + l.NCX);
    if (!cost) return {{"model", "none: the cost model covers the unicycle without rate terms, ipm_riccati, float32"}};
    return {{"model", "fitted to QEMU measurements (BENCHMARKS.md, cost model): an upper bound"},
            {"per_iteration", cost->per_iteration},
            {"setup", cost->setup},
            {"polish", cost->polish},
            {"worst_case_at_cap", cost->at_cap(s.solver.max_iterations)},
            {"max_iterations", s.solver.max_iterations}};
}

/// The context shared by every MPC template: names, sizes, costs and solver settings.
data common_context(const Spec& spec, const Layout& layout) {
    const MpcSpec& s = *spec.mpc();
    const Precision p = spec.precision;
    const SolverSettings& solver = s.solver;
    data ctx;
    ctx.set("prefix", spec.name);
    ctx.set("PREFIX", upper(spec.name));
    ctx.set("version", kVersion);
    ctx.set("spec_file", fs::path(spec.file).filename().string());
    ctx.set("spec_hash", fnv1a64(spec.text));
    ctx.set("runtime_abi", std::to_string(MAGMPC_RUNTIME_ABI));
    ctx.set("real", p == Precision::kFloat32 ? "float" : "double");
    ctx.set("real_is_float", p == Precision::kFloat32 ? "1" : "0");
    ctx.set("N", std::to_string(s.horizon));
    ctx.set("N_plus_1", std::to_string(s.horizon + 1));
    ctx.set("NX", std::to_string(layout.NX));
    ctx.set("QP_NX", std::to_string(layout.NX));
    // Rate terms: the QP's state carries the input in force, and the state rows on it start at input_rows_first.
    ctx.set("rate", s.has_rate());
    ctx.set("rate_flag", s.has_rate() ? "1" : "0");
    ctx.set("input_rows_first", std::to_string(stage_rows(s).input_first));
    ctx.set("NU", std::to_string(layout.NU));
    ctx.set("NCU", std::to_string(layout.NCU));
    ctx.set("NCX", std::to_string(layout.NCX));
    ctx.set("workspace_bytes", std::to_string(layout.workspace_bytes));
    ctx.set("constant_bytes", std::to_string(layout.constant_bytes));
    {
        std::ostringstream t;
        t << s.sample_time;
        std::string text = t.str();
        if (text.find_first_of(".e") == std::string::npos) text += ".0";  // a double constant in C
        ctx.set("sample_time", text);
    }
    ctx.set("sample_time_c", c_literal(s.sample_time, p));
    const QpCosts costs = qp_costs(s);
    ctx.set("Q", matrix_rows(costs.Q, p));
    ctx.set("P", matrix_rows(costs.P, p));
    ctx.set("R", matrix_rows(costs.R, p));
    const StageRows rows = stage_rows(s);
    const auto positive = [](double w) { return w > 0; };
    ctx.set("soft_u", literals(rows.soft_u, p));
    ctx.set("soft_x", literals(rows.soft_x, p));
    ctx.set("soft_rows", std::any_of(rows.soft_u.begin(), rows.soft_u.end(), positive) ||
                                 std::any_of(rows.soft_x.begin(), rows.soft_x.end(), positive)
                             ? "1"
                             : "0");
    const EllipsoidRows e = ellipsoid_rows(s);
    ctx.set("ellipsoid", !e.G.empty());
    ctx.set("ellipsoid_rows", std::to_string(e.G.size()));
    ctx.set("ellipsoid_first", std::to_string(rows.ellipsoid_first));
    ctx.set("ellipsoid_radius", c_literal(e.radius, p));
    ctx.set("root_p", matrix_rows(e.G.empty() ? Matrix(1, std::vector<double>(static_cast<std::size_t>(s.nx()), 0.0)) : e.G, p));
    ctx.set("settings_fields", api_context(settings_fields(s, p), spec.name));
    ctx.set("info_fields", api_context(info_fields(s, spec.name, residual_units(s)), spec.name));
    const bool ipm = solver.method == SolverMethod::kIpm;
    ctx.set("solver", ipm ? "ipm" : "admm");
    ctx.set("method_id", ipm ? "MAGMPC_METHOD_IPM" : "MAGMPC_METHOD_ADMM");
    ctx.set("admm", !ipm);
    ctx.set("solver_impl", ipm ? "magmpc/mpc_ipm_impl.h" : "magmpc/mpc_admm_impl.h");
    ctx.set("solver_fields", ipm ? "MAGMPC_IPM_FIELDS" : "MAGMPC_ADMM_FIELDS");
    ctx.set("scaling_iterations", std::to_string(solver.scaling_iterations));
    ctx.set("polish_after", std::to_string(solver.polish_after));
    ctx.set("solver_types", kainjow::mustache::partial([] { return template_text("solver_types.h.mustache"); }));
    return ctx;
}

/// A bound as a C literal: ±MAGMPC_INFINITY_BOUND's value where there is none.
std::vector<double> finite_bounds(const std::vector<double>& b) {
    std::vector<double> out;
    for (double v : b) out.push_back(std::isinf(v) ? (v > 0 ? kNoBound : -kNoBound) : v);
    return out;
}

void linear_context(const MpcSpec& s, const LinearModel& m, Precision p, data& ctx) {
    ctx.set("model_kind", m.time_varying ? "time-varying (ltv)" : "time-invariant (lti)");
    ctx.set("model_id", m.time_varying ? "MAGMPC_MODEL_LTV" : "MAGMPC_MODEL_LTI");
    ctx.set("ltv", m.time_varying);
    ctx.set("dynamics_text", m.time_varying ? "x_{k+1} = A_k x_k + B_k u_k" : "x_{k+1} = A x_k + B u_k (A, B of the spec)");
    ctx.set("lti", !m.time_varying);
    ctx.set("no_bound", "1e30");
    ctx.set("P_from_riccati", m.P_from_riccati);
    ctx.set("terminal_box", s.terminal.kind == TerminalKind::kBox);
    {
        std::ostringstream a;
        a << s.terminal.alpha;
        ctx.set("alpha_text", a.str());
    }
    if (!m.time_varying) {
        ctx.set("A", matrix_rows(m.A, p));
        ctx.set("B", matrix_rows(m.B, p));
    }
    ctx.set("NX", std::to_string(m.nx));  // the model's states (the API's); QP_NX is the QP's
    {
        std::vector<double> lo, hi;  // the box on one step: T·[lower, upper]
        for (std::size_t i = 0; i < m.rate_lo.size(); ++i) {
            lo.push_back(s.sample_time * m.rate_lo[i]);
            hi.push_back(s.sample_time * m.rate_hi[i]);
        }
        ctx.set("rate_step_lo", literals(finite_bounds(lo), p));
        ctx.set("rate_step_hi", literals(finite_bounds(hi), p));
        std::ostringstream text;
        for (std::size_t i = 0; i < s.S.size(); ++i) text << (i ? ", " : "") << s.S[i][i];
        ctx.set("rate_weight_text", text.str());
    }
    ctx.set("u_lo", literals(finite_bounds(m.u_lo), p));
    ctx.set("u_hi", literals(finite_bounds(m.u_hi), p));
    ctx.set("x_lo", literals(finite_bounds(m.x_lo), p));
    ctx.set("x_hi", literals(finite_bounds(m.x_hi), p));
    ctx.set("terminal", literals(s.terminal.kind == TerminalKind::kBox
                                     ? s.terminal.half_widths
                                     : std::vector<double>(static_cast<std::size_t>(m.nx), kNoBound),
                                 p));
}

void unicycle_context(const MpcSpec& s, const UnicycleModel& m, Precision p, data& ctx) {
    ctx.set("model_id", "MAGMPC_MODEL_UNICYCLE");
    ctx.set("length_unit", m.length_unit);
    ctx.set("max_obstacles", std::to_string(m.max_obstacles));
    ctx.set("turning", m.kappa ? "1" : "0");
    ctx.set("workspace", m.has_workspace() ? "1" : "0");
    ctx.set("terminal_box", s.terminal.kind == TerminalKind::kBox ? "1" : "0");
    ctx.set("v_min", c_literal(m.v.lo, p));
    ctx.set("v_max", c_literal(m.v.hi, p));
    ctx.set("omega_min", c_literal(m.omega.lo, p));
    ctx.set("omega_max", c_literal(m.omega.hi, p));
    ctx.set("kappa", c_literal(m.kappa.value_or(0.0), p));
    ctx.set("x_min", c_literal(m.workspace_x ? m.workspace_x->lo : 0.0, p));
    ctx.set("x_max", c_literal(m.workspace_x ? m.workspace_x->hi : 0.0, p));
    ctx.set("y_min", c_literal(m.workspace_y ? m.workspace_y->lo : 0.0, p));
    ctx.set("y_max", c_literal(m.workspace_y ? m.workspace_y->hi : 0.0, p));
    ctx.set("clearance", c_literal(m.robot_radius + m.safety_margin, p));
    ctx.set("obstacles_at_prediction", m.obstacles_at_prediction ? "1" : "0");
    ctx.set("rate_min", literals(finite_bounds({m.rate_v.lo, m.rate_omega.lo}), p));
    ctx.set("rate_max", literals(finite_bounds({m.rate_v.hi, m.rate_omega.hi}), p));
    {
        std::ostringstream weight, bounds;
        weight << s.S[0][0] << ", " << s.S[1][1];
        auto interval = [&](const char* name, const Interval& b, const char* unit) {
            if (std::isinf(b.lo) && std::isinf(b.hi)) return;
            if (!bounds.str().empty()) bounds << ", ";
            bounds << b.lo << " ≤ " << name << " ≤ " << b.hi << " " << unit;
        };
        interval("Δv/T", m.rate_v, (m.length_unit + "/s²").c_str());
        interval("Δω/T", m.rate_omega, "rad/s²");
        ctx.set("rate_weight_text", weight.str());
        ctx.set("rate_bounds_text", bounds.str().empty() ? std::string("none") : bounds.str());
    }
    ctx.set("obstacles_linearized_at", m.obstacles_at_prediction ? "prediction" : "reference");
    const std::vector<double> hw = s.terminal.kind == TerminalKind::kBox ? s.terminal.half_widths : std::vector<double>(3, 0.0);
    ctx.set("terminal", literals(hw, p));
}

const char* model_name(const MpcSpec& s) {
    if (const LinearModel* m = s.linear()) return m->time_varying ? "ltv" : "lti";
    return "unicycle";
}

}  // namespace

GeneratedFiles generate(const Spec& spec) {
    if (spec.coils()) return generate_coils(spec);
    const MpcSpec& s = *spec.mpc();
    const Precision p = spec.precision;
    const Layout layout = layout_of(spec);
    const std::string spec_file = fs::path(spec.file).filename().string();
    data ctx = common_context(spec, layout);
    if (const LinearModel* m = s.linear()) linear_context(s, *m, p, ctx);
    else unicycle_context(s, *s.unicycle(), p, ctx);
    const std::string base = s.linear() ? "linear_solver" : "unicycle_solver";

    GeneratedFiles files;
    files[spec.name + ".h"] = render(base + ".h.mustache", ctx);
    files[spec.name + ".c"] = render(base + ".c.mustache", ctx);

    nlohmann::ordered_json manifest = {
        {"generator", {{"name", "magmpc"}, {"version", kVersion}, {"runtime_abi", MAGMPC_RUNTIME_ABI}}},
        {"spec", {{"file", spec_file}, {"fnv1a64", fnv1a64(spec.text)}}},
        {"name", spec.name},
        {"precision", p == Precision::kFloat32 ? "float32" : "float64"},
        {"model", model_name(s)},
        {"method", s.solver.method == SolverMethod::kIpm ? "ipm_riccati" : "admm_riccati"},
        {"dimensions",
         {{"N", layout.N}, {"nx", layout.NX}, {"nu", layout.NU}, {"input_rows_per_stage", layout.NCU},
          {"state_rows_per_stage", layout.NCX}, {"max_obstacles", s.unicycle() ? s.unicycle()->max_obstacles : 0},
          {"terminal_ellipsoid_rows", stage_rows(s).ellipsoid_count}}},
        {"static_objects_bytes",
         {{"workspace (RAM, one per solver instance)", layout.workspace_bytes},
          {"constants (flash: costs, model data, default settings)", layout.constant_bytes}}},
        {"flops_per_iteration", layout.flops_per_iteration},
        {"flops_per_termination_check", layout.flops_per_check},
        {"m4f_instructions", m4f_manifest(s, p, layout)},
        {"files", {spec.name + ".h", spec.name + ".c"}},
    };
    if (const UnicycleModel* m = s.unicycle(); m && m->max_obstacles > 0)
        manifest["obstacles_linearized_at"] = m->obstacles_at_prediction ? "prediction" : "reference";
    if (const UnicycleModel* m = s.unicycle(); m && m->rate) {
        auto bound = [](double b) { return std::isinf(b) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(b); };
        manifest["input_rate"] = {{"weight", {s.S[0][0], s.S[1][1]}},
                                  {"v_per_s", {bound(m->rate_v.lo), bound(m->rate_v.hi)}},
                                  {"omega_per_s", {bound(m->rate_omega.lo), bound(m->rate_omega.hi)}}};
    }
    if (const LinearModel* m = s.linear(); m && m->rate) {
        auto bounds = [](const std::vector<double>& b) {
            nlohmann::ordered_json out = nlohmann::ordered_json::array();
            for (double v : b) out.push_back(std::isinf(v) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(v));
            return out;
        };
        std::vector<double> weight;
        for (std::size_t i = 0; i < s.S.size(); ++i) weight.push_back(s.S[i][i]);
        manifest["input_rate"] = {{"weight", weight}, {"lower_per_s", bounds(m->rate_lo)}, {"upper_per_s", bounds(m->rate_hi)}};
        manifest["model_nx"] = m->nx;
    }
    files[spec.name + ".json"] = manifest.dump(2) + "\n";
    return files;
}

void write_files(const GeneratedFiles& files, const std::string& dir) {
    fs::create_directories(dir);
    std::vector<std::pair<fs::path, fs::path>> staged;
    try {
        for (const auto& [name, text] : files) {
            const fs::path final_path = fs::path(dir) / name;
            const fs::path tmp = fs::path(dir) / ("." + name + ".tmp");
            std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
            out << text;
            out.close();
            if (!out) throw std::runtime_error("cannot write " + tmp.string());
            staged.emplace_back(tmp, final_path);
        }
    } catch (...) {
        for (const auto& [tmp, final_path] : staged) fs::remove(tmp);
        throw;
    }
    for (const auto& [tmp, final_path] : staged) fs::rename(tmp, final_path);
}

}  // namespace magmpc::gen
