// NAME_crosscheck for a generated unicycle solver: the generated C against the reference solver on many
// instances (compiled once into magmpc_crosscheck_core; the solver comes in through its binding).
//
//   NAME_crosscheck [--cases N] [--seed S] [--json FILE] [--dump-failures DIR] [--replay CASE.json ...]
//                   [--qemu ELF [--per-iteration] [--max-iterations K]] [--allow FILE] [--compare-h DIR]
//                   [--families LIST] [--verbose]
//
// Each instance is built twice, independently: by the generated C (set_reference, set_obstacles, solve) and
// by the host QP model (host_qp_model.cpp, Eigen) solved with the reference solver. A result passes when
//   - the command is inside the input bounds and the turning cone, and is the stop command unless the solve
//     succeeded;
//   - the status agrees with the truth: primal_infeasible exactly where no input sequence meets the hard rows
//     (the LP margin over them is negative; within ±kMarginBand either answer), solved where the reference
//     solved;
//   - a solved point is optimal by tests that do not trust the solver: the hard rows' violation of U after an
//     exact rollout, and ‖U − U*‖∞ — or, where U* is not unique, the objective gap J(U) − J* together with an
//     independent KKT test of the rolled-out point (multipliers that complementarity allows).
// Failures outside the allow-list (named cases with their measured bound) fail the run.
//
// Families: the benchmark sequences E (circle) and H (square) of shared/BENCHMARK.md, warm and once more cold;
// the paper's settings; random references; edges (obstacles grazing the way, the workspace's edge, saturating
// deviations, spinning references); degenerate cases.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "ellipsoid_reference.h"
#include "harness_report.h"
#include "host_qp_model.h"
#include "instances.h"
#include "magmpc/reference/reference_solver.h"
#include "problem_spec.h"
#include "qemu_run.h"
#include "solver_binding.h"

namespace magmpc::crosscheck {

namespace {

using json = nlohmann::ordered_json;

/// The tolerances of a precision (mm, rad and their rates; relative for the objective gap and the KKT test).
struct Tolerances {
    double u, violation, gap, kkt, active;
    bool strict_u = false;  // |U - U*| within u, with no allowance for a flat U* (--max-u-error)
};
Tolerances tolerances(bool float32) { return float32 ? Tolerances{1e-3, 1e-4, 1e-5, 1e-2, 1e-4} : Tolerances{1e-4, 1e-5, 1e-7, 1e-5, 1e-6}; }

/// Margins this close to 0 leave feasibility open: either status is right.
constexpr double kMarginBand = 1e-6;

json instance_json(const Instance& in) {
    json j = {{"reference", in.reference}, {"obstacles", in.obstacles}, {"state", in.state}};
    if (in.previous_input) j["previous_input"] = *in.previous_input;
    return j;
}

Instance instance_from_json(const json& j) {
    Instance in;
    in.reference = j.at("reference").get<std::vector<Pose>>();
    in.obstacles = j.at("obstacles").get<std::vector<Obstacle>>();
    in.state = j.at("state").get<Pose>();
    if (j.contains("previous_input")) in.previous_input = j.at("previous_input").get<std::array<double, 2>>();
    return in;
}

/// What the generated solver gave for one instance, on the host or on the target.
struct GeneratedResult {
    int rc = 0;
    SolveInfo info;
    std::vector<double> U;  // 2N absolute inputs
    std::array<double, 2> command{0, 0};
    int polished = 0;
    std::uint32_t replan_instructions = 0, solve_instructions = 0;
};

/// The reference's view of an instance.
struct Truth {
    HostQp host;
    LinearReference ref;
    double margin = 0;  // LP margin over the hard rows
};

struct Outcome {
    bool pass = true;
    std::string reason, ref_status, gen_status;
    double u_error = 0, violation = 0, gap = 0, kkt = 0;
    int iterations = 0;
    std::string detail;
};

/// Active-set statistics of a reference solution (shared/BENCHMARK.md's definitions: active = row value at or
/// beyond its bound within 1e-6, violated = beyond it by more).
struct ActiveSet {
    std::map<std::string, int> groups;  // v, w, cone, workspace, obstacle_active, obstacle_violated, workspace_violated
    int active = 0;
};

ActiveSet active_set(const HostQp& host, const Eigen::VectorXd& U) {
    const Eigen::VectorXd z = rollout_point(host, U);
    ActiveSet a;
    for (const auto& r : host.rows) {
        double v = 0.0;
        for (const auto& [j, c] : r.coefficients) v += c * z[j];
        const bool active = v >= r.hi - 1e-6 || v <= r.lo + 1e-6;
        const bool violated = v > r.hi + 1e-6 || v < r.lo - 1e-6;
        if (!active) continue;
        ++a.active;
        const std::string g = r.group;
        if (g == "obstacle" || g == "workspace") {
            a.groups[g == "obstacle" ? "obstacle_active" : "workspace"]++;
            if (violated) a.groups[g + "_violated"]++;
        } else {
            a.groups[g]++;
        }
    }
    return a;
}

class Harness {
public:
    Harness(ProblemSpec spec, SolverTraits traits, double max_u_error = 0)
        : spec_(std::move(spec)), traits_(std::move(traits)), tol_(tolerances(traits_.float32)) {
        if (max_u_error > 0) {
            tol_.u = max_u_error;
            tol_.strict_u = true;
        }
    }

