// The YAML files mpcsim reads (sweep specs, tuning specs, weights files): loading and parsing
// with every error thrown as a SpecError at file:line:column.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "mpcgen/sim/sweep/sweep_spec.h"

namespace mpcgen::sim::sweep {

// The text of `file`; "cannot read the <what>" at 1:1 when it cannot be opened.
std::string read_spec_text(const std::string& file, const std::string& what);

// `text` as one YAML document; a syntax error at its place in `file`.
YAML::Node parse_spec_yaml(const std::string& text, const std::string& file);

// A SpecError at `node`'s place in `file`.
[[noreturn]] void fail_at_node(const std::string& file, const YAML::Node& node, const std::string& what);

// "a, b or c".
std::string joined_words(const std::vector<std::string>& words);

}  // namespace mpcgen::sim::sweep
