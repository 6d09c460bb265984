#include "mpcgen/sim/reference/waypoint_finder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mpcgen::sim {

namespace {

double distance2(const Waypoint& w, double x, double y) {
  const double dx = w.x - x, dy = w.y - y;
  return dx * dx + dy * dy;
}

double chord(const Waypoint& a, const Waypoint& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Waypoint of stage i >= 1 given stage i-1 at `prev` and stage 0 at arc length s0; walks forward only.
std::size_t next_stage(const Path& path, double s0, std::size_t prev, std::size_t i, double step,
                       StageSpacing spacing, bool& reached_end) {
  const std::size_t last = path.size() - 1;
  if (spacing != StageSpacing::kThesisChord) {
    const double target = s0 + static_cast<double>(i) * step;
    if (target > path[last].s) reached_end = true;
    std::size_t j = prev;
    while (j < last && path[j + 1].s < target) ++j;
    if (j < last && std::fabs(path[j + 1].s - target) < std::fabs(path[j].s - target)) ++j;
    return j;
  }
  if (prev == last) {
    reached_end = true;
    return last;
  }
  std::size_t j = prev + 1;
  while (j < last && chord(path[j], path[prev]) < step) ++j;
  if (j == last && chord(path[j], path[prev]) < step) reached_end = true;
  if (j > prev + 1 && std::fabs(chord(path[j - 1], path[prev]) - step) <= std::fabs(chord(path[j], path[prev]) - step))
    --j;
  return j;
}

}  // namespace

WaypointFinder::WaypointFinder(const Path& path, WaypointSearchSettings settings)
    : path_(path), settings_(settings) {
  const double spacing = path.length() / static_cast<double>(path.size() - 1);
  behind_ = std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(settings.window_behind / spacing)));
  ahead_ = std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(settings.window_ahead / spacing)));
}

void WaypointFinder::reset(std::size_t hint) { last_ = std::min(hint, path_.size() - 1); }

std::size_t WaypointFinder::nearest(double x, double y) {
  const std::size_t last = path_.size() - 1;
  std::size_t lo = last_ > behind_ ? last_ - behind_ : 0;
  std::size_t hi = std::min(last, last_ + ahead_);
  std::size_t best = lo;
  double best_d2 = std::numeric_limits<double>::infinity();
  std::size_t scanned_lo = lo, scanned_hi = lo;  // [scanned_lo, scanned_hi) already evaluated
  auto scan = [&](std::size_t a, std::size_t b) {  // inclusive range
    for (std::size_t k = a; k <= b; ++k) {
      const double d2 = distance2(path_[k], x, y);
      if (d2 < best_d2) best_d2 = d2, best = k;
    }
  };
  scan(lo, hi);
  scanned_lo = lo;
  scanned_hi = hi;
  // Slide while the minimum sits on an edge of what was scanned: the vehicle moved further than
  // the window (or the hint was stale).
  while (best == scanned_hi && scanned_hi < last) {
    const std::size_t b = std::min(last, scanned_hi + ahead_);
    scan(scanned_hi + 1, b);
    scanned_hi = b;
  }
  while (best == scanned_lo && scanned_lo > 0) {
    const std::size_t a = scanned_lo > behind_ ? scanned_lo - behind_ : 0;
    scan(a, scanned_lo - 1);
    scanned_lo = a;
  }
  last_ = best;
  return best;
}

namespace {

// All stages, given the waypoint nearest the vehicle.
void fill_stages(const Path& path, std::size_t first, double x, double y, double step, StageSpacing spacing,
                 WaypointSelection& out) {
  const std::size_t count = out.index.size();
  out.reached_end = false;
  out.interpolated = spacing == StageSpacing::kInterpolated;
  out.s.resize(count);
  const double s0 = out.interpolated ? project_arc_length(path, first, x, y) : path[first].s;
  out.index[0] = first;
  out.s[0] = s0;
  for (std::size_t i = 1; i < count; ++i) {
    out.index[i] = next_stage(path, s0, out.index[i - 1], i, step, spacing, out.reached_end);
    out.s[i] = out.interpolated ? std::fmin(s0 + static_cast<double>(i) * step, path.length())
                                : path[out.index[i]].s;
  }
}

}  // namespace

