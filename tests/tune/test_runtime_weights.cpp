// The generated adapter's run-time values: named from the solver's kRuntimeFields, kept across
// reset(), and with the description's defaults the run-time variant drives the corner exactly as
// its literal sibling (examples/thesis/kin_lat_hp25.yaml) does.
#include <gtest/gtest.h>

#include <memory>

#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/control/variant_registry.h"
#include "mpcgen/sim/road/thesis_corner.h"
#include "mpcgen/sim/tune/weights_file.h"

using namespace mpcgen::sim;

namespace {

Indicators corner_run(Controller& controller, const PiSettings& pi = {}) {
  const VehicleParams params;
  std::unique_ptr<Plant> plant = make_plant(PlantKind::kDynamicLinear, params);
  Scenario scenario;
  scenario.pi = pi;
  scenario.profile_settings.v_cap = 10.0;
  scenario.profile_settings.mu = params.mu;
  scenario.record_log = false;
  return run_closed_loop(make_thesis_corner({}), *plant, controller, scenario, params).indicators;
}

}  // namespace

TEST(RuntimeWeights, NamedFromTheSolversFields) {
  const auto c = generated_variants().create("kin_lat_hp25_runtime");
  std::vector<std::string> names;
  for (const RuntimeValue& v : c->runtime_values()) names.push_back(v.name);
  EXPECT_EQ(names, (std::vector<std::string>{"Q.X", "Q.Y", "Q.psi", "Q.v", "R.delta", "P.X", "P.Y", "P.psi", "P.v",
                                             "tube_soft.weight", "tube_soft.quadratic_weight"}));
  // examples/runtime_data/kin_lat_hp25_runtime.yaml's defaults
  EXPECT_EQ(c->runtime_values()[0].value, 100.0);
  EXPECT_EQ(c->runtime_values()[4].value, 10.0);
  EXPECT_EQ(c->runtime_values()[9].value, 100000.0);
  EXPECT_TRUE(generated_variants().create("kin_lat_hp25")->runtime_values().empty());
}

TEST(RuntimeWeights, OverridesSurviveReset) {
  const auto c = generated_variants().create("kin_lat_hp25_runtime");
  ASSERT_TRUE(c->set_runtime_value("R.delta", 42.0));
  EXPECT_FALSE(c->set_runtime_value("R.gamma", 1.0));
  c->reset();
  EXPECT_EQ(c->runtime_values()[4].value, 42.0);
}

TEST(RuntimeWeights, DefaultsDriveAsTheLiteralSolver) {
  const auto literal = generated_variants().create("kin_lat_hp25");
  const auto runtime = generated_variants().create("kin_lat_hp25_runtime");
  const Indicators a = corner_run(*literal), b = corner_run(*runtime);
  EXPECT_FALSE(a.failure());
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_NEAR(a.zmax_cm, b.zmax_cm, 1e-6);
  EXPECT_NEAR(a.dz_cm, b.dz_cm, 1e-6);
  EXPECT_NEAR(a.udev_deg, b.udev_deg, 1e-6);
}

TEST(RuntimeWeights, DynamicDefaultsDriveAsTheLiteralSolver) {
  // examples/runtime_data/dyn_lat_hp25_runtime.yaml against examples/thesis/dyn_lat_hp25.yaml
  const auto literal = generated_variants().create("dyn_lat_hp25");
  const auto runtime = generated_variants().create("dyn_lat_hp25_runtime");
  std::vector<std::string> names;
  for (const RuntimeValue& v : runtime->runtime_values()) names.push_back(v.name);
  EXPECT_EQ(names, (std::vector<std::string>{"Q.X", "Q.Y", "Q.psi", "Q.vx", "Q.vy", "Q.r", "R.delta", "P.X", "P.Y",
                                             "P.psi", "P.vx", "P.vy", "P.r", "tube_soft.weight",
                                             "tube_soft.quadratic_weight"}));
  const Indicators a = corner_run(*literal), b = corner_run(*runtime);
  EXPECT_FALSE(a.failure());
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_NEAR(a.zmax_cm, b.zmax_cm, 1e-6);
  EXPECT_NEAR(a.dz_cm, b.dz_cm, 1e-6);
  EXPECT_NEAR(a.udev_deg, b.udev_deg, 1e-6);
}

TEST(RuntimeWeights, ChangedWeightsChangeTheRun) {
  const auto c = generated_variants().create("kin_lat_hp25_runtime");
  const Indicators before = corner_run(*c);
  PiSettings pi;
  tune::apply_weights({{"Q.X", 0.1}, {"Q.Y", 0.1}, {"R.delta", 1000.0}, {"pi.kp", 2.0}}, "", *c, pi);
  EXPECT_EQ(pi.kp, 2.0);
  const Indicators after = corner_run(*c, pi);
  EXPECT_FALSE(before.failure());
  EXPECT_TRUE(after.failure());  // barely weighted tracking leaves the road
  EXPECT_THROW(tune::apply_weights({{"Q.Z", 1.0}}, "", *c, pi), std::invalid_argument);
}
