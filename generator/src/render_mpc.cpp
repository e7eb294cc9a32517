// Rendering an MPC spec: the templates' contexts (names, sizes, constants, the lowered rows and costs), the
// header and the .c rendered from them, and the manifest beside them. Nothing is written here (write.cpp).
#include "emit.h"

#include <algorithm>
#include <filesystem>
#include <kainjow/mustache.hpp>
#include <sstream>

#include "api_fields.h"
#include "c_layout.h"
#include "emit_util.h"
#include "layout.h"
#include "lower.h"
#include "manifest.h"
#include "templates.h"

namespace magmpc::gen {

namespace {

namespace fs = std::filesystem;
using kainjow::mustache::data;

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
    ctx.set("NX", std::to_string(s.nx()));        // the model's state (the API's), as every header names it
    ctx.set("QP_NX", std::to_string(layout.NX));  // the QP's: with rate terms the input in force too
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

void linear_context(const MpcSpec& s, const LinearModel& m, Precision p, data& ctx) {
    ctx.set("model_kind", m.time_varying ? "time-varying (ltv)" : "time-invariant (lti)");
    ctx.set("model_id", m.time_varying ? "MAGMPC_MODEL_LTV" : "MAGMPC_MODEL_LTI");
    ctx.set("ltv", m.time_varying);
    ctx.set("dynamics_text", m.time_varying ? "x_{k+1} = A_k x_k + B_k u_k" : "x_{k+1} = A x_k + B u_k (A, B of the spec)");
    ctx.set("lti", !m.time_varying);
    ctx.set("no_bound", MAGMPC_GEN_STRING(MAGMPC_NO_BOUND));  // as the header writes it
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
    // references, the affine term, and the sizes of the fields they need (1: a placeholder never read)
    const int N = s.horizon;
    ctx.set("tracking", m.tracking);
    ctx.set("tracking_flag", m.tracking ? "1" : "0");
    ctx.set("runtime_weights", m.runtime_weights);
    ctx.set("runtime_weights_flag", m.runtime_weights ? "1" : "0");
    ctx.set("affine_flag", m.affine ? "1" : "0");
    ctx.set("affine_lti", m.affine && !m.time_varying);
    ctx.set("affine_ltv", m.affine && m.time_varying);
    if (m.affine && !m.time_varying) ctx.set("affine_c", literals(m.c, p));
    ctx.set("linear_cost_flag", m.tracking || m.affine ? "1" : "0");
    ctx.set("NQ", std::to_string(m.tracking || m.affine ? N : 1));
    ctx.set("NT", std::to_string(m.tracking ? N + 1 : 1));
    ctx.set("NA", std::to_string(m.affine ? N : 1));
    // the cross terms (magmpc/qp/cross.h)
    ctx.set("cross", m.cross());
    ctx.set("cross_flag", m.cross() ? "1" : "0");
    ctx.set("NE", std::to_string(m.cross() ? N * stage_rows(s).ncu * s.qp_nx() : 1));  // qp.E, flat (MAGMPC_QP_E)
    ctx.set("NS", std::to_string(m.cross() ? s.qp_nx() : 1));
    if (m.cross())
        ctx.set("S", matrix_rows(m.S.empty() ? Matrix(static_cast<std::size_t>(s.qp_nx()), std::vector<double>(static_cast<std::size_t>(m.nu), 0.0)) : m.S, p));
    // the row groups: per row its coefficients, bounds, stages and place (magmpc/linear.h)
    const StageRows rows = stage_rows(s);
    const auto nxs = static_cast<std::size_t>(m.nx), nus = static_cast<std::size_t>(m.nu);
    Matrix row_c, row_d;
    std::vector<double> row_lo, row_hi;
    std::vector<std::string> first_stage, last_stage, slot, is_state;
    data groups{data::type::list};
    int first = 0;
    for (std::size_t g = 0; g < m.groups.size(); ++g) {
        const RowGroup& group = m.groups[g];
        const int count = static_cast<int>(group.coefficients.size());
        for (int i = 0; i < count; ++i) {
            const auto& coefficients = group.coefficients[static_cast<std::size_t>(i)];
            row_c.push_back(group.on_state || group.coupled ? coefficients : std::vector<double>(nxs, 0.0));
            row_d.push_back(group.coupled    ? group.input_coefficients[static_cast<std::size_t>(i)]
                            : group.on_state ? std::vector<double>(nus, 0.0)
                                             : coefficients);
            row_lo.push_back(group.lo[static_cast<std::size_t>(i)]);
            row_hi.push_back(group.hi[static_cast<std::size_t>(i)]);
            first_stage.push_back(std::to_string(group.first_stage));
            last_stage.push_back(std::to_string(group.last_stage));
            slot.push_back(std::to_string(rows.group_slot[static_cast<std::size_t>(first + i)]));
            is_state.push_back(group.on_state ? "1" : "0");
        }
        data d;
        d.set("name", group.name);
        d.set("NAME", upper(group.name));
        d.set("index", std::to_string(g));
        d.set("first", std::to_string(first));
        d.set("last_row", std::to_string(first + count - 1));
        d.set("count", std::to_string(count));
        d.set("kind_text", group.coupled ? "C x_k + D u_k" : group.on_state ? "C x_k" : "D u_k");
        d.set("stages_text", group.first_stage == group.last_stage
                                 ? "stage " + std::to_string(group.first_stage)
                                 : "stages " + std::to_string(group.first_stage) + ".." + std::to_string(group.last_stage));
        d.set("soft", group.soft > 0);
        d.set("last", g + 1 == m.groups.size());
        groups.push_back(d);
        first += count;
    }
    if (m.groups.empty()) {  // one placeholder row, never read (MAGMPC_LINEAR_ROWS_X = _U = 0)
        row_c.assign(1, std::vector<double>(nxs, 0.0));
        row_d.assign(1, std::vector<double>(nus, 0.0));
        row_lo = {0.0};
        row_hi = {0.0};
        first_stage = last_stage = slot = is_state = {"0"};
    }
    const auto ints = [](const std::vector<std::string>& v) { return join(v); };
    ctx.set("groups", groups);
    ctx.set("has_groups", !m.groups.empty());
    ctx.set("groups_count", std::to_string(m.groups.size()));
    ctx.set("rows_x", std::to_string(m.rows_x()));
    ctx.set("rows_u", std::to_string(m.rows_u()));
    ctx.set("rows_xu", std::to_string(m.rows_xu()));
    ctx.set("coupled_first", std::to_string(rows.coupled_first));
    ctx.set("NR", std::to_string(std::max(1, first)));
    ctx.set("row_c", matrix_rows(row_c, p));
    ctx.set("row_d", matrix_rows(row_d, p));
    ctx.set("row_lo", literals(finite_bounds(row_lo), p));
    ctx.set("row_hi", literals(finite_bounds(row_hi), p));
    ctx.set("row_first_stage", ints(first_stage));
    ctx.set("row_last_stage", ints(last_stage));
    ctx.set("row_slot", ints(slot));
    ctx.set("row_is_state", ints(is_state));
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

}  // namespace

GeneratedFiles generate(const Spec& spec) {
    if (spec.coils()) return generate_coils(spec);
    const MpcSpec& s = *spec.mpc();
    const Precision p = spec.precision;
    const Layout layout = layout_of(spec);
    data ctx = common_context(spec, layout);
    if (const LinearModel* m = s.linear()) linear_context(s, *m, p, ctx);
    else unicycle_context(s, *s.unicycle(), p, ctx);
    const std::string base = s.linear() ? "linear_solver" : "unicycle_solver";

    GeneratedFiles files;
    files[spec.name + ".h"] = render(base + ".h.mustache", ctx);
    files[spec.name + ".c"] = render(base + ".c.mustache", ctx);

    files[spec.name + ".json"] = mpc_manifest(spec, layout).dump(2) + "\n";
    return files;
}

}  // namespace magmpc::gen
