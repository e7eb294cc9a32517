// NAME_crosscheck for a generated linear-model solver (model ltv or lti): the generated C against the
// reference solver on many instances.
//
//   NAME_crosscheck [--cases N] [--seed S] [--json FILE] [--verbose] [--max-failures K] [--qemu ELF]
//                   [--dump-failures DIR] [--replay CASE.json…]
//
// Each instance is loaded into the generated solver as a user would (set_dynamics for ltv, set_bounds when
// it has run-time bounds, solve) and built again on the host by linear_qp_model.cpp (Eigen), solved by the
// reference solver — through the Lagrangian bisection when the spec has an ellipsoidal terminal set.
// Pass: the same status (solved vs. primal infeasible), ‖U − U*‖∞ and the hard violation of U after an exact
// rollout within the precision's tolerances, and the input to apply inside its bounds whatever the outcome.
// Families: regulation from random states, saturating ones, closed loops with warm start, and degenerate
// cases (zero state, equality input bounds, random per-stage bounds, an unreachable state bound).
// --qemu ELF runs every instance on the solver's Cortex-M4F build instead (float32 inputs either way).
// Compiled once into magmpc_crosscheck_core; the solver comes in through its binding (solver_binding.h).
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "harness_report.h"
#include "host_qp_model.h"
#include "linear_qp_model.h"
#include "linear_target_run.h"
#include "solver_binding.h"

namespace magmpc::crosscheck {

namespace {

using json = nlohmann::ordered_json;
// The solver's sizes and precision, set from its traits when the harness starts.
int N = 0, NX = 0, NU = 0;
bool kFloat32 = true;
double kTolU = 1e-3, kTolViolation = 1e-4, kTolGap = 1e-5;
/// Margins this close to 0 leave feasibility open: either status is right.
constexpr double kMarginBand = 1e-6;


struct Sequence {
    std::string family;
    std::vector<LinearInstance> steps;
};

/// An instance as JSON, self-contained (a dumped failure; bounds at ±1e30 mean none).
json matrix_json(const Eigen::MatrixXd& m) {
    json rows = json::array();
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
        json row = json::array();
        for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
        rows.push_back(row);
    }
    return rows;
}

Eigen::MatrixXd matrix_from_json(const json& j) {
    Eigen::MatrixXd m(static_cast<Eigen::Index>(j.size()), static_cast<Eigen::Index>(j.at(0).size()));
    for (Eigen::Index i = 0; i < m.rows(); ++i)
        for (Eigen::Index k = 0; k < m.cols(); ++k) m(i, k) = j.at(static_cast<std::size_t>(i)).at(static_cast<std::size_t>(k)).get<double>();
    return m;
}

json bounds_json(const std::vector<std::vector<double>>& b) {
    json out = json::array();
    for (const auto& stage : b) {
        json row = json::array();
        for (double v : stage) row.push_back(target_bound_value(v));
        out.push_back(row);
    }
    return out;
}

std::vector<std::vector<double>> bounds_from_json(const json& j) {
    std::vector<std::vector<double>> out;
    for (const auto& stage : j) {
        std::vector<double> row;
        for (const auto& v : stage) {
            const double d = v.get<double>();
            row.push_back(d >= 1e30 ? std::numeric_limits<double>::infinity()
                                    : (d <= -1e30 ? -std::numeric_limits<double>::infinity() : d));
        }
        out.push_back(row);
    }
    return out;
}

json instance_json(const LinearInstance& in) {
    json j = {{"x0", std::vector<double>(in.x0.data(), in.x0.data() + in.x0.size())}, {"A", json::array()}, {"B", json::array()}};
    for (const auto& a : in.A) j["A"].push_back(matrix_json(a));
    for (const auto& b : in.B) j["B"].push_back(matrix_json(b));
    if (in.bounds)
        j["bounds"] = {{"u_lo", bounds_json(in.bounds->u_lo)}, {"u_hi", bounds_json(in.bounds->u_hi)},
                       {"x_lo", bounds_json(in.bounds->x_lo)}, {"x_hi", bounds_json(in.bounds->x_hi)}};
    if (in.u_prev) j["u_prev"] = std::vector<double>(in.u_prev->data(), in.u_prev->data() + in.u_prev->size());
    return j;
}

LinearInstance instance_from_json(const json& j) {
    LinearInstance in;
    const auto x0 = j.at("x0").get<std::vector<double>>();
    in.x0 = Eigen::Map<const Eigen::VectorXd>(x0.data(), static_cast<Eigen::Index>(x0.size()));
    for (const auto& a : j.at("A")) in.A.push_back(matrix_from_json(a));
    for (const auto& b : j.at("B")) in.B.push_back(matrix_from_json(b));
    if (in.x0.size() != NX || in.A.size() != static_cast<std::size_t>(N) || in.B.size() != static_cast<std::size_t>(N))
        throw std::runtime_error("the case does not match this solver's N, NX");
    if (j.contains("bounds")) {
        const json& b = j.at("bounds");
        in.bounds = StageBounds{bounds_from_json(b.at("u_lo")), bounds_from_json(b.at("u_hi")), bounds_from_json(b.at("x_lo")),
                                bounds_from_json(b.at("x_hi"))};
    }
    if (j.contains("u_prev")) {
        const auto u = j.at("u_prev").get<std::vector<double>>();
        if (u.size() != static_cast<std::size_t>(NU)) throw std::runtime_error("the case's u_prev does not match this solver's NU");
        in.u_prev = Eigen::Map<const Eigen::VectorXd>(u.data(), NU);
    }
    return in;
}

Eigen::MatrixXd spec_matrix(const Matrix& m) {
    Eigen::MatrixXd e(static_cast<Eigen::Index>(m.size()), static_cast<Eigen::Index>(m[0].size()));
    for (Eigen::Index i = 0; i < e.rows(); ++i)
        for (Eigen::Index j = 0; j < e.cols(); ++j) e(i, j) = m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    return e;
}

class Generator {
public:
    Generator(const ProblemSpec& spec, unsigned seed) : s_(spec), rng_(seed) {}

