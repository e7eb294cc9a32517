// rodbot_sim SCENARIO.yaml -o DIR [--seeds K] [--first-seed S] [--plant harsh|simple|ideal] [--obstacles-at reference|prediction]
//            [--detour on|off] [--no-plots] [--firmware ELF]
//
// Runs a closed-loop scenario of the RodBot with the generated MPC solver; writes DIR/timeseries.csv (seed 0),
// DIR/metrics.json (every seed and the aggregate), and DIR/{trajectory,inputs,error}.png through gnuplot.
// Exit status: 0 ok, 2 bad scenario, 1 other failure.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "report.h"
#include <magmpc/yaml.h>
#include "scenario.h"
#include "simulation.h"

int main(int argc, char** argv) {
    CLI::App app{"rodbot_sim: closed-loop RodBot simulation with the generated MPC solver"};
    std::string scenario_path, out_dir;
    int seeds = 1, first_seed = 1;
    bool ideal = false, no_plots = false;
    std::string firmware, plant = "harsh", obstacles_at, detour;
    app.add_option("scenario", scenario_path, "scenario file (YAML)")->required();
    app.add_option("-o,--output", out_dir, "output directory")->required();
    app.add_option("--seeds", seeds, "noise seeds to run (metrics: mean, SD, worst)")->check(CLI::Range(1, 1000));
    app.add_option("--first-seed", first_seed, "the first of them (1 by default; the time series and plots are its)")
        ->check(CLI::Range(1, 1000000));
    app.add_option("--plant", plant, "harsh: the scenario's plant (default); simple: constant slip, heading only lagging, "
                   "every frame good; ideal: the simple plant without noise, latency, slip or lag mismatch")
        ->check(CLI::IsMember({"harsh", "simple", "ideal"}));
    app.add_flag("--ideal", ideal, "the same as --plant ideal");
    app.add_option("--obstacles-at", obstacles_at, "where the obstacles' half-spaces are linearised (default: the scenario's)")
        ->check(CLI::IsMember({"reference", "prediction"}));
    app.add_option("--detour", detour, "plan a detour round the obstacles on the reference (default: the scenario's)")
        ->check(CLI::IsMember({"on", "off"}));
    app.add_flag("--no-plots", no_plots, "skip gnuplot");
    app.add_option("--firmware", firmware, "run with the coil driver firmware in the loop: its lock-step ELF (rodbot_firmware_lockstep.elf) in QEMU -icount, deterministic");
    CLI11_PARSE(app, argc, argv);
    try {
        rodbot::Scenario s = rodbot::load_scenario(scenario_path);
        if (ideal) plant = "ideal";
        if (plant == "ideal") s = rodbot::ideal(s);
        if (plant == "simple") s = rodbot::simple_plant(s);
        if (!obstacles_at.empty()) s.obstacles_at_prediction = obstacles_at == "prediction";
        if (!detour.empty()) s.detour.enabled = detour == "on";
        std::filesystem::create_directories(out_dir);
        std::vector<rodbot::Metrics> all;
        rodbot::DetourInfo plan;
        std::vector<double> replan_wall_ms;  // the online detour's replans, every seed
        nlohmann::ordered_json per_seed = nlohmann::ordered_json::array();
        for (int seed = 0; seed < seeds; ++seed) {
            const rodbot::RunResult run =
                firmware.empty() ? rodbot::simulate(s, static_cast<std::uint64_t>(seed + first_seed))
                                 : rodbot::simulate_with_firmware(s, static_cast<std::uint64_t>(seed + first_seed), firmware, out_dir + "/qemu");
            all.push_back(run.metrics);
            plan = run.detour;
            replan_wall_ms.insert(replan_wall_ms.end(), run.online.wall_ms.begin(), run.online.wall_ms.end());
            per_seed.push_back(rodbot::metrics_json(run.metrics));
            if (seed == 0) {
                rodbot::write_csv(run, out_dir + "/timeseries.csv");
                const std::string predictions = out_dir + "/predictions.csv";
                const bool have_predictions = rodbot::write_predictions(s, run, predictions) > 0;
                if (!no_plots && !rodbot::write_plots(s, out_dir + "/timeseries.csv", have_predictions ? predictions : "", out_dir)) return 1;
            }
        }
        nlohmann::ordered_json doc = {{"scenario", s.name}, {"solver", s.solver}, {"replan_rate_hz", s.replan_rate},
                                      {"coils", s.coils}, {"ideal", plant == "ideal"}, {"plant", plant},
                                      {"obstacles_at", s.obstacles.empty() ? "" : (s.obstacles_at_prediction ? "prediction" : "reference")}, {"firmware", !firmware.empty()},
                                      {"detour", s.detour.enabled ? nlohmann::ordered_json{{"windows", plan.windows},
                                                                                          {"rms_offset_um", 1e3 * plan.rms_offset},
                                                                                          {"min_clearance_um", 1e3 * plan.min_clearance},
                                                                                          {"max_splice_um", 1e3 * plan.max_splice},
                                                                                          {"iterations", plan.iterations}}
                                                                  : nlohmann::ordered_json(nullptr)},
                                      {"online_detour_wall_ms", rodbot::online_detour(s) ? nlohmann::ordered_json{
                                           {"replans", replan_wall_ms.size()}, {"p50", rodbot::quantile(replan_wall_ms, 0.5)},
                                           {"p99", rodbot::quantile(replan_wall_ms, 0.99)}, {"max", rodbot::quantile(replan_wall_ms, 1.0)},
                                           {"clock", "host wall time"}} : nlohmann::ordered_json(nullptr)},
                                      {"aggregate", rodbot::aggregate(all)},
                                      {"per_seed", per_seed}};
        std::ofstream(out_dir + "/metrics.json") << doc.dump(2) << "\n";
        const auto& a = doc["aggregate"];
        std::printf("%s (%s, %g Hz%s%s%s, %d seed%s): RMS %.1f µm (SD %.1f), peak lateral %.1f µm", s.name.c_str(),
                    s.solver.c_str(), s.replan_rate, s.coils ? ", MFG-100 coils" : "", (", " + plant + " plant").c_str(),
                    firmware.empty() ? "" : ", firmware in QEMU", seeds,
                    seeds > 1 ? "s" : "", a["rms_error_um"]["mean"].get<double>(), a["sd_error_um"]["mean"].get<double>(),
                    a["peak_lateral_um"]["mean"].get<double>());
        if (a.contains("min_clearance_um")) std::printf(", min clearance %.1f µm (worst seed)", a["min_clearance_um"]["worst"].get<double>());
        if (rodbot::online_detour(s))
            std::printf(", detour replanned online (%zu replans, wall time p50 %.1f / p99 %.1f / max %.1f ms), planner's best %.1f µm "
                        "(%.1f with the margin)",
                        replan_wall_ms.size(), rodbot::quantile(replan_wall_ms, 0.5), rodbot::quantile(replan_wall_ms, 0.99),
                        rodbot::quantile(replan_wall_ms, 1.0), a["planner_best_rms_um"]["mean"].get<double>(),
                        a["planner_best_margin_rms_um"]["mean"].get<double>());
        else if (s.detour.enabled) std::printf(", detour planned (%d windows, %.1f µm RMS off the path)", plan.windows, 1e3 * plan.rms_offset);
        std::printf(", input violations %g\n", a["input_violations"]["worst"].get<double>());
    } catch (const magmpc::yaml::Error& e) {
        std::cerr << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "rodbot_sim: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
