// The plot of a bridge record (magmpc-link plot): the trajectory against the reference and its tracking error,
// the command in force, the coil currents' envelope, the field, the solve's instructions and status and the
// faults by name, drawn by gnuplot from the frames the record holds.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <sstream>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bridge.h"
#include "link.h"

namespace magmpc::link {

namespace {

/// Distance of (x, y) to the reference polyline [mm] (the tracking error of a pose).
double distance_to(const std::vector<std::array<float, 2>>& path, double x, double y) {
    double best = 1e300;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        const double ax = path[i][0], ay = path[i][1], dx = path[i + 1][0] - ax, dy = path[i + 1][1] - ay;
        const double len2 = dx * dx + dy * dy;
        const double s = len2 > 0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, std::hypot(x - (ax + s * dx), y - (ay + s * dy)));
    }
    if (path.size() == 1) best = std::hypot(x - path[0][0], y - path[0][1]);
    return best;
}

/// The fault bits of the protocol (enum Fault), each drawn as its own step line on the faults panel.
constexpr std::uint32_t kFaultBits[] = {magmpc_link_Fault_FAULT_POSE_TIMEOUT, magmpc_link_Fault_FAULT_COILS,
                                        magmpc_link_Fault_FAULT_SOLVER, magmpc_link_Fault_FAULT_DRIVER,
                                        magmpc_link_Fault_FLAG_REFERENCE_END};

}  // namespace

