// Reference trajectories of the scenarios: the path, time-parameterised so that the reference inputs keep
// within the robot's bounds (0 ≤ v ≤ v_max, |ω| ≤ ω_max), tabulated every 10 ms. Units: mm, rad, s.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace rodbot {

struct PathSample {
    double t, x, y, theta;  // theta unwrapped (continuous)
    double v, omega;        // reference inputs
};

struct PathSpec {
    std::string type = "limacon";    // limacon | circle
    double a = 2.5, b = 1.5;          // limaçon r(φ) = b + a cos φ (a > b: inner loop) [mm]
    double radius = 2.0;              // circle [mm]
    double center[2] = {0.0, 0.0};    // [mm]
    double speed = 0.5;               // nominal speed [mm/s]
    double omega_max = 0.3926990817;  // the robot's |ω| bound [rad/s]
    double omega_fraction = 0.8;      // the reference turns at most this fraction of ω_max
};

class ReferencePath {
public:
    /// Tabulates the path from t = 0 to `duration` (it repeats as often as needed).
    ReferencePath(const PathSpec& spec, double duration);
    /// Reference at time t (linear interpolation of the table; clamps to its ends).
    PathSample at(double t) const;
    /// Distance from (x, y) to the path (one whole lap of it), i.e. the cross-track error [mm].
    double distance_to_path(double x, double y) const;
    const std::vector<PathSample>& table() const { return table_; }
    /// The same path (its cross-track distance) with another time table: a trajectory planned off the path.
    ReferencePath with_table(std::vector<PathSample> table) const {
        ReferencePath r = *this;
        r.table_ = std::move(table);
        return r;
    }
    double lap_time() const { return lap_time_; }

private:
    std::vector<PathSample> table_;
    std::vector<std::pair<double, double>> lap_;  // one lap, finely sampled, for the cross-track error
    double lap_time_ = 0;
    double dt_ = 0.01;
};

}  // namespace rodbot
