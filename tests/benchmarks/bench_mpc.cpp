// Google Benchmark of a generated solver (host build) on shared/BENCHMARK.md's closed-loop sequence:
// 40 QPs solved in order with warm start, as on the board (set reference and obstacles, solve, command).
//
//   bench_NAME [--benchmark_repetitions=5]
//
// Compiled once per generated solver (MAGMPC_CC_PREFIX, MAGMPC_CC_UPPER, MAGMPC_CC_HEADER, MAGMPC_CC_SPEC).
#include <benchmark/benchmark.h>

#include "generated_solver.h"
#include "instances.h"
#include "magmpc/reference/reference_solver.h"

namespace {

using namespace magmpc::crosscheck;

/// The 40 QPs of the sequence, driven by the reference solver's exact inputs (so the QPs are fixed).
const Sequence& sequence() {
    static const Sequence seq = [] {
        const auto spec = read_problem_spec(MAGMPC_CC_SPEC);
        return benchmark_sequence(spec, [&](const Instance& in) {
            const HostQp host = build_host_qp(spec, in);
            const auto r = magmpc::reference::solve(host.qp);
            return Pose{host.u_ref[0] + r.x[0], host.u_ref[1] + r.x[1], 0.0};
        });
    }();
    return seq;
}

void replan(CC(_workspace) & ws, const Instance& in, Real u[2], CC(_info) & info) {
    solve_generated(ws, in, info);
    CC(_get_command)(&ws, u);
}

/// One iteration = one QP of the sequence (cycling through the 40 with warm start).
void BM_Replan(benchmark::State& state) {
    static CC(_workspace) ws;
    CC(_init)(&ws, nullptr);
    const auto& seq = sequence();
    std::size_t t = 0;
    long iterations = 0, qps = 0;
    for (auto _ : state) {
        if (t == seq.steps.size()) {
            t = 0;
            CC(_init)(&ws, nullptr);
        }
        Real u[2];
        CC(_info) info;
        replan(ws, seq.steps[t++], u, info);
        benchmark::DoNotOptimize(u[0]);
        iterations += info.iterations;
        ++qps;
    }
    state.counters["admm_iterations_per_qp"] = static_cast<double>(iterations) / static_cast<double>(qps);
}

}  // namespace

BENCHMARK(BM_Replan)->Name(MAGMPC_CC_HEADER)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
