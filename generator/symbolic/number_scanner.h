// Scans a decimal number literal (42, 0.5, .5, 5., 1e-3, 2.4E+3) into an
// exact rational. Shared by the expression parser and the unit parser so
// both accept exactly the same spelling of numbers.
//
// Why exact rationals and not doubles: "0.1" becomes exactly 1/10, so GiNaC
// can simplify (x^0.5 is sqrt(x), 0.1 + 0.2 - 0.3 is 0, 2*0.5*x is x), the
// symbolic results do not depend on how a platform parses floats, and the
// emitted literal is rounded to the target precision only once, at printing.
#pragma once

#include "source_error.h"

#include <ginac/ginac.h>

#include <cstddef>
#include <optional>
#include <string>

namespace mpcgen::symbolic {

struct ScannedNumber {
  std::size_t end = 0;               // offset just past the literal
  GiNaC::numeric value;              // exact value, valid when !error
  std::optional<SourceError> error;  // malformed or out of the double range
};

// True if a number literal starts at `offset` (a digit, or '.' then a digit).
bool starts_number(const std::string& text, std::size_t offset);

// Scans the literal starting at `offset`; requires starts_number(text, offset).
// No sign: the expression parser treats '-' as an operator.
ScannedNumber scan_number(const std::string& text, std::size_t offset);

}  // namespace mpcgen::symbolic
