// Helpers shared by the emitters: C literals of the spec's precision, names, template rendering.
#pragma once

#include <kainjow/mustache.hpp>

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "spec_types.h"

namespace magmpc::gen {

/// A C literal of the precision: the value rounded to float and written with 9 significant digits
/// (float32), or 17 (float64), so that the literal reads back as exactly that value.
std::string c_literal(double value, Precision p);

/// Comma-separated C literals.
std::string literals(const std::vector<double>& values, Precision p);

std::string upper(std::string s);

/// FNV-1a 64-bit hash of the text, as 16 hex digits (the spec's hash in every generated file).
std::string fnv1a64(const std::string& text);

/// Renders an embedded template; the output is C, so nothing is escaped.
std::string render(const std::string& template_name, const kainjow::mustache::data& context);

}  // namespace magmpc::gen
