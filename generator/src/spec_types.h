// Types shared by the spec parsers: the positioned error, precision, plain matrices and intervals.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace magmpc::gen {

/// A spec error with its position (1-based line and column): "FILE:LINE:COL: error: MESSAGE".
class SpecError : public std::runtime_error {
public:
    SpecError(const std::string& file, int line, int column, const std::string& message)
        : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + message) {}
};

enum class Precision { kFloat32, kFloat64 };

using Matrix = std::vector<std::vector<double>>;  // row-major, square for weights

struct Interval {
    double lo;
    double hi;
};

}  // namespace magmpc::gen
