// Google Benchmark of a generated solver (host build) on shared/BENCHMARK.md's closed-loop sequences E (the
// circle, 40 QPs) and H (the square, 60 QPs), solved in order with warm start as on the board (set reference and
// obstacles, solve, command).
//
//   bench_NAME [--benchmark_repetitions=5]
//
// Compiled once per generated solver (MAGMPC_CC_HEADER, MAGMPC_CC_DESCRIPTOR, MAGMPC_CC_SPEC).
#include <benchmark/benchmark.h>

#include "generated_binding.h"
#include "instances.h"
#include "magmpc/reference/reference_solver.h"

namespace {

using namespace magmpc::crosscheck;
using D = Descriptor;
using Real = D::real;

/// The reference solver's first input (so the sequence's QPs do not depend on the solver measured).
Pose exact_command(const ProblemSpec& spec, const Instance& in) {
    const HostQp host = build_host_qp(spec, in);
    const auto r = magmpc::reference::solve(host.qp);
    return Pose{host.u_ref[0] + r.x[0], host.u_ref[1] + r.x[1], 0.0};
}

const Sequence& sequence(bool hard) {
    static const ProblemSpec spec = read_problem_spec(MAGMPC_CC_SPEC);
    static const Sequence easy = benchmark_sequence(spec, [](const Instance& in) { return exact_command(spec, in); });
    static const Sequence square = hard_sequence(spec, [](const Instance& in) { return exact_command(spec, in); });
    return hard ? square : easy;
}

/// The board's replan: reference, obstacles, solve, command.
void replan(D::workspace& ws, const Instance& in, Real u[2], D::info& info) {
    constexpr int N = D::N;
    Real xr[N + 1], yr[N + 1], tr[N + 1], cx[4], cy[4], r[4];
    for (std::size_t k = 0; k <= N; ++k) {
        xr[k] = static_cast<Real>(in.reference[k][0]);
        yr[k] = static_cast<Real>(in.reference[k][1]);
        tr[k] = static_cast<Real>(in.reference[k][2]);
    }
    const int n = static_cast<int>(std::min<std::size_t>(in.obstacles.size(), 4));
    for (int j = 0; j < n; ++j) {
        cx[j] = static_cast<Real>(in.obstacles[static_cast<std::size_t>(j)][0]);
        cy[j] = static_cast<Real>(in.obstacles[static_cast<std::size_t>(j)][1]);
        r[j] = static_cast<Real>(in.obstacles[static_cast<std::size_t>(j)][2]);
    }
    const Real state[3] = {static_cast<Real>(in.state[0]), static_cast<Real>(in.state[1]), static_cast<Real>(in.state[2])};
    D::set_reference(&ws, xr, yr, tr);
    D::set_obstacles(&ws, n, cx, cy, r);
    D::solve(&ws, state, &info);
    D::get_command(&ws, u);
}

/// One iteration = one QP of the sequence (cycling through it with warm start).
void run(benchmark::State& state, bool hard) {
    static D::workspace ws;
    D::init(&ws, nullptr);
    const auto& seq = sequence(hard);
    std::size_t t = 0;
    long iterations = 0, qps = 0;
    for (auto _ : state) {
        if (t == seq.steps.size()) {
            t = 0;
            D::init(&ws, nullptr);
        }
        Real u[2];
        D::info info;
        replan(ws, seq.steps[t++], u, info);
        benchmark::DoNotOptimize(u[0]);
        iterations += info.iterations;
        ++qps;
    }
    state.counters["iterations_per_qp"] = static_cast<double>(iterations) / static_cast<double>(qps);
}

// The solver's own sequence: E for the E problem's spec, H for H's (MAGMPC_BENCH_HARD).
void BM_sequence(benchmark::State& state) { run(state, MAGMPC_BENCH_HARD != 0); }

}  // namespace

BENCHMARK(BM_sequence)->Name(MAGMPC_CC_HEADER)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
