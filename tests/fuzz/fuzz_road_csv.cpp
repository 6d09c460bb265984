// Fuzz target: the road CSV reader of mpcsim (x,y[,width] or x,y,w_right,w_left per line). A malformed road must give a
// PathFileError "FILE:LINE: error: ..."; an accepted one must have finite arc length, headings
// and curvatures, and increasing arc length.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "fuzz_check.h"
#include "mpcgen/sim/road/centre_line_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const mpcgen::sim::Path path = mpcgen::sim::parse_centre_line_csv(text, "fuzz.csv");
    for (std::size_t i = 0; i < path.size(); ++i) {
      const mpcgen::sim::Waypoint& w = path[i];
      if (!std::isfinite(w.s) || !std::isfinite(w.heading) || !std::isfinite(w.curvature) || !(w.width_left > 0) || !(w.width_right > 0))
        mpcgen_fuzz::finding("accepted a road with a non-finite waypoint");
      if (i > 0 && !(w.s > path[i - 1].s)) mpcgen_fuzz::finding("accepted a road whose arc length does not increase");
    }
  } catch (const mpcgen::sim::PathFileError& e) {
    if (!mpcgen_fuzz::is_located(e.what(), "fuzz.csv", false)) mpcgen_fuzz::finding(std::string("unlocated error: ") + e.what());
  } catch (const std::exception& e) {
    mpcgen_fuzz::finding(std::string("exception that is not a PathFileError: ") + e.what());
  }
  return 0;
}
