// The plot of a bridge record (magmpc-link plot): the trajectory against the reference, the currents, the
// field, the solve time and the faults, drawn by gnuplot from the frames the record holds.
#include <unistd.h>

#include <algorithm>
#include <array>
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

void plot_record(const std::string& record, const std::string& png) {
    const auto entries = read_record(record);
    Receiver tx, rx;
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("magmpc-plot-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream poses(dir / "poses.dat"), ref(dir / "reference.dat"), tel(dir / "telemetry.dat");
    std::vector<std::pair<std::uint32_t, std::array<float, 3>>> ref_samples;
    std::size_t n_tel = 0, n_pose = 0;
    for (const auto& e : entries) {
        if (e.dir == "tx") {
            for (const auto& f : tx.push(e.wire)) {
                if (f.which_payload == magmpc_link_Frame_pose_tag) {
                    const auto& p = f.payload.pose;
                    poses << p.stamp_ms << ' ' << p.x << ' ' << p.y << ' ' << p.theta << '\n';
                    ++n_pose;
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
                tel << t.time_ms << ' ' << t.faults << ' ' << t.solve_instructions;
                for (std::size_t i = 0; i < 3; ++i) tel << ' ' << 1e3f * (i < t.field_count ? t.field[i] : 0.0f);
                for (std::size_t i = 0; i < 8; ++i) tel << ' ' << (i < t.currents_count ? t.currents[i] : 0.0f);
                tel << '\n';
                ++n_tel;
            }
        }
    }
    std::sort(ref_samples.begin(), ref_samples.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& s : ref_samples) ref << s.second[0] << ' ' << s.second[1] << '\n';
    poses.close();
    ref.close();
    tel.close();
    if (n_tel == 0) throw std::runtime_error(record + ": no telemetry in the record, nothing to plot");
    const fs::path script = dir / "plot.gp";
    {
        std::ofstream g(script);
        auto q = [](const fs::path& p) { return "'" + p.string() + "'"; };
        g << "set terminal pngcairo size 1400,1000 font ',10'\nset output " << q(png) << "\n"
          << "set multiplot layout 2,2 title " << q(fs::path(record).filename()) << "\nset grid\n"
          << "set title 'trajectory'\nset xlabel 'x [mm]'\nset ylabel 'y [mm]'\nset size ratio -1\n"
          << "plot " << (ref_samples.empty() ? "" : q(dir / "reference.dat") + " using 1:2 with linespoints pt 7 ps 0.5 title 'reference', ")
          << (n_pose ? q(dir / "poses.dat") + " using 2:3 with lines lw 2 title 'poses'" : "1/0 notitle") << "\n"
          << "set size noratio\nset title 'coil currents'\nset xlabel 'board time [s]'\nset ylabel 'A'\n"
          << "plot for [e=0:7] " << q(dir / "telemetry.dat") << " using ($1/1000):(column(7+e)) with lines title sprintf('coil %d', e)\n"
          << "set title 'field at the robot (model)'\nset ylabel 'mT'\n"
          << "plot " << q(dir / "telemetry.dat") << " using ($1/1000):4 with lines title 'Bx', '' using ($1/1000):5 with lines title 'By', "
          << "'' using ($1/1000):6 with lines title 'Bz'\n"
          << "set title 'solve and faults'\nset ylabel 'solve instructions (board counter)'\nset y2label 'fault bits'\n"
          << "set y2tics\nplot " << q(dir / "telemetry.dat") << " using ($1/1000):3 with steps title 'solve', '' using ($1/1000):2 "
          << "axes x1y2 with steps lw 2 title 'faults'\nunset multiplot\n";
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
