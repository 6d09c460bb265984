// The IR as JSON, written beside the emitted solver: dimensions, names, weights,
// Jacobian structure and QP layout, for tools and for reviewing what was generated.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "ir/problem_ir.h"

namespace mpcgen {

nlohmann::ordered_json ir_to_json(const ProblemIR& ir);
std::string ir_hash(const nlohmann::ordered_json& ir_json);  // "fnv1a64:<16 hex digits>"

}  // namespace mpcgen
