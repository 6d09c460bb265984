// The performance indicators of thesis Table 6.4.1, accumulated step by step.
#pragma once

#include <cstddef>
#include <vector>

namespace mpcgen::sim {

struct TimingStats {
  double mean_us = 0.0, median_us = 0.0, p99_us = 0.0, max_us = 0.0;
};

TimingStats timing_stats(std::vector<double> samples_us);  // nearest-rank percentiles

struct Indicators {
  double dz_cm = 0.0;     // mean |lateral deviation| per waypoint passed (each waypoint weighs the same)
  double zmax_cm = 0.0;   // max |lateral deviation|
  TimingStats tsol;       // the whole controller step: waypoints, references, PI, solver
  double udev_deg = 0.0;  // mean |delta* - delta_ref|
  double adev = 0.0;      // mean |a - a_ref| [m/s^2] (coupled strategy)
  double vdev = 0.0;      // mean |vx - v_ref| [m/s]: how closely the speed follows its reference
  double iterations_mean = 0.0;
  int iterations_max = 0;
  int nonoptimal_steps = 0;  // solver returned a status other than optimal
  int deadline_steps = 0;    // of those, solves that hit the deadline (their fallback input was applied)
  double max_steering_rate_deg_s = 0.0;  // fastest change of the applied steering, the first step included
  int steps = 0;
  double time = 0.0;      // simulated [s]
  double distance = 0.0;  // arc length reached [m]
  bool completed = false;  // reached the end of the path within the time limit
  bool left_road = false;  // beyond the road edge (left or right of the centre line) at some step
  bool reentered = true;   // back within the tolerance of the centre line at the end
  // A run without a single control step (the road ends inside the first horizon) measured
  // nothing: the closed loop reports it as not completed.
  bool no_steps() const { return steps == 0; }
  bool failure() const { return left_road || !completed || !reentered; }
};

class IndicatorAccumulator {
 public:
  explicit IndicatorAccumulator(std::size_t num_waypoints);

  // `edge_distance`: from the centre line to the road edge on the side the vehicle is.
  void add_step(std::size_t waypoint, double lateral_offset, double edge_distance, double step_us,
                double delta_error, double a_error, double speed_error, int iterations, bool optimal,
                bool deadline = false);
  // |delta_k - delta_{k-1}| / Ts of the steering applied at one step (delta_{-1}: what the car
  // started with).
  void add_steering_rate(double rad_per_s);
  // Final bookkeeping: completion, re-entry (|final offset| <= tolerance), simulated time/distance.
  Indicators finish(bool completed, double final_offset, double reentry_tolerance, double time,
                    double distance) const;

 private:
  std::vector<double> offset_sum_;  // per waypoint: sum of |offset| over the steps it was nearest
  std::vector<int> offset_count_;
  std::vector<double> step_us_;
  double max_steering_rate_ = 0.0;
  double zmax_ = 0.0, udev_sum_ = 0.0, adev_sum_ = 0.0, vdev_sum_ = 0.0, iterations_sum_ = 0.0;
  int iterations_max_ = 0, nonoptimal_ = 0, deadline_ = 0, steps_ = 0;
  bool left_road_ = false;
};

}  // namespace mpcgen::sim
