// Parses a number with an optional unit ("50 deg", "-5 m/s^2", "10 ms",
// "1.5") into its SI value. The unit table is small and explicit on purpose:
//   rad deg s ms m m/s km/h m/s^2 rad/s deg/s kg kg*m^2 N N/rad 1/s
// Units must be written exactly like that (no inner spaces); whitespace
// between the number and the unit is optional.
#pragma once

#include "source_error.h"

#include <optional>
#include <string>

namespace mpcgen::symbolic {

struct UnitResult {
  double value = 0.0;                // in SI units, valid when ok()
  std::string si_unit;               // unit of `value`: "rad" for "deg", "" for a plain number
  std::optional<SourceError> error;  // set when parsing failed
  bool ok() const { return !error.has_value(); }
};

// The conversion (e.g. the exact decimal times pi/180, or times 5/18 for
// km/h) is evaluated exactly or with 50 digits and rounded to double once.
// No exception escapes.
UnitResult parse_quantity(const std::string& text);

// "rad, deg, s, ...", in table order, for error messages and docs.
std::string known_units();

}  // namespace mpcgen::symbolic
