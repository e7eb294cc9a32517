// The largest-amplitude roll in field mode (`rolling.amplitude: largest`), judged by the host: at 1 000 random
// positions and headings per 8-coil system and precision (and Navion's, whose 3 coils have one turn only), the board's amplitude against the optimum of the
// cone programme solved by a barrier method (examples/coils/largest_roll.h) on the independent host field
// model's actuation matrix. The board must hold at least 98 % of it (issue 16's target), never more than it
// (its currents are a feasible turn), and its certified bound must not be below it. Its currents, by the host
// model, make the planned amplitude at every phase of a turn within every limit.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "generated_coils.h"
#include "host_field_model.h"
#include "largest_roll.h"
#include "cardiomag_fl_f32.h"
#include "cardiomag_fl_f64.h"
#include "minimag_fl_f32.h"
#include "navion_fo_f32.h"
#include "navion_fo_f64.h"
#include "minimag_fl_f64.h"
#include "octomag_fl_f32.h"
#include "octomag_fl_f64.h"
#if MAGMPC_HAVE_MFG100
#include "mfg100_fl_f32.h"
#include "mfg100_fl_f64.h"
#endif

namespace {

using namespace magmpc::field_model;

#if MAGMPC_HAVE_MFG100
#endif

constexpr int kPoints = 1000;
constexpr int kTurnChecks = 50;  // of them, the turn's currents followed tick by tick through the host model
constexpr double kTarget = 0.98;  // issue 16: within 2 % of the optimum

struct Case {
    const char* name;  // the twin's prefix
    const char* data_dir;
    std::unique_ptr<CoilMapping> (*make)();
    // relative agreement of board and host beyond the algorithm's own gap: the board's arithmetic and the two
    // models' difference — float64 1e-7; float32 1e-4, and 5e-4 for OctoMag, whose float32 field is 4.5e-3 off
    // the host's (its fit's cancelling sources; BENCHMARKS.md), the bound measured 2.3e-4 below the optimum
    double tol;
};

std::vector<Case> cases() {
    std::vector<Case> v = {
        {"octomag_fl_f32", MAGMPC_MPEM_DIR, magmpc::field_model::bind_coils<octomag_fl_f32_descriptor>, 5e-4},
        {"octomag_fl_f64", MAGMPC_MPEM_DIR, magmpc::field_model::bind_coils<octomag_fl_f64_descriptor>, 1e-7},
        {"minimag_fl_f32", MAGMPC_MPEM_DIR, magmpc::field_model::bind_coils<minimag_fl_f32_descriptor>, 1e-4},
        {"minimag_fl_f64", MAGMPC_MPEM_DIR, magmpc::field_model::bind_coils<minimag_fl_f64_descriptor>, 1e-7},
        {"cardiomag_fl_f32", MAGMPC_MPEM_DIR, magmpc::field_model::bind_coils<cardiomag_fl_f32_descriptor>, 1e-4},
        {"cardiomag_fl_f64", MAGMPC_MPEM_DIR, magmpc::field_model::bind_coils<cardiomag_fl_f64_descriptor>, 1e-7},
        // Navion (3 coils, field only): no null space, the minimum-power turn is the only one (5.6e-5 float32 field)
        {"navion_fo_f32", MAGMPC_MPEM_DIR, magmpc::field_model::bind_coils<navion_fo_f32_descriptor>, 1e-4},
        {"navion_fo_f64", MAGMPC_MPEM_DIR, magmpc::field_model::bind_coils<navion_fo_f64_descriptor>, 1e-7},
    };
#if MAGMPC_HAVE_MFG100
    v.push_back({"mfg100_fl_f32", MAGMPC_MFG100_DIR, magmpc::field_model::bind_coils<mfg100_fl_f32_descriptor>, 1e-4});
    v.push_back({"mfg100_fl_f64", MAGMPC_MFG100_DIR, magmpc::field_model::bind_coils<mfg100_fl_f64_descriptor>, 1e-7});
#endif
    return v;
}

int median(std::vector<int> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

class LargestRoll : public ::testing::TestWithParam<Case> {};

TEST_P(LargestRoll, HoldsWithinTwoPercentOfTheHostOptimum) {
    const Case& c = GetParam();
    const std::string spec = std::string(MAGMPC_TWIN_DIR) + "/" + c.name + ".yaml";
    const auto host = load_host_model(spec, c.data_dir);
    auto board = c.make();
    const int nc = board->coils();
    Eigen::VectorXd limit(nc);
    for (int e = 0; e < nc; ++e) limit(e) = board->current_max(e);
    Vec3 lo, hi;
    board->workspace_box(lo, hi);
    const double tol = c.tol;

    std::mt19937_64 rng(16);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int checked = 0, turns = 0;
    double worst_ratio = 1e9, sum_ratio = 0, worst_bound = 1e9, gain_min = 1e9, gain_max = 0, gain_sum = 0;
    std::vector<int> iterations;
    double joint_gain_max = 0;  // the optimum with I0 free against I0 held (only an offset field makes it > 1)
    for (int i = 0; i < kPoints; ++i) {
        const Vec3 p(lo(0) + unit(rng) * (hi(0) - lo(0)), lo(1) + unit(rng) * (hi(1) - lo(1)), lo(2) + unit(rng) * (hi(2) - lo(2)));
        const double theta = -M_PI + 2 * M_PI * unit(rng);
        board->init();
        const int status = board->roll_plan(p, 1e-3, theta);
        if (status > 1) continue;  // a keep-out ball (test_mpem covers those)
        const RollResult first = board->roll_tick();
        const Eigen::MatrixXd A = host->actuation(p).topRows(3);
        const Eigen::Vector3d y0 = -host->offset_rows(p).head<3>();
        const Eigen::VectorXd i0 = A.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(y0);  // minimum norm
        const Eigen::Vector3d yc(0, 0, 1), ys(std::cos(theta), std::sin(theta), 0);  // the twins ask for 1 T
        const auto held = largest_roll(A, yc, ys, i0, limit, false);
        ASSERT_TRUE(held.ok) << c.name << " at point " << i;
        const double optimum = std::min(held.scale, 1.0);
        const double ratio = first.amplitude / optimum;
        EXPECT_GE(ratio, kTarget) << c.name << " point " << i;
        if (nc == 3) {
            EXPECT_GE(ratio, 1 - tol) << c.name << " point " << i << ": the only turn is the optimum";
        }
        EXPECT_LE(ratio, 1 + tol) << c.name << " point " << i << ": more than the optimum";
        EXPECT_GE(first.amplitude_bound, optimum * (1 - tol)) << c.name << " point " << i << ": the bound is not one";
        worst_ratio = std::min(worst_ratio, ratio);
        iterations.push_back(first.iterations);
        sum_ratio += ratio;
        worst_bound = std::min(worst_bound, first.amplitude_bound / optimum);
        // the minimum-power turn at the same point: the minimum-norm currents scaled to fit
        const Eigen::VectorXd pc = A.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(Eigen::VectorXd(yc));
        const Eigen::VectorXd ps = A.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(Eigen::VectorXd(ys));
        double minimum_power = 1.0;
        for (int e = 0; e < nc; ++e) minimum_power = std::min(minimum_power, (limit(e) - std::abs(i0(e))) / std::hypot(pc(e), ps(e)));
        const double gain = first.amplitude / minimum_power;
        gain_min = std::min(gain_min, gain);
        gain_max = std::max(gain_max, gain);
        gain_sum += gain;
        if (host->offset_rows(p).head<3>().norm() > 0) {
            const auto joint = largest_roll(A, yc, ys, i0, limit, true);
            ASSERT_TRUE(joint.ok);
            joint_gain_max = std::max(joint_gain_max, joint.scale / held.scale);
            // the problem as issue 16 states it lets I0 move too: the board, holding it, is still within 2 %
            EXPECT_GE(first.amplitude / std::min(joint.scale, 1.0), kTarget) << c.name << " point " << i;
        }
        ++checked;
        if (turns < kTurnChecks) {
            ++turns;
            RollResult r = first;
            for (int tick = 0; tick < 120; ++tick, r = board->roll_tick()) {
                for (int e = 0; e < nc; ++e) ASSERT_LE(std::abs(r.currents(e)), limit(e) * (1 + 1e-6)) << c.name;
                const Vec3 B = host->rows(p, r.currents).head<3>();
                ASSERT_NEAR(B.norm(), first.amplitude, 10 * tol * first.amplitude) << c.name << " point " << i << " tick " << tick;
            }
        }
    }
    std::printf("%s: %d points; amplitude / host optimum min %.5f mean %.5f; bound / optimum min %.5f; gain over "
                "minimum power min %.3f mean %.3f max %.3f; optimum with I0 free / held max %.5f; iterations median %d "
                "max %d\n",
                c.name, checked, worst_ratio, sum_ratio / checked, worst_bound, gain_min, gain_sum / checked, gain_max,
                joint_gain_max, median(iterations), *std::max_element(iterations.begin(), iterations.end()));
    EXPECT_GE(checked, kPoints * 9 / 10);
}

INSTANTIATE_TEST_SUITE_P(Systems, LargestRoll, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param) { return std::string(param.param.name); });

}  // namespace
