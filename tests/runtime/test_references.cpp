#include <gtest/gtest.h>

#include <cmath>

#include "mpcgen/sim/reference/reference_builder.h"
#include "mpcgen/sim/road/thesis_corner.h"
#include "mpcgen/sim/reference/waypoint_finder.h"

namespace mpcgen::sim {
namespace {

TEST(ReferenceSteering, KinematicIsAtanOfWheelbaseTimesCurvature) {
  const VehicleParams p;
  EXPECT_NEAR(reference_steering(p, ReferenceModel::kKinematic, 1 / 7.0, 7.0), std::atan(p.wheelbase() / 7.0),
              1e-15);
  EXPECT_EQ(reference_steering(p, ReferenceModel::kKinematic, 0.0, 10.0), 0.0);
}

TEST(ReferenceSteering, SteadyStateAddsUndersteer) {
  const VehicleParams p;
  const double k_us = p.mass / p.wheelbase() * (p.lr / p.cf - p.lf / p.cr);
  EXPECT_NEAR(p.understeer_gradient(), k_us, 1e-15);
  EXPECT_GT(k_us, 0.0);  // lr > lf with equal stiffness: the SRX understeers
  const double kappa = 0.02, v = 15.0;
  EXPECT_NEAR(reference_steering(p, ReferenceModel::kSteadyState, kappa, v),
              std::atan(p.wheelbase() * kappa) + k_us * v * v * kappa, 1e-15);
}

TEST(ReferenceBuilder, FillsStatesInputsAndUnwrapsHeading) {
  const Path path = make_thesis_corner();
  SpeedProfile profile;
  profile.speed.assign(path.size(), 7.0);
  profile.acceleration.assign(path.size(), -8.0);  // beyond the limits: clamped to -5
  const VehicleParams p;
  ReferenceBuilder kin(path, profile, p, ReferenceModel::kKinematic);
  std::vector<StageReference> out;
  const std::vector<std::size_t> idx{1000, 1002, 1005};
  WaypointSelection sel;
  sel.index = idx;
  for (std::size_t k : idx) sel.s.push_back(path[k].s);
  kin.build(sel, 2 * M_PI + path[1000].heading, out);  // the vehicle has turned a full lap more
  ASSERT_EQ(out.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const Waypoint& w = path[idx[i]];
    EXPECT_EQ(out[i].X, w.x);
    EXPECT_EQ(out[i].Y, w.y);
    EXPECT_NEAR(out[i].psi, w.heading + 2 * M_PI, 1e-12);
    EXPECT_EQ(out[i].v, 7.0);
    EXPECT_EQ(out[i].vy, 0.0);
    EXPECT_NEAR(out[i].r, 1.0, 1e-12);
    EXPECT_NEAR(out[i].delta, std::atan(p.wheelbase() / 7.0), 1e-12);
    EXPECT_EQ(out[i].a, -5.0);
    EXPECT_EQ(out[i].waypoint, idx[i]);
  }
  ReferenceBuilder dyn(path, profile, p, ReferenceModel::kSteadyState);
  dyn.build(sel, path[1000].heading, out);
  const double vy = 7.0 / 7.0 * (p.lr - p.mass * p.lf * 49.0 / (p.wheelbase() * p.cr));
  EXPECT_NEAR(out[0].vy, vy, 1e-12);
  EXPECT_NEAR(out[0].psi, path[1000].heading - std::atan2(vy, 7.0), 1e-12);
}

TEST(ReferenceBuilder, InterpolatesBetweenWaypoints) {
  CornerGeometry arc;
  arc.transition_length = 0.0;  // a plain arc, to compare with the circle
  const Path path = make_thesis_corner(arc);
  SpeedProfile profile;
  for (std::size_t k = 0; k < path.size(); ++k) {
    profile.speed.push_back(5.0 + 0.01 * k);  // linear in the index, so interpolation is exact
    profile.acceleration.push_back(0.0);
  }
  ReferenceBuilder builder(path, profile, VehicleParams{}, ReferenceModel::kKinematic);
  WaypointSelection sel;
  sel.interpolated = true;
  sel.index = {1000};
  sel.s = {0.25 * path[1000].s + 0.75 * path[1001].s};
  std::vector<StageReference> out;
  builder.build(sel, path[1000].heading, out);
  const double radius = 7.0, phi = (sel.s[0] - 30.0) / radius;
  EXPECT_NEAR(out[0].X, 30.0 + radius * std::sin(phi), 1e-4);  // chord vs arc: d^2 / 8R = 3e-5
  EXPECT_NEAR(out[0].Y, radius * (1 - std::cos(phi)), 1e-4);
  EXPECT_NEAR(out[0].psi, phi, 1e-9);
  EXPECT_NEAR(out[0].v, 5.0 + 0.01 * 1000.75, 1e-9);
}

}  // namespace
}  // namespace mpcgen::sim
