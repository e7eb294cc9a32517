#include "m4f_cost.h"

#include <algorithm>

namespace magmpc::gen {

namespace {
// Per stage and iteration: a fixed part (the Riccati factorisation and solves of nx = 3, nu = 2) and a part
// per constraint row (its linearisation, two step passes, the corrector's terms, the update). Fitted as an
// upper line through the per-iteration measurements of the E and H problems (5 and 8 rows per stage) and of
// rodbot_mpc (6) at N = 4 and 50, iterations 3 to 5 (the performance tests check it stays within 15 % above
// them).
constexpr long kStage = 3780;
constexpr long kRow = 740;
// Setting the data and starting, per stage (the linearisation about the reference: sines and cosines).
constexpr long kSetupStage = 2500;
// A polish step (augmented-Lagrangian gradient, reduced gradient, Riccati solve, multiplier update, and a
// refactorisation when a row is stiff) costs at most this fraction of an iteration; a polish takes at most
// rounds (3) × steps (10) of them plus a final phase of 10 (runtime/include/magmpc/ipm/polish.h).
constexpr double kPolishStep = 0.6;
constexpr int kPolishSteps = 3 * 10 + 10;
}  // namespace

int M4fCost::cap_within(long instructions) const {
    const long left = instructions - setup - 2 * polish;
    return left <= 0 ? 0 : static_cast<int>(std::min<long>(left / per_iteration, 1000000));
}

std::optional<M4fCost> m4f_cost(bool unicycle3, bool ipm, bool float32, int N, int rows_per_stage) {
    if (!unicycle3 || !ipm || !float32) return std::nullopt;
    M4fCost c;
    c.per_iteration = N * (kStage + kRow * rows_per_stage);
    c.setup = N * kSetupStage;
    c.polish = static_cast<long>(kPolishStep * kPolishSteps * static_cast<double>(c.per_iteration));
    return c;
}

}  // namespace magmpc::gen
