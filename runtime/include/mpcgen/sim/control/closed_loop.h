// The closed loop of thesis fig. 6.1.1. Each period: measure -> find_waypoints -> find_input ->
// (PI) -> controller -> apply u0 -> plant for Ts.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mpcgen/sim/control/controller.h"
#include "mpcgen/sim/report/indicators.h"
#include "mpcgen/sim/road/path.h"
#include "mpcgen/sim/control/pi_speed_controller.h"
#include "mpcgen/sim/vehicle/plant.h"
#include "mpcgen/sim/reference/reference_builder.h"
#include "mpcgen/sim/reference/speed_profile.h"
#include "mpcgen/sim/vehicle/vehicle_params.h"
#include "mpcgen/sim/reference/waypoint_finder.h"

namespace mpcgen::sim {

enum class Strategy {
  kDecoupled,  // lateral MPC for delta + PI on the speed profile for a
  kCoupled,    // one MPC for delta and a (the controller must command a)
  kCruise,     // lateral MPC + PI holding a constant speed (the profile becomes constant)
};

// What a kinematic-model controller (states X, Y, psi, v) is given as psi and v on a plant with
// side slip. The kinematic model has no slip: its psi is the direction its point moves in, at
// speed v. The CoG of the dynamic plant moves along psi + atan(vy / vx) at hypot(vx, vy), so that
// course angle and speed are what the kinematic model describes (the default). On a plant without
// slip (the kinematic plant) both choices are the same.
enum class KinematicHeading {
  kYaw,     // psi = yaw angle, v = vx: the plant's own states, as the thesis feeds them
  kCourse,  // psi = course angle psi + atan2(vy, vx), v = hypot(vx, vy): what the model describes
};
KinematicHeading parse_kinematic_heading(const std::string& text);  // "yaw", "course"

Strategy parse_strategy(const std::string& text);  // "decoupled", "coupled", "cruise"
const char* to_string(Strategy s);
const char* to_string(ProfileKind p);

struct Scenario {
  Strategy strategy = Strategy::kDecoupled;
  ProfileKind profile = ProfileKind::kVmax;
  SpeedProfileSettings profile_settings;  // constant_speed is the cruise speed
  PiSettings pi;
  AccelerationLimits acceleration_limits;
  WaypointSearchSettings search;
  KinematicHeading kinematic_heading = KinematicHeading::kCourse;
  // Space the horizon's stages by the planned acceleration (space_stages_for_acceleration: the
  // PI's output, or under the coupled strategy the previous period's acceleration) instead of
  // v Ts apart as Algorithm 1 does. Off by default, as in the thesis; a controller whose stages
  // differ in length (Controller::stage_times) is always spaced this way, at its stage times.
  bool accelerated_stages = false;
  double initial_offset = 0.0;       // start this far left of the centre line [m]
  double max_time = 60.0;            // [s]; not finishing by then counts as failure
  double abort_offset = 5.0;         // stop simulating once this far from the centre line [m]
  bool stop_on_leaving_road = false;  // end the run at the first step beyond a road edge
  double finish_distance = 0.0;      // [m] > 0: the drive is complete at this arc length (laps)
  double lap_length = 0.0;           // [m] > 0: record the time of every lap of this length
  double reentry_tolerance = 0.25;   // [m] at the end of the run
  bool record_log = true;
};

struct StepRecord {
  double t, s;
  std::size_t waypoint;
  double X, Y, psi, vx, vy, r;
  double delta, a;                // applied
  double delta_ref, v_ref, a_ref;  // stage-0 references
  double offset;                  // signed lateral deviation [m]
  double step_us;
  int iterations, status;
};

// Where the vehicle first was beyond a road edge.
struct RoadDeparture {
  double t = 0.0, s = 0.0, x = 0.0, y = 0.0;
  double offset = 0.0;  // signed lateral deviation, left positive [m]
  double edge = 0.0;    // distance from the centre line to the edge crossed [m]
};

struct RunResult {
  std::string controller, plant, path, strategy, profile;
  SpeedProfile speed_profile;
  Indicators indicators;
  std::optional<RoadDeparture> departure;
  std::vector<double> lap_times;  // [s], with Scenario::lap_length; a lap counts from s = k lap_length
  std::vector<StepRecord> log;
};

RunResult run_closed_loop(const Path& path, Plant& plant, Controller& controller,
                          const Scenario& scenario, const VehicleParams& params = {});

}  // namespace mpcgen::sim
