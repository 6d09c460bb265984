// Users' own roads: a CSV centre line per line, in one of three layouts told apart by the number
// of fields:
//   x,y                      widths default to `default_width` (half each side)
//   x,y,width                a symmetric road
//   x,y,w_right,w_left       the TUMFTM racetrack-database layout (`# x_m,y_m,w_tr_right_m,w_tr_left_m`):
//                            distances from the centre line to the right and left edges
// A first line that is not numeric is taken as a header; blank lines and lines starting with '#'
// are skipped. Every data line must have the same number of fields.
//
// Closed tracks: a last point equal to the first is dropped and closes the track; a last point
// within three median spacings of the first and a fifth of the line's length (the racetrack
// database does not repeat it) closes it too, unless `closure` says otherwise.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "mpcgen/sim/road/path.h"

namespace mpcgen::sim {

// Message has the form "FILE:LINE: error: WHAT".
class PathFileError : public std::runtime_error {
 public:
  PathFileError(const std::string& file, int line, const std::string& what);
  int line() const { return line_; }

 private:
  int line_;
};

enum class TrackClosure { kAuto, kOpen, kClosed };
TrackClosure parse_track_closure(const std::string& text);  // "auto", "open", "closed"

// The points of a centre-line file as written, with the line each came from.
struct CentreLineSamples {
  std::string file;
  std::vector<double> x, y, width_right, width_left;
  std::vector<int> line;
  bool closed = false;
  std::size_t size() const { return x.size(); }
};

CentreLineSamples parse_centre_line_samples(const std::string& text, const std::string& file,
                                            double default_width = 2.0,
                                            TrackClosure closure = TrackClosure::kAuto);
CentreLineSamples read_centre_line_samples(const std::string& file, double default_width = 2.0,
                                           TrackClosure closure = TrackClosure::kAuto);

// The points as they are: headings by central differences, curvature by three points (no
// smoothing; see smooth_track in road/track.h for what mpcsim drives on).
Path path_from_samples(const CentreLineSamples& samples);
Path load_centre_line_csv(const std::string& file, double default_width = 2.0);

// The parser behind load_centre_line_csv; `file` only names the source in errors.
Path parse_centre_line_csv(const std::string& text, const std::string& file,
                           double default_width = 2.0);

}  // namespace mpcgen::sim
