// The runtime's float sine and cosine (magmpc/trig.h): against double-precision libm over the angles a solver
// meets and beyond, the quadrant boundaries, and non-finite input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

extern "C" {
#include "magmpc/trig.h"
}

namespace {

TEST(Trig, SineAndCosineWithinAFewUlpsOfLibmDouble) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> angle(-100.0f, 100.0f);
    double worst_s = 0, worst_c = 0;
    for (int i = 0; i < 2000000; ++i) {
        const float x = i < 1000 ? static_cast<float>(i - 500) * 0.78539816f : angle(rng);  // ± k π/4 too
        float s, c;
        magmpc_sincosf(x, &s, &c);
        worst_s = std::max(worst_s, std::abs(static_cast<double>(s) - std::sin(static_cast<double>(x))));
        worst_c = std::max(worst_c, std::abs(static_cast<double>(c) - std::cos(static_cast<double>(x))));
    }
    // measured 9.1e-8 and 9.2e-8 (an ulp of 1 is 1.2e-7)
    EXPECT_LE(worst_s, 1.5e-7);
    EXPECT_LE(worst_c, 1.5e-7);
    std::printf("worst |sin - libm| %.3g, |cos - libm| %.3g\n", worst_s, worst_c);
}

TEST(Trig, LargeAndNonFiniteArguments) {
    for (float x : {8192.0f, -8192.0f, 1e5f, -3.7e6f, 1e30f}) {
        float s, c;
        magmpc_sincosf(x, &s, &c);
        EXPECT_TRUE(std::isfinite(s) && std::isfinite(c)) << x;
        EXPECT_NEAR(static_cast<double>(s) * s + static_cast<double>(c) * c, 1.0, 1e-6) << x;
    }
    for (float x : {std::nanf(""), INFINITY, -INFINITY}) {
        EXPECT_TRUE(std::isnan(magmpc_sinf(x)));
        EXPECT_TRUE(std::isnan(magmpc_cosf(x)));
    }
    EXPECT_EQ(magmpc_sinf(0.0f), 0.0f);
    EXPECT_EQ(magmpc_cosf(0.0f), 1.0f);
}

}  // namespace
