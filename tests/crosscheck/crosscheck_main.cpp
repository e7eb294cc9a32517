// NAME_crosscheck: the generated solver NAME against the reference solver on many instances.
//
//   NAME_crosscheck [--cases N] [--seed S] [--json FILE] [--dump-failures DIR] [--replay CASE.json ...]
//
// Each instance is built twice, independently: by the generated C (set_reference, set_obstacles, solve) and
// by the host QP model (host_qp_model.cpp, Eigen) solved with the reference solver. Pass: the same status
// (solved vs. primal infeasible), ‖U − U*‖∞ and the hard-constraint violation of U after an exact rollout
// within the precision's tolerances. Exit status 0 when every instance passes, 1 otherwise.
//
// Compiled once per generated solver: MAGMPC_CC_PREFIX (the C prefix), MAGMPC_CC_UPPER (it in capitals),
// MAGMPC_CC_HEADER ("NAME.h") and
// MAGMPC_CC_SPEC (the spec's path) are set by magmpc_add_crosscheck().
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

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
using json = nlohmann::ordered_json;
using Real = CC(_real);

constexpr bool kFloat32 = sizeof(Real) == sizeof(float);
// Tolerances of the issue: float64 ‖U − U*‖∞ ≤ 1e-4, violation ≤ 1e-5; float32 1e-3 and 1e-4 (mm units).
constexpr double kTolU = kFloat32 ? 1e-3 : 1e-4;
constexpr double kTolViolation = kFloat32 ? 1e-4 : 1e-5;

struct Outcome {
    bool pass = true;
    std::string reason;
    std::string ref_status, gen_status;
    double u_error = 0, violation = 0;
    int iterations = 0;
    std::string detail;
};

const char* gen_status_name(int s) {
    switch (s) {
        case MAGMPC_STATUS_SOLVED: return "solved";
        case MAGMPC_STATUS_MAX_ITERATIONS: return "max_iterations";
        case MAGMPC_STATUS_PRIMAL_INFEASIBLE: return "primal_infeasible";
        case MAGMPC_STATUS_BAD_INPUT: return "bad_input";
        case MAGMPC_STATUS_NUMERICAL_ERROR: return "numerical_error";
        default: return "not_solved";
    }
}

/// Loads an instance into the generated solver and solves it.
int solve_generated(CC(_workspace) & ws, const Instance& in, CC(_info) & info) {
    const int N = CCU(_N);
    std::vector<Real> xr(static_cast<std::size_t>(N + 1)), yr(xr.size()), tr(xr.size());
    for (int k = 0; k <= N; ++k) {
        xr[static_cast<std::size_t>(k)] = static_cast<Real>(in.reference[static_cast<std::size_t>(k)][0]);
        yr[static_cast<std::size_t>(k)] = static_cast<Real>(in.reference[static_cast<std::size_t>(k)][1]);
        tr[static_cast<std::size_t>(k)] = static_cast<Real>(in.reference[static_cast<std::size_t>(k)][2]);
    }
    std::vector<Real> cx, cy, r;
    for (const auto& o : in.obstacles) {
        cx.push_back(static_cast<Real>(o[0]));
        cy.push_back(static_cast<Real>(o[1]));
        r.push_back(static_cast<Real>(o[2]));
    }
    if (CC(_set_reference)(&ws, xr.data(), yr.data(), tr.data()) != 0) return -1;
    if (CC(_set_obstacles)(&ws, static_cast<int>(cx.size()), cx.data(), cy.data(), r.data()) != 0) return -1;
    const Real state[3] = {static_cast<Real>(in.state[0]), static_cast<Real>(in.state[1]), static_cast<Real>(in.state[2])};
    return CC(_solve)(&ws, state, &info);
}

json instance_json(const Instance& in) {
    json j;
    j["reference"] = in.reference;
    j["obstacles"] = in.obstacles;
    j["state"] = in.state;
    return j;
}

Instance instance_from_json(const json& j) {
    Instance in;
    in.reference = j.at("reference").get<std::vector<Pose>>();
    in.obstacles = j.at("obstacles").get<std::vector<Obstacle>>();
    in.state = j.at("state").get<Pose>();
    return in;
}

class Harness {
public:
    explicit Harness(magmpc::gen::Spec spec) : spec_(std::move(spec)) {}

