#include "layout.h"

#include <algorithm>

#include "api_fields.h"
#include "c_layout.h"
#include "lower.h"

namespace magmpc::gen {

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
    const LinearModel* lm = s.linear();
    // the stages that carry linear cost terms, references and an affine term (1: a placeholder never read)
    const long nq = lm && (lm->tracking || lm->affine) ? n : 1;
    const long nt = lm && lm->tracking ? n + 1 : 1, na = lm && lm->affine ? n : 1;
    const long nr = lm ? std::max(1, lm->rows_x() + lm->rows_u() + lm->rows_xu()) : 1;
    // the cross terms' extents (magmpc/qp/cross.h): E per stage and S, or 1 (a placeholder never read)
    const long ne = lm && lm->cross() ? n * ncu * nx : 1, ns = lm && lm->cross() ? nx : 1;
    using RealT = RealType;
    // The costs struct (flash, or with run-time weights a member of the workspace too).
    CLayout costs(r);
    {
        CLayout& layout = costs;
        MAGMPC_QP_COSTS_TABLE(MAGMPC_GEN_FIELD, RealT, nx, nu, ncu, ncx, ns)
    }
    {
        // The generated workspace: the solver's fields, the model's, then the settings.
        CLayout layout(r);
        if (s.solver.method == SolverMethod::kIpm) {
            MAGMPC_IPM_TABLE(MAGMPC_GEN_GROUP, MAGMPC_GEN_FIELD, RealT, n, nx, nu, ncu, ncx, nq, ne)
        } else {
            MAGMPC_ADMM_TABLE(MAGMPC_GEN_GROUP, MAGMPC_GEN_FIELD, RealT, n, nx, nu, ncu, ncx, nq, ne)
        }
        if (s.linear()) {
            const long model_nx = s.nx();  // the API's bounds are in the model's states
            MAGMPC_LINEAR_TABLE(MAGMPC_GEN_FIELD, RealT, n, model_nx, nu, nt, na, nr)
        } else {
            const long obstacles = s.unicycle()->max_obstacles;
            MAGMPC_UNICYCLE_TABLE(MAGMPC_GEN_FIELD, RealT, n, obstacles)
        }
        if (lm && lm->runtime_weights) layout.member(costs.size(), costs.align());
        layout.member(struct_bytes(settings_fields(s, spec.precision), r), r);
        l.workspace_bytes = layout.size();
    }
    {
        // The constants: costs, the model's data (and an lti model's dynamics and the spec's bounds), defaults.
        CLayout model(r);
        std::size_t extra = 0;
        if (const LinearModel* m = s.linear()) {
            CLayout& layout = model;
            const long model_nx = m->nx;
            MAGMPC_LINEAR_DATA_TABLE(MAGMPC_GEN_FIELD, RealT, model_nx, nu, ellipsoid, nr)
            // the spec's bounds, an lti model's A and B (and c), and the groups' tables (first row, count)
            extra = r * static_cast<std::size_t>(2 * nu + 2 * model_nx + (m->time_varying ? 0 : model_nx * model_nx + model_nx * nu) +
                                                 (m->affine && !m->time_varying ? model_nx : 0)) +
                    (m->groups.empty() ? 0 : 2 * sizeof(int) * m->groups.size());
        } else {
            CLayout& layout = model;
            MAGMPC_UNICYCLE_DATA_TABLE(MAGMPC_GEN_FIELD, RealT, ellipsoid)
        }
        l.constant_bytes = costs.size() + model.size() + extra + struct_bytes(settings_fields(s, spec.precision), r);
    }
    return l;
}

void check_budgets(const Spec& spec) {
    const MpcSpec* s = spec.mpc();
    if (!s || !s->workspace_budget) return;
    const WorkspaceBudget& b = *s->workspace_budget;
    const Layout layout = layout_of(spec);
    if (layout.workspace_bytes > static_cast<std::size_t>(b.bytes))
        throw SpecError(spec.file, b.line, b.column,
                        "the workspace needs " + std::to_string(layout.workspace_bytes) + " bytes, more than 'solver.max_workspace_bytes' " +
                            std::to_string(b.bytes) + " (a shorter horizon, fewer states or rows, or float32 needs less)");
}

CostEstimate cost_estimate_of(const Layout& l) {
    const long n = l.N, nx = l.NX, nu = l.NU, ncu = l.NCU, ncx = l.NCX;
    CostEstimate c{};
    const long step = ncu * nu + ncx * nx + nu + nx        // linear terms
                      + nx * nu + nu * nu + nx * nx + nu * nx  // backward pass
                      + nu * nx + nx * nx + nx * nu;         // forward rollout
    const long update = ncu * nu + ncx * nx + 6 * (ncu + ncx) + 2 * (nu + nx);
    c.flops_per_iteration = 2 * n * (step + update);
    c.flops_per_check = 2 * n * (2 * (ncu * nu + ncx * nx) + nu * nu + nx * nx + 2 * (nx * nu + nx * nx) + 2 * (ncu + ncx));
    return c;
}

}  // namespace magmpc::gen
