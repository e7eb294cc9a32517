// The bead of examples/linear/bead_track.yaml in closed loop (sequence L of the benchmark): the generated solver
// tracks H's square inside the soft diamond, the plant is the same discrete model moved by the solver's own
// command (warm, in order), and the run is written as a table and a plot:
//
//   bead_loop [--steps 400] [--out DIR] [--no-plot] [--max-rms MM] [--max-outside MM]
//
// DIR/bead_loop.csv (t, position, velocity, command, reference, status, iterations) and, through gnuplot,
// DIR/bead_loop.png: the path, the reference square and the diamond. Prints the RMS tracking error, the worst
// diamond violation, the statuses and the iterations; exits 1 when a step is refused or not `solved`, or a figure
// exceeds its --max-* bound.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "bead_track.h"

namespace {

using real = bead_track_real;
constexpr int N = BEAD_TRACK_N;
constexpr double T = BEAD_TRACK_SAMPLE_TIME;

/// H's square (corners (±1.8, ±1.8) mm, anticlockwise from (−1.8, −1.8), sides at 0.6, 1.2, 0.4, 0.6 mm/s):
/// position and the side's velocity at time t.
void square(double t, double out[4]) {
    constexpr double a = 1.8, lap = 24.0;
    double tau = std::fmod(t, lap);
    if (tau < 0) tau += lap;
    if (tau < 6.0) {
        out[0] = -a + 0.6 * tau, out[1] = -a, out[2] = 0.6, out[3] = 0;
    } else if (tau < 9.0) {
        out[0] = a, out[1] = -a + 1.2 * (tau - 6.0), out[2] = 0, out[3] = 1.2;
    } else if (tau < 18.0) {
        out[0] = a - 0.4 * (tau - 9.0), out[1] = a, out[2] = -0.4, out[3] = 0;
    } else {
        out[0] = -a, out[1] = a - 0.6 * (tau - 18.0), out[2] = 0, out[3] = -0.6;
    }
}

/// The spec's model: per axis p̈ = −5 ṗ + a, exact zero-order hold at T (the same numbers as the spec's A, B).
void plant(double x[4], const real u[2]) {
    const double e = std::exp(-5.0 * T), g = (1.0 - e) / 5.0, h = T / 5.0 - (1.0 - e) / 25.0;
    for (int axis = 0; axis < 2; ++axis) {
        const double p = x[axis], v = x[2 + axis], a = static_cast<double>(u[axis]);
        x[axis] = p + g * v + h * a;
        x[2 + axis] = e * v + g * a;
    }
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"examples/linear/bead_track.yaml in closed loop: path, reference and diamond"};
    int steps = 400;
    std::string out = ".";
    bool no_plot = false;
    double max_rms = INFINITY, max_outside = INFINITY;
    app.add_option("--steps", steps, "closed-loop steps (T = 0.05 s)")->check(CLI::Range(1, 100000));
    app.add_option("--out", out, "folder for bead_loop.csv and bead_loop.png");
    app.add_flag("--no-plot", no_plot, "skip gnuplot");
    app.add_option("--max-rms", max_rms, "fail when the RMS position error exceeds this [mm]");
    app.add_option("--max-outside", max_outside, "fail when the path leaves the diamond by more than this [mm]");
    CLI11_PARSE(app, argc, argv);
    std::filesystem::create_directories(out);

    static bead_track_workspace ws;
    if (bead_track_init(&ws, nullptr) != BEAD_TRACK_OK) return 1;
    double x[4] = {-1.2, -1.5, 0.0, 0.0};
    std::ofstream csv(out + "/bead_loop.csv");
    csv << "t,px,py,vx,vy,ax,ay,px_ref,py_ref,status,iterations\n";
    double sum_sq = 0, worst_outside = 0;
    int solved = 0, max_iterations = 0;
    for (int t = 0; t < steps; ++t) {
        real xr[N + 1][BEAD_TRACK_NX], x0[BEAD_TRACK_NX], u[BEAD_TRACK_NU];
        for (int k = 0; k <= N; ++k) {
            double s[4];
            square((t + k) * T, s);
            for (int i = 0; i < 4; ++i) xr[k][i] = static_cast<real>(s[i]);
        }
        for (int i = 0; i < 4; ++i) x0[i] = static_cast<real>(x[i]);
        bead_track_info info;
        if (bead_track_set_reference(&ws, xr, nullptr) != BEAD_TRACK_OK || bead_track_solve(&ws, x0, &info) != BEAD_TRACK_OK) {
            std::fprintf(stderr, "bead_loop: step %d refused\n", t);
            return 1;
        }
        bead_track_get_input(&ws, u);  // always inside its bounds, whatever the status
        solved += info.status == BEAD_TRACK_SOLVED;
        max_iterations = std::max(max_iterations, info.iterations);
        const double ex = x[0] - static_cast<double>(xr[0][0]), ey = x[1] - static_cast<double>(xr[0][1]);
        sum_sq += ex * ex + ey * ey;
        worst_outside = std::max(worst_outside, std::abs(x[0]) + std::abs(x[1]) - 3.0);
        csv << t * T << ',' << x[0] << ',' << x[1] << ',' << x[2] << ',' << x[3] << ',' << u[0] << ',' << u[1] << ','
            << xr[0][0] << ',' << xr[0][1] << ',' << info.status << ',' << info.iterations << '\n';
        plant(x, u);
    }
    csv.close();
    std::printf("bead_loop: %d steps, %d solved, iterations max %d, RMS position error %.4f mm, "
                "worst outside the diamond %.4f mm\n",
                steps, solved, max_iterations, std::sqrt(sum_sq / steps), std::max(0.0, worst_outside));
    const bool ok = solved == steps && std::sqrt(sum_sq / steps) <= max_rms && worst_outside <= max_outside;
    if (no_plot) return ok ? 0 : 1;
    const std::string script = out + "/bead_loop.gp";
    std::ofstream gp(script);
    gp << "set terminal pngcairo noenhanced size 800,800\nset output '" << out << "/bead_loop.png'\n"
       << "set datafile separator ','\nset size ratio -1\nset key top left\nset grid\n"
       << "set xlabel 'x [mm]'\nset ylabel 'y [mm]'\nset xrange [-3.5:3.5]\nset yrange [-3.5:3.5]\n"
       << "set title 'bead_track (N = " << N << "): path, reference square, soft diamond |x| + |y| <= 3'\n"
       << "set object 1 polygon from 3,0 to 0,3 to -3,0 to 0,-3 to 3,0 fs empty border rgb 'gray40' lw 2\n"
       << "plot '" << out << "/bead_loop.csv' every ::1 using 8:9 with lines lw 2 lc rgb 'orange' title 'reference', \\\n"
       << "     '' every ::1 using 2:3 with lines lw 2 lc rgb 'blue' title 'path', \\\n"
       << "     NaN with lines lw 2 lc rgb 'gray40' title 'diamond'\n";
    gp.close();
    const int rc = std::system(("gnuplot '" + script + "' 2>&1").c_str());
    if (rc != 0) {
        std::fprintf(stderr, "bead_loop: gnuplot failed (%d) on %s\n", rc, script.c_str());
        return 1;
    }
    return ok ? 0 : 1;
}
