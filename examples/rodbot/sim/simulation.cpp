#include "simulation.h"

#include "qemu_board.h"

extern "C" {
#include "controller.h"
}

#include <algorithm>
#include <cmath>
#include <deque>
#include <mutex>
#include <sstream>
#include <random>
#include <stdexcept>

namespace rodbot {

namespace {

constexpr double kVMax = kRodbotVMax, kOmegaMax = kRodbotOmegaMax;

struct Pose {
    double t, x, y, theta;
};

/// Mean rotation rate of a magnetic rotor driven at f above its step-out frequency f_so: f − √(f² − f_so²).
double synchronous_rate(double f, double f_so) {
    const double a = std::abs(f);
    if (a <= f_so) return f;
    return std::copysign(a - std::sqrt(a * a - f_so * f_so), f);
}

}  // namespace

double quantile(std::vector<double> values, double q) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
    return values[std::min(values.size() - 1, rank > 0 ? rank - 1 : 0)];
}

Metrics compute_metrics(const Scenario& s, const RunResult& run) {
    Metrics m;
    double sum = 0, sum2 = 0, near2 = 0, away2 = 0, bound2 = 0;
    int count = 0, near = 0, away = 0;
    double last_omega_near = 0;
    for (const Sample& q : run.samples) {
        for (double v : {q.x, q.y, q.theta, q.v_cmd, q.omega_cmd}) m.finite = m.finite && std::isfinite(v);
        m.min_clearance = std::min(m.min_clearance, q.clearance);
        if (q.t < s.transient) continue;
        sum += q.error;
        sum2 += q.error * q.error;
        ++count;
        const double depth = -std::min(0.0, q.reference_clearance);
        bound2 += depth * depth;
        m.peak_lateral = std::max(m.peak_lateral, q.lateral);
        if (q.near) {
            near2 += q.error * q.error;
            ++near;
        } else {
            away2 += q.error * q.error;
            ++away;
        }
    }
    if (count > 0) {
        const double mean = sum / count;
        m.rms_error = std::sqrt(sum2 / count);
        m.sd_error = std::sqrt(std::max(0.0, sum2 / count - mean * mean));
        m.rms_error_bound = std::sqrt(bound2 / count);
    }
    m.rms_error_near_obstacle = near > 0 ? std::sqrt(near2 / near) : 0;
    m.rms_error_away = away > 0 ? std::sqrt(away2 / away) : 0;
    double iter_sum = 0;
    std::size_t at = 0;
    for (const Replan& r : run.replans) {
        ++m.replans;
        if (r.v < -1e-6 || r.v > kVMax + 1e-6 || std::abs(r.omega) > kOmegaMax + 1e-6 || !std::isfinite(r.v) ||
            !std::isfinite(r.omega))
            ++m.input_violations;
        if (r.status == 3) ++m.infeasible;  // MAGMPC_STATUS_PRIMAL_INFEASIBLE
        if (r.inside_boundary) ++m.inside_boundary_replans;
        if (r.status != 0) ++m.not_solved;
        m.iterations_max = std::max(m.iterations_max, r.iterations);
        iter_sum += r.iterations;
        // ω reversing sign while near an obstacle: the oscillation the paper saw (replans and samples are
        // both in time order, so one pass finds each replan's sample)
        while (at < run.samples.size() && run.samples[at].t < r.t) ++at;
        if (at < run.samples.size() && run.samples[at].near) {
            if (last_omega_near != 0 && r.omega * last_omega_near < 0 && std::abs(r.omega) > 0.05 * kOmegaMax)
                ++m.omega_sign_changes_near_obstacle;
            if (std::abs(r.omega) > 0.05 * kOmegaMax) last_omega_near = r.omega;
        }
    }
    m.iterations_mean = m.replans > 0 ? iter_sum / m.replans : 0;
    // chatter over the whole run: ω's sign reversals and total variation
    double last_omega = 0, variation = 0;
    int reversals = 0;
    for (std::size_t i = 0; i < run.replans.size(); ++i) {
        const Replan& r = run.replans[i];
        if (i > 0) variation += std::abs(r.omega - run.replans[i - 1].omega);
        if (std::abs(r.omega) > 0.05 * kOmegaMax) {
            if (last_omega != 0 && r.omega * last_omega < 0) ++reversals;
            last_omega = r.omega;
        }
        if (run.iteration_cap > 0 && r.iterations >= run.iteration_cap) ++m.replans_at_cap;
    }
    if (s.duration > 0) {
        m.omega_reversals_per_minute = 60.0 * reversals / s.duration;
        m.omega_variation_per_second = variation / s.duration;
    }
    return m;
}

