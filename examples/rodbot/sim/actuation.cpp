#include "actuation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rodbot_mpc.h"
#include "rodbot_mpc_fast.h"
#include RODBOT_SIM_COILS_HEADER

namespace rodbot {

namespace {

/// Binds a generated MPC solver (prefix P, upper-case U) to MpcSolver.
#define RODBOT_BIND_SOLVER(P, U)                                                                                      \
    class P##_solver final : public MpcSolver {                                                                       \
    public:                                                                                                           \
        using real = P##_real;                                                                                        \
        P##_solver() { reset(); }                                                                                     \
        int horizon() const override { return U##_N; }                                                                \
        double sample_time() const override { return sample_time_; }                                                 \
        int max_obstacles() const override { return U##_MAX_OBSTACLES; }                                              \
        int status_solved() const override { return U##_SOLVED; }                                                     \
        int status_infeasible() const override { return U##_PRIMAL_INFEASIBLE; }                                      \
        void reset() override { P##_init(ws_.get(), nullptr); }                                                       \
        MpcOutput solve(const std::vector<std::array<double, 3>>& ref, const std::vector<Obstacle>& obs,              \
                        const std::array<double, 3>& state) override {                                                \
            real xr[U##_N + 1], yr[U##_N + 1], tr[U##_N + 1];                                                         \
            for (int k = 0; k <= U##_N; ++k) {                                                                        \
                xr[k] = static_cast<real>(ref[static_cast<std::size_t>(k)][0]);                                       \
                yr[k] = static_cast<real>(ref[static_cast<std::size_t>(k)][1]);                                       \
                tr[k] = static_cast<real>(ref[static_cast<std::size_t>(k)][2]);                                       \
            }                                                                                                         \
            real cx[U##_MAX_OBSTACLES + 1], cy[U##_MAX_OBSTACLES + 1], r[U##_MAX_OBSTACLES + 1];                       \
            const int n = static_cast<int>(std::min<std::size_t>(obs.size(), U##_MAX_OBSTACLES));                     \
            for (int j = 0; j < n; ++j) {                                                                             \
                cx[j] = static_cast<real>(obs[static_cast<std::size_t>(j)].x);                                        \
                cy[j] = static_cast<real>(obs[static_cast<std::size_t>(j)].y);                                        \
                r[j] = static_cast<real>(obs[static_cast<std::size_t>(j)].radius);                                    \
            }                                                                                                         \
            const real s[3] = {static_cast<real>(state[0]), static_cast<real>(state[1]), static_cast<real>(state[2])}; \
            MpcOutput out{};                                                                                          \
            P##_info info;                                                                                            \
            P##_set_reference(ws_.get(), xr, yr, tr);                                                                 \
            P##_set_obstacles(ws_.get(), n, cx, cy, r);                                                               \
            out.error = P##_solve(ws_.get(), s, &info);                                                               \
            out.status = info.status;                                                                                 \
            out.iterations = info.iterations;                                                                         \
            real u[2];                                                                                                \
            P##_get_command(ws_.get(), u);                                                                            \
            out.v = u[0];                                                                                             \
            out.omega = u[1];                                                                                         \
            return out;                                                                                               \
        }                                                                                                             \
        double sample_time_ = 0;                                                                                      \
                                                                                                                      \
    private:                                                                                                          \
        std::unique_ptr<P##_workspace> ws_ = std::make_unique<P##_workspace>();                                       \
    };

RODBOT_BIND_SOLVER(rodbot_mpc, RODBOT_MPC)
RODBOT_BIND_SOLVER(rodbot_mpc_fast, RODBOT_MPC_FAST)

class IdealField final : public FieldDriver {
public:
    explicit IdealField(const Scenario& s) : s_(s) {}
    FieldTick tick(double, double, double v, double) override {
        const double f = v / (s_.controller_slip * s_.plant.perimeter);
        const double cap = s_.plant.frequency_margin * s_.plant.step_out_frequency * s_.plant.field / s_.plant.step_out_field;
        return {0, std::clamp(f, -cap, cap), s_.plant.field, std::abs(f) > cap};
    }

private:
    Scenario s_;
};

#define RODBOT_CAT2(a, b) a##b
#define RODBOT_CAT(a, b) RODBOT_CAT2(a, b)
#define RODBOT_COILS(name) RODBOT_CAT(RODBOT_SIM_COILS, name)

/// The field of the firmware's coil mapping (RODBOT_SIM_COILS / RODBOT_SIM_COILS_U: the generated mapping's prefix).
class CoilField final : public FieldDriver {
public:
    CoilField() { RODBOT_COILS(_init)(&ws_); }
    FieldTick tick(double x, double y, double v, double theta) override {
        const float p[3] = {static_cast<float>(x * 1e-3), static_cast<float>(y * 1e-3), 0.0f};
        float currents[RODBOT_CAT(RODBOT_SIM_COILS_U, _NUM_COILS)];
        RODBOT_COILS(_roll_info) info;
        const int status = RODBOT_COILS(_roll)(&ws_, p, static_cast<float>(v * 1e-3), static_cast<float>(theta), currents, &info);
        return {status, info.frequency, info.amplitude * 1e3, info.frequency_capped != 0};
    }

private:
    RODBOT_COILS(_workspace) ws_{};
};

}  // namespace

std::unique_ptr<MpcSolver> make_solver(const std::string& name) {
    if (name == "rodbot_mpc") {
        auto s = std::make_unique<rodbot_mpc_solver>();
        s->sample_time_ = RODBOT_MPC_SAMPLE_TIME;
        return s;
    }
    if (name == "rodbot_mpc_fast") {
        auto s = std::make_unique<rodbot_mpc_fast_solver>();
        s->sample_time_ = RODBOT_MPC_FAST_SAMPLE_TIME;
        return s;
    }
    throw std::invalid_argument("no generated solver " + name);
}

std::unique_ptr<FieldDriver> make_ideal_field(const Scenario& s) { return std::make_unique<IdealField>(s); }

std::unique_ptr<FieldDriver> make_coil_field() { return std::make_unique<CoilField>(); }

}  // namespace rodbot
