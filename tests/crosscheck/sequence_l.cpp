// Sequence L of shared/BENCHMARK.md for one generated tracking solver (MAGMPC_CC_HEADER, MAGMPC_CC_DESCRIPTOR,
// MAGMPC_CC_SPEC): the bead tracks H's square inside the diamond for `--steps` QPs. Each QP is written again
// in the original variables by the harness's host model (linear_qp_model.h: references as linear terms, the
// diamond as general rows with slacks) and solved by the reference solver, certified by an independent KKT
// test; the plant moves by that exact solution's first input, so the sequence does not depend on the solver
// checked. The generated solver solves the same QPs warm, in order; its inputs are compared with U*.
// Prints one table row (markdown: name, N, precision, QPs solved, worst ‖U − U*‖∞ and its step, worst relative
// objective gap, worst hard-row violation, iterations median / p90 / max, QPs with ≥ 1 / ≥ 3 active rows at U*,
// most active rows, QPs with a violated diamond row, the reference's KKT residual) and exits 1 when a status is
// not `solved` or a figure exceeds its bound (--tol, --gap, --violation).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "instances.h"
#include "linear_qp_model.h"
#include "linear_target_run.h"
#include MAGMPC_CC_HEADER

namespace cc = magmpc::crosscheck;
using D = MAGMPC_CC_DESCRIPTOR;
using Real = D::real;

namespace {

struct Options {
    int steps = 400;
    double tol = 1e-4;   // ‖U − U*‖∞
    double gap = 1e-6;   // (J(U) − J*) / max(1, |J*|)
    double violation = 1e-6;  // of the hard rows by U rolled out
    std::string qemu;         // the solver's M4F program: the same QPs on the target too
    double ratio = 3.0;       // the target's max / median instructions
};

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
        if (a == "--steps" && v) o.steps = std::atoi(argv[++i]);
        else if (a == "--tol" && v) o.tol = std::atof(argv[++i]);
        else if (a == "--gap" && v) o.gap = std::atof(argv[++i]);
        else if (a == "--violation" && v) o.violation = std::atof(argv[++i]);
        else if (a == "--qemu" && v) o.qemu = argv[++i];
        else if (a == "--ratio" && v) o.ratio = std::atof(argv[++i]);
        else {
            std::fprintf(stderr, "usage: %s [--steps N] [--tol X] [--gap X] [--violation X] [--qemu ELF [--ratio X]]\n", argv[0]);
            std::exit(2);
        }
    }
    return o;
}

/// The square's position and the side's velocity at time t (H's square: hard_reference's pose and speed).
Eigen::VectorXd square_state(double t) {
    const cc::Pose p = cc::hard_reference(t);
    const double speed = cc::hard_reference_speed(t);
    Eigen::VectorXd x(4);
    x << p[0], p[1], speed * std::cos(p[2]), speed * std::sin(p[2]);
    return x;
}

/// The host QP's objective at inputs U, the states rolled out and each soft row's slack its violation.
double objective(const cc::LinearQp& host, const cc::LinearInstance& in, const Eigen::VectorXd& U) {
    const int N = host.N;
    Eigen::VectorXd z = Eigen::VectorXd::Zero(host.qp.num_variables());
    z.head(host.nu * N) = U;
    z.segment(host.nu * N, host.nx * N) = cc::rollout(host, in, U);
    int slack = (host.nu + host.nx) * N;
    for (const auto& r : host.rows)
        if (r.weight > 0) z[slack++] = std::max({0.0, z[r.index] - r.hi, r.lo - z[r.index]});
    for (const auto& r : host.general_rows) {
        if (!(r.weight > 0)) continue;
        double v = 0;
        for (const auto& [j, a] : r.terms) v += a * z[j];
        z[slack++] = std::max({0.0, v - r.hi, r.lo - v});
    }
    return 0.5 * z.dot(host.qp.P * z) + host.qp.q.dot(z);
}

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(std::min<double>(static_cast<double>(v.size()) - 1, std::floor(p * static_cast<double>(v.size() - 1) + 0.5)))];
}

}  // namespace