    /// The reference solver's answer for an instance (also drives the benchmark's closed loop).
    /// Solved tighter than the reference solver's default (1e-9): on flat MPC problems (long horizons, R = 0,
    /// large detours) the inputs are only determined to about the objective's accuracy.
    magmpc::reference::Result reference(const HostQp& host) const {
        magmpc::reference::Settings settings;
        settings.eps_abs = settings.eps_rel = 1e-11;
        settings.verbose = verbose_reference_;
        auto r = magmpc::reference::solve(host.qp, settings);
        if (r.status == magmpc::reference::Status::kSolved || r.status == magmpc::reference::Status::kPrimalInfeasible)
            return r;
        return magmpc::reference::solve(host.qp);  // the default tolerance, if 1e-11 was out of reach
    }
    bool verbose_reference_ = false;

    Outcome check(CC(_workspace) & ws, const Instance& in) const {
        Outcome o;
        const HostQp host = build_host_qp(spec_, in);
        const auto ref = reference(host);
        CC(_info) info{};
        const int rc = solve_generated(ws, in, info);
        o.ref_status = magmpc::reference::status_name(ref.status);
        o.gen_status = rc == 0 ? gen_status_name(info.status) : "bad_input";
        o.iterations = info.iterations;
        o.detail = fmt::format("rp {:.2e} rd {:.2e} rho {:.2e} polished {}", static_cast<double>(info.primal_residual),
                               static_cast<double>(info.dual_residual), static_cast<double>(info.rho), info.polished);
        const int N = spec_.horizon;
        if (ref.status == magmpc::reference::Status::kPrimalInfeasible) {
            o.pass = rc == 0 && info.status == MAGMPC_STATUS_PRIMAL_INFEASIBLE;
            if (!o.pass) o.reason = "reference infeasible, generated " + o.gen_status;
        } else if (ref.status != magmpc::reference::Status::kSolved) {
            o.pass = false;
            o.reason = "reference solver: " + o.ref_status;
        } else if (rc != 0 || info.status != MAGMPC_STATUS_SOLVED) {
            o.pass = false;
            o.reason = "reference solved, generated " + o.gen_status;
        }
        // Whatever the status, compare the inputs when the reference has them (a usable command matters).
        if (ref.status == magmpc::reference::Status::kSolved && rc == 0) {
            Real x[CCU(_N) + 1][3];
            Real u[CCU(_N)][2];
            CC(_get_trajectory)(&ws, x, u);
            Eigen::VectorXd U(2 * N);
            for (int k = 0; k < N; ++k)
                for (int i = 0; i < 2; ++i) U[2 * k + i] = static_cast<double>(u[k][i]) - host.u_ref[2 * k + i];
            o.u_error = (U - ref.x.head(2 * N)).lpNorm<Eigen::Infinity>();
            o.violation = hard_violation(host, U);
            {
                // Objective of U in the host QP (rolled out), next to the reference's, to tell which is better.
                Eigen::VectorXd z = Eigen::VectorXd::Zero(host.qp.num_variables());
                z.head(2 * N) = U;
                Eigen::Vector3d xs = host.x0;
                for (int k = 0; k < N; ++k) {
                    xs = host.A[static_cast<std::size_t>(k)] * xs + host.B[static_cast<std::size_t>(k)] * U.segment<2>(2 * k);
                    z.segment<3>(2 * N + 3 * k) = xs;
                }
                o.detail += fmt::format(" obj {:.9e} ref {:.9e}", 0.5 * z.dot(host.qp.P * z), ref.objective);
            }
            if (o.pass && o.u_error > kTolU) {
                o.pass = false;
                o.reason = fmt::format("|U - U*| = {:.3e} > {:.0e}", o.u_error, kTolU);
            }
            if (o.pass && o.violation > kTolViolation) {
                o.pass = false;
                o.reason = fmt::format("violation {:.3e} > {:.0e}", o.violation, kTolViolation);
            }
        }
        return o;
    }

    const magmpc::gen::Spec& spec() const { return spec_; }

private:
    magmpc::gen::Spec spec_;
};

