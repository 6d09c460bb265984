// The configurations of the thesis's result tables (6.5.1, 7.1.2, 7.1.3, 7.1.5, 7.2.2, 7.2.4,
// 7.3.1, 7.4.1) with the figures the thesis reports, so a reproduction can print both side by side.
// The thesis's "dynamic model" plant is the linear-tyre bicycle.
#pragma once

#include <string>
#include <vector>

#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/vehicle/plant.h"

namespace mpcgen::sim {

struct ThesisFigures {
  bool fails = false;  // "Fails" in the table: no numbers
  double dz_cm = 0.0, zmax_cm = 0.0, tsol_ms = 0.0, udev_deg = 0.0;
};

struct ThesisRun {
  std::string table;  // e.g. "7.1.2"
  std::string label;  // the row, e.g. "Hp = 25"
  std::string variant;
  PlantKind plant = PlantKind::kDynamicLinear;
  Strategy strategy = Strategy::kDecoupled;
  ProfileKind profile = ProfileKind::kVmax;
  double cruise_speed = 0.0;  // cruise strategy only
  ThesisFigures thesis;
  bool figure = false;  // one of the few representative runs plotted in docs/thesis-reproduction.md
};

const std::vector<ThesisRun>& thesis_runs();

// The thesis's caption of a table ("7.1.2" -> "Performance comparison for different horizons").
std::string thesis_table_caption(const std::string& table);

// A figure of the thesis's tables as printed there: one decimal ("9.0"), or as many as it has
// ("2.52"), and "0" for its zeros.
std::string thesis_figure_text(double value);

// The run of `table` labelled `label`; nullptr if there is none.
const ThesisRun* find_thesis_run(const std::string& table, const std::string& label);

Scenario scenario_for(const ThesisRun& run, const VehicleParams& params = {});

}  // namespace mpcgen::sim