Plant::Plant(const Scenario& s, std::uint64_t seed, double x0, double y0, double theta0)
    : x(x0), y(y0), theta(theta0), p_(s.plant), rng_(seed ^ 0x706c616e74ull) {
    // the patches: two fields of values in [−1, 1] on a grid over ±8 mm (beyond the 10 mm workspace)
    nodes_ = static_cast<int>(std::ceil(16.0 / p_.slip_patch_size)) + 1;
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (int i = 0; i < nodes_ * nodes_; ++i) {
        patch_a_.push_back(uniform(rng_));
        patch_b_.push_back(uniform(rng_));
    }
}

double Plant::slip_at(double px, double py, double t) const {
    if (p_.slip_patch <= 0) return p_.slip;
    const double h = p_.slip_patch_size, half = 0.5 * (nodes_ - 1) * h;
    const double gx = std::clamp((px + half) / h, 0.0, nodes_ - 1.000001), gy = std::clamp((py + half) / h, 0.0, nodes_ - 1.000001);
    const int i = static_cast<int>(gx), j = static_cast<int>(gy);
    const double fx = gx - i, fy = gy - j;
    auto bilinear = [&](const std::vector<double>& f) {
        auto at = [&](int a, int b) { return f[static_cast<std::size_t>(b * nodes_ + a)]; };
        return (1 - fx) * (1 - fy) * at(i, j) + fx * (1 - fy) * at(i + 1, j) + (1 - fx) * fy * at(i, j + 1) + fx * fy * at(i + 1, j + 1);
    };
    // cos·a + sin·b of two values in [−1, 1] stays within ±√2: the factor within 1 ± slip_patch
    const double phase = 2 * M_PI * t / p_.slip_patch_period;
    return p_.slip * (1 + p_.slip_patch * (std::cos(phase) * bilinear(patch_a_) + std::sin(phase) * bilinear(patch_b_)) / std::sqrt(2.0));
}

void Plant::step(double frequency, double amplitude_mT, double field_plane, double dt) {
    const double f_so = p_.step_out_scale * p_.step_out_frequency * amplitude_mT / p_.step_out_field;
    const double v = slip_at(x, y, t_) * p_.perimeter * synchronous_rate(frequency, f_so);
    if (p_.heading_walk > 0) offset_ += p_.heading_walk * std::sqrt(dt) * std::normal_distribution<double>(0.0, 1.0)(rng_);
    const double dtheta = std::remainder(field_plane + offset_ - theta, 2 * M_PI);
    theta += p_.heading_lag > 0 ? dtheta * (1 - std::exp(-dt / p_.heading_lag)) : dtheta;
    x += v * std::cos(theta) * dt;
    y += v * std::sin(theta) * dt;
    t_ += dt;
}

Camera::Camera(const VisionSpec& v, std::uint64_t seed) : v_(v), noise_(seed), events_(seed ^ 0x63616d657261ull) {}

bool Camera::shoot(double px, double py, double pth, double& mx, double& my, double& mth) {
    std::normal_distribution<double> gauss(0.0, 1.0);
    mx = px + v_.position_noise * gauss(noise_);
    my = py + v_.position_noise * gauss(noise_);
    mth = pth + v_.heading_noise * gauss(noise_);
    if (v_.drop_rate <= 0 && v_.outlier_rate <= 0) return true;
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    if (uniform(events_) < v_.drop_rate) {
        ++dropped;
        return false;
    }
    if (uniform(events_) < v_.outlier_rate) {
        const double dir = 2 * M_PI * uniform(events_);
        mx += v_.outlier_position * std::cos(dir);
        my += v_.outlier_position * std::sin(dir);
        mth += uniform(events_) < 0.5 ? v_.outlier_heading : -v_.outlier_heading;
        ++outliers;
    }
    return true;
}

