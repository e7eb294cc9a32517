#include "manifest.h"

#include <cmath>
#include <filesystem>

#include "emit.h"
#include "emit_util.h"
#include "lower.h"
#include "m4f_cost.h"

namespace magmpc::gen {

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

const char* model_name(const MpcSpec& s) {
    if (const LinearModel* m = s.linear()) return m->time_varying ? "ltv" : "lti";
    return "unicycle";
}

}  // namespace

nlohmann::ordered_json mpc_manifest(const Spec& spec, const Layout& layout) {
    const MpcSpec& s = *spec.mpc();
    const Precision p = spec.precision;
    const CostEstimate cost = cost_estimate_of(layout);
    const std::string spec_file = std::filesystem::path(spec.file).filename().string();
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
        {"flops_per_iteration", cost.flops_per_iteration},
        {"flops_per_termination_check", cost.flops_per_check},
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
    return manifest;
}

}  // namespace magmpc::gen
