// Table 7.3.1 under the thesis's own protocol: each lateral controller retuned for each speed.
// The weights are data, tuned by `runtime/thesis/retune.sh` (one `mpcsim tune` spec per run,
// runtime/thesis/retune/<slug>.yaml) into runtime/thesis/retuned/<slug>.weights.yaml, where
// <slug> is thesis_run_slug() of the run; `mpcsim --thesis` drives each run with the run-time
// counterpart of its variant and those weights (docs/simulator.md "Table 7.3.1 retuned").
#pragma once

#include <ostream>
#include <string>

#include "mpcgen/sim/control/variant_registry.h"
#include "mpcgen/sim/thesis/thesis_report.h"

namespace mpcgen::sim::tune {

// The table the thesis retuned per speed.
inline constexpr const char* kRetunedTable = "7.3.1";

// The variant with run-time weights that stands in for a thesis variant: kin_lat_hp25 ->
// kin_lat_hp25_runtime (examples/runtime_data/).
std::string retuned_variant(const std::string& thesis_variant);

// DIR/<slug>.weights.yaml.
std::string retuned_weights_file(const std::string& dir, const ThesisRun& run);

// Drives every run of Table 7.3.1 in rep.runs again with its retuned weights from `dir` and
// fills rep.retuned (`shown_dir` is how the report names the folder). A run whose counterpart
// is not in `variants` is kept as not built. Throws naming the file when a weights file is
// missing or malformed, or holds the weights of another variant.
void run_retuned_table(ThesisReproduction& rep, const VariantRegistry& variants, const std::string& dir,
                       const std::string& shown_dir, std::ostream* progress = nullptr);

}  // namespace mpcgen::sim::tune
