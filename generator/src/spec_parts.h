// The pieces of the MPC spec parser shared by the unicycle (spec.cpp) and the linear models
// (spec_linear.cpp). Internal to the generator.
#pragma once

#include <magmpc/yaml.h>

#include "spec.h"

namespace magmpc::gen::detail {

using yaml::Reader;

/// `horizon` (1..500) and `sample_time` (> 0).
void parse_horizon(const Reader& r, const YAML::Node& root, MpcSpec& s);

/// A weight matrix: a list of n numbers (the diagonal) or n lists of n numbers; symmetric, PSD (PD unless
/// allow_zero).
Matrix parse_weight(const Reader& r, const YAML::Node& node, const std::string& path, int n, bool allow_zero);

/// Optional `soft: {weight: w}` of a constraint group; 0 when absent.
double parse_soft(const Reader& r, const YAML::Node& group, const std::string& path);

/// `constraints.terminal` (none | box with nx half-widths | ellipsoid x̃ᵀ P x̃ ≤ alpha); s.P must be set.
void parse_terminal(const Reader& r, const YAML::Node& constraints, int nx, MpcSpec& s);

/// `solver`, into s.solver; float32 refuses tolerances it cannot meet.
/// The `solver:` block of `root` (absent: every default) into s. The method defaults to ipm_riccati (the better
/// worst case), admm_riccati for a terminal ellipsoid (which only ADMM handles).
void parse_solver(const Reader& r, const YAML::Node& root, Precision precision, TerminalKind terminal, SolverSettings& s);

/// Refuses a solver method the rest of the spec cannot use (an interior point with a terminal ellipsoid).
void check_method(const Reader& r, const YAML::Node& root, const MpcSpec& s);

/// Everything of an `ltv` or `lti` spec after name and precision.
void parse_linear(const Reader& r, const YAML::Node& root, bool time_varying, Precision precision, MpcSpec& s);

/// P from the discrete algebraic Riccati equation of (A, B, Q, R); throws std::runtime_error with the reason
/// when it has no stabilising solution.
Matrix solve_dare(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R);
/// The same with a cross weight x_kᵀ S u_k (R positive definite).
Matrix solve_dare_cross(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R, const Matrix& S);

}  // namespace magmpc::gen::detail
