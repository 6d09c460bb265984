#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mpcgen/sim/reference/speed_profile.h"
#include "mpcgen/sim/road/thesis_corner.h"

namespace mpcgen::sim {
namespace {

Path circle(double radius, double spacing) {
  std::vector<double> x, y, w;
  const int n = static_cast<int>(2 * M_PI * radius / spacing);
  for (int i = 0; i < n; ++i) {
    x.push_back(radius * std::cos(i * spacing / radius));
    y.push_back(radius * std::sin(i * spacing / radius));
    w.push_back(2.0);
  }
  return Path::from_points("circle", x, y, w);
}

TEST(SpeedProfile, VmaxOnCirclesOfKnownRadius) {
  SpeedProfileSettings s;
  s.v_cap = 100.0;
  for (double radius : {5.0, 7.0, 20.0, 50.0}) {
    const std::vector<double> v = curvature_speed_limit(circle(radius, 0.05), s);
    for (double vi : v) ASSERT_NEAR(vi, std::sqrt(s.mu * s.gravity * radius), 1e-6) << radius;
  }
  s.v_cap = 10.0;
  for (double vi : curvature_speed_limit(circle(50.0, 0.05), s)) ASSERT_EQ(vi, 10.0);  // 18.5 capped
}

TEST(SpeedProfile, VmaxOnThesisCorner) {
  const Path path = make_thesis_corner();
  const SpeedProfile p = make_speed_profile(path, ProfileKind::kVmax, {});
  EXPECT_EQ(p.speed.front(), 10.0);
  EXPECT_EQ(p.speed.back(), 10.0);
  const std::size_t mid = path.size() / 2;
  EXPECT_NEAR(p.speed[mid], std::sqrt(0.7 * 9.81 * 7.0), 1e-6);
}

TEST(SpeedProfile, BrakingProfileRespectsLimitsAndReachesCornerSpeedBeforeEntry) {
  const Path path = make_thesis_corner();
  SpeedProfileSettings s;
  const SpeedProfile vmax = make_speed_profile(path, ProfileKind::kVmax, s);
  const SpeedProfile p = make_speed_profile(path, ProfileKind::kBraking, s);
  const double v_corner = *std::min_element(vmax.speed.begin(), vmax.speed.end());
  // Entry and exit where the road starts and stops bending (through the clothoids).
  const std::vector<double> rho = three_point_curvatures(path);
  std::size_t entry = 0, exit = 0;
  for (std::size_t i = 0; i < path.size(); ++i)
    if (rho[i] > s.corner_curvature) {
      if (entry == 0) entry = i;
      exit = i;
    }
  EXPECT_NEAR(path[entry].s, 30.0, 0.1);
  EXPECT_NEAR(path[exit].s, path.length() - 30.0, 0.1);
  for (std::size_t i = 0; i < path.size(); ++i) {
    ASSERT_LE(p.speed[i], vmax.speed[i] + 1e-12) << i;
    if (i + 1 < path.size()) {
      const double ds = path[i + 1].s - path[i].s;
      const double accel = (p.speed[i + 1] * p.speed[i + 1] - p.speed[i] * p.speed[i]) / (2 * ds);
      ASSERT_GE(accel, -s.brake_decel * (1 + 1e-9)) << i;
      ASSERT_LE(accel, s.exit_accel * (1 + 1e-9)) << i;
    }
    if (i >= entry && i <= exit) {
      ASSERT_NEAR(p.speed[i], v_corner, 1e-12) << i;
    }
  }
  // Braking starts (v_cap^2 - v_corner^2) / (2 a) before the corner.
  const double brake_length = (100.0 - v_corner * v_corner) / (2 * s.brake_decel);
  for (std::size_t i = 0; i < entry; ++i)
    if (path[i].s < path[entry].s - brake_length - 0.1) {
      ASSERT_EQ(p.speed[i], 10.0) << i;
    }
  EXPECT_EQ(p.speed.back() < 10.0, true);  // 30 m at 0.5 m/s^2 does not quite reach 10 m/s
  for (double a : p.acceleration) ASSERT_GE(a, -s.brake_decel * (1 + 1e-6));
}

TEST(SpeedProfile, ConstantProfile) {
  SpeedProfileSettings s;
  s.constant_speed = 13.0;
  const SpeedProfile p = make_speed_profile(make_thesis_corner(), ProfileKind::kConstant, s);
  for (std::size_t i = 0; i < p.speed.size(); ++i) {
    ASSERT_EQ(p.speed[i], 13.0);
    ASSERT_EQ(p.acceleration[i], 0.0);
  }
  EXPECT_THROW(parse_profile_kind("fast"), std::invalid_argument);
}

}  // namespace
}  // namespace mpcgen::sim