    /// The dynamics of one instance: the spec's (lti) or a random, smoothly time-varying pair around a
    /// random nominal one (ltv): A_k = I + T·(M + δ_k), B_k = T·(B0 + δ'_k).
    void dynamics(LinearInstance& in) {
        in.A.clear();
        in.B.clear();
        if (s_.model == ModelType::kLti) {
            in.A.assign(N, spec_matrix(s_.A));
            in.B.assign(N, spec_matrix(s_.B));
            return;
        }
        std::normal_distribution<double> g(0.0, 1.0);
        const double T = s_.sample_time;
        Eigen::MatrixXd M(NX, NX), B0(NX, NU), dM(NX, NX), dB(NX, NU);
        for (int i = 0; i < NX; ++i)
            for (int j = 0; j < NX; ++j) {
                M(i, j) = 0.5 * g(rng_);
                dM(i, j) = 0.2 * g(rng_);
            }
        for (int i = 0; i < NX; ++i)
            for (int j = 0; j < NU; ++j) {
                B0(i, j) = g(rng_);
                dB(i, j) = 0.2 * g(rng_);
            }
        const double phase = std::uniform_real_distribution<double>(0, 6.28)(rng_);
        for (int k = 0; k < N; ++k) {
            const double w = std::sin(phase + 0.3 * k);
            in.A.push_back(Eigen::MatrixXd::Identity(NX, NX) + T * (M + w * dM));
            in.B.push_back(T * (B0 + w * dB));
        }
    }

    /// A state drawn inside the state bounds (scaled by `scale`; unbounded states get N(0, 1)·scale).
    Eigen::VectorXd state(double scale) {
        Eigen::VectorXd x(NX);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        std::normal_distribution<double> g(0.0, 1.0);
        for (int i = 0; i < NX; ++i) {
            const double lo = s_.x_lo[static_cast<std::size_t>(i)], hi = s_.x_hi[static_cast<std::size_t>(i)];
            if (std::isinf(lo) || std::isinf(hi)) x[i] = scale * g(rng_);
            else x[i] = 0.5 * (lo + hi) + scale * 0.5 * (hi - lo) * u(rng_);
        }
        return x;
    }

