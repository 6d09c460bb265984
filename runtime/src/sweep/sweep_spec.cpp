#include "mpcgen/sim/sweep/sweep_spec.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>

#include "mpcgen/sim/road/centre_line_csv.h"
#include "mpcgen/sim/report/number_text.h"
#include "mpcgen/sim/road/thesis_corner.h"
#include "mpcgen/sim/sweep/spec_yaml.h"
#include "mpcgen/sim/sweep/sweep_job.h"
#include "mpcgen/sim/vehicle/vehicle_file.h"

namespace mpcgen::sim::sweep {

SpecError::SpecError(const std::string& file, int line, int column, const std::string& what)
    : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + what) {}

namespace {

// How each run key's value is read: one of `choices` (empty: any text), a number in a range,
// or a boolean. The ranges are mpcsim's own flag checks.
struct KeyRule {
  enum class Kind { kText, kNumber, kBoolean } kind;
  std::vector<std::string> choices;
  double lowest = 0.0, highest = 0.0;
  bool lowest_excluded = false;
};

const std::map<std::string, KeyRule>& key_rules() {
  using K = KeyRule::Kind;
  static const std::map<std::string, KeyRule> rules{
      {"variant", {K::kText, {}}},
      {"plant", {K::kText, {"kinematic", "linear", "pacejka"}}},
      {"road", {K::kText, {}}},
      {"strategy", {K::kText, {"auto", "decoupled", "coupled", "cruise"}}},
      {"profile", {K::kText, {"vmax", "braking"}}},
      {"kinematic_heading", {K::kText, {"course", "yaw"}}},
      {"speed", {K::kNumber, {}, 0.0, 100.0, true}},
      {"cruise_speed", {K::kNumber, {}, 0.0, 100.0}},
      {"profile_mu", {K::kNumber, {}, 0.0, 3.0}},
      {"transition", {K::kNumber, {}, 0.0, 1000.0}},
      {"corner_radius", {K::kNumber, {}, 0.0, 1000.0, true}},
      {"corner_angle", {K::kNumber, {}, 0.0, 360.0, true}},
      {"corner_spacing", {K::kNumber, {}, 0.0, 100.0, true}},
      {"vehicle", {K::kText, {}}},
      {"offset", {K::kNumber, {}, -100.0, 100.0}},
      {"max_time", {K::kNumber, {}, 0.0, 1e5, true}},
      {"accelerated_stages", {K::kBoolean, {}}},
  };
  return rules;
}

// One checked value, kept with its place so a job-level problem can point at it.
struct Value {
  std::string key;
  std::string text;
  double number = 0.0;
  bool boolean = false;
  int line = 0, column = 0;
};

class SpecReader {
 public:
  SpecReader(const std::string& file, const VariantRegistry& registry) : file_(file), registry_(registry) {}

  SweepSpec read(const std::string& text) {
    return read_node(parse_spec_yaml(text, file_), "the spec", {"name", "defaults", "grid", "runs"});
  }

  // A scenario set inside another spec: every run drives `variant`, which the set cannot change.
  SweepSpec read_scenarios(const YAML::Node& node, const std::string& variant) {
    fixed_variant_ = variant;
    return read_node(node, "'scenarios'", {"defaults", "grid", "runs"});
  }

 private:
  SweepSpec read_node(const YAML::Node& root, const std::string& what, const std::vector<std::string>& keys) {
    SweepSpec spec;
    spec.file = file_;
    spec.name = std::filesystem::path(file_).stem().string();
    if (!root.IsMap()) fail(root, (what == "the spec" ? "a sweep spec" : what) + " is a mapping with keys " + joined_words(keys));
    std::vector<Value> defaults;
    std::optional<YAML::Node> grid, runs;  // (assigning a YAML::Node would write through it)
    for (const auto& [key_node, value] : checked_map(root, what, keys)) {
      const std::string key = key_node.Scalar();
      if (key == "name") {
        spec.name = scalar_text(value, "name");
        if (spec.name.empty() || spec.name.find_first_of("/ \t\n'\"$`\\") != std::string::npos)
          fail(value, "name must be a non-empty word without spaces, quotes or '/' (it names the output files)");
      } else if (key == "defaults") {
        for (const auto& [k, v] : checked_map(value, "defaults", allowed_run_keys())) defaults.push_back(read_value(k, v));
      } else if (key == "grid") {
        grid.emplace(value);
        grid_line_ = key_node.Mark().line + 1;
        grid_column_ = key_node.Mark().column + 1;
      } else {
        runs.emplace(value);
      }
    }
    if (!grid && !runs) fail(root, what + " has neither 'grid' nor 'runs': nothing to run");
    if (grid) expand_grid(*grid, defaults, spec.jobs);
    if (runs) expand_runs(*runs, defaults, spec.jobs);
    for (std::size_t k = 0; k < spec.jobs.size(); ++k) {
      spec.jobs[k].index = k;
      check_job(spec.jobs[k]);
    }
    return spec;
  }

