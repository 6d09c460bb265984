#include "mpcgen/sim/road/path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "mpcgen/sim/road/curvature.h"

namespace mpcgen::sim {

Path::Path(std::string name, std::vector<Waypoint> waypoints)
    : name_(std::move(name)), waypoints_(std::move(waypoints)) {
  if (waypoints_.size() < 3) throw std::invalid_argument("a path needs at least 3 waypoints");
}

Path Path::from_points(std::string name, const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& width) {
  std::vector<double> half(width.size());
  for (std::size_t i = 0; i < width.size(); ++i) half[i] = 0.5 * width[i];
  return from_points(std::move(name), x, y, half, half);
}

Path Path::from_points(std::string name, const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& width_right, const std::vector<double>& width_left) {
  const std::size_t n = x.size();
  if (y.size() != n || width_right.size() != n || width_left.size() != n)
    throw std::invalid_argument("x, y, width sizes differ");
  if (n < 3) throw std::invalid_argument("a path needs at least 3 points");
  std::vector<Waypoint> w(n);
  for (std::size_t i = 0; i < n; ++i) {
    w[i].x = x[i];
    w[i].y = y[i];
    w[i].width_right = width_right[i];
    w[i].width_left = width_left[i];
    if (i > 0) {
      const double ds = std::hypot(x[i] - x[i - 1], y[i] - y[i - 1]);
      if (ds == 0.0) throw std::invalid_argument("points " + std::to_string(i - 1) + " and " +
                                                 std::to_string(i) + " coincide");
      w[i].s = w[i - 1].s + ds;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
    w[i].heading = std::atan2(y[b] - y[a], x[b] - x[a]);
  }
  for (std::size_t i = 1; i + 1 < n; ++i)
    w[i].curvature = signed_three_point_curvature(x[i - 1], y[i - 1], x[i], y[i], x[i + 1], y[i + 1]);
  w[0].curvature = w[1].curvature;
  w[n - 1].curvature = w[n - 2].curvature;
  return Path(std::move(name), std::move(w));
}

namespace {

struct SegmentDistance {
  double distance;
  double sign;
};

SegmentDistance distance_to_segment(const Waypoint& a, const Waypoint& b, double x, double y) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((x - a.x) * dx + (y - a.y) * dy) / len2 : 0.0;
  t = std::fmin(1.0, std::fmax(0.0, t));
  const double px = a.x + t * dx - x, py = a.y + t * dy - y;
  const double cross = dx * (y - a.y) - dy * (x - a.x);
  return {std::hypot(px, py), cross < 0.0 ? -1.0 : 1.0};
}

}  // namespace

double lateral_offset(const Path& path, std::size_t nearest, double x, double y) {
  SegmentDistance best{std::numeric_limits<double>::infinity(), 1.0};
  if (nearest > 0) best = distance_to_segment(path[nearest - 1], path[nearest], x, y);
  if (nearest + 1 < path.size()) {
    const SegmentDistance next = distance_to_segment(path[nearest], path[nearest + 1], x, y);
    if (next.distance < best.distance) best = next;
  }
  return best.sign * best.distance;
}

double project_arc_length(const Path& path, std::size_t nearest, double x, double y) {
  double best_distance = std::numeric_limits<double>::infinity(), best_s = path[nearest].s;
  auto consider = [&](std::size_t a) {
    const Waypoint& p = path[a];
    const Waypoint& q = path[a + 1];
    const double dx = q.x - p.x, dy = q.y - p.y, len2 = dx * dx + dy * dy;
    const double t = len2 > 0.0 ? std::fmin(1.0, std::fmax(0.0, ((x - p.x) * dx + (y - p.y) * dy) / len2)) : 0.0;
    const double d = std::hypot(p.x + t * dx - x, p.y + t * dy - y);
    if (d < best_distance) best_distance = d, best_s = p.s + t * (q.s - p.s);
  };
  if (nearest > 0) consider(nearest - 1);
  if (nearest + 1 < path.size()) consider(nearest);
  return best_s;
}

PathPoint interpolate_at(const Path& path, double s, std::size_t hint) {
  const std::size_t last = path.size() - 1;
  s = std::fmin(path.length(), std::fmax(0.0, s));
  std::size_t k = std::min(hint, last - 1);
  while (k > 0 && path[k].s > s) --k;
  while (k + 1 < last && path[k + 1].s <= s) ++k;
  const Waypoint& a = path[k];
  const Waypoint& b = path[k + 1];
  const double t = b.s > a.s ? (s - a.s) / (b.s - a.s) : 0.0;
  PathPoint p;
  p.x = a.x + t * (b.x - a.x);
  p.y = a.y + t * (b.y - a.y);
  p.heading = a.heading + t * std::remainder(b.heading - a.heading, 2.0 * M_PI);
  p.curvature = a.curvature + t * (b.curvature - a.curvature);
  p.width_left = a.width_left + t * (b.width_left - a.width_left);
  p.width_right = a.width_right + t * (b.width_right - a.width_right);
  p.s = s;
  p.segment = k;
  p.t = t;
  return p;
}

}  // namespace mpcgen::sim
