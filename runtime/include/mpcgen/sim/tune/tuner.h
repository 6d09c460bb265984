// Closed-loop tuning (docs/simulator.md "Tuning"): NLopt's derivative-free algorithms search the
// tuned weights (log10 scale) for the lowest objective over the spec's scenario set, phase after
// phase, each from the best point so far. Every objective evaluation drives every scenario
// through the sweep engine's closed loop (sweep::job_road, sweep::job_scenario) with the weights
// set on the controller; the scenarios of one evaluation run on parallel threads and are summed
// in job order, so the history is the same for a seed whatever the thread count.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "mpcgen/sim/control/variant_registry.h"
#include "mpcgen/sim/report/line_plot.h"
#include "mpcgen/sim/tune/tune_spec.h"

namespace mpcgen::sim::tune {

struct Evaluation {
  int index = 0;            // 0: the start point; then in the order the optimiser asked
  std::string phase;        // "start" or the phase's algorithm
  std::vector<double> weights;  // the tuned weights, in the spec's order
  int runs = 0, failures = 0;
  double zmax_cm = 0.0, dz_cm = 0.0, udev_deg = 0.0;  // means over the runs
  double objective = 0.0;
};

// The objective of one weight vector over the scenario set.
class ScenarioEvaluator {
 public:
  ScenarioEvaluator(const TuneSpec& spec, const VariantRegistry& registry, unsigned threads);
  Evaluation evaluate(const std::vector<double>& weights) const;

 private:
  const TuneSpec& spec_;
  const VariantRegistry& registry_;
  unsigned threads_;
  std::vector<Path> roads_;              // per job, built once
  std::vector<VehicleParams> vehicles_;  // per job, read once
};

struct TuneResult {
  std::vector<Evaluation> history;
  std::size_t best = 0;  // index into history
  std::vector<std::string> notes;  // how each phase ended (NLopt's result)
};

// `on_evaluation(e, best)` after each evaluation (progress lines).
TuneResult run_tuning(const TuneSpec& spec, const VariantRegistry& registry, unsigned threads,
                      const std::function<void(const Evaluation&, const Evaluation&)>& on_evaluation = {});

// One row per evaluation: evaluation, phase, the weights, runs, failures, zmax_cm, dz_cm,
// udev_deg, objective, best_objective.
std::string history_csv(const TuneSpec& spec, const TuneResult& result);
// log10 of the objective and of the best objective so far against the evaluation.
LinePlot history_plot(const TuneSpec& spec, const TuneResult& result);
// The weights file of the best point: the tuned weights and the fixed ones.
WeightsFile tuned_weights(const TuneSpec& spec, const TuneResult& result);

}  // namespace mpcgen::sim::tune
