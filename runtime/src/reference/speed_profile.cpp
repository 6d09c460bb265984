#include "mpcgen/sim/reference/speed_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mpcgen/sim/road/curvature.h"

namespace mpcgen::sim {

ProfileKind parse_profile_kind(const std::string& text) {
  if (text == "vmax" || text == "old") return ProfileKind::kVmax;
  if (text == "braking" || text == "new") return ProfileKind::kBraking;
  if (text == "constant" || text == "cruise") return ProfileKind::kConstant;
  throw std::invalid_argument("unknown speed profile '" + text + "' (expected vmax, braking or constant)");
}

std::vector<double> three_point_curvatures(const Path& path) {
  const std::size_t n = path.size();
  std::vector<double> rho(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i)
    rho[i] = three_point_curvature(path[i - 1].x, path[i - 1].y, path[i].x, path[i].y, path[i + 1].x,
                                   path[i + 1].y);
  rho[0] = rho[1];
  rho[n - 1] = rho[n - 2];
  return rho;
}

std::vector<double> curvature_speed_limit(const Path& path, const SpeedProfileSettings& settings) {
  const std::size_t n = path.size();
  const std::vector<double> rho = three_point_curvatures(path);
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    // sqrt(mu g / rho) diverges on straights: the cap applies there (thesis 5.7).
    const double limit = rho[i] > 0.0 ? std::sqrt(settings.friction_margin * settings.mu * settings.gravity / rho[i]) : settings.v_cap;
    v[i] = std::min(limit, settings.v_cap);
  }
  return v;
}

std::vector<double> braking_profile(const Path& path, const std::vector<double>& vmax,
                                    const SpeedProfileSettings& settings) {
  const std::size_t n = path.size();
  std::vector<double> v = vmax;
  const std::vector<double> rho = three_point_curvatures(path);
  // Hold each corner's minimum from its entry to its exit.
  const double straight = settings.v_cap * (1.0 - 1e-9);
  const double tolerance = 1e-9;  // three-point curvature noise on a constant-curvature ramp
  for (std::size_t i = 0; i < n;) {
    if (vmax[i] >= straight) {
      ++i;
      continue;
    }
    std::size_t begin = i, end = i;
    double corner_min = vmax[i];
    while (end < n && vmax[end] < straight) corner_min = std::min(corner_min, vmax[end++]);
    while (begin > 0 && rho[begin - 1] > settings.corner_curvature && rho[begin - 1] <= rho[begin] + tolerance)
      --begin;
    while (end < n && rho[end] > settings.corner_curvature && rho[end] <= rho[end - 1] + tolerance) ++end;
    std::fill(v.begin() + begin, v.begin() + end, corner_min);
    i = end;
  }
  // Backward: a vehicle at v[i] can reach v[i+1] braking at most brake_decel over ds.
  for (std::size_t i = n - 1; i-- > 0;) {
    const double ds = path[i + 1].s - path[i].s;
    v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2.0 * settings.brake_decel * ds));
  }
  // Forward: leave corners with at most exit_accel.
  for (std::size_t i = 1; i < n; ++i) {
    const double ds = path[i].s - path[i - 1].s;
    v[i] = std::min(v[i], std::sqrt(v[i - 1] * v[i - 1] + 2.0 * settings.exit_accel * ds));
  }
  return v;
}

namespace {

// a = v dv/ds = d(v^2/2)/ds, by central differences (one-sided at the ends).
std::vector<double> along_path_acceleration(const Path& path, const std::vector<double>& v) {
  const std::size_t n = v.size();
  std::vector<double> a(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i == 0 ? 0 : i - 1, hi = i + 1 == n ? n - 1 : i + 1;
    const double ds = path[hi].s - path[lo].s;
    if (ds > 0.0) a[i] = (v[hi] * v[hi] - v[lo] * v[lo]) / (2.0 * ds);
  }
  return a;
}

}  // namespace

SpeedProfile make_speed_profile(const Path& path, ProfileKind kind, const SpeedProfileSettings& settings) {
  SpeedProfile profile;
  switch (kind) {
    case ProfileKind::kVmax:
      profile.speed = curvature_speed_limit(path, settings);
      break;
    case ProfileKind::kBraking:
      profile.speed = braking_profile(path, curvature_speed_limit(path, settings), settings);
      break;
    case ProfileKind::kConstant:
      profile.speed.assign(path.size(), settings.constant_speed);
      break;
  }
  profile.acceleration = along_path_acceleration(path, profile.speed);
  return profile;
}

}  // namespace mpcgen::sim
