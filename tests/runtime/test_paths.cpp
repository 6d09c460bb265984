#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "mpcgen/sim/road/centre_line_csv.h"
#include "mpcgen/sim/road/curvature.h"
#include "mpcgen/sim/road/path.h"
#include "mpcgen/sim/road/thesis_corner.h"

namespace mpcgen::sim {
namespace {

// The corner as a plain arc between the straights (no clothoids): exact geometry to test against.
CornerGeometry plain_arc() {
  CornerGeometry g;
  g.transition_length = 0.0;
  return g;
}

TEST(ThesisCorner, DefaultsAreTheDocumentedChoice) {
  const CornerGeometry g;
  EXPECT_EQ(g.radius, 7.0);
  EXPECT_EQ(g.angle_deg, 200.0);
  EXPECT_EQ(g.transition_length, 6.0);
  const Path path = make_thesis_corner(g);
  EXPECT_NEAR(path.length(), 60.0 + g.radius * g.angle_deg * M_PI / 180.0 + 6.0, 1e-9);
  EXPECT_GT(path.size(), 1900u);  // the thesis uses about 2000 waypoints
  EXPECT_LT(path.size(), 2100u);
}

TEST(ThesisCorner, PlainArcHasTheDocumentedGeometry) {
  const CornerGeometry g = plain_arc();
  const Path path = make_thesis_corner(g);
  const double angle = g.angle_deg * M_PI / 180.0;
  EXPECT_NEAR(path.length(), 60.0 + g.radius * angle, 1e-9);
  EXPECT_GT(g.angle_deg, 180.0);
  // Curvature speed limit inside the corner is about 7 m/s (thesis 6.3, 7.3).
  EXPECT_NEAR(std::sqrt(0.7 * 9.81 * g.radius), 7.0, 0.1);
  // End of the outgoing straight, heading, and the arc's exit point.
  const double ex = 30.0 + g.radius * std::sin(angle), ey = g.radius * (1 - std::cos(angle));
  EXPECT_NEAR(path.waypoints().back().x, ex + 30.0 * std::cos(angle), 1e-9);
  EXPECT_NEAR(path.waypoints().back().y, ey + 30.0 * std::sin(angle), 1e-9);
  EXPECT_NEAR(path.waypoints().back().heading, angle, 1e-12);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double chord = std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
    ASSERT_NEAR(chord, path[i].s - path[i - 1].s, 1e-5) << i;  // arc vs chord on R = 7 m
    ASSERT_NEAR(path[i].width(), 2.0, 0.0);
  }
}

TEST(ThesisCorner, CurvatureIsZeroOnStraightsAndOneOverRInTheArc) {
  const Path path = make_thesis_corner(plain_arc());
  for (const Waypoint& w : path.waypoints()) {
    if (w.s < 30.0 - 1e-9 || w.s > 30.0 + 7.0 * 200.0 * M_PI / 180.0 + 1e-9)
    {
      ASSERT_EQ(w.curvature, 0.0) << w.s;
    } else {
      ASSERT_NEAR(w.curvature, 1.0 / 7.0, 1e-12) << w.s;
    }
  }
}

TEST(Curvature, ThreePointFormulaIsExactOnACircle) {
  const double radius = 12.5;
  for (double step : {0.01, 0.1, 1.0}) {
    const double a = step / radius;
    const double k = signed_three_point_curvature(radius, 0, radius * std::cos(a), radius * std::sin(a),
                                                  radius * std::cos(2 * a), radius * std::sin(2 * a));
    EXPECT_NEAR(k, 1.0 / radius, 1e-9) << step;  // counter-clockwise: left turn, positive
  }
  EXPECT_NEAR(signed_three_point_curvature(0, 0, 1, 0, 2, -0.1), -three_point_curvature(0, 0, 1, 0, 2, -0.1),
              0.0);
  EXPECT_EQ(three_point_curvature(0, 0, 1, 1, 2, 2), 0.0);
  EXPECT_EQ(three_point_curvature(0, 0, 0, 0, 2, 2), 0.0);
}

TEST(Path, FromPointsComputesArcLengthHeadingAndCurvature) {
  std::vector<double> x, y, w;
  const double radius = 20.0;
  for (int i = 0; i <= 100; ++i) {
    const double phi = -M_PI / 2 + i * 0.01;
    x.push_back(radius * std::cos(phi));
    y.push_back(radius * std::sin(phi) + radius);
    w.push_back(3.0);
  }
  const Path path = Path::from_points("circle", x, y, w);
  EXPECT_NEAR(path.length(), 100 * 2 * radius * std::sin(0.005), 1e-9);
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_NEAR(path[i].curvature, 1.0 / radius, 1e-9);
    // Central differences are exact on a circle; the end points' one-sided chord is half a step off.
    const bool end = i == 0 || i + 1 == path.size();
    EXPECT_NEAR(path[i].heading, i * 0.01, end ? 0.0051 : 1e-9);
  }
}

TEST(Path, LateralOffsetIsSignedLeftPositive) {
  const Path path = make_thesis_corner(plain_arc());
  EXPECT_NEAR(lateral_offset(path, 100, path[100].x + 0.01, 0.5), 0.5, 1e-12);
  EXPECT_NEAR(lateral_offset(path, 100, path[100].x, -0.3), -0.3, 1e-12);
  // In the corner (centre (30, 7)), a point 0.4 m towards the centre is to the left.
  std::size_t k = 1000;
  const double dx = 30.0 - path[k].x, dy = 7.0 - path[k].y, n = std::hypot(dx, dy);
  EXPECT_NEAR(lateral_offset(path, k, path[k].x + 0.4 * dx / n, path[k].y + 0.4 * dy / n), 0.4, 1e-4);
}

