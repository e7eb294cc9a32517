#include "linear_qp_model.h"

#include <cmath>

#include "ellipsoid_reference.h"

namespace magmpc::crosscheck {

namespace {

constexpr double kInf = reference::kInfinity;

Eigen::MatrixXd eigen(const Matrix& m) {
    Eigen::MatrixXd e(static_cast<Eigen::Index>(m.size()), static_cast<Eigen::Index>(m.empty() ? 0 : m[0].size()));
    for (Eigen::Index i = 0; i < e.rows(); ++i)
        for (Eigen::Index j = 0; j < e.cols(); ++j) e(i, j) = m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    return e;
}

double bound(double v) { return std::isinf(v) ? (v > 0 ? kInf : -kInf) : v; }

}  // namespace

Eigen::VectorXd input_in_force(const ProblemSpec& s, const LinearInstance& in) {
    Eigen::VectorXd u = in.u_prev ? *in.u_prev : Eigen::VectorXd::Zero(s.nu);
    for (int i = 0; i < s.nu; ++i) {
        const auto I = static_cast<std::size_t>(i);
        const double lo = in.bounds ? in.bounds->u_lo[0][I] : s.u_lo[I];
        const double hi = in.bounds ? in.bounds->u_hi[0][I] : s.u_hi[I];
        u[i] = std::min(std::max(u[i], lo), hi);
    }
    return u;
}

LinearQp build_linear_qp(const ProblemSpec& s, const LinearInstance& in) {
    LinearQp h;
    const int N = s.horizon, nx = s.nx, nu = s.nu;
    h.N = N;
    h.nx = nx;
    h.nu = nu;
    const int nz = N * (nu + nx);
    auto u_index = [&](int k, int i) { return nu * k + i; };
    auto x_index = [&](int k, int i) { return N * nu + nx * (k - 1) + i; };  // x_k, k = 1..N
    h.terminal_index = x_index(N, 0);

    for (int k = 0; k < N; ++k) {
        const auto K = static_cast<std::size_t>(k);
        for (int i = 0; i < nu; ++i) {
            const auto I = static_cast<std::size_t>(i);
            const double lo = in.bounds ? in.bounds->u_lo[K][I] : s.u_lo[I];
            const double hi = in.bounds ? in.bounds->u_hi[K][I] : s.u_hi[I];
            if (!std::isinf(lo) || !std::isinf(hi)) h.rows.push_back({u_index(k, i), bound(lo), bound(hi), s.soft_input});
        }
        for (int i = 0; i < nx; ++i) {
            const auto I = static_cast<std::size_t>(i);
            double lo = in.bounds ? in.bounds->x_lo[K][I] : s.x_lo[I];
            double hi = in.bounds ? in.bounds->x_hi[K][I] : s.x_hi[I];
            if (k == N - 1 && s.terminal == TerminalSet::kBox) {
                // The generated solver intersects the terminal box with the last stage's row; so does this.
                lo = std::max(lo, -s.terminal_half_widths[I]);
                hi = std::min(hi, s.terminal_half_widths[I]);
            }
            if (!std::isinf(lo) || !std::isinf(hi)) h.rows.push_back({x_index(k + 1, i), bound(lo), bound(hi), s.soft_state});
        }
    }

    // Rate terms: hard rows on each step, T·lower ≤ u_k − u_{k−1} ≤ T·upper, u_{−1} the input in force.
    const Eigen::VectorXd u_prev = s.rate ? input_in_force(s, in) : Eigen::VectorXd::Zero(nu);
    if (s.rate)
        for (int k = 0; k < N; ++k)
            for (int i = 0; i < nu; ++i) {
                const auto I = static_cast<std::size_t>(i);
                const double lo = s.sample_time * s.rate_lo[I], hi = s.sample_time * s.rate_hi[I];
                if (std::isinf(lo) && std::isinf(hi)) continue;
                const double shift = k == 0 ? u_prev[i] : 0.0;
                h.rate_rows.push_back({u_index(k, i), k == 0 ? -1 : u_index(k - 1, i), bound(lo + shift), bound(hi + shift)});
            }

    // The groups' rows on the stages each names (C on x_k, k = 1..N; D on u_k, k = 0..N−1; C x_k + D u_k,
    // k = 0..N−1, x_0 given: its part moves the bounds).
    for (const auto& g : s.groups)
        for (int k = g.on_state ? 1 : 0; k <= (g.on_state ? N : N - 1); ++k) {
            if (k < g.first || k > g.last) continue;
            for (std::size_t i = 0; i < g.coefficients.size(); ++i) {
                double offset = 0.0;
                std::vector<std::pair<int, double>> terms;
                for (std::size_t j = 0; j < g.coefficients[i].size(); ++j) {
                    const double a = g.coefficients[i][j];
                    const int J = static_cast<int>(j);
                    if (a == 0) continue;
                    if (!g.on_state && !g.coupled) terms.emplace_back(u_index(k, J), a);
                    else if (k > 0) terms.emplace_back(x_index(k, J), a);
                    else offset += a * in.x0[J];
                }
                if (g.coupled)
                    for (std::size_t j = 0; j < g.input_coefficients[i].size(); ++j)
                        if (g.input_coefficients[i][j] != 0) terms.emplace_back(u_index(k, static_cast<int>(j)), g.input_coefficients[i][j]);
                const double row_lo = std::isinf(g.lo[i]) ? g.lo[i] : g.lo[i] - offset;
                const double row_hi = std::isinf(g.hi[i]) ? g.hi[i] : g.hi[i] - offset;
                h.general_rows.push_back({terms, bound(row_lo), bound(row_hi), g.soft});
            }
        }

    int num_soft = 0;
    for (const auto& r : h.rows) num_soft += r.weight > 0 ? 1 : 0;
    for (const auto& r : h.general_rows) num_soft += r.weight > 0 ? 1 : 0;
    const int n = nz + num_soft;
    std::vector<Eigen::Triplet<double>> tA;
    std::vector<double> lo, hi;
    int row = 0;
    for (int k = 0; k < N; ++k) {
        // x_{k+1} − A_k x_k − B_k u_k = 0 (A_0 x_0 on the right-hand side for k = 0).
        const Eigen::MatrixXd& A = in.A[static_cast<std::size_t>(k)];
        const Eigen::MatrixXd& B = in.B[static_cast<std::size_t>(k)];
        Eigen::VectorXd rhs = k == 0 ? Eigen::VectorXd(A * in.x0) : Eigen::VectorXd::Zero(nx);
        if (!in.c.empty()) rhs += in.c[static_cast<std::size_t>(k)];
        for (int i = 0; i < nx; ++i) {
            tA.emplace_back(row + i, x_index(k + 1, i), 1.0);
            for (int j = 0; j < nu; ++j) tA.emplace_back(row + i, u_index(k, j), -B(i, j));
            if (k > 0)
                for (int j = 0; j < nx; ++j) tA.emplace_back(row + i, x_index(k, j), -A(i, j));
            lo.push_back(rhs[i]);
            hi.push_back(rhs[i]);
        }
        row += nx;
    }
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
    int slack = nz;
    // A row lo ≤ Σ a_j z_j ≤ hi; soft (w > 0): w·dist(c z, [lo, hi]) as  c z + s ≥ lo,  c z − s ≤ hi,  s ≥ 0, cost w·s.
    auto add_row = [&](const std::vector<std::pair<int, double>>& terms, double row_lo, double row_hi, double weight) {
        const int sides = weight > 0 ? 2 : 1;
        for (int side = 0; side < sides; ++side) {
            for (const auto& [j, a] : terms) tA.emplace_back(row, j, a);
            if (weight > 0) tA.emplace_back(row, slack, side == 0 ? 1.0 : -1.0);
            lo.push_back(weight > 0 && side == 1 ? -kInf : row_lo);
            hi.push_back(weight > 0 && side == 0 ? kInf : row_hi);
            ++row;
        }
        if (weight > 0) q[slack++] = weight;
    };
    for (const auto& r : h.rows) add_row({{r.index, 1.0}}, r.lo, r.hi, r.weight);
    for (const auto& r : h.rate_rows) {  // hard: lo ≤ u_k − u_{k−1} ≤ hi
        std::vector<std::pair<int, double>> terms{{r.index, 1.0}};
        if (r.previous >= 0) terms.emplace_back(r.previous, -1.0);
        add_row(terms, r.lo, r.hi, 0.0);
    }
    for (const auto& r : h.general_rows) add_row(r.terms, r.lo, r.hi, r.weight);
    std::vector<Eigen::Triplet<double>> tP;
    const Eigen::MatrixXd Q = in.Q ? *in.Q : eigen(s.Q), P = in.P ? *in.P : eigen(s.P), R = in.R ? *in.R : eigen(s.R);
    if (s.rate) {
        // ½ Σ_k (u_k − u_{k−1})ᵀ S (u_k − u_{k−1}): u_{−1} fixed, so a linear term on u_0 (the constant dropped)
        const Eigen::MatrixXd S = eigen(s.S);
        for (int k = 0; k < N; ++k)
            for (int i = 0; i < nu; ++i)
                for (int j = 0; j < nu; ++j) {
                    if (S(i, j) == 0) continue;
                    tP.emplace_back(u_index(k, i), u_index(k, j), S(i, j));
                    if (k > 0) {
                        tP.emplace_back(u_index(k - 1, i), u_index(k - 1, j), S(i, j));
                        tP.emplace_back(u_index(k, i), u_index(k - 1, j), -S(i, j));
                        tP.emplace_back(u_index(k - 1, i), u_index(k, j), -S(i, j));
                    }
                }
        const Eigen::VectorXd g = -S * u_prev;
        for (int i = 0; i < nu; ++i) q[u_index(0, i)] += g[i];
    }
    for (int k = 0; k < N; ++k)
        for (int i = 0; i < nu; ++i)
            for (int j = 0; j < nu; ++j)
                if (R(i, j) != 0) tP.emplace_back(u_index(k, i), u_index(k, j), R(i, j));
    for (int k = 1; k <= N; ++k) {
        const Eigen::MatrixXd& W = k == N ? P : Q;
        for (int i = 0; i < nx; ++i)
            for (int j = 0; j < nx; ++j)
                if (W(i, j) != 0) tP.emplace_back(x_index(k, i), x_index(k, j), W(i, j));
    }
    // The cross weight (x_k − x_r,k)ᵀ S (u_k − u_r,k), k = 0..N−1: x_0 given, so on stage 0 a linear term in u_0.
    if (!s.cross.empty()) {
        const Eigen::MatrixXd S = in.S ? *in.S : eigen(s.cross);
        for (int k = 0; k < N; ++k) {
            const auto K = static_cast<std::size_t>(k);
            Eigen::VectorXd gu = Eigen::VectorXd::Zero(nu);
            if (k == 0) gu += S.transpose() * in.x0;
            if (!in.x_ref.empty()) gu -= S.transpose() * in.x_ref[K];
            for (int j = 0; j < nu; ++j) q[u_index(k, j)] += gu[j];
            if (k == 0) continue;
            for (int i = 0; i < nx; ++i)
                for (int j = 0; j < nu; ++j)
                    if (S(i, j) != 0) {
                        tP.emplace_back(x_index(k, i), u_index(k, j), S(i, j));
                        tP.emplace_back(u_index(k, j), x_index(k, i), S(i, j));
                    }
            if (!in.u_ref.empty()) {
                const Eigen::VectorXd gx = -S * in.u_ref[K];
                for (int i = 0; i < nx; ++i) q[x_index(k, i)] += gx[i];
            }
        }
    }
    // Tracking: ½(z − z_r)ᵀH(z − z_r) = ½zᵀHz − (H z_r)ᵀz + constant, per stage.
    if (!in.u_ref.empty())
        for (int k = 0; k < N; ++k) {
            const Eigen::VectorXd g = -R * in.u_ref[static_cast<std::size_t>(k)];
            for (int i = 0; i < nu; ++i) q[u_index(k, i)] += g[i];
        }
    if (!in.x_ref.empty())
        for (int k = 1; k <= N; ++k) {
            const Eigen::VectorXd g = -(k == N ? P : Q) * in.x_ref[static_cast<std::size_t>(k)];
            for (int i = 0; i < nx; ++i) q[x_index(k, i)] += g[i];
        }
    h.qp = assemble_qp(n, nz, tP, tA, q, lo, hi);
    return h;
}

Eigen::VectorXd rollout(const LinearQp& h, const LinearInstance& in, const Eigen::VectorXd& U) {
    Eigen::VectorXd X(h.N * h.nx);
    Eigen::VectorXd x = in.x0;
    for (int k = 0; k < h.N; ++k) {
        x = in.A[static_cast<std::size_t>(k)] * x + in.B[static_cast<std::size_t>(k)] * U.segment(h.nu * k, h.nu);
        if (!in.c.empty()) x += in.c[static_cast<std::size_t>(k)];
        X.segment(h.nx * k, h.nx) = x;
    }
    return X;
}

double linear_violation(const ProblemSpec& s, const LinearQp& h, const LinearInstance& in, const Eigen::VectorXd& U) {
    Eigen::VectorXd z(h.N * (h.nu + h.nx));
    z.head(h.N * h.nu) = U;
    z.tail(h.N * h.nx) = rollout(h, in, U);
    double worst = 0.0;
    for (const auto& r : h.rows)
        if (r.weight == 0) worst = std::max({worst, z[r.index] - r.hi, r.lo - z[r.index]});
    for (const auto& r : h.rate_rows) {
        const double d = z[r.index] - (r.previous >= 0 ? z[r.previous] : 0.0);
        worst = std::max({worst, d - r.hi, r.lo - d});
    }
    for (const auto& r : h.general_rows) {
        if (r.weight > 0) continue;
        double v = 0;
        for (const auto& [j, a] : r.terms) v += a * z[j];
        worst = std::max({worst, v - r.hi, r.lo - v});
    }
    if (s.terminal == TerminalSet::kEllipsoid) {
        const Eigen::VectorXd xN = z.segment(h.terminal_index, h.nx);
        const double value = xN.dot(eigen(s.P) * xN);
        worst = std::max(worst, std::sqrt(std::max(0.0, value)) - std::sqrt(s.terminal_alpha));
    }
    return worst;
}

LinearReference solve_linear_reference(const ProblemSpec& s, const LinearQp& h) {
    if (s.terminal != TerminalSet::kEllipsoid) return {solve_tight(h.qp), 0.0, false};
    return solve_with_terminal_ellipsoid(h.qp, h.terminal_index, eigen(s.P), s.terminal_alpha);
}

}  // namespace magmpc::crosscheck