struct FamilyStats {
    int cases = 0, failures = 0;
    double worst_u = 0, worst_violation = 0;
    int max_iterations = 0;
    long total_iterations = 0;
};

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Cross-check " MAGMPC_CC_HEADER " against the reference solver"};
    int cases = 500;
    unsigned seed = 1;
    std::string json_file, dump_dir;
    std::vector<std::string> replay;
    bool verbose = false;
    app.add_flag("--verbose", verbose, "print every instance's outcome");
    app.add_option("--cases", cases, "random and degenerate instances (besides the benchmark and paper families)");
    app.add_option("--seed", seed, "random seed");
    app.add_option("--json", json_file, "write a JSON report");
    app.add_option("--dump-failures", dump_dir, "write each failing instance as a replayable case");
    app.add_option("--replay", replay, "replay dumped cases instead of generating instances")->check(CLI::ExistingFile);
    CLI11_PARSE(app, argc, argv);

    Harness harness(magmpc::gen::load_spec(MAGMPC_CC_SPEC));
    harness.verbose_reference_ = verbose && !replay.empty();
    const auto& spec = harness.spec();
    std::mt19937 rng(seed);
    std::vector<Sequence> sequences;
    if (!replay.empty()) {
        for (const auto& file : replay) {
            std::ifstream in(file);
            const json j = json::parse(in);
            sequences.push_back({"replay", file, {instance_from_json(j.at("instance"))}});
        }
    } else {
        sequences.push_back(benchmark_sequence(spec, [&](const Instance& in) {
            const HostQp host = build_host_qp(spec, in);
            const auto r = harness.reference(host);
            return Pose{host.u_ref[0] + r.x[0], host.u_ref[1] + r.x[1], 0.0};
        }));
        for (auto& s : paper_sequences(spec, rng, 30)) sequences.push_back(std::move(s));
        for (auto& s : random_instances(spec, rng, cases * 4 / 5)) sequences.push_back(std::move(s));
        for (auto& s : degenerate_instances(spec, rng, cases - cases * 4 / 5)) sequences.push_back(std::move(s));
    }

    std::map<std::string, FamilyStats> stats;
    json failures = json::array();
    int total = 0, failed = 0;
    static CC(_workspace) ws;  // static, as on the board
    for (const auto& seq : sequences) {
        CC(_init)(&ws, nullptr);
        for (std::size_t t = 0; t < seq.steps.size(); ++t) {
            const Instance& in = seq.steps[t];
            const Outcome o = harness.check(ws, in);
            if (verbose)
                fmt::print("{} step {}: ref {} gen {} it {} |U-U*| {:.3e} viol {:.3e} {}\n", seq.name, t, o.ref_status,
                           o.gen_status, o.iterations, o.u_error, o.violation, o.detail);
            auto& st = stats[seq.family];
            ++st.cases;
            ++total;
            st.worst_u = std::max(st.worst_u, o.u_error);
            st.worst_violation = std::max(st.worst_violation, o.violation);
            st.max_iterations = std::max(st.max_iterations, o.iterations);
            st.total_iterations += o.iterations;
            if (o.pass) continue;
            ++st.failures;
            ++failed;
            json f = {{"family", seq.family}, {"sequence", seq.name}, {"step", t}, {"reason", o.reason},
                      {"reference_status", o.ref_status}, {"generated_status", o.gen_status},
                      {"u_error", o.u_error}, {"violation", o.violation}, {"instance", instance_json(in)},
                      {"warm_started", t > 0}, {"spec", MAGMPC_CC_SPEC}};
            if (failures.size() < 20) std::cerr << "FAIL " << seq.name << " step " << t << ": " << o.reason << "\n";
            failures.push_back(f);
            if (!dump_dir.empty()) {
                std::filesystem::create_directories(dump_dir);
                std::ofstream out(std::filesystem::path(dump_dir) /
                                  fmt::format("{}-{}-{}.json", MAGMPC_CC_HEADER, seq.name, t));
                out << f.dump(2) << "\n";
            }
        }
    }
    fmt::print("{:<12} {:>6} {:>8} {:>11} {:>11} {:>9} {:>9}\n", "family", "cases", "failures", "max|U-U*|",
               "max viol", "mean it", "max it");
    json report = {{"solver", MAGMPC_CC_HEADER}, {"precision", kFloat32 ? "float32" : "float64"},
                   {"tolerance_u", kTolU}, {"tolerance_violation", kTolViolation}, {"families", json::object()}};
    for (const auto& [family, st] : stats) {
        fmt::print("{:<12} {:>6} {:>8} {:>11.3e} {:>11.3e} {:>9.1f} {:>9}\n", family, st.cases, st.failures, st.worst_u,
                   st.worst_violation, st.cases ? static_cast<double>(st.total_iterations) / st.cases : 0.0,
                   st.max_iterations);
        report["families"][family] = {{"cases", st.cases}, {"failures", st.failures}, {"max_u_error", st.worst_u},
                                      {"max_violation", st.worst_violation}, {"max_iterations", st.max_iterations}};
    }
    report["failures"] = failures;
    if (!json_file.empty()) std::ofstream(json_file) << report.dump(2) << "\n";
    fmt::print("{}: {} passed, {} failed\n", MAGMPC_CC_HEADER, total - failed, failed);
    return failed == 0 ? 0 : 1;
}