TEST(CentreLineCsv, ParsesHeaderCommentsAndOptionalWidth) {
  const Path path = parse_centre_line_csv("x,y,width\n# a comment\n0,0\n1,0,3.5\n\n2,0.1\n3,0.3\n", "road.csv");
  ASSERT_EQ(path.size(), 4u);
  EXPECT_EQ(path[0].width(), 2.0);
  EXPECT_EQ(path[1].width(), 3.5);
  EXPECT_NEAR(path[3].s, 1.0 + std::hypot(1, 0.1) + std::hypot(1, 0.2), 1e-12);
  EXPECT_GT(path[2].curvature, 0.0);
}

std::string error_of(const std::string& text) {
  try {
    parse_centre_line_csv(text, "road.csv");
  } catch (const PathFileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CentreLineCsv, ErrorsNameFileAndLine) {
  EXPECT_EQ(error_of("0,0\n1,0\n2,zero\n3,0\n").rfind("road.csv:3: error: not a finite number", 0), 0u)
      << error_of("0,0\n1,0\n2,zero\n3,0\n");
  EXPECT_EQ(error_of("x,y\n0,0\n1\n").rfind("road.csv:3: error: expected 2, 3 or 4", 0), 0u);
  EXPECT_EQ(error_of("0,0\n1,0,1,2\n").rfind("road.csv:2: error: expected 2 fields (x,y, as on line 1), got 4", 0), 0u);
  EXPECT_EQ(error_of("0,0\n1,0\n1,0\n").rfind("road.csv:3: error: point repeats", 0), 0u);
  EXPECT_EQ(error_of("0,0\n1,0,-2\n").rfind("road.csv:2: error: road width must be positive", 0), 0u);
  // A centre line that folds back (here 0 -> 1 -> 0.975 along x) once gave a curvature of 40 1/m.
  EXPECT_EQ(error_of("0,0\n1,0\n0.975,0.001\n2,0\n").rfind("road.csv:3: error: the centre line turns back on itself: it turns by 178 deg at line 2", 0), 0u)
      << error_of("0,0\n1,0\n0.975,0.001\n2,0\n");
  EXPECT_EQ(error_of("0,0\n1e308,0\n2e308,0\n").rfind("road.csv:2: error: coordinates and width must be within", 0), 0u);
  EXPECT_NE(error_of("0,0\n1,0\n").find("at least 3 points"), std::string::npos);
  EXPECT_NE(error_of("0,0\n1,nan\n2,0\n").find("road.csv:2:"), std::string::npos);
}

TEST(CentreLineCsv, LoadsFileAndReportsMissingFile) {
  const std::string file = ::testing::TempDir() + "centre_line_test.csv";
  {
    std::ofstream out(file);
    out << "0,0\n1,0\n2,0\n";
  }
  EXPECT_EQ(load_centre_line_csv(file).size(), 3u);
  EXPECT_THROW(load_centre_line_csv(file + ".missing"), PathFileError);
}

}  // namespace
}  // namespace mpcgen::sim

namespace mpcgen::sim {
namespace {

TEST(Path, ProjectionAndInterpolationOnTheCorner) {
  const Path path = make_thesis_corner();
  // 0.3 m left of the straight at x = 12.345: projection at s = 12.345.
  const std::size_t k = static_cast<std::size_t>(std::lround(12.345 / path[1].s));  // nearest waypoint
  EXPECT_NEAR(project_arc_length(path, k, 12.345, 0.3), 12.345, 1e-9);
  const PathPoint p = interpolate_at(path, 12.345, 0);
  EXPECT_NEAR(p.x, 12.345, 1e-9);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
  EXPECT_LE(path[p.segment].s, 12.345);
  EXPECT_GE(path[p.segment + 1].s, 12.345);
  EXPECT_EQ(interpolate_at(path, 1e9, 0).s, path.length());
  EXPECT_EQ(interpolate_at(path, -1.0, 100).s, 0.0);
}

}  // namespace
}  // namespace mpcgen::sim

namespace mpcgen::sim {
namespace {

TEST(ThesisCorner, ClothoidTransitionsKeepTheTurnAndRampCurvature) {
  CornerGeometry g;
  g.transition_length = 6.0;
  const Path path = make_thesis_corner(g);
  const double angle = g.angle_deg * M_PI / 180.0;
  EXPECT_NEAR(path.length(), 60.0 + g.radius * angle + 6.0, 1e-9);
  EXPECT_NEAR(path.waypoints().back().heading, angle, 1e-7);
  double max_step = 0.0, max_kappa = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    max_step = std::max(max_step, std::fabs(path[i].curvature - path[i - 1].curvature));
    max_kappa = std::max(max_kappa, path[i].curvature);
    // Positions are consistent with heading and curvature: the three-point curvature agrees.
    if (i + 1 < path.size()) {
      ASSERT_NEAR(signed_three_point_curvature(path[i - 1].x, path[i - 1].y, path[i].x, path[i].y, path[i + 1].x,
                                               path[i + 1].y),
                  path[i].curvature, 2e-3)
          << i;
    }
  }
  EXPECT_NEAR(max_kappa, 1.0 / 7.0, 1e-12);
  EXPECT_LT(max_step, (1.0 / 7.0) / 6.0 * 0.05);  // a ramp, not a step
  // The numerical integration has converged: ten times finer waypoints end at the same point.
  CornerGeometry fine = g;
  fine.spacing = g.spacing / 10;
  const Path b = make_thesis_corner(fine);
  EXPECT_NEAR(path.waypoints().back().x, b.waypoints().back().x, 1e-6);
  EXPECT_NEAR(path.waypoints().back().y, b.waypoints().back().y, 1e-6);
}

}  // namespace
}  // namespace mpcgen::sim
