// Tuning specs and weights files: every malformed value is reported with its file, line and
// column and what was expected; a valid spec expands its scenarios as a sweep spec does.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "mpcgen/sim/control/variant_registry.h"
#include "mpcgen/sim/tune/tune_spec.h"
#include "mpcgen/sim/tune/weights_file.h"

using namespace mpcgen::sim;
using namespace mpcgen::sim::tune;

namespace {

const char* kValid =
    "name: t\n"
    "variant: kin_lat_hp25_runtime\n"
    "tune:\n"
    "  Q.X: [1, 1000]\n"
    "  R.delta: {min: 0.1, max: 100, start: 2}\n"
    "  pi.kp: [0.5, 10]\n"
    "fixed: {Q.psi: 3}\n"
    "scenarios:\n"
    "  defaults: {plant: linear, max_time: 20}\n"
    "  grid: {speed: [8, 10]}\n"
    "  runs: [{plant: kinematic, speed: 6}]\n"
    "objective: {failure_penalty: 500, zmax: 2, dz: 1, udev: 0.5}\n"
    "optimiser:\n"
    "  - {algorithm: GN_CRS2_LM, evaluations: 10}\n"
    "  - {algorithm: LN_SBPLX, evaluations: 5}\n"
    "seed: 42\n";

}  // namespace

TEST(TuneSpec, ValidSpecIsRead) {
  const TuneSpec spec = parse_tune_spec(kValid, "t.yaml", generated_variants());
  EXPECT_EQ(spec.name, "t");
  EXPECT_EQ(spec.variant, "kin_lat_hp25_runtime");
  ASSERT_EQ(spec.tuned.size(), 3u);
  EXPECT_EQ(spec.tuned[0].name, "Q.X");
  EXPECT_EQ(spec.tuned[0].start, 100.0);  // the description's Q_XX
  EXPECT_EQ(spec.tuned[1].start, 2.0);
  EXPECT_EQ(spec.tuned[2].start, PiSettings{}.kp);
  ASSERT_EQ(spec.fixed.size(), 1u);
  EXPECT_EQ(spec.fixed[0].value, 3.0);
  ASSERT_EQ(spec.scenarios.jobs.size(), 3u);
  for (const auto& job : spec.scenarios.jobs) EXPECT_EQ(job.settings.variant, "kin_lat_hp25_runtime");
  EXPECT_EQ(spec.scenarios.jobs[1].settings.speed, 10.0);
  EXPECT_EQ(spec.scenarios.jobs[2].settings.plant, "kinematic");
  EXPECT_EQ(spec.objective.failure_penalty, 500.0);
  EXPECT_EQ(spec.objective.udev, 0.5);
  ASSERT_EQ(spec.phases.size(), 2u);
  EXPECT_EQ(spec.phases[1].algorithm, "LN_SBPLX");
  EXPECT_EQ(spec.phases[1].evaluations, 5);
  EXPECT_EQ(spec.seed, 42u);
}

struct Malformed {
  const char* name;
  std::string text;
  std::string error;
};

class MalformedTuneSpec : public testing::TestWithParam<Malformed> {};

TEST_P(MalformedTuneSpec, ErrorNamesThePlace) {
  try {
    parse_tune_spec(GetParam().text, "bad.yaml", generated_variants());
    FAIL() << "no error";
  } catch (const sweep::SpecError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().error), std::string::npos) << e.what();
  }
}

