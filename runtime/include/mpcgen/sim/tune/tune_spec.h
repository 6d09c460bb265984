// A tuning specification (YAML, docs/simulator.md "Tuning"): the variant, which of its run-time
// weights to tune within which bounds, the scenario set they are judged on (a sweep spec's
// defaults/grid/runs), the objective's weights, the optimiser phases and the seed. Every value is
// checked while reading, with the file, line and column of the offending node (sweep::SpecError).
#pragma once

#include <string>
#include <vector>

#include "mpcgen/sim/control/variant_registry.h"
#include "mpcgen/sim/sweep/sweep_spec.h"
#include "mpcgen/sim/tune/weights_file.h"

namespace mpcgen::sim::tune {

// One tuned weight, searched on a log scale in [lowest, highest] from `start`.
struct TunedWeight {
  std::string name;
  double lowest = 0.0, highest = 0.0, start = 0.0;
};

// objective = failure_penalty * failed runs + mean over the runs of
//             (zmax * zmax_cm + dz * dz_cm + udev * udev_deg)
struct ObjectiveWeights {
  double failure_penalty = 1000.0;
  double zmax = 1.0, dz = 1.0, udev = 0.0;
};

// One run of an NLopt algorithm for at most `evaluations` objective evaluations, from the best
// point found so far (the start point for the first phase).
struct OptimiserPhase {
  std::string algorithm;  // NLopt's name: GN_DIRECT_L, GN_CRS2_LM, LN_BOBYQA, LN_SBPLX, ...
  int evaluations = 0;
};

struct TuneSpec {
  std::string file, name, variant;
  std::vector<TunedWeight> tuned;
  std::vector<NamedWeight> fixed;  // held at these values throughout
  sweep::SweepSpec scenarios;
  ObjectiveWeights objective;
  std::vector<OptimiserPhase> phases;
  unsigned seed = 1;
};

// The derivative-free NLopt algorithms a phase may name.
const std::vector<std::string>& optimiser_algorithms();

TuneSpec load_tune_spec(const std::string& file, const VariantRegistry& registry);
TuneSpec parse_tune_spec(const std::string& text, const std::string& file, const VariantRegistry& registry);

}  // namespace mpcgen::sim::tune
