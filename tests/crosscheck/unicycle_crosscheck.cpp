// NAME_crosscheck: the generated solver NAME against the reference solver on many instances.
//
//   NAME_crosscheck [--cases N] [--seed S] [--json FILE] [--dump-failures DIR] [--replay CASE.json ...]
//                   [--qemu ELF [--per-iteration]] [--max-failures K] [--verbose]
//
// Each instance is built twice, independently: by the generated C (set_reference, set_obstacles, solve) and
// by the host QP model (host_qp_model.cpp, Eigen) solved with the reference solver. Pass: the same status
// (solved vs. primal infeasible), ‖U − U*‖∞ and the hard-constraint violation of U after an exact rollout
// within the precision's tolerances. Exit status 0 when every instance passes, 1 otherwise.
//
// Compiled into every NAME_crosscheck by magmpc_add_crosscheck() (MAGMPC_CC_PREFIX, the C prefix;
// MAGMPC_CC_UPPER, it in capitals; MAGMPC_CC_HEADER, "NAME.h"; MAGMPC_CC_SPEC, the spec's path); it is the
// program when the generated header says the solver is a unicycle one (<PREFIX>_MODEL), empty otherwise.
#include MAGMPC_CC_HEADER
#define CC_CAT2(a, b) a##b
#define CC_CAT(a, b) CC_CAT2(a, b)
#define CCU(name) CC_CAT(MAGMPC_CC_UPPER, name)
#if CCU(_MODEL) == MAGMPC_MODEL_UNICYCLE
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "generated_solver.h"
#include "ellipsoid_reference.h"
#include "host_qp_model.h"
#include "instances.h"
#include "magmpc/reference/reference_solver.h"
#include "harness_report.h"
#include "qemu_run.h"

namespace {

using namespace magmpc::crosscheck;
using json = nlohmann::ordered_json;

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

struct TargetResult {
    std::vector<double> u;  // 2N absolute inputs
    int status = -1, iterations = 0, polished = 0;
    std::uint32_t replan_instructions = 0, solve_instructions = 0;
};

class Harness {
public:
    explicit Harness(ProblemSpec spec) : spec_(std::move(spec)) {}

    /// The reference solver's answer for an instance (also drives the benchmark's closed loop).
    /// Solved tighter than the reference solver's default (1e-9): on flat MPC problems (long horizons, R = 0,
    /// large detours) the inputs are only determined to about the objective's accuracy.
    magmpc::reference::Result reference(const HostQp& host) const { return reference_full(host).result; }

    /// The same with what the ellipsoid's Lagrangian bisection found (spec with an ellipsoidal terminal set).
    LinearReference reference_full(const HostQp& host) const {
        if (spec_.terminal == TerminalSet::kEllipsoid)
            return solve_with_terminal_ellipsoid(host.qp, 2 * host.N + 3 * (host.N - 1), terminal_P(), spec_.terminal_alpha);
        magmpc::reference::Settings settings;
        settings.eps_abs = settings.eps_rel = 1e-11;
        settings.verbose = verbose_reference_;
        auto r = magmpc::reference::solve(host.qp, settings);
        if (r.status == magmpc::reference::Status::kSolved || r.status == magmpc::reference::Status::kPrimalInfeasible)
            return {r, 0.0, false};
        return {magmpc::reference::solve(host.qp), 0.0, false};  // the default tolerance, if 1e-11 was out of reach
    }

    Eigen::Matrix3d terminal_P() const {
        Eigen::Matrix3d P;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) P(i, j) = spec_.P[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
        return P;
    }

    /// hard_violation() plus, with a hard terminal ellipsoid, √(x̃_Nᵀ P x̃_N) − √α of the rolled-out U.
    double violation(const HostQp& host, const Eigen::VectorXd& U) const {
        double v = hard_violation(host, U);
        if (spec_.terminal != TerminalSet::kEllipsoid) return v;
        Eigen::Vector3d x = host.x0;
        for (int k = 0; k < host.N; ++k)
            x = host.A[static_cast<std::size_t>(k)] * x + host.B[static_cast<std::size_t>(k)] * U.segment<2>(2 * k);
        return std::max(v, std::sqrt(std::max(0.0, x.dot(terminal_P() * x))) - std::sqrt(spec_.terminal_alpha));
    }

