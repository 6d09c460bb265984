#include "emit/number_format.h"

#include "symbolic/cpp_literal.h"

namespace mpcgen {

std::string round_trip(double value) { return symbolic::cpp_floating_literal(value, ""); }

std::string cpp_literal(double value, Precision precision) {
  return symbolic::cpp_floating_literal(value, precision == Precision::kFloat ? "f" : "");
}

}  // namespace mpcgen
