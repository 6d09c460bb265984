// A sweep specification (YAML): a grid and/or a list of closed-loop runs, expanded into numbered
// jobs. Every value is checked while reading, with the file, line and column of the offending
// node; every job is checked after expansion (variant known, strategy fits the variant, the road
// loads), so a job that starts cannot fail on its settings. Format: docs/simulator.md "Sweeps".
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "mpcgen/sim/control/variant_registry.h"

namespace YAML {
class Node;
}

namespace mpcgen::sim::sweep {

// "FILE:LINE:COLUMN: error: WHAT" (1-based line and column).
class SpecError : public std::runtime_error {
 public:
  SpecError(const std::string& file, int line, int column, const std::string& what);
};

// One run: what a single `mpcsim` command line takes (the keys are its long flags, `road` is
// its --path, `speed` its --v-cap), and the corner's geometry, which mpcsim keeps fixed.
struct RunSettings {
  std::string variant = "kin_lat_hp25";
  std::string plant = "linear";        // kinematic, linear, pacejka
  std::string road = "corner";         // "corner" or a CSV centre line, as written in the spec
  std::string road_file;               // the CSV's path resolved against the spec's folder ("" for corner)
  std::string strategy = "auto";       // decoupled, coupled, cruise; auto resolved at expansion
  std::string profile = "vmax";        // vmax, braking
  std::string kinematic_heading = "course";  // course, yaw
  double speed = 10.0;                 // straight-road speed limit of the profile [m/s]
  double cruise_speed = 0.0;           // [m/s]; needed by the cruise strategy
  double profile_mu = 0.0;             // friction the profile assumes; 0: the road's
  double transition = 6.0;             // corner clothoid length [m]
  double corner_radius = 7.0;          // the corner's arc [m] (road: corner)
  double corner_angle = 200.0;         // how far the corner turns [deg]
  double corner_spacing = 0.045;       // the corner's waypoint spacing [m]
  std::string vehicle = "srx";         // a preset (vehicle_preset_names) or a vehicle YAML, as written
  std::string vehicle_file;            // the YAML's path resolved against the spec's folder ("" for a preset)
  double offset = 0.0;                 // initial lateral offset, left positive [m]
  double max_time = 60.0;              // [s]
  bool accelerated_stages = false;
};

struct SweepJob {
  std::size_t index = 0;
  RunSettings settings;
  int line = 0, column = 0;  // where the grid or the list entry that made this job starts
};

struct SweepSpec {
  std::string file;  // as given
  std::string name;  // `name:`, or the file's stem
  std::vector<SweepJob> jobs;  // grid jobs first (the last grid key varies fastest), then `runs`
};

// The run keys a spec may set, in the order a job line lists them.
const std::vector<std::string>& run_keys();

// Reads, expands and checks a spec; throws SpecError.
SweepSpec load_sweep_spec(const std::string& file, const VariantRegistry& registry);
// The same on text; `file` names the source in errors and is the base of relative road paths.
SweepSpec parse_sweep_spec(const std::string& text, const std::string& file, const VariantRegistry& registry);

// A scenario set inside another YAML file (the `scenarios:` of a tuning spec): the keys
// defaults, grid and runs of a sweep spec, every run driving `variant` (the key 'variant' is
// not allowed there). Errors name `file` and the node's line and column.
SweepSpec scenario_set_from_yaml(const YAML::Node& node, const std::string& file, const std::string& variant,
                                 const VariantRegistry& registry);

}  // namespace mpcgen::sim::sweep