namespace {

std::uint32_t to_ms(double t) { return static_cast<std::uint32_t>(std::llround(1e3 * t)); }

/// The firmware's controller (firmware/control) with this scenario's settings.
magmpc_controller make_controller(const Scenario& s, double Ts) {
    magmpc_controller_settings cs;
    magmpc_controller_default_settings(&cs, static_cast<float>(Ts));
    cs.replan_period_ms = to_ms(1.0 / s.replan_rate);
    cs.estimate_slip = s.estimate_slip;
    cs.compensate_latency = s.compensate_latency;
    magmpc_controller c;
    magmpc_controller_init(&c, &cs);
    return c;
}

}  // namespace

ReferencePath tracked_reference(const Scenario& s, const ReferencePath& path, DetourInfo* info) {
    if (!s.detour.enabled) return path;
    // The plan is deterministic: one per (path, its length, obstacles, settings), kept for the other seeds.
    std::ostringstream key;
    key.precision(17);
    const DetourSpec& d = s.detour;
    const PathSpec& p = s.path;
    key << p.type << ' ' << p.a << ' ' << p.b << ' ' << p.radius << ' ' << p.center[0] << ' ' << p.center[1] << ' ' << p.speed
        << ' ' << p.omega_max << ' ' << p.omega_fraction << ' ' << path.table().size() << ' ' << s.robot_radius << ' ' << d.margin
        << ' ' << d.speed_max << ' ' << d.omega_max << ' ' << d.omega_min << ' ' << d.step << ' ' << d.lead << ' ' << d.lag << ' '
        << d.smoothing;
    for (const Obstacle& o : s.obstacles) key << ' ' << o.x << ' ' << o.y << ' ' << o.radius << ' ' << o.appear_at;
    static std::mutex mutex;
    static std::map<std::string, std::pair<std::vector<PathSample>, DetourInfo>> plans;
    const std::lock_guard<std::mutex> lock(mutex);
    auto it = plans.find(key.str());
    if (it == plans.end()) {
        DetourInfo made;
        std::vector<PathSample> table = plan_detour(path.table(), s.obstacles, s.robot_radius, d, &made);
        it = plans.emplace(key.str(), std::make_pair(std::move(table), made)).first;
    }
    if (info) *info = it->second.second;
    return path.with_table(it->second.first);
}

namespace {

/// The online detour's figures, and the planner's best for the run (with and without the detour's margin).
void record_online(const Scenario& s, const ReferencePath& path, const ObstacleTruth& truth, const OnlineDetourStats& stats,
                   RunResult& run) {
    run.online = stats;
    Metrics& m = run.metrics;
    m.detour_replans = stats.replans;
    m.detour_cold = stats.cold;
    m.detour_side_changes = stats.side_changes;
    m.detour_wall_ms_p50 = quantile(stats.wall_ms, 0.5);
    m.detour_wall_ms_p99 = quantile(stats.wall_ms, 0.99);
    m.detour_wall_ms_max = quantile(stats.wall_ms, 1.0);
    if (!s.planner_best) return;
    m.planner_best_rms = planner_best_rms(s, path, truth);
    m.planner_best_margin_rms = planner_best_rms(s, path, truth, s.detour.margin);
}

}  // namespace

bool online_detour(const Scenario& s) {
    if (!s.detour.enabled) return false;
    for (const Obstacle& o : s.obstacles)
        if (o.moving() || o.appear_at > 0) return true;
    return false;
}

