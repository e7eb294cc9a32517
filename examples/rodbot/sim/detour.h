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

#include <cmath>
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

/// The reference with a detour round every obstacle that is there from the start (obstacles appearing later
/// are left to the MPC's half-spaces). `table` is a ReferencePath's table; the result has the same times.
std::vector<PathSample> plan_detour(const std::vector<PathSample>& table, const std::vector<Obstacle>& obstacles,
                                    double robot_radius, const DetourSpec& spec, DetourInfo* info = nullptr);

}  // namespace rodbot
