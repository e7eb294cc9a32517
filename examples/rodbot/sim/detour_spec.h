// The settings of the detour planner (detour.h), apart so that a scenario can hold them. Units: mm, rad, s.
#pragma once

namespace rodbot {

struct DetourSpec {
    bool enabled = false;
    double margin = 0.0;          // mm beyond r_O + r_R the plan keeps (at least the solver's safety margin)
    double speed_max = 0.9;       // mm/s the plan may use (the robot's bound is 1)
    double omega_max = 0.314159;  // rad/s the plan may turn either way (0.8 of the robot's π/8)
    double omega_min = -0.314159; // rad/s: a floor above −omega_max keeps ω from reversing its sign
    double step = 0.2;            // s: the plan's inputs are constant over a step
    double lead = 6.0;            // s of the window before the reference enters a boundary
    double lag = 6.0;             // s after it leaves
    double smoothing = 0.01;      // weight on the inputs' steps against the tracking error [mm² s / (rad/s)²]
};

}  // namespace rodbot
