// Types shared by the spec parsers: the positioned error, precision, plain matrices and intervals.
#pragma once

#include <magmpc/yaml.h>

#include <limits>
#include <string>
#include <vector>

namespace magmpc::gen {

/// A spec error with its position: "FILE:LINE:COL: error: MESSAGE".
using SpecError = yaml::Error;

enum class Precision { kFloat32, kFloat64 };

using Matrix = std::vector<std::vector<double>>;  // row-major, square for weights

using Interval = yaml::Interval;

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace magmpc::gen
