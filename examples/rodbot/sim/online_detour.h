// The detour replanned online (the vision PC's side): whenever the obstacles' predicted paths change — an
// obstacle appears, or its predicted centre over the plan's window moves by more than a tolerance — the window
// from now to past the last predicted pass of the reference through a boundary is planned again, from the
// state the current plan is in (the MPC keeps tracking it), warm-started from the current plan, and for a pass
// not planned before round both sides (the better plan kept). Units: mm, rad, s.
#pragma once

#include <cmath>
#include <vector>

#include "detour.h"
#include "moving_obstacles.h"
#include "reference_path.h"

namespace rodbot {

struct OnlineDetourStats {
    int checks = 0;                // update() calls
    int replans = 0;               // windows planned again
    int cold = 0;                  // of them, planned round both sides (a pass not planned before)
    int side_changes = 0;          // a replan that went round the other side than the plan before it
    int iterations = 0;            // Levenberg–Marquardt iterations, all replans
    std::vector<double> wall_ms;   // host wall time of each replan [ms] (wall clock: depends on the machine's load)
};

class OnlineDetour {
public:
    /// tolerance: how far [mm] an obstacle's predicted centre may move (over the window) before the plan is redone.
    OnlineDetour(const ReferencePath& path, double robot_radius, const DetourSpec& spec, double tolerance = 0.02);
    /// Before a replan at t, with the obstacles as the vision PC predicts them at t (margins included). Returns
    /// true when the plan was changed.
    bool update(double t, const std::vector<ObstacleDisc>& obstacles);
    /// The same with the obstacles' future known (the planner's best): their centres from t on, every 10 ms.
    bool update(double t, const std::vector<ObstacleDisc>& obstacles, const std::vector<std::vector<std::array<double, 2>>>& futures);
    /// The reference the MPC tracks: the path with the current plan's windows.
    const ReferencePath& tracked() const { return tracked_; }
    const OnlineDetourStats& stats() const { return stats_; }

private:
    bool changed(double t, const std::vector<ObstacleDisc>& obstacles) const;
    const ReferencePath& path_;
    ReferencePath tracked_;
    std::vector<PathSample> plan_;
    double robot_radius_;
    DetourSpec spec_;
    double tolerance_;
    std::vector<ObstacleDisc> planned_for_;  // the predictions the plan was made with, at planned_at_
    double planned_at_ = 0, window_end_t_ = 0;
    std::size_t window_end_ = 0;                // the table index the plan's window ends at
    int side_ = 0;                           // +1 left of the path, −1 right, 0 none
    double sides_tried_at_ = -INFINITY;      // when both sides were last planned
    OnlineDetourStats stats_;
};

/// The planner's best trajectory for a run: the detour replanned every 0.5 s knowing the obstacles' true future
/// (each from when it appears), the robot's own input bounds, `margin` beyond r_O + r_R, followed exactly; its RMS
/// distance [mm] from the path's reference after the scenario's transient.
double planner_best_rms(const Scenario& s, const ReferencePath& path, const ObstacleTruth& truth, double margin = 0);

}  // namespace rodbot