    const ProblemSpec& spec() const { return spec_; }
    const SolverTraits& traits() const { return traits_; }
    const Tolerances& tol() const { return tol_; }

    /// The reference solver's answer (tight: on flat MPC problems the inputs are only determined to about the
    /// objective's accuracy), through the ellipsoid's Lagrangian bisection where the spec has one.
    LinearReference reference(const HostQp& host) const {
        if (spec_.terminal == TerminalSet::kEllipsoid)
            return solve_with_terminal_ellipsoid(host.qp, terminal_index(host), terminal_P(), spec_.terminal_alpha);
        return {solve_tight(host.qp), 0.0, false};
    }

    Truth truth(const Instance& in) const {
        Truth t;
        t.host = build_host_qp(spec_, in);
        t.ref = reference(t.host);
        t.margin = hard_margin(t.host.qp, hard_row_indices(t.host), 3 * t.host.N);
        return t;
    }

    /// Where x̃_N sits in the host QP's variables (U, then x̃_1 … x̃_N).
    static int terminal_index(const HostQp& host) { return 2 * host.N + 3 * (host.N - 1); }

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

    /// The command's bounds: v box, ω box, the turning cone; a failed solve gives the stop command.
    std::string command_fault(const GeneratedResult& g) const {
        const double v = g.command[0], w = g.command[1];
        const double slack = traits_.float32 ? 1e-6 : 1e-12;
        if (!std::isfinite(v) || !std::isfinite(w)) return "command not finite";
        if (v < spec_.v.lo - slack || v > spec_.v.hi + slack) return fmt::format("command v = {} outside the bounds", v);
        if (w < spec_.omega.lo - slack || w > spec_.omega.hi + slack) return fmt::format("command ω = {} outside the bounds", w);
        if (spec_.kappa && std::abs(w) > *spec_.kappa * std::max(v, 0.0) + slack) return fmt::format("command ω = {} outside the cone", w);
        const bool usable = g.rc == 0 && (g.info.status == MAGMPC_STATUS_SOLVED || g.info.status == MAGMPC_STATUS_SOLVED_INACCURATE);
        if (!usable) {
            const double v_stop = std::clamp(0.0, spec_.v.lo, spec_.v.hi), w_stop = std::clamp(0.0, spec_.omega.lo, spec_.omega.hi);
            if (std::abs(v - v_stop) > slack || std::abs(w - w_stop) > slack)
                return fmt::format("status {} but the command ({}, {}) is not the stop command", generated_status_name(g.info.status), v, w);
        }
        return "";
    }

