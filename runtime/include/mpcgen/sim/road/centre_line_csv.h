// Users' own roads: a CSV centre line "x,y[,width]" per line. A first line that is not numeric is
// taken as a header; blank lines and lines starting with '#' are skipped. Widths default to
// `default_width` when the column is absent.
#pragma once

#include <stdexcept>
#include <string>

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

Path load_centre_line_csv(const std::string& file, double default_width = 2.0);

// The parser behind load_centre_line_csv; `file` only names the source in errors.
Path parse_centre_line_csv(const std::string& text, const std::string& file,
                           double default_width = 2.0);

}  // namespace mpcgen::sim
