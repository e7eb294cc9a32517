// A closed-loop scenario (YAML in examples/rodbot/): path, obstacles, plant, vision, controller settings.
// Units: mm, rad, s; the field in mT.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "detour_spec.h"
#include "reference_path.h"

namespace rodbot {

inline constexpr double kRodbotVMax = 1.0;                    // the RodBot's input bounds: mm/s,
inline constexpr double kRodbotOmegaMax = 0.39269908169872414;  // rad/s (π/8)

struct Obstacle {
    double x, y, radius;      // mm: where it is at t = 0 (or at appear_at)
    double appear_at = 0.0;   // s: the obstacle is there (and seen) from this time on
    double vx = 0, vy = 0;    // mm/s: it drifts at this velocity (until stop_at) ...
    double stop_at = INFINITY;  // s
    double walk = 0;          // mm/√s: ... plus a random walk per axis (the seed's own stream)
    /// A moving obstacle is tracked from the camera's frames (moving_obstacles.h); one standing still is mapped
    /// before the run and known exactly.
    bool moving() const { return vx != 0 || vy != 0 || walk > 0; }
};

/// The vision PC's tracker of moving obstacles (a constant-velocity Kalman filter per obstacle).
struct TrackerSpec {
    double position_noise = 0.005;  // mm, 1 σ per axis, of an obstacle's detected centre
    double drop_rate = 0.05;        // fraction of frames an obstacle is not detected in
    double position_walk = 0.03;    // mm/√s: the model's random walk of the position ...
    double velocity_walk = 0.005;   // mm/s/√s: ... and of the velocity
    double sigmas = 2.0;            // the margin the board and the planner keep: this many σ of the prediction
    double growth_max = 0.2;        // mm/s: the margin's growth over the horizon is capped at this
};

struct PlantSpec {
    double slip = 0.7;                 // true η: speed = η · perimeter · f (unknown to the controller)
    double perimeter = 0.22;           // mm: the 50 × 60 µm cross-section
    double step_out_frequency = 10.0;  // Hz at step_out_field; scales with the field held
    double step_out_field = 10.0;      // mT
    double field = 10.0;               // mT held when the coil mapping is not simulated
    double heading_lag = 0.2;          // s: first-order lag of the heading behind the field's rotation plane
    double frequency_margin = 0.9;     // the field tick keeps f below this fraction of step-out
    // Where the robot is not the controller's model (0 / 1 switch each off; defaults and their reasons in
    // docs/simulation.md):
    double heading_walk = 0.02;        // rad/√s: random walk of the heading's offset from the field plane
    double slip_patch = 0.2;           // ± fraction of η over the surface and in time
    double slip_patch_size = 1.0;      // mm between the patches' nodes
    double slip_patch_period = 30.0;   // s for the patches to go through their two fields
    double step_out_scale = 0.8;       // the robot's step-out frequency / the one the field driver assumes
};

struct VisionSpec {
    double rate = 30.0;               // Hz
    double position_noise = 0.005;    // mm, 1 σ per axis
    double heading_noise = 0.0175;    // rad, 1 σ (1°)
    double latency = 0.05;            // s from exposure to the pose reaching the board
    double drop_rate = 0.05;          // fraction of frames the tracker loses
    double outlier_rate = 0.01;       // fraction of delivered frames that are mis-detections
    double outlier_position = 0.2;    // mm off, in a random direction
    double outlier_heading = 0.5;     // rad off, either way
};

struct Scenario {
    std::string file;
    std::string name;
    std::string solver = "rodbot_mpc";  // the generated solver it runs
    double duration = 120.0;            // s
    double replan_rate = 1.0;           // Hz
    PathSpec path;
    double initial_offset[3] = {0.2, -0.2, 0.1};  // mm, mm, rad from the reference at t = 0
    std::vector<Obstacle> obstacles;
    bool obstacles_at_prediction = false;  // the solver's half-spaces at the prediction (else the reference's)
    DetourSpec detour;                  // a detour round the obstacles planned on the reference (detour.h)
    double robot_radius = 0.25;         // mm (500 µm wide)
    PlantSpec plant;
    double controller_slip = 0.8;       // the η the controller (and the coil mapping) assume at the start
    bool estimate_slip = true;          // re-estimate η from the measured against the commanded travel
    bool compensate_latency = true;     // predict the pose over the vision latency with the command in force
    VisionSpec vision;
    TrackerSpec tracker;
    bool coils = false;                 // drive the field through the generated MFG-100 mapping
    double transient = 10.0;            // s excluded from the steady-state metrics
    bool planner_best = true;           // the metrics' planner's best is computed (moving obstacles; not a key:
                                        // a caller that does not use it skips its cost)
    double field_tick = 0.01;           // s (100 Hz)
    double plant_step = 0.001;          // s
};

/// Reads a scenario; errors name FILE:LINE:COL (std::runtime_error).
Scenario load_scenario(const std::string& path);

/// The plant before the harsher disturbances: constant slip, the heading only lagging the field plane, the
/// step-out frequency the driver assumes, every frame delivered and none an outlier (noise and latency kept).
Scenario simple_plant(Scenario s);

/// The scenario without any disturbance: the simple plant without noise, latency, slip or lag mismatch.
Scenario ideal(Scenario s);

}  // namespace rodbot
