#include "mpcgen/sim/report/indicators.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mpcgen::sim {

TimingStats timing_stats(std::vector<double> s) {
  TimingStats t;
  if (s.empty()) return t;
  std::sort(s.begin(), s.end());
  const std::size_t n = s.size();
  auto rank = [&](double q) { return s[static_cast<std::size_t>(std::ceil(q * n)) - 1]; };
  t.mean_us = std::accumulate(s.begin(), s.end(), 0.0) / n;
  t.median_us = n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
  t.p99_us = rank(0.99);
  t.max_us = s.back();
  return t;
}

IndicatorAccumulator::IndicatorAccumulator(std::size_t n) : offset_sum_(n, 0.0), offset_count_(n, 0) {}

void IndicatorAccumulator::add_step(std::size_t waypoint, double offset, double edge_distance,
                                    double step_us, double delta_error, double a_error, double speed_error,
                                    int iterations, bool optimal, bool deadline) {
  const double dev = std::fabs(offset);
  offset_sum_[waypoint] += dev;
  ++offset_count_[waypoint];
  zmax_ = std::max(zmax_, dev);
  if (dev > edge_distance) left_road_ = true;
  step_us_.push_back(step_us);
  udev_sum_ += std::fabs(delta_error);
  adev_sum_ += std::fabs(a_error);
  vdev_sum_ += std::fabs(speed_error);
  iterations_sum_ += iterations;
  iterations_max_ = std::max(iterations_max_, iterations);
  if (!optimal) ++nonoptimal_;
  if (deadline) ++deadline_;
  ++steps_;
}

void IndicatorAccumulator::add_steering_rate(double rad_per_s) {
  max_steering_rate_ = std::max(max_steering_rate_, std::fabs(rad_per_s));
}

Indicators IndicatorAccumulator::finish(bool completed, double final_offset, double reentry_tolerance,
                                        double time, double distance) const {
  Indicators out;
  double per_waypoint_sum = 0.0;
  int visited = 0;
  for (std::size_t k = 0; k < offset_sum_.size(); ++k) {
    if (offset_count_[k] == 0) continue;
    per_waypoint_sum += offset_sum_[k] / offset_count_[k];
    ++visited;
  }
  out.dz_cm = visited ? 100.0 * per_waypoint_sum / visited : 0.0;
  out.zmax_cm = 100.0 * zmax_;
  out.tsol = timing_stats(step_us_);
  out.steps = steps_;
  if (steps_ > 0) {
    out.udev_deg = udev_sum_ / steps_ * 180.0 / M_PI;
    out.adev = adev_sum_ / steps_;
    out.vdev = vdev_sum_ / steps_;
    out.iterations_mean = iterations_sum_ / steps_;
  }
  out.iterations_max = iterations_max_;
  out.nonoptimal_steps = nonoptimal_;
  out.deadline_steps = deadline_;
  out.max_steering_rate_deg_s = max_steering_rate_ * 180.0 / M_PI;
  out.time = time;
  out.distance = distance;
  out.completed = completed;
  out.left_road = left_road_;
  out.reentered = std::isfinite(final_offset) && std::fabs(final_offset) <= reentry_tolerance;
  return out;
}

}  // namespace mpcgen::sim
