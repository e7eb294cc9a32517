#include "problem_transform.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace magmpc::reference::detail {

namespace {

/// A row with no entries left is consistent when 0 lies within its bounds up to this tolerance.
constexpr double kEmptyRowTolerance = 1e-9;

SparseMatrix from_triplets(int rows, int cols, const std::vector<Eigen::Triplet<double>>& t) {
    SparseMatrix m(rows, cols);
    m.setFromTriplets(t.begin(), t.end());
    m.makeCompressed();
    return m;
}

Vector column_max_abs(const SparseMatrix& m) {
    Vector norms = Vector::Zero(m.cols());
    for (int j = 0; j < m.outerSize(); ++j)
        for (SparseMatrix::InnerIterator it(m, j); it; ++it) norms[j] = std::max(norms[j], std::abs(it.value()));
    return norms;
}

Vector row_max_abs(const SparseMatrix& m) {
    Vector norms = Vector::Zero(m.rows());
    for (int j = 0; j < m.outerSize(); ++j)
        for (SparseMatrix::InnerIterator it(m, j); it; ++it)
            norms[it.row()] = std::max(norms[it.row()], std::abs(it.value()));
    return norms;
}

double equilibration_factor(double norm) { return norm > 0.0 ? 1.0 / std::sqrt(norm) : 1.0; }

}  // namespace

ReducedQp presolve(const QpProblem& p) {
    const int n = p.num_variables();
    const int m = p.num_constraints();
    ReducedQp r;
    r.is_fixed.assign(static_cast<std::size_t>(n), false);
    r.fixed_value = Vector::Zero(n);
    std::vector<int> new_column(static_cast<std::size_t>(n), -1);
    for (int j = 0; j < n; ++j) {
        if (p.lb[j] == p.ub[j]) {
            r.is_fixed[static_cast<std::size_t>(j)] = true;
            r.fixed_value[j] = p.lb[j];
        } else {
            new_column[static_cast<std::size_t>(j)] = static_cast<int>(r.column.size());
            r.column.push_back(j);
        }
    }
    const int nr = static_cast<int>(r.column.size());

    // Row activity of the fixed part, and how many free entries each row keeps.
    Vector fixed_activity = Vector::Zero(m);
    std::vector<int> free_entries(static_cast<std::size_t>(m), 0);
    for (int j = 0; j < n; ++j)
        for (SparseMatrix::InnerIterator it(p.A, j); it; ++it) {
            if (r.is_fixed[static_cast<std::size_t>(j)]) fixed_activity[it.row()] += it.value() * r.fixed_value[j];
            else ++free_entries[static_cast<std::size_t>(it.row())];
        }
    std::vector<int> new_row(static_cast<std::size_t>(m), -1);
    for (int i = 0; i < m; ++i) {
        const bool unconstrained = p.l[i] == -kInfinity && p.u[i] == kInfinity;
        if (unconstrained) continue;
        if (free_entries[static_cast<std::size_t>(i)] == 0) {
            const double lo = p.l[i] - fixed_activity[i];
            const double hi = p.u[i] - fixed_activity[i];
            const double tol = kEmptyRowTolerance * (1.0 + std::abs(fixed_activity[i]));
            if (lo > tol || hi < -tol) {
                std::ostringstream why;
                why << "row " << i << " has no free variable and its bounds [" << p.l[i] << ", " << p.u[i]
                    << "] exclude its fixed activity " << fixed_activity[i];
                r.infeasible = why.str();
            }
            continue;
        }
        new_row[static_cast<std::size_t>(i)] = static_cast<int>(r.row.size());
        r.row.push_back(i);
    }
    const int mr = static_cast<int>(r.row.size());

    QpProblem& q = r.qp;
    q.name = p.name;
    q.q.resize(nr);
    q.lb.resize(nr);
    q.ub.resize(nr);
    q.l.resize(mr);
    q.u.resize(mr);
    q.c = p.c;
    // Objective: split P into free/free, free/fixed and fixed/fixed parts.
    Vector p_fixed = Vector::Zero(n);  // P(:, fixed)·v
    std::vector<Eigen::Triplet<double>> tp;
    for (int j = 0; j < n; ++j)
        for (SparseMatrix::InnerIterator it(p.P, j); it; ++it) {
            const auto i = static_cast<std::size_t>(it.row());
            if (r.is_fixed[static_cast<std::size_t>(j)]) p_fixed[it.row()] += it.value() * r.fixed_value[j];
            else if (!r.is_fixed[i]) tp.emplace_back(new_column[i], new_column[static_cast<std::size_t>(j)], it.value());
        }
    for (int j = 0; j < n; ++j) {
        if (r.is_fixed[static_cast<std::size_t>(j)]) {
            q.c += p.q[j] * r.fixed_value[j] + 0.5 * r.fixed_value[j] * p_fixed[j];
        }
    }
    for (int k = 0; k < nr; ++k) {
        const int j = r.column[static_cast<std::size_t>(k)];
        q.q[k] = p.q[j] + p_fixed[j];
        q.lb[k] = p.lb[j];
        q.ub[k] = p.ub[j];
    }
    std::vector<Eigen::Triplet<double>> ta;
    for (int j = 0; j < n; ++j) {
        const int nj = new_column[static_cast<std::size_t>(j)];
        if (nj < 0) continue;
        for (SparseMatrix::InnerIterator it(p.A, j); it; ++it) {
            const int ni = new_row[static_cast<std::size_t>(it.row())];
            if (ni >= 0) ta.emplace_back(ni, nj, it.value());
        }
    }
    for (int k = 0; k < mr; ++k) {
        const int i = r.row[static_cast<std::size_t>(k)];
        q.l[k] = p.l[i] - fixed_activity[i];
        q.u[k] = p.u[i] - fixed_activity[i];
    }
    q.P = from_triplets(nr, nr, tp);
    q.A = from_triplets(mr, nr, ta);
    return r;
}

