#include "kkt_system.h"

#include <amd.h>

// ldl.h declares C functions without an extern "C" guard of its own.
extern "C" {
#include <ldl.h>
}

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace magmpc::reference::detail {

namespace {
/// How many times the regularisation of bad pivots is raised before giving up on a factorisation.
constexpr int kMaxPivotRepairs = 12;
/// Factor by which the regularisation of a bad pivot grows on each repair.
constexpr double kRepairGrowth = 100.0;
}  // namespace

KktSystem::KktSystem(const SparseMatrix& H, const SparseMatrix& M, double pivot_threshold,
                     int max_refinement_steps)
    : num_primal_(static_cast<int>(H.rows())),
      dim_(static_cast<int>(H.rows() + M.rows())),
      max_refinement_steps_(max_refinement_steps),
      pivot_threshold_(pivot_threshold) {
    const int N = num_primal_;
    // Assemble the full symmetric pattern column by column with an explicit diagonal.
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(static_cast<std::size_t>(H.nonZeros() + 2 * M.nonZeros() + dim_));
    for (int j = 0; j < N; ++j)
        for (SparseMatrix::InnerIterator it(H, j); it; ++it) t.emplace_back(it.row(), j, it.value());
    for (int j = 0; j < N; ++j)
        for (SparseMatrix::InnerIterator it(M, j); it; ++it) {
            t.emplace_back(N + it.row(), j, it.value());
            t.emplace_back(j, N + it.row(), it.value());
        }
    SparseMatrix K(dim_, dim_);
    K.setFromTriplets(t.begin(), t.end());
    // Make sure every diagonal entry exists (value 0 where H has none).
    SparseMatrix I(dim_, dim_);
    I.setIdentity();
    SparseMatrix pattern = K + 0.0 * I;
    pattern.makeCompressed();
    // `K + 0·I` keeps explicit zeros on the diagonal only if the identity contributes structurally.
    Kp_.assign(pattern.outerIndexPtr(), pattern.outerIndexPtr() + dim_ + 1);
    Ki_.assign(pattern.innerIndexPtr(), pattern.innerIndexPtr() + pattern.nonZeros());
    base_.assign(pattern.valuePtr(), pattern.valuePtr() + pattern.nonZeros());
    diag_pos_.assign(static_cast<std::size_t>(dim_), -1);
    for (int j = 0; j < dim_; ++j)
        for (int p = Kp_[j]; p < Kp_[j + 1]; ++p)
            if (Ki_[static_cast<std::size_t>(p)] == j) diag_pos_[static_cast<std::size_t>(j)] = p;
    if (std::find(diag_pos_.begin(), diag_pos_.end(), -1) != diag_pos_.end())
        throw std::logic_error("KKT pattern lost a diagonal entry");
    values_ = base_;
    diag_unreg_.assign(static_cast<std::size_t>(dim_), 0.0);
    diag_reg_.assign(static_cast<std::size_t>(dim_), 0.0);

    // AMD ordering of the pattern, then LDL symbolic analysis (elimination tree, column counts).
    perm_.assign(static_cast<std::size_t>(dim_), 0);
    pinv_.assign(static_cast<std::size_t>(dim_), 0);
    double control[AMD_CONTROL];
    double info[AMD_INFO];
    amd_defaults(control);
    const int amd_status = amd_order(dim_, Kp_.data(), Ki_.data(), perm_.data(), control, info);
    if (dim_ > 0 && amd_status != AMD_OK && amd_status != AMD_OK_BUT_JUMBLED)
        throw std::runtime_error("AMD ordering of the KKT matrix failed");
    const auto d = static_cast<std::size_t>(dim_);
    Lp_.assign(d + 1, 0);
    parent_.assign(d, 0);
    lnz_.assign(d, 0);
    flag_.assign(d, 0);
    pattern_.assign(d, 0);
    D_.assign(d, 0.0);
    work_.assign(d, 0.0);
    ldl_symbolic(dim_, Kp_.data(), Ki_.data(), Lp_.data(), parent_.data(), lnz_.data(), flag_.data(),
                 perm_.data(), pinv_.data());
    Li_.assign(static_cast<std::size_t>(std::max(1, Lp_[d])), 0);
    Lx_.assign(static_cast<std::size_t>(std::max(1, Lp_[d])), 0.0);
    scratch_.resize(dim_);
}

int KktSystem::numeric() {
    for (int j = 0; j < dim_; ++j) {
        const auto k = static_cast<std::size_t>(j);
        values_[static_cast<std::size_t>(diag_pos_[k])] = diag_unreg_[k] + diag_reg_[k];
    }
    const int done = ldl_numeric(dim_, Kp_.data(), Ki_.data(), values_.data(), Lp_.data(), parent_.data(),
                                 lnz_.data(), Li_.data(), Lx_.data(), D_.data(), work_.data(), pattern_.data(),
                                 flag_.data(), perm_.data(), pinv_.data());
    // done < dim_: exact zero pivot at permuted position `done`; later pivots were not computed.
    return done;
}

bool KktSystem::factor(const Vector& theta, double delta, double rho) {
    const int N = num_primal_;
    // Tiny is measured against the data (H and M), not against θ, which grows without bound as the
    // iterates approach active bounds.
    double max_entry = 1.0;
    for (double v : base_) max_entry = std::max(max_entry, std::abs(v));
    for (int j = 0; j < dim_; ++j) {
        const auto k = static_cast<std::size_t>(j);
        diag_unreg_[k] = j < N ? base_[static_cast<std::size_t>(diag_pos_[k])] + theta[j] : 0.0;
        diag_reg_[k] = j < N ? delta : -rho;
    }
    const double tiny = pivot_threshold_ * max_entry;
    for (int attempt = 0; attempt <= kMaxPivotRepairs; ++attempt) {
        const int done = numeric();
        bool ok = done == dim_;
        for (int k = 0; k < std::min(done + 1, dim_); ++k) {
            const int j = perm_[static_cast<std::size_t>(k)];
            const bool primal = j < N;
            const double pivot = D_[static_cast<std::size_t>(k)];
            const bool right_sign = primal ? pivot > tiny : pivot < -tiny;
            if (!std::isfinite(pivot) || !right_sign) {
                // Raise the regularisation of this row (keeping its sign) and refactorise.
                auto& r = diag_reg_[static_cast<std::size_t>(j)];
                const double grown = std::max(std::abs(r) * kRepairGrowth, std::max(1e-8, tiny * kRepairGrowth));
                r = primal ? grown : -grown;
                ok = false;
            }
        }
        if (ok) return true;
        ++extra_factorizations_;
    }
    return false;
}

void KktSystem::apply(const Vector& x, Vector& out, bool regularized) const {
    out.setZero(dim_);
    for (int j = 0; j < dim_; ++j) {
        const auto k = static_cast<std::size_t>(j);
        for (int p = Kp_[k]; p < Kp_[k + 1]; ++p) {
            const auto pp = static_cast<std::size_t>(p);
            if (Ki_[pp] == j) continue;
            out[Ki_[pp]] += base_[pp] * x[j];
        }
        out[j] += (diag_unreg_[k] + (regularized ? diag_reg_[k] : 0.0)) * x[j];
    }
}

void KktSystem::solve_factors(Vector& x) {
    Vector& b = scratch_;
    ldl_perm(dim_, b.data(), x.data(), perm_.data());
    ldl_lsolve(dim_, b.data(), Lp_.data(), Li_.data(), Lx_.data());
    ldl_dsolve(dim_, b.data(), D_.data());
    ldl_ltsolve(dim_, b.data(), Lp_.data(), Li_.data(), Lx_.data());
    ldl_permt(dim_, x.data(), b.data(), perm_.data());
}

double KktSystem::solve(const Vector& rhs, Vector& x) {
    x = rhs;
    solve_factors(x);
    Vector residual(dim_);
    Vector correction(dim_);
    apply(x, residual, /*regularized=*/false);
    residual = rhs - residual;
    double best = residual.lpNorm<Eigen::Infinity>();
    const double target = 1e-15 * std::max(1.0, rhs.lpNorm<Eigen::Infinity>());
    Vector best_x = x;
    for (int step = 0; step < max_refinement_steps_ && best > target; ++step) {
        correction = residual;
        solve_factors(correction);
        x += correction;
        apply(x, residual, /*regularized=*/false);
        residual = rhs - residual;
        const double norm = residual.lpNorm<Eigen::Infinity>();
        if (!(norm < best)) break;  // stalled or diverging (singular K₀): keep the best
        if (norm > 0.9 * best) {    // barely improving: accept it and stop
            best = norm;
            best_x = x;
            break;
        }
        best = norm;
        best_x = x;
    }
    x = best_x;
    return best;
}

}  // namespace magmpc::reference::detail
