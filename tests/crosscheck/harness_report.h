// What both cross-check harnesses share: the generated solvers' outcome names (MAGMPC_STATUS_*), the per-family
// statistics with their table and JSON, percentiles, and the allow-list of named failing cases.
#pragma once

#include <fmt/core.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <vector>
#include <nlohmann/json.hpp>
#include <stdexcept>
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

/// Percentiles of a set of counts.
struct Spread {
    double median = 0, p90 = 0, p99 = 0, max = 0;
};
inline Spread spread(std::vector<double> v) {
    Spread s;
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5))]; };
    s.median = at(0.5);
    s.p90 = at(0.9);
    s.p99 = at(0.99);
    s.max = v.back();
    return s;
}

/// One named allow-list entry: a failing case (sequence:step) accepted up to a measured bound.
/// A named failing case the run accepts while it stays within its measured bounds (allow-lists/SOLVER.json:
/// {"SOLVER" or "SOLVER:qemu": [{"case", "reason", "max_u_error", "max_gap", "max_violation"}]}).
struct Allowance {
    std::string reason;
    double max_u_error = 0, max_gap = 0, max_violation = 0;
    /// Whether an outcome stays within the bounds (gap and violation at least at the run's own tolerances).
    bool covers(double u_error, double gap, double violation, double tol_gap, double tol_violation) const {
        return u_error <= max_u_error && gap <= std::max(max_gap, tol_gap) && violation <= std::max(max_violation, tol_violation);
    }
};

inline std::map<std::string, Allowance> read_allow_list(const std::string& file, const std::string& solver) {
    std::map<std::string, Allowance> out;
    if (file.empty()) return out;
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot read the allow-list " + file);
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(in);
    if (!j.contains(solver)) return out;
    for (const auto& e : j.at(solver)) {
        Allowance a;
        a.reason = e.value("reason", "");
        a.max_u_error = e.value("max_u_error", 0.0);
        a.max_gap = e.value("max_gap", 0.0);
        a.max_violation = e.value("max_violation", 0.0);
        out[e.at("case").get<std::string>()] = a;
    }
    return out;
}

/// Whether the target returned one result per step of `sequences` (says so on stderr when not).
template <typename Results, typename Sequences>
bool one_result_per_step(const Results& target, const Sequences& sequences) {
    std::size_t steps = 0;
    for (const auto& seq : sequences) steps += seq.steps.size();
    if (target.size() == steps) return true;
    std::cerr << "the target returned " << target.size() << " results for " << steps << " instances\n";
    return false;
}

}  // namespace magmpc::crosscheck
