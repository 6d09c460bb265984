#include "mpcgen/sim/road/track.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "mpcgen/sim/road/curvature.h"
#include "mpcgen/sim/road/smoothing_spline.h"

namespace mpcgen::sim {

namespace {

// Input thresholds for the warnings.
constexpr double kCoarseTurnRad = 20.0 * M_PI / 180.0;  // the road turns more than this between two points
constexpr double kNoiseCurvatureFraction = 0.1;        // raw curvature error above 10 % of the tightest corner
constexpr double kResidualFractionOfEdge = 0.25;      // the spline passes a quarter of the half width from a point

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char text[512];
  std::snprintf(text, sizeof text, fmt, a, b, c, d);
  return text;
}

std::string located(const CentreLineSamples& c, int line) { return c.file + ":" + std::to_string(line) + ": warning: "; }

// Piecewise-linear interpolation of a per-point value in the chord parameter, cyclic when closed.
double interpolate_column(const std::vector<double>& t, const std::vector<double>& v, double period, bool closed,
                          double at) {
  const std::size_t n = t.size();
  if (at <= t.front()) return v.front();
  if (at >= t.back()) {
    if (!closed) return v.back();
    const double f = (at - t.back()) / (period - t.back());
    return v.back() + std::min(1.0, f) * (v.front() - v.back());
  }
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), at) - t.begin()) - 1;
  const double f = (at - t[k]) / (t[k + 1] - t[k]);
  return v[k] + f * (v[std::min(k + 1, n - 1)] - v[k]);
}

// A road of very few points (a cubic needs four) gets the midpoints of its segments added.
CentreLineSamples with_midpoints(const CentreLineSamples& c) {
  CentreLineSamples d = c;
  d.x.clear(), d.y.clear(), d.width_right.clear(), d.width_left.clear(), d.line.clear();
  const std::size_t n = c.size(), segments = c.closed ? n : n - 1;
  for (std::size_t i = 0; i < n; ++i) {
    d.x.push_back(c.x[i]), d.y.push_back(c.y[i]), d.line.push_back(c.line[i]);
    d.width_right.push_back(c.width_right[i]), d.width_left.push_back(c.width_left[i]);
    if (i >= segments) continue;
    const std::size_t j = (i + 1) % n;
    d.x.push_back(0.5 * (c.x[i] + c.x[j])), d.y.push_back(0.5 * (c.y[i] + c.y[j])), d.line.push_back(c.line[j]);
    d.width_right.push_back(0.5 * (c.width_right[i] + c.width_right[j]));
    d.width_left.push_back(0.5 * (c.width_left[i] + c.width_left[j]));
  }
  return d;
}

}  // namespace

