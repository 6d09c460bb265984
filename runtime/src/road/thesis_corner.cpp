#include "mpcgen/sim/road/thesis_corner.h"

#include <cmath>
#include <stdexcept>

namespace mpcgen::sim {

namespace {

// Curvature against arc length for a corner with clothoid transitions of length lt.
double corner_curvature(const CornerGeometry& g, double corner_length, double s) {
  const double k = 1.0 / g.radius, lt = g.transition_length;
  const double into = s - g.straight_in;
  if (into < 0.0 || into > corner_length) return 0.0;
  if (into < lt) return k * into / lt;
  if (into > corner_length - lt) return k * (corner_length - into) / lt;
  return k;
}

Path corner_with_transitions(const CornerGeometry& g) {
  const double angle = g.angle_deg * M_PI / 180.0;
  // Each transition turns k lt / 2, so the arc between them is R angle - lt long.
  const double corner_length = g.radius * angle + g.transition_length;
  if (g.radius * angle <= g.transition_length)
    throw std::invalid_argument("corner transitions are longer than the corner allows");
  const double total = g.straight_in + corner_length + g.straight_out;
  const int n = static_cast<int>(std::lround(total / g.spacing)) + 1;
  const double ds = total / (n - 1);
  std::vector<Waypoint> w(n);
  double x = 0.0, y = 0.0, heading = 0.0;
  constexpr int kSubsteps = 16;  // midpoint rule on the heading, RK-style on the position
  for (int i = 0; i < n; ++i) {
    const double s = i * ds;
    w[i] = {x, y, heading, corner_curvature(g, corner_length, s), s, 0.5 * g.width, 0.5 * g.width};
    if (i + 1 == n) break;
    const double h = ds / kSubsteps;
    for (int j = 0; j < kSubsteps; ++j) {
      const double s0 = s + j * h;
      const double k0 = corner_curvature(g, corner_length, s0);
      const double km = corner_curvature(g, corner_length, s0 + h / 2);
      const double k1 = corner_curvature(g, corner_length, s0 + h);
      const double hm = heading + h / 2 * (k0 + km) / 2, h1 = heading + h * (k0 + 4 * km + k1) / 6;
      x += h * (std::cos(heading) + 4 * std::cos(hm) + std::cos(h1)) / 6;  // Simpson
      y += h * (std::sin(heading) + 4 * std::sin(hm) + std::sin(h1)) / 6;
      heading = h1;
    }
  }
  return Path("thesis-corner", std::move(w));
}

}  // namespace

Path make_thesis_corner(const CornerGeometry& g) {
  if (g.radius <= 0.0 || g.spacing <= 0.0 || g.angle_deg <= 0.0 || g.transition_length < 0.0)
    throw std::invalid_argument("corner radius, angle and spacing must be positive");
  if (g.transition_length > 0.0) return corner_with_transitions(g);
  const double angle = g.angle_deg * M_PI / 180.0;
  const double arc = g.radius * angle;
  const double total = g.straight_in + arc + g.straight_out;
  const int n = static_cast<int>(std::lround(total / g.spacing)) + 1;
  const double ds = total / (n - 1);
  // Corner exit pose, where the outgoing straight starts.
  const double exit_x = g.straight_in + g.radius * std::sin(angle);
  const double exit_y = g.radius * (1.0 - std::cos(angle));

  std::vector<Waypoint> w(n);
  for (int i = 0; i < n; ++i) {
    const double s = i * ds;
    Waypoint& p = w[i];
    p.s = s;
    p.width_left = p.width_right = 0.5 * g.width;
    if (s < g.straight_in) {
      p.x = s;
    } else if (s <= g.straight_in + arc) {
      const double phi = (s - g.straight_in) / g.radius;
      p.x = g.straight_in + g.radius * std::sin(phi);
      p.y = g.radius * (1.0 - std::cos(phi));
      p.heading = phi;
      p.curvature = 1.0 / g.radius;
    } else {
      const double d = s - g.straight_in - arc;
      p.x = exit_x + d * std::cos(angle);
      p.y = exit_y + d * std::sin(angle);
      p.heading = angle;
    }
  }
  return Path("thesis-corner", std::move(w));
}

}  // namespace mpcgen::sim
