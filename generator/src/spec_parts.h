// The pieces of the MPC spec parser shared by the unicycle (spec.cpp) and the linear models
// (spec_linear.cpp). Internal to the generator.
#pragma once

#include "spec.h"
#include "yaml_reader.h"

namespace magmpc::gen::detail {

/// `horizon` (1..500) and `sample_time` (> 0), into s.
void parse_horizon(const Reader& r, const YAML::Node& root, Spec& s);

/// `constraints.terminal` (none | box with nx half-widths | ellipsoid x̃ᵀ P x̃ ≤ alpha), into s.
void parse_terminal(const Reader& r, const YAML::Node& constraints, int nx, Spec& s);

/// `solver`, into s (s.precision must be set).
void parse_solver(const Reader& r, const YAML::Node& solver, Spec& s);

/// Everything of an `ltv` or `lti` spec after name and precision.
void parse_linear(const Reader& r, const YAML::Node& root, ModelType model, Spec& s);

/// P from the discrete algebraic Riccati equation of (A, B, Q, R); throws std::runtime_error with the reason
/// when it has no stabilising solution.
Matrix solve_dare(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R);

}  // namespace magmpc::gen::detail
