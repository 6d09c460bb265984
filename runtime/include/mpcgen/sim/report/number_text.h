#pragma once

#include <cstdio>
#include <string>

namespace mpcgen::sim {

// One number through a printf format ("%.2f", "%.1e", ...): the reports' tables are printed
// with fixed digits per column, which std::to_string and iostreams make verbose.
inline std::string number_text(const char* printf_format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, printf_format, value);
  return buffer;
}

// A deviation in the thesis reports' style: two decimals below 10, one above (ours are often
// millimetres).
inline std::string deviation_text(double value) {
  return number_text(value > -10.0 && value < 10.0 ? "%.2f" : "%.1f", value);
}

}  // namespace mpcgen::sim
