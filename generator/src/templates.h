// The mustache templates of templates/, embedded into the generator at build time.
#pragma once

#include <string>

namespace magmpc::gen {

/// Template text by file name (e.g. "unicycle_solver.h.mustache"); throws std::out_of_range if unknown.
const std::string& template_text(const std::string& name);

}  // namespace magmpc::gen