    /// An input inside the spec's bounds (N(0, 1) where there is none on a side).
    Eigen::VectorXd input() {
        Eigen::VectorXd u(NU);
        std::uniform_real_distribution<double> uni(0.0, 1.0);
        std::normal_distribution<double> g(0.0, 1.0);
        for (int i = 0; i < NU; ++i) {
            const double lo = s_.u_lo[static_cast<std::size_t>(i)], hi = s_.u_hi[static_cast<std::size_t>(i)];
            if (std::isinf(lo) || std::isinf(hi)) u[i] = std::clamp(g(rng_), lo, hi);
            else u[i] = lo + (hi - lo) * uni(rng_);
        }
        return u;
    }

    /// Random per-stage bounds inside the spec's (or around 0 where the spec has none).
    StageBounds random_bounds(bool equality_inputs) {
        StageBounds b;
        std::uniform_real_distribution<double> u(0.0, 1.0);
        auto pick = [&](double lo, double hi, double& out_lo, double& out_hi, bool equal) {
            if (std::isinf(lo)) lo = -2.0;
            if (std::isinf(hi)) hi = 2.0;
            const double a = lo + (hi - lo) * (0.0 + 0.45 * u(rng_));
            const double c = hi - (hi - lo) * (0.0 + 0.45 * u(rng_));
            out_lo = equal ? 0.5 * (a + c) : a;
            out_hi = equal ? 0.5 * (a + c) : c;
        };
        for (int k = 0; k < N; ++k) {
            std::vector<double> ul(NU), uh(NU), xl(NX), xh(NX);
            for (int i = 0; i < NU; ++i)
                pick(s_.u_lo[static_cast<std::size_t>(i)], s_.u_hi[static_cast<std::size_t>(i)], ul[static_cast<std::size_t>(i)],
                     uh[static_cast<std::size_t>(i)], equality_inputs && i == 0);
            for (int i = 0; i < NX; ++i) {
                const double lo = s_.x_lo[static_cast<std::size_t>(i)], hi = s_.x_hi[static_cast<std::size_t>(i)];
                // State bounds stay the spec's (they meet the terminal box, as set_bounds requires).
                if (std::isinf(lo) && std::isinf(hi)) {
                    xl[static_cast<std::size_t>(i)] = -std::numeric_limits<double>::infinity();
                    xh[static_cast<std::size_t>(i)] = std::numeric_limits<double>::infinity();
                } else {
                    xl[static_cast<std::size_t>(i)] = lo;
                    xh[static_cast<std::size_t>(i)] = hi;
                }
            }
            b.u_lo.push_back(ul);
            b.u_hi.push_back(uh);
            b.x_lo.push_back(xl);
            b.x_hi.push_back(xh);
        }
        return b;
    }

