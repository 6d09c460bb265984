// Closed-loop acceptance tests of issue 3 on the generated solvers; each test skips when the
// variant is not part of this build (its mpcgen_solver_<name> target does not exist).
#include <gtest/gtest.h>

#include <cmath>

#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/report/run_log_csv.h"
#include "mpcgen/sim/road/thesis_corner.h"
#include "mpcgen/sim/control/variant_registry.h"

namespace mpcgen::sim {
namespace {

RunResult drive(const std::string& variant, PlantKind plant_kind, Strategy strategy, double cruise = 10.0,
               KinematicHeading heading = KinematicHeading::kCourse) {
  const Path path = make_thesis_corner();
  auto controller = generated_variants().create(variant);
  auto plant = make_plant(plant_kind, VehicleParams{});
  Scenario scenario;
  scenario.strategy = strategy;
  scenario.profile_settings.constant_speed = cruise;
  scenario.record_log = false;
  scenario.kinematic_heading = heading;
  return run_closed_loop(path, *plant, *controller, scenario);
}

#define REQUIRE_VARIANT(name) \
  if (!generated_variants().contains(name)) GTEST_SKIP() << name " is not built"

TEST(GeneratedVariants, KinematicMpcOnKinematicPlantAt10MetresPerSecond) {
  REQUIRE_VARIANT("kin_lat_hp25");
  const RunResult run = drive("kin_lat_hp25", PlantKind::kKinematic, Strategy::kCruise);
  EXPECT_FALSE(run.indicators.failure()) << indicator_table_row(run);
  EXPECT_LT(run.indicators.zmax_cm, 2.0) << indicator_table_row(run);  // the thesis reports ~0
}

// Kinematic variants get the course angle and speed (KinematicHeading::kCourse): fed the yaw angle
// and vx instead, kin_lat_hp25 leaves the road at 10 m/s on this corner (docs/simulator.md).
TEST(GeneratedVariants, EveryStrategyCompletesTheCornerOnTheLinearTyrePlant) {
  const struct { const char* variant; Strategy strategy; } cases[] = {
      {"kin_lat_hp25", Strategy::kDecoupled}, {"kin_coupled_hp25", Strategy::kCoupled},
      {"dyn_lat_hp25", Strategy::kDecoupled}, {"dyn_coupled_hp25", Strategy::kCoupled},
      {"kin_lat_hp25", Strategy::kCruise},    {"dyn_lat_hp25", Strategy::kCruise},
  };
  int ran = 0;
  for (const auto& c : cases) {
    if (!generated_variants().contains(c.variant)) continue;
    ++ran;
    const RunResult run =
        drive(c.variant, PlantKind::kDynamicLinear, c.strategy, 10.0, KinematicHeading::kCourse);
    EXPECT_FALSE(run.indicators.failure()) << indicator_table_row(run);
  }
  if (ran == 0) GTEST_SKIP() << "no generated variant is built";
}

// The stage-wise QP method in the closed loop: dyn_coupled_hp25's controller at Hp = 100
// (examples/long_horizon/) drives the corner on the linear-tyre plant, every QP solved to optimality.
TEST(GeneratedVariants, StagewiseLongHorizonCompletesTheCorner) {
  REQUIRE_VARIANT("dyn_coupled_hp100_ipm");
  const RunResult run = drive("dyn_coupled_hp100_ipm", PlantKind::kDynamicLinear, Strategy::kCoupled);
  EXPECT_FALSE(run.indicators.failure()) << indicator_table_row(run);
  EXPECT_EQ(run.indicators.nonoptimal_steps, 0) << indicator_table_row(run);
  EXPECT_GT(run.indicators.steps, 500) << indicator_table_row(run);
}

// Deadline mode in the closed loop: with one active-set change per solve most solves hit the
// deadline; the loop applies their fallback input, counts them (Indicators::deadline_steps, the
// "deadline=N" of the result) and the applied steering stays within kin_lat_hp25's hard limits
// (|delta| <= 50 deg, |d delta| <= 0.4 deg per 0.01 s step, examples/thesis/kin_lat_hp25.yaml).
TEST(GeneratedVariants, DeadlineSolvesAreCountedAndTheirInputIsApplied) {
  REQUIRE_VARIANT("kin_lat_hp25");
  const Path path = make_thesis_corner();
  auto controller = generated_variants().create("kin_lat_hp25");
  ASSERT_TRUE(controller->set_deadline_changes(1));
  auto plant = make_plant(PlantKind::kKinematic, VehicleParams{});
  Scenario scenario;
  scenario.strategy = Strategy::kCruise;
  scenario.profile_settings.constant_speed = 10.0;
  scenario.initial_offset = 0.5;
  scenario.record_log = true;
  const RunResult run = run_closed_loop(path, *plant, *controller, scenario);
  int logged = 0;
  for (const auto& step : run.log) {
    logged += step.status == 5;  // Status::kDeadline
    EXPECT_LE(std::fabs(step.delta), 50.0 * M_PI / 180.0 + 1e-12);
  }
  EXPECT_GT(run.indicators.deadline_steps, 0) << indicator_table_row(run);
  EXPECT_EQ(run.indicators.deadline_steps, logged);
  EXPECT_GE(run.indicators.nonoptimal_steps, run.indicators.deadline_steps);
  EXPECT_LE(run.indicators.max_steering_rate_deg_s, 0.4 / 0.01 * (1 + 1e-9)) << indicator_table_row(run);
  EXPECT_NE(indicator_table_row(run).find("deadline=" + std::to_string(logged)), std::string::npos);
}

}  // namespace
}  // namespace mpcgen::sim