RunResult simulate(const Scenario& s, std::uint64_t seed) {
    const auto solver = make_solver(s.solver);
    std::unique_ptr<FieldDriver> field = s.coils ? make_coil_field(s.field_tick) : make_ideal_field(s);
    const int N = solver->horizon();
    const double Ts = solver->sample_time();
    const ReferencePath path(s.path, s.duration + (N + 2) * Ts + 1.0 + (online_detour(s) ? 30.0 : 0.0));
    RunResult run;
    const bool online = online_detour(s);
    const ReferencePath planned = online ? path : tracked_reference(s, path, &run.detour);
    OnlineDetour replanner(path, s.robot_radius, s.detour);
    const ReferencePath* tracked = online ? &replanner.tracked() : &planned;
    const ObstacleTruth truth(s, seed, s.duration + 1.0);
    ObstacleVision obstacle_view(s, seed);

    const PathSample r0 = path.at(0);
    Plant plant(s, seed, r0.x + s.initial_offset[0], r0.y + s.initial_offset[1], r0.theta + s.initial_offset[2]);
    Camera camera(s.vision, seed);
    double frequency = 0, amplitude = s.plant.field, field_plane = plant.theta;
    if (s.obstacles_at_prediction) solver->set_obstacles_at_prediction(true);
    std::deque<Pose> in_flight;  // measurements taken, not yet delivered
    double next_frame = 0, next_tick = 0;
    // The controller the board runs (pose age, slip estimate, heading unwrapping, field plane, replans): it
    // gets the first pose at t = 0 and is armed with it, as the host does with the board.
    magmpc_controller ctl = make_controller(s, Ts);
    const magmpc_controller_pose first{static_cast<float>(plant.x), static_cast<float>(plant.y), static_cast<float>(plant.theta), 0};
    magmpc_controller_take_pose(&ctl, 0, &first);
    magmpc_controller_arm(&ctl, 0);

    run.iteration_cap = solver->max_iterations();
    const auto steps = static_cast<long>(std::llround(s.duration / s.plant_step));
    for (long i = 0; i <= steps; ++i) {
        const double t = i * s.plant_step;
        const std::uint32_t now = to_ms(t);
        if (t + 1e-9 >= next_frame) {  // the camera takes a frame
            Pose m{t, 0, 0, 0};
            if (camera.shoot(plant.x, plant.y, plant.theta, m.x, m.y, m.theta)) in_flight.push_back(m);
            obstacle_view.frame(t, truth);
            next_frame += 1.0 / s.vision.rate;
        }
        while (!in_flight.empty() && in_flight.front().t + s.vision.latency <= t + 1e-9) {
            const Pose& m = in_flight.front();  // delivered: stamped with the exposure's time
            const magmpc_controller_pose p{static_cast<float>(m.x), static_cast<float>(m.y), static_cast<float>(m.theta), to_ms(m.t)};
            magmpc_controller_take_pose(&ctl, now, &p);
            in_flight.pop_front();
        }
        obstacle_view.deliver(t);
        const double x = plant.x, y = plant.y, theta = plant.theta;
        if (t + 1e-9 >= next_tick) {  // field tick (100 Hz)
            if (magmpc_controller_replan_due(&ctl, now)) {
                const std::vector<ObstacleDisc> known = obstacle_view.known(t, N * Ts, truth);
                if (online) replanner.update(t, known);
                std::vector<std::array<double, 3>> ref;
                for (int k = 0; k <= N; ++k) {
                    const PathSample p = tracked->at(t + k * Ts);
                    ref.push_back({p.x, p.y, p.theta});
                }
                float state[3];
                const magmpc_controller_command in_force = magmpc_controller_get_command(&ctl);
                magmpc_controller_begin_replan(&ctl, now, static_cast<float>(ref[0][2]), state);
                const MpcOutput out = solver->solve(ref, known, {state[0], state[1], state[2]}, {in_force.v, in_force.omega});
                magmpc_controller_end_replan(&ctl, out.error == 0, static_cast<float>(out.v), static_cast<float>(out.omega));
                const magmpc_controller_command u = magmpc_controller_get_command(&ctl);
                run.replans.push_back({t, out.error != 0 ? 4 : out.status, out.iterations, u.v, u.omega,
                                       truth.clearance(t, state[0], state[1], s.robot_radius) < 0, out.predicted});
            }
            // The field's rotation plane turns at the commanded ω (the controller integrates it): the robot's
            // heading follows it with the plant's lag, and the MPC closes the loop on the measured heading.
            const magmpc_controller_field f = magmpc_controller_tick(&ctl, static_cast<float>(s.field_tick));
            const FieldTick ft = field->tick(f.x, f.y, f.v, f.plane, plant.x, plant.y);
            field_plane = ft.plane;  // the plane felt
            frequency = ft.frequency;
            amplitude = ft.amplitude;
            const magmpc_controller_command u = magmpc_controller_get_command(&ctl);
            const PathSample p = path.at(t), pt = tracked->at(t);
            run.samples.push_back({t, x, y, theta, p.x, p.y, p.theta, u.v, u.omega, frequency, amplitude,
                                   std::hypot(x - p.x, y - p.y), path.distance_to_path(x, y),
                                   truth.clearance(t, x, y, s.robot_radius), pt.x, pt.y,
                                   truth.clearance(t, p.x, p.y, s.robot_radius), truth.near(t, x, y, s.robot_radius)});
            if (ft.status == 1) ++run.metrics.field_saturated_ticks;
            if (ft.status > 1) ++run.metrics.field_fault_ticks;
            if (ft.capped) ++run.metrics.frequency_capped_ticks;
            next_tick += s.field_tick;
        }
        plant.step(frequency, amplitude, field_plane, s.plant_step);
    }
    const Metrics counters = run.metrics;
    run.metrics = compute_metrics(s, run);
    run.metrics.pose_outliers_rejected = static_cast<int>(ctl.outliers);
    run.metrics.frames_dropped = camera.dropped;
    run.metrics.frames_outliers = camera.outliers;
    run.metrics.field_saturated_ticks = counters.field_saturated_ticks;
    run.metrics.field_fault_ticks = counters.field_fault_ticks;
    run.metrics.frequency_capped_ticks = counters.frequency_capped_ticks;
    if (online) record_online(s, path, truth, replanner.stats(), run);
    return run;
}

}  // namespace rodbot