    bool verbose_reference_ = false;

    Outcome check(CC(_workspace) & ws, const Instance& in) const {
        Outcome o;
        const HostQp host = build_host_qp(spec_, in);
        const LinearReference full = reference_full(host);
        const auto& ref = full.result;
        CC(_info) info{};
        const int rc = solve_generated(ws, in, info);
        o.ref_status = magmpc::reference::status_name(ref.status);
        o.gen_status = rc == 0 ? generated_status_name(info.status) : "bad_input";
        o.iterations = info.iterations;
        o.detail = fmt::format("rp {:.2e} rd {:.2e} ellipsoid_mu {:.3e}", static_cast<double>(info.primal_residual),
                               static_cast<double>(info.dual_residual), full.mu);
        const int N = spec_.horizon;
        if (ref.status == magmpc::reference::Status::kPrimalInfeasible) {
            // An ellipsoid out of reach is certified only through the box around it: the iteration cap is
            // then accepted (the command stays inside the input bounds either way).
            o.pass = rc == 0 && (info.status == MAGMPC_STATUS_PRIMAL_INFEASIBLE ||
                                 (full.ellipsoid_infeasible && info.status == MAGMPC_STATUS_MAX_ITERATIONS));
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
            o.violation = violation(host, U);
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

    /// The same comparison for a result computed on the target (float32 tolerances apply).
    Outcome check_target(const Instance& in, const TargetResult& t) const {
        Outcome o;
        const HostQp host = build_host_qp(spec_, in);
        const LinearReference full = reference_full(host);
        const auto& ref = full.result;
        o.ref_status = magmpc::reference::status_name(ref.status);
        o.gen_status = generated_status_name(t.status);
        o.iterations = t.iterations;
        o.detail = fmt::format("target: {} instructions per replan, {} in solve", t.replan_instructions, t.solve_instructions);
        const int N = spec_.horizon;
        if (ref.status == magmpc::reference::Status::kPrimalInfeasible) {
            o.pass = t.status == MAGMPC_STATUS_PRIMAL_INFEASIBLE ||
                     (full.ellipsoid_infeasible && t.status == MAGMPC_STATUS_MAX_ITERATIONS);
            if (!o.pass) o.reason = "reference infeasible, target " + o.gen_status;
            return o;
        }
        if (ref.status != magmpc::reference::Status::kSolved) {
            o.pass = false;
            o.reason = "reference solver: " + o.ref_status;
            return o;
        }
        Eigen::VectorXd U(2 * N);
        for (int k = 0; k < 2 * N; ++k) U[k] = t.u[static_cast<std::size_t>(k)] - host.u_ref[k];
        o.u_error = (U - ref.x.head(2 * N)).lpNorm<Eigen::Infinity>();
        o.violation = violation(host, U);
        const double tol_u = 1e-3, tol_v = 1e-4;  // float32 on the target, whatever the host build's precision
        if (t.status != MAGMPC_STATUS_SOLVED) {
            o.pass = false;
            o.reason = "reference solved, target " + o.gen_status;
        } else if (o.u_error > tol_u) {
            o.pass = false;
            o.reason = fmt::format("target |U - U*| = {:.3e} > {:.0e}", o.u_error, tol_u);
        } else if (o.violation > tol_v) {
            o.pass = false;
            o.reason = fmt::format("target violation {:.3e} > {:.0e}", o.violation, tol_v);
        }
        return o;
    }

    const ProblemSpec& spec() const { return spec_; }

private:
    ProblemSpec spec_;
};

/// Runs the solver's Cortex-M4F build under QEMU on every step of `sequences` and returns, per step, the
/// target's horizon inputs, status, iterations and instruction counts (see tests/target/target_crosscheck.c).

std::vector<TargetResult> run_on_target(const std::string& elf, const std::vector<Sequence>& sequences, int N,
                                        int max_obstacles, std::uint32_t fixed_iterations = 0) {
    const int slots = std::max(1, max_obstacles);
    std::vector<char> records;
    std::uint32_t count = 0;
    for (const auto& seq : sequences)
        for (std::size_t t = 0; t < seq.steps.size(); ++t) {
            const Instance& in = seq.steps[t];
            append_bytes(records, t == 0 ? 1.0f : 0.0f);
            for (const auto& p : in.reference)
                for (double v : p) append_bytes(records, static_cast<float>(v));
            append_bytes(records, static_cast<float>(in.obstacles.size()));
            for (int j = 0; j < slots; ++j)
                for (int i = 0; i < 3; ++i)
                    append_bytes(records, j < static_cast<int>(in.obstacles.size())
                                              ? static_cast<float>(in.obstacles[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)])
                                              : 0.0f);
            for (double v : in.state) append_bytes(records, static_cast<float>(v));
            ++count;
        }
    const std::uint32_t header[6] = {0x4d504331u, count, static_cast<std::uint32_t>(N), static_cast<std::uint32_t>(slots),
                                     fixed_iterations, fixed_iterations > 0 ? 1u : 0u};
    std::vector<char> file;
    append_bytes(file, header);
    file.insert(file.end(), records.begin(), records.end());
    std::vector<char> out;
    if (!run_qemu(elf, MAGMPC_CC_HEADER, file, out)) return {};
    std::vector<TargetResult> results;
    std::size_t pos = 0;
    for (std::uint32_t i = 0; i < count; ++i) {
        TargetResult r;
        r.u.resize(static_cast<std::size_t>(2 * N));
        float command[2];
        std::int32_t ints[3];
        std::uint32_t counts[2];
        bool ok = true;
        for (double& v : r.u) {
            float f = 0;
            ok = ok && read_bytes(out, pos, f);
            v = f;
        }
        ok = ok && read_bytes(out, pos, command) && read_bytes(out, pos, ints) && read_bytes(out, pos, counts);
        if (!ok) break;
        r.status = ints[0];
        r.iterations = ints[1];
        r.polished = ints[2];
        r.replan_instructions = counts[0];
        r.solve_instructions = counts[1];
        results.push_back(r);
    }
    return results;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Cross-check " MAGMPC_CC_HEADER " against the reference solver"};
    int cases = 500;
    unsigned seed = 1;
    std::string json_file, dump_dir;
    std::vector<std::string> replay;
    bool verbose = false;
    std::string qemu_elf;
    bool per_iteration = false;
    int max_failures = 0;
    app.add_option("--max-failures", max_failures,
                   "exit 0 with up to this many failing instances (a measured tail, listed on stderr)");
    app.add_flag("--per-iteration", per_iteration,
                 "with --qemu: instructions per ADMM iteration on the benchmark sequence (runs of 20 and 40 iterations)");
    app.add_option("--qemu", qemu_elf, "run the instances on the Cortex-M4F build of this solver under QEMU")
        ->check(CLI::ExistingFile);
    app.add_flag("--verbose", verbose, "print every instance's outcome");
    app.add_option("--cases", cases, "random and degenerate instances (besides the benchmark and paper families)");
    app.add_option("--seed", seed, "random seed");
    app.add_option("--json", json_file, "write a JSON report");
    app.add_option("--dump-failures", dump_dir, "write each failing instance as a replayable case");
    app.add_option("--replay", replay, "replay dumped cases instead of generating instances")->check(CLI::ExistingFile);
    CLI11_PARSE(app, argc, argv);

    Harness harness(read_problem_spec(MAGMPC_CC_SPEC));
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
        // BENCHMARK.md: the same 40 QPs "once more cold", each from an initialised workspace.
        for (std::size_t t = 0; t < sequences[0].steps.size(); ++t)
            sequences.push_back({"benchmark_cold", fmt::format("circle-40-cold-{}", t), {sequences[0].steps[t]}});
        for (auto& s : paper_sequences(spec, rng, 30)) sequences.push_back(std::move(s));
        for (auto& s : random_instances(spec, rng, cases * 4 / 5)) sequences.push_back(std::move(s));
        for (auto& s : degenerate_instances(spec, rng, cases - cases * 4 / 5)) sequences.push_back(std::move(s));
    }

