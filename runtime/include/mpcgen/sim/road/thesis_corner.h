// The thesis test road (section 6.3): straight, left corner of more than 180 degrees, straight.
// The thesis gives no numbers beyond 30 m straights, a 2 m wide road and a curvature speed limit
// of about 7 m/s inside the corner; the defaults below are our choice (docs/simulator.md):
// R = 7.0 m gives sqrt(mu g / kappa) = sqrt(0.7 * 9.81 * 7) = 6.93 m/s; the corner turns 200
// degrees, entering and leaving the arc through 6 m clothoids; the path is 90.4 m long (the
// thesis figures' distance axes run 0-80 m); a 0.045 m spacing gives 2011 waypoints (the thesis
// uses about 2000).
#pragma once

#include "mpcgen/sim/road/path.h"

namespace mpcgen::sim {

struct CornerGeometry {
  double straight_in = 30.0;  // [m], starts at the origin heading along +x
  double radius = 7.0;        // [m]
  double angle_deg = 200.0;   // corner angle, turning left
  double straight_out = 30.0;  // [m]
  double width = 2.0;          // road width [m]
  double spacing = 0.045;      // waypoint spacing along the centre line [m]
  // Length of a clothoid (curvature ramping linearly 0 -> 1/R) at each end of the arc, taken out
  // of the arc so the corner still turns angle_deg. 0 steps the curvature, as a literal reading
  // of the thesis would; no steering-rate-limited controller can follow that step: at the
  // thesis's 40 deg/s, steering from 0 to atan(L / 7 m) = 21.8 deg takes 0.55 s, 5.5 m at
  // 10 m/s, and the generated Hp = 10..30 lateral MPCs leave the road. 6 m covers that ramp.
  double transition_length = 6.0;
};

// Samples the centre line: exact heading and curvature (0 on the straights, 1 / R on the arc,
// the arc's value at the two junction points) and exact positions without transitions; with
// transitions, positions are integrated numerically (error below 1e-9 m).
Path make_thesis_corner(const CornerGeometry& geometry = {});

}  // namespace mpcgen::sim
