// What find_input() hands the controller for one horizon stage: zref_i, uref_i and parameters.
#pragma once

#include <cstddef>

namespace mpcgen::sim {

struct StageReference {
  // zref_i, by the state names the generated solvers use (v for the kinematic model).
  double X = 0.0, Y = 0.0, psi = 0.0, v = 0.0, vx = 0.0, vy = 0.0, r = 0.0;
  // uref_i
  double delta = 0.0;  // [rad]
  double a = 0.0;      // reference acceleration from the speed profile [m/s^2]
  // Parameter "a" of the lateral variants: the acceleration the longitudinal controller will apply
  // (the PI output, held over the horizon); equals `a` under the coupled strategy.
  double a_param = 0.0;
  std::size_t waypoint = 0;  // index into the path
};

}  // namespace mpcgen::sim
