#include "mpcgen/sim/tune/tune_spec.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>

#include "mpcgen/sim/control/pi_speed_controller.h"
#include "mpcgen/sim/report/number_text.h"
#include "mpcgen/sim/sweep/spec_yaml.h"

namespace mpcgen::sim::tune {

using sweep::SpecError;

const std::vector<std::string>& optimiser_algorithms() {
  static const std::vector<std::string> names{"GN_DIRECT",   "GN_DIRECT_L", "GN_DIRECT_L_RAND", "GN_CRS2_LM",
                                              "GN_ISRES",    "GN_ESCH",     "LN_BOBYQA",        "LN_SBPLX",
                                              "LN_NELDERMEAD", "LN_COBYLA", "LN_NEWUOA_BOUND",  "LN_PRAXIS"};
  return names;
}

namespace {


class TuneSpecReader {
 public:
  TuneSpecReader(const std::string& file, const VariantRegistry& registry) : file_(file), registry_(registry) {}

  TuneSpec read(const std::string& text) {
    const YAML::Node root = sweep::parse_spec_yaml(text, file_);
    const std::vector<std::string> keys{"name", "variant", "tune", "fixed", "scenarios", "objective", "optimiser", "seed"};
    if (!root.IsMap()) fail(root, "a tuning spec is a mapping with keys " + sweep::joined_words(keys));
    TuneSpec spec;
    spec.file = file_;
    spec.name = std::filesystem::path(file_).stem().string();
    std::optional<YAML::Node> tune, fixed, scenarios, optimiser;
    for (const auto& [key_node, value] : checked_map(root, "the tuning spec", keys)) {
      const std::string key = key_node.Scalar();
      if (key == "name") {
        spec.name = text_of(value, "name");
        if (spec.name.find_first_of("/ \t\n'\"$`\\") != std::string::npos)
          fail(value, "name must be a word without spaces, quotes or '/' (it names the output files)");
      } else if (key == "variant") {
        spec.variant = text_of(value, "variant");
        if (!registry_.contains(spec.variant))
          fail(value, "'" + spec.variant + "' is not a variant of this build (expected " + sweep::joined_words(registry_.names()) + ")");
        variant_node_.emplace(value);
      } else if (key == "tune") {
        tune.emplace(value);
      } else if (key == "fixed") {
        fixed.emplace(value);
      } else if (key == "scenarios") {
        scenarios.emplace(value);
      } else if (key == "objective") {
        read_objective(value, spec.objective);
      } else if (key == "optimiser") {
        optimiser.emplace(value);
      } else {
        const double seed = number_of(value, "seed", 0.0, 4294967295.0);
        if (seed != std::floor(seed)) fail(value, "'seed': '" + value.Scalar() + "' is not a whole number");
        spec.seed = static_cast<unsigned>(seed);
      }
    }
    for (const char* required : {"variant", "tune", "scenarios", "optimiser"})
      if (!static_cast<const YAML::Node&>(root)[required]) fail(root, std::string("the tuning spec has no '") + required + "'");
    const std::unique_ptr<Controller> controller = registry_.create(spec.variant);
    if (controller->runtime_values().empty())
      fail(*variant_node_, spec.variant + " has no run-time weights: describe them with 'runtime:' "
                           "(docs/problem-format.md) or choose a *_runtime variant");
    spec.scenarios = sweep::scenario_set_from_yaml(*scenarios, file_, spec.variant, registry_);
    bool uses_pi = false;
    for (const sweep::SweepJob& job : spec.scenarios.jobs) uses_pi = uses_pi || job.settings.strategy != "coupled";
    const std::vector<std::string> names = weight_names(*controller);
    std::set<std::string> seen;
    auto check_name = [&](const YAML::Node& key, const std::string& where) {
      const std::string name = key.Scalar();
      bool known = false;
      for (const std::string& n : names) known = known || n == name;
      if (!known) fail(key, "'" + name + "' is not a run-time weight of " + spec.variant + " (expected " + sweep::joined_words(names) + ")");
      if (is_pi_gain(name) && !uses_pi)
        fail(key, "'" + name + "' has no effect: every scenario runs the coupled strategy, without the PI speed loop");
      if (!seen.insert(name).second) fail(key, "'" + name + "' is both tuned and fixed");
      (void)where;
      return name;
    };
    const PiSettings pi;
    for (const auto& [key, value] : checked_map(*tune, "tune", {})) {
      TunedWeight w;
      w.name = check_name(key, "tune");
      read_bounds(value, w, default_weight(*controller, pi, w.name));
      spec.tuned.push_back(w);
    }
    if (spec.tuned.empty()) fail(*tune, "'tune' names no weight");
    if (fixed)
      for (const auto& [key, value] : checked_map(*fixed, "fixed", {})) {
        const std::string name = check_name(key, "fixed");
        spec.fixed.push_back({name, number_of(value, name, 0.0, 1e12), value.Mark().line + 1, value.Mark().column + 1});
      }
    read_optimiser(*optimiser, spec.phases);
    return spec;
  }

 private:
  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const { sweep::fail_at_node(file_, node, what); }

  // The entries in written order; `allowed` empty: any key (checked by the caller).
  std::vector<std::pair<YAML::Node, YAML::Node>> checked_map(const YAML::Node& node, const std::string& what,
                                                             const std::vector<std::string>& allowed) const {
    if (!node.IsMap())
      fail(node, what + " must be a mapping" + (allowed.empty() ? std::string() : " of " + sweep::joined_words(allowed)));
    std::vector<std::pair<YAML::Node, YAML::Node>> out;
    std::set<std::string> seen;
    for (const auto& entry : node) {
      const YAML::Node key = entry.first;
      if (!key.IsScalar()) fail(key, "a key of " + what + " must be a plain word");
      const std::string name = key.Scalar();
      bool known = allowed.empty();
      for (const std::string& a : allowed) known = known || a == name;
      if (!known) fail(key, "unknown key '" + name + "' in " + what + " (expected " + sweep::joined_words(allowed) + ")");
      if (!seen.insert(name).second) fail(key, "'" + name + "' appears twice in " + what);
      if (!entry.second || entry.second.IsNull()) fail(key, "'" + name + "' has no value");
      out.emplace_back(key, entry.second);
    }
    return out;
  }