  // The run keys, without 'variant' in a scenario set of one variant.
  std::vector<std::string> allowed_run_keys() const {
    std::vector<std::string> keys;
    for (const std::string& k : run_keys())
      if (fixed_variant_.empty() || k != "variant") keys.push_back(k);
    return keys;
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const { fail_at_node(file_, node, what); }
  [[noreturn]] void fail_at(int line, int column, const std::string& what) const {
    throw SpecError(file_, line, column, what);
  }

  // The mapping's entries in written order, keys checked against `allowed` (unknown, duplicate
  // and empty values are errors).
  std::vector<std::pair<YAML::Node, YAML::Node>> checked_map(const YAML::Node& node, const std::string& what,
                                                             const std::vector<std::string>& allowed) const {
    if (!node.IsMap()) fail(node, what + " must be a mapping of " + joined_words(allowed));
    std::vector<std::pair<YAML::Node, YAML::Node>> out;
    std::set<std::string> seen;
    for (const auto& entry : node) {
      const YAML::Node key = entry.first;
      if (!key.IsScalar()) fail(key, "a key of " + what + " must be a plain word");
      const std::string name = key.Scalar();
      bool known = false;
      for (const std::string& a : allowed) known = known || a == name;
      if (!known) fail(key, "unknown key '" + name + "' in " + what + " (expected " + joined_words(allowed) + ")");
      if (!seen.insert(name).second) fail(key, "'" + name + "' appears twice in " + what);
      if (!entry.second || entry.second.IsNull()) fail(key, "'" + name + "' has no value");
      out.emplace_back(key, entry.second);
    }
    return out;
  }

  std::string scalar_text(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, "'" + key + "' takes a single value here");
    return node.Scalar();
  }

  Value read_value(const YAML::Node& key_node, const YAML::Node& node) const {
    Value v;
    v.key = key_node.Scalar();
    v.line = node.Mark().line + 1;
    v.column = node.Mark().column + 1;
    v.text = scalar_text(node, v.key);
    const KeyRule& rule = key_rules().at(v.key);
    switch (rule.kind) {
      case KeyRule::Kind::kText: {
        if (v.text.empty()) fail(node, "'" + v.key + "' is empty");
        std::vector<std::string> choices = v.key == "variant" ? registry_.names() : rule.choices;
        bool ok = choices.empty();
        for (const std::string& c : choices) ok = ok || c == v.text;
        if (!ok)
          fail(node, "'" + v.text + "' is not a " + (v.key == "variant" ? "variant of this build" : v.key) +
                         " (expected " + joined_words(choices) + ")");
        if (v.key == "road") check_road(v);
        if (v.key == "vehicle") check_vehicle(v);
        break;
      }
      case KeyRule::Kind::kNumber: {
        char* end = nullptr;
        v.number = std::strtod(v.text.c_str(), &end);
        if (end == v.text.c_str() || *end != '\0') fail(node, "'" + v.key + "': '" + v.text + "' is not a number");
        if (!std::isfinite(v.number)) fail(node, "'" + v.key + "': '" + v.text + "' is not a finite number");
        const std::string range = std::string(rule.lowest_excluded ? "(" : "[") + number_text("%g", rule.lowest) +
                                  ", " + number_text("%g", rule.highest) + "]";
        if (v.number < rule.lowest || v.number > rule.highest || (rule.lowest_excluded && v.number == rule.lowest))
          fail(node, "'" + v.key + "': '" + v.text + "' is outside " + range);
        break;
      }
      case KeyRule::Kind::kBoolean:
        if (v.text != "true" && v.text != "false")
          fail(node, "'" + v.key + "': '" + v.text + "' is not true or false");
        v.boolean = v.text == "true";
        break;
    }
    return v;
  }

