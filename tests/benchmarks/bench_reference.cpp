// Google Benchmark of the reference solver on each problem of the shared Maros–Meszaros set.
//
//   bench_reference [--benchmark_repetitions=5 --benchmark_report_aggregates_only=true]
//
// Reading the QPS file is outside the timed loop; each iteration is one complete solve() (presolve,
// scaling, symbolic and numeric factorisations, iterations).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "magmpc/reference/qps_reader.h"
#include "magmpc/reference/reference_solver.h"

namespace {

namespace fs = std::filesystem;

void solve_problem(benchmark::State& state, const magmpc::reference::QpProblem& qp) {
    int iterations = 0;
    bool solved = true;
    for (auto _ : state) {
        const auto r = magmpc::reference::solve(qp);
        iterations = r.iterations;
        solved = solved && r.status == magmpc::reference::Status::kSolved;
        benchmark::DoNotOptimize(r.objective);
    }
    state.counters["ipm_iterations"] = iterations;
    if (!solved) state.SkipWithError("not solved");
}

}  // namespace

int main(int argc, char** argv) {
    const fs::path dir = fs::path(MAGMPC_SHARED_DIR) / "qp-testset";
    std::ifstream optima(dir / "optima.tsv");
    if (!optima) {
        std::cerr << "bench_reference: no test set at " << dir << " (set MAGMPC_SHARED_DIR)\n";
        return 1;
    }
    std::string line;
    std::getline(optima, line);
    static std::vector<magmpc::reference::QpProblem> problems;
    std::vector<std::string> names;
    while (std::getline(optima, line)) names.push_back(line.substr(0, line.find('\t')));
    problems.reserve(names.size());
    for (const auto& name : names) {
        problems.push_back(magmpc::reference::read_qps_file((dir / (name + ".QPS")).string()));
        benchmark::RegisterBenchmark(("reference/" + name).c_str(), solve_problem, problems.back())
            ->Unit(benchmark::kMicrosecond);
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
