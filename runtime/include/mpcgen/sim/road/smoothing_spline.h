// A penalised cubic smoothing spline of a plane curve, x(t) and y(t) over one parameter t (the
// centre line's chord length): it minimises
//   sum_i w_i |p(t_i) - p_i|^2 + mu * integral |p''(t)|^2 dt,   mu = (L / (2 pi))^4,
// so features shorter than about the smoothing length L are damped (a sine of wavelength L keeps
// half its amplitude) and longer ones pass. The basis is GSL's uniform cubic B-splines; the
// normal equations are banded and solved by a sparse Cholesky factorisation.
#pragma once

#include <cstddef>
#include <vector>

namespace mpcgen::sim {

struct CurvePoint {
  double x, y;    // position
  double dx, dy;  // first derivative with respect to t
  double ddx, ddy;
};

class SmoothingSpline2D {
 public:
  // `t` strictly increasing; `weights` per point (empty: all 1); `knot_spacing` > 0.
  SmoothingSpline2D(const std::vector<double>& t, const std::vector<double>& x, const std::vector<double>& y,
                    const std::vector<double>& weights, double smoothing_length, double knot_spacing);
  ~SmoothingSpline2D();
  SmoothingSpline2D(const SmoothingSpline2D&) = delete;
  SmoothingSpline2D& operator=(const SmoothingSpline2D&) = delete;

  CurvePoint eval(double t) const;  // t is clamped to [t_begin, t_end]
  double t_begin() const { return t0_; }
  double t_end() const { return t1_; }

 private:
  struct Basis;
  Basis* basis_;
  double t0_, t1_;
  std::vector<double> cx_, cy_;
};

// Signed curvature (left turn positive) of a parametric curve at a point.
double curvature_of(const CurvePoint& p);

}  // namespace mpcgen::sim
