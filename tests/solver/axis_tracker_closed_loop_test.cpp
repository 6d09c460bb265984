// The axis tracker example (examples/tracker/axis_jerk_hp40.yaml: R = 0, a snap-change cost S,
// bounds on velocity, acceleration, jerk and snap) in closed loop on an exact plant: the chain
// position -> jerk integrated in closed form over each period (written here, not taken from the
// solver), driven through the point-to-point moves mpcbench times (bench_driver.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <vector>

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

// One controller step of the moves: the plant after it, the snap applied and the QP's changes.
struct Step {
  AxisState x;
  double snap;
  int iterations;
  bool optimal;
};

// Every step of the point-to-point moves with the given settings; `hold_ends` (if given) gets
// the index of each move's last step.
std::vector<Step> drive_moves(const T::Settings& settings, std::vector<std::size_t>* hold_ends = nullptr) {
  static T::Workspace ws{};
  static T::Input in{};
  T::Solution sol{};
  T::Info info{};
  T::default_data(in);
  T::reset(ws);
  const double ts = static_cast<double>(T::kSamplingTime);
  const int steps_per_target = static_cast<int>(std::lround(mpcbench::kPointToPointHold / ts));
  AxisState x;
  std::vector<Step> steps;
  for (double target : mpcbench::kPointToPointTargets) {
    for (int k = 0; k < steps_per_target; ++k) {
      for (int i = 0; i <= T::kHorizon; ++i) in.zref[i][st::p] = target;
      in.x0[st::p] = x.p;
      in.x0[st::v] = x.v;
      in.x0[st::a] = x.a;
      in.x0[st::j] = x.j;
      const bool optimal = T::solve(in, settings, ws, sol, info) == T::Status::kOptimal;
      const double snap = sol.u[0][0];
      in.u_prev[0] = snap;
      x = advance(x, snap, ts);
      steps.push_back({x, snap, info.iterations, optimal});
    }
    if (hold_ends != nullptr) hold_ends->push_back(steps.size() - 1);
  }
  return steps;
}

TEST(AxisTrackerClosedLoop, SettlesOnEveryTargetWithinTheBounds) {
  std::vector<std::size_t> hold_ends;
  const std::vector<Step> steps = drive_moves(T::default_settings(), &hold_ends);
  int not_optimal = 0, most_iterations = 0;
  double largest_v = 0, largest_a = 0, largest_j = 0, largest_snap = 0;
  double worst_position = 0, worst_velocity = 0, worst_acceleration = 0;  // at the end of each hold
  for (const Step& step : steps) {
    not_optimal += step.optimal ? 0 : 1;
    most_iterations = std::max(most_iterations, step.iterations);
    largest_v = std::max(largest_v, std::fabs(step.x.v));
    largest_a = std::max(largest_a, std::fabs(step.x.a));
    largest_j = std::max(largest_j, std::fabs(step.x.j));
    largest_snap = std::max(largest_snap, std::fabs(step.snap));
  }
  for (std::size_t m = 0; m < hold_ends.size(); ++m) {
    const AxisState& x = steps[hold_ends[m]].x;
    worst_position = std::max(worst_position, std::fabs(x.p - mpcbench::kPointToPointTargets[m]));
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


// Settings::shift_warm_start (the example's solver.warm_start: shifted) only changes the order in
// which the QP's constraints enter: the moves are the same to rounding, with fewer active-set
// changes than from the previous solve's set as it stands.
TEST(AxisTrackerClosedLoop, ShiftedWarmStartGivesTheSameMovesWithFewerChanges) {
  T::Settings same = T::default_settings(), shifted = T::default_settings();
  ASSERT_TRUE(shifted.warm_start && shifted.shift_warm_start) << "examples/tracker/axis_jerk_hp40.yaml asks for it";
  same.shift_warm_start = false;
  const std::vector<Step> a = drive_moves(same), b = drive_moves(shifted);
  ASSERT_EQ(a.size(), b.size());
  long changes_same = 0, changes_shifted = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_TRUE(a[k].optimal && b[k].optimal) << "step " << k;
    EXPECT_NEAR(a[k].snap, b[k].snap, 1e-6 * (1 + std::fabs(a[k].snap))) << "step " << k;
    changes_same += a[k].iterations;
    changes_shifted += b[k].iterations;
  }
  std::printf("[ axis_jerk_hp40 ] active-set changes over the moves: %ld from the previous set, %ld shifted\n",
              changes_same, changes_shifted);
  EXPECT_LT(changes_shifted, changes_same);
}

}  // namespace
