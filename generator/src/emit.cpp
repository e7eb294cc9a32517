#include "emit.h"

#include <algorithm>

#include <kainjow/mustache.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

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

EllipsoidRows ellipsoid_rows(const Spec& s) {
    EllipsoidRows e;
    if (s.terminal != TerminalSet::kEllipsoid) return e;
    const auto n = static_cast<Eigen::Index>(s.nx);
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
    e.radius = std::sqrt(s.terminal_alpha) / scale;
    return e;
}

int ellipsoid_count(const Spec& s) { return static_cast<int>(ellipsoid_rows(s).G.size()); }

int ncx_raw(const Spec& s) {
    if (s.is_linear()) return s.nx + ellipsoid_count(s);
    return 2 * (s.has_workspace() ? 1 : 0) + s.max_obstacles + 3 * (s.terminal == TerminalSet::kBox ? 1 : 0) +
           ellipsoid_count(s);
}

/// Per-row exact-penalty weights in the runtime's row order (see magmpc/unicycle.h).
std::vector<double> soft_u(const Spec& s) {
    std::vector<double> w(static_cast<std::size_t>(s.nu), s.soft_input);
    // The turning rows are part of the input group.
    if (s.kappa) w.insert(w.end(), 2, s.soft_input);
    return w;
}

std::vector<double> soft_x(const Spec& s) {
    std::vector<double> w;
    if (s.is_linear()) {
        w.assign(static_cast<std::size_t>(s.nx), s.soft_state);
        w.insert(w.end(), static_cast<std::size_t>(ellipsoid_count(s)), s.soft_terminal);
        return w;
    }
    if (s.has_workspace()) w.insert(w.end(), 2, s.soft_workspace);
    w.insert(w.end(), static_cast<std::size_t>(s.max_obstacles), s.soft_obstacles);
    if (s.terminal == TerminalSet::kBox) w.insert(w.end(), 3, s.soft_terminal);
    w.insert(w.end(), static_cast<std::size_t>(ellipsoid_count(s)), s.soft_terminal);
    if (w.empty()) w.push_back(0.0);  // the one inert row of a stage without state constraints
    return w;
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

Layout layout_of(const Spec& s) {
    Layout l{};
    l.N = s.horizon;
    l.NX = s.nx;
    l.NU = s.nu;
    l.NCU = s.is_linear() ? s.nu : 2 + (s.kappa ? 2 : 0);
    l.NCX = std::max(1, ncx_raw(s));
    const std::size_t r = s.precision == Precision::kFloat32 ? 4 : 8;
    const auto N = static_cast<std::size_t>(l.N), NX = static_cast<std::size_t>(l.NX), NU = static_cast<std::size_t>(l.NU);
    const auto NCU = static_cast<std::size_t>(l.NCU), NCX = static_cast<std::size_t>(l.NCX);
    // MAGMPC_ADMM_FIELDS, then the model's fields, then the settings struct (runtime headers' order).
    StructLayout ws;
    ws.add(r, r, N * NX * NX + N * NX * NU + NX + N * NCU * NU + 2 * N * NCU + N * NCX * NX + 2 * N * NCX);
    ws.add(r, r, N * NU + N * NX + 2 * N * NCU + 2 * N * NCX + N * NU + N * NX + N * NCU + N * NCX);
    ws.add(r, r, N * NX * NX + N * NU * NX + N * NU * NU + N * NX + N * NU + N * NCU + N * NCX + NX + NU);  // .. scale_u
    ws.add(r, r, N * NU + N * NX + N * NCU + N * NCX + 2 * N * NCU + 2 * N * NCX + 1);  // polish copies, rho
    ws.add(4, 4);  // warm
    if (s.is_linear()) {
        ws.add(r, r, 2 * N * NU + 2 * N * NX);  // MAGMPC_LINEAR_FIELDS: bounds
        ws.add(4, 4, 2);
    } else {
        ws.add(r, r, (N + 1) * 3 + N * 2 + 3 * static_cast<std::size_t>(std::max(1, s.max_obstacles)));
        ws.add(4, 4, 3);
    }
    StructLayout settings;
    settings.add(r, r, 5);
    settings.add(4, 4, 5);
    ws.add(settings.size(), settings.align());
    l.workspace_bytes = ws.size();
    const std::size_t costs = r * (2 * NX * NX + NU * NU + NCU + NCX + 1);
    const std::size_t E = static_cast<std::size_t>(std::max(1, ellipsoid_count(s)));
    const std::size_t model = s.is_linear()
                                  ? r * (NX + E * NX) + r * (2 * NU + 2 * NX) +
                                        (s.model == ModelType::kLti ? r * (NX * NX + NX * NU) : 0)
                                  : r * (12 + 3 + E * 3);
    l.constant_bytes = costs + model + settings.size();
    const long n = l.N, nx = l.NX, nu = l.NU, ncu = l.NCU, ncx = l.NCX;
    const long step = ncu * nu + ncx * nx + nu + nx        // linear terms
                      + nx * nu + nu * nu + nx * nx + nu * nx  // backward pass
                      + nu * nx + nx * nx + nx * nu;         // forward rollout
    const long update = ncu * nu + ncx * nx + 6 * (ncu + ncx) + 2 * (nu + nx);
    l.flops_per_iteration = 2 * n * (step + update);
    l.flops_per_check = 2 * n * (2 * (ncu * nu + ncx * nx) + nu * nu + nx * nx + 2 * (nx * nu + nx * nx) + 2 * (ncu + ncx));
    return l;
}

namespace {

/// The context shared by every MPC template: names, sizes, costs and solver settings.
data common_context(const Spec& s, const Layout& layout) {
    const Precision p = s.precision;
    data ctx;
    ctx.set("prefix", s.name);
    ctx.set("PREFIX", upper(s.name));
    ctx.set("version", kVersion);
    ctx.set("spec_file", fs::path(s.file).filename().string());
    ctx.set("spec_hash", fnv1a64(s.text));
    ctx.set("runtime_abi", std::to_string(kRuntimeAbi));
    ctx.set("real", p == Precision::kFloat32 ? "float" : "double");
    ctx.set("real_is_float", p == Precision::kFloat32 ? "1" : "0");
    ctx.set("N", std::to_string(s.horizon));
    ctx.set("N_plus_1", std::to_string(s.horizon + 1));
    ctx.set("NX", std::to_string(layout.NX));
    ctx.set("NU", std::to_string(layout.NU));
    ctx.set("NCU", std::to_string(layout.NCU));
    ctx.set("NCX", std::to_string(layout.NCX));
    {
        std::ostringstream t;
        t << s.sample_time;
        std::string text = t.str();
        if (text.find_first_of(".e") == std::string::npos) text += ".0";  // a double constant in C
        ctx.set("sample_time", text);
    }
    ctx.set("sample_time_c", c_literal(s.sample_time, p));
    ctx.set("Q", matrix_rows(s.Q, p));
    ctx.set("P", matrix_rows(s.P, p));
    ctx.set("R", matrix_rows(s.R, p));
    const std::vector<double> su = soft_u(s), sx = soft_x(s);
    const auto positive = [](double w) { return w > 0; };
    ctx.set("soft_u", literals(su, p));
    ctx.set("soft_x", literals(sx, p));
    ctx.set("soft_rows", std::any_of(su.begin(), su.end(), positive) || std::any_of(sx.begin(), sx.end(), positive) ? "1" : "0");
    const EllipsoidRows e = ellipsoid_rows(s);
    ctx.set("ellipsoid", !e.G.empty());
    ctx.set("ellipsoid_rows", std::to_string(e.G.size()));
    ctx.set("ellipsoid_radius", c_literal(e.radius, p));
    ctx.set("root_p", matrix_rows(e.G.empty() ? Matrix(1, std::vector<double>(static_cast<std::size_t>(s.nx), 0.0)) : e.G, p));
    ctx.set("rho", c_literal(s.rho, p));
    ctx.set("sigma", c_literal(s.sigma, p));
    ctx.set("alpha", c_literal(s.alpha, p));
    ctx.set("eps_abs", c_literal(s.eps_abs, p));
    ctx.set("eps_rel", c_literal(s.eps_rel, p));
    ctx.set("max_iterations", std::to_string(s.max_iterations));
    ctx.set("check_every", std::to_string(s.check_every));
    ctx.set("scaling_iterations", std::to_string(s.scaling_iterations));
    ctx.set("polish_after", std::to_string(s.polish_after));
    ctx.set("warm_start", s.warm_start ? "1" : "0");
    ctx.set("adaptive_rho", s.adaptive_rho ? "1" : "0");
    ctx.set("polish", s.polish ? "1" : "0");
    ctx.set("solver_types", kainjow::mustache::partial([] { return template_text("solver_types.h.mustache"); }));
    return ctx;
}

/// A bound as a C literal: ±MAGMPC_INFINITY_BOUND's value where there is none.
std::vector<double> finite_bounds(const std::vector<double>& b) {
    std::vector<double> out;
    for (double v : b) out.push_back(std::isinf(v) ? (v > 0 ? kNoBound : -kNoBound) : v);
    return out;
}

void linear_context(const Spec& s, data& ctx) {
    const Precision p = s.precision;
    ctx.set("model_kind", s.model == ModelType::kLtv ? "time-varying (ltv)" : "time-invariant (lti)");
    ctx.set("ltv", s.model == ModelType::kLtv);
    ctx.set("dynamics_text", s.model == ModelType::kLtv ? "x_{k+1} = A_k x_k + B_k u_k" : "x_{k+1} = A x_k + B u_k (A, B of the spec)");
    ctx.set("lti", s.model == ModelType::kLti);
    ctx.set("residual_units", "the units of the bounded quantity");
    ctx.set("no_bound", "1e30");
    ctx.set("P_from_riccati", s.P_from_riccati);
    ctx.set("terminal_box", s.terminal == TerminalSet::kBox);
    {
        std::ostringstream a;
        a << s.terminal_alpha;
        ctx.set("alpha_text", a.str());
    }
    if (s.model == ModelType::kLti) {
        ctx.set("A", matrix_rows(s.A, p));
        ctx.set("B", matrix_rows(s.B, p));
    }
    ctx.set("u_lo", literals(finite_bounds(s.u_lo), p));
    ctx.set("u_hi", literals(finite_bounds(s.u_hi), p));
    ctx.set("x_lo", literals(finite_bounds(s.x_lo), p));
    ctx.set("x_hi", literals(finite_bounds(s.x_hi), p));
    ctx.set("terminal", literals(s.terminal == TerminalSet::kBox ? s.terminal_half_widths
                                                                 : std::vector<double>(static_cast<std::size_t>(s.nx), kNoBound),
                                 p));
}

void unicycle_context(const Spec& s, data& ctx) {
    const Precision p = s.precision;
    ctx.set("length_unit", s.length_unit);
    ctx.set("residual_units", s.length_unit + ", rad, or their rates");
    ctx.set("max_obstacles", std::to_string(s.max_obstacles));
    ctx.set("turning", s.kappa ? "1" : "0");
    ctx.set("workspace", s.has_workspace() ? "1" : "0");
    ctx.set("terminal_box", s.terminal == TerminalSet::kBox ? "1" : "0");
    ctx.set("ellipsoid_first", std::to_string(2 * (s.has_workspace() ? 1 : 0) + s.max_obstacles +
                                              3 * (s.terminal == TerminalSet::kBox ? 1 : 0)));
    ctx.set("v_min", c_literal(s.v.lo, p));
    ctx.set("v_max", c_literal(s.v.hi, p));
    ctx.set("omega_min", c_literal(s.omega.lo, p));
    ctx.set("omega_max", c_literal(s.omega.hi, p));
    ctx.set("kappa", c_literal(s.kappa.value_or(0.0), p));
    ctx.set("x_min", c_literal(s.workspace_x ? s.workspace_x->lo : 0.0, p));
    ctx.set("x_max", c_literal(s.workspace_x ? s.workspace_x->hi : 0.0, p));
    ctx.set("y_min", c_literal(s.workspace_y ? s.workspace_y->lo : 0.0, p));
    ctx.set("y_max", c_literal(s.workspace_y ? s.workspace_y->hi : 0.0, p));
    ctx.set("clearance", c_literal(s.robot_radius + s.safety_margin, p));
    const std::vector<double> hw = s.terminal == TerminalSet::kBox ? s.terminal_half_widths : std::vector<double>(3, 0.0);
    ctx.set("terminal", literals(hw, p));
}

const char* model_name(ModelType m) {
    switch (m) {
        case ModelType::kLtv: return "ltv";
        case ModelType::kLti: return "lti";
        default: return "unicycle";
    }
}

}  // namespace

GeneratedFiles generate(const Spec& s) {
    if (s.kind == SpecKind::kCoils) return generate_coils(s);
    const Precision p = s.precision;
    const Layout layout = layout_of(s);
    const std::string spec_file = fs::path(s.file).filename().string();
    data ctx = common_context(s, layout);
    if (s.is_linear()) linear_context(s, ctx);
    else unicycle_context(s, ctx);
    const std::string base = s.is_linear() ? "linear_solver" : "unicycle_solver";

    GeneratedFiles files;
    files[s.name + ".h"] = render(base + ".h.mustache", ctx);
    files[s.name + ".c"] = render(base + ".c.mustache", ctx);

    nlohmann::ordered_json manifest = {
        {"generator", {{"name", "magmpc"}, {"version", kVersion}, {"runtime_abi", kRuntimeAbi}}},
        {"spec", {{"file", spec_file}, {"fnv1a64", fnv1a64(s.text)}}},
        {"name", s.name},
        {"precision", p == Precision::kFloat32 ? "float32" : "float64"},
        {"model", model_name(s.model)},
        {"method", s.method},
        {"dimensions",
         {{"N", layout.N}, {"nx", layout.NX}, {"nu", layout.NU}, {"input_rows_per_stage", layout.NCU},
          {"state_rows_per_stage", layout.NCX}, {"max_obstacles", s.max_obstacles},
          {"terminal_ellipsoid_rows", ellipsoid_count(s)}}},
        {"static_objects_bytes",
         {{"workspace (RAM, one per solver instance)", layout.workspace_bytes},
          {"constants (flash: costs, model data, default settings)", layout.constant_bytes}}},
        {"flops_per_iteration", layout.flops_per_iteration},
        {"flops_per_termination_check", layout.flops_per_check},
        {"files", {s.name + ".h", s.name + ".c"}},
    };
    files[s.name + ".json"] = manifest.dump(2) + "\n";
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
