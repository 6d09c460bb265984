// find_waypoints() of thesis fig. 6.1.1 (Algorithm 1): the waypoint nearest to the vehicle, then
// one waypoint per horizon stage, about v Ts further along each.
//
// Incremental: the nearest-waypoint search looks only at a window around the previous match and
// slides it while the best candidate sits on the window's edge, so a step costs a few dozen
// distance evaluations instead of the whole path (the thesis's search was slower than its QP).
#pragma once

#include <cstddef>
#include <vector>

#include "mpcgen/sim/road/path.h"

namespace mpcgen::sim {

enum class StageSpacing {
  // Default. Stage 0 is the foot of the perpendicular from the vehicle on the centre line, stage
  // i lies exactly i v Ts further along it, and references are interpolated between waypoints:
  // no quantisation at all, so the reference does not jitter along the road by up to half a
  // waypoint spacing from one period to the next (which a tracking MPC answers with steering).
  kInterpolated,
  // Stage i is the waypoint whose arc length is nearest s_0 + i v Ts, s_0 that of the nearest
  // waypoint: quantisation error does not accumulate over the horizon.
  kArcLength,
  // Algorithm 1 as printed: stage i minimises | ||w - w_{i-1}|| - v Ts | over waypoints ahead of
  // stage i-1. With a waypoint spacing that does not divide v Ts, every stage falls short by the
  // same rounding (0.084 m instead of 0.1 m for 0.042 m spacing at 10 m/s).
  kThesisChord,
};

struct WaypointSearchSettings {
  double window_behind = 1.0;  // [m] searched behind the previous match
  double window_ahead = 3.0;   // [m] searched ahead of it (a 10 ms step at 30 m/s is 0.3 m)
  StageSpacing spacing = StageSpacing::kInterpolated;
};

struct WaypointSelection {
  std::vector<std::size_t> index;  // stage 0 .. count - 1: the waypoint at (or nearest) each stage
  std::vector<double> s;           // arc length of each stage (a waypoint's own unless interpolated)
  bool interpolated = false;       // references are to be interpolated at `s`
  bool reached_end = false;        // some stage ran past the last waypoint
};

class WaypointFinder {
 public:
  explicit WaypointFinder(const Path& path, WaypointSearchSettings settings = {});

  // Restarts the incremental search at a known waypoint (e.g. after a brute-force relocation).
  void reset(std::size_t hint = 0);

  std::size_t nearest(double x, double y);
  // Fills `out` (resized to `count`, no reallocation once big enough) with the stage waypoints.
  void find(double x, double y, double step_distance, std::size_t count, WaypointSelection& out);

  std::size_t last_match() const { return last_; }

 private:
  const Path& path_;
  WaypointSearchSettings settings_;
  std::size_t behind_ = 0, ahead_ = 0;  // window sizes in waypoints
  std::size_t last_ = 0;
};

// Moves stages 1.. of a selection to where a car leaving stage 0 at speed v with the constant
// acceleration a will be at t = i ts: s_0 + v t + a t^2 / 2 (never backwards, clamped to the
// path's end), then re-picks the waypoints (interpolated selections keep the exact arc length).
// Algorithm 1 spaces the stages v Ts apart; a controller that predicts with a planned
// acceleration (the PI's output, held over the horizon) otherwise sees its references ahead of
// its own prediction while braking, behind it while accelerating, by a t^2 / 2 at stage i.
// Not part of the thesis: Scenario::accelerated_stages, `mpcsim --accelerated-stages`.
void space_stages_for_acceleration(const Path& path, double v, double a, double ts, WaypointSelection& out);
// The same with stage i at time stage_times[i] (a horizon of unequal stages, Controller::stage_times),
// a = 0 for Algorithm 1's constant speed. Sets out.reached_end when a stage lies past the path's end.
void space_stages_at_times(const Path& path, double v, double a, const std::vector<double>& stage_times,
                           WaypointSelection& out);

// Reference implementations over the whole path, for tests.
std::size_t brute_force_nearest(const Path& path, double x, double y);
void brute_force_waypoints(const Path& path, double x, double y, double step_distance,
                           std::size_t count, StageSpacing spacing, WaypointSelection& out);

}  // namespace mpcgen::sim
