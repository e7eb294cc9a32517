// A random instance of an affine ltv problem with references, for the tests that drive a generated linear solver
// directly (test_linear_problem.cpp, test_coupled_rows.cpp): the same data as the solver's arrays and as the
// host model's LinearInstance.
#pragma once

#include <random>

#include "linear_qp_model.h"

namespace magmpc::crosscheck {

template <int N, int NX, int NU>
struct AffineCase {
    LinearInstance in;
    double A[N][NX][NX], B[N][NX][NU], c[N][NX], xr[N + 1][NX], ur[N][NU], x0[NX], u_prev[NU];
};

/// A_k = I + U(−0.1, 0.1), B_k = U(−1, 1)·b_scale, c_k = U(−0.2, 0.2); references x_r = U(−3, 3) (far off: the rows
/// bind), u_r = U(−1, 1)·u_ref_scale; x_0 = U(−1, 1)·x0_scale; the input in force U(−0.6, 0.6).
template <int N, int NX, int NU>
void draw_affine_case(std::mt19937& rng, double b_scale, double u_ref_scale, double x0_scale, AffineCase<N, NX, NU>& k) {
    std::uniform_real_distribution<double> small(-0.2, 0.2), unit(-1, 1), state(-3, 3);
    for (int s = 0; s < N; ++s) {
        Eigen::MatrixXd A = Eigen::MatrixXd::Identity(NX, NX), B(NX, NU);
        Eigen::VectorXd c(NX);
        for (int i = 0; i < NX; ++i) {
            for (int j = 0; j < NX; ++j) A(i, j) += 0.5 * small(rng);
            for (int j = 0; j < NU; ++j) B(i, j) = unit(rng) * b_scale;
            c[i] = small(rng);
        }
        for (int i = 0; i < NX; ++i) {
            for (int j = 0; j < NX; ++j) k.A[s][i][j] = A(i, j);
            for (int j = 0; j < NU; ++j) k.B[s][i][j] = B(i, j);
            k.c[s][i] = c[i];
        }
        k.in.A.push_back(A);
        k.in.B.push_back(B);
        k.in.c.push_back(c);
    }
    for (int s = 0; s <= N; ++s) {
        Eigen::VectorXd r(NX), u(NU);
        for (int i = 0; i < NX; ++i) k.xr[s][i] = r[i] = state(rng);
        k.in.x_ref.push_back(r);
        if (s < N) {
            for (int i = 0; i < NU; ++i) k.ur[s][i] = u[i] = u_ref_scale * unit(rng);
            k.in.u_ref.push_back(u);
        }
    }
    k.in.x0 = Eigen::VectorXd(NX);
    for (int i = 0; i < NX; ++i) k.x0[i] = k.in.x0[i] = x0_scale * unit(rng);
    k.in.u_prev = Eigen::VectorXd(NU);
    for (int i = 0; i < NU; ++i) k.u_prev[i] = (*k.in.u_prev)[i] = 0.6 * unit(rng);
}

/// The case into a generated solver (descriptor D: set_dynamics, set_affine, set_reference, set_previous_input);
/// the first return code that is not MAGMPC_OK, or MAGMPC_OK.
template <class D, int N, int NX, int NU>
int set_affine_case(typename D::workspace* ws, const AffineCase<N, NX, NU>& k) {
    int rc = D::set_dynamics(ws, k.A, k.B);
    if (rc == MAGMPC_OK) rc = D::set_affine(ws, k.c);
    if (rc == MAGMPC_OK) rc = D::set_reference(ws, k.xr, k.ur);
    if (rc == MAGMPC_OK) rc = D::set_previous_input(ws, k.u_prev);
    return rc;
}

}  // namespace magmpc::crosscheck
