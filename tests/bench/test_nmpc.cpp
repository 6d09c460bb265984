// The NMPC reference (runtime/bench/nmpc_solver.h) against the generated LTV solver: with a
// dynamically consistent reference (the kinematic model's own discrete rollout on a circle) and a
// small initial offset, nothing is active and the linearisation is accurate, so both must apply
// nearly the same first input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "kin_lat_hp25.h"
#include "mpcbench/nmpc_controller.h"

namespace {

using Traits = kin_lat_hp25::Traits;

struct Case {
  double radius;      // signed [m], + turns left
  double speed;       // [m/s]
  double dY, dpsi;    // initial offset from zref_0 [m], [rad]
};

Traits::Input circle_input(const Case& c) {
  Traits::Input in{};
  const double delta = std::atan(2.807 / c.radius);
  double z[Traits::kNumStates] = {3.0, -2.0, 0.4, c.speed};
  for (int i = 0; i <= Traits::kHorizon; ++i) {
    for (int k = 0; k < Traits::kNumStates; ++k) in.zref[i][k] = z[k];
    if (i == Traits::kHorizon) break;
    in.uref[i][0] = delta;
    in.param[i][0] = 0.0;
    double zn[Traits::kNumStates];
    Traits::discrete_dynamics(z, in.uref[i], in.param[i], zn);
    for (int k = 0; k < Traits::kNumStates; ++k) z[k] = zn[k];
  }
  for (int k = 0; k < Traits::kNumStates; ++k) in.x0[k] = in.zref[0][k];
  in.x0[1] += c.dY;
  in.x0[2] += c.dpsi;
  in.u_prev[0] = delta;
  return in;
}

TEST(Nmpc, FirstInputMatchesLtvOnConsistentCircle) {
  const Case cases[] = {{20.0, 8.0, 3e-4, 0.0}, {-12.0, 6.0, -2e-4, 5e-5}, {50.0, 10.0, 0.0, -1e-4}};
  mpcbench::NmpcSolver nmpc(mpcbench::nmpc_problem<Traits>());
  const double rate = 0.006981317007977318;  // the manifest's steering-rate limit per step
  for (const Case& c : cases) {
    const Traits::Input in = circle_input(c);
    auto ws = std::make_unique<Traits::Workspace>();
    Traits::reset(*ws);
    Traits::Solution sol{};
    Traits::Info info{};
    ASSERT_EQ(Traits::solve(in, Traits::default_settings(), *ws, sol, info), kin_lat_hp25::Status::kOptimal);
    nmpc.reset();
    const mpcbench::NmpcResult& r = nmpc.solve(mpcbench::nmpc_data<Traits>(in));
    ASSERT_TRUE(r.ok) << "Ipopt status " << r.ipopt_status;
    // Nothing active: every rate strictly inside its limit, no slack used.
    double previous = in.u_prev[0];
    for (int j = 0; j < Traits::kHorizon; ++j) {
      EXPECT_LT(std::fabs(sol.u[j][0] - previous), 0.9 * rate) << "radius " << c.radius << ", step " << j;
      previous = sol.u[j][0];
    }
    EXPECT_LT(r.slack[0], 1e-6);
    EXPECT_NEAR(r.u[0], sol.u[0][0], 1e-3) << "radius " << c.radius;
    // And the deviation from the reference is not trivially zero: the offset is being corrected.
    if (c.dY != 0.0 || c.dpsi != 0.0) {
      EXPECT_GT(std::fabs(sol.u[0][0] - in.uref[0][0]), 1e-5);
    }
    char diff[32];
    std::snprintf(diff, sizeof diff, "%.2e", r.u[0] - sol.u[0][0]);
    RecordProperty("du0_radius_" + std::to_string(static_cast<int>(c.radius)), diff);
  }
}

}  // namespace