    Outcome judge(const Truth& t, const GeneratedResult& g) const {
        Outcome o;
        const auto& ref = t.ref.result;
        o.ref_status = reference::status_name(ref.status);
        o.gen_status = g.rc == 0 ? generated_status_name(g.info.status) : "bad_input";
        o.iterations = g.info.iterations;
        o.detail = fmt::format("rp {:.2e} rd {:.2e} margin {:.3e}", g.info.primal_residual, g.info.dual_residual, t.margin);
        auto fail = [&](const std::string& why) {
            if (o.pass) o.reason = why;
            o.pass = false;
        };
        if (const std::string f = command_fault(g); !f.empty()) fail(f);
        const bool gen_infeasible = g.rc == 0 && g.info.status == MAGMPC_STATUS_PRIMAL_INFEASIBLE;
        const bool gen_solved = g.rc == 0 && g.info.status == MAGMPC_STATUS_SOLVED;
        const bool open = std::abs(t.margin) <= kMarginBand;
        if (ref.status == reference::Status::kPrimalInfeasible || t.margin < -kMarginBand) {
            // An ellipsoid out of reach is certified by ADMM only through the box around it: it may stop at the cap.
            const bool cap_ok = t.ref.ellipsoid_infeasible && g.rc == 0 && g.info.status == MAGMPC_STATUS_MAX_ITERATIONS;
            if (!gen_infeasible && !cap_ok && !open) fail("infeasible (margin " + fmt::format("{:.3e}", t.margin) + "), generated " + o.gen_status);
            return o;
        }
        if (ref.status != reference::Status::kSolved) {
            fail("reference solver: " + o.ref_status);
            return o;
        }
        if (!gen_solved && !(open && gen_infeasible)) fail("reference solved, generated " + o.gen_status);
        if (g.rc != 0 || g.U.empty()) return o;
        const int N = t.host.N;
        Eigen::VectorXd U(2 * N);
        for (int k = 0; k < 2 * N; ++k) U[k] = g.U[static_cast<std::size_t>(k)] - t.host.u_ref[k];
        o.u_error = (U - ref.x.head(2 * N)).lpNorm<Eigen::Infinity>();
        o.violation = violation(t.host, U);
        const double J = objective_of(t.host, U), J_star = ref.objective;
        o.gap = (J - J_star) / std::max(1.0, std::abs(J_star));
        o.detail += fmt::format(" obj {:.9e} ref {:.9e}", J, J_star);
        if (!gen_solved) return o;
        if (o.violation > tol_.violation) fail(fmt::format("violation {:.3e} > {:.0e}", o.violation, tol_.violation));
        if (o.u_error > tol_.u) {
            // U* may not be unique (R = 0, flat costs): then the point must be as good and satisfy the KKT conditions.
            const auto& qp = spec_.terminal == TerminalSet::kEllipsoid ? with_terminal_weight(t.host.qp, terminal_index(t.host), terminal_P(), t.ref.mu) : t.host.qp;
            o.kkt = kkt_residual(qp, rollout_point(t.host, U), tol_.active);
            if (tol_.strict_u || o.gap > tol_.gap || o.kkt > tol_.kkt)
                fail(fmt::format("|U - U*| = {:.3e} > {:.0e}, objective gap {:.2e}, KKT residual {:.2e}", o.u_error, tol_.u, o.gap, o.kkt));
        }
        return o;
    }

private:
    ProblemSpec spec_;
    SolverTraits traits_;
    Tolerances tol_;
};

/// Runs the solver's Cortex-M4F build under QEMU on every step of `sequences` (tests/target/target_crosscheck.c).
std::vector<GeneratedResult> run_on_target(const std::string& elf, const SolverTraits& traits, const std::vector<Sequence>& sequences,
                                           std::uint32_t max_iterations, bool fixed_iterations) {
    const int N = traits.N, slots = std::max(1, traits.max_obstacles);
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
            append_bytes(records, in.previous_input ? 1.0f : 0.0f);
            for (int i = 0; i < 2; ++i) append_bytes(records, in.previous_input ? static_cast<float>((*in.previous_input)[static_cast<std::size_t>(i)]) : 0.0f);
            ++count;
        }
    const std::uint32_t header[6] = {0x4d504332u, count, static_cast<std::uint32_t>(N), static_cast<std::uint32_t>(slots),
                                     max_iterations, fixed_iterations ? 1u : 0u};
    std::vector<char> file;
    append_bytes(file, header);
    file.insert(file.end(), records.begin(), records.end());
    std::vector<char> out;
    if (!run_qemu(elf, traits.header, file, out)) return {};
    std::vector<GeneratedResult> results;
    std::size_t pos = 0;
    for (std::uint32_t i = 0; i < count; ++i) {
        GeneratedResult r;
        r.U.resize(static_cast<std::size_t>(2 * N));
        float command[2];
        std::int32_t ints[3];
        std::uint32_t counts[2];
        bool ok = true;
        for (double& v : r.U) {
            float f = 0;
            ok = ok && read_bytes(out, pos, f);
            v = f;
        }
        ok = ok && read_bytes(out, pos, command) && read_bytes(out, pos, ints) && read_bytes(out, pos, counts);
        if (!ok) break;
        r.command = {command[0], command[1]};
        r.info.status = ints[0];
        r.info.iterations = ints[1];
        r.polished = ints[2];
        r.replan_instructions = counts[0];
        r.solve_instructions = counts[1];
        results.push_back(r);
    }
    return results;
}

/// Reads shared/benchmark-H/H_nN_rR/instances.txt (and ustar.txt): the sequence as certified there.
struct SharedH {
    std::vector<Instance> steps;
    std::vector<std::vector<double>> ustar;  // absolute inputs, empty for an uncertified QP
};
SharedH read_shared_h(const std::string& dir, int N) {
    SharedH h;
    std::ifstream in(dir + "/instances.txt");
    if (!in) throw std::runtime_error("cannot read " + dir + "/instances.txt");
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream s(line);
        double reset;
        Instance step;
        s >> reset >> step.state[0] >> step.state[1] >> step.state[2];
        step.reference.resize(static_cast<std::size_t>(N + 1));
        for (auto& p : step.reference) s >> p[0] >> p[1] >> p[2];
        int n = 0;
        s >> n;
        for (int j = 0; j < n; ++j) {
            Obstacle o;
            s >> o[0] >> o[1] >> o[2];
            step.obstacles.push_back(o);
        }
        if (s) h.steps.push_back(step);
    }
    std::ifstream us(dir + "/ustar.txt");
    while (std::getline(us, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream s(line);
        int certified;
        double kkt, J, rounds;
        s >> certified >> kkt >> J >> rounds;
        std::vector<double> u(static_cast<std::size_t>(2 * N));
        for (double& v : u) s >> v;
        h.ustar.push_back(certified ? u : std::vector<double>{});
    }
    return h;
}

}  // namespace

