// Google Benchmark of a generated solver (host build) on shared/BENCHMARK.md's closed-loop sequence:
// 40 QPs solved in order with warm start, as on the board (set reference and obstacles, solve, command).
//
//   bench_NAME [--benchmark_repetitions=5]
//
// Compiled once per generated solver (MAGMPC_CC_PREFIX, MAGMPC_CC_UPPER, MAGMPC_CC_HEADER, MAGMPC_CC_SPEC).
#include <benchmark/benchmark.h>

#include "host_qp_model.h"
#include "instances.h"
#include "magmpc/reference/reference_solver.h"
#include MAGMPC_CC_HEADER

#define CC_CAT2(a, b) a##b
#define CC_CAT(a, b) CC_CAT2(a, b)
#define CC(name) CC_CAT(MAGMPC_CC_PREFIX, name)
#define CCU(name) CC_CAT(MAGMPC_CC_UPPER, name)

namespace {

using namespace magmpc::crosscheck;
using Real = CC(_real);

/// The 40 QPs of the sequence, driven by the reference solver's exact inputs (so the QPs are fixed).
const Sequence& sequence() {
    static const Sequence seq = [] {
        const auto spec = magmpc::gen::load_spec(MAGMPC_CC_SPEC);
        return benchmark_sequence(spec, [&](const Instance& in) {
            const HostQp host = build_host_qp(spec, in);
            const auto r = magmpc::reference::solve(host.qp);
            return Pose{host.u_ref[0] + r.x[0], host.u_ref[1] + r.x[1], 0.0};
        });
    }();
    return seq;
}

void replan(CC(_workspace) & ws, const Instance& in, Real u[2], CC(_info) & info) {
    Real xr[CCU(_N) + 1], yr[CCU(_N) + 1], tr[CCU(_N) + 1];
    for (int k = 0; k <= CCU(_N); ++k) {
        xr[k] = static_cast<Real>(in.reference[static_cast<std::size_t>(k)][0]);
        yr[k] = static_cast<Real>(in.reference[static_cast<std::size_t>(k)][1]);
        tr[k] = static_cast<Real>(in.reference[static_cast<std::size_t>(k)][2]);
    }
    Real cx[4], cy[4], r[4];
    const int count = static_cast<int>(in.obstacles.size());
    for (int j = 0; j < count; ++j) {
        cx[j] = static_cast<Real>(in.obstacles[static_cast<std::size_t>(j)][0]);
        cy[j] = static_cast<Real>(in.obstacles[static_cast<std::size_t>(j)][1]);
        r[j] = static_cast<Real>(in.obstacles[static_cast<std::size_t>(j)][2]);
    }
    const Real state[3] = {static_cast<Real>(in.state[0]), static_cast<Real>(in.state[1]), static_cast<Real>(in.state[2])};
    CC(_set_reference)(&ws, xr, yr, tr);
    CC(_set_obstacles)(&ws, count, cx, cy, r);
    CC(_solve)(&ws, state, &info);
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
