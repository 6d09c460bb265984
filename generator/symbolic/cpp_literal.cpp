#include "cpp_literal.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace mpcgen::symbolic {

std::string cpp_floating_literal(double value, const std::string& suffix) {
  if (!std::isfinite(value)) throw std::invalid_argument("cannot print a non-finite literal");
  char buffer[64];
  const std::to_chars_result written = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (written.ec != std::errc()) throw std::logic_error("std::to_chars failed");
  std::string text(buffer, written.ptr);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text + suffix;
}

}  // namespace mpcgen::symbolic
