// A detour round the obstacles, planned on the reference before the MPC tracks it (the vision PC's side: it
// knows the path and sees the obstacles). The paper's half-spaces stop the robot at an obstacle boundary while
// the time-indexed reference runs through it, and no half-space placement changes that (docs/simulation.md):
// the tracking cost prefers waiting to turning away, and a detour of the boundary's size is outside the range
// where the dynamics linearised about the reference are right. Planned here instead: over a window round each
// pass of the reference through a boundary, the inputs of the unicycle that keep its centre outside the
// boundary and are nearest the reference in the tracking error the experiments measure (∫ ‖p − p_r‖² dt),
// within bounds below the robot's own so that the MPC keeps authority to correct. The MPC tracks the planned
// trajectory (states and inputs consistent) and is linearised about it; errors are still measured against the
// scenario's path. Units: mm, rad, s.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "detour_spec.h"
#include "reference_path.h"
#include "scenario.h"

namespace rodbot {

/// What the planner did, for the report.
struct DetourInfo {
    int windows = 0;                  // passes of the reference through a boundary that were planned
    double min_clearance = INFINITY;  // mm: the plan's nearest approach to r_O + r_R (sampled every 10 ms)
    double rms_offset = 0;            // mm: RMS of ‖plan − reference‖ over the planned windows
    double max_splice = 0;            // mm: the jump where a window joins the path again
    int iterations = 0;               // Gauss–Newton iterations, all windows
};

/// A boundary the plan keeps out of: centre (x, y) + velocity · (t − t0), radius rho + growth · τ, τ = t − t0
/// held within [0, horizon] (the prediction's margin grows over the solver's horizon, not for ever). With a
/// `track` the centre is its samples instead (every track_dt from t0, held at its ends): a known future.
struct MovingDisc {
    double x, y, vx, vy, rho, growth, t0;
    double horizon = 0;
    std::shared_ptr<const std::vector<std::array<double, 2>>> track;
    double track_dt = 0.01;
    std::array<double, 2> centre_at(double t) const {
        if (!track || track->empty()) return {x + vx * (t - t0), y + vy * (t - t0)};
        const double g = std::clamp((t - t0) / track_dt, 0.0, static_cast<double>(track->size() - 1));
        const auto i = std::min(static_cast<std::size_t>(g), track->size() - 1), j = std::min(i + 1, track->size() - 1);
        const double f = g - static_cast<double>(i);
        return {(1 - f) * (*track)[i][0] + f * (*track)[j][0], (1 - f) * (*track)[i][1] + f * (*track)[j][1]};
    }
    double radius_at(double t) const { return rho + growth * std::clamp(t - t0, 0.0, horizon); }
};

/// The disc an obstacle of `radius` at (x, y) makes for the plan: r_O + r_R + margin, and the chord a step could
/// cut between two of the plan's samples (standing still, t0 = 0; set the motion after).
MovingDisc boundary_disc(double x, double y, double radius, double robot_radius, const DetourSpec& spec);

/// A pull toward (x, y) at the window's step `step`, at the first penalty weight only: it chooses the side of
/// an obstacle the plan goes round.
struct SideHint {
    int step = 0;
    double x = 0, y = 0, weight = 0;
};

/// One window planned: its inputs (v_0, ω_0, v_1, …), its samples (the table's times from i0 on), the cost at
/// the last penalty weight, and the jump where it joins the path again.
struct WindowPlan {
    std::vector<double> inputs;
    std::vector<PathSample> samples;
    double cost = 0, splice = 0;
    int iterations = 0;
};

/// How hard a window is solved: Levenberg–Marquardt iterations per penalty weight, the relative decrease below
/// which it stops, and how many of the last weights a warm start runs (the defaults: the plan made once per
/// scenario; the online replanner trades them for its frame budget).
struct PlanEffort {
    int iterations_per_stage = 200;
    double tolerance = 1e-9;
    int warm_stages = 2;
};

/// Plans `steps` steps of spec.step from the table's index i0, from the state `start` (its x, y, theta), ending on
/// the path. `guess`, when it has 2 · steps values, warm-starts it (the penalty's last weights only); else it
/// starts from the path's inputs (with `hint`, if any, choosing the side).
WindowPlan plan_window(const std::vector<PathSample>& table, std::size_t i0, int steps, const PathSample& start,
                       const std::vector<MovingDisc>& discs, const DetourSpec& spec, const std::vector<double>& guess,
                       const SideHint* hint, const PlanEffort& effort);

/// The reference with a detour round every obstacle that is there from the start (obstacles appearing later
/// are left to the MPC's half-spaces). `table` is a ReferencePath's table; the result has the same times.
std::vector<PathSample> plan_detour(const std::vector<PathSample>& table, const std::vector<Obstacle>& obstacles,
                                    double robot_radius, const DetourSpec& spec, DetourInfo* info = nullptr);

}  // namespace rodbot
