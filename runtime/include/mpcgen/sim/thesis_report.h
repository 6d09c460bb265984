// Runs every thesis configuration this build has a variant for and formats ours beside the
// thesis's figures (the tables of docs/thesis-reproduction.md).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "mpcgen/sim/closed_loop.h"
#include "mpcgen/sim/thesis_corner.h"
#include "mpcgen/sim/thesis_runs.h"
#include "mpcgen/sim/variant_registry.h"

namespace mpcgen::sim {

struct ThesisComparison {
  const ThesisRun* run = nullptr;
  bool built = false;  // false: the variant is not in this build, `result` is empty
  RunResult result;
};

// `progress`, if given, receives one indicator row per finished run. `record_logs` keeps each
// run's per-step log (for plots).
std::vector<ThesisComparison> run_thesis_reproduction(const VariantRegistry& variants, const Path& path,
                                                      const VehicleParams& params, std::ostream* progress,
                                                      bool record_logs = false,
                                                      KinematicHeading heading = KinematicHeading::kYaw);

// A file-name-safe identifier of a run, e.g. "table_7_3_1_kinematic_10_m_s".
std::string thesis_run_slug(const ThesisRun& run);

// One markdown table per thesis table, "ours (thesis)" in each cell, and the assumptions.
std::string thesis_comparison_markdown(const std::vector<ThesisComparison>& comparisons,
                                       const VehicleParams& params, const CornerGeometry& corner,
                                       KinematicHeading heading = KinematicHeading::kYaw);

}  // namespace mpcgen::sim