int main(int argc, char** argv) {
    static_assert(D::NX == 4 && D::NU == 2, "sequence L is the planar bead: 4 states, 2 inputs");
    const Options opt = parse(argc, argv);
    const cc::ProblemSpec spec = cc::read_problem_spec(MAGMPC_CC_SPEC);
    constexpr int N = D::N;
    static D::workspace ws;
    if (D::init(&ws, nullptr) != 0) return 1;
    const Eigen::MatrixXd A = cc::to_eigen(spec.A), B = cc::to_eigen(spec.B);
    Eigen::VectorXd x(4);
    x << -1.2, -1.5, 0.0, 0.0;
    int not_solved = 0, beyond = 0, with_active = 0, with_three = 0, diamond_violated = 0, most_active = 0;
    double worst = 0, worst_kkt = 0, worst_gap = 0, worst_violation = 0;
    int worst_step = -1;
    std::vector<double> iterations;
    std::vector<cc::LinearInstance> instances;
    std::vector<Eigen::VectorXd> optima;
    for (int t = 0; t < opt.steps; ++t) {
        cc::LinearInstance in;
        in.A.assign(N, A);
        in.B.assign(N, B);
        in.x0 = x;
        for (int k = 0; k <= N; ++k) in.x_ref.push_back(square_state((t + k) * spec.sample_time));
        const cc::LinearQp host = cc::build_linear_qp(spec, in);
        const cc::LinearReference ref = cc::solve_linear_reference(spec, host);
        if (ref.result.status != magmpc::reference::Status::kSolved) {
            std::fprintf(stderr, "step %d: the reference solver did not solve the QP\n", t);
            return 1;
        }
        const Eigen::VectorXd& zs = ref.result.x;
        worst_kkt = std::max(worst_kkt, cc::kkt_residual(host.qp, zs, 1e-6));
        // Active-set statistics at U*: box rows and hard general rows within 1e-6 of a bound; soft rows beyond.
        int active = 0, violated = 0;
        for (const auto& r : host.rows)
            active += std::min(std::abs(zs[r.index] - r.lo), std::abs(zs[r.index] - r.hi)) <= 1e-6 ? 1 : 0;
        for (const auto& r : host.general_rows) {
            double v = 0;
            for (const auto& [j, a] : r.terms) v += a * zs[j];
            active += v >= r.hi - 1e-6 || v <= r.lo + 1e-6 ? 1 : 0;
            violated += v > r.hi + 1e-6 ? 1 : 0;
        }
        with_active += active >= 1;
        with_three += active >= 3;
        diamond_violated += violated > 0;
        most_active = std::max(most_active, active);

        Real xr[N + 1][4], x0[4];
        for (int k = 0; k <= N; ++k)
            for (int i = 0; i < 4; ++i) xr[k][i] = static_cast<Real>(in.x_ref[static_cast<std::size_t>(k)][i]);
        for (int i = 0; i < 4; ++i) x0[i] = static_cast<Real>(x[i]);
        D::info info{};
        if (D::set_reference(&ws, xr, nullptr) != 0 || D::solve(&ws, x0, &info) != 0) {
            std::fprintf(stderr, "step %d: the generated solver refused the instance\n", t);
            return 1;
        }
        Real xs[N + 1][4], us[N][2];
        D::get_trajectory(&ws, xs, us);
        double err = 0;
        for (int k = 0; k < N; ++k)
            for (int i = 0; i < 2; ++i) err = std::max(err, std::abs(static_cast<double>(us[k][i]) - zs[2 * k + i]));
        {
            Eigen::VectorXd U(2 * N);
            for (int k = 0; k < N; ++k)
                for (int i = 0; i < 2; ++i) U[2 * k + i] = static_cast<double>(us[k][i]);
            const double gap = (objective(host, in, U) - objective(host, in, zs.head(2 * N))) /
                               std::max(1.0, std::abs(ref.result.objective));
            worst_gap = std::max(worst_gap, gap);
            worst_violation = std::max(worst_violation, cc::linear_violation(spec, host, in, U));
        }
        if (info.status != MAGMPC_STATUS_SOLVED) ++not_solved;
        if (err > opt.tol) ++beyond;
        if (err > worst) {
            worst = err;
            worst_step = t;
        }
        iterations.push_back(info.iterations);
        instances.push_back(in);
        optima.push_back(zs.head(2 * N));
        x = A * x + B * zs.head(2);
    }
    fmt::print("| {} | {} | {} | {} | {:.2g} (step {}) | {:.1e} | {:.1e} | {} / {} / {} | {} / {} | {} | {} | {:.1e} |\n", D::name, N,
               sizeof(Real) == 4 ? "float32" : "float64", opt.steps - not_solved, worst, worst_step, worst_gap, worst_violation,
               percentile(iterations, 0.5), percentile(iterations, 0.9), percentile(iterations, 1.0), with_active,
               with_three, most_active, diamond_violated, worst_kkt);
    bool target_ok = true;
    if (!opt.qemu.empty()) {  // the same QPs, warm and in order, on the M4F (QEMU -icount)
        std::vector<cc::TargetStep> steps;
        for (std::size_t t = 0; t < instances.size(); ++t) steps.push_back({&instances[t], t == 0});
        const auto results = cc::run_linear_on_target(opt.qemu, D::name, N, 4, 2, steps);
        if (results.size() != instances.size()) {
            std::fprintf(stderr, "the target run failed\n");
            return 1;
        }
        std::vector<double> instructions, target_iterations;
        int target_not_solved = 0, target_beyond = 0, target_step = -1;
        double target_worst = 0, target_gap = 0;
        for (std::size_t t = 0; t < results.size(); ++t) {
            const auto& g = results[t];
            const double err = (g.U - optima[t]).lpNorm<Eigen::Infinity>();
            const cc::LinearQp host = cc::build_linear_qp(spec, instances[t]);
            target_gap = std::max(target_gap, (objective(host, instances[t], g.U) - objective(host, instances[t], optima[t])) /
                                                  std::max(1.0, std::abs(objective(host, instances[t], optima[t]))));
            if (g.rc != 0 || g.status != MAGMPC_STATUS_SOLVED) ++target_not_solved;
            if (err > opt.tol) ++target_beyond;
            if (err > target_worst) {
                target_worst = err;
                target_step = static_cast<int>(t);
            }
            instructions.push_back(g.instructions);
            target_iterations.push_back(g.iterations);
        }
        const double median = percentile(instructions, 0.5), top = percentile(instructions, 1.0);
        fmt::print("| {} (M4F) | {} | float32 | {} | {:.2g} (step {}) | {:.1e} | — | {} / {} / {} | instructions {:.0f} / {:.0f} / {:.0f}, max/median {:.2f} |\n",
                   D::name, N, opt.steps - target_not_solved, target_worst, target_step, target_gap,
                   percentile(target_iterations, 0.5), percentile(target_iterations, 0.9), percentile(target_iterations, 1.0), median,
                   percentile(instructions, 0.9), top, top / median);
        target_ok = target_not_solved == 0 && target_beyond == 0 && target_gap <= opt.gap && top <= opt.ratio * median;
        if (!target_ok)
            std::fprintf(stderr, "target: %d not solved, %d beyond %.1e (worst %.3g at step %d), gap %.2e, max/median %.2f\n",
                         target_not_solved, target_beyond, opt.tol, target_worst, target_step, target_gap, top / median);
    }
    if (!target_ok) return 1;
    if (not_solved || beyond || worst_gap > opt.gap || worst_violation > opt.violation) {
        std::fprintf(stderr, "%d QPs not solved, %d beyond %.1e of U* (worst %.3g at step %d), objective gap %.2e (bound %.1e), "
                     "hard-row violation %.2e (bound %.1e)\n", not_solved, beyond, opt.tol, worst, worst_step, worst_gap, opt.gap,
                     worst_violation, opt.violation);
        return 1;
    }
    return 0;
}
