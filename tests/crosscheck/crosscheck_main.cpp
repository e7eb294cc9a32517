// NAME_crosscheck: the generated solver NAME against the reference solver (compiled once per solver; the
// harness is magmpc_crosscheck_core's). See unicycle_harness.cpp and linear_harness.cpp for the options.
#include "generated_binding.h"

int main(int argc, char** argv) {
    magmpc::crosscheck::GeneratedSolver solver;
#if CCU(_MODEL) == MAGMPC_MODEL_UNICYCLE
    return magmpc::crosscheck::unicycle_harness_main(argc, argv, magmpc::crosscheck::generated_traits(), solver);
#else
    return magmpc::crosscheck::linear_harness_main(argc, argv, magmpc::crosscheck::generated_traits(), solver);
#endif
}
