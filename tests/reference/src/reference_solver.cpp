#include "magmpc/reference/reference_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstdio>
#include <sstream>

#include "kkt_system.h"
#include "problem_transform.h"

namespace magmpc::reference {

const char* status_name(Status status) {
    switch (status) {
        case Status::kSolved: return "solved";
        case Status::kPrimalInfeasible: return "primal_infeasible";
        case Status::kDualInfeasible: return "dual_infeasible";
        case Status::kMaxIterations: return "max_iterations";
        case Status::kNumericalError: return "numerical_error";
        case Status::kInvalidProblem: return "invalid_problem";
    }
    return "unknown";
}

namespace {

/// Iterations over which the primal residual must at least halve while μ is already small.
constexpr int kStagnationWindow = 15;
/// Phase 1 declares primal infeasibility when the least total row violation exceeds this, relative to
/// 1 + the largest finite row bound.
constexpr double kPhaseOneInfeasible = 1e-6;

using detail::KktSystem;
using detail::ReducedQp;
using detail::Scaling;
using detail::StandardForm;

double inf_norm(const Vector& v) { return v.size() ? v.lpNorm<Eigen::Infinity>() : 0.0; }

/// Adds bound·dual to a support-function sum, skipping 0·∞ (a zero dual on an infinite bound).
double support(double lower, double upper, double dual) {
    if (dual > 0.0) return upper * dual;
    if (dual < 0.0) return lower * dual;
    return 0.0;
}

/// Residuals of a primal-dual point of the original problem, as qpbenchmark defines them, and the
/// Clarabel-style relative versions the termination test uses.
struct Residuals {
    double primal = 0, dual = 0, gap = 0;
    double primal_rel = 0, dual_rel = 0, gap_rel = 0;
    double objective = 0;
};

Residuals original_residuals(const QpProblem& p, const Vector& x, const Vector& y, const Vector& z, double data_scale) {
    Residuals r;
    const Vector Ax = p.A * x;
    const Vector Px = p.P * x;
    const Vector Aty = p.A.transpose() * y;
    for (int i = 0; i < Ax.size(); ++i) r.primal = std::max({r.primal, Ax[i] - p.u[i], p.l[i] - Ax[i]});
    for (int j = 0; j < x.size(); ++j) r.primal = std::max({r.primal, x[j] - p.ub[j], p.lb[j] - x[j]});
    r.dual = inf_norm(Px + p.q + Aty + z);
    double supp = 0.0;
    for (int i = 0; i < y.size(); ++i) supp += support(p.l[i], p.u[i], y[i]);
    for (int j = 0; j < z.size(); ++j) supp += support(p.lb[j], p.ub[j], z[j]);
    const double xPx = x.dot(Px);
    const double qx = p.q.dot(x);
    r.gap = std::abs(xPx + qx + supp);
    r.objective = 0.5 * xPx + qx + p.c;
    const double dual_objective = -0.5 * xPx - supp + p.c;
    r.primal_rel = r.primal / std::max({1.0, inf_norm(Ax), inf_norm(x)});
    // The dual residual and the gap relative to the objective's own scale (no floor at 1): a problem whose
    // objective is 1e-7 gets the same relative accuracy as one whose objective is 1. The gap's scale is the
    // smaller objective, floored at 1e-4 of its terms' size and at 1e-3 of the data's (an optimum of exactly
    // 0 still terminates).
    r.dual_rel = r.dual / std::max({std::numeric_limits<double>::min(), inf_norm(Px), inf_norm(p.q), inf_norm(Aty), inf_norm(z)});
    const double terms = std::max({std::abs(xPx), std::abs(qx), std::abs(supp)});
    r.gap_rel = r.gap / std::max({1e-3 * data_scale, std::min(std::abs(r.objective), std::abs(dual_objective)), 1e-4 * terms});
    return r;
}

/// The size of the objective's data, max(‖q‖∞, max |P_ij|), capped at 1 (1 for a feasibility problem): the
/// absolute tolerances on the dual residual and the gap are eps_abs times it, so that an objective scaled
/// down by s gets them scaled alike and keeps its relative accuracy (a large one keeps eps_abs).
double objective_data_scale(const QpProblem& p) {
    double s = inf_norm(p.q);
    for (int k = 0; k < p.P.outerSize(); ++k)
        for (SparseMatrix::InnerIterator it(p.P, k); it; ++it) s = std::max(s, std::abs(it.value()));
    return s > 0.0 ? std::min(s, 1.0) : 1.0;
}

/// The primal-dual interior-point iteration on the standard form.
class InteriorPoint {
public:
    InteriorPoint(const QpProblem& original, const ReducedQp& reduced, const Scaling& scaling,
                  const StandardForm& form, const Settings& settings)
        : original_(original), objective_scale_(objective_data_scale(original)), reduced_(reduced), scaling_(scaling), f_(form), s_(settings),
          N_(static_cast<int>(form.H.rows())), m_(static_cast<int>(form.M.rows())),
          kkt_(form.H, form.M, settings.pivot_threshold, settings.max_refinement_steps) {
        has_lo_.resize(static_cast<std::size_t>(N_));
        has_hi_.resize(static_cast<std::size_t>(N_));
        num_bounds_ = 0;
        for (int j = 0; j < N_; ++j) {
            has_lo_[static_cast<std::size_t>(j)] = std::isfinite(f_.lo[j]);
            has_hi_[static_cast<std::size_t>(j)] = std::isfinite(f_.hi[j]);
            num_bounds_ += has_lo_[static_cast<std::size_t>(j)] + has_hi_[static_cast<std::size_t>(j)];
        }
        double max_diag = 0.0;
        for (int j = 0; j < N_; ++j) max_diag = std::max(max_diag, std::abs(f_.H.coeff(j, j)));
        delta_ = s_.static_regularization + s_.static_regularization_rel * max_diag;
        rho_ = delta_;
    }

