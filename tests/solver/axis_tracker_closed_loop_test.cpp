// The axis tracker example (examples/tracker/axis_jerk_hp40.yaml: R = 0, a snap-change cost S,
// bounds on velocity, acceleration, jerk and snap) in closed loop on an exact plant: the chain
// position -> jerk integrated in closed form over each period (written here, not taken from the
// solver), driven through the point-to-point moves mpcbench times (bench_driver.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>

#include "axis_jerk_hp40.h"
#include "mpcbench/point_to_point.h"

namespace {

using T = axis_jerk_hp40::Traits;
namespace st = axis_jerk_hp40::state;

constexpr double kVelocityLimit = 2, kAccelerationLimit = 4, kJerkLimit = 20, kSnapLimit = 200;

struct AxisState {
  double p = 0, v = 0, a = 0, j = 0;
};

// One period with the snap s held: the exact solution of p' = v, v' = a, a' = j, j' = s.
AxisState advance(const AxisState& x, double s, double t) {
  const double t2 = t * t, t3 = t2 * t, t4 = t3 * t;
  return {x.p + x.v * t + x.a * t2 / 2 + x.j * t3 / 6 + s * t4 / 24, x.v + x.a * t + x.j * t2 / 2 + s * t3 / 6,
          x.a + x.j * t + s * t2 / 2, x.j + s * t};
}

TEST(AxisTrackerClosedLoop, SettlesOnEveryTargetWithinTheBounds) {
  static T::Workspace ws{};
  static T::Input in{};
  T::Solution sol{};
  T::Info info{};
  T::default_data(in);
  T::reset(ws);
  const double ts = static_cast<double>(T::kSamplingTime);
  const int steps_per_target = static_cast<int>(std::lround(mpcbench::kPointToPointHold / ts));
  AxisState x;
  int not_optimal = 0, most_iterations = 0;
  double largest_v = 0, largest_a = 0, largest_j = 0, largest_snap = 0;
  double worst_position = 0, worst_velocity = 0, worst_acceleration = 0;  // at the end of each hold
  for (double target : mpcbench::kPointToPointTargets) {
    for (int k = 0; k < steps_per_target; ++k) {
      for (int i = 0; i <= T::kHorizon; ++i) in.zref[i][st::p] = target;
      in.x0[st::p] = x.p;
      in.x0[st::v] = x.v;
      in.x0[st::a] = x.a;
      in.x0[st::j] = x.j;
      not_optimal += T::solve(in, T::default_settings(), ws, sol, info) != T::Status::kOptimal;
      most_iterations = std::max(most_iterations, info.iterations);
      const double snap = sol.u[0][0];
      in.u_prev[0] = snap;
      x = advance(x, snap, ts);
      largest_v = std::max(largest_v, std::fabs(x.v));
      largest_a = std::max(largest_a, std::fabs(x.a));
      largest_j = std::max(largest_j, std::fabs(x.j));
      largest_snap = std::max(largest_snap, std::fabs(snap));
    }
    worst_position = std::max(worst_position, std::fabs(x.p - target));
    worst_velocity = std::max(worst_velocity, std::fabs(x.v));
    worst_acceleration = std::max(worst_acceleration, std::fabs(x.a));
  }
  std::printf("[ axis_jerk_hp40 ] %zu moves: at the end of a hold |p - target| <= %.2e m, |v| <= %.2e m/s, "
              "|a| <= %.2e m/s^2; |v| up to %.4f m/s, |a| up to %.4f m/s^2, |j| up to %.3f m/s^3, |snap| up to %.1f, "
              "%d not optimal, at most %d QP iterations\n",
              std::size(mpcbench::kPointToPointTargets), worst_position, worst_velocity, worst_acceleration, largest_v,
              largest_a, largest_j, largest_snap, not_optimal, most_iterations);
  EXPECT_EQ(not_optimal, 0);
  // Every move settles within its hold: at the target to 5 mm, at rest (the tail of the approach,
  // a lightly damped swing of a few cm, has decayed to below 5 mm/s and 0.05 m/s^2).
  EXPECT_LE(worst_position, 5e-3);
  EXPECT_LE(worst_velocity, 5e-3);
  EXPECT_LE(worst_acceleration, 0.05);
  // The bounds hold on the plant (the model is exact), and the moves reach them.
  EXPECT_LE(largest_v, kVelocityLimit + 1e-6);
  EXPECT_LE(largest_a, kAccelerationLimit + 1e-6);
  EXPECT_LE(largest_j, kJerkLimit + 1e-6);
  EXPECT_LE(largest_snap, kSnapLimit + 1e-6);
  EXPECT_GE(largest_v, kVelocityLimit - 1e-3) << "the long moves must run at the velocity bound";
  EXPECT_GE(largest_a, kAccelerationLimit - 1e-3) << "and at the acceleration bound";
}

}  // namespace
