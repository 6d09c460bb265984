// The thesis's vehicle models written out by hand (eq. 4.1.1 and 4.2.1 with linear tyres),
// Euler-discretised: the independent reference for the generated discrete dynamics.
#pragma once

#include <cmath>
#include <cstring>
#include <vector>

namespace thesis_models {

// Cadillac SRX, M. Althoff and J. M. Dolan, IEEE Trans. Robotics 30(4), 2014.
constexpr double kMass = 2278, kYawInertia = 3210, kLf = 1.292, kLr = 1.515, kCf = 1.08e5, kCr = 1.08e5;
constexpr double kWheelbase = kLf + kLr;

// z = [X, Y, psi, v], steering delta, acceleration a.
inline std::vector<double> kinematic_rhs(const std::vector<double>& z, double delta, double a) {
  return {z[3] * std::cos(z[2]), z[3] * std::sin(z[2]), z[3] * std::tan(delta) / kWheelbase, a};
}

// z = [X, Y, psi, vx, vy, r].
inline std::vector<double> dynamic_rhs(const std::vector<double>& z, double delta, double a) {
  const double vx = z[3], vy = z[4], r = z[5], psi = z[2];
  const double alpha_front = std::atan((vy + kLf * r) / vx) - delta;
  const double alpha_rear = std::atan((vy - kLr * r) / vx);
  const double f12 = -kCf * alpha_front, f34 = -kCr * alpha_rear;
  return {vx * std::cos(psi) - vy * std::sin(psi),
          vx * std::sin(psi) + vy * std::cos(psi),
          r,
          r * vy - f12 * std::sin(delta) / kMass + a,
          -r * vx + (f34 + f12 * std::cos(delta)) / kMass,
          (kLf * f12 * std::cos(delta) - kLr * f34) / kYawInertia};
}

inline std::vector<double> euler(const std::vector<double>& z, const std::vector<double>& f, double ts) {
  std::vector<double> next(z.size());
  for (std::size_t i = 0; i < z.size(); ++i) next[i] = z[i] + ts * f[i];
  return next;
}

}  // namespace thesis_models