// ---- the firmware in the loop ----

namespace rodbot {

RunResult simulate_with_firmware(const Scenario& s, std::uint64_t seed, const std::string& elf, const std::string& workdir) {
    namespace link = magmpc::link;
    if (s.solver != "rodbot_mpc") throw std::runtime_error(s.file + ": the firmware runs rodbot_mpc; this scenario asks for " + s.solver);
    const auto board_solver = make_solver(s.solver);
    const double Ts = board_solver->sample_time();  // the board's solver: the scenario's (checked above)
    const int N = board_solver->horizon();
    const bool online = online_detour(s);
    const ReferencePath path(s.path, s.duration + 80.0);
    RunResult run;
    const ReferencePath planned = online ? path : tracked_reference(s, path, &run.detour);
    OnlineDetour replanner(path, s.robot_radius, s.detour);
    const ReferencePath* tracked = online ? &replanner.tracked() : &planned;  // what the board is sent
    link::QemuLockstepBoard board(elf, workdir);
    const ObstacleTruth truth(s, seed, s.duration + 1.0);
    ObstacleVision obstacle_view(s, seed);
    bool dynamic = false;  // obstacles that move or appear: sent as the vision PC sees them, every kObstaclePeriod
    for (const Obstacle& o : s.obstacles) dynamic = dynamic || o.moving() || o.appear_at > 0;
    constexpr double kObstaclePeriod = 0.1;  // s
    if (s.obstacles_at_prediction) throw std::runtime_error(s.file + ": the firmware's solver linearises the obstacles at the reference");

    // What the host sends at the next tick.
    std::vector<std::uint8_t> out;
    std::uint32_t seq = 1;
    auto send = [&](const link::Frame& f) {
        const auto w = link::encode(f, seq++);
        out.insert(out.end(), w.begin(), w.end());
    };
    // Telemetry every tick: the plant gets the field of every tick (the lock-step link has no baud rate).
    send(link::params(200, static_cast<std::uint32_t>(std::lround(1000.0 / s.replan_rate)), 10));
    if (!dynamic) {
        std::vector<std::array<float, 3>> discs;
        for (const Obstacle& o : s.obstacles) discs.push_back({static_cast<float>(o.x), static_cast<float>(o.y), static_cast<float>(o.radius)});
        send(link::obstacles(discs));
    }
    std::vector<std::array<float, 3>> sent;  // reference samples sent (indices 0 … sent.size() − 1)
    auto top_up = [&](double t) {
        while (sent.size() < static_cast<std::size_t>(t / Ts) + 40u) {
            const auto first = static_cast<std::uint32_t>(sent.size());
            std::vector<std::array<float, 3>> seg;
            for (std::uint32_t k = first; k < first + 16; ++k) {
                const PathSample p = tracked->at(k * Ts);
                seg.push_back({static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.theta)});
            }
            send(link::reference(first, seg, first == 0));
            sent.insert(sent.end(), seg.begin(), seg.end());
        }
    };
    // the online detour, replanned at the board's replan rate: its new tail replaces what the board holds
    // from the first future sample it changes on
    double next_detour = 0, next_obstacles = 0;
    auto replan_detour = [&](double t) {
        if (!online || t + 1e-9 < next_detour) return;
        next_detour += 1.0 / s.replan_rate;
        if (!replanner.update(t, obstacle_view.known(t, N * Ts, truth))) return;
        for (auto k = static_cast<std::size_t>(t / Ts) + 1; k < sent.size(); ++k) {
            const PathSample p = tracked->at(static_cast<double>(k) * Ts);
            if (std::abs(p.x - sent[k][0]) + std::abs(p.y - sent[k][1]) + std::abs(p.theta - sent[k][2]) > 1e-6) {
                sent.resize(k);
                break;
            }
        }
    };

