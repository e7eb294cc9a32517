// rodbot_report DIR…: the metric table of several rodbot_sim outputs (their metrics.json) as markdown,
// next to the experimental figures of Pieters et al. (RA-L 2016).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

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
    return status;
}
