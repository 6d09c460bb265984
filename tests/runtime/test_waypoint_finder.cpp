#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mpcgen/sim/road/thesis_corner.h"
#include "mpcgen/sim/reference/waypoint_finder.h"

namespace mpcgen::sim {
namespace {

double dist(const Waypoint& w, double x, double y) { return std::hypot(w.x - x, w.y - y); }

// A point up to `max_offset` either side of the centre line at arc length s.
void point_near(const Path& path, std::size_t k, double offset, double& x, double& y) {
  x = path[k].x - offset * std::sin(path[k].heading);
  y = path[k].y + offset * std::cos(path[k].heading);
}

TEST(WaypointFinder, NearestMatchesBruteForceAlongADrive) {
  const Path path = make_thesis_corner();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> offset(-0.95, 0.95), advance(0.0, 0.4);
  WaypointFinder finder(path);
  double s = 0.0;
  std::size_t k = 0;
  while (k + 1 < path.size()) {
    double x, y;
    point_near(path, k, offset(rng), x, y);
    const std::size_t fast = finder.nearest(x, y), slow = brute_force_nearest(path, x, y);
    ASSERT_NEAR(dist(path[fast], x, y), dist(path[slow], x, y), 1e-12) << "s = " << s;
    s += advance(rng);
    while (k + 1 < path.size() && path[k].s < s) ++k;
  }
}

TEST(WaypointFinder, NearestRecoversFromStaleHintsOnRandomPositions) {
  const Path path = make_thesis_corner();
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::size_t> index(0, path.size() - 1);
  std::uniform_real_distribution<double> offset(-1.0, 1.0);
  std::uniform_int_distribution<int> hint_shift(-100, 100);  // hint up to ~4 m off
  WaypointFinder finder(path);
  for (int trial = 0; trial < 2000; ++trial) {
    const std::size_t k = index(rng);
    double x, y;
    point_near(path, k, offset(rng), x, y);
    const long hint = static_cast<long>(k) + hint_shift(rng);
    finder.reset(static_cast<std::size_t>(std::max(0L, hint)));
    const std::size_t fast = finder.nearest(x, y), slow = brute_force_nearest(path, x, y);
    ASSERT_NEAR(dist(path[fast], x, y), dist(path[slow], x, y), 1e-12) << "trial " << trial;
  }
}

TEST(WaypointFinder, HorizonMatchesBruteForceForBothSpacings) {
  const Path path = make_thesis_corner();
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::size_t> index(0, path.size() - 1);
  std::uniform_real_distribution<double> offset(-0.9, 0.9), speed(2.0, 16.0);
  for (StageSpacing spacing : {StageSpacing::kInterpolated, StageSpacing::kArcLength, StageSpacing::kThesisChord}) {
    WaypointSearchSettings settings;
    settings.spacing = spacing;
    WaypointFinder finder(path, settings);
    WaypointSelection fast, slow;
    for (int trial = 0; trial < 500; ++trial) {
      const std::size_t k = index(rng);
      double x, y;
      point_near(path, k, offset(rng), x, y);
      const double step = speed(rng) * 0.01;
      finder.reset(k);
      finder.find(x, y, step, 26, fast);
      brute_force_waypoints(path, x, y, step, 26, spacing, slow);
      ASSERT_EQ(fast.reached_end, slow.reached_end) << trial;
      ASSERT_NEAR(dist(path[fast.index[0]], x, y), dist(path[slow.index[0]], x, y), 1e-12);
      if (fast.index[0] != slow.index[0]) continue;  // equidistant tie: both choices are valid
      ASSERT_EQ(fast.index, slow.index) << "trial " << trial;
      ASSERT_EQ(fast.s, slow.s) << "trial " << trial;
      ASSERT_EQ(fast.interpolated, spacing == StageSpacing::kInterpolated);
    }
  }
}

TEST(WaypointFinder, StagesAreVTsApartFromTheVehiclesProjection) {
  const Path path = make_thesis_corner();
  WaypointFinder finder(path);
  WaypointSelection sel;
  finder.find(5.01, 0.2, 0.1, 26, sel);
  EXPECT_FALSE(sel.reached_end);
  EXPECT_TRUE(sel.interpolated);
  const double spacing = path[1].s - path[0].s;
  for (std::size_t i = 0; i < sel.index.size(); ++i) {
    EXPECT_NEAR(sel.s[i], 5.01 + 0.1 * i, 1e-9);
    EXPECT_NEAR(path[sel.index[i]].s, sel.s[i], spacing / 2 + 1e-12);  // the waypoint nearest
  }
  WaypointSearchSettings waypoint_stages;
  waypoint_stages.spacing = StageSpacing::kArcLength;
  WaypointFinder rounding(path, waypoint_stages);
  rounding.find(5.01, 0.2, 0.1, 26, sel);
  for (std::size_t i = 0; i < sel.index.size(); ++i) {
    EXPECT_NEAR(path[sel.index[i]].s - path[sel.index[0]].s, 0.1 * i, spacing / 2 + 1e-12);
    EXPECT_EQ(sel.s[i], path[sel.index[i]].s);
  }
  finder.reset(path.size() - 30);  // the search is local: the end is 3.3 m from the start
  finder.find(path.waypoints().back().x, path.waypoints().back().y, 0.1, 26, sel);
  EXPECT_TRUE(sel.reached_end);
  EXPECT_EQ(sel.index.back(), path.size() - 1);
}

}  // namespace
}  // namespace mpcgen::sim

