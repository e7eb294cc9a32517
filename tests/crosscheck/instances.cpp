#include "instances.h"

#include <cmath>

#include <fmt/format.h>

namespace magmpc::crosscheck {

namespace {

/// Samples a reference path given by its pose at time t, at t0 + k·T for k = 0..N.
std::vector<Pose> sample(const std::function<Pose(double)>& path, double t0, double T, int N) {
    std::vector<Pose> out;
    for (int k = 0; k <= N; ++k) out.push_back(path(t0 + k * T));
    return out;
}

/// Limits an obstacle list to what the spec can take.
std::vector<Obstacle> fit(const ProblemSpec& s, std::vector<Obstacle> obstacles) {
    if (static_cast<int>(obstacles.size()) > s.max_obstacles) obstacles.resize(static_cast<std::size_t>(s.max_obstacles));
    return obstacles;
}

double uniform(std::mt19937& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }

/// A smooth random path: speed and turn rate are constants plus one slow sinusoid each, inside the
/// spec's input bounds (with margin), starting at a random pose well inside the workspace.
/// Fastest reference speed that keeps a path of the whole horizon inside 30 % of the workspace's width,
/// so that long horizons do not run the reference out of the workspace.
double path_speed_limit(const ProblemSpec& s) {
    double limit = s.v.hi;
    if (s.has_workspace()) {
        const double width = std::min(s.workspace_x->hi - s.workspace_x->lo, s.workspace_y->hi - s.workspace_y->lo);
        limit = std::min(limit, 0.3 * width / (s.horizon * s.sample_time));
    }
    return limit;
}

std::function<Pose(double)> random_path(const ProblemSpec& s, std::mt19937& rng) {
    const double vmax = path_speed_limit(s);
    const double v0 = uniform(rng, 0.1, 0.8) * vmax;
    const double dv = uniform(rng, 0.0, 0.15) * vmax;
    const double wmax = std::min(std::abs(s.omega.lo), s.omega.hi);
    const double w0 = uniform(rng, -0.5, 0.5) * wmax;
    const double dw = uniform(rng, 0.0, 0.3) * wmax;
    const double f1 = uniform(rng, 0.02, 0.2), f2 = uniform(rng, 0.02, 0.2);
    const double x0 = s.workspace_x ? uniform(rng, 0.3, 0.7) * (s.workspace_x->hi - s.workspace_x->lo) + s.workspace_x->lo
                                    : uniform(rng, -1, 1);
    const double y0 = s.workspace_y ? uniform(rng, 0.3, 0.7) * (s.workspace_y->hi - s.workspace_y->lo) + s.workspace_y->lo
                                    : uniform(rng, -1, 1);
    const double th0 = uniform(rng, -M_PI, M_PI);
    // Integrate finely (the path only needs to be smooth, not exact).
    return [=](double t) {
        const int steps = std::max(1, static_cast<int>(t / 0.01));
        const double dt = t / steps;
        double x = x0, y = y0, th = th0;
        for (int i = 0; i < steps; ++i) {
            const double tt = i * dt;
            double v = v0 + dv * std::sin(f1 * tt);
            double w = w0 + dw * std::sin(f2 * tt + 1.0);
            if (s.kappa) w = std::clamp(w, -*s.kappa * v * 0.9, *s.kappa * v * 0.9);
            x += v * std::cos(th) * dt;
            y += v * std::sin(th) * dt;
            th += w * dt;
        }
        return Pose{x, y, th};
    };
}

}  // namespace

Pose plant_step(const Pose& x, double v, double w, double T) {
    return {x[0] + T * v * std::cos(x[2]) - 0.5 * T * T * v * w * std::sin(x[2]),
            x[1] + T * v * std::sin(x[2]) + 0.5 * T * T * v * w * std::cos(x[2]), x[2] + T * w};
}

Sequence benchmark_sequence(const ProblemSpec& s, const std::function<Pose(const Instance&)>& exact_command) {
    const double vr = 0.5, wr = vr / 2.0;
    auto circle = [&](double t) { return Pose{2.0 * std::sin(wr * t), -2.0 * std::cos(wr * t), wr * t}; };
    Sequence seq{"benchmark", "circle-40", {}};
    // The initial deviation (0.1 mm, −0.1 mm, 0.05 rad) from the circle's start.
    Pose x{circle(0)[0] + 0.1, circle(0)[1] - 0.1, circle(0)[2] + 0.05};
    std::array<double, 2> previous{0, 0};  // the command in force from the second step on
    for (int t = 0; t < 40; ++t) {
        Instance in;
        in.reference = sample(circle, t * s.sample_time, s.sample_time, s.horizon);
        in.obstacles = fit(s, {{1.5, -1.5, 0.2}});
        in.state = x;
        if (t > 0) in.previous_input = previous;
        seq.steps.push_back(in);
        const Pose u = exact_command(in);
        previous = {u[0], u[1]};
        x = plant_step(x, u[0], u[1], s.sample_time);
    }
    return seq;
}

Pose plant_arc(const Pose& x, double v, double w, double T) {
    if (std::abs(w) < 1e-12) return {x[0] + v * T * std::cos(x[2]), x[1] + v * T * std::sin(x[2]), x[2]};
    return {x[0] + v / w * (std::sin(x[2] + w * T) - std::sin(x[2])), x[1] - v / w * (std::cos(x[2] + w * T) - std::cos(x[2])),
            x[2] + w * T};
}

namespace {

// Anticlockwise from (−1.8, −1.8): +x at 0.6 mm/s (6 s), +y at 1.2 mm/s (3 s), −x at 0.4 mm/s (9 s),
// −y at 0.6 mm/s (6 s); a sample on a corner takes the heading (and speed) of the side that starts there.
constexpr double kSquareLap = 24.0, kSideEnds[4] = {6.0, 9.0, 18.0, 24.0}, kSideSpeeds[4] = {0.6, 1.2, 0.4, 0.6};

double square_time(double t) {
    const double tau = std::fmod(t, kSquareLap);
    return tau < 0 ? tau + kSquareLap : tau;
}

}  // namespace

Pose hard_reference(double t) {
    constexpr double a = 1.8;
    const double tau = square_time(t);
    if (tau < kSideEnds[0]) return {-a + kSideSpeeds[0] * tau, -a, 0.0};
    if (tau < kSideEnds[1]) return {a, -a + kSideSpeeds[1] * (tau - kSideEnds[0]), M_PI / 2};
    if (tau < kSideEnds[2]) return {a - kSideSpeeds[2] * (tau - kSideEnds[1]), a, M_PI};
    return {-a, a - kSideSpeeds[3] * (tau - kSideEnds[2]), -M_PI / 2};
}

double hard_reference_speed(double t) {
    const double tau = square_time(t);
    int side = 0;
    while (side < 3 && tau >= kSideEnds[side]) ++side;
    return kSideSpeeds[side];
}

Sequence hard_sequence(const ProblemSpec& s, const std::function<Pose(const Instance&)>& exact_command, int steps) {
    Sequence seq{"hard", fmt::format("square-{}", steps), {}};
    Pose x{-1.2, -1.5, M_PI};  // facing backwards
    std::array<double, 2> previous{0, 0};
    for (int t = 0; t < steps; ++t) {
        Instance in;
        in.reference = sample(hard_reference, t * s.sample_time, s.sample_time, s.horizon);
        in.obstacles = fit(s, {{0.0, -2.0, 0.15}, {1.8, 0.6, 0.10}});
        in.state = x;
        if (t > 0) in.previous_input = previous;
        seq.steps.push_back(in);
        const Pose u = exact_command(in);
        previous = {u[0], u[1]};
        x = plant_arc(x, u[0], u[1], s.sample_time);
    }
    return seq;
}

std::vector<Sequence> edge_instances(const ProblemSpec& s, std::mt19937& rng, int count) {
    std::vector<Sequence> out;
    const double wmax = std::min(std::abs(s.omega.lo), s.omega.hi);
    for (int c = 0; c < count; ++c) {
        const int kind = c % 4;
        const auto path = random_path(s, rng);
        Instance in;
        in.reference = sample(path, 0.0, s.sample_time, s.horizon);
        const Pose& r0 = in.reference[0];
        std::string name;
        in.state = {r0[0] + uniform(rng, -0.1, 0.1), r0[1] + uniform(rng, -0.1, 0.1), r0[2] + uniform(rng, -0.1, 0.1)};
        switch (kind) {
            case 0: {  // an obstacle whose boundary grazes the reference and the robot's way
                name = "near-obstacle";
                if (s.max_obstacles > 0) {
                    const Pose& p = in.reference[static_cast<std::size_t>(1 + rng() % static_cast<unsigned>(s.horizon))];
                    const double r = uniform(rng, 0.05, 0.3);
                    const double side = (r + s.robot_radius + s.safety_margin + uniform(rng, -0.05, 0.05)) * (rng() % 2 ? 1 : -1);
                    const Obstacle o{p[0] - side * std::sin(p[2]), p[1] + side * std::cos(p[2]), r};
                    if (std::hypot(o[0] - in.state[0], o[1] - in.state[1]) > o[2] + s.robot_radius + s.safety_margin + 0.02)
                        in.obstacles.push_back(o);
                }
                break;
            }
            case 1: {  // the reference along the workspace's edge, the robot on either side of it
                name = "workspace-edge";
                if (s.workspace_x) {
                    const double ex = uniform(rng, -0.05, 0.05) + (rng() % 2 ? s.workspace_x->hi : s.workspace_x->lo);
                    const double shift = ex - r0[0];
                    for (auto& p : in.reference) p[0] += shift;
                    in.state[0] += shift;
                }
                break;
            }
            case 2:  // far off: every input saturates
                name = "saturating";
                in.state = {r0[0] + uniform(rng, -1.5, 1.5), r0[1] + uniform(rng, -1.5, 1.5), r0[2] + uniform(rng, -M_PI, M_PI)};
                break;
            default: {  // the reference turns faster than ω allows (and than the cone allows at its speed)
                name = "spinning";
                const double rate = (rng() % 2 ? 1 : -1) * uniform(rng, 1.5, 4.0) * wmax;
                for (std::size_t k = 0; k < in.reference.size(); ++k) in.reference[k][2] = r0[2] + rate * s.sample_time * static_cast<double>(k);
                break;
            }
        }
        out.push_back({"edge", name + "-" + std::to_string(c), {in}});
    }
    return out;
}

std::vector<Sequence> paper_sequences(const ProblemSpec& s, std::mt19937& rng, int steps) {
    std::vector<Sequence> out;
    // Limaçon r(φ) = b + a cos φ with an inner loop, traversed at φ = ω t, scaled to stay within
    // v ≤ 1 mm/s and |ω| ≤ π/8 rad/s (the parametrisation is smooth; heading from the tangent).
    const double a = 1.2, b = 0.6, rate = 0.12;
    auto limacon = [=](double t) {
        auto point = [&](double tt) {
            const double phi = rate * tt;
            const double r = b + a * std::cos(phi);
            return std::array<double, 2>{r * std::cos(phi) + 0.5, r * std::sin(phi)};
        };
        const auto p = point(t);
        const auto q = point(t + 1e-4);
        return Pose{p[0], p[1], std::atan2(q[1] - p[1], q[0] - p[0])};
    };
    // Unwrap the heading along the loop so consecutive samples differ by the turn, not by 2π jumps.
    Sequence loop{"paper", "limacon-loop", {}};
    for (int t = 0; t < steps; ++t) {
        Instance in;
        in.reference = sample(limacon, t * s.sample_time, s.sample_time, s.horizon);
        const Pose& r0 = in.reference[0];
        in.state = {r0[0] + uniform(rng, -0.1, 0.1), r0[1] + uniform(rng, -0.1, 0.1), r0[2] + uniform(rng, -0.1, 0.1)};
        loop.steps.push_back(in);
    }
    out.push_back(loop);
    const double wr = 0.2;
    auto circle = [=](double t) { return Pose{1.5 * std::sin(wr * t), -1.5 * std::cos(wr * t), wr * t}; };
    Sequence obst{"paper", "circle-obstacle", {}};
    for (int t = 0; t < steps; ++t) {
        Instance in;
        in.reference = sample(circle, t * s.sample_time, s.sample_time, s.horizon);
        in.obstacles = fit(s, {{1.5, 0.0, 0.3}});
        const Pose& r0 = in.reference[0];
        in.state = {r0[0] + uniform(rng, -0.05, 0.05), r0[1] + uniform(rng, -0.05, 0.05), r0[2] + uniform(rng, -0.05, 0.05)};
        obst.steps.push_back(in);
    }
    out.push_back(obst);
    return out;
}

std::vector<Sequence> random_instances(const ProblemSpec& s, std::mt19937& rng, int count) {
    std::vector<Sequence> out;
    for (int c = 0; c < count; ++c) {
        const auto path = random_path(s, rng);
        Instance in;
        in.reference = sample(path, 0.0, s.sample_time, s.horizon);
        const bool large = c % 4 == 0;  // every fourth deviation is large enough to saturate the inputs
        const double dp = large ? 1.0 : 0.1, dth = large ? 1.0 : 0.1;
        const Pose& r0 = in.reference[0];
        in.state = {r0[0] + uniform(rng, -dp, dp), r0[1] + uniform(rng, -dp, dp), r0[2] + uniform(rng, -dth, dth)};
        const int nobs = s.max_obstacles > 0 ? static_cast<int>(rng() % static_cast<unsigned>(s.max_obstacles + 1)) : 0;
        for (int j = 0; j < nobs; ++j) {
            // Near a reference point, off to one side, never containing the robot's start.
            const Pose& p = in.reference[static_cast<std::size_t>(1 + rng() % static_cast<unsigned>(s.horizon))];
            const double side = uniform(rng, 0.3, 1.2) * (rng() % 2 ? 1 : -1);
            const Obstacle o{p[0] - side * std::sin(p[2]), p[1] + side * std::cos(p[2]), uniform(rng, 0.05, 0.25)};
            const double clearance = std::hypot(o[0] - in.state[0], o[1] - in.state[1]) - o[2] - s.robot_radius - s.safety_margin;
            if (clearance > 0.05) in.obstacles.push_back(o);
        }
        out.push_back({"random", "random-" + std::to_string(c), {in}});
    }
    return out;
}

std::vector<Sequence> degenerate_instances(const ProblemSpec& s, std::mt19937& rng, int count) {
    std::vector<Sequence> out;
    const double cx = s.workspace_x ? 0.5 * (s.workspace_x->lo + s.workspace_x->hi) : 0.0;
    const double cy = s.workspace_y ? 0.5 * (s.workspace_y->lo + s.workspace_y->hi) : 0.0;
    for (int c = 0; c < count; ++c) {
        const int kind = c % 5;
        Instance in;
        const double th = uniform(rng, -M_PI, M_PI);
        const double v = kind == 0 ? 0.0 : uniform(rng, 0.2, 0.8) * path_speed_limit(s);
        auto line = [=](double t) { return Pose{cx + v * t * std::cos(th), cy + v * t * std::sin(th), th}; };
        in.reference = sample(line, 0.0, s.sample_time, s.horizon);
        const Pose& r0 = in.reference[0];
        in.state = {r0[0] + uniform(rng, -0.1, 0.1), r0[1] + uniform(rng, -0.1, 0.1), r0[2] + uniform(rng, -0.2, 0.2)};
        std::string name;
        switch (kind) {
            case 0: name = "stationary"; break;
            case 1: name = "straight"; break;
            case 2: {  // centre exactly on a reference point ahead; the start stays outside
                name = "obstacle-on-reference";
                const Pose& p = in.reference.back();
                if (s.max_obstacles > 0 && std::hypot(p[0] - in.state[0], p[1] - in.state[1]) > 0.3 + s.robot_radius)
                    in.obstacles.push_back({p[0], p[1], 0.1});
                break;
            }
            case 3:
                name = "obstacle-far";
                if (s.max_obstacles > 0) in.obstacles.push_back({cx + 100.0, cy - 100.0, 0.5});
                break;
            default:  // the robot already inside the obstacle's boundary: the hard QP is infeasible
                name = "inside-obstacle";
                if (s.max_obstacles > 0) in.obstacles.push_back({in.state[0] + 0.02, in.state[1], 0.2});
                break;
        }
        out.push_back({"degenerate", name + "-" + std::to_string(c), {in}});
    }
    return out;
}

void add_previous_inputs(const ProblemSpec& s, std::mt19937& rng, std::vector<Sequence>& sequences) {
    if (!s.rate) return;
    for (auto& seq : sequences)
        for (auto& in : seq.steps) {
            if (in.previous_input) continue;
            const double v = uniform(rng, s.v.lo, s.v.hi);
            double w = uniform(rng, s.omega.lo, s.omega.hi);
            if (s.kappa) w = std::clamp(w, -*s.kappa * v, *s.kappa * v);
            in.previous_input = std::array<double, 2>{v, w};
        }
}

}  // namespace magmpc::crosscheck
