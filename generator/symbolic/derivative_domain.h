// Functions whose derivative is undefined at points where their value is defined: abs at 0,
// sqrt and powers with a fractional exponent below 1 at a zero base, atan2 at the origin. The
// model is linearised at every reference, so such a point would make every solve there fail;
// the parser rejects these calls unless the argument's form rules the point out.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

namespace mpcgen::symbolic {

// True if e > 0 (strict) or e >= 0 for every real value of its symbols, judged by its form:
// positive numbers, even powers, exp and cosh, and sums and products of those.
bool positive_by_form(const GiNaC::ex& e, bool strict = true);

// Why `function(arguments)` (function "pow" also for '^') has no derivative somewhere it is
// defined, or nothing if its arguments' form rules that out. `arguments_text` is the source text
// of each argument, for the hint; constants are substituted by `constant_values` first.
std::optional<std::string> derivative_gap(const std::string& function, const std::vector<GiNaC::ex>& arguments,
                                          const std::vector<std::string>& arguments_text,
                                          const GiNaC::exmap& constant_values);

}  // namespace mpcgen::symbolic
