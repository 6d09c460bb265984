// Speed profiler (thesis 5.7): a reference speed and acceleration for every waypoint.
#pragma once

#include <string>
#include <vector>

#include "mpcgen/sim/road/path.h"

namespace mpcgen::sim {

enum class ProfileKind {
  kVmax,      // v = min(sqrt(margin mu g / rho), v_cap) per waypoint (5.7.1, 5.7.2): the thesis's "vmax"
  kBraking,   // the improved profile (5.7.3): brake before the corner, hold, accelerate gently
  kConstant,  // one speed everywhere (cruise)
};

ProfileKind parse_profile_kind(const std::string& text);  // "vmax", "braking"/"new", "constant"

struct SpeedProfileSettings {
  double mu = 0.7;
  double gravity = 9.81;
  // The fraction of mu g the profile plans as lateral acceleration in corners: v = sqrt(margin mu g
  // / rho). 1 plans at the limit of adhesion, as the thesis does (its reproduction keeps 1); a car
  // that is a little off its line or late with the steering then has nothing left.
  double friction_margin = 1.0;
  double v_cap = 10.0;         // straight-road maximum [m/s]
  double brake_decel = 1.0;    // |a| limit of the braking profile, the thesis's safe 1 m/s^2
  double exit_accel = 0.5;     // acceleration out of a corner [m/s^2]: "gently", below the PI's 1
  double constant_speed = 10.0;  // kConstant only
  double corner_curvature = 1e-4;  // [1/m] below this the road counts as straight (R > 10 km)
};

struct SpeedProfile {
  std::vector<double> speed;         // reference speed per waypoint [m/s]
  std::vector<double> acceleration;  // v dv/ds per waypoint [m/s^2]: what following it exactly takes
};

// Unsigned three-point curvature (5.7.2) of the waypoint positions; the end points reuse their
// neighbour's value.
std::vector<double> three_point_curvatures(const Path& path);

// The raw limit of 5.7.1 using three_point_curvatures.
std::vector<double> curvature_speed_limit(const Path& path, const SpeedProfileSettings& settings);

// Eq. 5.7.3 generalised to any road. A corner is a run of waypoints below v_cap, extended over the
// curvature ramps leading into and out of it (while the curvature keeps falling away from the run
// and exceeds corner_curvature), so its entry is where the road starts to bend, as in the thesis
// (the first waypoint with rho != 0). Each corner is held at its minimum speed from entry to
// exit; a backward pass then limits deceleration to brake_decel,
// so the corner speed is reached before the entry, and a forward pass limits the acceleration
// out of the corner to exit_accel. Both passes use v_next^2 = v^2 + 2 a ds, the kinematics 5.7.3
// rests on, so the profile never asks for more than the limits.
std::vector<double> braking_profile(const Path& path, const std::vector<double>& vmax,
                                    const SpeedProfileSettings& settings);

SpeedProfile make_speed_profile(const Path& path, ProfileKind kind, const SpeedProfileSettings& settings);

}  // namespace mpcgen::sim
