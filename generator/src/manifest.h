// The manifest <name>.json of a generated solver: what it was made from, its sizes, its memory and its cost
// (the M4F cost model of m4f_cost.h, or why there is none).
#pragma once

#include <nlohmann/json.hpp>

#include "layout.h"
#include "spec.h"

namespace magmpc::gen {

nlohmann::ordered_json mpc_manifest(const Spec& spec, const Layout& layout);

}  // namespace magmpc::gen
