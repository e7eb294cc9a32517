// The generated solver as the harness sees it: its traits and its API in doubles, behind an interface, so
// that the harness itself (unicycle_harness.cpp, linear_harness.cpp) is compiled once for every solver and
// only a small binding (generated_binding.h) is compiled per generated header.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "host_qp_model.h"
#include "linear_qp_model.h"

namespace magmpc::crosscheck {

/// What the generated header says of its solver.
struct SolverTraits {
    std::string name;    ///< the C prefix
    std::string header;  ///< "NAME.h"
    std::string spec;    ///< the spec it was generated from
    int model = 0;       ///< MAGMPC_MODEL_*
    int method = 0;      ///< MAGMPC_METHOD_*
    bool float32 = true;
    int N = 0, NX = 0, NU = 0, max_obstacles = 0;
};

/// The common part of a solve's info.
struct SolveInfo {
    int status = -1;
    int iterations = 0;
    double primal_residual = 0, dual_residual = 0, objective = 0;
};

/// A unicycle solver: set_reference, set_obstacles and solve from the instance's state, then the horizon's
/// absolute inputs (get_trajectory, 2N) and the command (get_command).
class UnicycleSolver {
public:
    virtual ~UnicycleSolver() = default;
    virtual void init() = 0;
    /// Returns the first failing call's code (0: all ran).
    virtual int solve(const Instance& in, SolveInfo& info, std::vector<double>& U, std::array<double, 2>& command) = 0;
};

/// A linear-model solver: set_dynamics (ltv), set_bounds (when the instance has them), solve, then the
/// horizon's inputs (get_trajectory, N·NU) and the input to apply (get_input).
class LinearSolver {
public:
    virtual ~LinearSolver() = default;
    virtual void init() = 0;
    virtual int solve(const LinearInstance& in, SolveInfo& info, Eigen::VectorXd& U, std::vector<double>& input) = 0;
};

/// The harness programs (NAME_crosscheck's main for each model).
int unicycle_harness_main(int argc, char** argv, const SolverTraits& traits, UnicycleSolver& solver);
int linear_harness_main(int argc, char** argv, const SolverTraits& traits, LinearSolver& solver);

}  // namespace magmpc::crosscheck