Track make_track(const CentreLineSamples& samples, const TrackSettings& settings) {
  if (!(settings.spacing > 0.0)) throw std::invalid_argument("the waypoint spacing must be positive");
  CentreLineSamples c = samples;
  while (c.size() < 8) c = with_midpoints(c);
  const std::size_t n = c.size();
  Track track;
  track.closed = c.closed;
  // Chord-length parameter of the points; a closed track's period includes the closing segment.
  std::vector<double> t(n, 0.0), segment(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    segment[i] = std::hypot(c.x[i] - c.x[i - 1], c.y[i] - c.y[i - 1]);
    t[i] = t[i - 1] + segment[i];
  }
  const double closing = c.closed ? std::hypot(c.x.front() - c.x.back(), c.y.front() - c.y.back()) : 0.0;
  const double period = t.back() + closing;
  std::vector<double> spacings(segment.begin() + 1, segment.end());
  if (c.closed) spacings.push_back(closing);
  std::sort(spacings.begin(), spacings.end());
  track.input_spacing_median = spacings[spacings.size() / 2];
  track.input_spacing_max = spacings.back();
  track.smoothing_length = settings.smoothing_length > 0.0   ? settings.smoothing_length
                           : settings.smoothing_length == 0.0 ? std::max(2.0 * settings.wheelbase, 10.0 * track.input_spacing_median)
                                                              : 0.0;
  const double knot_spacing = track.smoothing_length > 0.0
                                  ? std::min(track.input_spacing_median, 0.25 * track.smoothing_length)
                                  : track.input_spacing_median;

  // A closed track is fitted on the lap with a stretch of the track wrapped on before and after,
  // so the spline has no ends within the lap; only the lap itself is sampled.
  std::vector<double> ft, fx, fy, fw;
  const double pad = c.closed ? std::min(0.5 * period, std::max(4.0 * track.smoothing_length,
                                                                 10.0 * track.input_spacing_median))
                              : 0.0;
  auto add = [&](std::size_t i, double shift) {
    ft.push_back(t[i] + shift);
    fx.push_back(c.x[i]);
    fy.push_back(c.y[i]);
  };
  if (c.closed)
    for (std::size_t i = 0; i < n; ++i)
      if (t[i] - period >= -pad && t[i] - period < -0.5 * closing) add(i, -period);
  for (std::size_t i = 0; i < n; ++i) add(i, 0.0);
  if (c.closed)
    for (std::size_t i = 0; i < n; ++i)
      if (t[i] + period <= period + pad) add(i, period);
  // Each point weighs the stretch of centre line it stands for, so the fit is an integral over
  // the road and does not depend on how densely a stretch was sampled.
  fw.resize(ft.size());
  for (std::size_t i = 0; i < ft.size(); ++i) {
    const double before = i > 0 ? ft[i] - ft[i - 1] : ft[1] - ft[0];
    const double after = i + 1 < ft.size() ? ft[i + 1] - ft[i] : before;
    fw[i] = 0.5 * (before + after);
  }
  const SmoothingSpline2D spline(ft, fx, fy, fw, track.smoothing_length, knot_spacing);

  // How far the points are from the spline, and how wrong their own three-point curvature is.
  double residual2 = 0.0, curvature_error2 = 0.0, half_width_min = 1e300;
  for (std::size_t i = 0; i < n; ++i) {
    const CurvePoint p = spline.eval(t[i]);
    const double r = std::hypot(p.x - c.x[i], p.y - c.y[i]);
    residual2 += r * r;
    if (r > track.residual_max) track.residual_max = r, track.residual_max_line = c.line[i];
    half_width_min = std::min({half_width_min, c.width_left[i], c.width_right[i]});
    const bool has_neighbours = c.closed || (i > 0 && i + 1 < n);
    if (has_neighbours) {
      const std::size_t a = (i + n - 1) % n, b = (i + 1) % n;
      const double raw = signed_three_point_curvature(c.x[a], c.y[a], c.x[i], c.y[i], c.x[b], c.y[b]);
      const double e = raw - curvature_of(p);
      curvature_error2 += e * e;
    }
  }
  track.residual_rms = std::sqrt(residual2 / static_cast<double>(n));
  track.raw_curvature_rms_error = std::sqrt(curvature_error2 / static_cast<double>(c.closed ? n : n - 2));

  // Arc length of the spline on a fine grid, then waypoints at equal arc-length steps.
  const double t_end = c.closed ? period : t.back();
  const std::size_t fine = static_cast<std::size_t>(std::ceil(t_end / (0.25 * settings.spacing))) + 1;
  std::vector<double> grid_t(fine), grid_s(fine, 0.0);
  CurvePoint previous = spline.eval(0.0);
  for (std::size_t k = 0; k < fine; ++k) {
    grid_t[k] = t_end * static_cast<double>(k) / static_cast<double>(fine - 1);
    const CurvePoint p = spline.eval(grid_t[k]);
    if (k > 0) grid_s[k] = grid_s[k - 1] + std::hypot(p.x - previous.x, p.y - previous.y);
    previous = p;
  }
  track.length = grid_s.back();
  const std::size_t steps = std::max<std::size_t>(2, static_cast<std::size_t>(std::llround(track.length / settings.spacing)));
  const std::size_t count = c.closed ? steps : steps + 1;
  std::vector<Waypoint> w(count);
  std::size_t k = 0;
  for (std::size_t j = 0; j < count; ++j) {
    const double s = track.length * static_cast<double>(j) / static_cast<double>(steps);
    while (k + 2 < fine && grid_s[k + 1] < s) ++k;
    const double f = grid_s[k + 1] > grid_s[k] ? (s - grid_s[k]) / (grid_s[k + 1] - grid_s[k]) : 0.0;
    const double at = grid_t[k] + std::min(1.0, std::max(0.0, f)) * (grid_t[k + 1] - grid_t[k]);
    const CurvePoint p = spline.eval(at);
    w[j].x = p.x;
    w[j].y = p.y;
    w[j].heading = std::atan2(p.dy, p.dx);
    w[j].curvature = curvature_of(p);
    w[j].s = s;
    w[j].width_right = interpolate_column(t, c.width_right, period, c.closed, at);
    w[j].width_left = interpolate_column(t, c.width_left, period, c.closed, at);
    track.max_curvature = std::max(track.max_curvature, std::fabs(w[j].curvature));
  }
  track.lap = Path(c.file, std::move(w));

  // Coarse input: the road turns a lot between two points, so the corners' shape is a guess.
  for (std::size_t i = 1; i < n + (c.closed ? 1 : 0); ++i) {
    const std::size_t b = i % n;
    const double length = b == 0 ? closing : segment[b];
    const double mid = b == 0 ? t.back() + 0.5 * closing : 0.5 * (t[b - 1] + t[b]);
    const double kappa = std::fabs(curvature_of(spline.eval(mid)));
    if (length * kappa > kCoarseTurnRad) {
      track.warnings.push_back(located(c, c.line[b]) +
                               format("the points are too coarse for the corners: %.3g m from the previous point "
                                      "where the smoothed road has a radius of %.3g m (it turns %.0f deg between "
                                      "them); give points at most %.3g m apart",
                                      length, 1.0 / kappa, length * kappa * 180.0 / M_PI, kCoarseTurnRad / kappa));
      break;
    }
  }
  if (track.residual_max > kResidualFractionOfEdge * half_width_min)
    track.warnings.push_back(located(c, track.residual_max_line) +
                             format("the smoothed centre line passes %.3g m from this point (RMS over all points "
                                    "%.3g m, smoothing length %.3g m): if the road really bends there, give a "
                                    "shorter --smoothing",
                                    track.residual_max, track.residual_rms, track.smoothing_length));
  if (track.raw_curvature_rms_error > kNoiseCurvatureFraction * track.max_curvature &&
      track.raw_curvature_rms_error > 1e-3)
    track.warnings.push_back(c.file + ": warning: " +
                             format("the points are noisy: their three-point curvature is off the smoothed "
                                    "centre line's by %.3g 1/m RMS (its tightest corner: %.3g 1/m; points %.2g mm "
                                    "RMS from it); mpcsim drives on the smoothed centre line",
                                    track.raw_curvature_rms_error, track.max_curvature, 1e3 * track.residual_rms));
  return track;
}

Path repeat_laps(const Track& track, int laps, double run_out) {
  if (!track.closed) throw std::invalid_argument("laps need a closed track");
  if (laps < 1) throw std::invalid_argument("the number of laps must be at least 1");
  const std::vector<Waypoint>& lap = track.lap.waypoints();
  std::vector<Waypoint> w;
  const double total = laps * track.length + std::max(0.0, run_out);
  w.reserve(static_cast<std::size_t>(total / (track.length / static_cast<double>(lap.size()))) + 2);
  for (int k = 0;; ++k)
    for (const Waypoint& p : lap) {
      Waypoint q = p;
      q.s += k * track.length;
      if (q.s > total) return Path(track.lap.name(), std::move(w));
      w.push_back(q);
    }
}

}  // namespace mpcgen::sim
