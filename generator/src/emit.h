// From a validated spec to the generated files: <name>.h, <name>.c and the manifest <name>.json.
#pragma once

#include <map>
#include <string>

#include "spec.h"

namespace magmpc::gen {

/// The generator's version, written into every generated file.
inline constexpr const char* kVersion = "0.1.0";

/// Generated files by name, in memory (nothing is written until every file rendered).
using GeneratedFiles = std::map<std::string, std::string>;

/// The files of a spec: the MPC solver, or the coil mapping of a coil spec.
GeneratedFiles generate(const Spec& spec);

/// The coil mapping of a coil spec (spec.kind == SpecKind::kCoils).
GeneratedFiles generate_coils(const Spec& spec);

/// Writes the files into `dir` (created if needed), each through a temporary file and a rename, so that a
/// failure leaves no half-written file. Throws std::runtime_error.
void write_files(const GeneratedFiles& files, const std::string& dir);

}  // namespace magmpc::gen
