#include "symbolic/cse_printer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <regex>
#include <set>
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

// GiNaC stores c*(a - b) either as (a - b)*c or as -(b - a)*c, depending on
// hash values that change between runs; hold() builds both trees here.
GiNaC::ex held_product(const GiNaC::exvector& factors) { return GiNaC::mul(factors).hold(); }

std::string ginac_text(const GiNaC::ex& e) {
  std::ostringstream out;
  out << e;
  return out.str();
}

TEST_F(CsePrinterTest, NegatedSumsInProductsPrintIdentically) {
  const GiNaC::ex plain = held_product({x - y, psi});
  const GiNaC::ex negated = held_product({GiNaC::ex(-1), y - x, psi});
  ASSERT_NE(ginac_text(plain), ginac_text(negated));
  EXPECT_EQ(print_one(plain), "out = z[2]*(z[0] - z[1]);");
  EXPECT_EQ(print_one(negated), "out = z[2]*(z[0] - z[1]);");
  // Two sums, each sign flipped: the signs cancel.
  EXPECT_EQ(print_one(held_product({x - y, a - psi})), print_one(held_product({y - x, psi - a})));
  EXPECT_EQ(print_one(held_product({GiNaC::ex(2), x - y, a - psi})),
            print_one(held_product({GiNaC::ex(-2), y - x, a - psi})));
  // Odd powers keep the sign outside, even ones drop it, roots keep the sum as is.
  EXPECT_EQ(print_one(held_product({GiNaC::pow(x - y, -1), psi})),
            print_one(held_product({GiNaC::ex(-1), GiNaC::pow(y - x, -1), psi})));
  EXPECT_EQ(print({{"out", held_product({GiNaC::pow(x - y, 2), psi})}}).lines,
            print({{"out", held_product({GiNaC::pow(y - x, 2), psi})}}).lines);
  EXPECT_EQ(print_one(GiNaC::sqrt(y - x)), "out = std::sqrt(-z[0] + z[1]);");
}

TEST_F(CsePrinterTest, ASumAndItsNegationShareOneTemporary) {
  const CseCode code = print({{"out[0]", a * (x - y) + GiNaC::sin(x - y)}, {"out[1]", psi * (y - x)}});
  EXPECT_EQ(code.lines, (Lines{"const Scalar t0 = z[0] - z[1];", "const Scalar t1 = std::sin(t0);",
                               "out[0] = p[0]*t0 + t1;", "out[1] = -z[2]*t0;"}));
}

TEST_F(CsePrinterTest, NumericFactorsAreNotPartOfSharedSubexpressions) {
  const CseCode code = print({{"out[0]", 2 * x * y * a}, {"out[1]", psi - x * y * a}});
  EXPECT_EQ(code.lines, (Lines{"const Scalar t0 = p[0]*z[0]*z[1];", "out[0] = 2.0*t0;", "out[1] = z[2] - t0;"}));
}

// The dynamic bicycle's slip angles alpha_f = atan((vy + lf*r)/vx) - delta and
// alpha_r = atan((vy - lr*r)/vx), the tyre-force terms of dvy/dt and dr/dt and
// their Jacobian, built from symbols created in the given order. `negated`
// writes every sum the other way round (delta - ..., lr*r - vy) and negates it
// by hand, the way GiNaC stores the same expression in another run.
struct Bicycle {
  std::string ginac_text;
  CseCode code;
};

