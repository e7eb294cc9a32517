// The generated settings and info structs, field by field: what the header declares, the template fills and the
// layout measures, in the struct's order.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "spec.h"

namespace magmpc::gen {

/// A field of the generated settings or info struct.
struct ApiField {
    bool real;
    std::string name;
    std::string doc;
    std::string value;  ///< settings: the default, as a C literal
};

/// The settings of the spec's method, with the spec's values as their defaults.
std::vector<ApiField> settings_fields(const MpcSpec& s, Precision p);

/// The info a solve reports.
std::vector<ApiField> info_fields(const MpcSpec& s, const std::string& prefix, const std::string& residual_units);

/// The size of the struct of these fields, with reals of r bytes.
std::size_t struct_bytes(const std::vector<ApiField>& fields, std::size_t r);

/// The units the info's primal residual is in.
std::string residual_units(const MpcSpec& s);

}  // namespace magmpc::gen
