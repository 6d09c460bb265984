// Rounding of exact GiNaC constants (rationals, pi, sqrt(2), ...) to double.
#pragma once

#include <ginac/ginac.h>

#include <optional>

namespace mpcgen::symbolic {

// Nearest double to a real constant expression. Rationals are rounded once,
// directly; anything else (pi/180, sqrt(2)) is first evaluated with 50 decimal
// digits so that the single final rounding dominates the error.
// Returns nullopt if `value` is not a real constant or is outside the finite
// double range. cln rounds nonzero magnitudes below 2^-1022, the denormals, to 0: those count
// as outside, as in exceeds_double_range.
std::optional<double> exact_to_double(const GiNaC::ex& value);

}  // namespace mpcgen::symbolic
