#include "report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>

namespace rodbot {

void write_csv(const RunResult& run, const std::string& path) {
    std::ofstream out(path);
    out << "t,x,y,theta,x_ref,y_ref,theta_ref,v_cmd,omega_cmd,frequency,amplitude_mT,error,lateral,clearance,x_tracked,y_tracked\n";
    char line[512];
    for (const Sample& q : run.samples) {
        std::snprintf(line, sizeof line, "%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.4f,%.4f,%.6f,%.6f,%.6f,%.6f,%.6f\n", q.t, q.x,
                      q.y, q.theta, q.xr, q.yr, q.thetar, q.v_cmd, q.omega_cmd, q.frequency, q.amplitude, q.error,
                      q.lateral, std::isfinite(q.clearance) ? q.clearance : 1e9, q.xt, q.yt);
        out << line;
    }
}

int write_predictions(const Scenario& s, const RunResult& run, const std::string& path, int count) {
    std::vector<const Replan*> chosen;
    std::vector<const Replan*> candidates;
    for (const Replan& r : run.replans)
        if (r.t >= s.transient && r.predicted.size() > 1) candidates.push_back(&r);
    if (candidates.empty()) return 0;
    // With obstacles: half of them while passing the nearest one (the replans whose plan comes closest), the
    // rest spread over the run; without: spread evenly.
    if (!s.obstacles.empty()) {
        std::vector<std::pair<double, const Replan*>> by_distance;
        for (const Replan* r : candidates) {
            double d = INFINITY;
            for (const auto& p : r->predicted)
                for (const Obstacle& o : s.obstacles) d = std::min(d, std::hypot(p[0] - o.x, p[1] - o.y) - o.radius);
            by_distance.emplace_back(d, r);
        }
        std::sort(by_distance.begin(), by_distance.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        // every third of the closest ones, so that the plans drawn are a few replans apart
        for (std::size_t i = 0; i < by_distance.size() && static_cast<int>(chosen.size()) < count / 2; i += 3) chosen.push_back(by_distance[i].second);
    }
    const int rest = count - static_cast<int>(chosen.size());
    for (int i = 0; i < rest; ++i) chosen.push_back(candidates[candidates.size() * static_cast<std::size_t>(i) / static_cast<std::size_t>(rest)]);
    std::sort(chosen.begin(), chosen.end(), [](const Replan* a, const Replan* b) { return a->t < b->t; });
    chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
    std::ofstream out(path);
    out << "t,k,x,y\n";
    for (const Replan* r : chosen) {
        for (std::size_t k = 0; k < r->predicted.size(); ++k)
            out << r->t << "," << k << "," << r->predicted[k][0] << "," << r->predicted[k][1] << "\n";
        out << "\n\n";
    }
    return static_cast<int>(chosen.size());
}

nlohmann::ordered_json metrics_json(const Metrics& m) {
    return {{"rms_error_um", 1e3 * m.rms_error},
            {"sd_error_um", 1e3 * m.sd_error},
            {"peak_lateral_um", 1e3 * m.peak_lateral},
            {"min_clearance_um", std::isfinite(m.min_clearance) ? nlohmann::ordered_json(1e3 * m.min_clearance) : nlohmann::ordered_json(nullptr)},
            {"rms_error_near_obstacle_um", 1e3 * m.rms_error_near_obstacle},
            {"rms_error_away_um", 1e3 * m.rms_error_away},
            {"rms_error_bound_um", 1e3 * m.rms_error_bound},
            {"input_violations", m.input_violations},
            {"replans", m.replans},
            {"infeasible", m.infeasible},
            {"not_solved", m.not_solved},
            {"inside_boundary_replans", m.inside_boundary_replans},
            {"iterations_mean", m.iterations_mean},
            {"iterations_max", m.iterations_max},
            {"field_saturated_ticks", m.field_saturated_ticks},
            {"field_fault_ticks", m.field_fault_ticks},
            {"frequency_capped_ticks", m.frequency_capped_ticks},
            {"omega_sign_changes_near_obstacle", m.omega_sign_changes_near_obstacle},
            {"omega_reversals_per_minute", m.omega_reversals_per_minute},
            {"omega_variation_per_second", m.omega_variation_per_second},
            {"replans_at_cap", m.replans_at_cap},
            {"pose_outliers_rejected", m.pose_outliers_rejected},
            {"frames_dropped", m.frames_dropped},
            {"frames_outliers", m.frames_outliers},
            {"firmware_faults", m.firmware_faults},
            {"missed_ticks", m.missed_ticks},
            {"tick_instructions_max", m.tick_instructions_max},
            {"solve_instructions_max", m.solve_instructions_max},
            {"finite", m.finite},
            {"planner_best_rms_um", std::isfinite(m.planner_best_rms) ? nlohmann::ordered_json(1e3 * m.planner_best_rms) : nlohmann::ordered_json(nullptr)},
            {"planner_best_margin_rms_um", std::isfinite(m.planner_best_margin_rms) ? nlohmann::ordered_json(1e3 * m.planner_best_margin_rms) : nlohmann::ordered_json(nullptr)},
            {"detour_replans", m.detour_replans},
            {"detour_cold", m.detour_cold},
            {"detour_side_changes", m.detour_side_changes},
            {"detour_wall_ms_p50", m.detour_wall_ms_p50},
            {"detour_wall_ms_p99", m.detour_wall_ms_p99},
            {"detour_wall_ms_max", m.detour_wall_ms_max}};
}

nlohmann::ordered_json aggregate(const std::vector<Metrics>& runs) {
    nlohmann::ordered_json out;
    auto stat = [&](const char* name, const std::function<double(const Metrics&)>& get, bool larger_is_worse) {
        double sum = 0, sum2 = 0, worst = larger_is_worse ? -INFINITY : INFINITY;
        for (const Metrics& m : runs) {
            const double v = get(m);
            sum += v;
            sum2 += v * v;
            worst = larger_is_worse ? std::max(worst, v) : std::min(worst, v);
        }
        const double n = static_cast<double>(runs.size()), mean = sum / n;
        out[name] = {{"mean", mean}, {"sd", std::sqrt(std::max(0.0, sum2 / n - mean * mean))}, {"worst", worst}};
    };
    stat("rms_error_um", [](const Metrics& m) { return 1e3 * m.rms_error; }, true);
    stat("sd_error_um", [](const Metrics& m) { return 1e3 * m.sd_error; }, true);
    stat("peak_lateral_um", [](const Metrics& m) { return 1e3 * m.peak_lateral; }, true);
    if (!runs.empty() && std::isfinite(runs.front().min_clearance))
        stat("min_clearance_um", [](const Metrics& m) { return 1e3 * m.min_clearance; }, false);
    stat("rms_error_near_obstacle_um", [](const Metrics& m) { return 1e3 * m.rms_error_near_obstacle; }, true);
    stat("rms_error_away_um", [](const Metrics& m) { return 1e3 * m.rms_error_away; }, true);
    stat("rms_error_bound_um", [](const Metrics& m) { return 1e3 * m.rms_error_bound; }, true);
    stat("input_violations", [](const Metrics& m) { return m.input_violations; }, true);
    stat("infeasible", [](const Metrics& m) { return m.infeasible; }, true);
    stat("not_solved", [](const Metrics& m) { return m.not_solved; }, true);
    stat("inside_boundary_replans", [](const Metrics& m) { return m.inside_boundary_replans; }, true);
    stat("omega_sign_changes_near_obstacle", [](const Metrics& m) { return m.omega_sign_changes_near_obstacle; }, true);
    stat("omega_reversals_per_minute", [](const Metrics& m) { return m.omega_reversals_per_minute; }, true);
    stat("omega_variation_per_second", [](const Metrics& m) { return m.omega_variation_per_second; }, true);
    stat("replans_at_cap", [](const Metrics& m) { return m.replans_at_cap; }, true);
    stat("pose_outliers_rejected", [](const Metrics& m) { return m.pose_outliers_rejected; }, true);
    stat("missed_ticks", [](const Metrics& m) { return m.missed_ticks; }, true);
    stat("tick_instructions_max", [](const Metrics& m) { return m.tick_instructions_max; }, true);
    stat("solve_instructions_max", [](const Metrics& m) { return m.solve_instructions_max; }, true);
    if (!runs.empty() && std::isfinite(runs.front().planner_best_rms)) {
        stat("planner_best_rms_um", [](const Metrics& m) { return 1e3 * m.planner_best_rms; }, true);
        stat("planner_best_margin_rms_um", [](const Metrics& m) { return 1e3 * m.planner_best_margin_rms; }, true);
        stat("detour_replans", [](const Metrics& m) { return m.detour_replans; }, true);
        stat("detour_side_changes", [](const Metrics& m) { return m.detour_side_changes; }, true);
        stat("detour_wall_ms_p99", [](const Metrics& m) { return m.detour_wall_ms_p99; }, true);
        stat("detour_wall_ms_max", [](const Metrics& m) { return m.detour_wall_ms_max; }, true);
    }
    out["seeds"] = runs.size();
    return out;
}

bool write_plots(const Scenario& s, const std::string& csv, const std::string& predictions, const std::string& dir) {
    const std::string script_path = dir + "/plots.gp";
    std::ofstream gp(script_path);
    // noenhanced: titles print as written (enhanced text would turn obstacle_fast's '_' into a subscript);
    // the keys sit outside the plotting area, off the data
    gp << "set datafile separator ','\nset terminal pngcairo noenhanced size 1000,800 font 'DejaVu Sans,11'\n";
    gp << "set output '" << dir << "/trajectory.png'\nset size ratio -1\nset grid\nset key outside below\n"
       << "set offsets graph 0.08, graph 0.08, graph 0.08, graph 0.08\n";
    gp << "set xlabel 'x [mm]'\nset ylabel 'y [mm]'\nset title '" << s.name << ": trajectory (" << s.solver << ", "
       << s.replan_rate << " Hz" << (s.obstacles.empty() ? "" : s.obstacles_at_prediction ? ", half-spaces at the prediction" : ", half-spaces at the reference")
       << (s.detour.enabled ? ", detour planned" : "") << ")'\n";
    int id = 1;
    int arrow = 1;
    for (const Obstacle& o : s.obstacles) {
        // a drifting obstacle: its track (an arrow from where it appears) and its disc where the drift ends
        // (its stop, or the run's end); a random walk is not drawn
        const double moved = std::max(0.0, std::min(o.stop_at, s.duration) - o.appear_at);
        const double ex = o.x + o.vx * moved, ey = o.y + o.vy * moved;
        if (moved > 0 && (o.vx != 0 || o.vy != 0))
            gp << "set arrow " << arrow++ << " from " << o.x << "," << o.y << " to " << ex << "," << ey
               << " lc rgb '#aaaaaa' dt 3 head filled\n";
        gp << "set object " << id++ << " circle at " << ex << "," << ey << " size " << o.radius
           << " fc rgb '#aaaaaa' fs solid 0.5 noborder\n";
        gp << "set object " << id++ << " circle at " << ex << "," << ey << " size " << o.radius + s.robot_radius
           << " fs empty border rgb '#cc0000' dt 2\n";
    }
    gp << "plot '" << csv << "' every ::1 using 5:6 with lines lw 2 lc rgb '#888888' title 'reference', \\\n"
       << "     '' every ::1 using 2:3 with lines lw 1.5 lc rgb '#0055cc' title 'RodBot'";
    if (s.detour.enabled) gp << ", \\\n     '' every ::1 using 15:16 with lines lw 1.5 dt 3 lc rgb '#008800' title 'detour (the reference the MPC tracks)'";
    if (!predictions.empty())
        gp << ", \\\n     '" << predictions << "' every ::1 using 3:4 with linespoints lw 1 pt 7 ps 0.5 lc rgb '#e07000' title 'predicted (a few replans)'";
    if (!s.obstacles.empty()) gp << ", \\\n     NaN with lines lc rgb '#cc0000' dt 2 title 'boundary r_O + r_R'";
    gp << "\n";
    gp << "set output '" << dir << "/inputs.png'\nset size noratio\nset offsets 0, 0, 0, 0\nunset object\nunset arrow\nunset title\n"
       << "set terminal pngcairo noenhanced size 1000,700\nset key outside right top\n"
       << "set multiplot layout 2,1 title '" << s.name << ": inputs'\n"
       << "set xlabel 't [s]'\nset ylabel 'v [mm/s]'\nset yrange [-0.1:1.1]\n"
       << "plot '" << csv << "' every ::1 using 1:8 with steps lw 1.5 title 'v', 0 lc rgb 'red' dt 2 notitle, 1 lc rgb 'red' dt 2 title 'bounds'\n"
       << "set ylabel 'ω [rad/s]'\nset yrange [-0.45:0.45]\n"
       << "plot '' every ::1 using 1:9 with steps lw 1.5 title 'ω', 0.3927 lc rgb 'red' dt 2 title '±π/8', -0.3927 lc rgb 'red' dt 2 notitle\n"
       << "unset multiplot\nset yrange [*:*]\n";
    gp << "set output '" << dir << "/error.png'\nset terminal pngcairo noenhanced size 1000,450\nset key outside right top\n"
       << "set title '" << s.name << ": tracking error'\n"
       << "set xlabel 't [s]'\nset ylabel 'error [µm]'\n"
       << "plot '" << csv << "' every ::1 using 1:($12*1000) with lines title '‖p − p_r‖', '' every ::1 using 1:($13*1000) with lines title 'cross-track'\n";
    gp.close();
    const std::string cmd = "gnuplot '" + script_path + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    if (rc != 0) {
        std::cerr << "rodbot_sim: gnuplot failed (" << rc << ") on " << script_path << "\n";
        return false;
    }
    return true;
}

}  // namespace rodbot