  std::string text_of(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar() || node.Scalar().empty()) fail(node, "'" + key + "' takes a single word here");
    return node.Scalar();
  }

  double number_of(const YAML::Node& node, const std::string& key, double lowest, double highest) const {
    if (!node.IsScalar()) fail(node, "'" + key + "' takes a single number here");
    const std::string text = node.Scalar();
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0') fail(node, "'" + key + "': '" + text + "' is not a number");
    if (!std::isfinite(v)) fail(node, "'" + key + "': '" + text + "' is not a finite number");
    if (v < lowest || v > highest)
      fail(node, "'" + key + "': '" + text + "' is outside [" + number_text("%g", lowest) + ", " +
                     number_text("%g", highest) + "]");
    return v;
  }

  // [min, max] or {min: .., max: .., start: ..}; positive (the search is on a log scale), the
  // start (default: the variant's own value) within the bounds.
  void read_bounds(const YAML::Node& node, TunedWeight& w, double variant_value) const {
    const double huge = 1e12;
    std::optional<YAML::Node> start_node;
    if (node.IsSequence()) {
      if (node.size() != 2) fail(node, "'" + w.name + "' takes [min, max] or {min: .., max: .., start: ..}");
      w.lowest = number_of(node[0], w.name + " min", 0.0, huge);
      w.highest = number_of(node[1], w.name + " max", 0.0, huge);
    } else if (node.IsMap()) {
      for (const char* required : {"min", "max"})
        if (!node[required]) fail(node, "'" + w.name + "' has no '" + required + "'");
      for (const auto& [k, v] : checked_map(node, "'" + w.name + "'", {"min", "max", "start"})) {
        const std::string key = k.Scalar();
        if (key == "min") w.lowest = number_of(v, w.name + " min", 0.0, huge);
        else if (key == "max") w.highest = number_of(v, w.name + " max", 0.0, huge);
        else start_node.emplace(v);
      }
    } else {
      fail(node, "'" + w.name + "' takes [min, max] or {min: .., max: .., start: ..}");
    }
    if (w.lowest <= 0.0) fail(node, "'" + w.name + "': min must be above 0 (the search is on a log scale)");
    if (w.highest <= w.lowest) fail(node, "'" + w.name + "': max must be above min");
    if (start_node) {
      w.start = number_of(*start_node, w.name + " start", w.lowest, w.highest);
    } else {
      w.start = variant_value;
      if (w.start < w.lowest || w.start > w.highest)
        fail(node, "'" + w.name + "': the variant's value " + number_text("%g", w.start) +
                       " is outside the bounds; give a 'start' within them");
    }
  }

  void read_objective(const YAML::Node& node, ObjectiveWeights& o) const {
    for (const auto& [k, v] : checked_map(node, "objective", {"failure_penalty", "zmax", "dz", "udev"})) {
      const std::string key = k.Scalar();
      const double x = number_of(v, key, 0.0, 1e12);
      if (key == "failure_penalty") o.failure_penalty = x;
      else if (key == "zmax") o.zmax = x;
      else if (key == "dz") o.dz = x;
      else o.udev = x;
    }
    if (o.zmax + o.dz + o.udev <= 0.0) fail(node, "the objective weighs none of zmax, dz and udev");
  }

  void read_optimiser(const YAML::Node& node, std::vector<OptimiserPhase>& phases) const {
    if (!node.IsSequence() || node.size() == 0)
      fail(node, "'optimiser' is a list of phases such as [{algorithm: GN_DIRECT_L, evaluations: 40}, "
                 "{algorithm: LN_BOBYQA, evaluations: 40}]");
    for (const YAML::Node& entry : node) {
      OptimiserPhase phase;
      for (const char* required : {"algorithm", "evaluations"})
        if (entry.IsMap() && !entry[required]) fail(entry, std::string("an optimiser phase has no '") + required + "'");
      for (const auto& [k, v] : checked_map(entry, "an optimiser phase", {"algorithm", "evaluations"})) {
        if (k.Scalar() == "algorithm") {
          phase.algorithm = text_of(v, "algorithm");
          bool known = false;
          for (const std::string& a : optimiser_algorithms()) known = known || a == phase.algorithm;
          if (!known)
            fail(v, "'" + phase.algorithm + "' is not a derivative-free NLopt algorithm (expected " +
                        sweep::joined_words(optimiser_algorithms()) + ")");
        } else {
          const double n = number_of(v, "evaluations", 1.0, 1e6);
          if (n != std::floor(n)) fail(v, "'evaluations': '" + v.Scalar() + "' is not a whole number");
          phase.evaluations = static_cast<int>(n);
        }
      }
      phases.push_back(phase);
    }
  }

  std::string file_;
  const VariantRegistry& registry_;
  std::optional<YAML::Node> variant_node_;
};

}  // namespace

TuneSpec parse_tune_spec(const std::string& text, const std::string& file, const VariantRegistry& registry) {
  return TuneSpecReader(file, registry).read(text);
}

TuneSpec load_tune_spec(const std::string& file, const VariantRegistry& registry) {
  return parse_tune_spec(sweep::read_spec_text(file, "tuning spec"), file, registry);
}

}  // namespace mpcgen::sim::tune
