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
    out << "t,x,y,theta,x_ref,y_ref,theta_ref,v_cmd,omega_cmd,frequency,amplitude_mT,error,lateral,clearance\n";
    char line[512];
    for (const Sample& q : run.samples) {
        std::snprintf(line, sizeof line, "%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.4f,%.4f,%.6f,%.6f,%.6f\n", q.t, q.x,
                      q.y, q.theta, q.xr, q.yr, q.thetar, q.v_cmd, q.omega_cmd, q.frequency, q.amplitude, q.error,
                      q.lateral, std::isfinite(q.clearance) ? q.clearance : 1e9);
        out << line;
    }
}

nlohmann::ordered_json metrics_json(const Metrics& m) {
    return {{"rms_error_um", 1e3 * m.rms_error},
            {"sd_error_um", 1e3 * m.sd_error},
            {"peak_lateral_um", 1e3 * m.peak_lateral},
            {"min_clearance_um", std::isfinite(m.min_clearance) ? nlohmann::ordered_json(1e3 * m.min_clearance) : nlohmann::ordered_json(nullptr)},
            {"rms_error_near_obstacle_um", 1e3 * m.rms_error_near_obstacle},
            {"rms_error_away_um", 1e3 * m.rms_error_away},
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
            {"firmware_faults", m.firmware_faults},
            {"missed_ticks", m.missed_ticks},
            {"tick_instructions_max", m.tick_instructions_max},
            {"solve_instructions_max", m.solve_instructions_max},
            {"finite", m.finite}};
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
    stat("input_violations", [](const Metrics& m) { return m.input_violations; }, true);
    stat("infeasible", [](const Metrics& m) { return m.infeasible; }, true);
    stat("not_solved", [](const Metrics& m) { return m.not_solved; }, true);
    stat("inside_boundary_replans", [](const Metrics& m) { return m.inside_boundary_replans; }, true);
    stat("omega_sign_changes_near_obstacle", [](const Metrics& m) { return m.omega_sign_changes_near_obstacle; }, true);
    stat("missed_ticks", [](const Metrics& m) { return m.missed_ticks; }, true);
    stat("tick_instructions_max", [](const Metrics& m) { return m.tick_instructions_max; }, true);
    stat("solve_instructions_max", [](const Metrics& m) { return m.solve_instructions_max; }, true);
    out["seeds"] = runs.size();
    return out;
}

bool write_plots(const Scenario& s, const std::string& csv, const std::string& dir) {
    const std::string script_path = dir + "/plots.gp";
    std::ofstream gp(script_path);
    gp << "set datafile separator ','\nset terminal pngcairo size 900,800 font 'DejaVu Sans,11'\n";
    gp << "set output '" << dir << "/trajectory.png'\nset size ratio -1\nset grid\n"
       << "set offsets graph 0.08, graph 0.08, graph 0.08, graph 0.08\n";
    gp << "set xlabel 'x [mm]'\nset ylabel 'y [mm]'\nset title '" << s.name << ": trajectory'\n";
    int id = 1;
    for (const Obstacle& o : s.obstacles) {
        gp << "set object " << id++ << " circle at " << o.x << "," << o.y << " size " << o.radius
           << " fc rgb '#aaaaaa' fs solid 0.5 noborder\n";
        gp << "set object " << id++ << " circle at " << o.x << "," << o.y << " size " << o.radius + s.robot_radius
           << " fs empty border rgb '#cc0000' dt 2\n";
    }
    gp << "plot '" << csv << "' every ::1 using 5:6 with lines lw 2 lc rgb '#888888' title 'reference', \\\n"
       << "     '' every ::1 using 2:3 with lines lw 1.5 lc rgb '#0055cc' title 'RodBot'\n";
    gp << "set output '" << dir << "/inputs.png'\nset size noratio\nset offsets 0, 0, 0, 0\nunset object\nunset title\nset terminal pngcairo size 900,700\n"
       << "set multiplot layout 2,1 title '" << s.name << ": inputs'\n"
       << "set xlabel 't [s]'\nset ylabel 'v [mm/s]'\nset yrange [-0.1:1.1]\n"
       << "plot '" << csv << "' every ::1 using 1:8 with steps lw 1.5 title 'v', 0 lc rgb 'red' dt 2 notitle, 1 lc rgb 'red' dt 2 title 'bounds'\n"
       << "set ylabel 'ω [rad/s]'\nset yrange [-0.45:0.45]\n"
       << "plot '' every ::1 using 1:9 with steps lw 1.5 title 'ω', 0.3927 lc rgb 'red' dt 2 title '±π/8', -0.3927 lc rgb 'red' dt 2 notitle\n"
       << "unset multiplot\nset yrange [*:*]\n";
    gp << "set output '" << dir << "/error.png'\nset terminal pngcairo size 900,450\nset title '" << s.name << ": tracking error'\n"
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