namespace {

// A valid spec with line `line` (1-based) of kValid replaced.
std::string with_line(int line, const std::string& replacement) {
  std::string text = kValid, out;
  int n = 1;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    out += (n == line ? replacement : text.substr(start, end - start)) + "\n";
    start = end + 1;
    ++n;
  }
  return out;
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(
    Errors, MalformedTuneSpec,
    testing::Values(
        Malformed{"YamlSyntax", with_line(4, "  Q.X: [1, 1000"), "bad.yaml:5:"},
        Malformed{"UnknownTopKey", with_line(16, "sead: 42"), "bad.yaml:16:1: error: unknown key 'sead' in the tuning spec"},
        Malformed{"UnknownVariant", with_line(2, "variant: kin_lat_hp99"),
                  "bad.yaml:2:10: error: 'kin_lat_hp99' is not a variant of this build"},
        Malformed{"VariantWithoutRuntimeData", with_line(2, "variant: kin_lat_hp25"),
                  "bad.yaml:2:10: error: kin_lat_hp25 has no run-time weights"},
        Malformed{"UnknownWeight", with_line(4, "  Q.Z: [1, 1000]"),
                  "bad.yaml:4:3: error: 'Q.Z' is not a run-time weight of kin_lat_hp25_runtime (expected Q.X, Q.Y"},
        Malformed{"NonPositiveMin", with_line(4, "  Q.X: [0, 1000]"),
                  "bad.yaml:4:8: error: 'Q.X': min must be above 0 (the search is on a log scale)"},
        Malformed{"MaxBelowMin", with_line(4, "  Q.X: [10, 1]"), "bad.yaml:4:8: error: 'Q.X': max must be above min"},
        Malformed{"DefaultOutsideBounds", with_line(4, "  Q.X: [1, 10]"),
                  "bad.yaml:4:8: error: 'Q.X': the variant's value 100 is outside the bounds"},
        Malformed{"StartOutsideBounds", with_line(5, "  R.delta: {min: 0.1, max: 100, start: 200}"),
                  "bad.yaml:5:40: error: 'R.delta start': '200' is outside [0.1, 100]"},
        Malformed{"UnknownBoundKey", with_line(5, "  R.delta: {min: 0.1, max: 100, begin: 2}"),
                  "bad.yaml:5:33: error: unknown key 'begin' in 'R.delta' (expected min, max or start)"},
        Malformed{"TunedAndFixed", with_line(7, "fixed: {Q.X: 3}"), "bad.yaml:7:9: error: 'Q.X' is both tuned and fixed"},
        Malformed{"VariantInScenarios", with_line(10, "  grid: {speed: [8, 10], variant: kin_lat_hp25}"),
                  "bad.yaml:10:26: error: unknown key 'variant' in grid"},
        Malformed{"BadScenarioValue", with_line(10, "  grid: {speed: [8, -10]}"),
                  "bad.yaml:10:21: error: 'speed': '-10' is outside (0, 100]"},
        Malformed{"PiGainUnderCoupled",
                  "variant: dyn_coupled_hp25_runtime\ntune: {pi.kp: [1, 10]}\nscenarios: {runs: [{speed: 8}]}\n"
                  "optimiser: [{algorithm: LN_SBPLX, evaluations: 3}]\n",
                  "bad.yaml:2:8: error: 'pi.kp' has no effect: every scenario runs the coupled strategy"},
        Malformed{"NegativeObjectiveWeight", with_line(12, "objective: {failure_penalty: 500, zmax: -2}"),
                  "bad.yaml:12:41: error: 'zmax': '-2' is outside [0, 1e+12]"},
        Malformed{"UnknownAlgorithm", with_line(14, "  - {algorithm: LD_LBFGS, evaluations: 10}"),
                  "bad.yaml:14:17: error: 'LD_LBFGS' is not a derivative-free NLopt algorithm"},
        Malformed{"FractionalEvaluations", with_line(14, "  - {algorithm: GN_CRS2_LM, evaluations: 2.5}"),
                  "bad.yaml:14:42: error: 'evaluations': '2.5' is not a whole number"},
        Malformed{"PhaseWithoutBudget", with_line(14, "  - {algorithm: GN_CRS2_LM}"),
                  "bad.yaml:14:5: error: an optimiser phase has no 'evaluations'"},
        Malformed{"NegativeSeed", with_line(16, "seed: -1"), "bad.yaml:16:7: error: 'seed': '-1' is outside"},
        Malformed{"MissingOptimiser", "variant: kin_lat_hp25_runtime\ntune: {Q.X: [1, 1000]}\nscenarios: {runs: [{}]}\n",
                  "bad.yaml:1:1: error: the tuning spec has no 'optimiser'"}),
    [](const testing::TestParamInfo<Malformed>& info) { return std::string(info.param.name); });

TEST(WeightsFile, WrittenTextReadsBackExactly) {
  WeightsFile w;
  w.variant = "kin_lat_hp25_runtime";
  w.weights = {{"Q.X", 1073.9122165898368}, {"R.delta", 0.1 + 0.2}, {"pi.kp", 3.0}};
  const std::string file = testing::TempDir() + "/weights_roundtrip.yaml";
  std::ofstream(file) << weights_file_text(w, {"a comment"});
  const WeightsFile back = load_weights_file(file);
  EXPECT_EQ(back.variant, w.variant);
  ASSERT_EQ(back.weights.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.weights[i].name, w.weights[i].name);
    EXPECT_EQ(back.weights[i].value, w.weights[i].value);  // bit for bit
  }
  EXPECT_EQ(back.weights[1].line, 5);  // the comment, variant, weights:, Q.X, then R.delta
}

TEST(WeightsFile, ErrorsNameThePlace) {
  const std::string file = testing::TempDir() + "/weights_bad.yaml";
  auto error_of = [&](const std::string& text) {
    std::ofstream(file) << text;
    try {
      load_weights_file(file);
    } catch (const sweep::SpecError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("variant: v\nweights: {Q.X: nan}\n"), file + ":2:16: error: 'Q.X': 'nan' is not a finite number");
  EXPECT_EQ(error_of("variant: v\nwieghts: {Q.X: 1}\n"),
            file + ":2:1: error: unknown key 'wieghts' in a weights file (expected variant or weights)");
  EXPECT_EQ(error_of("weights: {Q.X: 1}\n"), file + ":1:1: error: the weights file has no 'variant'");
  EXPECT_EQ(error_of("variant: v\nweights: {Q.X: 1, Q.X: 2}\n"), file + ":2:19: error: 'Q.X' appears twice in weights");
}