    Result run();

private:
    bool lo(int j) const { return has_lo_[static_cast<std::size_t>(j)]; }
    bool hi(int j) const { return has_hi_[static_cast<std::size_t>(j)]; }

    void initial_point();
    void compute_residuals();
    double complementarity() const;
    bool newton_direction(const Vector& rc_lo, const Vector& rc_hi, Vector& dx, Vector& dy, Vector& dzl,
                          Vector& dzu);
    double max_step(const Vector& dx, const Vector& dzl, const Vector& dzu) const;
    void to_original(Vector& x, Vector& y, Vector& z) const;
    bool primal_infeasibility_certificate(const Vector& y, const Vector& zl, const Vector& zu) const;
    bool dual_infeasibility_certificate(const Vector& d) const;
    Result finish(Status status, int iterations, const std::string& message);

    const QpProblem& original_;
    double objective_scale_;  // objective_data_scale(original_)
    const ReducedQp& reduced_;
    const Scaling& scaling_;
    const StandardForm& f_;
    const Settings& s_;
    int N_, m_;
    KktSystem kkt_;
    std::vector<bool> has_lo_, has_hi_;
    int num_bounds_ = 0;
    double delta_ = 0.0, rho_ = 0.0;

    Vector xi_, y_, zl_, zu_;  // iterate
    Vector sl_, su_;           // distances to the bounds (0 where the bound is infinite)
    Vector rd_, rp_;           // dual and primal residuals of the standard form
    double last_kkt_residual_ = 0.0;  // refinement residual of the last Newton solve
    double complementarity_start_ = 0.0;
};

void InteriorPoint::initial_point() {
    // Least-norm point of the equality constraints with a unit proximal term, then pushed into the bounds.
    Vector theta = Vector::Ones(N_);
    Vector rhs(N_ + m_);
    rhs.head(N_) = -f_.g;
    rhs.tail(m_) = f_.b;
    Vector sol;
    xi_ = Vector::Zero(N_);
    y_ = Vector::Zero(m_);
    if (kkt_.factor(theta, delta_, rho_)) {
        kkt_.solve(rhs, sol);
        xi_ = sol.head(N_);
        y_ = -sol.tail(m_);
    }
    for (int j = 0; j < N_; ++j) {
        const double l = f_.lo[j];
        const double u = f_.hi[j];
        if (lo(j) && hi(j)) {
            const double margin = std::min(1.0, 0.25 * (u - l));
            xi_[j] = std::clamp(xi_[j], l + margin, u - margin);
        } else if (lo(j)) {
            xi_[j] = std::max(xi_[j], l + 1.0);
        } else if (hi(j)) {
            xi_[j] = std::min(xi_[j], u - 1.0);
        }
    }
    const Vector stationarity = f_.H * xi_ + f_.g - f_.M.transpose() * y_;
    zl_ = Vector::Zero(N_);
    zu_ = Vector::Zero(N_);
    for (int j = 0; j < N_; ++j) {
        if (lo(j)) zl_[j] = std::max(1.0, stationarity[j]);
        if (hi(j)) zu_[j] = std::max(1.0, -stationarity[j]);
    }
}

void InteriorPoint::compute_residuals() {
    sl_ = Vector::Zero(N_);
    su_ = Vector::Zero(N_);
    for (int j = 0; j < N_; ++j) {
        if (lo(j)) sl_[j] = xi_[j] - f_.lo[j];
        if (hi(j)) su_[j] = f_.hi[j] - xi_[j];
    }
    rd_ = f_.H * xi_ + f_.g - f_.M.transpose() * y_ - zl_ + zu_;
    rp_ = f_.M * xi_ - f_.b;
}

double InteriorPoint::complementarity() const {
    if (num_bounds_ == 0) return 0.0;
    return (sl_.dot(zl_) + su_.dot(zu_)) / num_bounds_;
}

bool InteriorPoint::newton_direction(const Vector& rc_lo, const Vector& rc_hi, Vector& dx, Vector& dy,
                                     Vector& dzl, Vector& dzu) {
    // Eliminating Δz from  zl Δx + sl Δzl = rc_lo  and  −zu Δx + su Δzu = rc_hi  leaves
    //   | H + Θ⁻¹   Mᵀ | | Δx |   | −r_d + rc_lo/sl − rc_hi/su |
    //   |   M       0  | | −Δy | = | −r_p                       |
    Vector rhs(N_ + m_);
    for (int j = 0; j < N_; ++j) {
        double r = -rd_[j];
        if (lo(j)) r += rc_lo[j] / sl_[j];
        if (hi(j)) r -= rc_hi[j] / su_[j];
        rhs[j] = r;
    }
    rhs.tail(m_) = -rp_;
    Vector sol;
    last_kkt_residual_ = kkt_.solve(rhs, sol) / std::max(1.0, inf_norm(rhs));
    if (!sol.allFinite()) return false;
    dx = sol.head(N_);
    dy = -sol.tail(m_);
    dzl = Vector::Zero(N_);
    dzu = Vector::Zero(N_);
    for (int j = 0; j < N_; ++j) {
        if (lo(j)) dzl[j] = (rc_lo[j] - zl_[j] * dx[j]) / sl_[j];
        if (hi(j)) dzu[j] = (rc_hi[j] + zu_[j] * dx[j]) / su_[j];
    }
    return true;
}

double InteriorPoint::max_step(const Vector& dx, const Vector& dzl, const Vector& dzu) const {
    double alpha = 1.0;
    for (int j = 0; j < N_; ++j) {
        if (lo(j)) {
            if (dx[j] < 0.0) alpha = std::min(alpha, -sl_[j] / dx[j]);
            if (dzl[j] < 0.0) alpha = std::min(alpha, -zl_[j] / dzl[j]);
        }
        if (hi(j)) {
            if (dx[j] > 0.0) alpha = std::min(alpha, su_[j] / dx[j]);
            if (dzu[j] < 0.0) alpha = std::min(alpha, -zu_[j] / dzu[j]);
        }
    }
    return alpha;
}

void InteriorPoint::to_original(Vector& x, Vector& y, Vector& z) const {
    const int n = original_.num_variables();
    const int m = original_.num_constraints();
    x = reduced_.fixed_value;
    y = Vector::Zero(m);
    z = Vector::Zero(n);
    const double c = scaling_.cost;
    for (int k = 0; k < f_.num_x; ++k) {
        const int j = reduced_.column[static_cast<std::size_t>(k)];
        x[j] = scaling_.D[k] * xi_[k];
        z[j] = (zu_[k] - zl_[k]) / (scaling_.D[k] * c);
    }
    for (int k = 0; k < m_; ++k) {
        const int i = reduced_.row[static_cast<std::size_t>(k)];
        const int slack = f_.row_slack[static_cast<std::size_t>(k)];
        // Inequality rows take their dual from the slack's bound duals, so its sign matches the active side.
        const double scaled = slack >= 0 ? zu_[slack] - zl_[slack] : -y_[k];
        y[i] = scaling_.E[k] * scaled / c;
    }
    // Fixed variables: their bound dual is whatever makes stationarity hold.
    const Vector grad = original_.P * x + original_.q + original_.A.transpose() * y;
    for (int j = 0; j < n; ++j)
        if (reduced_.is_fixed[static_cast<std::size_t>(j)]) z[j] = -grad[j];
}

bool InteriorPoint::primal_infeasibility_certificate(const Vector& y, const Vector& zl_in, const Vector& zu_in) const {
    // Farkas: Mᵀy + zl − zu = 0, zl, zu ≥ 0 and bᵀy + loᵀzl − hiᵀzu > 0 prove {Mξ = b, lo ≤ ξ ≤ hi} empty.
    // On a two-sided bound only the net dual counts: a common part c of zl and zu changes neither Mᵀy + zl − zu
    // nor, but for c (hi − lo) ≥ 0, the support — yet on an interval nearly closed (hi − lo ≈ 1e-7) an
    // iterate's zl and zu grow together without bound, and measured with them the stationarity gap of a
    // feasible QP passed for a ray.
    Vector zl = zl_in, zu = zu_in;
    for (int j = 0; j < N_; ++j)
        if (lo(j) && hi(j)) {
            const double common = std::min(zl[j], zu[j]);
            zl[j] -= common;
            zu[j] -= common;
        }
    const double scale = std::max({inf_norm(y), inf_norm(zl), inf_norm(zu)});
    if (!(scale > 0.0) || !std::isfinite(scale)) return false;
    const Vector e = f_.M.transpose() * y + zl - zu;
    double supp = f_.b.dot(y);
    for (int j = 0; j < N_; ++j) {
        if (lo(j)) supp += f_.lo[j] * zl[j];
        if (hi(j)) supp -= f_.hi[j] * zu[j];
    }
    return inf_norm(e) <= s_.eps_infeasible * scale && supp > s_.eps_infeasible * scale;
}

bool InteriorPoint::dual_infeasibility_certificate(const Vector& d) const {
    // A ray d with H d = 0, M d = 0, d in the recession cone of the bounds and gᵀd < 0: unbounded below.
    const double scale = inf_norm(d);
    if (!(scale > 0.0) || !std::isfinite(scale)) return false;
    const double tol = s_.eps_infeasible * scale;
    if (f_.g.dot(d) >= -tol) return false;
    if (inf_norm(f_.H * d) > tol || inf_norm(f_.M * d) > tol) return false;
    for (int j = 0; j < N_; ++j) {
        if (lo(j) && d[j] < -tol) return false;
        if (hi(j) && d[j] > tol) return false;
    }
    return true;
}

Result InteriorPoint::finish(Status status, int iterations, const std::string& message) {
    Result r;
    to_original(r.x, r.y, r.z);
    const Residuals res = original_residuals(original_, r.x, r.y, r.z, objective_scale_);
    r.status = status;
    r.objective = res.objective;
    r.iterations = iterations;
    r.refactorizations = kkt_.extra_factorizations();
    r.primal_residual = res.primal;
    r.dual_residual = res.dual;
    r.duality_gap = res.gap;
    r.primal_residual_rel = res.primal_rel;
    r.dual_residual_rel = res.dual_rel;
    r.duality_gap_rel = res.gap_rel;
    r.message = message;
    return r;
}

Result InteriorPoint::run() {
    initial_point();
    compute_residuals();
    complementarity_start_ = complementarity();
    Vector dx, dy, dzl, dzu;
    Vector cx = Vector::Zero(N_), cy = Vector::Zero(m_), czl = Vector::Zero(N_), czu = Vector::Zero(N_);
    Vector rc_lo(N_), rc_hi(N_);
    Vector x, y, z;
    Vector prev_xi = xi_;
    int stalled = 0;
    // Primal stagnation: an infeasible problem whose Farkas ray the duals approach too slowly for the
    // certificate test shows up as a primal residual that stops falling while μ still does.
    std::vector<double> primal_history;
    for (int it = 0;; ++it) {
        compute_residuals();
        const double mu = complementarity();
        to_original(x, y, z);
        const Residuals res = original_residuals(original_, x, y, z, objective_scale_);
        if (s_.verbose)
            std::fprintf(stderr, "%3d  obj %+.10e  rp %.2e  rd %.2e  gap %.2e  mu %.2e  |rp| %.2e  |rd| %.2e  kkt %.2e\n",
                         it, res.objective, res.primal_rel, res.dual_rel, res.gap_rel, mu, inf_norm(rp_),
                         inf_norm(rd_), last_kkt_residual_);
        const bool primal_ok = res.primal <= s_.eps_abs || res.primal_rel <= s_.eps_rel;
        const bool dual_ok = res.dual <= s_.eps_abs * objective_scale_ || res.dual_rel <= s_.eps_rel;
        const bool gap_ok = res.gap_rel <= s_.eps_rel;
        if (primal_ok && dual_ok && gap_ok) return finish(Status::kSolved, it, "converged");
        // Certificates are sought in the iterate (whose duals grow along the Farkas ray when the problem is
        // infeasible) and in the last step, which points along the ray sooner.
        if (!primal_ok && (primal_infeasibility_certificate(y_, zl_, zu_) ||
                           (it > 0 && primal_infeasibility_certificate(cy, czl, czu))))
            return finish(Status::kPrimalInfeasible, it, "Farkas certificate found");
        if (!dual_ok && it > 0 && (dual_infeasibility_certificate(xi_ - prev_xi) || dual_infeasibility_certificate(xi_)))
            return finish(Status::kDualInfeasible, it, "unbounded direction found");
        if (it >= s_.max_iterations) return finish(Status::kMaxIterations, it, "iteration limit reached");
        primal_history.push_back(res.primal_rel);
        if (!primal_ok && it >= kStagnationWindow * 2 &&
            res.primal_rel > 0.5 * primal_history[primal_history.size() - 1 - kStagnationWindow] &&
            mu < 1e-6 * complementarity_start_)
            return finish(Status::kNumericalError, it, "primal residual stagnated");

        Vector theta = Vector::Zero(N_);
        for (int j = 0; j < N_; ++j) {
            if (lo(j)) theta[j] += zl_[j] / sl_[j];
            if (hi(j)) theta[j] += zu_[j] / su_[j];
        }
        if (!theta.allFinite() || !kkt_.factor(theta, delta_, rho_))
            return finish(Status::kNumericalError, it, "KKT factorisation failed");
        if (N_ + m_ == 0) return finish(Status::kSolved, it, "nothing left after presolve");

        // Predictor (affine scaling) direction.
        for (int j = 0; j < N_; ++j) {
            rc_lo[j] = lo(j) ? -sl_[j] * zl_[j] : 0.0;
            rc_hi[j] = hi(j) ? -su_[j] * zu_[j] : 0.0;
        }
        if (!newton_direction(rc_lo, rc_hi, dx, dy, dzl, dzu))
            return finish(Status::kNumericalError, it, "non-finite Newton direction");
        const double alpha_aff = max_step(dx, dzl, dzu);
        double mu_aff = 0.0;
        for (int j = 0; j < N_; ++j) {
            if (lo(j)) mu_aff += (sl_[j] + alpha_aff * dx[j]) * (zl_[j] + alpha_aff * dzl[j]);
            if (hi(j)) mu_aff += (su_[j] - alpha_aff * dx[j]) * (zu_[j] + alpha_aff * dzu[j]);
        }
        if (num_bounds_ > 0) mu_aff /= num_bounds_;
        const double sigma = mu > 0.0 ? std::clamp(std::pow(mu_aff / mu, 3.0), 0.0, 1.0) : 0.0;

        // Mehrotra corrector: centring plus the second-order term of the affine step.
        for (int j = 0; j < N_; ++j) {
            rc_lo[j] = lo(j) ? sigma * mu - sl_[j] * zl_[j] - dx[j] * dzl[j] : 0.0;
            rc_hi[j] = hi(j) ? sigma * mu - su_[j] * zu_[j] + dx[j] * dzu[j] : 0.0;
        }
        if (!newton_direction(rc_lo, rc_hi, cx, cy, czl, czu))
            return finish(Status::kNumericalError, it, "non-finite corrector direction");
        const double alpha = std::min(1.0, s_.step_fraction * max_step(cx, czl, czu));
        prev_xi = xi_;
        xi_ += alpha * cx;
        y_ += alpha * cy;
        zl_ += alpha * czl;
        zu_ += alpha * czu;
        stalled = alpha < 1e-10 ? stalled + 1 : 0;
        if (stalled >= 5) {
            compute_residuals();
            if (primal_infeasibility_certificate(y_, zl_, zu_))
                return finish(Status::kPrimalInfeasible, it + 1, "Farkas certificate found");
            return finish(Status::kNumericalError, it + 1, "step length collapsed");
        }
    }
}

/// The elastic problem: minimise Σ (s⁺ + s⁻) subject to l ≤ Ax + s⁺ − s⁻ ≤ u, lb ≤ x ≤ ub, s ≥ 0.
/// Always feasible when the variable bounds are; its optimum is 0 exactly when the QP's rows can be met.
Result solve_phase_one(const QpProblem& p, const Settings& settings) {
    const int n = p.num_variables();
    const int m = p.num_constraints();
    QpProblem e;
    e.P.resize(n + 2 * m, n + 2 * m);
    e.q = Vector::Zero(n + 2 * m);
    e.q.tail(2 * m).setOnes();
    std::vector<Eigen::Triplet<double>> t;
    for (int j = 0; j < n; ++j)
        for (SparseMatrix::InnerIterator it(p.A, j); it; ++it) t.emplace_back(it.row(), j, it.value());
    for (int i = 0; i < m; ++i) {
        t.emplace_back(i, n + i, 1.0);
        t.emplace_back(i, n + m + i, -1.0);
    }
    e.A.resize(m, n + 2 * m);
    e.A.setFromTriplets(t.begin(), t.end());
    e.l = p.l;
    e.u = p.u;
    e.lb = Vector::Zero(n + 2 * m);
    e.ub = Vector::Constant(n + 2 * m, kInfinity);
    e.lb.head(n) = p.lb;
    e.ub.head(n) = p.ub;
    Settings s = settings;
    s.phase_one = true;
    s.eps_abs = s.eps_rel = std::max(settings.eps_rel, 1e-9);
    return solve(e, s);
}

}  // namespace

Result solve(const QpProblem& problem, const Settings& settings) {
    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    Result result;
    const std::string why = problem.validate();
    if (!why.empty()) {
        result.status = Status::kInvalidProblem;
        result.message = why;
        result.time_s = elapsed();
        return result;
    }
    const ReducedQp reduced = detail::presolve(problem);
    QpProblem scaled = reduced.qp;
    const Scaling scaling =
        detail::equilibrate(scaled, settings.ruiz_passes, settings.scaling_min, settings.scaling_max);
    const StandardForm form = detail::to_standard_form(scaled);
    if (!reduced.infeasible.empty()) {
        result = Result{};
        result.status = Status::kPrimalInfeasible;
        result.message = "presolve: " + reduced.infeasible;
        result.x = reduced.fixed_value;
        result.y = Vector::Zero(problem.num_constraints());
        result.z = Vector::Zero(problem.num_variables());
        result.objective = problem.objective(result.x);
    } else {
        InteriorPoint ipm(problem, reduced, scaling, form, settings);
        result = ipm.run();
    }
    if ((result.status == Status::kNumericalError || result.status == Status::kMaxIterations) &&
        result.primal_residual_rel > settings.eps_rel && !settings.phase_one) {
        // Is it infeasible after all? Phase 1 (always feasible) finds the least total row violation.
        const Result phase_one = solve_phase_one(problem, settings);
        double scale = 1.0;
        for (int i = 0; i < problem.num_constraints(); ++i) {
            if (std::isfinite(problem.l[i])) scale = std::max(scale, 1.0 + std::abs(problem.l[i]));
            if (std::isfinite(problem.u[i])) scale = std::max(scale, 1.0 + std::abs(problem.u[i]));
        }
        if (phase_one.status == Status::kSolved && phase_one.objective > kPhaseOneInfeasible * scale) {
            result.status = Status::kPrimalInfeasible;
            result.message = "phase 1: the rows cannot be met; least total violation " + std::to_string(phase_one.objective);
        }
    }
    result.time_s = elapsed();
    return result;
}

}  // namespace magmpc::reference