  // A CSV road must load (its own errors name the CSV's line); it is read once per file.
  // A file named in the spec, relative to the spec's folder.
  std::string resolved_path(const std::string& text) const {
    std::filesystem::path p(text);
    if (p.is_relative()) p = std::filesystem::path(file_).parent_path() / p;
    return p.lexically_normal().string();
  }

  void check_road(Value& v) const {
    if (v.text == "corner") return;
    const std::string resolved = resolved_path(v.text);
    if (!checked_roads_.count(resolved)) {
      try {
        load_centre_line_csv(resolved);
      } catch (const std::exception& e) {
        fail_at(v.line, v.column, "road '" + v.text + "' (" + resolved + "): " + e.what());
      }
      checked_roads_.insert(resolved);
    }
    resolved_roads_[v.text] = resolved;
  }

  // A vehicle is a preset or a YAML file that loads (its own errors name the file's line); it is
  // read once per name.
  void check_vehicle(Value& v) const {
    const std::vector<std::string> presets = vehicle_preset_names();
    if (std::find(presets.begin(), presets.end(), v.text) != presets.end() || resolved_vehicles_.count(v.text)) return;
    const std::string resolved = resolved_path(v.text);
    try {
      load_vehicle_yaml(resolved);
    } catch (const std::exception& e) {
      fail_at(v.line, v.column, "vehicle '" + v.text + "' is neither a preset (" + joined_words(presets) +
                                    ") nor a vehicle file that loads (" + resolved + "): " + e.what());
    }
    resolved_vehicles_[v.text] = resolved;
  }

  void apply(RunSettings& s, const Value& v) const {
    if (v.key == "variant") s.variant = v.text;
    else if (v.key == "plant") s.plant = v.text;
    else if (v.key == "road") {
      s.road = v.text;
      s.road_file = v.text == "corner" ? "" : resolved_roads_.at(v.text);
    } else if (v.key == "strategy") s.strategy = v.text;
    else if (v.key == "profile") s.profile = v.text;
    else if (v.key == "kinematic_heading") s.kinematic_heading = v.text;
    else if (v.key == "speed") s.speed = v.number;
    else if (v.key == "cruise_speed") s.cruise_speed = v.number;
    else if (v.key == "profile_mu") s.profile_mu = v.number;
    else if (v.key == "transition") s.transition = v.number;
    else if (v.key == "corner_radius") s.corner_radius = v.number;
    else if (v.key == "corner_angle") s.corner_angle = v.number;
    else if (v.key == "corner_spacing") s.corner_spacing = v.number;
    else if (v.key == "vehicle") {
      s.vehicle = v.text;
      const auto found = resolved_vehicles_.find(v.text);
      s.vehicle_file = found == resolved_vehicles_.end() ? "" : found->second;
    }
    else if (v.key == "offset") s.offset = v.number;
    else if (v.key == "max_time") s.max_time = v.number;
    else if (v.key == "accelerated_stages") s.accelerated_stages = v.boolean;
  }

  RunSettings with_defaults(const std::vector<Value>& defaults) const {
    RunSettings s;
    if (!fixed_variant_.empty()) s.variant = fixed_variant_;
    for (const Value& v : defaults) apply(s, v);
    return s;
  }

  // Every combination of the grid's values; the first key varies slowest, the last fastest.
  void expand_grid(const YAML::Node& grid, const std::vector<Value>& defaults, std::vector<SweepJob>& jobs) const {
    std::vector<std::vector<Value>> axes;
    for (const auto& [key, value] : checked_map(grid, "grid", allowed_run_keys())) {
      std::vector<Value> axis;
      if (value.IsSequence()) {
        if (value.size() == 0) fail(value, "'" + key.Scalar() + "' lists no values: the grid would be empty");
        for (const YAML::Node& item : value) axis.push_back(read_value(key, item));
      } else {
        axis.push_back(read_value(key, value));
      }
      axes.push_back(std::move(axis));
    }
    if (axes.empty()) fail(grid, "the grid has no keys");
    std::vector<std::size_t> pick(axes.size(), 0);
    for (;;) {
      SweepJob job;
      job.settings = with_defaults(defaults);
      for (std::size_t a = 0; a < axes.size(); ++a) apply(job.settings, axes[a][pick[a]]);
      job.line = grid_line_;
      job.column = grid_column_;
      jobs.push_back(std::move(job));
      std::size_t a = axes.size();
      while (a > 0 && ++pick[a - 1] == axes[a - 1].size()) pick[--a] = 0;
      if (a == 0) break;
    }
  }

