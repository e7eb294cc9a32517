// The generated solver's memory, as the compiler will lay it out (the runtime's field tables evaluated by
// c_layout.h; every generated .c asserts these sizes against sizeof), and an estimate of its arithmetic.
#pragma once

#include <cstddef>

#include "spec.h"

namespace magmpc::gen {

/// The sizes of one generated solver.
struct Layout {
    int N, NX, NU, NCU, NCX;  ///< NX is the QP's state (the model's plus the input in force with rate terms)
    std::size_t workspace_bytes;
    std::size_t constant_bytes;  ///< costs + model data + default settings (flash)
};

Layout layout_of(const Spec& spec);

/// Refuses (SpecError at the budget's line) an MPC spec whose workspace exceeds its `solver.max_workspace_bytes`.
void check_budgets(const Spec& spec);

/// Floating-point operations of one solve's parts (an estimate from the sizes, not a measurement: the M4F
/// instructions are m4f_cost.h's).
struct CostEstimate {
    long flops_per_iteration;  ///< multiply-adds × 2 of one iteration, termination check excluded
    long flops_per_check;      ///< the same for one termination check
};

CostEstimate cost_estimate_of(const Layout& l);

}  // namespace magmpc::gen