namespace mpcgen::sim {
namespace {

TEST(WaypointFinder, AcceleratedStagesFollowConstantAcceleration) {
  const Path path = make_thesis_corner();
  WaypointFinder finder(path);
  const double v = 8.0, ts = 0.01;
  WaypointSelection sel;
  finder.find(path[700].x, path[700].y, v * ts, 26, sel);
  WaypointSelection unchanged = sel;
  space_stages_for_acceleration(path, v, 0.0, ts, unchanged);  // a = 0: Algorithm 1's spacing
  for (std::size_t i = 0; i < sel.s.size(); ++i) EXPECT_NEAR(unchanged.s[i], sel.s[i], 1e-12) << i;

  WaypointSelection braking = sel;
  space_stages_for_acceleration(path, v, -4.0, ts, braking);
  for (std::size_t i = 1; i < braking.s.size(); ++i) {
    const double t = static_cast<double>(i) * ts;
    EXPECT_NEAR(braking.s[i], sel.s[0] + v * t - 2.0 * t * t, 1e-12) << i;
    EXPECT_LE(path[braking.index[i]].s, braking.s[i]) << i;  // the segment holding the stage
    EXPECT_GT(path[braking.index[i] + 1].s, braking.s[i]) << i;
  }
  // Braking to a stop: the stages never run backwards.
  WaypointSelection stop = sel;
  space_stages_for_acceleration(path, 0.5, -50.0, ts, stop);
  for (std::size_t i = 1; i < stop.s.size(); ++i) EXPECT_GE(stop.s[i], stop.s[i - 1]);
}

// A horizon of unequal stages: stage i at s_0 + v t_i + a t_i^2 / 2 for its own start time t_i,
// and the end of the path is reported once a stage lies beyond it.
TEST(WaypointFinder, StagesAtTheirStartTimes) {
  const Path path = make_thesis_corner();
  WaypointFinder finder(path);
  const double v = 8.0;
  std::vector<double> times{0.0};
  for (int i = 0; i < 25; ++i) times.push_back(times.back() + (i < 5 ? 0.01 : 0.05));
  WaypointSelection sel;
  finder.find(path[700].x, path[700].y, v * 0.01, times.size(), sel);
  WaypointSelection spaced = sel;
  space_stages_at_times(path, v, -2.0, times, spaced);
  EXPECT_FALSE(spaced.reached_end);
  for (std::size_t i = 1; i < spaced.s.size(); ++i) {
    EXPECT_NEAR(spaced.s[i], sel.s[0] + v * times[i] - 1.0 * times[i] * times[i], 1e-12) << i;
    EXPECT_LE(path[spaced.index[i]].s, spaced.s[i]) << i;
    EXPECT_GT(path[spaced.index[i] + 1].s, spaced.s[i]) << i;
  }
  // 1.05 s at 8 m/s from 3 m before the end runs off the path.
  const std::size_t near_end = path.size() - 1 - static_cast<std::size_t>(3.0 / 0.045);
  finder.reset(near_end);
  finder.find(path[near_end].x, path[near_end].y, v * 0.01, times.size(), sel);
  ASSERT_FALSE(sel.reached_end);  // the uniform spacing (0.25 s) still fits
  space_stages_at_times(path, v, 0.0, times, sel);
  EXPECT_TRUE(sel.reached_end);
  EXPECT_THROW(space_stages_at_times(path, v, 0.0, std::vector<double>(3, 0.0), sel), std::invalid_argument);
}

}  // namespace
}  // namespace mpcgen::sim
