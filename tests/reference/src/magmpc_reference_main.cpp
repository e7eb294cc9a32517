// magmpc-reference: solve QPS files with the reference interior-point solver.
//
//   magmpc-reference FILE.QPS [FILE.QPS ...] [--json] [--verbose] [--max-iterations K] [--optima TSV]
//
// --optima reads published optimal objectives (the optima.tsv of the shared test set: name in column 1,
// objective in column 7, "absolutely" in column 8 for optima of about 0) and adds the error against them.
// One file: a short report (or, with --json, one JSON object). Several files: a table (or one JSON object
// per line). Exit status 0 when every file was read and solved (whatever the solver's status), 2 when a file
// is unreadable or malformed (the message is "FILE:LINE: error: ...").
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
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

struct Published {
    double objective;
    bool absolute;
};

std::map<std::string, Published> read_optima(const std::string& path) {
    std::map<std::string, Published> optima;
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open file");
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::stringstream ss(line);
        std::string field;
        while (std::getline(ss, field, '\t')) f.push_back(field);
        if (f.size() >= 7) optima[f[0]] = {std::stod(f[6]), f.size() > 7 && f[7].find("absolutely") != std::string::npos};
    }
    return optima;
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
    std::string optima_file;
    app.add_option("--optima", optima_file, "TSV of published optimal objectives to compare with")
        ->check(CLI::ExistingFile);
    CLI11_PARSE(app, argc, argv);
    std::map<std::string, Published> optima;
    if (!optima_file.empty()) {
        try {
            optima = read_optima(optima_file);
        } catch (const std::exception& e) {
            std::cerr << e.what() << "\n";
            return 2;
        }
    }
    int within = 0;
    int below = 0;
    int compared = 0;
    std::vector<double> times;

    const bool table = files.size() > 1 && !json;
    if (table)
        fmt::print("{:<10} {:>5} {:>5} {:<17} {:>19} {:>4} {:>8} {:>8} {:>8} {:>8}{}\n", "problem", "n", "m",
                   "status", "objective", "iter", "r_prim", "r_dual", "r_gap", "time_s",
                   optima.empty() ? "" : fmt::format(" {:>15} {:>8}", "published", "error"));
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
            std::string comparison;
            const auto published = optima.find(name);
            if (published != optima.end()) {
                const double p = published->second.objective;
                const bool absolute = published->second.absolute;
                const double error = absolute ? std::abs(r.objective - p) : std::abs(r.objective - p) / std::abs(p);
                const bool ok = r.status == magmpc::reference::Status::kSolved && error <= (absolute ? 1e-8 : 1e-7);
                const bool lower = r.status == magmpc::reference::Status::kSolved && !ok && r.objective < p;
                ++compared;
                within += ok;
                below += lower;
                comparison = fmt::format(" {:>15.8e} {:>8.1e}{}", p, error, ok ? "" : lower ? " below" : " MISS");
            }
            times.push_back(r.time_s);
            fmt::print("{:<10} {:>5} {:>5} {:<17} {:>19.11e} {:>4} {:>8.1e} {:>8.1e} {:>8.1e} {:>8.4f}{}\n", name,
                       qp.num_variables(), qp.num_constraints(), magmpc::reference::status_name(r.status),
                       r.objective, r.iterations, r.primal_residual, r.dual_residual, r.duality_gap, r.time_s,
                       comparison);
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
    if (table && !times.empty()) {
        std::vector<double> sorted = times;
        std::sort(sorted.begin(), sorted.end());
        double total = 0.0;
        for (double t : times) total += t;
        fmt::print("\n{} problems, solve time total {:.3f} s, median {:.5f} s\n", times.size(), total,
                   sorted[sorted.size() / 2]);
        if (compared > 0)
            fmt::print("{} of {} within 1e-7 relative of the published optimum (1e-8 absolute for optima of about 0); "
                       "{} below the published value (a lower objective than published; see the residuals)\n",
                       within, compared, below);
    }
    return exit_code;
}
