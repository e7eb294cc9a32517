// The generated coil mappings against the independent host models (label coils).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <random>

#include "dipole8_fg_f64.h"
#include "dipole8_pw_f32.h"
#include "dipole8_fo_f32.h"
#include "dipole8_fo_f64.h"
#include "dipole8_zg_f32.h"
#include "dipole8_zg_f64.h"
#include "generated_coils.h"
#include "host_field_model.h"
#if MAGMPC_HAVE_MFG100
#include "mfg100.h"
#include "mfg100_fo_f64.h"
#include "mfg100_zg_f64.h"
#include "../require_shared.h"
#endif

namespace magmpc::field_model {

#if MAGMPC_HAVE_MFG100
#endif

namespace {

constexpr double kDegree = M_PI / 180;

struct Case {
    std::string label;
    std::function<std::unique_ptr<CoilMapping>()> make;
    std::string spec;      // file name in tests/coils/specs (examples/coils for the shipped mfg100)
    bool grid;
    std::string mode;      // field | field_zero_gradient | field_gradient
    std::string field_only_twin;  // label of the same system in field-only mode (for the gradient comparison)
};

std::string spec_path(const Case& c) {
    return std::string(c.label == "mfg100" ? MAGMPC_EXAMPLE_COILS : MAGMPC_COIL_SPECS) + "/" + c.spec;
}

std::vector<Case> all_cases() {
    std::vector<Case> v = {
        {"dipole8_zg_f64", magmpc::field_model::bind_coils<dipole8_zg_f64_descriptor>, "dipole8_zg_f64.yaml", false, "field_zero_gradient", "dipole8_fo_f64"},
        {"dipole8_zg_f32", magmpc::field_model::bind_coils<dipole8_zg_f32_descriptor>, "dipole8_zg_f32.yaml", false, "field_zero_gradient", "dipole8_fo_f32"},
        {"dipole8_fo_f64", magmpc::field_model::bind_coils<dipole8_fo_f64_descriptor>, "dipole8_fo_f64.yaml", false, "field", ""},
        {"dipole8_fo_f32", magmpc::field_model::bind_coils<dipole8_fo_f32_descriptor>, "dipole8_fo_f32.yaml", false, "field", ""},
        {"dipole8_fg_f64", magmpc::field_model::bind_coils<dipole8_fg_f64_descriptor>, "dipole8_fg_f64.yaml", false, "field_gradient", ""},
        {"dipole8_pw_f32", magmpc::field_model::bind_coils<dipole8_pw_f32_descriptor>, "dipole8_pw_f32.yaml", false, "field", ""},
    };
#if MAGMPC_HAVE_MFG100
    v.push_back({"mfg100", magmpc::field_model::bind_coils<mfg100_descriptor>, "mfg100.yaml", true, "field_zero_gradient", ""});
    v.push_back({"mfg100_zg_f64", magmpc::field_model::bind_coils<mfg100_zg_f64_descriptor>, "mfg100_zg_f64.yaml", true, "field_zero_gradient", "mfg100_fo_f64"});
    v.push_back({"mfg100_fo_f64", magmpc::field_model::bind_coils<mfg100_fo_f64_descriptor>, "mfg100_fo_f64.yaml", true, "field", ""});
#endif
    return v;
}

const Case& find_case(const std::string& label) {
    static const auto cases = all_cases();
    for (const auto& c : cases)
        if (c.label == label) return c;
    throw std::runtime_error("no case " + label);
}

struct Workspace {
    Vec3 lo, hi;
};

Workspace workspace_of(const Case& c) {
    const YAML::Node w = YAML::LoadFile(spec_path(c))["coils"]["workspace"];
    if (!w) return {Vec3::Constant(-0.005), Vec3::Constant(0.005)};  // the MFG-100 grid
    return {Vec3(w["min"][0].as<double>(), w["min"][1].as<double>(), w["min"][2].as<double>()),
            Vec3(w["max"][0].as<double>(), w["max"][1].as<double>(), w["max"][2].as<double>())};
}

/// The polynomial degree the generator chose, from the generated manifest.
int generated_degree(const std::string& label) {
    const std::string path = manifest_path(MAGMPC_COIL_MANIFESTS, label);
    if (path.empty()) throw std::runtime_error("no manifest for " + label);
    std::ifstream in(path);
    return nlohmann::json::parse(in).at("field_model").at("degree").get<int>();
}

class Coils : public ::testing::TestWithParam<std::string> {
protected:
    void SetUp() override {
        c_ = &find_case(GetParam());
        mapping_ = c_->make();
        const int degree = c_->grid ? generated_degree(c_->label) : 0;
        host_ = load_host_model(spec_path(*c_), MAGMPC_MFG100_DIR, GridVariant::kFit, degree);
        if (c_->grid) raw_ = load_host_model(spec_path(*c_), MAGMPC_MFG100_DIR, GridVariant::kInterp);
        ws_ = workspace_of(*c_);
        limits_ = spec_current_limits(spec_path(*c_));
        const YAML::Node power = YAML::LoadFile(spec_path(*c_))["coils"]["power"];
        if (power) {
            power_limit_ = power["limit"].as<double>();
            resistance_ = power["resistance"].as<std::vector<double>>();
        }
        tol_ = mapping_->is_float() ? 1e-3 : 1e-4;
    }
    Vec3 random_point(std::mt19937_64& rng) const {
        std::uniform_real_distribution<double> u(0, 1);
        Vec3 p;
        for (int a = 0; a < 3; ++a) p(a) = ws_.lo(a) + u(rng) * (ws_.hi(a) - ws_.lo(a));
        return p;
    }
    static Vec3 random_direction(std::mt19937_64& rng) {
        std::normal_distribution<double> n(0, 1);
        Vec3 v(n(rng), n(rng), n(rng));
        return v.normalized();
    }
    void expect_within_limits(const Eigen::VectorXd& I) const {
        double power = 0;
        for (int e = 0; e < I.size(); ++e) {
            ASSERT_TRUE(std::isfinite(I(e)));
            ASSERT_LE(std::abs(I(e)), limits_[static_cast<std::size_t>(e)]) << "coil " << e;
            if (power_limit_ > 0) power += resistance_[static_cast<std::size_t>(e)] * I(e) * I(e);
        }
        if (power_limit_ > 0) {
            ASSERT_LE(power, power_limit_ * (1 + 1e-5)) << "total power";
        }
    }