    const PathSample r0 = path.at(0);
    Plant plant(s, seed, r0.x + s.initial_offset[0], r0.y + s.initial_offset[1], r0.theta + s.initial_offset[2]);
    Camera camera(s.vision, seed);
    std::deque<Pose> history;  // true poses: the camera's frame `latency` before its delivery
    run.iteration_cap = make_solver(s.solver)->max_iterations();
    FeltField felt(0.01);  // the board's tick period
    bool felt_plane = false;  // the plane comes from the field the currents make (else the board's ω, integrated)
    link::Receiver rx;
    double v = 0, omega = 0, frequency = 0, amplitude = s.plant.field, field_plane = plant.theta;
    double next_frame = 0;  // exposure time of the next camera frame [s of board time]
    std::uint32_t replans = 0, board_ms = 0, reference_start_ms = 0, last_ms = 0;
    bool armed = false, faulted = false, have_start = false;
    int firmware_faults = 0;
    std::vector<std::uint8_t> bytes;
    while (board.tick(board_ms, bytes)) {
        // the plant from the previous tick to this one, in the field the board made, turning at its ω
        for (std::uint32_t ms = last_ms; ms < board_ms; ++ms) {
            if (!felt_plane) field_plane += omega * 1e-3;
            plant.step(frequency, amplitude, field_plane, 1e-3);
            history.push_back({1e-3 * (ms + 1), plant.x, plant.y, plant.theta});
        }
        while (history.size() > 2000) history.pop_front();
        last_ms = board_ms;
        const double now = 1e-3 * board_ms;
        for (const link::Frame& f : rx.push(bytes)) {
            if (f.which_payload != magmpc_link_Frame_telemetry_tag) continue;
            const auto& tm = f.payload.telemetry;
            if (!have_start && tm.reference_start_ms != 0) {
                have_start = true;
                reference_start_ms = tm.reference_start_ms;
            }
            if (tm.armed) armed = true;
            if (armed && (tm.faults & 0x0Fu)) {  // a latched fault: counted; re-armed below with a fresh pose
                if (!faulted) ++firmware_faults;
                faulted = true;
            } else {
                faulted = false;
            }
            v = tm.v;
            omega = tm.omega;
            if (tm.currents_count > 0) {  // the field its currents make where the robot is
                const FieldTick ft = felt.feel(tm.currents, static_cast<int>(tm.currents_count), plant.x, plant.y, field_plane);
                felt_plane = true;
                frequency = ft.frequency;
                amplitude = ft.amplitude;
                field_plane = ft.plane;
            } else {
                frequency = tm.frequency;
                amplitude = 1e3 * tm.amplitude;
            }
            if (!armed || !have_start) continue;
            const double t = 1e-3 * static_cast<double>(tm.time_ms - reference_start_ms);
            if (tm.replans > replans) {
                replans = tm.replans;
                run.replans.push_back({t, tm.mpc_status, tm.iterations, v, omega, truth.clearance(t, plant.x, plant.y, s.robot_radius) < 0, {}});
            }
            const PathSample p = path.at(t), pt = tracked->at(t);
            run.samples.push_back({t, plant.x, plant.y, plant.theta, p.x, p.y, p.theta, v, omega, frequency, amplitude,
                                   std::hypot(plant.x - p.x, plant.y - p.y), path.distance_to_path(plant.x, plant.y),
                                   truth.clearance(t, plant.x, plant.y, s.robot_radius), pt.x, pt.y,
                                   truth.clearance(t, p.x, p.y, s.robot_radius), truth.near(t, plant.x, plant.y, s.robot_radius)});
            run.metrics.missed_ticks = tm.missed_ticks;
            run.metrics.tick_instructions_max = tm.tick_instructions_max;
            run.metrics.solve_instructions_max = tm.solve_instructions_max;
        }
        if (have_start && 1e-3 * (board_ms - reference_start_ms) >= s.duration) break;
        const double start_s = have_start ? 1e-3 * reference_start_ms : now;  // scenario time 0 in board time
        obstacle_view.deliver(now - start_s);
        replan_detour(now - start_s);
        top_up(now - start_s);
        if (dynamic && now - start_s + 1e-9 >= next_obstacles) {  // the obstacles where the vision PC sees them now
            next_obstacles = now - start_s + kObstaclePeriod;
            std::vector<std::array<float, 6>> discs;
            for (const ObstacleDisc& d : obstacle_view.known(now - start_s, N * Ts, truth))
                if (static_cast<int>(discs.size()) < board_solver->max_obstacles())
                    discs.push_back({static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.radius), static_cast<float>(d.vx),
                                     static_cast<float>(d.vy), static_cast<float>(d.growth)});
            send(link::moving_obstacles(discs, board_ms));
        }
        // the camera: frames at its rate, each delivered `latency` after its exposure, stamped with it
        bool delivered = false;
        while (next_frame + s.vision.latency <= now + 1e-9) {
            obstacle_view.frame(next_frame - start_s, truth);
            Pose q = history.empty() ? Pose{next_frame, plant.x, plant.y, plant.theta} : history.front();
            for (const Pose& h : history)
                if (h.t <= next_frame + 1e-9) q = h;
            double mx, my, mth;
            if (camera.shoot(q.x, q.y, q.theta, mx, my, mth)) {
                send(link::pose(to_ms(q.t), static_cast<float>(mx), static_cast<float>(my), static_cast<float>(mth)));
                delivered = true;
            }
            next_frame += 1.0 / s.vision.rate;
        }
        // arming (at the start, and after a latched fault) goes right after a pose: it needs a fresh one
        if (delivered && (!armed || faulted)) {
            send(link::arm(true));
            if (!armed) field_plane = plant.theta;
        }
        board.reply(out);
        out.clear();
    }
    if (run.samples.empty() || run.samples.back().t < s.duration - 0.1) throw std::runtime_error("the firmware stopped before the end of the scenario");
    run.metrics = [&] {
        Metrics m = compute_metrics(s, run);
        m.missed_ticks = run.metrics.missed_ticks;
        m.tick_instructions_max = run.metrics.tick_instructions_max;
        m.solve_instructions_max = run.metrics.solve_instructions_max;
        return m;
    }();
    run.metrics.firmware_faults = firmware_faults;
    if (online) record_online(s, path, truth, replanner.stats(), run);
    run.metrics.frames_dropped = camera.dropped;
    run.metrics.frames_outliers = camera.outliers;
    return run;
}

}  // namespace rodbot