Scaling equilibrate(QpProblem& qp, int passes, double min_factor, double max_factor) {
    const int n = qp.num_variables();
    const int m = qp.num_constraints();
    Scaling s;
    s.D = Vector::Ones(n);
    s.E = Vector::Ones(m);
    for (int pass = 0; pass < passes; ++pass) {
        const Vector col_p = column_max_abs(qp.P);
        const Vector col_a = column_max_abs(qp.A);
        const Vector row_a = row_max_abs(qp.A);
        Vector d(n);
        Vector e(m);
        for (int j = 0; j < n; ++j) {
            const double f = equilibration_factor(std::max(col_p[j], col_a[j]));
            d[j] = std::clamp(s.D[j] * f, min_factor, max_factor) / s.D[j];
        }
        for (int i = 0; i < m; ++i) {
            const double f = equilibration_factor(row_a[i]);
            e[i] = std::clamp(s.E[i] * f, min_factor, max_factor) / s.E[i];
        }
        qp.P = d.asDiagonal() * qp.P * d.asDiagonal();
        qp.A = e.asDiagonal() * qp.A * d.asDiagonal();
        s.D = s.D.cwiseProduct(d);
        s.E = s.E.cwiseProduct(e);
    }
    qp.q = s.D.cwiseProduct(qp.q);
    for (int j = 0; j < n; ++j) {
        qp.lb[j] /= s.D[j];
        qp.ub[j] /= s.D[j];
    }
    for (int i = 0; i < m; ++i) {
        qp.l[i] *= s.E[i];
        qp.u[i] *= s.E[i];
    }
    // Cost scaling: bring the objective's gradient and curvature to about one.
    const double mean_p = n > 0 ? column_max_abs(qp.P).mean() : 0.0;
    const double q_norm = n > 0 ? qp.q.lpNorm<Eigen::Infinity>() : 0.0;
    s.cost = 1.0 / std::clamp(std::max(mean_p, q_norm), min_factor, max_factor);
    qp.P *= s.cost;
    qp.q *= s.cost;
    qp.P.makeCompressed();
    qp.A.makeCompressed();
    return s;
}

StandardForm to_standard_form(const QpProblem& qp) {
    const int n = qp.num_variables();
    const int m = qp.num_constraints();
    StandardForm f;
    f.num_x = n;
    f.row_slack.assign(static_cast<std::size_t>(m), -1);
    for (int i = 0; i < m; ++i) {
        if (qp.l[i] != qp.u[i]) {
            f.row_slack[static_cast<std::size_t>(i)] = n + static_cast<int>(f.slack_row.size());
            f.slack_row.push_back(i);
        }
    }
    const int N = n + static_cast<int>(f.slack_row.size());
    std::vector<Eigen::Triplet<double>> tm;
    tm.reserve(static_cast<std::size_t>(qp.A.nonZeros()) + f.slack_row.size());
    for (int j = 0; j < n; ++j)
        for (SparseMatrix::InnerIterator it(qp.A, j); it; ++it) tm.emplace_back(it.row(), j, it.value());
    for (std::size_t k = 0; k < f.slack_row.size(); ++k)
        tm.emplace_back(f.slack_row[k], n + static_cast<int>(k), -1.0);
    f.M = from_triplets(m, N, tm);
    std::vector<Eigen::Triplet<double>> th;
    for (int j = 0; j < n; ++j)
        for (SparseMatrix::InnerIterator it(qp.P, j); it; ++it) th.emplace_back(it.row(), j, it.value());
    f.H = from_triplets(N, N, th);
    f.g = Vector::Zero(N);
    f.g.head(n) = qp.q;
    f.b = Vector::Zero(m);
    f.lo.resize(N);
    f.hi.resize(N);
    f.lo.head(n) = qp.lb;
    f.hi.head(n) = qp.ub;
    for (std::size_t k = 0; k < f.slack_row.size(); ++k) {
        const int i = f.slack_row[k];
        f.lo[n + static_cast<int>(k)] = qp.l[i];
        f.hi[n + static_cast<int>(k)] = qp.u[i];
    }
    for (int i = 0; i < m; ++i)
        if (f.row_slack[static_cast<std::size_t>(i)] < 0) f.b[i] = qp.l[i];
    return f;
}

}  // namespace magmpc::reference::detail
