// The measured vehicle state and the applied command, common to every plant and controller.
#pragma once

namespace mpcgen::sim {

// Superset of the kinematic [X, Y, psi, v] and dynamic [X, Y, psi, vx, vy, r] states: a kinematic
// plant stores its speed v in vx and keeps vy = r = 0, so controllers never care which plant runs.
struct VehicleState {
  double X = 0.0;    // global position [m]
  double Y = 0.0;
  double psi = 0.0;  // heading [rad]
  double vx = 0.0;   // body-frame longitudinal speed [m/s] (v for the kinematic model)
  double vy = 0.0;   // body-frame lateral speed [m/s]
  double r = 0.0;    // yaw rate [rad/s]
};

struct Command {
  double delta = 0.0;  // front steering angle [rad]
  double a = 0.0;      // longitudinal acceleration [m/s^2]
};

}  // namespace mpcgen::sim
