// Longitudinal control of the decoupled strategy (thesis 5.3, 7.1.1): a = KP e + KI int(e),
// saturated to [a_min, a_max]. Anti-windup by conditional integration: the integral stops
// growing while the output is saturated in the direction the error pushes it.
#pragma once

namespace mpcgen::sim {

struct PiSettings {
  double kp = 3.0;
  double ki = 1.0;
  double a_min = -5.0;  // [m/s^2]
  double a_max = 1.0;
};

class PiSpeedController {
 public:
  explicit PiSpeedController(PiSettings settings = {}) : settings_(settings) {}

  double update(double v_ref, double v, double dt);
  void reset() { integral_ = 0.0; }
  double integral() const { return integral_; }

 private:
  PiSettings settings_;
  double integral_ = 0.0;  // integral of the speed error [m]
};

}  // namespace mpcgen::sim
