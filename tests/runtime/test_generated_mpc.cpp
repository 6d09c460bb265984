#include <gtest/gtest.h>

#include <algorithm>

#include "fake_solvers.h"
#include "mpcgen/sim/control/generated_mpc.h"
#include "mpcgen/sim/control/variant_registry.h"

namespace mpcgen::sim {
namespace {

std::vector<StageReference> numbered_stages(int n) {
  std::vector<StageReference> stages(n);
  for (int i = 0; i < n; ++i)
    stages[i] = {100.0 + i, 200.0 + i, 0.1 * i, 7.0 + i, 8.0 + i, 0.5 + i, 0.25 + i, 0.01 * i, -0.1 * i,
                 -2.0 - i, static_cast<std::size_t>(i)};
  return stages;
}

TEST(GeneratedMpc, FillsSolverInputByName) {
  GeneratedMpc<fake::KinLat> mpc("fake_kin_lat");
  EXPECT_EQ(mpc.horizon(), 10);
  EXPECT_FALSE(mpc.commands_acceleration());
  EXPECT_EQ(mpc.reference_model(), ReferenceModel::kKinematic);
  const VehicleState x{1.0, 2.0, 0.3, 9.0, 0.4, 0.05};
  const std::vector<StageReference> stages = numbered_stages(11);
  const Command u_prev{0.02, 0.5};
  mpc.compute({x, stages, u_prev});
  const auto& in = fake::KinLat::last_input;
  EXPECT_EQ(in.x0[0], 1.0);
  EXPECT_EQ(in.x0[2], 0.3);
  EXPECT_EQ(in.x0[3], 9.0);  // v is measured as vx
  for (int i = 0; i <= 10; ++i) {
    EXPECT_EQ(in.zref[i][0], 100.0 + i);
    EXPECT_EQ(in.zref[i][3], 7.0 + i);  // v
  }
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(in.uref[i][0], 0.01 * i);
    EXPECT_EQ(in.param[i][0], -2.0 - i);  // a_param
  }
  EXPECT_EQ(in.u_prev[0], 0.02);
}

TEST(GeneratedMpc, MapsDynamicStatesAndCoupledInputs) {
  GeneratedMpc<fake::DynLat> dyn("fake_dyn_lat");
  EXPECT_EQ(dyn.reference_model(), ReferenceModel::kSteadyState);
  const VehicleState x{1.0, 2.0, 0.3, 9.0, 0.4, 0.05};
  const std::vector<StageReference> stages = numbered_stages(26);
  dyn.compute({x, stages, Command{}});
  EXPECT_EQ(fake::DynLat::last_input.x0[4], 0.4);
  EXPECT_EQ(fake::DynLat::last_input.x0[5], 0.05);
  EXPECT_EQ(fake::DynLat::last_input.zref[3][3], 11.0);  // vx
  EXPECT_EQ(fake::DynLat::last_input.zref[3][4], 3.5);   // vy
  EXPECT_EQ(fake::DynLat::last_input.zref[3][5], 3.25);  // r

  GeneratedMpc<fake::KinCoupled> coupled("fake_kin_coupled");
  EXPECT_TRUE(coupled.commands_acceleration());
  coupled.compute({x, stages, Command{0.1, -1.0}});
  EXPECT_EQ(fake::KinCoupled::last_input.uref[2][1], -0.2);
  EXPECT_EQ(fake::KinCoupled::last_input.u_prev[1], -1.0);
  EXPECT_THROW(coupled.compute({x, numbered_stages(5), Command{}}), std::invalid_argument);
}

TEST(GeneratedMpc, UsesNamespaceFunctionsWhenTraitsLacksThem) {
  GeneratedMpc<fake::DynLatFree> mpc("fake_dyn_lat_free");
  const VehicleState x{1.0, 2.0, 0.3, 9.0, 0.4, 0.05};
  const ControllerOutput out = mpc.compute({x, numbered_stages(26), Command{}});
  EXPECT_STREQ(out.status_text, "optimal");
  EXPECT_EQ(out.iterations, 1);
}

TEST(GeneratedMpc, FallsBackToTheReferenceInputWhenASolveFails) {
  GeneratedMpc<fake::KinLat> mpc("fake_kin_lat");
  const VehicleState x{1.0, 2.0, 0.3, 9.0, 0.0, 0.0};
  std::vector<StageReference> stages = numbered_stages(11);
  stages[0].delta = 0.123;
  fake::KinLat::fail_next = true;
  const ControllerOutput out = mpc.compute({x, stages, Command{}});
  EXPECT_EQ(out.status, 2);
  EXPECT_STREQ(out.status_text, "infeasible");
  EXPECT_EQ(out.u.delta, 0.123);
  EXPECT_NE(mpc.compute({x, stages, Command{}}).u.delta, 0.123);  // the next solve is used again
}

TEST(GeneratedMpc, UnknownNamesFailAtConstruction) {
  try {
    GeneratedMpc<fake::UnknownState> mpc("odd_variant");
    FAIL() << "constructed";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("odd_variant: the harness has no state named 'omega'"),
              std::string::npos);
  }
}

TEST(VariantRegistry, CreatesRegisteredVariantsAndListsKnownOnError) {
  VariantRegistry registry;
  registry.add_generated<fake::KinLat>("fake_kin_lat");  // the one line a variant needs
  EXPECT_TRUE(registry.contains("fake_kin_lat"));
  EXPECT_EQ(registry.create("fake_kin_lat")->name(), "fake_kin_lat");
  EXPECT_THROW(registry.add_generated<fake::KinLat>("fake_kin_lat"), std::invalid_argument);
  try {
    registry.create("nope");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("built: fake_kin_lat"), std::string::npos);
  }
}

// The thesis study's variants (mpcsim --robustness's default) leave out the ones registered
// for another car or horizon; every variant can still be created by name.
TEST(VariantRegistry, ThesisStudyNamesLeaveOutTheOtherVariants) {
  VariantRegistry registry;
  registry.add_generated<fake::KinLat>("fake_thesis");
  registry.add_generated<fake::KinLat>("fake_other_car", false);
  EXPECT_EQ(registry.names(), (std::vector<std::string>{"fake_other_car", "fake_thesis"}));
  EXPECT_EQ(registry.thesis_study_names(), std::vector<std::string>{"fake_thesis"});
  EXPECT_EQ(registry.create("fake_other_car")->name(), "fake_other_car");
}

// The build's registry: the 1:10 car's and the long-horizon variants are registered, outside the study.
TEST(VariantRegistry, GeneratedOtherVariantsAreOutsideTheThesisStudy) {
  const VariantRegistry& registry = generated_variants();
  const std::vector<std::string> study = registry.thesis_study_names();
  int checked = 0;
  for (const char* name : {"kin_lat_f1tenth", "dyn_coupled_f1tenth", "dyn_coupled_hp100_ipm"}) {
    if (!registry.contains(name)) continue;
    ++checked;
    EXPECT_EQ(std::count(study.begin(), study.end(), name), 0) << name;
  }
  if (registry.contains("kin_lat_hp25")) {
    EXPECT_EQ(std::count(study.begin(), study.end(), "kin_lat_hp25"), 1);
  }
  if (checked == 0) GTEST_SKIP() << "none of them is built";
}

}  // namespace
}  // namespace mpcgen::sim
