#include <gtest/gtest.h>

#include <sstream>

#include "fake_solvers.h"
#include "corner_drive.h"
#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/control/generated_mpc.h"
#include "mpcgen/sim/report/run_log_csv.h"
#include "mpcgen/sim/road/thesis_corner.h"

namespace mpcgen::sim {
namespace {

TEST(ClosedLoop, CruiseOnKinematicPlantFollowsThePath) {
  GeneratedMpc<fake::KinLat> mpc("fake_kin_lat");
  const RunResult run = drive(mpc, PlantKind::kKinematic, Strategy::kCruise, ProfileKind::kVmax);
  const Indicators& k = run.indicators;
  EXPECT_FALSE(k.failure()) << indicator_table_row(run);
  EXPECT_TRUE(k.completed);
  EXPECT_LT(k.zmax_cm, 20.0);
  EXPECT_GT(k.distance, 80.0);
  EXPECT_EQ(run.profile, "constant");
  EXPECT_NEAR(run.log.back().vx, 10.0, 1e-9);  // a = 0 keeps the kinematic speed exactly
  EXPECT_EQ(k.steps, static_cast<int>(run.log.size()));
  EXPECT_EQ(k.iterations_max, 1);
  EXPECT_GT(k.tsol.max_us, 0.0);
  EXPECT_LE(k.tsol.median_us, k.tsol.p99_us);
  EXPECT_LE(k.tsol.p99_us, k.tsol.max_us);
}

TEST(ClosedLoop, DecoupledPiTracksTheProfileOnTheDynamicPlant) {
  GeneratedMpc<fake::DynLat> mpc("fake_dyn_lat");
  for (ProfileKind profile : {ProfileKind::kVmax, ProfileKind::kBraking}) {
    const RunResult run = drive(mpc, PlantKind::kDynamicLinear, Strategy::kDecoupled, profile);
    EXPECT_FALSE(run.indicators.failure()) << indicator_table_row(run);
    // In the corner the PI has brought the speed close to the 6.93 m/s limit.
    double corner_speed = 0.0;
    for (const StepRecord& r : run.log)
      if (r.s > 50.0 && r.s < 51.0) corner_speed = r.vx;
    EXPECT_NEAR(corner_speed, std::sqrt(0.7 * 9.81 * 7.0), 0.3) << to_string(profile);
  }
}

TEST(ClosedLoop, CoupledControllerCommandsAcceleration) {
  GeneratedMpc<fake::KinCoupled> mpc("fake_kin_coupled");
  const RunResult run = drive(mpc, PlantKind::kDynamicLinear, Strategy::kCoupled, ProfileKind::kBraking);
  EXPECT_FALSE(run.indicators.failure()) << indicator_table_row(run);
  double min_speed = 100.0;
  for (const StepRecord& r : run.log) min_speed = std::min(min_speed, r.vx);
  EXPECT_LT(min_speed, 7.5);
  GeneratedMpc<fake::KinLat> lateral("fake_kin_lat");
  EXPECT_THROW(drive(lateral, PlantKind::kKinematic, Strategy::kCoupled, ProfileKind::kVmax),
               std::invalid_argument);
  EXPECT_THROW(drive(mpc, PlantKind::kKinematic, Strategy::kDecoupled, ProfileKind::kVmax),
               std::invalid_argument);
}

TEST(ClosedLoop, ExcessiveCruiseSpeedLeavesTheRoadAndFails) {
  GeneratedMpc<fake::KinLat> mpc("fake_kin_lat");
  const RunResult run = drive(mpc, PlantKind::kDynamicPacejka, Strategy::kCruise, ProfileKind::kVmax, 16.0);
  EXPECT_TRUE(run.indicators.left_road) << indicator_table_row(run);
  EXPECT_TRUE(run.indicators.failure());
}

TEST(ClosedLoop, InitialOffsetIsRecoveredAndCountsInZmax) {
  GeneratedMpc<fake::KinLat> mpc("fake_kin_lat");
  const RunResult run = drive(mpc, PlantKind::kKinematic, Strategy::kCruise, ProfileKind::kVmax, 10.0, -0.5);
  EXPECT_NEAR(run.log.front().offset, -0.5, 1e-9);
  EXPECT_NEAR(run.indicators.zmax_cm, 50.0, 1e-6);
  EXPECT_FALSE(run.indicators.failure());
  EXPECT_LT(std::fabs(run.log.back().offset), 0.05);
}

TEST(RunLogCsv, WritesOneRowPerStep) {
  GeneratedMpc<fake::KinLat> mpc("fake_kin_lat");
  const RunResult run = drive(mpc, PlantKind::kKinematic, Strategy::kCruise, ProfileKind::kVmax);
  std::ostringstream out;
  write_run_log_csv(out, run);
  const std::string text = out.str();
  EXPECT_EQ(text.rfind("t,s,waypoint,X,Y,psi,vx,vy,r,delta,a,", 0), 0u);
  EXPECT_EQ(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')), run.log.size() + 1);
  EXPECT_NE(indicator_table_row(run).find("fake_kin_lat"), std::string::npos);
}

}  // namespace
}  // namespace mpcgen::sim

namespace mpcgen::sim {
namespace {

// Records the state each step was given, around the fake kinematic solver.
class RecordingController : public GeneratedMpc<fake::KinLat> {
 public:
  using GeneratedMpc::GeneratedMpc;
  ControllerOutput compute(const ControllerInput& in) override {
    seen.push_back(in.state);
    return GeneratedMpc::compute(in);
  }
  std::vector<VehicleState> seen;
};

TEST(ClosedLoop, CourseHeadingGivesKinematicControllersTheVelocityDirection) {
  const Path path = make_thesis_corner();
  Scenario scenario;
  scenario.strategy = Strategy::kCruise;
  scenario.kinematic_heading = KinematicHeading::kCourse;
  RecordingController mpc("fake_kin_lat");
  auto plant = make_plant(PlantKind::kDynamicLinear, VehicleParams{});
  const RunResult run = run_closed_loop(path, *plant, mpc, scenario);
  ASSERT_EQ(mpc.seen.size(), run.log.size());
  bool slipped = false;
  for (std::size_t i = 0; i < run.log.size(); ++i) {
    const StepRecord& r = run.log[i];
    EXPECT_NEAR(mpc.seen[i].psi, r.psi + std::atan2(r.vy, r.vx), 1e-5);  // the log rounds to 1e-6
    EXPECT_NEAR(mpc.seen[i].vx, std::hypot(r.vx, r.vy), 1e-5);
    slipped = slipped || std::fabs(r.vy) > 0.1;
  }
  EXPECT_TRUE(slipped);
  // On the kinematic plant there is no slip: both choices drive identically.
  auto a = make_plant(PlantKind::kKinematic, VehicleParams{}), b = make_plant(PlantKind::kKinematic, VehicleParams{});
  GeneratedMpc<fake::KinLat> c1("k"), c2("k");
  scenario.record_log = false;
  const RunResult course = run_closed_loop(path, *a, c1, scenario);
  scenario.kinematic_heading = KinematicHeading::kYaw;
  const RunResult yaw = run_closed_loop(path, *b, c2, scenario);
  EXPECT_EQ(course.indicators.zmax_cm, yaw.indicators.zmax_cm);
  EXPECT_THROW(parse_kinematic_heading("north"), std::invalid_argument);
}

}  // namespace
}  // namespace mpcgen::sim
