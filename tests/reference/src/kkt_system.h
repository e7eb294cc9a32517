// The regularised quasi-definite KKT system of the interior-point method,
//
//   K = | H + diag(θ) + δ·I      Mᵀ   |      (N primal rows: pivots must be positive)
//       |        M            -ρ·I    |      (m dual rows: pivots must be negative)
//
// factorised as L D Lᵀ with SuiteSparse: AMD fill-reducing ordering and LDL's symbolic analysis once per
// problem (the pattern never changes), LDL's numeric factorisation once per iteration. Wrong-signed or tiny
// pivots raise the regularisation of exactly those rows and refactorise; every solve is refined against the
// unregularised matrix (δ = ρ = 0, θ kept).
#pragma once

#include <vector>

#include "magmpc/reference/qp_problem.h"

namespace magmpc::reference::detail {

class KktSystem {
public:
    /// H: N×N symmetric (both triangles), M: m×N. The pattern of K is fixed here.
    KktSystem(const SparseMatrix& H, const SparseMatrix& M, double pivot_threshold, int max_refinement_steps);

    /// Numeric factorisation of K with diagonal θ ≥ 0 on the primal block and static regularisation
    /// delta (primal) and rho (dual). Returns false when no acceptable factorisation was found.
    bool factor(const Vector& theta, double delta, double rho);

    /// Solves K₀ x = rhs, K₀ the unregularised matrix of the last factor(), by the regularised factors and
    /// iterative refinement. Returns the final residual ‖rhs − K₀ x‖∞.
    double solve(const Vector& rhs, Vector& x);

    int dimension() const { return dim_; }
    int extra_factorizations() const { return extra_factorizations_; }

private:
    int numeric();  // one LDL numeric pass; returns how many pivots were computed before a zero one
    void apply(const Vector& x, Vector& out, bool regularized) const;  // out = K x
    void solve_factors(Vector& x);            // x ← (L D Lᵀ)⁻¹ x in place (with the permutation)

    int num_primal_;
    int dim_;
    int max_refinement_steps_;
    double pivot_threshold_;
    std::vector<int> Kp_, Ki_;      // full symmetric pattern, CSC, diagonal present in every column
    std::vector<double> base_;      // values of H and M in that pattern (diagonal of H included)
    std::vector<double> values_;    // values being factorised
    std::vector<int> diag_pos_;     // position of K(j,j) in Ki_/values_
    std::vector<double> diag_unreg_;  // diagonal of K₀ (H_jj + θ_j, or 0)
    std::vector<double> diag_reg_;    // signed regularisation per row currently in use
    // AMD permutation and LDL storage.
    std::vector<int> perm_, pinv_;
    std::vector<int> Lp_, parent_, lnz_, flag_, Li_, pattern_;
    std::vector<double> Lx_, D_, work_;
    Vector scratch_;  // permuted right-hand side of the triangular solves
    int extra_factorizations_ = 0;
};

}  // namespace magmpc::reference::detail
