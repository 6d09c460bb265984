// The search: from weights that leave the road on both scenarios, a short global + local search
// must find weights with which every run completes and the objective is far below the start's,
// and the same seed must give the same history.
#include <gtest/gtest.h>

#include "mpcgen/sim/control/variant_registry.h"
#include "mpcgen/sim/tune/tuner.h"

using namespace mpcgen::sim;
using namespace mpcgen::sim::tune;

namespace {

// The thesis corner at 8 m/s on the linear-tyre plant from the centre line and 0.3 m left of it;
// start: tracking barely weighted against the steering (both runs leave the road).
const char* kSpec =
    "name: test\n"
    "variant: kin_lat_hp25_runtime\n"
    "tune:\n"
    "  Q.X: {min: 0.01, max: 10000, start: 0.1}\n"
    "  Q.Y: {min: 0.01, max: 10000, start: 0.1}\n"
    "  R.delta: {min: 0.01, max: 1000, start: 1000}\n"
    "scenarios:\n"
    "  defaults: {plant: linear, speed: 8, max_time: 20}\n"
    "  grid: {offset: [0, 0.3]}\n"
    "objective: {failure_penalty: 1000, zmax: 1, dz: 1, udev: 0.1}\n"
    "optimiser:\n"
    "  - {algorithm: GN_CRS2_LM, evaluations: 12}\n"
    "  - {algorithm: LN_BOBYQA, evaluations: 12}\n"
    "seed: 3\n";

}  // namespace

TEST(Tuner, TurnsFailingWeightsIntoPassingOnes) {
  const TuneSpec spec = parse_tune_spec(kSpec, "test.yaml", generated_variants());
  const TuneResult result = run_tuning(spec, generated_variants(), 2);
  const Evaluation& start = result.history.front();
  const Evaluation& best = result.history[result.best];
  EXPECT_EQ(start.phase, "start");
  EXPECT_EQ(start.failures, 2);
  EXPECT_GT(start.objective, 2000.0);
  EXPECT_EQ(best.failures, 0);
  // Both runs complete; zmax includes the 30 cm start offset of the second run.
  EXPECT_LT(best.objective, 60.0);
  EXPECT_LE(result.history.size(), 1u + 12u + 12u);
  // The tuned weights drive the scenarios as the history says.
  const Evaluation again = ScenarioEvaluator(spec, generated_variants(), 1).evaluate(best.weights);
  EXPECT_EQ(again.failures, 0);
  EXPECT_EQ(again.objective, best.objective);
}

TEST(Tuner, SameSeedSameHistory) {
  const TuneSpec spec = parse_tune_spec(kSpec, "test.yaml", generated_variants());
  const std::string first = history_csv(spec, run_tuning(spec, generated_variants(), 1));
  const std::string second = history_csv(spec, run_tuning(spec, generated_variants(), 2));
  EXPECT_EQ(first, second);
  EXPECT_EQ(first.substr(0, first.find('\n')),
            "evaluation,phase,Q.X,Q.Y,R.delta,runs,failures,zmax_cm,dz_cm,udev_deg,objective,best_objective");
}
