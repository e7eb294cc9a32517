// rodbot_report DIR…: the metric table of several rodbot_sim outputs (their metrics.json) as markdown,
// next to the experimental figures of Pieters et al. (RA-L 2016).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

/// The runs round obstacles that move or appear (their metrics hold the planner's best): a table of their own.
void print_moving(int argc, char** argv) {
    bool header = false;
    for (int i = 1; i < argc; ++i) {
        std::ifstream in(std::string(argv[i]) + "/metrics.json");
        if (!in) continue;
        const auto m = nlohmann::json::parse(in);
        const auto& a = m["aggregate"];
        if (!a.contains("planner_best_rms_um")) continue;
        if (!header) {
            std::printf("\n| scenario | seeds | RMS error [µm] | planner's best, no margin / the margin [µm] | RMS / best | no-entry bound [µm] | "
                        "min clearance [µm] | ω reversals / min | replans at the cap | detour replans a run | replan wall time p50 / p99 / max [ms] |\n");
            std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
            header = true;
        }
        auto mean = [&](const char* k) { return a[k]["mean"].get<double>(); };
        const auto& w = m["online_detour_wall_ms"];
        std::printf("| %s (%s, %d Hz%s) | %d | %.1f ± %.1f (worst %.1f) | %.1f / %.1f | %.2f | %.1f | %.1f (worst seed) | %.2f | %.2f | %.1f | %.1f / %.1f / %.1f |\n",
                    m["scenario"].get<std::string>().c_str(), m["solver"].get<std::string>().c_str(),
                    static_cast<int>(m["replan_rate_hz"].get<double>()), m.value("firmware", false) ? ", firmware in QEMU" : "",
                    a["seeds"].get<int>(), mean("rms_error_um"), a["rms_error_um"]["sd"].get<double>(), a["rms_error_um"]["worst"].get<double>(),
                    mean("planner_best_rms_um"), mean("planner_best_margin_rms_um"), mean("rms_error_um") / mean("planner_best_rms_um"),
                    mean("rms_error_bound_um"), a["min_clearance_um"]["worst"].get<double>(), mean("omega_reversals_per_minute"),
                    mean("replans_at_cap"), mean("detour_replans"), w["p50"].get<double>(), w["p99"].get<double>(), w["max"].get<double>());
    }
}

}  // namespace

int main(int argc, char** argv) {
    std::printf("| scenario | seeds | RMS error [µm] | no-entry bound [µm] | SD [µm] | peak lateral [µm] | min clearance [µm] | error near / away from obstacle [µm] | ω reversals / min | ω variation [rad/s²] | replans at the cap | input violations | replans not solved |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    int status = 0;
    for (int i = 1; i < argc; ++i) {
        std::ifstream in(std::string(argv[i]) + "/metrics.json");
        if (!in) {
            std::fprintf(stderr, "rodbot_report: no metrics.json in %s\n", argv[i]);
            status = 1;
            continue;
        }
        const auto m = nlohmann::json::parse(in);
        const auto& a = m["aggregate"];
        auto ms = [&](const char* k) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.1f ± %.1f (worst %.1f)", a[k]["mean"].get<double>(), a[k]["sd"].get<double>(),
                          a[k]["worst"].get<double>());
            return std::string(buf);
        };
        std::string clearance = "–", near = "–", bound = "–";
        if (a.contains("min_clearance_um")) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.1f (worst seed)", a["min_clearance_um"]["worst"].get<double>());
            clearance = buf;
            std::snprintf(buf, sizeof buf, "%.0f / %.0f", a["rms_error_near_obstacle_um"]["mean"].get<double>(),
                          a["rms_error_away_um"]["mean"].get<double>());
            near = buf;
            if (a.contains("rms_error_bound_um")) {
                std::snprintf(buf, sizeof buf, "%.1f", a["rms_error_bound_um"]["mean"].get<double>());
                bound = buf;
            }
        }
        const std::string plant = m.value("plant", m["ideal"].get<bool>() ? "ideal" : "harsh");
        const std::string at = m.value("obstacles_at", "");
        std::string name = m["scenario"].get<std::string>() + " (" + m["solver"].get<std::string>() + ", " +
                           std::to_string(static_cast<int>(m["replan_rate_hz"].get<double>())) + " Hz" +
                           (at.empty() ? "" : ", half-spaces at the " + at) +
                           (m.contains("detour") && !m["detour"].is_null() ? ", detour planned" : "") + ", " +
                           (plant == "ideal" ? "no disturbances" : plant + " plant") +
                           (m["coils"].get<bool>() ? ", MFG-100 coils" : "") + (m.value("firmware", false) ? ", firmware in QEMU" : "") + ")";
        auto mean = [&](const char* k) { return a.contains(k) ? a[k]["mean"].get<double>() : NAN; };
        std::printf("| %s | %d | %s | %s | %.1f | %s | %s | %s | %.1f | %.2f | %.2f | %.0f | %.1f |\n", name.c_str(), a["seeds"].get<int>(),
                    ms("rms_error_um").c_str(), bound.c_str(), a["sd_error_um"]["mean"].get<double>(), ms("peak_lateral_um").c_str(),
                    clearance.c_str(), near.c_str(), mean("omega_reversals_per_minute"), mean("omega_variation_per_second"),
                    mean("replans_at_cap"), a["input_violations"]["worst"].get<double>(), a["not_solved"]["mean"].get<double>());
    }
    std::printf("| paper, loop following (experiment) | – | 87 | – | 57 | 160 (steady state) | – | – | – | – | – | – | – |\n");
    std::printf("| paper, obstacle avoidance (experiment) | – | – | – | – | – | centre outside the boundary (experiment 4 entered it) | 2–3× larger while avoiding | oscillated near the obstacle | – | – | – | – |\n");
    print_moving(argc, argv);
    return status;
}
