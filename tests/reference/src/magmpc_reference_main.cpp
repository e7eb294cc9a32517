// magmpc-reference: solve QPS files with the reference interior-point solver.
//
//   magmpc-reference FILE.QPS [FILE.QPS ...] [--json] [--verbose] [--max-iterations K]
//
// One file: a short report (or, with --json, one JSON object). Several files: a table (or one JSON object
// per line). Exit status 0 when every file was read and solved (whatever the solver's status), 2 when a file
// is unreadable or malformed (the message is "FILE:LINE: error: ...").
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "magmpc/reference/qps_reader.h"
#include "magmpc/reference/reference_solver.h"

namespace {

using magmpc::reference::Result;

nlohmann::json to_json(const std::string& name, const Result& r) {
    auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    return {
        {"problem", name},
        {"status", magmpc::reference::status_name(r.status)},
        {"objective", number(r.objective)},
        {"iterations", r.iterations},
        {"primal_residual", number(r.primal_residual)},
        {"dual_residual", number(r.dual_residual)},
        {"gap", number(r.duality_gap)},
        {"time_s", r.time_s},
    };
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Solve convex QPs in QPS format with the magmpc reference solver"};
    std::vector<std::string> files;
    bool json = false;
    magmpc::reference::Settings settings;
    app.add_option("files", files, "QPS files")->required();
    app.add_flag("--json", json, "print JSON (one object per file)");
    app.add_flag("--verbose", settings.verbose, "print the iterations on stderr");
    app.add_option("--max-iterations", settings.max_iterations, "iteration limit")->check(CLI::PositiveNumber);
    CLI11_PARSE(app, argc, argv);

    const bool table = files.size() > 1 && !json;
    if (table)
        fmt::print("{:<12} {:>6} {:>6} {:<18} {:>20} {:>5} {:>9} {:>9} {:>9} {:>9}\n", "problem", "n", "m",
                   "status", "objective", "iter", "r_prim", "r_dual", "r_gap", "time_s");
    int exit_code = 0;
    for (const auto& file : files) {
        magmpc::reference::QpProblem qp;
        try {
            qp = magmpc::reference::read_qps_file(file);
        } catch (const magmpc::reference::QpsError& e) {
            std::cerr << e.what() << "\n";
            exit_code = 2;
            continue;
        }
        const Result r = magmpc::reference::solve(qp, settings);
        // Named by the file: NAME lines of the test set repeat (CVXQP1_S and CVXQP1_M are both "CVXQP1").
        const std::string name = std::filesystem::path(file).stem().string();
        if (json) {
            std::cout << to_json(name, r).dump() << "\n";
        } else if (table) {
            fmt::print("{:<12} {:>6} {:>6} {:<18} {:>20.12e} {:>5} {:>9.2e} {:>9.2e} {:>9.2e} {:>9.4f}\n", name,
                       qp.num_variables(), qp.num_constraints(), magmpc::reference::status_name(r.status),
                       r.objective, r.iterations, r.primal_residual, r.dual_residual, r.duality_gap, r.time_s);
        } else {
            fmt::print("problem     {} (n = {}, m = {})\n", name, qp.num_variables(), qp.num_constraints());
            fmt::print("status      {} ({})\n", magmpc::reference::status_name(r.status), r.message);
            fmt::print("objective   {:.12e}\n", r.objective);
            fmt::print("iterations  {}\n", r.iterations);
            fmt::print("residuals   primal {:.3e}  dual {:.3e}  gap {:.3e} (absolute)\n", r.primal_residual,
                       r.dual_residual, r.duality_gap);
            fmt::print("            primal {:.3e}  dual {:.3e}  gap {:.3e} (relative)\n", r.primal_residual_rel,
                       r.dual_residual_rel, r.duality_gap_rel);
            fmt::print("time        {:.6f} s\n", r.time_s);
        }
    }
    return exit_code;
}
