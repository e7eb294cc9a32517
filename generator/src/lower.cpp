#include "lower.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "magmpc/linear.h"
#include "magmpc/unicycle.h"

namespace magmpc::gen {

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

StageRows stage_rows(const MpcSpec& s) {
    StageRows rows;
    const int e = static_cast<int>(ellipsoid_rows(s).G.size());
    rows.ellipsoid_count = e;
    if (const LinearModel* m = s.linear()) {
        const int rate = m->rate ? 1 : 0, nrx = m->rows_x(), nru = m->rows_u(), nrc = m->rows_xu();
        rows.ncu = MAGMPC_LINEAR_NCU(m->nu, nru, nrc, rate);
        rows.coupled_first = MAGMPC_LINEAR_FIRST_COUPLED(m->nu, nru, rate);
        rows.ncx = MAGMPC_LINEAR_NCX(m->nx, e, m->nu, nrx, nru, rate);
        rows.ellipsoid_first = MAGMPC_LINEAR_FIRST_ELLIPSOID(m->nx);
        rows.soft_x.assign(static_cast<std::size_t>(rows.ncx), m->soft_state);
        std::fill(rows.soft_x.begin() + rows.ellipsoid_first, rows.soft_x.begin() + rows.ellipsoid_first + e, s.terminal.soft);
        rows.soft_u.assign(static_cast<std::size_t>(rows.ncu), rate ? 0.0 : m->soft_input);  // the rate box is hard
        rows.input_first = MAGMPC_LINEAR_FIRST_INPUT(m->nx, e, nrx, nru, rate);
        if (rate)  // the input bounds are the state rows on the input in force, last
            std::fill(rows.soft_x.begin() + rows.input_first, rows.soft_x.end(), m->soft_input);
        // the groups' rows: state groups after the ellipsoid, input groups after the unit input rows (or, with
        // rate terms, after the state groups, on the input in force), the coupled groups' last among the input rows
        int next_x = MAGMPC_LINEAR_FIRST_GROUP_X(m->nx, e), next_tail = next_x + nrx, next_u = m->nu, next_c = rows.coupled_first;
        for (const auto& g : m->groups)
            for (std::size_t i = 0; i < g.coefficients.size(); ++i) {
                int slot;
                if (g.coupled) slot = next_c++;
                else if (g.on_state) slot = rows.ncu + next_x++;
                else if (rate) slot = rows.ncu + next_tail++;
                else slot = next_u++;
                rows.group_slot.push_back(slot);
                if (slot < rows.ncu) rows.soft_u[static_cast<std::size_t>(slot)] = g.soft;
                else rows.soft_x[static_cast<std::size_t>(slot - rows.ncu)] = g.soft;
            }
        return rows;
    }
    const UnicycleModel& m = *s.unicycle();
    const int turning = m.kappa ? 1 : 0, workspace = m.has_workspace() ? 1 : 0, rate = m.rate ? 1 : 0;
    const int box = s.terminal.kind == TerminalKind::kBox ? 1 : 0;
    rows.ncu = MAGMPC_UNICYCLE_NCU(turning, rate);
    rows.coupled_first = rows.ncu;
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

std::vector<double> finite_bounds(const std::vector<double>& b) {
    std::vector<double> out;
    for (double v : b) out.push_back(std::isinf(v) ? (v > 0 ? kNoBound : -kNoBound) : v);
    return out;
}

}  // namespace magmpc::gen