    std::mt19937& rng() { return rng_; }

private:
    const ProblemSpec& s_;
    std::mt19937 rng_;
};

struct Outcome {
    bool pass = true;
    std::string reason, ref_status, gen_status;
    double u_error = 0, violation = 0, gap = 0;
    int iterations = 0;
    std::string detail;
};


/// The generated solver on the host, as the board would run it.
GeneratedResult run_host(LinearSolver& solver, const LinearInstance& in) {
    GeneratedResult g;
    SolveInfo info;
    g.rc = solver.solve(in, info, g.U, g.input);
    g.status = info.status;
    g.iterations = info.iterations;
    g.detail = fmt::format("rp {:.2e} rd {:.2e}", info.primal_residual, info.dual_residual);
    return g;
}

/// The hard rows of a linear host QP among its rows (after the N·nx dynamics rows; a soft row takes two).
std::vector<int> hard_rows(const LinearQp& h) {
    std::vector<int> out;
    int row = h.N * h.nx;
    for (const auto& r : h.rows) {
        if (r.weight > 0) row += 2;
        else out.push_back(row++);
    }
    for (std::size_t i = 0; i < h.rate_rows.size(); ++i) out.push_back(row++);
    return out;
}

/// Judges a generated result against the reference solver's answer for the instance.
Outcome evaluate(const ProblemSpec& spec, const LinearInstance& in, const GeneratedResult& g) {
    Outcome o;
    const LinearQp host = build_linear_qp(spec, in);
    const LinearReference ref = solve_linear_reference(spec, host);
    o.ref_status = magmpc::reference::status_name(ref.result.status);
    o.gen_status = g.rc == 0 ? generated_status_name(g.status) : "bad_input";
    o.iterations = g.iterations;
    o.detail = fmt::format("{} mu {:.3e}", g.detail, ref.mu);
    // The input to apply is inside the first stage's bounds whatever happened.
    for (int i = 0; i < NU; ++i) {
        const double lo = in.bounds ? in.bounds->u_lo[0][static_cast<std::size_t>(i)] : spec.u_lo[static_cast<std::size_t>(i)];
        const double hi = in.bounds ? in.bounds->u_hi[0][static_cast<std::size_t>(i)] : spec.u_hi[static_cast<std::size_t>(i)];
        const double v = g.input[static_cast<std::size_t>(i)];
        if (!std::isfinite(v) || v < lo - 1e-6 * std::max(1.0, std::abs(lo)) || v > hi + 1e-6 * std::max(1.0, std::abs(hi))) {
            o.pass = false;
            o.reason = fmt::format("get_input {} = {} outside [{}, {}]", i, v, lo, hi);
            return o;
        }
    }
    const auto status = ref.result.status;
    const double margin = hard_margin(host.qp, hard_rows(host), N * NX);
    const bool open = std::abs(margin) <= kMarginBand;
    o.detail += fmt::format(" margin {:.3e}", margin);
    if (status == magmpc::reference::Status::kPrimalInfeasible || margin < -kMarginBand) {
        // An ellipsoid out of reach is certified only through the box around it, so the generated solver may
        // then stop at the iteration cap; it must not call the problem solved.
        const bool ok = g.rc == 0 && (g.status == MAGMPC_STATUS_PRIMAL_INFEASIBLE ||
                                      (ref.ellipsoid_infeasible && g.status == MAGMPC_STATUS_MAX_ITERATIONS));
        if (!ok && !open) {
            o.pass = false;
            o.reason = "reference infeasible, generated " + o.gen_status;
        }
        return o;
    }
    if (status != magmpc::reference::Status::kSolved) {
        o.pass = false;
        o.reason = "reference solver: " + o.ref_status;
        return o;
    }
    if (g.rc != 0 || g.status != MAGMPC_STATUS_SOLVED) {
        o.pass = false;
        o.reason = "reference solved, generated " + o.gen_status;
    }
    if (g.rc != 0) return o;
    o.u_error = (g.U - ref.result.x.head(N * NU)).lpNorm<Eigen::Infinity>();
    o.violation = linear_violation(spec, host, in, g.U);
    {
        Eigen::VectorXd z = Eigen::VectorXd::Zero(host.qp.num_variables());
        z.head(N * NU) = g.U;
        z.segment(N * NU, N * NX) = rollout(host, in, g.U);
        int slack = N * (NU + NX);
        for (const auto& r : host.rows)
            if (r.weight > 0) z[slack++] = std::max({0.0, z[r.index] - r.hi, r.lo - z[r.index]});
        o.gap = (host.qp.objective(z) - ref.result.objective) / std::max(1.0, std::abs(ref.result.objective));
    }
    if (o.pass && o.u_error > kTolU && o.gap > kTolGap) {
        o.pass = false;
        o.reason = fmt::format("|U - U*| = {:.3e} > {:.0e}, objective gap {:.2e}", o.u_error, kTolU, o.gap);
    }
    if (o.pass && o.violation > kTolViolation) {
        o.pass = false;
        o.reason = fmt::format("violation {:.3e} > {:.0e}", o.violation, kTolViolation);
    }
    return o;
}

/// Every step of `sequences` on the solver's Cortex-M4F build under QEMU (linear_target_run.h), in order; empty
/// when the run failed.
std::vector<GeneratedResult> run_on_target(const std::string& elf, const std::string& tag, const std::vector<Sequence>& sequences) {
    std::vector<TargetStep> steps;
    for (const auto& seq : sequences)
        for (std::size_t t = 0; t < seq.steps.size(); ++t) steps.push_back({&seq.steps[t], t == 0});
    return run_linear_on_target(elf, tag, N, NX, NU, steps);
}

std::vector<Sequence> instances(const ProblemSpec& spec, Generator& gen, int cases) {
    std::vector<Sequence> out;
    const int regulation = cases * 2 / 5, saturating = cases / 5, degenerate = cases - regulation - saturating - cases / 5;
    for (int c = 0; c < regulation; ++c) {
        LinearInstance in;
        gen.dynamics(in);
        in.x0 = gen.state(0.8);
        if (spec.rate && c % 4 != 3) in.u_prev = gen.input();  // (one in four with the input in force forgotten)
        out.push_back({"regulation", {in}});
    }
    for (int c = 0; c < saturating; ++c) {
        LinearInstance in;
        gen.dynamics(in);
        in.x0 = gen.state(3.0);
        if (spec.rate) in.u_prev = gen.input();
        out.push_back({"saturating", {in}});
    }
    // Closed loops: the plant is the model itself, driven by the reference solver's first input.
    for (int c = 0; c < cases / 5 / 20 + 1; ++c) {
        Sequence seq{"closed_loop", {}};
        LinearInstance in;
        gen.dynamics(in);
        in.x0 = gen.state(0.9);
        if (spec.rate) in.u_prev = gen.input();
        for (int t = 0; t < 20; ++t) {
            seq.steps.push_back(in);
            const LinearQp host = build_linear_qp(spec, in);
            const LinearReference ref = solve_linear_reference(spec, host);
            if (ref.result.status != magmpc::reference::Status::kSolved) break;
            in.x0 = in.A[0] * in.x0 + in.B[0] * ref.result.x.head(NU);
            if (spec.rate) in.u_prev = Eigen::VectorXd(ref.result.x.head(NU));  // the input applied is the one in force
            std::rotate(in.A.begin(), in.A.begin() + 1, in.A.end());
            std::rotate(in.B.begin(), in.B.begin() + 1, in.B.end());
        }
        out.push_back(seq);
    }
    for (int c = 0; c < degenerate; ++c) {
        LinearInstance in;
        gen.dynamics(in);
        switch (c % 4) {
            case 0:  // at the origin: nothing to do (with rate terms: from an input in force far outside its bounds)
                in.x0 = Eigen::VectorXd::Zero(NX);
                if (spec.rate) in.u_prev = 10.0 * gen.input() + Eigen::VectorXd::Constant(NU, 5.0);
                break;
            case 1:
                in.x0 = gen.state(0.5);
                in.bounds = gen.random_bounds(true);  // an equality input bound
                break;
            case 2:
                in.x0 = gen.state(0.5);
                in.bounds = gen.random_bounds(false);
                break;
            default:
                in.x0 = gen.state(0.5);
                for (int i = 0; i < NX; ++i) {
                    // Far outside a bounded state: x_1 cannot be brought inside (hard bounds: infeasible).
                    const double lo = spec.x_lo[static_cast<std::size_t>(i)], hi = spec.x_hi[static_cast<std::size_t>(i)];
                    if (!std::isinf(hi) && !std::isinf(lo)) {
                        in.x0[i] = hi + 20.0 * (hi - lo);
                        break;
                    }
                }
        }
        out.push_back({"degenerate", {in}});
    }
    return out;
}

}  // namespace

