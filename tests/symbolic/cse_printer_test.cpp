#include "symbolic/cse_printer.h"

#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpcgen::symbolic {
namespace {

using Lines = std::vector<std::string>;

std::size_t count_occurrences(const Lines& lines, const std::string& needle) {
  std::size_t count = 0;
  for (const std::string& line : lines) {
    for (std::size_t pos = line.find(needle); pos != std::string::npos; pos = line.find(needle, pos + 1)) {
      ++count;
    }
  }
  return count;
}

class CsePrinterTest : public ::testing::Test {
 protected:
  CseCode print(const std::vector<Assignment>& assignments, const CseOptions& options = {}) {
    return print_with_cse(assignments, access, options);
  }
  // The single output line of a one-assignment print without temporaries.
  std::string print_one(const GiNaC::ex& value) {
    const CseCode code = print({{"out", value}});
    EXPECT_EQ(code.temporary_count, 0u);
    return code.lines.back();
  }

  GiNaC::realsymbol x{"x"}, y{"y"}, psi{"psi"}, a{"a"};
  SymbolAccess access{{x, "z[0]"}, {y, "z[1]"}, {psi, "z[2]"}, {a, "p[0]"}};
};

TEST_F(CsePrinterTest, RepeatedFunctionCallIsComputedOnce) {
  const CseCode code = print({{"out[0]", a * GiNaC::sin(psi)}, {"out[1]", x + GiNaC::sin(psi)}});
  EXPECT_EQ(count_occurrences(code.lines, "std::sin("), 1u);
  EXPECT_EQ(code.temporary_count, 1u);
  EXPECT_EQ(code.lines, (Lines{"const Scalar t0 = std::sin(z[2]);", "out[0] = p[0]*t0;", "out[1] = z[0] + t0;"}));
}

TEST_F(CsePrinterTest, FunctionCallsAreHoistedEvenWhenUsedOnce) {
  const CseCode code = print({{"out", GiNaC::cos(x) + 1}});
  EXPECT_EQ(code.lines, (Lines{"const Scalar t0 = std::cos(z[0]);", "out = t0 + 1.0;"}));
}

TEST_F(CsePrinterTest, TemporariesAreDefinedBeforeUse) {
  const CseCode code = print({{"out", GiNaC::sin(GiNaC::cos(x))}});
  EXPECT_EQ(code.lines,
            (Lines{"const Scalar t0 = std::cos(z[0]);", "const Scalar t1 = std::sin(t0);", "out = t1;"}));
}

TEST_F(CsePrinterTest, RepeatedSubexpressionAcrossOutputsIsHoisted) {
  const GiNaC::ex sum = x + y;
  const CseCode code = print({{"out[0]", a * sum}, {"out[1]", GiNaC::pow(sum, GiNaC::numeric(1, 3))}});
  EXPECT_EQ(count_occurrences(code.lines, "z[0] + z[1]"), 1u);
  EXPECT_EQ(code.lines, (Lines{"const Scalar t0 = z[0] + z[1];", "out[0] = p[0]*t0;",
                               "out[1] = std::pow(t0, 0.3333333333333333);"}));
}

TEST_F(CsePrinterTest, SubexpressionUsedOnceStaysInline) {
  EXPECT_EQ(print_one(a * (x + y)), "out = p[0]*(z[0] + z[1]);");
}

TEST_F(CsePrinterTest, PartsOfARepeatedSubexpressionAreNotHoistedSeparately) {
  const GiNaC::ex shared = a * (x + y);
  const CseCode code = print({{"out[0]", shared + x}, {"out[1]", shared + psi}});
  EXPECT_EQ(code.temporary_count, 1u);
  EXPECT_EQ(code.lines, (Lines{"const Scalar t0 = p[0]*(z[0] + z[1]);", "out[0] = z[0] + t0;",
                               "out[1] = z[2] + t0;"}));
}

TEST_F(CsePrinterTest, IdenticalOutputsShareOneTemporary) {
  const CseCode code = print({{"a", GiNaC::exp(x)}, {"b", GiNaC::exp(x)}});
  EXPECT_EQ(code.lines, (Lines{"const Scalar t0 = std::exp(z[0]);", "a = t0;", "b = t0;"}));
}

TEST_F(CsePrinterTest, PowersPrintAsProductsQuotientsAndRoots) {
  EXPECT_EQ(print_one(GiNaC::pow(x, 2)), "out = z[0]*z[0];");
  EXPECT_EQ(print_one(GiNaC::pow(x, 4)), "out = z[0]*z[0]*z[0]*z[0];");
  EXPECT_EQ(print_one(GiNaC::pow(x, -1)), "out = 1.0/z[0];");
  EXPECT_EQ(print_one(GiNaC::pow(x, -2)), "out = 1.0/(z[0]*z[0]);");
  EXPECT_EQ(print_one(GiNaC::sqrt(x)), "out = std::sqrt(z[0]);");
  EXPECT_EQ(print_one(GiNaC::pow(x, GiNaC::numeric(-1, 2))), "out = 1.0/std::sqrt(z[0]);");
  EXPECT_EQ(print_one(GiNaC::pow(x, 5)), "out = std::pow(z[0], 5.0);");
  EXPECT_EQ(print_one(GiNaC::pow(x, GiNaC::numeric(3, 2))), "out = std::pow(z[0], 1.5);");
  EXPECT_EQ(print_one(GiNaC::pow(x, y)), "out = std::pow(z[0], z[1]);");
}

TEST_F(CsePrinterTest, BaseOfAProductPowerIsComputedOnce) {
  const CseCode code = print({{"out", GiNaC::pow(x + y, 2)}});
  EXPECT_EQ(code.lines, (Lines{"const Scalar t0 = z[0] + z[1];", "out = t0*t0;"}));
}

TEST_F(CsePrinterTest, SignsAndDenominators) {
  EXPECT_EQ(print_one(x - y), "out = z[0] - z[1];");
  EXPECT_EQ(print_one(-x), "out = -z[0];");
  EXPECT_EQ(print_one(x - 2 * y), "out = z[0] - 2.0*z[1];");
  EXPECT_EQ(print_one(a - x * y), "out = p[0] - z[0]*z[1];");
  EXPECT_EQ(print_one(2 * x / y), "out = 2.0*z[0]/z[1];");
  EXPECT_EQ(print_one(a / GiNaC::pow(x, 2)), "out = p[0]/(z[0]*z[0]);");
  EXPECT_EQ(print_one(1 / (x + y)), "out = 1.0/(z[0] + z[1]);");
  EXPECT_EQ(print_one(a / (x + y)), "out = p[0]/(z[0] + z[1]);");
  EXPECT_EQ(print_one(a / (x + y) / GiNaC::pow(psi, 3)), "out = p[0]/(z[2]*z[2]*z[2]*(z[0] + z[1]));");
  EXPECT_EQ(print_one(-a / (x * y)), "out = -p[0]/(z[0]*z[1]);");
  EXPECT_EQ(print_one(x / 2 - GiNaC::numeric(3, 4)), "out = 0.5*z[0] - 0.75;");
  EXPECT_EQ(print_one(GiNaC::ex(0)), "out = 0.0;");
  EXPECT_EQ(print_one(GiNaC::Pi * x), "out = 3.141592653589793*z[0];");
  EXPECT_EQ(print_one(-GiNaC::Pi * x / 180), "out = -0.017453292519943295*z[0];");  // rounded once
}

TEST_F(CsePrinterTest, FloatCodeHasNoDoubleLiterals) {
  CseOptions options;
  options.scalar_type = "float";
  options.literal_suffix = "f";
  const CseCode code =
      print({{"out[0]", x / 2 + 2 + GiNaC::sin(x / 3)},
             {"out[1]", GiNaC::pow(y, 5) + 1 / x + GiNaC::pow(a, GiNaC::numeric(-1, 2)) - GiNaC::Pi}},
            options);
  EXPECT_EQ(code.lines.front(), "const float t0 = std::sin(0.3333333333333333f*z[0]);");
  const std::regex floating_literal(R"((\d*\.\d+|\d+\.\d*|\d+e[+-]?\d+)(e[+-]?\d+)?f?)");
  std::size_t literals = 0;
  for (const std::string& line : code.lines) {
    for (std::sregex_iterator it(line.begin(), line.end(), floating_literal), end; it != end; ++it) {
      ++literals;
      EXPECT_EQ(it->str().back(), 'f') << "double literal '" << it->str() << "' in: " << line;
    }
  }
  EXPECT_GE(literals, 6u);  // 0.5, 2.0, 1/3, 5.0, 1.0 (twice), pi
}

TEST_F(CsePrinterTest, ScalarTypeAndTemporaryPrefixAreConfigurable) {
  CseOptions options;
  options.scalar_type = "double";
  options.temporary_prefix = "cse_";
  const CseCode code = print({{"out", GiNaC::tanh(x)}}, options);
  EXPECT_EQ(code.lines, (Lines{"const double cse_0 = std::tanh(z[0]);", "out = cse_0;"}));
}

TEST_F(CsePrinterTest, SameInputGivesSameOutput) {
  const std::vector<Assignment> assignments = {
      {"dz[0]", a * GiNaC::cos(psi + x) - y * GiNaC::sin(psi + x)},
      {"dz[1]", a * GiNaC::sin(psi + x) + GiNaC::pow(x * y + 1, 2) / (x - y)},
      {"dz[2]", GiNaC::atan2(y, x) * GiNaC::abs(x) + GiNaC::exp(-x * x)},
  };
  const CseCode first = print(assignments);
  const CseCode second = print(assignments);
  EXPECT_EQ(first.lines, second.lines);
  EXPECT_EQ(first.temporary_count, second.temporary_count);
}

// Builds the same model from symbols created in the given order and prints it.
struct Model {
  std::vector<Assignment> assignments;
  std::string ginac_text;  // GiNaC's own printing, which follows its internal operand order
  CseCode code;
};

Model build_model(bool reverse_creation) {
  std::vector<GiNaC::realsymbol> created;
  const char* names[] = {"v", "psi", "delta", "X", "Y"};
  for (int i = 0; i < 5; ++i) created.emplace_back(names[reverse_creation ? 4 - i : i]);
  auto symbol = [&](const std::string& name) {
    for (const GiNaC::realsymbol& s : created) {
      if (s.get_name() == name) return s;
    }
    throw std::logic_error(name);
  };
  const GiNaC::ex v = symbol("v"), psi = symbol("psi"), delta = symbol("delta"), X = symbol("X"),
                  Y = symbol("Y");
  SymbolAccess access{{X, "z[0]"}, {Y, "z[1]"}, {psi, "z[2]"}, {v, "z[3]"}, {delta, "u[0]"}};

  Model model;
  model.assignments = {
      {"f[0]", v * GiNaC::cos(psi + delta) + X - Y},
      {"f[1]", v * GiNaC::sin(psi + delta) + X * Y * delta},
      {"f[2]", v * GiNaC::tan(delta) / 3 + GiNaC::pow(X + Y + delta, 2) - psi * v},
      {"f[3]", (v * GiNaC::cos(psi + delta) * X * Y).diff(GiNaC::ex_to<GiNaC::symbol>(psi))},
  };
  std::ostringstream text;
  for (const Assignment& assignment : model.assignments) text << assignment.value << ';';
  model.ginac_text = text.str();
  model.code = print_with_cse(model.assignments, access);
  return model;
}

TEST(CsePrinterDeterminismTest, OutputDoesNotDependOnSymbolCreationOrder) {
  const Model forward = build_model(false);
  const Model reversed = build_model(true);
  // The test only means something if GiNaC itself ordered operands differently.
  ASSERT_NE(forward.ginac_text, reversed.ginac_text);
  EXPECT_EQ(forward.code.lines, reversed.code.lines);
  EXPECT_EQ(forward.code.temporary_count, reversed.code.temporary_count);
}

TEST_F(CsePrinterTest, MissingSymbolAccessIsAnError) {
  GiNaC::realsymbol unknown("w");
  EXPECT_THROW(print({{"out", x + unknown}}), std::invalid_argument);
}

TEST_F(CsePrinterTest, ComplexSymbolDerivativeOfAbsIsRejected) {
  GiNaC::symbol complex_symbol("c");
  SymbolAccess with_complex = access;
  with_complex.emplace(complex_symbol, "c");
  const GiNaC::ex derivative = GiNaC::diff(GiNaC::abs(complex_symbol), complex_symbol);
  EXPECT_THROW(print_with_cse({{"out", derivative}}, with_complex), std::invalid_argument);
}

TEST_F(CsePrinterTest, RealSymbolDerivativeOfAbsPrints) {
  const CseCode code = print({{"out", GiNaC::diff(GiNaC::abs(x), x)}});
  EXPECT_EQ(code.lines, (Lines{"const Scalar t0 = std::abs(z[0]);", "out = z[0]/t0;"}));
}

TEST_F(CsePrinterTest, NonRealNumbersAreRejected) {
  EXPECT_THROW(print({{"out", x + GiNaC::I}}), std::invalid_argument);
}

}  // namespace
}  // namespace mpcgen::symbolic
