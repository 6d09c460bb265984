#include "mpcgen/sim/road/curvature.h"

#include <cmath>

namespace mpcgen::sim {

double signed_three_point_curvature(double x0, double y0, double x1, double y1, double x2, double y2) {
  const double ax = x1 - x0, ay = y1 - y0, bx = x2 - x1, by = y2 - y1;
  const double na = std::hypot(ax, ay), nb = std::hypot(bx, by);
  if (na == 0.0 || nb == 0.0) return 0.0;
  // theta via atan2 instead of the thesis's arccos: same angle, but accurate for nearly straight
  // roads where arccos of a number close to 1 loses most digits.
  const double cross = ax * by - ay * bx;
  const double theta = std::atan2(std::fabs(cross), ax * bx + ay * by);
  const double rho = 2.0 * std::sin(theta / 2.0) / std::sqrt(na * nb);
  return cross < 0.0 ? -rho : rho;
}

double three_point_curvature(double x0, double y0, double x1, double y1, double x2, double y2) {
  return std::fabs(signed_three_point_curvature(x0, y0, x1, y1, x2, y2));
}

}  // namespace mpcgen::sim