int linear_harness_main(int argc, char** argv, const SolverTraits& traits, LinearSolver& solver) {
    N = traits.N;
    NX = traits.NX;
    NU = traits.NU;
    kFloat32 = traits.float32;
    kTolU = kFloat32 ? 1e-3 : 1e-4;
    kTolViolation = kFloat32 ? 1e-4 : 1e-5;
    kTolGap = kFloat32 ? 1e-5 : 1e-7;
    CLI::App app{"Cross-check " + traits.header + " against the reference solver"};
    int cases = 500;
    unsigned seed = 1;
    std::string json_file;
    bool verbose = false;
    std::string allow_file;
    app.add_option("--allow", allow_file, "allow-list: named failing cases with their measured bounds (JSON)");
    app.add_option("--cases", cases, "instances (closed loops count 20 each)");
    app.add_option("--seed", seed, "random seed");
    app.add_option("--json", json_file, "write a JSON report");
    app.add_flag("--verbose", verbose, "print every instance's outcome");
    std::string qemu_elf, dump_dir;
    std::vector<std::string> replay;
    app.add_option("--qemu", qemu_elf, "run the instances on the Cortex-M4F build of this solver under QEMU")
        ->check(CLI::ExistingFile);
    app.add_option("--dump-failures", dump_dir, "write each failing instance as a replayable case");
    app.add_option("--replay", replay, "replay dumped cases instead of generating instances")->check(CLI::ExistingFile);
    CLI11_PARSE(app, argc, argv);

    const ProblemSpec spec = read_problem_spec(traits.spec);
    Generator gen(spec, seed);
    std::vector<Sequence> sequences;
    if (replay.empty()) {
        sequences = instances(spec, gen, cases);
    } else {
        for (const auto& file : replay) {
            std::ifstream in(file);
            sequences.push_back({"replay", {instance_from_json(json::parse(in).at("instance"))}});
        }
    }
    std::map<std::string, FamilyStats> stats;
    json failures = json::array();
    int total = 0, failed = 0;
    std::vector<GeneratedResult> target;
    std::size_t target_index = 0;
    if (!qemu_elf.empty()) {
        target = run_on_target(qemu_elf, traits.header, sequences);
        if (!one_result_per_step(target, sequences)) return 1;
    }
    const auto allowances = read_allow_list(allow_file, traits.name + (qemu_elf.empty() ? "" : ":qemu"));
    int allowed = 0;
    std::map<std::string, std::vector<double>> counts_by_family;
    for (std::size_t si = 0; si < sequences.size(); ++si) {
        const auto& seq = sequences[si];
        solver.init();
        for (std::size_t t = 0; t < seq.steps.size(); ++t) {
            const GeneratedResult g = target.empty() ? run_host(solver, seq.steps[t]) : target[target_index++];
            if (!target.empty()) counts_by_family[seq.family].push_back(g.instructions);
            Outcome o = evaluate(spec, seq.steps[t], g);
            const std::string case_name = fmt::format("{}-{}:{}", seq.family, si, t);
            if (!o.pass) {
                const auto a = allowances.find(case_name);
                if (a != allowances.end() && a->second.covers(o.u_error, o.gap, o.violation, kTolGap, kTolViolation)) {
                    o.pass = true;
                    ++allowed;
                    std::cerr << "ALLOWED " << case_name << ": " << o.reason << " (" << a->second.reason << ")\n";
                }
            }
            if (verbose)
                fmt::print("{} step {}: ref {} gen {} it {} |U-U*| {:.3e} viol {:.3e} {}\n", seq.family, t, o.ref_status,
                           o.gen_status, o.iterations, o.u_error, o.violation, o.detail);
            stats[seq.family].add(o.u_error, o.violation, o.iterations, o.pass);
            ++total;
            if (o.pass) continue;
            ++failed;
            if (failures.size() < 20) std::cerr << "FAIL " << case_name << ": " << o.reason << "\n";
            const json f = {{"family", seq.family}, {"case", case_name}, {"reason", o.reason}, {"warm_started", t > 0},
                            {"spec", traits.spec}, {"instance", instance_json(seq.steps[t])}};
            failures.push_back({{"family", seq.family}, {"case", case_name}, {"reason", o.reason}});
            if (!dump_dir.empty()) {
                std::filesystem::create_directories(dump_dir);
                std::ofstream(std::filesystem::path(dump_dir) / fmt::format("{}-{}-{}-{}.json", traits.name, seq.family, si, t))
                    << f.dump(2) << "\n";
            }
        }
    }
    json report = {{"solver", traits.header}, {"precision", kFloat32 ? "float32" : "float64"},
                   {"tolerance_u", kTolU}, {"tolerance_violation", kTolViolation}, {"families", json::object()}};
    report_families(stats, report);
    report["failures"] = failures;
    if (!target.empty()) {
        // Instructions of set_* + solve + get_input per instance (QEMU -icount: retired instructions).
        std::vector<double> counts;
        for (const auto& g : target) counts.push_back(g.instructions);
        const Spread all = spread(counts);
        fmt::print("target: instructions per solve median {:.0f} p90 {:.0f} p99 {:.0f} max {:.0f} over {} instances\n", all.median,
                   all.p90, all.p99, all.max, counts.size());
        report["target_instructions"] = {{"median", all.median}, {"p90", all.p90}, {"p99", all.p99}, {"max", all.max}};
        for (const auto& [family, v] : counts_by_family) {
            const Spread f = spread(v);
            report["families"][family]["instructions"] = {{"median", f.median}, {"p90", f.p90}, {"p99", f.p99}, {"max", f.max}};
        }
    }
    if (!json_file.empty()) std::ofstream(json_file) << report.dump(2) << "\n";
    fmt::print("{}: {} passed ({} allowed by name), {} failed\n", traits.header, total - failed, allowed, failed);
    return failed == 0 ? 0 : 1;
}

}  // namespace magmpc::crosscheck
