// The robust variants (examples/robust/: the thesis's models, weights and limits over 25 stages
// that look 1.05 s ahead) on the plants they were designed for: they recover from every initial
// offset up to 0.9 m and drive the sharp corner, and the steering actually applied to the car
// never moves faster than the 40 deg/s the descriptions allow. Skipped for a variant this build
// does not have.
#include <gtest/gtest.h>

#include <cmath>

#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/thesis/robustness_sweep.h"
#include "mpcgen/sim/report/run_log_csv.h"
#include "mpcgen/sim/road/thesis_corner.h"
#include "mpcgen/sim/control/variant_registry.h"

namespace mpcgen::sim {
namespace {

constexpr double kSteeringRateLimit = 40.0 * M_PI / 180.0;  // input_rates.delta in every robust description

struct Case {
  const char* variant;
  Strategy strategy;
};
constexpr Case kRobustVariants[] = {{"kin_lat_robust", Strategy::kDecoupled},
                                    {"kin_coupled_robust", Strategy::kCoupled},
                                    {"dyn_lat_robust", Strategy::kDecoupled},
                                    {"dyn_coupled_robust", Strategy::kCoupled}};

RunResult drive(const Case& c, PlantKind plant_kind, double offset, double transition) {
  CornerGeometry corner;
  corner.transition_length = transition;
  const Path path = make_thesis_corner(corner);
  auto controller = generated_variants().create(c.variant);
  auto plant = make_plant(plant_kind, VehicleParams{});
  Scenario scenario;
  scenario.strategy = c.strategy;
  scenario.initial_offset = offset;
  scenario.record_log = true;
  return run_closed_loop(path, *plant, *controller, scenario);
}

// Largest |delta_k - delta_{k-1}| / Ts of the steering applied to the plant, the first step
// against the steering the car starts with (the stage-0 reference: the corner starts straight).
double largest_applied_steering_rate(const RunResult& run, double ts = 0.01) {
  if (run.log.empty()) return 0;
  double largest = std::fabs(run.log[0].delta - run.log[0].delta_ref) / ts;
  for (std::size_t k = 1; k < run.log.size(); ++k) {
    const double dt = run.log[k].t - run.log[k - 1].t;
    largest = std::max(largest, std::fabs(run.log[k].delta - run.log[k - 1].delta) / dt);
  }
  return largest;
}

class RobustVariant : public ::testing::TestWithParam<PlantKind> {};

TEST_P(RobustVariant, RecoversFromOffsetsOnTheSharpAndTheEasedCornerWithinTheSteeringRate) {
  int ran = 0;
  for (const Case& c : kRobustVariants) {
    if (!generated_variants().contains(c.variant)) continue;
    ++ran;
    for (const double transition : {0.0, 6.0}) {
      for (const double offset : {0.0, 0.3, 0.6, 0.9}) {
        const RunResult run = drive(c, GetParam(), offset, transition);
        const std::string what = indicator_table_row(run) + " from " + std::to_string(offset) +
                                 " m, transition " + std::to_string(transition) + " m";
        EXPECT_FALSE(run.indicators.failure()) << what;
        ASSERT_GT(run.log.size(), 100u) << what;
        // At the end of the drive the car is back on the centre line.
        EXPECT_LT(std::fabs(run.log.back().offset), 0.05) << what;
        for (const StepRecord& step : run.log) ASSERT_EQ(step.status, 0) << what << " at t = " << step.t;
        EXPECT_LE(largest_applied_steering_rate(run), kSteeringRateLimit * (1 + 1e-6)) << what;
      }
    }
  }
  if (ran == 0) GTEST_SKIP() << "no robust variant is built";
}

INSTANTIATE_TEST_SUITE_P(Plants, RobustVariant, ::testing::Values(PlantKind::kKinematic, PlantKind::kDynamicLinear),
                         [](const ::testing::TestParamInfo<PlantKind>& info) {
                           return info.param == PlantKind::kKinematic ? std::string("Kinematic")
                                                                      : std::string("LinearTyres");
                         });

// Table 7.3.1's stability test (constant speed through the corner, linear-tyre plant) with the
// robust lateral variants: the thesis's kinematic controller completed up to 14 m/s and its
// dynamic one up to 15 m/s.
TEST(RobustVariantTable731, KinematicCompletesTo14AndDynamicTo15MetresPerSecond) {
  const struct { const char* variant; double up_to; } cases[] = {{"kin_lat_robust", 14.0}, {"dyn_lat_robust", 15.0}};
  int ran = 0;
  for (const auto& c : cases) {
    if (!generated_variants().contains(c.variant)) continue;
    ++ran;
    for (double v = 10.0; v <= c.up_to; v += 1.0) {
      const Path path = make_thesis_corner();
      auto controller = generated_variants().create(c.variant);
      auto plant = make_plant(PlantKind::kDynamicLinear, VehicleParams{});
      Scenario scenario;
      scenario.strategy = Strategy::kCruise;
      scenario.profile_settings.constant_speed = v;
      scenario.record_log = true;
      const RunResult run = run_closed_loop(path, *plant, *controller, scenario);
      EXPECT_FALSE(run.indicators.failure()) << indicator_table_row(run) << " at " << v << " m/s";
      EXPECT_LE(largest_applied_steering_rate(run), kSteeringRateLimit * (1 + 1e-6)) << c.variant << " at " << v;
    }
  }
  if (ran == 0) GTEST_SKIP() << "no robust lateral variant is built";
}

// The sweep runs exactly the closed loops its grid names, in grid order whatever the threads do:
// each of its runs against the same closed loop driven directly.
TEST(RobustnessSweep, RunsEveryGridPointLikeADirectClosedLoop) {
  if (!generated_variants().contains("kin_lat_hp25") || !generated_variants().contains("kin_lat_robust"))
    GTEST_SKIP() << "kin_lat_hp25 or kin_lat_robust is not built";
  RobustnessGrid grid;
  grid.variants = {"kin_lat_hp25", "kin_lat_robust"};
  grid.plants = {PlantKind::kKinematic};
  grid.speeds = {10.0};
  grid.transitions = {0.0, 6.0};
  grid.offsets = {0.0, 0.6};
  grid.threads = 2;
  const RobustnessSweep sweep = run_robustness_sweep(generated_variants(), grid);
  ASSERT_EQ(sweep.runs.size(), 8u);
  std::size_t k = 0;
  for (const std::string& variant : grid.variants)
    for (double transition : grid.transitions)
      for (double offset : grid.offsets) {
        const RobustnessRun& r = sweep.runs[k++];
        EXPECT_EQ(r.variant, variant);
        EXPECT_EQ(r.transition, transition);
        EXPECT_EQ(r.offset, offset);
        CornerGeometry corner;
        corner.transition_length = transition;
        auto controller = generated_variants().create(variant);
        auto plant = make_plant(PlantKind::kKinematic, VehicleParams{});
        Scenario scenario;
        scenario.initial_offset = offset;
        scenario.profile_settings.v_cap = 10.0;
        const RunResult direct = run_closed_loop(make_thesis_corner(corner), *plant, *controller, scenario);
        EXPECT_EQ(r.recovered, !direct.indicators.failure() && direct.indicators.nonoptimal_steps == 0) << variant;
        EXPECT_DOUBLE_EQ(r.zmax_cm, direct.indicators.zmax_cm) << variant;
        // The indicator divides by Ts, the log by the logged times' differences: equal to rounding.
        EXPECT_NEAR(r.max_rate_deg_s, largest_applied_steering_rate(direct) * 180.0 / M_PI, 1e-9 * r.max_rate_deg_s)
            << variant;
      }
  // The thesis formulation leaves the road from 0.6 m; the robust one recovers from everything.
  EXPECT_FALSE(sweep.runs[1].recovered);
  for (std::size_t i = 4; i < 8; ++i) EXPECT_TRUE(sweep.runs[i].recovered) << i;
  const std::string text = robustness_text(sweep);
  EXPECT_NE(text.find("kin_lat_robust"), std::string::npos);
  EXPECT_NE(text.find("4/4"), std::string::npos);
  const std::string md = robustness_markdown(sweep, "mpcsim --robustness");
  EXPECT_NE(md.find("| kin_lat_robust | 4/4 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace mpcgen::sim
