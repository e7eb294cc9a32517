// Names of the generated solvers' solve outcomes (MAGMPC_STATUS_*), as both cross-check harnesses print them.
#pragma once

#include "magmpc/mpc_layout.h"

namespace magmpc::crosscheck {

inline const char* generated_status_name(int status) {
    switch (status) {
        case MAGMPC_STATUS_SOLVED: return "solved";
        case MAGMPC_STATUS_MAX_ITERATIONS: return "max_iterations";
        case MAGMPC_STATUS_PRIMAL_INFEASIBLE: return "primal_infeasible";
        case MAGMPC_STATUS_BAD_INPUT: return "bad_input";
        case MAGMPC_STATUS_NUMERICAL_ERROR: return "numerical_error";
        default: return "not_solved";
    }
}

}  // namespace magmpc::crosscheck
