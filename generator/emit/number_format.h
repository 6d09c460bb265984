// Floating-point literals for emitted code and the IR JSON: enough digits to round-trip
// (shortest decimal that reads back exactly), always recognisably floating-point.
#pragma once

#include <string>

#include "description/description.h"

namespace mpcgen {

std::string cpp_literal(double value, Precision precision);
std::string round_trip(double value);  // for comments and text

}  // namespace mpcgen
