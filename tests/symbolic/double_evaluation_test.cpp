#include "symbolic/double_evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace mpcgen::symbolic {
namespace {

class DoubleEvaluationTest : public ::testing::Test {
 protected:
  GiNaC::realsymbol x{"x"}, k{"k"};
  GiNaC::exmap values{{x, GiNaC::numeric(1, 2)}, {k, 3 * GiNaC::Pi}};
};

TEST_F(DoubleEvaluationTest, MatchesTheClosedForm) {
  const GiNaC::ex e = GiNaC::sin(k / 6) + GiNaC::atan2(x, -1) * GiNaC::pow(x, 3) - GiNaC::sqrt(GiNaC::abs(-x)) / GiNaC::exp(x);
  const double expected = std::sin(3 * M_PI / 6) + std::atan2(0.5, -1.0) * 0.125 - std::sqrt(0.5) / std::exp(0.5);
  ASSERT_TRUE(evaluate_in_doubles(e, values).has_value());
  EXPECT_NEAR(*evaluate_in_doubles(e, values), expected, 1e-15);
}

TEST_F(DoubleEvaluationTest, AnOverflowIsInfiniteAndAPoleHasNoValue) {
  EXPECT_EQ(evaluate_in_doubles(GiNaC::pow(GiNaC::numeric(10), 1000 * x), values), std::numeric_limits<double>::infinity());
  const GiNaC::exmap at_zero{{x, 0}};
  EXPECT_FALSE(evaluate_in_doubles(1 / x, at_zero).has_value());
  EXPECT_FALSE(evaluate_in_doubles(GiNaC::log(x), at_zero).has_value());
  EXPECT_FALSE(evaluate_in_doubles(GiNaC::sqrt(x - 1), values).has_value());  // not real
}

TEST_F(DoubleEvaluationTest, ASymbolWithoutAValueHasNoValue) {
  const GiNaC::realsymbol y("y");
  EXPECT_FALSE(evaluate_in_doubles(x + y, values).has_value());
}

TEST_F(DoubleEvaluationTest, ATowerThatIsHugeExactlyEndsAsInfinity) {
  // Exactly, (x + 2)^(x + 2^32) at x = 0 is an integer of 2^32 bits.
  const GiNaC::ex tower = GiNaC::pow(2, GiNaC::pow(x + 2, x + GiNaC::pow(GiNaC::numeric(2), 32)));
  EXPECT_EQ(evaluate_in_doubles(tower, {{x, 0}}), std::numeric_limits<double>::infinity());
}

TEST_F(DoubleEvaluationTest, APartBeyondTheDoubleRangeIsFoundInsideAnyExpression) {
  const GiNaC::realsymbol y("y");
  // exp(-exp(1000)) is 0 in doubles, but its part exp(1000) overflows; y has no value.
  EXPECT_TRUE(has_part_beyond_double_range(y * GiNaC::exp(-GiNaC::exp(1000)), values));
  EXPECT_TRUE(has_part_beyond_double_range(y + GiNaC::cosh(k * 100), values));  // cosh(300 pi)
  EXPECT_FALSE(has_part_beyond_double_range(y * GiNaC::exp(700) + GiNaC::exp(-1000), values));
  EXPECT_FALSE(has_part_beyond_double_range(1 / (x - GiNaC::numeric(1, 2)), values));  // a pole is no overflow
}

}  // namespace
}  // namespace mpcgen::symbolic
