#include "mpcgen/sim/control/pi_speed_controller.h"

#include <algorithm>

namespace mpcgen::sim {

double PiSpeedController::update(double v_ref, double v, double dt) {
  const double error = v_ref - v;
  const double candidate = integral_ + error * dt;
  const double unsaturated = settings_.kp * error + settings_.ki * candidate;
  const bool pushes_above = unsaturated > settings_.a_max && error > 0.0;
  const bool pushes_below = unsaturated < settings_.a_min && error < 0.0;
  if (!pushes_above && !pushes_below) integral_ = candidate;
  const double a = settings_.kp * error + settings_.ki * integral_;
  return std::clamp(a, settings_.a_min, settings_.a_max);
}

}  // namespace mpcgen::sim
