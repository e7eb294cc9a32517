// What the controller drives: the MPC solver (a generated one) and the field tick (ideal, or through the
// generated MFG-100 coil mapping). Units at this interface: mm, rad, s, mT.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "moving_obstacles.h"
#include "scenario.h"

namespace rodbot {

struct MpcOutput {
    int error;       // the solve call's return code (0: ran)
    int status;      // the solver's outcome (info.status)
    int iterations;
    double v, omega; // the command, always within the bounds
    std::vector<std::array<double, 2>> predicted;  // the solution's positions x_0 … x_N
};

class MpcSolver {
public:
    virtual ~MpcSolver() = default;
    virtual int horizon() const = 0;
    virtual double sample_time() const = 0;
    virtual int max_obstacles() const = 0;
    /// Status codes of the generated solver (the same values for every solver).
    virtual int status_solved() const = 0;
    virtual int status_infeasible() const = 0;
    virtual int max_iterations() const = 0;
    /// The obstacles' half-spaces at the prediction (true) or at the reference (the paper).
    virtual void set_obstacles_at_prediction(bool at_prediction) = 0;
    virtual void reset() = 0;
    /// reference: N+1 samples (x, y, θ); obstacles: discs at the state's instant and their motion; state:
    /// measured (x, y, θ); command: the (v, ω) in force, which the input-rate terms measure the first step from.
    virtual MpcOutput solve(const std::vector<std::array<double, 3>>& reference, const std::vector<ObstacleDisc>& obstacles,
                            const std::array<double, 3>& state, const std::array<double, 2>& command) = 0;
};

/// "rodbot_mpc" (N = 4, T_s = 1 s), "rodbot_mpc_fast" (N = 40, T_s = 0.1 s) or "rodbot_mpc_fast_rate" (the same with
/// input-rate terms); throws for another name.
std::unique_ptr<MpcSolver> make_solver(const std::string& name);

/// What the robot feels of one tick's field.
struct FieldTick {
    int status;          // 0 ok, 1 saturated, > 1 fault (currents ramping down)
    double frequency;    // Hz, signed: the field's rotation rate
    double amplitude;    // mT
    bool capped;         // frequency held below step-out
    double plane;        // heading of the field's rotation plane [rad]
};

/// One field tick every 10 ms: the rolling field for speed v [mm/s] and heading θ at the position (x, y) the
/// controller knows; the robot, at (robot_x, robot_y), feels what the field is there.
class FieldDriver {
public:
    virtual ~FieldDriver() = default;
    virtual FieldTick tick(double x, double y, double v, double theta, double robot_x, double robot_y) = 0;
};

/// The field the robot feels from the coil currents, by the independent host model of the firmware's coil
/// system (examples/coils/host_field_model.h, tricubic interpolation of the measured maps): the field vector's
/// horizontal part gives the plane (± the heading, the branch nearer `theta`, the plane asked for), its rotation
/// from one tick to the next about that plane's axis the frequency, its magnitude the amplitude.
class FeltField {
public:
    explicit FeltField(double dt);
    ~FeltField();
    /// currents: `count` of them, as many as the model's coils (std::invalid_argument otherwise).
    FieldTick feel(const float* currents, int count, double robot_x, double robot_y, double theta);

private:
    struct Model;
    double dt_;
    std::unique_ptr<Model> model_;
};

/// An ideal field: the plant's nominal amplitude everywhere, f = v / (η_controller · perimeter) capped below step-out.
std::unique_ptr<FieldDriver> make_ideal_field(const Scenario& s);

/// The coil mapping the firmware flashes (the MFG-100 of examples/coils/mfg100.yaml unless configured otherwise),
/// and the field its currents make judged by the independent host model of that coil system
/// (examples/coils/host_field_model.h, tricubic interpolation of the measured maps): the frequency, amplitude
/// and plane the robot feels are those of the field vector from one tick to the next, not what the mapping
/// reports. Field tick period dt [s].
std::unique_ptr<FieldDriver> make_coil_field(double dt);

}  // namespace rodbot
