#include "mpcgen/sim/tune/thesis_retune.h"

#include <filesystem>
#include <stdexcept>

#include "mpcgen/sim/report/run_log_csv.h"
#include "mpcgen/sim/road/thesis_corner.h"
#include "mpcgen/sim/sweep/sweep_spec.h"
#include "mpcgen/sim/tune/weights_file.h"
#include "mpcgen/sim/vehicle/plant.h"

namespace mpcgen::sim::tune {

std::string retuned_variant(const std::string& thesis_variant) { return thesis_variant + "_runtime"; }

std::string retuned_weights_file(const std::string& dir, const ThesisRun& run) {
  return (std::filesystem::path(dir) / (thesis_run_slug(run) + ".weights.yaml")).string();
}

void run_retuned_table(ThesisReproduction& rep, const VariantRegistry& variants, const std::string& dir,
                       const std::string& shown_dir, std::ostream* progress) {
  rep.retuned.clear();
  rep.retuned_dir = shown_dir;
  const Path path = make_thesis_corner(rep.setup.corner);
  for (const ThesisComparison& c : rep.runs) {
    if (c.run->table != kRetunedTable) continue;
    RetunedComparison r;
    r.run = c.run;
    r.variant = retuned_variant(c.run->variant);
    r.weights_file = thesis_run_slug(*c.run) + ".weights.yaml";
    r.built = variants.contains(r.variant);
    if (r.built) {
      const std::string file = retuned_weights_file(dir, *c.run);
      const WeightsFile weights = load_weights_file(file);
      if (weights.variant != r.variant)
        throw sweep::SpecError(file, weights.variant_line, weights.variant_column,
                               "holds weights of " + weights.variant + ", Table " + c.run->table + " '" +
                                   c.run->label + "' is driven by " + r.variant);
      auto controller = variants.create(r.variant);
      auto plant = make_plant(c.run->plant, rep.setup.params);
      Scenario scenario = scenario_for(*c.run, rep.setup.params);
      scenario.kinematic_heading = rep.setup.heading;
      scenario.record_log = true;
      apply_weights(weights.weights, file, *controller, scenario.pi);
      r.result = run_closed_loop(path, *plant, *controller, scenario, rep.setup.params);
      if (progress) *progress << "retuned " << c.run->table << "  " << indicator_table_row(r.result) << "\n";
    }
    rep.retuned.push_back(std::move(r));
  }
}

}  // namespace mpcgen::sim::tune
