// The harness's references and timing with a real (if unconstrained) tracking MPC: the thesis's
// kinematic results should be within reach before the generated solvers are plugged in.
#include <gtest/gtest.h>

#include "corner_drive.h"
#include "lq_tracking_mpc.h"
#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/control/generated_mpc.h"
#include "mpcgen/sim/report/run_log_csv.h"
#include "mpcgen/sim/road/thesis_corner.h"

namespace mpcgen::sim {
namespace {

TEST(LqTrackingMpc, KinematicModelOnKinematicPlantTracksWithinTwoCentimetres) {
  GeneratedMpc<lq::KinLat<25>> mpc("lq_kin_lat_hp25");
  const RunResult run = drive(mpc, PlantKind::kKinematic, Strategy::kCruise, ProfileKind::kVmax);
  EXPECT_FALSE(run.indicators.failure()) << indicator_table_row(run);
  EXPECT_LT(run.indicators.zmax_cm, 2.0) << indicator_table_row(run);
}

TEST(LqTrackingMpc, DecoupledOnBothPlantsStaysOnTheRoad) {
  GeneratedMpc<lq::KinLat<25>> mpc("lq_kin_lat_hp25");
  for (PlantKind plant : {PlantKind::kKinematic, PlantKind::kDynamicLinear}) {
    const RunResult run = drive(mpc, plant, Strategy::kDecoupled, ProfileKind::kVmax);
    EXPECT_FALSE(run.indicators.failure()) << indicator_table_row(run);
  }
}

}  // namespace
}  // namespace mpcgen::sim
