#pragma once
// Command-line number flags of the runtime's tools (mpcsim, mpcbench): finite and within a range.
// CLI::Range lets NaN through, and a NaN or negative time limit used to be turned into a step
// count by an overflowing float-to-integer cast.

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

namespace mpcgen::sim::cli {

// Accepts a number in [lowest, highest] (strictly above `lowest` when `lowest_excluded`).
inline CLI::Validator finite_within(double lowest, double highest, bool lowest_excluded = false) {
  const std::string range = std::string(lowest_excluded ? "(" : "[") + CLI::detail::to_string(lowest) + ", " +
                            CLI::detail::to_string(highest) + "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0') return "'" + text + "' is not a number";
        if (!std::isfinite(v)) return "'" + text + "' is not a finite number";
        if (v < lowest || v > highest || (lowest_excluded && v == lowest)) return "'" + text + "' is outside " + range;
        return "";
      },
      "finite, in " + range);
}

}  // namespace mpcgen::sim::cli
