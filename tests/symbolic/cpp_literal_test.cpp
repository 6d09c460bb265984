#include "symbolic/cpp_literal.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace mpcgen::symbolic {
namespace {

TEST(CppLiteralTest, AlwaysAFloatingLiteralWithTheSuffix) {
  EXPECT_EQ(cpp_floating_literal(0.5, ""), "0.5");
  EXPECT_EQ(cpp_floating_literal(0.5, "f"), "0.5f");
  EXPECT_EQ(cpp_floating_literal(2.0, ""), "2.0");
  EXPECT_EQ(cpp_floating_literal(2.0, "f"), "2.0f");
  EXPECT_EQ(cpp_floating_literal(-3.0, ""), "-3.0");
  EXPECT_EQ(cpp_floating_literal(1e20, "f"), "1e+20f");
  EXPECT_EQ(cpp_floating_literal(0.1, ""), "0.1");
}

TEST(CppLiteralTest, RoundTripsExactly) {
  const double values[] = {1.0 / 3.0, 3.141592653589793, 2.0 / 3.0 * 1e-300, 5e-324, 1.7976931348623157e308,
                           0.1 + 0.2, 123456789.125};
  for (const double value : values) {
    const std::string literal = cpp_floating_literal(value, "");
    EXPECT_EQ(std::strtod(literal.c_str(), nullptr), value) << literal;
  }
}

TEST(CppLiteralTest, RejectsNonFiniteValues) {
  EXPECT_THROW(cpp_floating_literal(std::numeric_limits<double>::infinity(), ""), std::invalid_argument);
}

}  // namespace
}  // namespace mpcgen::symbolic
