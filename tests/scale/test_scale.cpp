// Scale invariance of the default solver: the bead of bead.yaml.in in m, mm, µm and nm, float32 and float64,
// each in a closed loop of 60 steps from 15 mm, -10 mm (a start that saturates the force and the x speed
// bound): every solve `solved`, and the commands, divided by the length unit, those of the float64 mm solver
// (1e-4 of the force bound in float32, 1e-6 in float64; the same iterations in float64). And a bound that is finite but never active (1e20 of
// the length unit) changes nothing against none at all.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "bead_free_f32.h"
#include "bead_free_f64.h"
#include "bead_m_f32.h"
#include "bead_m_f64.h"
#include "bead_mm_f32.h"
#include "bead_mm_f64.h"
#include "bead_nm_f32.h"
#include "bead_nm_f64.h"
#include "bead_um_f32.h"
#include "bead_um_f64.h"

namespace {

struct Loop {
    std::vector<std::array<double, 2>> u;  // the commands, in mm-units
    std::vector<int> status, iterations;
};

// The closed loop on the exact model, in the spec's units (lengths × scale), its commands back in mm.
template <class D>
Loop closed_loop(double scale) {
    static typename D::workspace ws;
    EXPECT_EQ(D::init(&ws, nullptr), 0);
    const double A[4][4] = {{1, 0.1, 0, 0}, {0, 0.9, 0, 0}, {0, 0, 1, 0.1}, {0, 0, 0, 0.9}};
    const double B[4][2] = {{0.005, 0}, {0.1, 0}, {0, 0.005}, {0, 0.1}};
    double x[4] = {15 * scale, 0, -10 * scale, 0};
    Loop loop;
    for (int k = 0; k < 60; ++k) {
        typename D::real xr[4], u[2];
        typename D::info info;
        for (int i = 0; i < 4; ++i) xr[i] = static_cast<typename D::real>(x[i]);
        EXPECT_EQ(D::solve(&ws, xr, &info), 0);
        EXPECT_EQ(D::get_input(&ws, u), 0);
        loop.status.push_back(info.status);
        loop.iterations.push_back(info.iterations);
        loop.u.push_back({static_cast<double>(u[0]) / scale, static_cast<double>(u[1]) / scale});
        double next[4];
        for (int i = 0; i < 4; ++i) {
            next[i] = 0;
            for (int j = 0; j < 4; ++j) next[i] += A[i][j] * x[j];
            for (int j = 0; j < 2; ++j) next[i] += B[i][j] * static_cast<double>(u[j]);
        }
        for (int i = 0; i < 4; ++i) x[i] = next[i];
    }
    return loop;
}

void expect_same(const Loop& loop, const Loop& reference, double tol, const char* what) {
    ASSERT_EQ(loop.u.size(), reference.u.size());
    double worst = 0;
    for (std::size_t k = 0; k < loop.u.size(); ++k) {
        EXPECT_EQ(loop.status[k], MAGMPC_STATUS_SOLVED) << what << " step " << k;
        for (int i = 0; i < 2; ++i) worst = std::max(worst, std::abs(loop.u[k][i] - reference.u[k][i]));
    }
    EXPECT_LE(worst, tol) << what << ": largest command difference (mm units) " << worst;
}

TEST(Scale, TheReferenceLoopSaturatesAndConverges) {
    const Loop ref = closed_loop<bead_mm_f64_descriptor>(1.0);
    EXPECT_NEAR(ref.u[0][0], -1.0, 1e-9);  // the force bound is active at the start
    EXPECT_NEAR(ref.u[0][1], 1.0, 1e-9);
    bool released = false;  // and released where the speed bound takes over
    for (const auto& u : ref.u) released = released || std::abs(u[0]) < 0.999 || std::abs(u[1]) < 0.999;
    EXPECT_TRUE(released);
}

TEST(Scale, Float64GivesTheSameSolutionInEveryUnit) {
    const Loop ref = closed_loop<bead_mm_f64_descriptor>(1.0);
    expect_same(closed_loop<bead_m_f64_descriptor>(1e-3), ref, 1e-6, "m, float64");
    expect_same(closed_loop<bead_mm_f64_descriptor>(1.0), ref, 0.0, "mm, float64");
    expect_same(closed_loop<bead_um_f64_descriptor>(1e3), ref, 1e-6, "um, float64");
    expect_same(closed_loop<bead_nm_f64_descriptor>(1e6), ref, 1e-6, "nm, float64");
}

TEST(Scale, Float32GivesTheSameSolutionInEveryUnit) {
    const Loop ref = closed_loop<bead_mm_f64_descriptor>(1.0);
    expect_same(closed_loop<bead_m_f32_descriptor>(1e-3), ref, 1e-4, "m, float32");
    expect_same(closed_loop<bead_mm_f32_descriptor>(1.0), ref, 1e-4, "mm, float32");
    expect_same(closed_loop<bead_um_f32_descriptor>(1e3), ref, 1e-4, "um, float32");
    expect_same(closed_loop<bead_nm_f32_descriptor>(1e6), ref, 1e-4, "nm, float32");
}

TEST(Scale, TheIterationDoesNotSeeTheUnits) {
    // The scales follow the data, so the iterates are the same up to rounding: the iteration counts too.
    const Loop mm = closed_loop<bead_mm_f64_descriptor>(1.0);
    const Loop nm = closed_loop<bead_nm_f64_descriptor>(1e6);
    const Loop m = closed_loop<bead_m_f64_descriptor>(1e-3);
    EXPECT_EQ(nm.iterations, mm.iterations);
    EXPECT_EQ(m.iterations, mm.iterations);
}

TEST(Scale, AFiniteBoundThatIsNeverActiveChangesNothing) {
    expect_same(closed_loop<bead_mm_f64_descriptor>(1.0), closed_loop<bead_free_f64_descriptor>(1.0), 1e-6, "1e20 bound, float64");
    expect_same(closed_loop<bead_mm_f32_descriptor>(1.0), closed_loop<bead_free_f64_descriptor>(1.0), 1e-4, "1e20 bound, float32");
    expect_same(closed_loop<bead_free_f32_descriptor>(1.0), closed_loop<bead_free_f64_descriptor>(1.0), 1e-4, "no bound, float32");
}

}  // namespace
