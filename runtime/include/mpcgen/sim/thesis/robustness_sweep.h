// The robustness sweep: every controller variant from a grid of initial lateral offsets, speeds
// and corner transitions on each plant, counting the runs it recovers from and the fastest
// steering it applies (the physical limit is 40 deg/s). `mpcsim --robustness` prints it and
// writes docs/robustness.md.
#pragma once

#include <string>
#include <vector>

#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/vehicle/plant.h"
#include "mpcgen/sim/control/variant_registry.h"

namespace mpcgen::sim {

struct RobustnessGrid {
  std::vector<std::string> variants;  // empty: every variant in the registry
  std::vector<PlantKind> plants{PlantKind::kKinematic, PlantKind::kDynamicLinear, PlantKind::kDynamicPacejka};
  std::vector<double> offsets{0.0, 0.3, 0.6, 0.9};  // initial lateral offset [m]
  std::vector<double> speeds{5.0, 10.0, 15.0};       // straight-road speed (vmax profile's cap) [m/s]
  std::vector<double> transitions{0.0, 3.0, 6.0};    // corner clothoid length [m]
  unsigned threads = 0;                              // 0: one per core
};

struct RobustnessRun {
  std::string variant;
  PlantKind plant;
  double offset, speed, transition;
  bool recovered;             // completed, stayed on the road and ended on the centre line
  double max_rate_deg_s;      // fastest change of the applied steering [deg/s]
  double zmax_cm;
  std::string result;         // the indicator row's verdict ("ok", "FAIL(left road)", ...)
};

struct RobustnessSweep {
  RobustnessGrid grid;
  std::vector<RobustnessRun> runs;  // variant-major, then plant, speed, transition, offset
};

RobustnessSweep run_robustness_sweep(const VariantRegistry& registry, const RobustnessGrid& grid);

// Recoveries per variant and plant (and per speed at the chosen plants), with the largest applied
// steering rate: text for the terminal, Markdown for docs/robustness.md.
std::string robustness_text(const RobustnessSweep& sweep);
std::string robustness_markdown(const RobustnessSweep& sweep, const std::string& command);

}  // namespace mpcgen::sim
