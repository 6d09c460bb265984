// The discretised road (the waypoint set W of thesis 6.2): centre line samples with heading,
// signed curvature (left turn positive), arc length and road width.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace mpcgen::sim {

struct Waypoint {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;    // [rad], direction of travel
  double curvature = 0.0;  // [1/m], positive turning left
  double s = 0.0;          // arc length from the first waypoint [m]
  double width_left = 1.0;   // distance from the centre line to the left edge [m]
  double width_right = 1.0;  // ... and to the right edge [m]
  double width() const { return width_left + width_right; }
};

class Path {
 public:
  Path() = default;
  Path(std::string name, std::vector<Waypoint> waypoints);

  // Builds a path from centre-line samples: s by summed chords, heading by central differences,
  // curvature by the three-point formula (thesis 5.7.2) with the turn's sign.
  static Path from_points(std::string name, const std::vector<double>& x,
                          const std::vector<double>& y, const std::vector<double>& width);
  // The same with the distances to the right and left edges given separately.
  static Path from_points(std::string name, const std::vector<double>& x, const std::vector<double>& y,
                          const std::vector<double>& width_right, const std::vector<double>& width_left);

  const std::string& name() const { return name_; }
  const std::vector<Waypoint>& waypoints() const { return waypoints_; }
  const Waypoint& operator[](std::size_t i) const { return waypoints_[i]; }
  std::size_t size() const { return waypoints_.size(); }
  double length() const { return waypoints_.empty() ? 0.0 : waypoints_.back().s; }

 private:
  std::string name_;
  std::vector<Waypoint> waypoints_;
};

// Signed distance (left of the direction of travel positive) from (x, y) to the centre line,
// measured on the two segments adjacent to waypoint `nearest`.
double lateral_offset(const Path& path, std::size_t nearest, double x, double y);

// Arc length of the foot of the perpendicular from (x, y) on the two segments adjacent to
// waypoint `nearest` (clamped to the path).
double project_arc_length(const Path& path, std::size_t nearest, double x, double y);

// The centre line at arc length s, linearly interpolated between the waypoints around it (heading
// along the shorter way round). `segment` is the waypoint starting the segment, `t` in [0, 1]
// the fraction along it. `hint` (a waypoint at or before s) makes the search local.
struct PathPoint {
  double x = 0.0, y = 0.0, heading = 0.0, curvature = 0.0, width_left = 0.0, width_right = 0.0, s = 0.0;
  std::size_t segment = 0;
  double t = 0.0;
};
PathPoint interpolate_at(const Path& path, double s, std::size_t hint = 0);

}  // namespace mpcgen::sim
