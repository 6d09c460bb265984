// C++ spelling of floating-point constants.
#pragma once

#include <string>

namespace mpcgen::symbolic {

// Shortest decimal that reads back as exactly `value` (std::to_chars, so
// locale-independent and identical on every conforming library), always
// with a '.' or an exponent so it is a floating literal, then `suffix`
// ("f" for float code, "" for double): 0.5 -> "0.5f", 2 -> "2.0f",
// 1e20 -> "1e+20f". Requires a finite value.
std::string cpp_floating_literal(double value, const std::string& suffix);

}  // namespace mpcgen::symbolic
