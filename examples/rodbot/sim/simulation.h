// The closed loop: plant (1 ms steps), vision (30 Hz, noise, latency), field tick (100 Hz), MPC replans.
#pragma once

#include <cmath>
#include <array>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "actuation.h"
#include "detour.h"
#include "moving_obstacles.h"
#include "online_detour.h"
#include "reference_path.h"
#include "scenario.h"

namespace rodbot {

/// One row of the time series, every field tick.
struct Sample {
    double t;
    double x, y, theta;        // true pose
    double xr, yr, thetar;     // reference
    double v_cmd, omega_cmd;   // MPC command in force
    double frequency, amplitude;
    double error;              // ‖p − p_r‖ [mm]
    double lateral;            // distance to the path [mm]
    double clearance;          // to the nearest obstacle boundary r_O + r_R [mm] (+inf without obstacles)
    double xt, yt;             // the reference the MPC tracks (the path's, or the detour planned on it)
    double reference_clearance = INFINITY;  // the path's reference to the nearest boundary (where the obstacles truly are)
    bool near = false;         // the robot within two boundary radii of an obstacle
};

struct Replan {
    double t;
    int status, iterations;
    double v, omega;
    bool inside_boundary;  // the measured pose was inside a known obstacle's boundary
    std::vector<std::array<double, 2>> predicted;  // the solution's positions x_0 … x_N (host runs)
};

struct Metrics {
    double rms_error = 0, sd_error = 0;      // after the transient [mm]
    double peak_lateral = 0;                 // after the transient [mm]
    double min_clearance = INFINITY;         // [mm], negative = inside a boundary
    double rms_error_near_obstacle = 0;      // within 2 boundary radii of an obstacle (after the transient)
    double rms_error_away = 0;               // elsewhere
    double rms_error_bound = 0;              // no robot outside the boundaries does better: the RMS of the
                                             // reference's depth inside them, max(0, r_O + r_R − ‖p_r − c_O‖)
    int input_violations = 0;                // commands outside the input bounds
    int replans = 0, infeasible = 0, not_solved = 0;
    int inside_boundary_replans = 0;         // replans with the measured robot inside an obstacle boundary
                                             // (the soft obstacle constraints are what still steer it out)
    int iterations_max = 0;
    double iterations_mean = 0;
    int field_saturated_ticks = 0, field_fault_ticks = 0, frequency_capped_ticks = 0;
    int omega_sign_changes_near_obstacle = 0;  // oscillation while passing an obstacle
    double omega_reversals_per_minute = 0;   // sign changes of the commanded ω (|ω| > 5 % of its bound), whole run
    double omega_variation_per_second = 0;   // Σ |ω_i − ω_{i−1}| over the replans / duration [rad/s²]
    int replans_at_cap = 0;                  // replans that used the whole iteration cap
    int pose_outliers_rejected = 0, frames_dropped = 0, frames_outliers = 0;
    int firmware_faults = 0;                 // firmware in the loop: latched faults (each re-armed by the host)
    std::uint32_t missed_ticks = 0;          // firmware in the loop: late ticks (the board's count)
    std::uint32_t tick_instructions_max = 0, solve_instructions_max = 0;  // firmware: the board's maxima
    bool finite = true;                      // no NaN anywhere
    // moving or appearing obstacles (NAN / 0 without them):
    double planner_best_rms = NAN;           // the planner's best trajectory's RMS error [mm] (planner_best_rms) ...
    double planner_best_margin_rms = NAN;    // ... and keeping the detour's margin
    int detour_replans = 0, detour_cold = 0, detour_side_changes = 0;  // OnlineDetourStats
    double detour_wall_ms_p50 = 0, detour_wall_ms_p99 = 0, detour_wall_ms_max = 0;  // host wall time per replan
};

struct RunResult {
    int iteration_cap = 0;  // the solver's max_iterations
    DetourInfo detour;      // the plan round the obstacles, when the scenario asks for one
    OnlineDetourStats online;  // the detour replanned online (moving or appearing obstacles), when there is one
    std::vector<Sample> samples;
    std::vector<Replan> replans;
    Metrics metrics;
};

/// Whether the scenario's detour is replanned online: it has one, and an obstacle moves or appears later.
bool online_detour(const Scenario& s);

/// The reference the MPC tracks: the scenario's path, or with `detour.enabled` the detour planned on it (the
/// plan depends on the path and the obstacles only, so it is made once per scenario and kept).
ReferencePath tracked_reference(const Scenario& s, const ReferencePath& path, DetourInfo* info);

/// Runs the scenario once with the given noise seed.
RunResult simulate(const Scenario& s, std::uint64_t seed);

/// Runs the scenario with the coil driver firmware in the loop: the ELF (built with the lock-step link) in
/// QEMU under -icount gets the reference, the obstacles and the poses over its link and commands the robot;
/// the plant moves in the board's virtual time, tick by tick. Deterministic: the same seed gives the same
/// bits on any machine under any load. The plant and the vision are the same as in simulate().
RunResult simulate_with_firmware(const Scenario& s, std::uint64_t seed, const std::string& elf, const std::string& workdir);

/// The robot: rolls at η·perimeter·(mean rotation rate of the field at frequency f, above its step-out the
/// rotor's f − √(f² − f_so²)), its heading following the field's plane (plus a drifting offset) with the
/// plant's lag; η varies over the surface and in time (PlantSpec). The disturbances draw from their own
/// stream of the seed.
class Plant {
public:
    Plant(const Scenario& s, std::uint64_t seed, double x, double y, double theta);
    void step(double frequency, double amplitude_mT, double field_plane, double dt);
    /// The true η at a point and time (slip × the patches' factor).
    double slip_at(double x, double y, double t) const;
    double x, y, theta;

private:
    PlantSpec p_;
    double t_ = 0, offset_ = 0;  // time, heading offset from the field plane
    std::mt19937_64 rng_;
    int nodes_ = 0;              // per axis, spacing p_.slip_patch_size, centred on the origin
    std::vector<double> patch_a_, patch_b_;
};

/// The camera and tracker: Gaussian noise on every frame (the seed's own stream, in the order x, y, θ), frames
/// lost and mis-detected at the vision's rates (a second stream).
class Camera {
public:
    Camera(const VisionSpec& v, std::uint64_t seed);
    /// false: the frame is lost.
    bool shoot(double x, double y, double theta, double& mx, double& my, double& mtheta);
    int dropped = 0, outliers = 0;

private:
    VisionSpec v_;
    std::mt19937_64 noise_, events_;
};

/// The q-quantile (0 … 1) of values (nearest rank; 0 for none).
double quantile(std::vector<double> values, double q);

/// The run's metrics from its samples and replans.
Metrics compute_metrics(const Scenario& s, const RunResult& run);

}  // namespace rodbot
