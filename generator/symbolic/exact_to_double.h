// Rounding of exact GiNaC constants (rationals, pi, sqrt(2), ...) to double.
#pragma once

#include <ginac/ginac.h>

#include <optional>

namespace mpcgen::symbolic {

// Nearest double to a real constant expression. Rationals are rounded once,
// directly; anything else (pi/180, sqrt(2)) is first evaluated with 50 decimal
// digits so that the single final rounding dominates the error.
// Returns nullopt if `value` is not a real constant or is outside the finite
// double range (a nonzero value that would round to 0 counts as outside).
std::optional<double> exact_to_double(const GiNaC::ex& value);

}  // namespace mpcgen::symbolic
