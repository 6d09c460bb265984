#include "mpcgen/sim/tune/weights_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <set>
#include <stdexcept>

#include "mpcgen/sim/report/number_text.h"
#include "mpcgen/sim/sweep/spec_yaml.h"
#include "mpcgen/sim/sweep/sweep_spec.h"

namespace mpcgen::sim::tune {

using sweep::SpecError;

std::vector<std::string> weight_names(const Controller& controller) {
  std::vector<std::string> names;
  for (const RuntimeValue& v : controller.runtime_values()) names.push_back(v.name);
  names.push_back("pi.kp");
  names.push_back("pi.ki");
  return names;
}

bool is_pi_gain(const std::string& name) { return name == "pi.kp" || name == "pi.ki"; }

double default_weight(const Controller& controller, const PiSettings& pi, const std::string& name) {
  if (name == "pi.kp") return pi.kp;
  if (name == "pi.ki") return pi.ki;
  for (const RuntimeValue& v : controller.runtime_values())
    if (v.name == name) return v.value;
  throw std::invalid_argument("'" + name + "' is not a weight of " + controller.name());
}

void apply_weights(const std::vector<NamedWeight>& weights, const std::string& file, Controller& controller,
                   PiSettings& pi) {
  for (const NamedWeight& w : weights) {
    if (w.name == "pi.kp") pi.kp = w.value;
    else if (w.name == "pi.ki") pi.ki = w.value;
    else if (!controller.set_runtime_value(w.name, w.value)) {
      std::string known;
      for (const std::string& n : weight_names(controller)) known += (known.empty() ? "" : ", ") + n;
      const std::string where =
          w.line > 0 ? file + ":" + std::to_string(w.line) + ":" + std::to_string(w.column) + ": error: " : "";
      throw std::invalid_argument(where + "'" + w.name + "' is not a run-time weight of " + controller.name() +
                                  " (it takes " + known + ")");
    }
  }
}

namespace {

[[noreturn]] void fail(const std::string& file, const YAML::Node& node, const std::string& what) {
  sweep::fail_at_node(file, node, what);
}

}  // namespace

WeightsFile load_weights_file(const std::string& file) {
  const YAML::Node root = sweep::parse_spec_yaml(sweep::read_spec_text(file, "weights file"), file);
  if (!root.IsMap()) fail(file, root, "a weights file is a mapping with keys variant and weights");
  WeightsFile out;
  out.file = file;
  bool has_weights = false;
  for (const auto& entry : root) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
    if (key == "variant") {
      if (!entry.second.IsScalar() || entry.second.Scalar().empty()) fail(file, entry.second, "'variant' names one variant");
      out.variant = entry.second.Scalar();
      out.variant_line = entry.second.Mark().line + 1;
      out.variant_column = entry.second.Mark().column + 1;
    } else if (key == "weights") {
      if (!entry.second.IsMap()) fail(file, entry.second, "'weights' is a mapping of name: value, e.g. {Q.X: 100}");
      std::set<std::string> seen;
      for (const auto& w : entry.second) {
        if (!w.first.IsScalar()) fail(file, w.first, "a weight's name is a plain word such as Q.X");
        const std::string name = w.first.Scalar();
        if (!seen.insert(name).second) fail(file, w.first, "'" + name + "' appears twice in weights");
        if (!w.second.IsScalar()) fail(file, w.second, "'" + name + "' takes one number");
        const std::string value = w.second.Scalar();
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        if (end == value.c_str() || *end != '\0' || !std::isfinite(v))
          fail(file, w.second, "'" + name + "': '" + value + "' is not a finite number");
        out.weights.push_back({name, v, w.second.Mark().line + 1, w.second.Mark().column + 1});
      }
      has_weights = true;
    } else {
      fail(file, entry.first, "unknown key '" + key + "' in a weights file (expected variant or weights)");
    }
  }
  if (out.variant.empty()) fail(file, root, "the weights file has no 'variant'");
  if (!has_weights) fail(file, root, "the weights file has no 'weights'");
  return out;
}

std::string weights_file_text(const WeightsFile& weights, const std::vector<std::string>& comment) {
  std::string out;
  for (const std::string& line : comment) out += "# " + line + "\n";
  out += "variant: " + weights.variant + "\nweights:\n";
  for (const NamedWeight& w : weights.weights) out += "  " + w.name + ": " + number_text("%.17g", w.value) + "\n";
  return out;
}

}  // namespace mpcgen::sim::tune
