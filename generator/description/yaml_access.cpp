#include "description/yaml_access.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "symbolic/units.h"

namespace mpcgen::yaml_access {

SourceLocation location_of(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return {file, 0, 0};
  return {file, mark.line + 1, mark.column + 1};
}

SourceLocation text_location_of(const std::string& file, const YAML::Node& node) {
  SourceLocation where = location_of(file, node);
  // yaml-cpp tags quoted scalars "!" and plain ones "?": a quoted text starts one column later.
  if (node.IsScalar() && node.Tag() == "!") where.column += 1;
  return where;
}

static const char* kind_name(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    default: return "an undefined node";
  }
}

// How messages name a mapping: its dotted path, or the top level for "".
static std::string subject(const std::string& what) {
  return what.empty() ? "the description" : "'" + what + "'";
}
static std::string inside(const std::string& what) {
  return what.empty() ? "at the top level of the description" : "in '" + what + "'";
}

Mapping::Mapping(const std::string& file, const YAML::Node& node, const std::string& what,
                 std::vector<std::string> allowed)
    : file_(file), node_(node), what_(what) {
  if (!node.IsMap()) {
    throw DescriptionError(location_of(file, node),
                           "expected " + subject(what) + " to be a mapping of keys, got " + kind_name(node));
  }
  std::set<std::string> seen;
  for (const auto& item : node) {
    const std::string key = item.first.IsScalar() ? item.first.Scalar() : std::string();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string message = "unknown key '" + key + "' " + inside(what);
      const std::string hint = closest_match(key, allowed);
      message += hint.empty() ? "" : " (did you mean '" + hint + "'?)";
      message += "; expected one of: " + join(allowed);
      throw DescriptionError(location_of(file, item.first), message);
    }
    if (!seen.insert(key).second) {
      throw DescriptionError(location_of(file, item.first),
                             "duplicate key '" + key + "' " + inside(what));
    }
    // No key takes an empty value; report it at the key (a null value's own mark is the
    // next token, often on the next line).
    if (item.second.IsNull()) {
      throw DescriptionError(location_of(file, item.first),
                             "expected a value for '" + (what.empty() ? key : what + "." + key) + "'");
    }
  }
}

SourceLocation Mapping::key_location(const std::string& key) const {
  for (const auto& item : node_) {
    if (item.first.IsScalar() && item.first.Scalar() == key) return location_of(file_, item.first);
  }
  return where();
}

bool Mapping::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node Mapping::get(const std::string& key) const {
  const YAML::Node value = node_[key];
  return value ? value : YAML::Node();
}

YAML::Node Mapping::require(const std::string& key) const {
  const YAML::Node value = node_[key];
  if (!value) {
    throw DescriptionError(where(), subject(what_) + " needs the key '" + key + "'");
  }
  return value;
}

std::vector<KeyValue> entries(const std::string& file, const YAML::Node& node,
                              const std::string& what) {
  if (!node.IsMap()) {
    throw DescriptionError(location_of(file, node),
                           "expected '" + what + "' to be a mapping of names, got " + kind_name(node));
  }
  std::vector<KeyValue> out;
  std::set<std::string> seen;
  for (const auto& item : node) {
    if (!item.first.IsScalar()) {
      throw DescriptionError(location_of(file, item.first), "expected a name as key in '" + what + "'");
    }
    const std::string key = item.first.Scalar();
    if (!seen.insert(key).second) {
      throw DescriptionError(location_of(file, item.first),
                             "duplicate name '" + key + "' in '" + what + "'");
    }
    if (item.second.IsNull()) {
      throw DescriptionError(location_of(file, item.first), "expected a value for '" + what + "." + key + "'");
    }
    out.push_back({key, location_of(file, item.first), item.second});
  }
  return out;
}

std::string scalar(const std::string& file, const YAML::Node& node, const std::string& what) {
  if (!node.IsScalar()) {
    throw DescriptionError(location_of(file, node),
                           "expected '" + what + "' to be a single value, got " + kind_name(node));
  }
  return node.Scalar();
}

double number(const std::string& file, const YAML::Node& node, const std::string& what) {
  const std::string text = scalar(file, node, what);
  double value = 0;
  if (!YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
    throw DescriptionError(text_location_of(file, node),
                           "expected '" + what + "' to be a finite number, got '" + text + "'");
  }
  return value;
}

double quantity(const std::string& file, const YAML::Node& node, const std::string& what) {
  const std::string text = scalar(file, node, what);
  const symbolic::UnitResult parsed = symbolic::parse_quantity(text);
  if (!parsed.ok()) {
    throw DescriptionError(text_location_of(file, node).shifted(static_cast<int>(parsed.error->offset)),
                           "in '" + what + "': " + parsed.error->message);
  }
  return parsed.value;
}

double quantity(const std::string& file, const YAML::Node& node, const std::string& what,
                const std::string& si_unit, const std::string& expected) {
  const double value = quantity(file, node, what);
  const symbolic::UnitResult parsed = symbolic::parse_quantity(node.Scalar());
  if (!parsed.si_unit.empty() && parsed.si_unit != si_unit) {
    throw DescriptionError(text_location_of(file, node),
                           "expected '" + what + "' " + expected + ", got '" + node.Scalar() + "'");
  }
  return value;
}

long integer(const std::string& file, const YAML::Node& node, const std::string& what) {
  const std::string text = scalar(file, node, what);
  // Decimal digits only: yaml-cpp would read "010" as octal 8 and "0x10" as 16.
  const std::size_t sign = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
  const bool decimal = text.size() > sign &&
                       std::all_of(text.begin() + static_cast<long>(sign), text.end(),
                                   [](char c) { return c >= '0' && c <= '9'; });
  long value = 0;
  bool ok = decimal;
  if (ok) {
    try {
      value = std::stol(text, nullptr, 10);
    } catch (const std::exception&) {
      ok = false;  // out of range
    }
  }
  if (!ok) {
    throw DescriptionError(text_location_of(file, node),
                           "expected '" + what + "' to be a whole number, got '" + text + "'");
  }
  return value;
}

bool boolean(const std::string& file, const YAML::Node& node, const std::string& what) {
  const std::string text = scalar(file, node, what);
  bool value = false;
  if (!YAML::convert<bool>::decode(node, value)) {
    throw DescriptionError(text_location_of(file, node),
                           "expected '" + what + "' to be true or false, got '" + text + "'");
  }
  return value;
}

std::vector<YAML::Node> sequence(const std::string& file, const YAML::Node& node,
                                 const std::string& what) {
  if (!node.IsSequence()) {
    throw DescriptionError(location_of(file, node),
                           "expected '" + what + "' to be a list, got " + kind_name(node));
  }
  std::vector<YAML::Node> out;
  for (const auto& item : node) out.push_back(item);
  return out;
}

static std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = word.size() / 3 + 2;  // only suggest near misses
  for (const auto& candidate : candidates) {
    const std::size_t d = edit_distance(word, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  return best;
}

std::string join(const std::vector<std::string>& words, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) out += (i ? separator : "") + words[i];
  return out;
}

}  // namespace mpcgen::yaml_access
