// What both cross-check harnesses report: the generated solvers' outcome names (MAGMPC_STATUS_*) and the
// per-family statistics with their table and JSON.
#pragma once

#include <fmt/core.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "magmpc/mpc_layout.h"

namespace magmpc::crosscheck {

inline const char* generated_status_name(int status) {
    switch (status) {
        case MAGMPC_STATUS_SOLVED: return "solved";
        case MAGMPC_STATUS_SOLVED_INACCURATE: return "solved_inaccurate";
        case MAGMPC_STATUS_MAX_ITERATIONS: return "max_iterations";
        case MAGMPC_STATUS_PRIMAL_INFEASIBLE: return "primal_infeasible";
        case MAGMPC_STATUS_BAD_INPUT: return "bad_input";
        case MAGMPC_STATUS_NUMERICAL_ERROR: return "numerical_error";
        default: return "not_solved";
    }
}

struct FamilyStats {
    int cases = 0, failures = 0;
    double worst_u = 0, worst_violation = 0;
    int max_iterations = 0;
    long total_iterations = 0;

    void add(double u_error, double violation, int iterations, bool pass) {
        ++cases;
        worst_u = std::max(worst_u, u_error);
        worst_violation = std::max(worst_violation, violation);
        max_iterations = std::max(max_iterations, iterations);
        total_iterations += iterations;
        if (!pass) ++failures;
    }
};

/// Prints the table of the families and writes each into report["families"].
inline void report_families(const std::map<std::string, FamilyStats>& stats, nlohmann::ordered_json& report) {
    fmt::print("{:<12} {:>6} {:>8} {:>11} {:>11} {:>9} {:>9}\n", "family", "cases", "failures", "max|U-U*|",
               "max viol", "mean it", "max it");
    for (const auto& [family, st] : stats) {
        fmt::print("{:<12} {:>6} {:>8} {:>11.3e} {:>11.3e} {:>9.1f} {:>9}\n", family, st.cases, st.failures, st.worst_u,
                   st.worst_violation, st.cases ? static_cast<double>(st.total_iterations) / st.cases : 0.0,
                   st.max_iterations);
        report["families"][family] = {{"cases", st.cases}, {"failures", st.failures}, {"max_u_error", st.worst_u},
                                      {"max_violation", st.worst_violation}, {"max_iterations", st.max_iterations}};
    }
}

}  // namespace magmpc::crosscheck