    if (per_iteration && !qemu_elf.empty()) {
        // Fixed iteration counts, no polishing: the difference of two runs is the cost of the iterations alone.
        const std::vector<Sequence> bench(sequences.begin(), sequences.begin() + 1);
        const auto a = run_on_target(qemu_elf, bench, spec.horizon, spec.max_obstacles, 20);
        const auto b = run_on_target(qemu_elf, bench, spec.horizon, spec.max_obstacles, 40);
        if (a.size() != b.size() || a.empty()) return 1;
        std::vector<double> per;
        for (std::size_t i = 0; i < a.size(); ++i)
            per.push_back((static_cast<double>(b[i].solve_instructions) - static_cast<double>(a[i].solve_instructions)) / 20.0);
        std::sort(per.begin(), per.end());
        fmt::print("{}: N = {}, instructions per ADMM iteration (median over the sequence) {:.0f}, per stage {:.0f}\n",
                   MAGMPC_CC_HEADER, spec.horizon, per[per.size() / 2], per[per.size() / 2] / spec.horizon);
        return 0;
    }
    std::map<std::string, FamilyStats> stats;
    std::vector<TargetResult> target;
    std::size_t target_index = 0;
    if (!qemu_elf.empty()) {
        target = run_on_target(qemu_elf, sequences, spec.horizon, spec.max_obstacles);
        std::size_t steps = 0;
        for (const auto& seq : sequences) steps += seq.steps.size();
        if (target.size() != steps) {
            std::cerr << "the target returned " << target.size() << " results for " << steps << " instances\n";
            return 1;
        }
    }
    json failures = json::array();
    int total = 0, failed = 0;
    static CC(_workspace) ws;  // static, as on the board
    for (const auto& seq : sequences) {
        CC(_init)(&ws, nullptr);
        for (std::size_t t = 0; t < seq.steps.size(); ++t) {
            const Instance& in = seq.steps[t];
            const Outcome o = target.empty() ? harness.check(ws, in) : harness.check_target(in, target[target_index++]);
            if (verbose)
                fmt::print("{} step {}: ref {} gen {} it {} |U-U*| {:.3e} viol {:.3e} {}\n", seq.name, t, o.ref_status,
                           o.gen_status, o.iterations, o.u_error, o.violation, o.detail);
            stats[seq.family].add(o.u_error, o.violation, o.iterations, o.pass);
            ++total;
            if (o.pass) continue;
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
    json report = {{"solver", MAGMPC_CC_HEADER}, {"precision", kFloat32 ? "float32" : "float64"},
                   {"tolerance_u", kTolU}, {"tolerance_violation", kTolViolation}, {"families", json::object()}};
    report_families(stats, report);
    report["failures"] = failures;
    if (!target.empty()) {
        // Instruction counts (QEMU -icount: retired instructions, not cycles) over the benchmark sequence, warm
        // (the figures of record) and cold.
        const std::pair<const char*, const char*> families[] = {{"benchmark", "target_benchmark"},
                                                                {"benchmark_cold", "target_benchmark_cold"}};
        for (const auto& [family, key] : families) {
            std::vector<std::uint32_t> replan, iters;
            std::size_t idx = 0;
            for (const auto& seq : sequences)
                for (std::size_t t = 0; t < seq.steps.size(); ++t, ++idx)
                    if (seq.family == family) {
                        replan.push_back(target[idx].replan_instructions);
                        iters.push_back(static_cast<std::uint32_t>(target[idx].iterations));
                    }
            if (replan.empty()) continue;
            std::sort(replan.begin(), replan.end());
            std::sort(iters.begin(), iters.end());
            fmt::print("target {} sequence: instructions per replan median {} max {}; iterations median {} max {}\n",
                       family, replan[replan.size() / 2], replan.back(), iters[iters.size() / 2], iters.back());
            report[key] = {{"instructions_median", replan[replan.size() / 2]},
                           {"instructions_max", replan.back()},
                           {"iterations_median", iters[iters.size() / 2]},
                           {"iterations_max", iters.back()}};
        }
    }
    if (!json_file.empty()) std::ofstream(json_file) << report.dump(2) << "\n";
    fmt::print("{}: {} passed, {} failed\n", MAGMPC_CC_HEADER, total - failed, failed);
    return failed <= max_failures ? 0 : 1;
}

#endif /* unicycle model */