    const Case* c_ = nullptr;
    std::unique_ptr<CoilMapping> mapping_;
    std::unique_ptr<HostFieldModel> host_;  // dipoles: analytic; grids: independent refit of the raw maps
    std::unique_ptr<HostFieldModel> raw_;   // grids: tricubic interpolation of the raw maps
    Workspace ws_;
    std::vector<double> limits_;
    double power_limit_ = 0;  // W, 0: none
    std::vector<double> resistance_;
    double tol_ = 0;
};

TEST_P(Coils, ActuationMatrixMatchesTheHostModel) {
    std::mt19937_64 rng(11);
    double worst = 0;
    for (int i = 0; i < 500; ++i) {
        const Vec3 p = random_point(rng);
        Eigen::MatrixXd A;
        ASSERT_EQ(mapping_->actuation(p, A), 0);
        const Eigen::MatrixXd H = host_->actuation(p);
        // Field rows against the field scale, gradient rows against the gradient scale.
        worst = std::max(worst, (A.topRows(3) - H.topRows(3)).cwiseAbs().maxCoeff() / H.topRows(3).cwiseAbs().maxCoeff());
        worst = std::max(worst, (A.bottomRows(5) - H.bottomRows(5)).cwiseAbs().maxCoeff() / H.bottomRows(5).cwiseAbs().maxCoeff());
    }
    RecordProperty("worst_relative_difference", std::to_string(worst));
    EXPECT_LT(worst, mapping_->is_float() ? 1e-5 : 1e-10);
}

class CoilsGrid : public Coils {};
class CoilsZeroGradient : public Coils {};

TEST_P(CoilsGrid, FittedModelFollowsTheRawMapsBetweenGridPoints) {
    std::mt19937_64 rng(16);
    double worst_field = 0, worst_gradient = 0;
    for (int i = 0; i < 2000; ++i) {
        const Vec3 p = random_point(rng);
        Eigen::MatrixXd A;
        ASSERT_EQ(mapping_->actuation(p, A), 0);
        const Eigen::MatrixXd H = raw_->actuation(p);
        worst_field = std::max(worst_field, (A.topRows(3) - H.topRows(3)).cwiseAbs().maxCoeff() / H.topRows(3).cwiseAbs().maxCoeff());
        worst_gradient = std::max(worst_gradient, (A.bottomRows(5) - H.bottomRows(5)).cwiseAbs().maxCoeff() / H.bottomRows(5).cwiseAbs().maxCoeff());
    }
    RecordProperty("worst_field_difference", std::to_string(worst_field));
    RecordProperty("worst_gradient_difference", std::to_string(worst_gradient));
    std::printf("%s: fitted model vs tricubic interpolation of the raw maps: field %.2e, gradient %.2e (relative)\n",
                c_->label.c_str(), worst_field, worst_gradient);
    EXPECT_LT(worst_field, 5e-4);
    EXPECT_LT(worst_gradient, 5e-3);
}

TEST_P(Coils, FeasibleRequestsAreProducedExactly) {
    std::mt19937_64 rng(12);
    int exact = 0;
    double worst = 0;
    for (int i = 0; i < 2000; ++i) {
        const Vec3 p = random_point(rng);
        const Vec3 B = 1e-3 * random_direction(rng);  // 1 mT: within the limits almost everywhere
        double G[5] = {0, 0, 0, 0, 0};
        if (c_->mode == "field_gradient")
            for (double& g : G) g = std::uniform_real_distribution<double>(-0.05, 0.05)(rng);
        const MapResult r = mapping_->currents(p, B, c_->mode == "field_gradient" ? G : nullptr);
        expect_within_limits(r.currents);
        if (r.status != 0) continue;
        ++exact;
        const Eigen::VectorXd rows = host_->rows(p, r.currents);
        worst = std::max(worst, (rows.head<3>() - B).norm() / B.norm());
        if (c_->mode == "field_gradient") {
            // gradient rows against the gradient a field of this size varies by over 1 cm
            const double scale = std::max(Eigen::Map<const Eigen::Matrix<double, 5, 1>>(G).norm(), B.norm() / 0.01);
            for (int k = 0; k < 5; ++k) EXPECT_NEAR(rows(3 + k), G[k], tol_ * scale);
        }
    }
    RecordProperty("worst_relative_field_error", std::to_string(worst));
    std::printf("%s: %d/2000 exact, worst field error %.2e (host model)\n", c_->label.c_str(), exact, worst);
    EXPECT_GE(exact, 1900);
    EXPECT_LE(worst, tol_) << "field of the generated currents, by the host model, against the request";
}

TEST_P(CoilsZeroGradient, LeavesAThousandthOfTheGradientOfFieldOnlyMode) {
    auto twin = find_case(c_->field_only_twin).make();
    std::mt19937_64 rng(13);
    double worst_ratio = 0;
    for (int i = 0; i < 500; ++i) {
        const Vec3 p = random_point(rng);
        const Vec3 B = 1e-3 * random_direction(rng);
        const MapResult zg = mapping_->currents(p, B, nullptr);
        const MapResult fo = twin->currents(p, B, nullptr);
        if (zg.status != 0 || fo.status != 0) continue;
        // the 5 independent entries (DESIGN §2); measured maps are not exactly curl- and divergence-free, so
        // the other 4 entries of the Jacobian are not determined by these
        const double g_zg = host_->rows(p, zg.currents).tail<5>().norm();
        const double g_fo = host_->rows(p, fo.currents).tail<5>().norm();
        worst_ratio = std::max(worst_ratio, g_zg / g_fo);
    }
    RecordProperty("worst_gradient_ratio", std::to_string(worst_ratio));
    std::printf("%s: zero-gradient / field-only gradient, worst %.2e\n", c_->label.c_str(), worst_ratio);
    EXPECT_LT(worst_ratio, 1e-3);
}

TEST_P(Coils, RandomRequestsNeverBreakALimitAndKeepTheDirection) {
    const int count = c_->label == "mfg100" || c_->label == "dipole8_zg_f32" || c_->label == "dipole8_fo_f32" ||
                              c_->label == "dipole8_pw_f32"
                          ? 100000
                          : 20000;
    std::mt19937_64 rng(14);
    std::uniform_real_distribution<double> magnitude(0, 0.06);
    int saturated = 0, null_space = 0;
    double worst_angle = 0, worst_report = 0;
    for (int i = 0; i < count; ++i) {
        const Vec3 p = random_point(rng);
        const Vec3 B = magnitude(rng) * random_direction(rng);
        const MapResult r = mapping_->currents(p, B, nullptr);
        expect_within_limits(r.currents);
        ASSERT_TRUE(r.status == 0 || r.status == 1) << "status " << r.status;
        const Vec3 produced = host_->rows(p, r.currents).head<3>();
        worst_report = std::max(worst_report, (r.field - produced).norm() / std::max(produced.norm(), 1e-4));
        null_space += r.null_space;
        if (r.status == 1) {
            ++saturated;
            EXPECT_LT(r.scale, 1.0);
            if (produced.norm() > 1e-4) {
                const double angle = std::acos(std::clamp(produced.normalized().dot(B.normalized()), -1.0, 1.0));
                worst_angle = std::max(worst_angle, angle);
            }
        }
    }
    RecordProperty("saturated", saturated);
    RecordProperty("null_space_used", null_space);
    RecordProperty("worst_direction_error_deg", std::to_string(worst_angle / kDegree));
    std::printf("%s: %d requests, %d saturated, %d used the null space, worst direction error %.2e deg, report %.2e\n",
                c_->label.c_str(), count, saturated, null_space, worst_angle / kDegree, worst_report);
    EXPECT_GT(saturated, count / 10) << "the request range must exercise saturation";
    EXPECT_LE(worst_angle, 0.5 * kDegree);
    EXPECT_LE(worst_report, c_->grid ? 5e-3 : tol_) << "reported achieved field against the host model";
    if (c_->mode == "field") {
        EXPECT_GT(null_space, 0) << "field-only mode has a null space to use";
    }
}

TEST_P(Coils, BadInputAndLeavingTheWorkspaceRampTheCurrentsToZero) {
    const Vec3 centre = 0.5 * (ws_.lo + ws_.hi);
    const MapResult ok = mapping_->currents(centre, Vec3(0.004, 0.001, 0.002), nullptr);
    ASSERT_EQ(ok.status, 0);
    const double start = ok.currents.cwiseAbs().maxCoeff();
    ASSERT_GT(start, 0.1);
    const double nan = std::nan("");
    // 0.1 s at 100 Hz: 10 ticks from the limit to zero.
    Eigen::VectorXd prev = ok.currents;
    for (int tick = 0; tick < 12; ++tick) {
        const Vec3 p = tick % 3 == 0 ? Vec3(nan, 0, 0) : (tick % 3 == 1 ? Vec3(1.0, 0, 0) : centre);
        const Vec3 B = tick % 3 == 2 ? Vec3(nan, 0, 0) : Vec3(0.004, 0, 0);
        const MapResult r = mapping_->currents(p, B, nullptr);
        EXPECT_EQ(r.status, tick % 3 == 1 ? 2 : 3);
        expect_within_limits(r.currents);
        for (int e = 0; e < prev.size(); ++e) {
            EXPECT_LE(std::abs(r.currents(e)), std::abs(prev(e)) + 1e-12);
            EXPECT_TRUE(r.currents(e) == 0 || (r.currents(e) > 0) == (prev(e) > 0));
        }
        EXPECT_EQ(r.scale, 0.0);
        prev = r.currents;
    }
    EXPECT_EQ(prev.cwiseAbs().maxCoeff(), 0.0) << "not at zero after 0.12 s";
    EXPECT_EQ(mapping_->currents_raw(nullptr, nullptr, false), 3);
    EXPECT_EQ(mapping_->currents_raw(centre.data(), nullptr, true), 3);
}

TEST_P(Coils, RollingFieldHasConstantMagnitudeAndTurnsAboutTheRollingAxis) {
    const Vec3 p = 0.5 * (ws_.lo + ws_.hi) + Vec3(0.001, -0.0005, 0);
    const double theta = 0.7;
    const Vec3 h(std::cos(theta), std::sin(theta), 0), axis = Vec3::UnitZ().cross(h);
    RollResult prev = mapping_->roll(p, 0.5e-3, theta);
    ASSERT_LE(prev.status, 1);
    double turned = 0;
    for (int tick = 0; tick < 200; ++tick) {
        const RollResult r = mapping_->roll(p, 0.5e-3, theta);
        ASSERT_LE(r.status, 1);
        expect_within_limits(r.currents);
        const Vec3 B = host_->rows(p, r.currents).head<3>();
        EXPECT_NEAR(B.norm(), r.amplitude, 2 * tol_ * r.amplitude);
        EXPECT_LE(std::abs(B.dot(axis)), 2 * tol_ * r.amplitude) << "B must stay perpendicular to the rolling axis";
        const Vec3 Bp = host_->rows(p, prev.currents).head<3>();
        // Roll direction: the field turns about +a, and a wheel turning about +a on the floor moves along +h.
        const Vec3 w = Bp.cross(B);
        EXPECT_GT(w.dot(axis), 0);
        EXPECT_GT(w.cross(Vec3::UnitZ()).dot(h), 0);
        turned += std::atan2(w.dot(axis), Bp.dot(B));
        prev = r;
    }
    // 0.5 mm/s over η·perimeter for 2 s of ticks
    const double f = 0.5e-3 / (0.8 * 220e-6);
    EXPECT_NEAR(turned, 2 * M_PI * f * 2.0, 1e-2 * 2 * M_PI * f * 2.0);
}

TEST_P(Coils, PhaseIsContinuousUnderStepsOfSpeedAndHeading) {
    const Vec3 p = 0.5 * (ws_.lo + ws_.hi);
    double phase = mapping_->roll(p, 0.3e-3, 0.0).phase;
    const double speeds[] = {0.3e-3, 1.0e-3, 0.0, 0.7e-3, 0.1e-3};
    const double headings[] = {0.0, 1.5, -2.0, 3.0, 0.2};
    for (int step = 0; step < 5; ++step)
        for (int tick = 0; tick < 37; ++tick) {
            const RollResult r = mapping_->roll(p, speeds[step], headings[step]);
            ASSERT_LE(r.status, 1);
            EXPECT_FALSE(r.capped);
            const double expected = std::fmod(phase + 2 * M_PI * r.frequency / 100.0, 2 * M_PI);
            const double jump = std::remainder(r.phase - expected, 2 * M_PI);
            EXPECT_NEAR(jump, 0.0, mapping_->is_float() ? 1e-5 : 1e-12);
            EXPECT_NEAR(r.frequency, speeds[step] / (0.8 * 220e-6), 1e-4 * r.frequency + 1e-9);
            EXPECT_GE(r.phase, 0.0);
            EXPECT_LT(r.phase, 2 * M_PI);
            phase = r.phase;
        }
}

TEST_P(Coils, FrequencyIsCappedBelowStepOutForTheAmplitudeHeld) {
    const Vec3 p = 0.5 * (ws_.lo + ws_.hi);
    const YAML::Node rolling = YAML::LoadFile(spec_path(*c_))["coils"]["rolling"];
    const double per_tesla = rolling["step_out"]["frequency"].as<double>() / rolling["step_out"]["field"].as<double>();
    const double margin = rolling["frequency_margin"].as<double>();
    for (double v : {5e-3, -5e-3}) {
        const RollResult r = mapping_->roll(p, v, 0.3);
        ASSERT_LE(r.status, 1);
        EXPECT_TRUE(r.capped);
        EXPECT_NEAR(std::abs(r.frequency), margin * per_tesla * r.amplitude, 1e-5 * std::abs(r.frequency));
        EXPECT_EQ(r.frequency > 0, v > 0);
    }
    EXPECT_FALSE(mapping_->roll(p, 0.5e-3, 0.3).capped);
}

TEST_P(Coils, RollingAmplitudeIsTheLargestThatFitsAWholeTurn) {
    // Where the requested field cannot be held, the amplitude drops until one coil's peak over a turn meets
    // its limit; where it can, the request is held.
    std::mt19937_64 rng(15);
    int saturated = 0;
    for (int i = 0; i < 40; ++i) {
        const Vec3 p = random_point(rng);
        const double theta = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
        mapping_->init();
        double peak_ratio = 0;
        RollResult r{};
        for (int tick = 0; tick < 400; ++tick) {  // several whole turns even at a capped frequency
            r = mapping_->roll(p, 1e-3, theta);
            ASSERT_LE(r.status, 1);
            for (int e = 0; e < r.currents.size(); ++e) peak_ratio = std::max(peak_ratio, std::abs(r.currents(e)) / limits_[static_cast<std::size_t>(e)]);
        }
        ASSERT_LE(peak_ratio, 1.0);
        if (r.saturated) {
            ++saturated;
            EXPECT_GT(peak_ratio, 0.97) << "a saturated amplitude must use the limit of some coil";
        }
    }
    RecordProperty("saturated_positions", saturated);
}

// The tick/plan split: one plan followed by ticks gives exactly the currents of rolling every tick (the roll
// is a plan and a tick), the field made — by the host model, from the currents handed out — keeps the planned
// amplitude at every phase of several turns (a coil clamped at its limit would bend it), the phase continues
// across a new plan, and a failed plan makes the ticks ramp down with its status.
TEST_P(Coils, PlanAndTicksAreTheRollAndHoldTheWholeTurn) {
    std::mt19937_64 rng(21);
    auto twin = c_->make();
    for (int i = 0; i < 10; ++i) {
        const Vec3 p = random_point(rng);
        const double theta = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
        mapping_->init();
        twin->init();
        const int planned = twin->roll_plan(p, 1e-3, theta);
        if (planned > 1) continue;  // outside a keep-out or singular: covered below
        for (int tick = 0; tick < 300; ++tick) {
            const RollResult a = mapping_->roll(p, 1e-3, theta), b = twin->roll_tick();
            ASSERT_EQ(a.status, b.status);
            ASSERT_EQ(a.phase, b.phase);
            ASSERT_EQ((a.currents - b.currents).cwiseAbs().maxCoeff(), 0.0) << "tick " << tick;
            expect_within_limits(b.currents);
            const Vec3 B = host_->rows(p, b.currents).head<3>();
            EXPECT_NEAR(B.norm(), b.amplitude, 2 * tol_ * b.amplitude) << "tick " << tick;
            EXPECT_LE((b.field - B).norm(), 2 * tol_ * b.amplitude);
        }
    }
    // the phase runs on across a new plan, at the new plan's frequency
    const Vec3 centre = 0.5 * (ws_.lo + ws_.hi);
    ASSERT_LE(twin->roll_plan(centre, 0.3e-3, 0.2), 1);
    RollResult last = twin->roll_tick();
    for (int k = 0; k < 5; ++k) last = twin->roll_tick();
    ASSERT_LE(twin->roll_plan(centre + Vec3(5e-4, 0, 0), 0.8e-3, -1.0), 1);
    const RollResult next = twin->roll_tick();
    const double jump = std::remainder(next.phase - (last.phase + 2 * M_PI * next.frequency / 100.0), 2 * M_PI);
    EXPECT_NEAR(jump, 0.0, mapping_->is_float() ? 1e-5 : 1e-12);
    EXPECT_NEAR(next.frequency, 0.8e-3 / (0.8 * 220e-6), 1e-4 * next.frequency);
    // a plan outside the workspace: the ticks ramp down and say why
    const Vec3 outside = ws_.hi + Vec3(1e-3, 0, 0);
    EXPECT_EQ(twin->roll_plan(outside, 0.5e-3, 0.0), 2);
    Eigen::VectorXd prev = next.currents;
    for (int tick = 0; tick < 12; ++tick) {
        const RollResult r = twin->roll_tick();
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(r.amplitude, 0.0);
        EXPECT_LE(r.currents.cwiseAbs().maxCoeff(), prev.cwiseAbs().maxCoeff());
        prev = r.currents;
    }
    EXPECT_EQ(prev.cwiseAbs().maxCoeff(), 0.0) << "not at zero after 0.12 s";
}

std::vector<std::string> case_labels(const std::function<bool(const Case&)>& keep) {
    std::vector<std::string> out;
    for (const auto& c : all_cases())
        if (keep(c)) out.push_back(c.label);
    return out;
}

std::string label_name(const ::testing::TestParamInfo<std::string>& param) { return param.param; }

INSTANTIATE_TEST_SUITE_P(Generated, Coils, ::testing::ValuesIn(case_labels([](const Case&) { return true; })), label_name);
INSTANTIATE_TEST_SUITE_P(Generated, CoilsZeroGradient,
                         ::testing::ValuesIn(case_labels([](const Case& c) { return !c.field_only_twin.empty(); })), label_name);
// Without the MFG-100 data there is no grid case: the suite is then empty, not failing (CoilsData says why).
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CoilsGrid);
INSTANTIATE_TEST_SUITE_P(Generated, CoilsGrid, ::testing::ValuesIn(case_labels([](const Case& c) { return c.grid; })), label_name);

TEST(CoilsData, Mfg100CalibrationIsPresent) {
#if !MAGMPC_HAVE_MFG100
    MAGMPC_SKIP_WITHOUT_SHARED() << "MFG-100 calibration not found at " MAGMPC_MFG100_DIR " (set MAGMPC_SHARED_DIR): grid tests skipped";
#else
    EXPECT_EQ(case_labels([](const Case& c) { return c.grid; }).size(), 3u) << "the grid cases are built with the data";
#endif
}

}  // namespace
}  // namespace magmpc::field_model
