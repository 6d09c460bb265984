// Small typed accessors over yaml-cpp nodes that turn every shape mismatch into a
// DescriptionError at the node's line and column.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "diagnostics.h"

namespace mpcgen::yaml_access {

SourceLocation location_of(const std::string& file, const YAML::Node& node);
// Location of the first character of a scalar's text (skips an opening quote).
SourceLocation text_location_of(const std::string& file, const YAML::Node& node);

// A mapping whose keys are checked against `allowed` (unknown and duplicate keys are errors).
class Mapping {
 public:
  Mapping(const std::string& file, const YAML::Node& node, const std::string& what,
          std::vector<std::string> allowed);

  bool has(const std::string& key) const;
  YAML::Node get(const std::string& key) const;       // empty node if absent
  YAML::Node require(const std::string& key) const;   // error naming the key if absent
  SourceLocation where() const { return location_of(file_, node_); }
  const YAML::Node& node() const { return node_; }

 private:
  std::string file_;
  YAML::Node node_;
  std::string what_;
};

// A mapping with free-form keys (names of states, inputs, ...), duplicates rejected.
struct KeyValue {
  std::string key;
  SourceLocation key_where;
  YAML::Node value;
};
std::vector<KeyValue> entries(const std::string& file, const YAML::Node& node, const std::string& what);

std::string scalar(const std::string& file, const YAML::Node& node, const std::string& what);
double number(const std::string& file, const YAML::Node& node, const std::string& what);
// A number with an optional unit ("50 deg", "40 deg/s"), converted to SI.
double quantity(const std::string& file, const YAML::Node& node, const std::string& what);
long integer(const std::string& file, const YAML::Node& node, const std::string& what);
bool boolean(const std::string& file, const YAML::Node& node, const std::string& what);
std::vector<YAML::Node> sequence(const std::string& file, const YAML::Node& node,
                                 const std::string& what);

// "did you mean 'x'?" for a misspelt key, or "" when nothing is close.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);
std::string join(const std::vector<std::string>& words, const std::string& separator = ", ");

}  // namespace mpcgen::yaml_access
