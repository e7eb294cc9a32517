// NAME_crosscheck: the generated solver NAME against the reference solver (compiled once per solver; the
// harness is magmpc_crosscheck_core's). See unicycle_harness.cpp and linear_harness.cpp for the options.
#include "generated_binding.h"

#include <type_traits>

namespace {

template <class Solver>
int run(int argc, char** argv) {
    Solver solver;
    if constexpr (std::is_base_of_v<magmpc::crosscheck::UnicycleSolver, Solver>)
        return magmpc::crosscheck::unicycle_harness_main(argc, argv, magmpc::crosscheck::generated_traits(), solver);
    else
        return magmpc::crosscheck::linear_harness_main(argc, argv, magmpc::crosscheck::generated_traits(), solver);
}

}  // namespace

int main(int argc, char** argv) { return run<magmpc::crosscheck::GeneratedSolver>(argc, argv); }