int unicycle_harness_main(int argc, char** argv, const SolverTraits& traits, UnicycleSolver& solver) {
    CLI::App app{"Cross-check " + traits.header + " against the reference solver"};
    int cases = 500;
    unsigned seed = 1;
    std::string json_file, dump_dir, qemu_elf, allow_file, compare_h;
    std::vector<std::string> replay, families;
    bool verbose = false, per_iteration = false;
    std::uint32_t max_iterations = 0;
    int hard_steps = 60;
    double max_u_error = 0;
    app.add_flag("--per-iteration", per_iteration,
                 "with --qemu: instructions per iteration on the benchmark sequences (runs of 2 and 5 iterations)");
    app.add_option("--qemu", qemu_elf, "run the instances on the Cortex-M4F build of this solver under QEMU")->check(CLI::ExistingFile);
    app.add_option("--max-iterations", max_iterations, "with --qemu: the solver's cap instead of the spec's");
    app.add_flag("--verbose", verbose, "print every instance's outcome");
    app.add_option("--cases", cases, "random, edge and degenerate instances (besides the benchmark and paper families)");
    app.add_option("--seed", seed, "random seed");
    app.add_option("--hard-steps", hard_steps, "steps of the hard sequence (H: 60; HF, at the 10 Hz step: 600)")->check(CLI::Range(1, 100000));
    app.add_option("--max-u-error", max_u_error, "fail every solved instance whose |U - U*| exceeds this (no allowance for a flat U*)")
        ->check(CLI::PositiveNumber);
    app.add_option("--json", json_file, "write a JSON report");
    app.add_option("--dump-failures", dump_dir, "write each failing instance as a replayable case");
    app.add_option("--replay", replay, "replay dumped cases instead of generating instances")->check(CLI::ExistingFile);
    app.add_option("--allow", allow_file, "allow-list: named failing cases with their measured bounds (JSON)");
    app.add_option("--compare-h", compare_h, "compare the generated sequence H with shared/benchmark-H/H_nN_rR");
    app.add_option("--families", families, "only these families (benchmark, benchmark_cold, hard, hard_cold, paper, random, edge, degenerate)");
    CLI11_PARSE(app, argc, argv);

    const Harness harness(read_problem_spec(traits.spec), traits, max_u_error);
    const ProblemSpec& spec = harness.spec();
    std::mt19937 rng(seed);
    auto wanted = [&](const std::string& f) { return families.empty() || std::find(families.begin(), families.end(), f) != families.end(); };
    auto exact = [&](const Instance& in) {
        const HostQp host = build_host_qp(spec, in);
        const auto r = harness.reference(host).result;
        return Pose{host.u_ref[0] + r.x[0], host.u_ref[1] + r.x[1], 0.0};
    };
    std::vector<Sequence> sequences;
    if (!replay.empty()) {
        for (const auto& file : replay) {
            std::ifstream in(file);
            const json j = json::parse(in);
            sequences.push_back({"replay", file, {instance_from_json(j.at("instance"))}});
        }
    } else {
        // BENCHMARK.md: each sequence in order (warm), then every QP once more cold.
        for (const auto& [family, make] :
             std::vector<std::pair<std::string, std::function<Sequence()>>>{{"benchmark", [&] { return benchmark_sequence(spec, exact); }},
                                                                            {"hard", [&] { return hard_sequence(spec, exact, hard_steps); }}}) {
            if (!wanted(family) && !wanted(family + "_cold")) continue;
            const Sequence seq = make();
            if (wanted(family)) sequences.push_back(seq);
            if (wanted(family + "_cold"))
                for (std::size_t t = 0; t < seq.steps.size(); ++t)
                    sequences.push_back({family + "_cold", fmt::format("{}-cold-{}", seq.name, t), {seq.steps[t]}});
        }
        if (wanted("paper"))
            for (auto& s : paper_sequences(spec, rng, 30)) sequences.push_back(std::move(s));
        if (wanted("random"))
            for (auto& s : random_instances(spec, rng, cases * 3 / 5)) sequences.push_back(std::move(s));
        if (wanted("edge"))
            for (auto& s : edge_instances(spec, rng, cases / 5)) sequences.push_back(std::move(s));
        if (wanted("degenerate"))
            for (auto& s : degenerate_instances(spec, rng, cases - cases * 3 / 5 - cases / 5)) sequences.push_back(std::move(s));
        add_previous_inputs(spec, rng, sequences);
    }

    if (!compare_h.empty()) {
        // The sequence H generated here against the one certified in shared/: states, references, obstacles, U*.
        const SharedH shared = read_shared_h(compare_h, traits.N);
        const Sequence ours = hard_sequence(spec, exact);
        double worst_state = 0, worst_ref = 0, worst_u = 0;
        bool same_obstacles = shared.steps.size() == ours.steps.size();
        for (std::size_t t = 0; t < std::min(shared.steps.size(), ours.steps.size()); ++t) {
            const auto &a = shared.steps[t], &b = ours.steps[t];
            for (int i = 0; i < 3; ++i) worst_state = std::max(worst_state, std::abs(a.state[static_cast<std::size_t>(i)] - b.state[static_cast<std::size_t>(i)]));
            for (std::size_t k = 0; k < a.reference.size(); ++k)
                for (int i = 0; i < 3; ++i) {
                    double d = std::abs(a.reference[k][static_cast<std::size_t>(i)] - b.reference[k][static_cast<std::size_t>(i)]);
                    if (i == 2) d = std::abs(std::remainder(d, 2 * M_PI));
                    worst_ref = std::max(worst_ref, d);
                }
            same_obstacles = same_obstacles && a.obstacles == b.obstacles;
            if (t < shared.ustar.size() && !shared.ustar[t].empty()) {
                const HostQp host = build_host_qp(spec, b);
                const auto r = harness.reference(host).result;
                for (int k = 0; k < 2 * traits.N; ++k)
                    worst_u = std::max(worst_u, std::abs(shared.ustar[t][static_cast<std::size_t>(k)] - (host.u_ref[k] + r.x[k])));
            }
        }
        fmt::print("sequence H against {}: {} QPs (shared {}), max |state difference| {:.2e}, max |reference difference| {:.2e}, "
                   "obstacles {}, max |U* difference| over the certified QPs {:.2e}\n",
                   compare_h, ours.steps.size(), shared.steps.size(), worst_state, worst_ref, same_obstacles ? "equal" : "DIFFER", worst_u);
        // Rounding only: the closed loop carries U*'s last digits into the states (R = 0 leaves U* flat to
        // about 1e-6 at N = 10, 20), measured at most 5.5e-7 in a state and 2.3e-6 in U*.
        if (shared.steps.size() != ours.steps.size() || worst_state > 2e-6 || worst_ref > 1e-9 || !same_obstacles || worst_u > 5e-6) {
            std::cerr << "the sequence H generated here differs from the shared one\n";
            return 1;
        }
    }

    if (per_iteration && !qemu_elf.empty()) {
        // Fixed iteration counts, tolerances 0: the difference of two runs is the cost of the iterations alone.
        std::vector<Sequence> bench;
        for (const auto& s : sequences)
            if (s.family == "benchmark" || s.family == "hard") bench.push_back(s);
        // Iterations 3 to 5, which every instance runs in full: later windows measure cheaper per stage at N = 4
        // than at N = 50, a difference not yet traced (BENCHMARKS.md, cost model).
        constexpr int kShort = 2, kLong = 5;
        const auto a = run_on_target(qemu_elf, traits, bench, kShort, true);
        const auto b = run_on_target(qemu_elf, traits, bench, kLong, true);
        if (a.size() != b.size() || a.empty()) return 1;
        // Only the instances that ran both counts in full (an interior point may stop early once it has no
        // digits left to gain, with the tolerances at 0).
        std::vector<double> per;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (a[i].info.iterations == kShort && b[i].info.iterations == kLong)
                per.push_back((static_cast<double>(b[i].solve_instructions) - static_cast<double>(a[i].solve_instructions)) /
                              static_cast<double>(kLong - kShort));
        if (per.empty()) {
            std::cerr << "no instance ran " << kShort << " and " << kLong << " iterations in full\n";
            return 1;
        }
        const Spread s = spread(per);
        fmt::print("{}: N = {}, instructions per iteration (over {} of the {} benchmark-sequence QPs) median {:.0f} max {:.0f}, per stage {:.0f}\n",
                   traits.header, traits.N, per.size(), a.size(), s.median, s.max, s.median / traits.N);
        return 0;
    }

    std::vector<GeneratedResult> target;
    if (!qemu_elf.empty()) {
        target = run_on_target(qemu_elf, traits, sequences, max_iterations, false);
        if (!one_result_per_step(target, sequences)) return 1;
    }
    const auto allowances = read_allow_list(allow_file, traits.name + (qemu_elf.empty() ? "" : ":qemu"));
    std::set<std::string> allowance_used;
    std::map<std::string, FamilyStats> stats;
    std::map<std::string, std::vector<double>> instructions, iterations;
    std::map<std::string, std::vector<ActiveSet>> active;
    json failures = json::array();
    int total = 0, failed = 0, allowed = 0;
    std::size_t target_index = 0;
    for (const auto& seq : sequences) {
        solver.init();
        for (std::size_t t = 0; t < seq.steps.size(); ++t) {
            const Instance& in = seq.steps[t];
            GeneratedResult g;
            if (target.empty()) g.rc = solver.solve(in, g.info, g.U, g.command);
            else g = target[target_index++];
            const Truth truth = harness.truth(in);
            const Outcome o = harness.judge(truth, g);
            if (seq.family == "hard" && truth.ref.result.status == reference::Status::kSolved)
                active["hard"].push_back(active_set(truth.host, truth.ref.result.x.head(2 * traits.N)));
            iterations[seq.family].push_back(g.info.iterations);
            if (!target.empty()) instructions[seq.family].push_back(g.replan_instructions);
            if (verbose)
                fmt::print("{} step {}: ref {} gen {} it {} |U-U*| {:.3e} viol {:.3e} gap {:.2e} {}{}\n", seq.name, t, o.ref_status,
                           o.gen_status, o.iterations, o.u_error, o.violation, o.gap, o.detail,
                           target.empty() ? std::string() : fmt::format(" polished {} instructions {}", g.polished, g.replan_instructions));
            const std::string case_name = fmt::format("{}:{}", seq.name, t);
            bool pass = o.pass;
            if (!pass) {
                const auto a = allowances.find(case_name);
                if (a != allowances.end() && a->second.covers(o.u_error, o.gap, o.violation, harness.tol().gap, harness.tol().violation)) {
                    pass = true;
                    ++allowed;
                    allowance_used.insert(case_name);
                    std::cerr << "ALLOWED " << case_name << ": " << o.reason << " (" << a->second.reason << ")\n";
                }
            }
            stats[seq.family].add(o.u_error, o.violation, o.iterations, pass);
            ++total;
            if (pass) continue;
            ++failed;
            json f = {{"family", seq.family}, {"case", case_name}, {"reason", o.reason}, {"reference_status", o.ref_status},
                      {"generated_status", o.gen_status}, {"u_error", o.u_error}, {"violation", o.violation}, {"gap", o.gap},
                      {"instance", instance_json(in)}, {"warm_started", t > 0}, {"spec", traits.spec}};
            if (failures.size() < 30) std::cerr << "FAIL " << case_name << ": " << o.reason << "\n";
            failures.push_back(f);
            if (!dump_dir.empty()) {
                std::filesystem::create_directories(dump_dir);
                std::ofstream(std::filesystem::path(dump_dir) / fmt::format("{}-{}-{}.json", traits.name, seq.name, t)) << f.dump(2) << "\n";
            }
        }
    }
    for (const auto& [name, a] : allowances)
        if (!allowance_used.count(name)) std::cerr << "allow-list entry " << name << " was not needed (" << a.reason << ")\n";

    json report = {{"solver", traits.header}, {"precision", traits.float32 ? "float32" : "float64"},
                   {"tolerance_u", harness.tol().u}, {"tolerance_violation", harness.tol().violation},
                   {"tolerance_gap", harness.tol().gap}, {"families", json::object()}};
    report_families(stats, report);
    report["failures"] = failures;
    for (const auto& [family, v] : iterations) {
        const Spread it = spread(v);
        report["families"][family]["iterations"] = {{"median", it.median}, {"max", it.max}};
    }
    if (!target.empty()) {
        // Instructions per replan (QEMU -icount: retired instructions, not cycles) of every family.
        fmt::print("{:<16} {:>10} {:>10} {:>10} {:>10} {:>8} {:>10}\n", "target family", "median", "p90", "p99", "max", "max/med",
                   "iterations");
        for (const auto& [family, v] : instructions) {
            const Spread s = spread(v), it = spread(iterations[family]);
            fmt::print("{:<16} {:>10.0f} {:>10.0f} {:>10.0f} {:>10.0f} {:>8.2f} {:>5.0f}/{:<4.0f}\n", family, s.median, s.p90, s.p99,
                       s.max, s.median > 0 ? s.max / s.median : 0.0, it.median, it.max);
            report["families"][family]["instructions"] = {{"median", s.median}, {"p90", s.p90}, {"p99", s.p99}, {"max", s.max}};
        }
    }
    if (!active["hard"].empty()) {
        // BENCHMARK.md's statistics of sequence H, from the reference solutions.
        std::vector<double> counts;
        int with1 = 0, with3 = 0;
        std::map<std::string, int> qps;
        for (const auto& a : active["hard"]) {
            counts.push_back(a.active);
            with1 += a.active >= 1;
            with3 += a.active >= 3;
            for (const auto& [g, n] : a.groups)
                if (n > 0) qps[g]++;
        }
        const Spread c = spread(counts);
        fmt::print("sequence H, reference: {} QPs with >= 1 / >= 3 active rows {} / {}, active rows median {:.1f} max {:.0f}; QPs with an "
                   "active v {} / w {} / cone {} / workspace {} ({} violated) / obstacle {} ({} violated)\n",
                   counts.size(), with1, with3, c.median, c.max, qps["v"], qps["w"], qps["cone"], qps["workspace"], qps["workspace_violated"],
                   qps["obstacle_active"], qps["obstacle_violated"]);
        report["hard_active_set"] = {{"qps", counts.size()}, {"with_1", with1}, {"with_3", with3}, {"median", c.median}, {"max", c.max},
                                     {"qps_per_group", qps}};
    }
    if (!json_file.empty()) std::ofstream(json_file) << report.dump(2) << "\n";
    fmt::print("{}: {} passed ({} allowed by name), {} failed\n", traits.header, total - failed, allowed, failed);
    return failed == 0 ? 0 : 1;
}

}  // namespace magmpc::crosscheck
