#include "host_qp_model.h"

#include <algorithm>
#include <cmath>

#include "magmpc/reference/reference_solver.h"

namespace magmpc::crosscheck {

namespace {

constexpr double kInf = reference::kInfinity;

double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

int u_index(int k, int i) { return 2 * k + i; }
int x_index(int N, int k, int i) { return 2 * N + 3 * (k - 1) + i; }  // x̃_k, k = 1..N

}  // namespace

reference::QpProblem assemble_qp(int n, int num_free, const std::vector<Eigen::Triplet<double>>& P_triplets,
                                 const std::vector<Eigen::Triplet<double>>& A_triplets, const Eigen::VectorXd& q,
                                 std::vector<double> lo, std::vector<double> hi) {
    const auto rows = static_cast<Eigen::Index>(lo.size());
    reference::QpProblem qp;
    qp.P.resize(n, n);
    qp.P.setFromTriplets(P_triplets.begin(), P_triplets.end());
    qp.q = q;
    qp.A.resize(rows, n);
    qp.A.setFromTriplets(A_triplets.begin(), A_triplets.end());
    qp.l = Eigen::Map<Eigen::VectorXd>(lo.data(), rows);
    qp.u = Eigen::Map<Eigen::VectorXd>(hi.data(), rows);
    qp.lb = Eigen::VectorXd::Constant(n, -kInf);
    qp.ub = Eigen::VectorXd::Constant(n, kInf);
    for (int j = num_free; j < n; ++j) qp.lb[j] = 0.0;
    return qp;
}

HostQp build_host_qp(const ProblemSpec& s, const Instance& in) {
    HostQp h;
    const int N = s.horizon;
    const double T = s.sample_time;
    h.N = N;
    h.u_ref.resize(2 * N);
    const auto& ref = in.reference;
    h.x0 = Eigen::Vector3d(in.state[0] - ref[0][0], in.state[1] - ref[0][1], wrap(in.state[2] - ref[0][2]));

    // Reference inputs and the exact discretisation of the linearisation (paper eqs. 3–5).
    for (int k = 0; k < N; ++k) {
        const auto& p = ref[static_cast<std::size_t>(k)];
        const auto& q = ref[static_cast<std::size_t>(k + 1)];
        const double vr = std::hypot(q[0] - p[0], q[1] - p[1]) / T;
        const double wr = wrap(q[2] - p[2]) / T;
        h.u_ref[2 * k] = vr;
        h.u_ref[2 * k + 1] = wr;
        const double sn = std::sin(p[2]), cs = std::cos(p[2]);
        Eigen::Matrix3d A;
        A << 1, 0, -T * vr * sn, 0, 1, T * vr * cs, 0, 0, 1;
        Eigen::Matrix<double, 3, 2> B;
        B << T * cs, -0.5 * T * T * vr * sn, T * sn, 0.5 * T * T * vr * cs, 0, T;
        h.A.push_back(A);
        h.B.push_back(B);
    }

    // Inequality rows on z.
    for (int k = 0; k < N; ++k) {
        const double vr = h.u_ref[2 * k], wr = h.u_ref[2 * k + 1];
        h.rows.push_back({{{u_index(k, 0), 1.0}}, s.v.lo - vr, s.v.hi - vr, s.soft_input, "v"});
        h.rows.push_back({{{u_index(k, 1), 1.0}}, s.omega.lo - wr, s.omega.hi - wr, s.soft_input, "w"});
        if (s.kappa) {
            // |ω_r + ω̃| ≤ κ (v_r + ṽ), unscaled here.
            const double kappa = *s.kappa;
            h.rows.push_back({{{u_index(k, 1), 1.0}, {u_index(k, 0), -kappa}}, -kInf, kappa * vr - wr, s.soft_input, "cone"});
            h.rows.push_back({{{u_index(k, 1), -1.0}, {u_index(k, 0), -kappa}}, -kInf, kappa * vr + wr, s.soft_input, "cone"});
        }
    }
    // Rate rows: T·Δu_min ≤ u_k − u_{k-1} ≤ T·Δu_max, u_{-1} the command in force (when there is none, u_r,0
    // inside the input bounds and the cone), written on ũ: ũ_k − ũ_{k-1} ∈ T·[lo, hi] − (u_r,k − u_r,k-1), and
    // ũ_0 ∈ T·[lo, hi] + u_{-1} − u_r,0.
    Eigen::Vector2d u_prev;
    if (in.previous_input) {
        u_prev = Eigen::Vector2d((*in.previous_input)[0], (*in.previous_input)[1]);
    } else {
        const double v = std::clamp(h.u_ref[0], s.v.lo, s.v.hi);
        double w = std::clamp(h.u_ref[1], s.omega.lo, s.omega.hi);
        if (s.kappa) w = std::clamp(w, -*s.kappa * std::max(v, 0.0), *s.kappa * std::max(v, 0.0));
        u_prev = Eigen::Vector2d(v, w);
    }
    const Eigen::Vector2d u_tilde_prev = u_prev - h.u_ref.head<2>();
    if (s.rate)
        for (int k = 0; k < N; ++k)
            for (int i = 0; i < 2; ++i) {
                const Interval& b = i == 0 ? s.rate_v : s.rate_omega;
                if (b.lo < -1e299 && b.hi > 1e299) continue;
                const double lo = b.lo < -1e299 ? -kInf : b.lo * T, hi = b.hi > 1e299 ? kInf : b.hi * T;
                if (k == 0) {
                    h.rows.push_back({{{u_index(0, i), 1.0}}, lo + u_tilde_prev[i], hi + u_tilde_prev[i], 0.0, "rate"});
                } else {
                    const double d = h.u_ref[2 * k + i] - h.u_ref[2 * (k - 1) + i];
                    h.rows.push_back({{{u_index(k, i), 1.0}, {u_index(k - 1, i), -1.0}}, lo - d, hi - d, 0.0, "rate"});
                }
            }
    for (int k = 1; k <= N; ++k) {
        const auto& p = ref[static_cast<std::size_t>(k)];
        if (s.has_workspace()) {
            h.rows.push_back({{{x_index(N, k, 0), 1.0}}, s.workspace_x->lo - p[0], s.workspace_x->hi - p[0], s.soft_workspace, "workspace"});
            h.rows.push_back({{{x_index(N, k, 1), 1.0}}, s.workspace_y->lo - p[1], s.workspace_y->hi - p[1], s.soft_workspace, "workspace"});
        }
        for (const auto& o : in.obstacles) {
            // Paper eqs. 7–9: normal from the reference point to the centre, offset distance − r_O − r_R.
            const double dx = o[0] - p[0], dy = o[1] - p[1];
            const double dist = std::hypot(dx, dy);
            double ax = dist > 1e-9 ? dx / dist : -std::sin(p[2]);
            double ay = dist > 1e-9 ? dy / dist : std::cos(p[2]);
            const double b = dist - o[2] - s.robot_radius - s.safety_margin;
            h.rows.push_back({{{x_index(N, k, 0), ax}, {x_index(N, k, 1), ay}}, -kInf, b, s.soft_obstacles, "obstacle"});
        }
        if (k == N && s.terminal == TerminalSet::kBox)
            for (int i = 0; i < 3; ++i) {
                const double hw = s.terminal_half_widths[static_cast<std::size_t>(i)];
                h.rows.push_back({{{x_index(N, k, i), 1.0}}, -hw, hw, s.soft_terminal, "terminal"});
            }
    }

    // Assemble: dynamics equalities, then the rows (two per soft row, with its slack).
    int num_soft = 0;
    for (const auto& r : h.rows) num_soft += r.weight > 0 ? 1 : 0;
    const int nz = 5 * N;
    const int n = nz + num_soft;
    std::vector<Eigen::Triplet<double>> tA;
    std::vector<double> lo, hi;
    int row = 0;
    for (int k = 0; k < N; ++k) {
        // x̃_{k+1} − A_k x̃_k − B_k ũ_k = 0 (with x̃_0 on the right-hand side for k = 0).
        Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
        if (k == 0) rhs = h.A[0] * h.x0;
        for (int i = 0; i < 3; ++i) {
            tA.emplace_back(row + i, x_index(N, k + 1, i), 1.0);
            for (int j = 0; j < 2; ++j) tA.emplace_back(row + i, u_index(k, j), -h.B[static_cast<std::size_t>(k)](i, j));
            if (k > 0)
                for (int j = 0; j < 3; ++j) tA.emplace_back(row + i, x_index(N, k, j), -h.A[static_cast<std::size_t>(k)](i, j));
            lo.push_back(rhs[i]);
            hi.push_back(rhs[i]);
        }
        row += 3;
    }
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
    int slack = nz;
    for (const auto& r : h.rows) {
        if (r.weight > 0) {
            for (int side = 0; side < 2; ++side) {
                for (const auto& [j, v] : r.coefficients) tA.emplace_back(row, j, v);
                tA.emplace_back(row, slack, side == 0 ? 1.0 : -1.0);
                lo.push_back(side == 0 ? r.lo : -kInf);
                hi.push_back(side == 0 ? kInf : r.hi);
                ++row;
            }
            q[slack] = r.weight;
            ++slack;
        } else {
            for (const auto& [j, v] : r.coefficients) tA.emplace_back(row, j, v);
            lo.push_back(r.lo);
            hi.push_back(r.hi);
            ++row;
        }
    }
    std::vector<Eigen::Triplet<double>> tP;
    for (int k = 0; k < N; ++k)
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) {
                const double v = s.R[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
                if (v != 0) tP.emplace_back(u_index(k, i), u_index(k, j), v);
            }
    // The rate weight: ½ Σ_k (ũ_k − ũ_{k-1})ᵀ S (ũ_k − ũ_{k-1}), ũ_{-1} fixed (its constant dropped).
    if (s.rate)
        for (int k = 0; k < N; ++k)
            for (int i = 0; i < 2; ++i)
                for (int j = 0; j < 2; ++j) {
                    const double v = s.S[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
                    if (v == 0) continue;
                    tP.emplace_back(u_index(k, i), u_index(k, j), v);
                    if (k > 0) {
                        tP.emplace_back(u_index(k - 1, i), u_index(k - 1, j), v);
                        tP.emplace_back(u_index(k, i), u_index(k - 1, j), -v);
                        tP.emplace_back(u_index(k - 1, i), u_index(k, j), -v);
                    } else {
                        q[u_index(0, i)] -= v * u_tilde_prev[j];
                    }
                }
    for (int k = 1; k <= N; ++k) {
        const auto& W = k == N ? s.P : s.Q;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                const double v = W[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
                if (v != 0) tP.emplace_back(x_index(N, k, i), x_index(N, k, j), v);
            }
    }
    h.qp = assemble_qp(n, nz, tP, tA, q, lo, hi);
    return h;
}

double hard_violation(const HostQp& h, const Eigen::VectorXd& U) {
    const int N = h.N;
    Eigen::VectorXd z(5 * N);
    z.head(2 * N) = U;
    Eigen::Vector3d x = h.x0;
    for (int k = 0; k < N; ++k) {
        x = h.A[static_cast<std::size_t>(k)] * x + h.B[static_cast<std::size_t>(k)] * U.segment<2>(2 * k);
        z.segment<3>(2 * N + 3 * k) = x;
    }
    double worst = 0.0;
    for (const auto& r : h.rows) {
        if (r.weight > 0) continue;
        double a = 0.0;
        for (const auto& [j, v] : r.coefficients) a += v * z[j];
        worst = std::max({worst, a - r.hi, r.lo - a});
    }
    return worst;
}

Eigen::VectorXd rollout_point(const HostQp& h, const Eigen::VectorXd& U) {
    const int N = h.N;
    Eigen::VectorXd z = Eigen::VectorXd::Zero(h.qp.num_variables());
    z.head(2 * N) = U;
    Eigen::Vector3d x = h.x0;
    for (int k = 0; k < N; ++k) {
        x = h.A[static_cast<std::size_t>(k)] * x + h.B[static_cast<std::size_t>(k)] * U.segment<2>(2 * k);
        z.segment<3>(2 * N + 3 * k) = x;
    }
    int slack = 5 * N;
    for (const auto& r : h.rows) {
        if (r.weight <= 0) continue;
        double a = 0.0;
        for (const auto& [j, v] : r.coefficients) a += v * z[j];
        z[slack++] = std::max({0.0, a - r.hi, r.lo - a});
    }
    return z;
}

double objective_of(const HostQp& h, const Eigen::VectorXd& U) { return h.qp.objective(rollout_point(h, U)); }

std::vector<int> hard_row_indices(const HostQp& h) {
    std::vector<int> out;
    int row = 3 * h.N;
    for (const auto& r : h.rows) {
        if (r.weight > 0) {
            row += 2;
        } else {
            out.push_back(row);
            ++row;
        }
    }
    return out;
}

double hard_margin(const reference::QpProblem& qp, const std::vector<int>& hard_rows, int num_dynamics_rows) {
    // Variables: the QP's (its slacks unused) and m; rows: the dynamics, then each hard side with the margin.
    const int n = qp.num_variables() + 1;
    const int m_index = n - 1;
    std::vector<Eigen::Triplet<double>> t;
    std::vector<double> lo, hi;
    const reference::SparseMatrix A = qp.A;  // column-major: walk the columns once into rows
    std::vector<std::vector<std::pair<int, double>>> rows(static_cast<std::size_t>(qp.num_constraints()));
    for (int j = 0; j < A.outerSize(); ++j)
        for (reference::SparseMatrix::InnerIterator it(A, j); it; ++it) rows[static_cast<std::size_t>(it.row())].emplace_back(j, it.value());
    int row = 0;
    auto add_row = [&](int source, double margin_sign, double l, double u) {
        for (const auto& [j, v] : rows[static_cast<std::size_t>(source)]) t.emplace_back(row, j, v);
        if (margin_sign != 0.0) t.emplace_back(row, m_index, margin_sign);
        lo.push_back(l);
        hi.push_back(u);
        ++row;
    };
    for (int i = 0; i < num_dynamics_rows; ++i) add_row(i, 0.0, qp.l[i], qp.u[i]);
    for (int i : hard_rows) {
        if (std::isfinite(qp.l[i])) add_row(i, -1.0, qp.l[i], reference::kInfinity);  // a z − m ≥ l
        if (std::isfinite(qp.u[i])) add_row(i, 1.0, -reference::kInfinity, qp.u[i]);  // a z + m ≤ u
    }
    reference::QpProblem lp;
    lp.P.resize(n, n);
    lp.q = Eigen::VectorXd::Zero(n);
    lp.q[m_index] = -1.0;
    lp.A.resize(row, n);
    lp.A.setFromTriplets(t.begin(), t.end());
    lp.l = Eigen::Map<Eigen::VectorXd>(lo.data(), row);
    lp.u = Eigen::Map<Eigen::VectorXd>(hi.data(), row);
    lp.lb = Eigen::VectorXd::Constant(n, -reference::kInfinity);
    lp.ub = Eigen::VectorXd::Constant(n, reference::kInfinity);
    lp.ub[m_index] = 1.0;
    reference::Settings settings;
    settings.eps_abs = settings.eps_rel = 1e-11;
    const auto r = reference::solve(lp, settings);
    if (r.status != reference::Status::kSolved) return reference::solve(lp).x[m_index];
    return r.x[m_index];
}

double kkt_residual(const reference::QpProblem& qp, const Eigen::VectorXd& z, double active) {
    // Unknowns λ = (y, w); minimise ½‖g + Mᵀλ‖², g = Pz + q, M = [A; I] — a QP in λ with P' = M Mᵀ.
    const int n = qp.num_variables(), m = qp.num_constraints();
    const Eigen::VectorXd g = qp.P * z + qp.q;
    const Eigen::VectorXd az = qp.A * z;
    reference::SparseMatrix I(n, n);
    I.setIdentity();
    reference::SparseMatrix M(m + n, n);
    {
        std::vector<Eigen::Triplet<double>> t;
        for (int j = 0; j < qp.A.outerSize(); ++j)
            for (reference::SparseMatrix::InnerIterator it(qp.A, j); it; ++it) t.emplace_back(it.row(), j, it.value());
        for (int j = 0; j < n; ++j) t.emplace_back(m + j, j, 1.0);
        M.setFromTriplets(t.begin(), t.end());
    }
    reference::QpProblem ls;
    ls.P = M * M.transpose();
    ls.q = M * g;
    ls.A.resize(0, m + n);
    ls.l.resize(0);
    ls.u.resize(0);
    ls.lb.resize(m + n);
    ls.ub.resize(m + n);
    auto bounds = [&](int i, double value, double lo, double hi) {
        const bool equal = lo == hi;
        const bool at_hi = std::isfinite(hi) && value >= hi - active;
        const bool at_lo = std::isfinite(lo) && value <= lo + active;
        ls.lb[i] = equal || at_lo ? -reference::kInfinity : 0.0;
        ls.ub[i] = equal || at_hi ? reference::kInfinity : 0.0;
    };
    for (int i = 0; i < m; ++i) bounds(i, az[i], qp.l[i], qp.u[i]);
    for (int j = 0; j < n; ++j) bounds(m + j, z[j], qp.lb[j], qp.ub[j]);
    reference::Settings settings;
    settings.eps_abs = settings.eps_rel = 1e-12;
    const auto r = reference::solve(ls, settings);
    const Eigen::VectorXd lambda = r.x.size() == m + n ? r.x : Eigen::VectorXd::Zero(m + n);
    return (g + M.transpose() * lambda).lpNorm<Eigen::Infinity>() / std::max(1.0, g.lpNorm<Eigen::Infinity>());
}

}  // namespace magmpc::crosscheck
