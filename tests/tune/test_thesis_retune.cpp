// Table 7.3.1 retuned per speed: every run has its spec and its checked-in weights for the right
// variant, a retuned run completes where the one-tuning run of the same speed leaves the road,
// and bad weights files are named. The one-tuning run is the literal thesis variant; the retuned
// one its run-time counterpart with the weights of runtime/thesis/retuned/.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/control/variant_registry.h"
#include "mpcgen/sim/report/run_log_csv.h"
#include "mpcgen/sim/road/thesis_corner.h"
#include "mpcgen/sim/sweep/sweep_spec.h"
#include "mpcgen/sim/thesis/thesis_report.h"
#include "mpcgen/sim/tune/thesis_retune.h"
#include "mpcgen/sim/tune/tune_spec.h"
#include "mpcgen/sim/tune/weights_file.h"

using namespace mpcgen::sim;
using namespace mpcgen::sim::tune;

namespace {

const std::string kSpecDir = std::string(MPCGEN_SOURCE_DIR) + "/runtime/thesis/retune";
const std::string kWeightsDir = std::string(MPCGEN_SOURCE_DIR) + "/runtime/thesis/retuned";

std::vector<const ThesisRun*> retuned_runs() {
  std::vector<const ThesisRun*> runs;
  for (const ThesisRun& r : thesis_runs())
    if (r.table == kRetunedTable) runs.push_back(&r);
  return runs;
}

// A reproduction holding one Table 7.3.1 run, driven with one tuning as `mpcsim --thesis` does.
ThesisReproduction one_run(const std::string& label) {
  ThesisReproduction rep;
  ThesisComparison c;
  c.run = find_thesis_run(kRetunedTable, label);
  c.built = true;
  const Path path = make_thesis_corner(rep.setup.corner);
  auto controller = generated_variants().create(c.run->variant);
  auto plant = make_plant(c.run->plant, rep.setup.params);
  c.result = run_closed_loop(path, *plant, *controller, scenario_for(*c.run, rep.setup.params), rep.setup.params);
  rep.runs.push_back(c);
  return rep;
}

}  // namespace

TEST(ThesisRetune, EveryRunHasItsSpecAndWeights) {
  const auto runs = retuned_runs();
  ASSERT_EQ(runs.size(), 14u);
  for (const ThesisRun* run : runs) {
    const std::string slug = thesis_run_slug(*run);
    const TuneSpec spec = load_tune_spec(kSpecDir + "/" + slug + ".yaml", generated_variants());
    EXPECT_EQ(spec.name, slug);
    EXPECT_EQ(spec.variant, retuned_variant(run->variant));
    ASSERT_EQ(spec.scenarios.jobs.size(), 1u) << slug;
    const sweep::RunSettings& s = spec.scenarios.jobs[0].settings;
    EXPECT_EQ(s.cruise_speed, run->cruise_speed) << slug;
    EXPECT_EQ(s.plant, "linear") << slug;
    EXPECT_EQ(s.strategy, "cruise") << slug;
    EXPECT_EQ(s.road, "corner") << slug;

    const std::string file = retuned_weights_file(kWeightsDir, *run);
    const WeightsFile w = load_weights_file(file);
    EXPECT_EQ(w.variant, spec.variant) << file;
    EXPECT_EQ(w.weights.size(), spec.tuned.size()) << file;
    auto controller = generated_variants().create(w.variant);
    PiSettings pi;
    EXPECT_NO_THROW(apply_weights(w.weights, file, *controller, pi)) << file;
  }
}

TEST(ThesisRetune, RetunedRunCompletesWhereOneTuningFails) {
  ThesisReproduction rep = one_run("dynamic, 12 m/s");
  ASSERT_TRUE(rep.runs[0].result.indicators.failure()) << "the one-tuning run no longer fails";
  run_retuned_table(rep, generated_variants(), kWeightsDir, "runtime/thesis/retuned");
  ASSERT_EQ(rep.retuned.size(), 1u);
  const RetunedComparison& r = rep.retuned[0];
  EXPECT_EQ(r.variant, "dyn_lat_hp25_runtime");
  EXPECT_EQ(r.weights_file, "table_7_3_1_dynamic_12_m_s.weights.yaml");
  ASSERT_TRUE(r.built);
  EXPECT_FALSE(r.result.indicators.failure()) << indicator_verdict(r.result.indicators);
  EXPECT_LT(r.result.indicators.zmax_cm, 100.0);
  const RetunedCount n = count_completed_retuned(rep);
  EXPECT_EQ(n.built, 1);
  EXPECT_EQ(n.ours, 1);
  EXPECT_EQ(n.retuned, 1);
  EXPECT_EQ(n.retuned_ours, 1);
  EXPECT_EQ(count_completed(rep).ours, 0);
}

TEST(ThesisRetune, BadWeightsFilesAreNamed) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mpcgen_thesis_retune_test";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "table_7_3_1_dynamic_12_m_s.weights.yaml").string();
  std::filesystem::remove(file);
  ThesisReproduction rep;
  ThesisComparison c;
  c.run = find_thesis_run(kRetunedTable, "dynamic, 12 m/s");
  rep.runs.push_back(c);
  try {
    run_retuned_table(rep, generated_variants(), dir.string(), dir.string());
    ADD_FAILURE() << "a missing weights file was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(file + ":1:1: error: cannot read the weights file"), std::string::npos)
        << e.what();
  }
  std::ofstream(file) << "variant: kin_lat_hp25_runtime\nweights:\n  Q.X: 1\n";
  try {
    run_retuned_table(rep, generated_variants(), dir.string(), dir.string());
    ADD_FAILURE() << "weights of another variant were accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(file + ":1:10: error: holds weights of kin_lat_hp25_runtime, Table 7.3.1 "
                                                "'dynamic, 12 m/s' is driven by dyn_lat_hp25_runtime"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}