Bicycle build_bicycle(const std::vector<std::string>& creation_order, bool negated) {
  std::map<std::string, GiNaC::realsymbol> symbols;
  for (const std::string& name : creation_order) symbols.emplace(name, GiNaC::realsymbol(name));
  const GiNaC::realsymbol vx = symbols.at("vx"), vy = symbols.at("vy"), r = symbols.at("r"),
                          delta = symbols.at("delta"), lf = symbols.at("lf"), lr = symbols.at("lr"),
                          Cf = symbols.at("Cf"), Cr = symbols.at("Cr"), m = symbols.at("m"), Iz = symbols.at("Iz");
  const SymbolAccess access{{vx, "z[3]"},         {vy, "z[4]"},         {r, "z[5]"},
                            {delta, "u[0]"},      {lf, "constant::lf"}, {lr, "constant::lr"},
                            {Cf, "constant::Cf"}, {Cr, "constant::Cr"}, {m, "constant::m"},
                            {Iz, "constant::Iz"}};
  const GiNaC::ex minus_one = -1;
  GiNaC::ex alpha_f, alpha_r;
  if (negated) {
    alpha_f = held_product({minus_one, delta - GiNaC::atan(held_product({vy + lf * r, GiNaC::pow(vx, -1)}))});
    alpha_r = GiNaC::atan(held_product({minus_one, lr * r - vy, GiNaC::pow(vx, -1)}));
  } else {
    alpha_f = GiNaC::atan((vy + lf * r) / vx) - delta;
    alpha_r = GiNaC::atan((vy - lr * r) / vx);
  }
  const GiNaC::ex f_vy = -r * vx - (Cr * alpha_r + Cf * alpha_f * GiNaC::cos(delta)) / m;
  const GiNaC::ex f_r = (lr * Cr * alpha_r - lf * Cf * alpha_f * GiNaC::cos(delta)) / Iz;

  std::vector<Assignment> assignments = {{"alpha_f", alpha_f}, {"alpha_r", alpha_r}, {"f[0]", f_vy}, {"f[1]", f_r}};
  const GiNaC::realsymbol variables[] = {vx, vy, r, delta};
  for (int i = 0; i < 4; ++i) {
    const std::string column = std::to_string(i) + "]";
    assignments.push_back({"d_alpha_f[" + column, alpha_f.diff(variables[i])});
    assignments.push_back({"d_alpha_r[" + column, alpha_r.diff(variables[i])});
    assignments.push_back({"J[0][" + column, f_vy.diff(variables[i])});
    assignments.push_back({"J[1][" + column, f_r.diff(variables[i])});
  }
  Bicycle bicycle;
  for (const Assignment& assignment : assignments) bicycle.ginac_text += ginac_text(assignment.value) + ";";
  bicycle.code = print_with_cse(assignments, access);
  return bicycle;
}

TEST(CsePrinterDeterminismTest, SlipAnglesAndTheirJacobianDoNotDependOnGinacOrderOrSigns) {
  std::vector<std::string> order = {"vx", "vy", "r", "delta", "lf", "lr", "Cf", "Cr", "m", "Iz"};
  const Bicycle reference = build_bicycle(order, false);
  std::set<std::string> ginac_texts = {reference.ginac_text};
  for (int variant = 0; variant < 12; ++variant) {
    if (variant % 2 == 0) {
      std::reverse(order.begin(), order.end());
    } else {
      std::rotate(order.begin(), order.begin() + 3, order.end());
    }
    for (const bool negated : {false, true}) {
      const Bicycle bicycle = build_bicycle(order, negated);
      ginac_texts.insert(bicycle.ginac_text);
      EXPECT_EQ(bicycle.code.lines, reference.code.lines) << "variant " << variant << (negated ? " negated" : "");
      EXPECT_EQ(bicycle.code.temporary_count, reference.code.temporary_count);
    }
  }
  // The test only means something if GiNaC itself stored the expressions differently.
  EXPECT_GE(ginac_texts.size(), 3u);
  // The slip angles read as written, up to the order of the terms.
  // The slip angles read as written, up to the sign and order of the terms.
  const Lines& lines = reference.code.lines;
  ASSERT_GE(lines.size(), 16u);
  EXPECT_EQ(Lines(lines.begin(), lines.begin() + 6),
            (Lines{"const Scalar t0 = 1.0/z[3];", "const Scalar t1 = z[4] + constant::lf*z[5];",
                   "const Scalar t2 = std::atan(t0*t1);", "const Scalar t3 = u[0] - t2;",
                   "const Scalar t4 = z[4] - constant::lr*z[5];", "const Scalar t5 = std::atan(t0*t4);"}));
  EXPECT_NE(std::find(lines.begin(), lines.end(), "alpha_f = -t3;"), lines.end());
  EXPECT_NE(std::find(lines.begin(), lines.end(), "alpha_r = t5;"), lines.end());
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
