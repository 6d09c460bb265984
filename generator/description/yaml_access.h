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
// `what` is its dotted path for messages ("model", "constraints.tube"); "" is the top level.
// Empty values ("key:" and nothing after it) are errors too: no key of the format takes one.
class Mapping {
 public:
  Mapping(const std::string& file, const YAML::Node& node, const std::string& what,
          std::vector<std::string> allowed);

  bool has(const std::string& key) const;
  YAML::Node get(const std::string& key) const;       // empty node if absent
  YAML::Node require(const std::string& key) const;   // error naming the key if absent
  SourceLocation where() const { return location_of(file_, node_); }
  SourceLocation key_location(const std::string& key) const;  // where() if absent
  const YAML::Node& node() const { return node_; }

 private:
  std::string file_;
  YAML::Node node_;
  std::string what_;
};

// A mapping with free-form keys (names of states, inputs, ...), duplicates and empty values
// rejected.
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
// The same, but a unit, if written, must convert to `si_unit` ("s"); `expected` completes
// the message "expected 'what' ..." (e.g. "in seconds").
double quantity(const std::string& file, const YAML::Node& node, const std::string& what,
                const std::string& si_unit, const std::string& expected);
long integer(const std::string& file, const YAML::Node& node, const std::string& what);
bool boolean(const std::string& file, const YAML::Node& node, const std::string& what);
std::vector<YAML::Node> sequence(const std::string& file, const YAML::Node& node,
                                 const std::string& what);

// "did you mean 'x'?" for a misspelt key, or "" when nothing is close.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);
std::string join(const std::vector<std::string>& words, const std::string& separator = ", ");

}  // namespace mpcgen::yaml_access
