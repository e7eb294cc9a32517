#include "api_fields.h"

#include "c_layout.h"
#include "emit_util.h"

namespace magmpc::gen {

std::vector<ApiField> settings_fields(const MpcSpec& s, Precision p) {
    const SolverSettings& v = s.solver;
    auto real = [&](const char* name, double x, const char* doc) { return ApiField{true, name, doc, c_literal(x, p)}; };
    auto integer = [](const char* name, long x, const char* doc) { return ApiField{false, name, doc, std::to_string(x)}; };
    if (v.method == SolverMethod::kIpm)
        return {
            real("eps_abs", v.eps_abs, "tolerance on the residuals, each in its row's own scale (units do not matter)"),
            real("eps_rel", v.eps_rel, "relative tolerance on the primal and dual residuals"),
            real("eps_mu", v.eps_mu, "tolerance on the barrier parameter, relative to the cost's scale"),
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
        s.solver.method == SolverMethod::kIpm
            ? ApiField{true, "primal_residual", "largest constraint residual, relative to its row's scale [-]", ""}
            : ApiField{true, "primal_residual", "largest constraint residual [" + residual_units + "]", ""},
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

std::size_t struct_bytes(const std::vector<ApiField>& fields, std::size_t r) {
    CLayout layout(r);
    for (const auto& f : fields) layout.field(f.real ? r : 4, 1);
    return layout.size();
}

std::string residual_units(const MpcSpec& s) {
    return s.unicycle() ? s.unicycle()->length_unit + ", rad, or their rates" : "the units of the bounded quantity";
}

}  // namespace magmpc::gen
