// Binds one generated solver, chosen at compile time by MAGMPC_CC_HEADER ("NAME.h"), MAGMPC_CC_DESCRIPTOR (its
// descriptor type, NAME_descriptor) and MAGMPC_CC_SPEC (its spec), to the harness's interface (solver_binding.h):
// magmpc::crosscheck::GeneratedSolver and generated_traits(). The descriptor's model says which interface it
// implements.
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include "solver_binding.h"
#include MAGMPC_CC_HEADER

namespace magmpc::crosscheck {

template <class D>
SolverTraits traits_of() {
    SolverTraits t;
    t.header = MAGMPC_CC_HEADER;
    t.name = D::name;
    t.spec = MAGMPC_CC_SPEC;
    t.model = D::model;
    t.method = D::method;
    t.float32 = sizeof(typename D::real) == sizeof(float);
    t.N = D::N;
    t.NX = D::NX;
    t.NU = D::NU;
    if constexpr (D::model == MAGMPC_MODEL_UNICYCLE) t.max_obstacles = D::max_obstacles;
    return t;
}

template <class Info>
void copy_info(const Info& info, SolveInfo& out) {
    out.status = info.status;
    out.iterations = info.iterations;
    out.primal_residual = static_cast<double>(info.primal_residual);
    out.dual_residual = static_cast<double>(info.dual_residual);
    out.objective = static_cast<double>(info.objective);
}

template <class D>
class GeneratedUnicycle final : public UnicycleSolver {
    using Real = typename D::real;

public:
    void init() override { D::init(&ws_, nullptr); }

    int solve(const Instance& in, SolveInfo& out, std::vector<double>& U, std::array<double, 2>& command) override {
        constexpr int N = D::N;
        Real xr[N + 1], yr[N + 1], tr[N + 1];
        for (std::size_t k = 0; k <= N; ++k) {
            xr[k] = static_cast<Real>(in.reference[k][0]);
            yr[k] = static_cast<Real>(in.reference[k][1]);
            tr[k] = static_cast<Real>(in.reference[k][2]);
        }
        std::vector<Real> cx, cy, r;
        for (const auto& o : in.obstacles) {
            cx.push_back(static_cast<Real>(o[0]));
            cy.push_back(static_cast<Real>(o[1]));
            r.push_back(static_cast<Real>(o[2]));
        }
        cx.push_back(0);  // never empty
        cy.push_back(0);
        r.push_back(0);
        typename D::info info{};
        info.status = -1;
        int rc = D::set_reference(&ws_, xr, yr, tr);
        if (rc == 0) rc = D::set_obstacles(&ws_, static_cast<int>(in.obstacles.size()), cx.data(), cy.data(), r.data());
        const Real state[3] = {static_cast<Real>(in.state[0]), static_cast<Real>(in.state[1]), static_cast<Real>(in.state[2])};
        Real previous[2] = {0, 0};
        if (in.previous_input) {
            previous[0] = static_cast<Real>((*in.previous_input)[0]);
            previous[1] = static_cast<Real>((*in.previous_input)[1]);
        }
        if (rc == 0) rc = D::set_previous_input(&ws_, in.previous_input ? previous : nullptr);
        if (rc == 0) rc = D::solve(&ws_, state, &info);
        copy_info(info, out);
        Real x[N + 1][3], u[N][2], c[2];
        D::get_trajectory(&ws_, x, u);
        D::get_command(&ws_, c);
        U.assign(2 * N, 0.0);
        for (int k = 0; k < N; ++k)
            for (int i = 0; i < 2; ++i) U[static_cast<std::size_t>(2 * k + i)] = static_cast<double>(u[k][i]);
        command = {static_cast<double>(c[0]), static_cast<double>(c[1])};
        return rc;
    }

    typename D::workspace & workspace() { return ws_; }

private:
    static inline typename D::workspace ws_;  // static, as on the board
};

template <class D>
class GeneratedLinear final : public LinearSolver {
    using Real = typename D::real;

public:
    void init() override { D::init(&ws_, nullptr); }

    int solve(const LinearInstance& in, SolveInfo& out, Eigen::VectorXd& U, std::vector<double>& input) override {
        constexpr int N = D::N, NX = D::NX, NU = D::NU;
        auto bound = [](double v) {
            return static_cast<Real>(std::isinf(v) ? (v > 0 ? MAGMPC_NO_BOUND : -MAGMPC_NO_BOUND) : v);
        };
        int rc = 0;
        if constexpr (D::model == MAGMPC_MODEL_LTV) {
            static Real A[N][NX][NX], B[N][NX][NU];
            for (int k = 0; k < N; ++k)
                for (int i = 0; i < NX; ++i) {
                    for (int j = 0; j < NX; ++j) A[k][i][j] = static_cast<Real>(in.A[static_cast<std::size_t>(k)](i, j));
                    for (int j = 0; j < NU; ++j) B[k][i][j] = static_cast<Real>(in.B[static_cast<std::size_t>(k)](i, j));
                }
            rc = D::set_dynamics(&ws_, A, B);
        }
        if (rc == 0 && in.bounds) {
            static Real ul[N][NU], uh[N][NU], xl[N][NX], xh[N][NX];
            for (std::size_t k = 0; k < static_cast<std::size_t>(N); ++k) {
                for (std::size_t i = 0; i < static_cast<std::size_t>(NU); ++i) {
                    ul[k][i] = bound(in.bounds->u_lo[k][i]);
                    uh[k][i] = bound(in.bounds->u_hi[k][i]);
                }
                for (std::size_t i = 0; i < static_cast<std::size_t>(NX); ++i) {
                    xl[k][i] = bound(in.bounds->x_lo[k][i]);
                    xh[k][i] = bound(in.bounds->x_hi[k][i]);
                }
            }
            rc = D::set_bounds(&ws_, ul, uh, xl, xh);
        }
        if (rc == 0) {  // every linear solver has it (without rate terms it changes nothing)
            Real up[NU];
            for (int i = 0; i < NU; ++i) up[i] = in.u_prev ? static_cast<Real>((*in.u_prev)[i]) : Real(0);
            rc = D::set_previous_input(&ws_, in.u_prev ? up : nullptr);
        }
        typename D::info info{};
        info.status = -1;
        Real x0[NX];
        for (int i = 0; i < NX; ++i) x0[i] = static_cast<Real>(in.x0[i]);
        if (rc == 0) rc = D::solve(&ws_, x0, &info);
        copy_info(info, out);
        Real u0[NU];
        D::get_input(&ws_, u0);
        input.assign(u0, u0 + NU);
        Real x[N + 1][NX], u[N][NU];
        D::get_trajectory(&ws_, x, u);
        U.resize(N * NU);
        for (int k = 0; k < N; ++k)
            for (int i = 0; i < NU; ++i) U[NU * k + i] = static_cast<double>(u[k][i]);
        return rc;
    }

private:
    static inline typename D::workspace ws_;
};

using Descriptor = MAGMPC_CC_DESCRIPTOR;
using GeneratedSolver =
    std::conditional_t<Descriptor::model == MAGMPC_MODEL_UNICYCLE, GeneratedUnicycle<Descriptor>, GeneratedLinear<Descriptor>>;
inline SolverTraits generated_traits() { return traits_of<Descriptor>(); }

}  // namespace magmpc::crosscheck