  void expand_runs(const YAML::Node& runs, const std::vector<Value>& defaults, std::vector<SweepJob>& jobs) const {
    if (!runs.IsSequence() || runs.size() == 0)
      fail(runs, "'runs' must be a non-empty list of runs, each a mapping such as {variant: kin_lat_hp25, speed: 8}");
    for (const YAML::Node& entry : runs) {
      SweepJob job;
      job.settings = with_defaults(defaults);
      for (const auto& [k, v] : checked_map(entry, "a run", allowed_run_keys())) {
        if (v.IsSequence()) fail(v, "a run sets one value per key: '" + k.Scalar() + "' lists several (lists go under 'grid')");
        apply(job.settings, read_value(k, v));
      }
      job.line = entry.Mark().line + 1;
      job.column = entry.Mark().column + 1;
      jobs.push_back(std::move(job));
    }
  }

  // What only the combination decides: the strategy the variant can run, the cruise speed the
  // cruise strategy needs, and a corner whose transitions fit.
  void check_job(SweepJob& job) const {
    RunSettings& s = job.settings;
    const std::string where = "job " + std::to_string(job.index) + " (" + s.variant + ", " + s.plant + ")";
    auto it = commands_acceleration_.find(s.variant);
    if (it == commands_acceleration_.end())
      it = commands_acceleration_.emplace(s.variant, registry_.create(s.variant)->commands_acceleration()).first;
    const bool commands_a = it->second;
    if (s.strategy == "auto") s.strategy = commands_a ? "coupled" : s.cruise_speed > 0.0 ? "cruise" : "decoupled";
    if (s.strategy == "coupled" && !commands_a)
      fail_at(job.line, job.column, where + ": " + s.variant + " has no acceleration input: it cannot run the coupled strategy");
    if (s.strategy != "coupled" && commands_a)
      fail_at(job.line, job.column, where + ": " + s.variant + " commands the acceleration: it runs the coupled strategy only");
    if (s.strategy == "cruise" && s.cruise_speed <= 0.0)
      fail_at(job.line, job.column, where + ": the cruise strategy needs a cruise_speed above 0");
    const std::vector<double> geometry{s.transition, s.corner_radius, s.corner_angle, s.corner_spacing};
    if (s.road == "corner" && checked_corners_.insert(geometry).second) {  // once per geometry
      try {
        make_thesis_corner(job_corner(s));
      } catch (const std::exception& e) {
        fail_at(job.line, job.column, where + ": corner of radius " + number_text("%g", s.corner_radius) + " m, " +
                                          number_text("%g", s.corner_angle) + " deg, transition " +
                                          number_text("%g", s.transition) + " m: " + e.what());
      }
    }
  }

  std::string file_;
  const VariantRegistry& registry_;
  std::string fixed_variant_;  // set: a scenario set of this variant
  int grid_line_ = 0, grid_column_ = 0;  // where `grid:` is written: the place of its jobs' errors
  mutable std::set<std::string> checked_roads_;
  mutable std::map<std::string, std::string> resolved_roads_;
  mutable std::map<std::string, bool> commands_acceleration_;
  mutable std::map<std::string, std::string> resolved_vehicles_;
  mutable std::set<std::vector<double>> checked_corners_;
};

}  // namespace

const std::vector<std::string>& run_keys() {
  static const std::vector<std::string> keys{"variant",       "plant",         "road",           "strategy",
                                             "profile",       "kinematic_heading", "speed",      "cruise_speed",
                                             "profile_mu",    "transition",    "corner_radius",  "corner_angle",
                                             "corner_spacing", "vehicle",      "offset",         "max_time",
                                             "accelerated_stages"};
  return keys;
}

SweepSpec parse_sweep_spec(const std::string& text, const std::string& file, const VariantRegistry& registry) {
  return SpecReader(file, registry).read(text);
}

SweepSpec scenario_set_from_yaml(const YAML::Node& node, const std::string& file, const std::string& variant,
                                 const VariantRegistry& registry) {
  return SpecReader(file, registry).read_scenarios(node, variant);
}

SweepSpec load_sweep_spec(const std::string& file, const VariantRegistry& registry) {
  return parse_sweep_spec(read_spec_text(file, "sweep spec"), file, registry);
}

}  // namespace mpcgen::sim::sweep
