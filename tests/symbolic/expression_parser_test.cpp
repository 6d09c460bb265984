#include "symbolic/expression_parser.h"
#include "symbolic/real_abs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

namespace mpcgen::symbolic {
namespace {

::testing::AssertionResult Same(const GiNaC::ex& actual, const GiNaC::ex& expected) {
  if (actual.is_equal(expected)) return ::testing::AssertionSuccess();
  std::ostringstream out;
  out << "got " << actual << ", expected " << expected;
  return ::testing::AssertionFailure() << out.str();
}

class ExpressionParserTest : public ::testing::Test {
 protected:
  GiNaC::ex parse_ok(const std::string& text) {
    const ParseResult result = parse_expression(text, table);
    EXPECT_TRUE(result.ok()) << "'" << text << "': " << (result.error ? result.error->message : "");
    return result.expression;
  }

  SourceError parse_error(const std::string& text) {
    const ParseResult result = parse_expression(text, table);
    EXPECT_FALSE(result.ok()) << "'" << text << "' parsed as " << result.expression;
    return result.error.value_or(SourceError{});
  }

  GiNaC::realsymbol x{"x"}, y{"y"}, psi{"psi"}, v{"v"};
  SymbolTable table{{{"x", x}, {"y", y}, {"psi", psi}, {"v", v}, {"L", GiNaC::numeric(27, 10)}}};
};

TEST_F(ExpressionParserTest, PowerIsRightAssociative) {
  EXPECT_TRUE(Same(parse_ok("2^3^2"), 512));
  EXPECT_TRUE(Same(parse_ok("x^y^2"), GiNaC::pow(x, GiNaC::pow(y, 2))));
}

TEST_F(ExpressionParserTest, PowerBindsTighterThanUnaryMinus) {
  EXPECT_TRUE(Same(parse_ok("-x^2"), -GiNaC::pow(x, 2)));
  EXPECT_TRUE(Same(parse_ok("-2^2"), -4));
  EXPECT_TRUE(Same(parse_ok("(-2)^2"), 4));
}

TEST_F(ExpressionParserTest, PowersWithVariableExponentsNestAtMostThreeDeep) {
  // d/dx of a tower repeats the levels below each level: a ten-level one found by fuzz_expression
  // kept GiNaC's differentiation busy for minutes.
  const GiNaC::ex three = parse_ok("2^x^x^x");
  EXPECT_TRUE(Same(three, GiNaC::pow(2, GiNaC::pow(x, GiNaC::pow(x, x)))));
  (void)three.diff(x);
  EXPECT_TRUE(Same(parse_ok("2^(x*3^(x*4^x))*5^(y*6^y)"),
                   GiNaC::pow(2, x * GiNaC::pow(3, x * GiNaC::pow(4, x))) * GiNaC::pow(5, y * GiNaC::pow(6, y))));
  const SourceError error = parse_error("v + 2^x^x^x^x");
  EXPECT_NE(error.message.find("powers with a variable exponent nest 4 deep here (limit 3"), std::string::npos) << error.message;
  EXPECT_EQ(error.offset, 5u);  // the '^' of the outermost level
}

TEST_F(ExpressionParserTest, AConstantInAVariableExponentIsBoundedLikeAConstantPower) {
  // GiNaC expands a^(x + c) into a^x * a^c with a^c exact: abs() of 2.5e29^(x - 1.5e29) never ended.
  EXPECT_TRUE(Same(parse_ok("abs(2^(x - 100))"), real_abs(GiNaC::pow(2, x - 100))));
  // The check reads the exponent's sum as it stands, without expanding it.
  (void)parse_ok("2^((x+y+v+1)^32)");
  const SourceError error = parse_error("abs(2.5e29^(x - 1.5e29))");
  EXPECT_NE(error.message.find("the constant part of the exponent gives a factor outside the double range"),
            std::string::npos) << error.message;
  EXPECT_EQ(error.offset, 10u);  // its '^'
}

TEST_F(ExpressionParserTest, TheExponentsValueAtZeroIsBoundedToo) {
  // abs() makes GiNaC expand 2^((u + 11^30)^2) into 2^(u^2) * 2^(2*11^30*u) * 2^(11^60), with the
  // last factor exact: the exponent's value with the variables at 0 is bounded.
  (void)parse_ok("abs(2^((x + 30)^2))");
  const SourceError expanded = parse_error("abs(2^((x + 11^30)^2))");
  EXPECT_NE(expanded.message.find("the constant part of the exponent gives a factor outside the double range"),
            std::string::npos) << expanded.message;
  EXPECT_EQ(expanded.offset, 5u);
  // That value is computed in doubles: exactly, the exponent is 2^(2^32) at 0, an integer of 2^32
  // bits, and raising 2 to it never ended.
  const SourceError tower = parse_error("2^((x + 2)^(x + 2^32))");
  EXPECT_NE(tower.message.find("the constant part of the exponent gives a factor outside the double range"),
            std::string::npos) << tower.message;
  // A pole at 0 is no bound: 2^(1/x) has no constant factor to expand.
  (void)parse_ok("2^(1/x) + 2^log(x)");
}

TEST_F(ExpressionParserTest, EveryConstantPartStaysInTheDoubleRange) {
  // exp(1000) is a finite float to GiNaC, but no double: rejected at the function that makes it.
  const SourceError exp_error = parse_error("x*exp(1000)");
  EXPECT_NE(exp_error.message.find("'exp(...)' gives a value outside the double range"), std::string::npos) << exp_error.message;
  EXPECT_EQ(exp_error.offset, 2u);
  const SourceError cosh_error = parse_error("cosh(L*400)*v");
  EXPECT_NE(cosh_error.message.find("'cosh(...)' gives a value outside the double range"), std::string::npos)
      << cosh_error.message;
  // Found by fuzz_expression: 2^exp(2^1.95) is 2.1e14, and evaluating exp(-exp(2^(...))) in
  // GiNaC's floats asked for a 40 TB integer. Its inner exp() is now the error.
  const SourceError tower = parse_error("x^-exp(-exp(2^exp(2^1.95)))");
  EXPECT_NE(tower.message.find("'exp(...)' gives a value outside the double range"), std::string::npos) << tower.message;
  EXPECT_EQ(tower.offset, 8u);  // the inner exp
  // Large but finite constants, and those that underflow, are kept.
  EXPECT_TRUE(Same(parse_ok("exp(700)*x + exp(-1000)*y"), GiNaC::exp(700) * x + GiNaC::exp(-1000) * y));
}

TEST_F(ExpressionParserTest, PowersThatGiNaCMergesAreBoundedByTheirMergedExponent) {
  // GiNaC builds ((x + u)^32)^32 as (x + u)^1024, and abs() of it expanded for minutes.
  (void)parse_ok("((x + v)^4)^8 * (x + v)^-16");
  const SourceError nested = parse_error("((x + v)^32)^32");
  EXPECT_NE(nested.message.find("the power is a polynomial of degree 1024 once expanded (limit 64"), std::string::npos)
      << nested.message;
  EXPECT_EQ(nested.offset, 12u);  // the outer '^'
  const SourceError merged = parse_error("(x + v)^-20 * (x + v)^-20");
  EXPECT_NE(merged.message.find("merges powers of one variable expression into exponent -40"), std::string::npos)
      << merged.message;
  const SourceError product = parse_error("abs((x + v)^32 * (x + v)^32)");
  EXPECT_NE(product.message.find("into exponent 64"), std::string::npos) << product.message;
  EXPECT_EQ(product.offset, 15u);  // the '*'
}

TEST_F(ExpressionParserTest, APowerOfAPolynomialIsBoundedByItsExpandedDegree) {
  // Degree 3 * 32 = 96: nested once more inside abs(), GiNaC's expansion took gigabytes.
  (void)parse_ok("((x + 6*v + 1)^2 - 2)^32 + (x*v + 1)^32");
  const SourceError error = parse_error("abs(((x + 6*v + 1)^3 - 2)^32)");
  EXPECT_NE(error.message.find("the power is a polynomial of degree 96 once expanded (limit 64"), std::string::npos)
      << error.message;
  EXPECT_EQ(error.offset, 25u);  // the outer '^'
  // A merged power is held to the same degree: (x^3 + 1)^22, though each factor is below 64.
  const SourceError merged = parse_error("(x^3 + 1)^20 * (x^3 + 1)^2");
  EXPECT_NE(merged.message.find("the power is a polynomial of degree 66 once expanded (limit 64"), std::string::npos)
      << merged.message;
  // Other powers are atoms of the expansion: sin(x)^32 and (2^x + 1)^32 are of degree 32.
  (void)parse_ok("(sin(x) + 1)^32 + (2^x + v)^32");
}

TEST_F(ExpressionParserTest, ExponentMayHaveASign) {
  EXPECT_TRUE(Same(parse_ok("2^-1"), GiNaC::numeric(1, 2)));
  EXPECT_TRUE(Same(parse_ok("2^-x^2"), GiNaC::pow(2, -GiNaC::pow(x, 2))));
}

TEST_F(ExpressionParserTest, BinaryOperatorsAreLeftAssociativeWithUsualPrecedence) {
  EXPECT_TRUE(Same(parse_ok("1 - 2 - 3"), -4));
  EXPECT_TRUE(Same(parse_ok("8/4/2"), 1));
  EXPECT_TRUE(Same(parse_ok("2*3+4*5"), 26));
  EXPECT_TRUE(Same(parse_ok("(2+3)*4"), 20));
  EXPECT_TRUE(Same(parse_ok("x*y^2"), x * GiNaC::pow(y, 2)));
  EXPECT_TRUE(Same(parse_ok("x - y/v"), x - y / v));
}

TEST_F(ExpressionParserTest, UnaryPlusAndRepeatedSigns) {
  EXPECT_TRUE(Same(parse_ok("+x"), x));
  EXPECT_TRUE(Same(parse_ok("--x"), x));
  EXPECT_TRUE(Same(parse_ok("x - -y"), x + y));
}

TEST_F(ExpressionParserTest, DecimalsAreExactRationals) {
  const GiNaC::ex half = parse_ok("0.5");
  ASSERT_TRUE(GiNaC::is_a<GiNaC::numeric>(half));
  EXPECT_TRUE(GiNaC::ex_to<GiNaC::numeric>(half).is_rational());
  EXPECT_TRUE(Same(half, GiNaC::numeric(1, 2)));
  EXPECT_TRUE(Same(parse_ok("1e-3"), GiNaC::numeric(1, 1000)));
  EXPECT_TRUE(Same(parse_ok("2.4E+3"), 2400));
  EXPECT_TRUE(Same(parse_ok(".5"), GiNaC::numeric(1, 2)));
  EXPECT_TRUE(Same(parse_ok("5."), 5));
  EXPECT_TRUE(Same(parse_ok("0.1 + 0.2 - 0.3"), 0));  // not true in binary floating point
  EXPECT_TRUE(Same(parse_ok("x^0.5"), GiNaC::sqrt(x)));
  EXPECT_TRUE(Same(parse_ok("007"), 7));
  EXPECT_TRUE(Same(parse_ok("12345678901234567890"), GiNaC::numeric("12345678901234567890")));
}

TEST_F(ExpressionParserTest, TableConstantsAndBuiltinPi) {
  EXPECT_TRUE(Same(parse_ok("L*2"), GiNaC::numeric(27, 5)));
  EXPECT_TRUE(Same(parse_ok("pi/2"), GiNaC::Pi / 2));
  SymbolTable shadowing{{{"pi", 3}}};
  EXPECT_TRUE(Same(parse_expression("pi", shadowing).expression, 3));
}

TEST_F(ExpressionParserTest, EveryFunctionBuildsTheGinacFunction) {
  EXPECT_TRUE(Same(parse_ok("sin(x)"), GiNaC::sin(x)));
  EXPECT_TRUE(Same(parse_ok("cos(x)"), GiNaC::cos(x)));
  EXPECT_TRUE(Same(parse_ok("tan(x)"), GiNaC::tan(x)));
  EXPECT_TRUE(Same(parse_ok("asin(x)"), GiNaC::asin(x)));
  EXPECT_TRUE(Same(parse_ok("acos(x)"), GiNaC::acos(x)));
  EXPECT_TRUE(Same(parse_ok("atan(x)"), GiNaC::atan(x)));
  EXPECT_TRUE(Same(parse_ok("atan2(y, x)"), GiNaC::atan2(y, x)));
  EXPECT_FALSE(Same(parse_ok("atan2(y, x)"), GiNaC::atan2(x, y)));
  EXPECT_TRUE(Same(parse_ok("sinh(x)"), GiNaC::sinh(x)));
  EXPECT_TRUE(Same(parse_ok("cosh(x)"), GiNaC::cosh(x)));
  EXPECT_TRUE(Same(parse_ok("tanh(x)"), GiNaC::tanh(x)));
  EXPECT_TRUE(Same(parse_ok("exp(x)"), GiNaC::exp(x)));
  EXPECT_TRUE(Same(parse_ok("log(x)"), GiNaC::log(x)));
  EXPECT_TRUE(Same(parse_ok("sqrt(x)"), GiNaC::sqrt(x)));
  EXPECT_TRUE(Same(parse_ok("abs(x)"), real_abs(x)));
  EXPECT_TRUE(Same(parse_ok("pow(x, 3)"), GiNaC::pow(x, 3)));
  EXPECT_TRUE(Same(parse_ok(" sin ( x + cos(y) ) "), GiNaC::sin(x + GiNaC::cos(y))));
}

TEST_F(ExpressionParserTest, EvaluatesToTheHandComputedValue) {
  const GiNaC::ex e = parse_ok("v*cos(psi) + x^2/y - atan2(y, x) + sqrt(L)*exp(-x)");
  const GiNaC::ex at_point = GiNaC::evalf(e.subs(GiNaC::lst{x == GiNaC::numeric(3, 10),
                                                             y == GiNaC::numeric(-12, 10),
                                                             psi == GiNaC::numeric(7, 10),
                                                             v == GiNaC::numeric(25, 10)}));
  ASSERT_TRUE(GiNaC::is_a<GiNaC::numeric>(at_point));
  const double expected =
      2.5 * std::cos(0.7) + 0.3 * 0.3 / -1.2 - std::atan2(-1.2, 0.3) + std::sqrt(2.7) * std::exp(-0.3);
  EXPECT_NEAR(GiNaC::ex_to<GiNaC::numeric>(at_point).to_double(), expected, 1e-13);
}

TEST_F(ExpressionParserTest, UnknownSymbolListsTheKnownOnes) {
  const SourceError error = parse_error("x + vz");
  EXPECT_EQ(error.offset, 4u);
  EXPECT_EQ(error.message, "unknown symbol 'vz' (known: L, psi, v, x, y)");
}

TEST_F(ExpressionParserTest, UnknownFunction) {
  const SourceError error = parse_error("2*sinn(x)");
  EXPECT_EQ(error.offset, 2u);
  EXPECT_EQ(error.message.rfind("unknown function 'sinn' (known: sin, cos,", 0), 0u) << error.message;
}

TEST_F(ExpressionParserTest, NonDifferentiableFunctionsAreRejectedWithAReason) {
  const SourceError error = parse_error("1 + min(x, y)");
  EXPECT_EQ(error.offset, 4u);
  EXPECT_EQ(error.message.rfind("function 'min' is not supported: it is not differentiable", 0), 0u)
      << error.message;
}

TEST_F(ExpressionParserTest, WrongArgumentCount) {
  SourceError error = parse_error("x + atan2(y)");
  EXPECT_EQ(error.offset, 4u);
  EXPECT_EQ(error.message, "function 'atan2' takes 2 arguments, got 1");
  error = parse_error("sin(x, y)");
  EXPECT_EQ(error.offset, 0u);
  EXPECT_EQ(error.message, "function 'sin' takes 1 argument, got 2");
  error = parse_error("cos()");
  EXPECT_EQ(error.message, "function 'cos' takes 1 argument, got 0");
}

TEST_F(ExpressionParserTest, UnclosedParenthesis) {
  SourceError error = parse_error("2*(x + y");
  EXPECT_EQ(error.offset, 8u);
  EXPECT_EQ(error.message, "expected ')' to close the '(' 6 characters earlier, found end of input");
  error = parse_error("(x y)");
  EXPECT_EQ(error.offset, 3u);
  EXPECT_EQ(error.message, "expected ')' to close the '(' 3 characters earlier, found 'y'");
  error = parse_error("(sin(x) + 1");  // the outer one
  EXPECT_EQ(error.offset, 11u);
  EXPECT_EQ(error.message, "expected ')' to close the '(' 11 characters earlier, found end of input");
}

TEST_F(ExpressionParserTest, UnclosedArgumentList) {
  SourceError error = parse_error("sin(x");
  EXPECT_EQ(error.offset, 5u);
  EXPECT_EQ(error.message,
            "expected ',' or ')' in the arguments of 'sin' opened 2 characters earlier, found end of input");
  error = parse_error("atan2(y x)");
  EXPECT_EQ(error.offset, 8u);
  EXPECT_EQ(error.message, "expected ',' or ')' in the arguments of 'atan2' opened 3 characters earlier, found 'x'");
}

// The caller turns the error's offset into file:line:column; a message that
// names another position says how far back it is, never "at offset N".
TEST_F(ExpressionParserTest, MessagesDoNotMentionOffsets) {
  for (const char* text : {"", "  \t ", "2 x", "2*(x + y", "(x y)", "(sin(x) + 1", "sin(x", "atan2(y x)",
                           "x)", "x $", "x * / y", "x + $y", "x + 1e+", "x + sin", "x + vz", "x +", "x**2",
                           "x/0", "2*sinn(x)", "1 + min(x, y)", "cos()", "v(2)", "1 + log(0)", "(-1)^0.5",
                           "1e-400", "x + \xC3\xA9"}) {
    const SourceError error = parse_error(text);
    EXPECT_EQ(error.message.find("offset"), std::string::npos) << "'" << text << "': " << error.message;
  }
}

TEST_F(ExpressionParserTest, UnexpectedCharacter) {
  SourceError error = parse_error("x + $y");
  EXPECT_EQ(error.offset, 4u);
  EXPECT_EQ(error.message, "unexpected character '$'");
  error = parse_error("x $");
  EXPECT_EQ(error.offset, 2u);
  EXPECT_EQ(error.message, "unexpected character '$'");
  error = parse_error("x + \xC3\xA9");  // UTF-8 e-acute, reported whole
  EXPECT_EQ(error.offset, 4u);
  EXPECT_EQ(error.message, "unexpected character '\xC3\xA9'");
}

TEST_F(ExpressionParserTest, EmptyExpression) {
  EXPECT_EQ(parse_error("").message, "empty expression");
  const SourceError error = parse_error("  \t ");
  EXPECT_EQ(error.offset, 0u);
  EXPECT_EQ(error.message, "empty expression");
}

TEST_F(ExpressionParserTest, TrailingInput) {
  SourceError error = parse_error("2 x");
  EXPECT_EQ(error.offset, 2u);
  EXPECT_EQ(error.message.rfind("trailing input after expression", 0), 0u) << error.message;
  error = parse_error("x)");
  EXPECT_EQ(error.offset, 1u);
  EXPECT_EQ(error.message, "unmatched ')'");
}

TEST_F(ExpressionParserTest, MissingOperand) {
  SourceError error = parse_error("x +");
  EXPECT_EQ(error.offset, 3u);
  EXPECT_EQ(error.message, "expected a number, symbol, function call or '(' but found end of input");
  error = parse_error("x * / y");
  EXPECT_EQ(error.offset, 4u);
  EXPECT_EQ(error.message, "expected a number, symbol, function call or '(' but found '/'");
  error = parse_error("x**2");
  EXPECT_EQ(error.offset, 1u);
  EXPECT_EQ(error.message, "'**' is not an operator; use '^' for powers");
}

TEST_F(ExpressionParserTest, MalformedOrHugeNumbers) {
  SourceError error = parse_error("x + 1e+");
  EXPECT_EQ(error.offset, 5u);
  EXPECT_EQ(error.message, "expected digits after exponent 'e'");
  error = parse_error("2*1e400");
  EXPECT_EQ(error.offset, 2u);
  EXPECT_EQ(error.message, "number '1e400' is out of the range of double");
  EXPECT_EQ(parse_error("1e-400").offset, 0u);
  EXPECT_EQ(parse_error("1e99999999999999999999").offset, 0u);  // no giant integer is built
  parse_ok("1e308");
}

TEST_F(ExpressionParserTest, FunctionNameWithoutArguments) {
  const SourceError error = parse_error("x + sin");
  EXPECT_EQ(error.offset, 4u);
  EXPECT_EQ(error.message, "function 'sin' needs an argument list, e.g. 'sin(x)'");
}

TEST_F(ExpressionParserTest, SymbolCalledAsFunction) {
  const SourceError error = parse_error("v(2)");
  EXPECT_EQ(error.offset, 0u);
  EXPECT_EQ(error.message, "'v' is a symbol, not a function (missing operator?)");
}

TEST_F(ExpressionParserTest, EvaluationErrorsPointAtTheOperation) {
  SourceError error = parse_error("x/0");
  EXPECT_EQ(error.offset, 1u);
  EXPECT_EQ(error.message.rfind("cannot evaluate '/'", 0), 0u) << error.message;
  error = parse_error("1 + log(0)");
  EXPECT_EQ(error.offset, 4u);
  EXPECT_EQ(error.message.rfind("cannot evaluate 'log(...)'", 0), 0u) << error.message;
  error = parse_error("(x-x)^-1");
  EXPECT_EQ(error.offset, 5u);
}

TEST_F(ExpressionParserTest, ComplexResultsAreRejected) {
  SourceError error = parse_error("x + log(-1)");
  EXPECT_EQ(error.offset, 4u);
  EXPECT_EQ(error.message, "'log(...)' gives a complex value here");
  error = parse_error("(-1)^0.5");
  EXPECT_EQ(error.offset, 4u);
}

TEST_F(ExpressionParserTest, NestingIsLimited) {
  parse_ok(std::string(200, '(') + "x" + std::string(200, ')'));
  const SourceError error = parse_error(std::string(300, '(') + "x" + std::string(300, ')'));
  EXPECT_EQ(error.message, "expression nested too deeply (limit 256)");
  EXPECT_EQ(error.offset, 256u);
  EXPECT_EQ(parse_error(std::string(100000, '-') + "x").message, "expression nested too deeply (limit 256)");
}

// With require_derivatives (how the dynamics are parsed), calls whose derivative is undefined
// at a point where they are defined are rejected at the call, unless the argument's form rules
// that point out.
TEST_F(ExpressionParserTest, CallsWithoutADerivativeSomewhereAreRejectedWhereWritten) {
  table.require_derivatives = true;
  SourceError error = parse_error("v*abs(x)");
  EXPECT_EQ(error.offset, 2u);
  EXPECT_NE(error.message.find("abs has no derivative where its argument is 0"), std::string::npos) << error.message;
  EXPECT_NE(error.message.find("sqrt((x)^2 + c)"), std::string::npos) << error.message;
  error = parse_error("1 + sqrt(x^2 + y)");
  EXPECT_EQ(error.offset, 4u);
  EXPECT_NE(error.message.find("sqrt(x^2 + y + c)"), std::string::npos) << error.message;
  error = parse_error("atan2(y, x)");
  EXPECT_EQ(error.offset, 0u);
  EXPECT_NE(error.message.find("both arguments are 0"), std::string::npos) << error.message;
  error = parse_error("v * x^0.5");
  EXPECT_EQ(error.offset, 5u);
  EXPECT_NE(error.message.find("fractional exponent below 1"), std::string::npos) << error.message;
  error = parse_error("pow(x, y)");
  EXPECT_NE(error.message.find("variable exponent"), std::string::npos) << error.message;
  error = parse_error("x^(1/3)");
  EXPECT_EQ(error.offset, 1u);

  // Arguments positive by their form (constants by their value), whole and >= 1 exponents, and
  // constant arguments are differentiable everywhere.
  table.constant_values[table.symbols["y"]] = GiNaC::numeric(3);  // y stands for a constant 3 here
  for (const char* text : {"sqrt(x^2 + 1)", "sqrt(exp(v) + x^4)", "abs(x^2 + 0.1)", "atan2(v, x^2 + 1)", "x^1.5",
                           "x^-2", "x^2", "(psi^2 + 1)^0.5", "sqrt(L)", "2^x", "sqrt(y)", "sqrt(x^2 + y)", "abs(L)"}) {
    parse_ok(text);
  }
  table.require_derivatives = false;  // the parser alone accepts them all
  for (const char* text : {"abs(x)", "sqrt(x)", "atan2(y, x)", "x^0.5"}) parse_ok(text);
}

}  // namespace
}  // namespace mpcgen::symbolic
