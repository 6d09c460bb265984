#include <gtest/gtest.h>

#include "mpcgen/sim/control/pi_speed_controller.h"

namespace mpcgen::sim {
namespace {

TEST(PiSpeedController, SaturatesToAccelerationLimits) {
  PiSpeedController pi;
  EXPECT_EQ(pi.update(20.0, 10.0, 0.01), 1.0);
  pi.reset();
  EXPECT_EQ(pi.update(0.0, 10.0, 0.01), -5.0);
  pi.reset();
  EXPECT_NEAR(pi.update(10.1, 10.0, 0.01), 3.0 * 0.1 + 1.0 * 0.1 * 0.01, 1e-12);
}

TEST(PiSpeedController, AntiWindupStopsIntegratingWhileSaturated) {
  PiSpeedController pi;
  for (int i = 0; i < 1000; ++i) pi.update(15.0, 10.0, 0.01);  // 10 s saturated at +1
  EXPECT_EQ(pi.integral(), 0.0);
  // As soon as the error is gone the output leaves saturation instead of unwinding for seconds.
  EXPECT_LT(pi.update(15.0, 15.0, 0.01), 1e-9);
}

TEST(PiSpeedController, TracksSpeedOnAnIntegratorWithoutSteadyStateError) {
  PiSpeedController pi;
  double v = 7.0;
  for (int i = 0; i < 3000; ++i) v += (pi.update(8.0, v, 0.01) - 0.2) * 0.01;  // constant drag 0.2
  EXPECT_NEAR(v, 8.0, 1e-3);
  EXPECT_NEAR(pi.integral(), 0.2, 1e-3);
}

}  // namespace
}  // namespace mpcgen::sim
