// The Cortex-M4F cost of a generated solver: instructions (QEMU -icount, float32, -O2) of one interior-point
// iteration and of a whole solve at its iteration cap, from a model fitted to measurements (BENCHMARKS.md,
// "Cost model"). It covers what was measured: the unicycle model (nx = 3, nu = 2, so without input-rate terms)
// with ipm_riccati in float32;
// elsewhere it says so instead of guessing.
#pragma once

#include <optional>
#include <string>

namespace magmpc::gen {

struct M4fCost {
    long per_iteration;  ///< one iteration: factorisation, three Riccati solves, the rows' passes
    long setup;          ///< data update from the reference and obstacles, start, command
    long polish;         ///< one polish at its own caps (rounds × steps, a refactorisation each), an upper bound
    /// setup + cap · per_iteration + two polishes (the early try and the one at the end).
    long at_cap(int max_iterations) const { return setup + max_iterations * per_iteration + 2 * polish; }
    /// The largest cap whose at_cap() fits `instructions` (0 when none does).
    int cap_within(long instructions) const;
};

/// The model for N stages of NC = input + state rows each; nullopt outside what it was fitted to
/// (`unicycle3`: the unicycle with nx = 3).
std::optional<M4fCost> m4f_cost(bool unicycle3, bool ipm, bool float32, int N, int rows_per_stage);

}  // namespace magmpc::gen
