// A linear solver's instances on its Cortex-M4F build under QEMU (tests/target/linear_target_crosscheck.c):
// the records written, the program run (qemu_run.h), the results read back. Shared by the linear cross-check
// harness and sequence L's driver.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "linear_qp_model.h"

namespace magmpc::crosscheck {

/// What the generated solver gave for one instance, on the host or on the target.
struct GeneratedResult {
    int rc = 0;  // the first failing set_* / solve code (0: all accepted)
    int status = -1, iterations = 0, polished = 0;
    std::vector<double> input;  // get_input
    Eigen::VectorXd U;          // get_trajectory's inputs, stage after stage
    std::string detail;
    std::uint32_t instructions = 0;  // target only: set_* + solve + get_input
};

/// One instance of a run on the target, in order; `cold` starts a new sequence (init first).
struct TargetStep {
    const LinearInstance* instance;
    bool cold;
};

/// A bound as the generated API takes it: ±NO_BOUND (1e30) for none.
double target_bound_value(double v);

/// Every step on the solver's M4F program `elf` (sizes N, NX, NU), its references and affine terms included
/// (used when the solver has them); empty when the run failed. `tag` names QEMU's temporary directory.
std::vector<GeneratedResult> run_linear_on_target(const std::string& elf, const std::string& tag, int N, int NX, int NU,
                                                  const std::vector<TargetStep>& steps);

}  // namespace magmpc::crosscheck
