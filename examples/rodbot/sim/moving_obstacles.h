// Obstacles that move: their true paths over a run, and the vision PC's estimate of them from the camera's
// frames (a constant-velocity Kalman filter per obstacle) that the board's half-spaces and the detour planner
// are given. Units: mm, s.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "scenario.h"

namespace rodbot {

/// A disc as the solver and the planner are given it: where it is at the time it is handed over, how it moves
/// from there, and how much its radius grows per second of prediction (the prediction's uncertainty).
struct ObstacleDisc {
    double x, y, radius;
    double vx = 0, vy = 0, growth = 0;
};

/// The obstacles' true positions over a run: drift plus a random walk, tabulated every 10 ms from the seed's
/// own stream (a scenario without moving obstacles draws nothing).
class ObstacleTruth {
public:
    ObstacleTruth(const Scenario& s, std::uint64_t seed, double duration);
    std::size_t size() const { return obstacles_.size(); }
    const Obstacle& spec(std::size_t j) const { return obstacles_[j]; }
    bool present(std::size_t j, double t) const { return t + 1e-9 >= obstacles_[j].appear_at; }
    std::array<double, 2> at(std::size_t j, double t) const;
    /// Distance from (x, y) to the nearest boundary r_O + r_R present at t (+inf without one); negative inside.
    double clearance(double t, double x, double y, double robot_radius) const;
    /// Within two boundary radii of an obstacle present at t.
    bool near(double t, double x, double y, double robot_radius) const;

private:
    std::vector<Obstacle> obstacles_;
    std::vector<std::vector<std::array<double, 2>>> walk_;  // per obstacle, the walk's offset every 10 ms
    double dt_ = 0.01;
};

/// What the tracker predicts of one obstacle at a time t: its centre and velocity, the margin (TrackerSpec.sigmas
/// standard deviations of the predicted centre) at t and its growth per second over the next `horizon` s.
struct ObstaclePrediction {
    double x, y, vx, vy, margin, growth;
};

/// The constant-velocity Kalman filter of one obstacle's centre (per axis: position and velocity, each with a
/// random walk; the two axes share one covariance: the detections' noise is isotropic).
class ObstacleTracker {
public:
    explicit ObstacleTracker(const TrackerSpec& spec) : spec_(spec) {}
    /// A detection exposed at t (in time order).
    void observe(double t, double x, double y);
    bool tracking() const { return started_; }
    ObstaclePrediction predict(double t, double horizon) const;

private:
    double variance_at(double tau) const;  // of the centre, tau after the last detection (per axis)
    TrackerSpec spec_;
    bool started_ = false;
    double t_ = 0;
    double px_[2] = {0, 0}, py_[2] = {0, 0};  // (position, velocity) per axis
    double P_[2][2] = {{0, 0}, {0, 0}};
};

/// The camera's view of the obstacles and the vision PC's trackers: moving obstacles are detected in every frame
/// (noise and drops at TrackerSpec's rates, the seed's own stream) and delivered after the vision latency;
/// standing ones are mapped and known exactly. known() is what the board and the planner get at time t.
class ObstacleVision {
public:
    ObstacleVision(const Scenario& s, std::uint64_t seed);
    /// A frame exposed at t: the present moving obstacles' detections.
    void frame(double t, const ObstacleTruth& truth);
    /// Hands the detections exposed by t − latency to the trackers.
    void deliver(double t);
    /// The obstacles present at t as the vision PC knows them, predicted to t; the margins' growth over `horizon`.
    std::vector<ObstacleDisc> known(double t, double horizon, const ObstacleTruth& truth) const;
    int detections = 0, dropped = 0;

private:
    struct Detection {
        double t;
        std::size_t j;
        double x, y;
    };
    const Scenario& s_;
    std::vector<ObstacleTracker> trackers_;
    std::deque<Detection> in_flight_;
    std::mt19937_64 rng_;
};

}  // namespace rodbot
