#include "actuation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "rodbot_mpc.h"
#include "rodbot_mpc_fast.h"
#include "rodbot_mpc_fast_rate.h"
#include RODBOT_SIM_COILS_HEADER
#include "host_field_model.h"

namespace rodbot {

namespace {

/// Binds a generated MPC solver to MpcSolver through its descriptor (the generated <prefix>_descriptor: sizes,
/// sample time, entry points), the same code for every solver.
template <class D>
class BoundSolver final : public MpcSolver {
public:
    using real = typename D::real;
    BoundSolver() { reset(); }
    int horizon() const override { return D::N; }
    double sample_time() const override { return D::sample_time; }
    int max_obstacles() const override { return D::max_obstacles; }
    int status_solved() const override { return MAGMPC_STATUS_SOLVED; }
    int status_infeasible() const override { return MAGMPC_STATUS_PRIMAL_INFEASIBLE; }
    int max_iterations() const override { return ws_->settings.max_iterations; }
    void set_obstacles_at_prediction(bool at) override {
        D::set_obstacle_linearization(ws_.get(),
                                      at ? MAGMPC_UNICYCLE_OBSTACLES_AT_PREDICTION : MAGMPC_UNICYCLE_OBSTACLES_AT_REFERENCE);
    }
    void reset() override { D::init(ws_.get(), nullptr); }
    MpcOutput solve(const std::vector<std::array<double, 3>>& ref, const std::vector<ObstacleDisc>& obs,
                    const std::array<double, 3>& state, const std::array<double, 2>& command) override {
        real xr[D::N + 1], yr[D::N + 1], tr[D::N + 1];
        for (int k = 0; k <= D::N; ++k) {
            xr[k] = static_cast<real>(ref[static_cast<std::size_t>(k)][0]);
            yr[k] = static_cast<real>(ref[static_cast<std::size_t>(k)][1]);
            tr[k] = static_cast<real>(ref[static_cast<std::size_t>(k)][2]);
        }
        real cx[D::max_obstacles + 1], cy[D::max_obstacles + 1], r[D::max_obstacles + 1];
        real vx[D::max_obstacles + 1], vy[D::max_obstacles + 1], growth[D::max_obstacles + 1];
        const int n = static_cast<int>(std::min<std::size_t>(obs.size(), D::max_obstacles));
        for (int j = 0; j < n; ++j) {
            const ObstacleDisc& o = obs[static_cast<std::size_t>(j)];
            cx[j] = static_cast<real>(o.x);
            cy[j] = static_cast<real>(o.y);
            r[j] = static_cast<real>(o.radius);
            vx[j] = static_cast<real>(o.vx);
            vy[j] = static_cast<real>(o.vy);
            growth[j] = static_cast<real>(o.growth);
        }
        const real s[3] = {static_cast<real>(state[0]), static_cast<real>(state[1]), static_cast<real>(state[2])};
        MpcOutput out{};
        typename D::info info;
        D::set_reference(ws_.get(), xr, yr, tr);
        D::set_moving_obstacles(ws_.get(), n, cx, cy, r, vx, vy, growth);
        const real u0[2] = {static_cast<real>(command[0]), static_cast<real>(command[1])};
        D::set_previous_input(ws_.get(), u0);
        out.error = D::solve(ws_.get(), s, &info);
        out.status = info.status;
        out.iterations = info.iterations;
        real u[2];
        D::get_command(ws_.get(), u);
        out.v = u[0];
        out.omega = u[1];
        real px[D::N + 1][3], pu[D::N][2];
        D::get_trajectory(ws_.get(), px, pu);
        for (int k = 0; k <= D::N; ++k) out.predicted.push_back({px[k][0], px[k][1]});
        return out;
    }

private:
    std::unique_ptr<typename D::workspace> ws_ = std::make_unique<typename D::workspace>();
};

class IdealField final : public FieldDriver {
public:
    explicit IdealField(const Scenario& s) : s_(s) {}
    FieldTick tick(double, double, double v, double theta, double, double) override {
        const double f = v / (s_.controller_slip * s_.plant.perimeter);
        const double cap = s_.plant.frequency_margin * s_.plant.step_out_frequency * s_.plant.field / s_.plant.step_out_field;
        return {0, std::clamp(f, -cap, cap), s_.plant.field, std::abs(f) > cap, theta};
    }

private:
    Scenario s_;
};

/// The field of the firmware's coil mapping (RODBOT_SIM_COILS_DESCRIPTOR: the generated mapping's descriptor), as
/// the host model of the coil system says its currents make it where the robot is.
class CoilField final : public FieldDriver {
    using D = RODBOT_SIM_COILS_DESCRIPTOR;

public:
    explicit CoilField(double dt) : felt_(dt) { D::init(&ws_); }
    FieldTick tick(double x, double y, double v, double theta, double robot_x, double robot_y) override {
        const float p[3] = {static_cast<float>(x * 1e-3), static_cast<float>(y * 1e-3), 0.0f};
        float currents[D::num_coils];
        D::roll_info info;
        const int status = D::roll(&ws_, p, static_cast<float>(v * 1e-3), static_cast<float>(theta), currents, &info);
        FieldTick out = felt_.feel(currents, D::num_coils, robot_x, robot_y, theta);
        out.status = status;
        out.capped = info.frequency_capped != 0;
        return out;
    }

private:
    FeltField felt_;
    D::workspace ws_{};
};

}  // namespace

struct FeltField::Model {
    std::unique_ptr<magmpc::field_model::HostFieldModel> host;
    Eigen::Vector3d last = Eigen::Vector3d::Zero();
    double plane = 0;
    bool have_last = false;
};

FeltField::FeltField(double dt) : dt_(dt), model_(std::make_unique<Model>()) {
    model_->host = magmpc::field_model::load_host_model(RODBOT_SIM_COILS_SPEC, RODBOT_SIM_COILS_DATA,
                                                        magmpc::field_model::GridVariant::kInterp);
}

FeltField::~FeltField() = default;

FieldTick FeltField::feel(const float* currents, int count, double robot_x, double robot_y, double theta) {
    Model& m = *model_;
    if (count != m.host->coils())
        throw std::invalid_argument(std::to_string(count) + " currents for a coil model of " + std::to_string(m.host->coils()) + " coils");
    Eigen::VectorXd i(m.host->coils());
    for (int e = 0; e < m.host->coils(); ++e) i[e] = currents[e];
    const Eigen::Vector3d b = m.host->rows(Eigen::Vector3d(robot_x * 1e-3, robot_y * 1e-3, 0.0), i).head<3>();
    // the plane: the field rolls in the vertical plane through the heading, so its horizontal part points along
    // ± the heading (the branch nearer the plane asked for); while the field is near vertical, the last plane
    const double horizontal = std::hypot(b.x(), b.y());
    double plane = m.have_last ? m.plane : theta;
    if (horizontal > 0.05 * b.norm() && horizontal > 0) {
        const double along = std::atan2(b.y(), b.x());
        plane = std::abs(std::remainder(along - theta, 2 * M_PI)) <= M_PI / 2 ? along : std::remainder(along + M_PI, 2 * M_PI);
    }
    FieldTick out{0, 0.0, 1e3 * b.norm(), false, plane};
    if (m.have_last) {
        // the rotation's rate about the axis of forward rolling in that plane (ẑ × heading)
        const Eigen::Vector3d axis_forward(-std::sin(plane), std::cos(plane), 0.0);
        out.frequency = std::atan2(m.last.cross(b).dot(axis_forward), m.last.dot(b)) / (2 * M_PI * dt_);
        out.amplitude = 0.5e3 * (m.last.norm() + b.norm());
    }
    m.plane = plane;
    m.last = b;
    m.have_last = true;
    return out;
}

std::unique_ptr<MpcSolver> make_solver(const std::string& name) {
    if (name == rodbot_mpc_descriptor::name) return std::make_unique<BoundSolver<rodbot_mpc_descriptor>>();
    if (name == rodbot_mpc_fast_descriptor::name) return std::make_unique<BoundSolver<rodbot_mpc_fast_descriptor>>();
    if (name == rodbot_mpc_fast_rate_descriptor::name) return std::make_unique<BoundSolver<rodbot_mpc_fast_rate_descriptor>>();
    throw std::invalid_argument("no generated solver " + name);
}

std::unique_ptr<FieldDriver> make_ideal_field(const Scenario& s) { return std::make_unique<IdealField>(s); }

std::unique_ptr<FieldDriver> make_coil_field(double dt) { return std::make_unique<CoilField>(dt); }

}  // namespace rodbot