void plot_record(const std::string& record, const std::string& png) {
    const auto entries = read_record(record);
    Receiver tx, rx;
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("magmpc-plot-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream ref(dir / "reference.dat"), tel(dir / "telemetry.dat"), track(dir / "tracking.dat");
    std::vector<std::pair<std::uint32_t, std::array<float, 3>>> ref_samples;
    std::vector<std::array<float, 4>> pose_rows;  // stamp, x, y, θ
    std::size_t n_tel = 0;
    for (const auto& e : entries) {
        if (e.dir == "tx") {
            for (const auto& f : tx.push(e.wire)) {
                if (f.which_payload == magmpc_link_Frame_pose_tag) {
                    const auto& p = f.payload.pose;
                    pose_rows.push_back({static_cast<float>(p.stamp_ms), p.x, p.y, p.theta});
                } else if (f.which_payload == magmpc_link_Frame_reference_tag) {
                    const auto& r = f.payload.reference;
                    if (r.has_restart && r.restart) ref_samples.clear();
                    for (pb_size_t i = 0; i < r.samples_count; ++i)
                        ref_samples.push_back({r.first_index + i, {r.samples[i].x, r.samples[i].y, r.samples[i].theta}});
                }
            }
        } else if (e.dir == "rx") {
            for (const auto& f : rx.push(e.wire)) {
                if (f.which_payload != magmpc_link_Frame_telemetry_tag) continue;
                const auto& t = f.payload.telemetry;
                // time, solve instructions, status, v, ω, field ×3 [mT], the currents' min, max and max |I| [A],
                // then one column per fault bit (its level when set, NaN when clear)
                float lo = 0, hi = 0, peak = 0;
                for (pb_size_t i = 0; i < t.currents_count; ++i) {
                    lo = i ? std::min(lo, t.currents[i]) : t.currents[i];
                    hi = i ? std::max(hi, t.currents[i]) : t.currents[i];
                    peak = std::max(peak, std::abs(t.currents[i]));
                }
                tel << t.time_ms << ' ' << t.solve_instructions << ' ' << t.mpc_status << ' ' << t.v << ' ' << t.omega;
                for (std::size_t i = 0; i < 3; ++i) tel << ' ' << 1e3f * (i < t.field_count ? t.field[i] : 0.0f);
                tel << ' ' << lo << ' ' << hi << ' ' << peak;
                for (std::size_t b = 0; b < std::size(kFaultBits); ++b)
                    tel << ' ' << ((t.faults & kFaultBits[b]) ? std::to_string(b + 1) : std::string("NaN"));
                tel << '\n';
                ++n_tel;
            }
        }
    }
    std::sort(ref_samples.begin(), ref_samples.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::array<float, 2>> path;
    for (const auto& s : ref_samples) {
        ref << s.second[0] << ' ' << s.second[1] << '\n';
        path.push_back({s.second[0], s.second[1]});
    }
    for (const auto& p : pose_rows)
        track << p[0] << ' ' << p[1] << ' ' << p[2] << ' ' << (path.empty() ? 0.0 : distance_to(path, p[1], p[2])) << '\n';
    ref.close();
    tel.close();
    track.close();
    if (n_tel == 0) throw std::runtime_error(record + ": no telemetry in the record, nothing to plot");
    // The script is kept beside the image (PNG.gp, its data inlined by path in a temporary folder): what was drawn.
    const std::string script_text = [&] {
        std::ostringstream g;
        auto q = [](const fs::path& p) { return "'" + p.string() + "'"; };
        const std::string T = q(dir / "telemetry.dat"), P = q(dir / "tracking.dat");
        g << "set terminal pngcairo size 1400,1300 font ',10'\nset output " << q(png) << "\n"
          << "set termoption noenhanced  # titles as written (no subscripts from '_')\n"
          << "set multiplot layout 3,2 title " << q(fs::path(record).filename()) << "\nset grid\n"
          << "set title 'trajectory'\nset xlabel 'x [mm]'\nset ylabel 'y [mm]'\nset size ratio -1\n"
          << "plot " << (ref_samples.empty() ? "" : q(dir / "reference.dat") + " using 1:2 with linespoints pt 7 ps 0.5 title 'reference', ")
          << (pose_rows.empty() ? "1/0 notitle" : P + " using 2:3 with lines lw 2 title 'poses'") << "\n"
          << "set size noratio\nset title 'tracking error (pose to the reference path)'\nset xlabel 'board time [s]'\n"
          << "set ylabel 'mm'\nplot " << (pose_rows.empty() || path.empty() ? "1/0 notitle" : P + " using ($1/1000):4 with lines title 'error'")
          << "\n"
          << "set title 'command in force'\nset ylabel 'v [mm/s]'\nset y2label 'ω [rad/s]'\nset y2tics\n"
          << "plot " << T << " using ($1/1000):4 with steps title 'v', '' using ($1/1000):5 axes x1y2 with steps title 'ω'\n"
          << "unset y2tics\nunset y2label\nset title 'coil currents: envelope over the coils'\nset ylabel 'A'\n"
          << "plot " << T << " using ($1/1000):9:10 with filledcurves fs transparent solid 0.3 title 'min .. max', "
          << "'' using ($1/1000):11 with lines lw 2 title 'largest |I|'\n"
          << "set title 'field at the robot (model)'\nset ylabel 'mT'\n"
          << "plot " << T << " using ($1/1000):6 with lines title 'Bx', '' using ($1/1000):7 with lines title 'By', "
          << "'' using ($1/1000):8 with lines title 'Bz'\n"
          << "set title 'solve, status and faults'\nset ylabel 'solve instructions (board counter)'\n"
          << "set y2label 'MPC status / fault'\nset y2range [-0.5:" << std::size(kFaultBits) + 6.5 << "]\nset y2tics (";
        for (std::size_t b = 0; b < std::size(kFaultBits); ++b)
            g << (b ? ", " : "") << "'" << fault_names(kFaultBits[b]) << "' " << 7 + b;
        g << ")\nplot " << T << " using ($1/1000):2 with steps title 'solve', '' using ($1/1000):3 axes x1y2 with steps "
          << "title 'MPC status (0 solved … 6 not solved)'";
        for (std::size_t b = 0; b < std::size(kFaultBits); ++b)
            g << ", '' using ($1/1000):($" << 12 + b << "+6) axes x1y2 with steps lw 3 title '" << fault_names(kFaultBits[b]) << "'";
        g << "\nunset multiplot\n";
        return g.str();
    }();
    const fs::path script = png + ".gp";
    {
        std::ofstream g(script);
        g << script_text;
    }
    const std::string cmd = "gnuplot '" + script.string() + "' 2>'" + (dir / "gnuplot.log").string() + "'";
    const int rc = std::system(cmd.c_str());
    std::error_code ec;
    if (rc != 0 || !fs::exists(png)) {
        std::ifstream log(dir / "gnuplot.log");
        std::stringstream s;
        s << log.rdbuf();
        fs::remove_all(dir, ec);
        throw std::runtime_error("gnuplot failed on " + record + ": " + s.str());
    }
    fs::remove_all(dir, ec);
}

}  // namespace magmpc::link