void WaypointFinder::find(double x, double y, double step_distance, std::size_t count,
                          WaypointSelection& out) {
  out.index.resize(count);
  if (count == 0) return;
  fill_stages(path_, nearest(x, y), x, y, step_distance, settings_.spacing, out);
}

namespace {

// Stage i at s_0 + v t_i + a t_i^2 / 2, t_i = time_of(i).
// flag_end: set out.reached_end when a stage falls past the path's end (the finder's own test
// only knows the uniform spacing).
template <class TimeOf>
void space_stages(const Path& path, double v, double a, TimeOf time_of, bool flag_end, WaypointSelection& out) {
  const std::size_t count = out.index.size();
  if (count < 2 || out.s.size() != count) return;
  const std::size_t last = path.size() - 1;
  const double s0 = out.s[0];
  double previous = s0;
  for (std::size_t i = 1; i < count; ++i) {
    const double t = time_of(i);
    const double unclamped = s0 + v * t + 0.5 * a * t * t;
    if (flag_end && unclamped > path.length()) out.reached_end = true;
    const double target = std::clamp(unclamped, previous, path.length());
    previous = target;
    std::size_t j = out.index[i - 1];
    while (j < last && path[j + 1].s <= target) ++j;
    if (out.interpolated) {
      out.index[i] = j;  // the waypoint starting the segment that holds the stage
      out.s[i] = target;
    } else {
      if (j < last && std::fabs(path[j + 1].s - target) < std::fabs(path[j].s - target)) ++j;
      out.index[i] = j;
      out.s[i] = path[j].s;
    }
  }
}

}  // namespace

void space_stages_for_acceleration(const Path& path, double v, double a, double ts, WaypointSelection& out) {
  space_stages(path, v, a, [ts](std::size_t i) { return static_cast<double>(i) * ts; }, false, out);
}

void space_stages_at_times(const Path& path, double v, double a, const std::vector<double>& stage_times,
                           WaypointSelection& out) {
  if (stage_times.size() < out.index.size())
    throw std::invalid_argument("space_stages_at_times: fewer stage times than stages");
  space_stages(path, v, a, [&stage_times](std::size_t i) { return stage_times[i]; }, true, out);
}

std::size_t brute_force_nearest(const Path& path, double x, double y) {
  std::size_t best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < path.size(); ++k) {
    const double d2 = distance2(path[k], x, y);
    if (d2 < best_d2) best_d2 = d2, best = k;
  }
  return best;
}

void brute_force_waypoints(const Path& path, double x, double y, double step_distance,
                           std::size_t count, StageSpacing spacing, WaypointSelection& out) {
  out.index.assign(count, 0);
  out.s.assign(count, 0.0);
  out.reached_end = false;
  out.interpolated = spacing == StageSpacing::kInterpolated;
  if (count == 0) return;
  const std::size_t n = path.size();
  out.index[0] = brute_force_nearest(path, x, y);
  const double s0 = out.interpolated ? project_arc_length(path, out.index[0], x, y) : path[out.index[0]].s;
  out.s[0] = s0;
  for (std::size_t i = 1; i < count; ++i) {
    const std::size_t prev = out.index[i - 1];
    double best_err = std::numeric_limits<double>::infinity();
    std::size_t best = n - 1;
    if (spacing != StageSpacing::kThesisChord) {
      const double target = s0 + static_cast<double>(i) * step_distance;
      if (target > path[n - 1].s) out.reached_end = true;
      for (std::size_t k = 0; k < n; ++k) {
        const double err = std::fabs(path[k].s - target);
        if (err < best_err) best_err = err, best = k;
      }
      out.s[i] = out.interpolated ? std::fmin(target, path.length()) : path[best].s;
    } else {
      if (prev == n - 1 || chord(path[n - 1], path[prev]) < step_distance) out.reached_end = true;
      for (std::size_t k = prev + 1; k < n; ++k) {
        const double err = std::fabs(chord(path[k], path[prev]) - step_distance);
        if (err < best_err) best_err = err, best = k;
      }
      out.s[i] = path[best].s;
    }
    out.index[i] = best;
  }
}

}  // namespace mpcgen::sim
