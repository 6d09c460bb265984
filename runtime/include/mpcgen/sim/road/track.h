// What mpcsim drives on from a centre-line file: a smoothing spline through the points (road/
// smoothing_spline.h), resampled at the waypoint spacing the controller needs, with headings and
// curvature from the spline's derivatives; and, for closed tracks, the lap repeated.
#pragma once

#include <string>
#include <vector>

#include "mpcgen/sim/road/centre_line_csv.h"
#include "mpcgen/sim/road/path.h"

namespace mpcgen::sim {

struct TrackSettings {
  // Waypoint spacing of the resampled centre line [m]: the thesis corner's (Algorithm 1 picks one
  // waypoint about v Ts apart, 0.1 m at 10 m/s and Ts = 0.01 s, so several per controller step).
  double spacing = 0.045;
  // Smoothing length [m] (a wiggle of this wavelength keeps half its amplitude); 0 means
  // max(2 wheelbases, 10 median spacings of the points): a bend shorter than twice the wheelbase
  // is no road a car can follow, and ten spacings average out the points' own noise. Negative
  // means no smoothing penalty at all (a least-squares spline with knots as dense as the points).
  double smoothing_length = 0.0;
  double wheelbase = 2.807;  // [m], for the default smoothing length
};

struct Track {
  Path lap;            // one lap of a closed track (its last waypoint one spacing before the first), or the road
  bool closed = false;
  double length = 0.0;  // lap length [m], the closing stretch included
  double input_spacing_median = 0.0, input_spacing_max = 0.0;  // [m]
  double smoothing_length = 0.0;                                // used [m]
  double residual_rms = 0.0, residual_max = 0.0;                // points' distance from the spline [m]
  int residual_max_line = 0;
  double raw_curvature_rms_error = 0.0;  // three-point curvature of the points against the spline's [1/m]
  double max_curvature = 0.0;            // of the spline [1/m]
  std::vector<std::string> warnings;     // "FILE:LINE: warning: ..." for coarse or noisy input
};

Track make_track(const CentreLineSamples& samples, const TrackSettings& settings = {});

// `laps` copies of a closed track's lap one after the other (arc length continuing), followed by
// `run_out` metres more of the track so a horizon reaching past the finish still has road.
Path repeat_laps(const Track& track, int laps, double run_out);

}  // namespace mpcgen::sim
