#include "expression_parser.h"

#include "derivative_domain.h"
#include "double_evaluation.h"
#include "function_table.h"
#include "number_scanner.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

namespace mpcgen::symbolic {
namespace {

// Guards the recursive descent against stack exhaustion on hostile input.
constexpr int kMaxNesting = 256;

// Thrown inside the parser only; parse_expression turns it into a result.
struct ParseFailure {
  SourceError error;
};

[[noreturn]] void fail(std::size_t offset, std::string message) {
  throw ParseFailure{SourceError{offset, std::move(message)}};
}

bool is_identifier_start(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
}

bool is_identifier_char(char c) { return is_identifier_start(c) || (c >= '0' && c <= '9'); }

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool is_grammar_char(char c) {
  if (is_identifier_char(c) || is_space(c)) return true;
  switch (c) {
    case '.': case '+': case '-': case '*': case '/': case '^': case '(': case ')': case ',':
      return true;
    default:
      return false;
  }
}

// The character at `offset` for a message; a whole UTF-8 sequence if it starts one.
std::string character_at(const std::string& text, std::size_t offset) {
  std::size_t end = offset + 1;
  if (static_cast<unsigned char>(text[offset]) >= 0xC0) {
    while (end < text.size() && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) ++end;
  }
  return text.substr(offset, end - offset);
}

// True if the expression contains a non-real number, e.g. log(-1) = I*Pi.
bool contains_imaginary(const GiNaC::ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) return !GiNaC::ex_to<GiNaC::numeric>(e).is_real();
  for (std::size_t i = 0; i < e.nops(); ++i) {
    if (contains_imaginary(e.op(i))) return true;
  }
  return false;
}

}  // namespace

bool exceeds_double_range(const GiNaC::ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
    static const GiNaC::numeric kLargest(std::numeric_limits<double>::max());
    // 2^-1022, the smallest normal double, built exactly (cln throws "floating point underflow"
    // when given a denormal double). Smaller magnitudes are out of range: cln rounds them to 0
    // (exact_to_double), the number scanner rejects such literals, and emitted code computing
    // with denormals would be slow and meaningless.
    static const GiNaC::numeric kSmallest = GiNaC::numeric(1) / GiNaC::numeric(2).power(1022);
    if (!n.is_real()) return exceeds_double_range(n.real()) || exceeds_double_range(n.imag());
    return GiNaC::abs(n) > kLargest || (!n.is_zero() && GiNaC::abs(n) < kSmallest);
  }
  for (std::size_t i = 0; i < e.nops(); ++i) {
    if (exceeds_double_range(e.op(i))) return true;
  }
  return false;
}

namespace {

// The value of a constant expression as a double, if it is one (after substituting the
// named constants); evalf is safe here because every part of e was already checked to stay in
// the double range (Parser::evaluate).
std::optional<double> constant_value(const GiNaC::ex& e, const GiNaC::exmap& constant_values) {
  const GiNaC::ex value = e.subs(constant_values).evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(value)) return std::nullopt;
  const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(value);
  if (!n.is_real()) return std::nullopt;
  return n.to_double();
}

// log10 of |base|^exponent for constants, and whether that power leaves the double range (or its
// exponent exceeds 1e6, beyond which GiNaC's exact arithmetic takes too long even for a small base).
double constant_power_log10(double base, double exponent) { return exponent * std::log10(std::fabs(base)); }
bool constant_power_out_of_range(double log10_magnitude, double exponent) {
  return !(log10_magnitude <= 308 && log10_magnitude >= -324) || std::fabs(exponent) > 1e6;
}

// How deeply powers with a non-constant exponent nest in `e` (0: none).
int variable_exponent_nesting(const GiNaC::ex& e, const GiNaC::exmap& constant_values) {
  int deepest = 0;
  for (std::size_t i = 0; i < e.nops(); ++i) deepest = std::max(deepest, variable_exponent_nesting(e.op(i), constant_values));
  if (GiNaC::is_a<GiNaC::power>(e) && !constant_value(e.op(1), constant_values)) ++deepest;
  return deepest;
}

// An upper bound of the degree `e` has as a polynomial once expanded: sums take their largest
// term's, products add, integer powers multiply; anything else that depends on a variable (a
// function, a power with another exponent) counts as one new variable.
double expanded_degree(const GiNaC::ex& e, const GiNaC::exmap& constant_values) {
  if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e)) return 0;
  if (GiNaC::is_a<GiNaC::symbol>(e)) return constant_values.count(e) ? 0 : 1;
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    const bool sum = GiNaC::is_a<GiNaC::add>(e);
    double degree = 0;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const double d = expanded_degree(e.op(i), constant_values);
      degree = sum ? std::max(degree, d) : degree + d;
    }
    return degree;
  }
  if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
      GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer()) {
    return expanded_degree(e.op(0), constant_values) * std::fabs(GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_double());
  }
  return constant_value(e, constant_values) ? 0 : 1;
}

class Parser {
 public:
  Parser(const std::string& text, const SymbolTable& table) : text_(text), table_(table) {}

  GiNaC::ex parse_all() {
    skip_space();
    if (at_end()) fail(0, "empty expression");
    GiNaC::ex result = parse_sum();
    skip_space();
    if (!at_end()) {
      const char c = text_[pos_];
      if (!is_grammar_char(c)) fail(pos_, "unexpected character '" + character_at(text_, pos_) + "'");
      if (c == ')') fail(pos_, "unmatched ')'");
      fail(pos_, std::string("trailing input after expression: '") + c +
                     "' cannot follow here (missing operator?)");
    }
    return result;
  }

 private:
  GiNaC::ex parse_sum() {
    GiNaC::ex result = parse_product();
    while (true) {
      skip_space();
      if (at_end() || (peek() != '+' && peek() != '-')) return result;
      const std::size_t op_offset = pos_;
      const char op = text_[pos_++];
      const GiNaC::ex rhs = parse_product();
      result = evaluate(op_offset, std::string("'") + op + "'", RealCheck::kNotNeeded,
                        [&] { return op == '+' ? result + rhs : result - rhs; });
    }
  }

  GiNaC::ex parse_product() {
    GiNaC::ex result = parse_unary();
    while (true) {
      skip_space();
      if (at_end() || (peek() != '*' && peek() != '/')) return result;
      const std::size_t op_offset = pos_;
      const char op = text_[pos_++];
      if (op == '*' && !at_end() && peek() == '*') fail(op_offset, "'**' is not an operator; use '^' for powers");
      const GiNaC::ex rhs = parse_unary();
      result = evaluate(op_offset, std::string("'") + op + "'", RealCheck::kNotNeeded,
                        [&] { return op == '*' ? result * rhs : result / rhs; });
    }
  }

  GiNaC::ex parse_unary() {
    skip_space();
    if (!at_end() && (peek() == '-' || peek() == '+')) {
      const char op = text_[pos_++];
      const NestingGuard guard(*this, pos_ - 1);
      const GiNaC::ex operand = parse_unary();
      return op == '-' ? -operand : operand;
    }
    return parse_power();
  }

  GiNaC::ex parse_power() {
    skip_space();
    const std::size_t base_offset = pos_;
    const GiNaC::ex base = parse_primary();
    const std::size_t base_end = pos_;
    skip_space();
    if (at_end() || peek() != '^') return base;
    const std::size_t op_offset = pos_++;
    const NestingGuard guard(*this, op_offset);
    skip_space();
    const std::size_t exponent_offset = pos_;
    const GiNaC::ex exponent = parse_unary();  // recursion makes '^' right-associative
    if (check_power(base, exponent, op_offset, "'^'")) return GiNaC::ex(0);
    check_derivative(op_offset, "pow", {base, exponent},
                     {text_.substr(base_offset, base_end - base_offset), text_.substr(exponent_offset, pos_ - exponent_offset)});
    return evaluate(op_offset, "'^'", RealCheck::kNeeded, [&] { return GiNaC::pow(base, exponent); });
  }

  GiNaC::ex parse_primary() {
    skip_space();
    if (at_end()) fail(pos_, "expected a number, symbol, function call or '(' but found end of input");
    const char c = peek();
    if (starts_number(text_, pos_)) return parse_number();
    if (is_identifier_start(c)) return parse_identifier();
    if (c == '(') {
      const std::size_t open_offset = pos_++;
      const NestingGuard guard(*this, open_offset);
      const GiNaC::ex inner = parse_sum();
      expect_close(open_offset);
      return inner;
    }
    if (!is_grammar_char(c)) fail(pos_, "unexpected character '" + character_at(text_, pos_) + "'");
    fail(pos_, std::string("expected a number, symbol, function call or '(' but found '") + c + "'");
  }

  GiNaC::ex parse_number() {
    ScannedNumber number = scan_number(text_, pos_);
    if (number.error) throw ParseFailure{*number.error};
    pos_ = number.end;
    return number.value;
  }

  GiNaC::ex parse_identifier() {
    const std::size_t start = pos_;
    while (!at_end() && is_identifier_char(peek())) ++pos_;
    const std::string name = text_.substr(start, pos_ - start);
    skip_space();
    if (!at_end() && peek() == '(') return parse_call(name, start);

    const auto found = table_.symbols.find(name);
    if (found != table_.symbols.end()) return found->second;
    if (name == "pi") return GiNaC::Pi;
    if (find_function(name) != nullptr) {
      fail(start, "function '" + name + "' needs an argument list, e.g. '" + name + "(x)'");
    }
    fail(start, "unknown symbol '" + name + "' (" + known_symbols() + ")");
  }

  GiNaC::ex parse_call(const std::string& name, std::size_t name_offset) {
    const FunctionSpec* spec = find_function(name);
    if (spec == nullptr) {
      if (const char* reason = rejected_function_reason(name)) {
        fail(name_offset, "function '" + name + "' is not supported: " + reason);
      }
      if (table_.symbols.count(name) != 0) {
        fail(name_offset, "'" + name + "' is a symbol, not a function (missing operator?)");
      }
      fail(name_offset, "unknown function '" + name + "' (known: " + supported_function_names() + ")");
    }
    const std::size_t open_offset = pos_++;  // the '('
    const NestingGuard guard(*this, open_offset);
    std::vector<GiNaC::ex> arguments;
    std::vector<std::string> arguments_text;
    skip_space();
    if (!at_end() && peek() == ')') {
      ++pos_;
    } else {
      while (true) {
        skip_space();
        const std::size_t argument_offset = pos_;
        arguments.push_back(parse_sum());
        arguments_text.push_back(text_.substr(argument_offset, pos_ - argument_offset));
        skip_space();
        if (!at_end() && peek() == ',') {
          ++pos_;
          continue;
        }
        if (!at_end() && peek() == ')') {
          ++pos_;
          break;
        }
        fail(pos_, "expected ',' or ')' in the arguments of '" + name + "' opened " +
                       distance_back(open_offset) + found_suffix());
      }
    }
    if (arguments.size() != spec->arity) {
      fail(name_offset, "function '" + name + "' takes " + std::to_string(spec->arity) +
                            (spec->arity == 1 ? " argument" : " arguments") + ", got " +
                            std::to_string(arguments.size()));
    }
    if (name == "pow" && check_power(arguments[0], arguments[1], name_offset, "'pow(...)'")) return GiNaC::ex(0);
    check_derivative(name_offset, name, arguments, arguments_text);
    return evaluate(name_offset, "'" + name + "(...)'", RealCheck::kNeeded, [&] { return spec->build(arguments); });
  }

  void check_derivative(std::size_t offset, const std::string& function, const std::vector<GiNaC::ex>& arguments,
                        const std::vector<std::string>& arguments_text) {
    if (!table_.require_derivatives) return;
    std::vector<std::string> trimmed = arguments_text;
    for (auto& t : trimmed) t = t.substr(0, t.find_last_not_of(" \t\r\n") + 1);
    if (const auto gap = derivative_gap(function, arguments, trimmed, table_.constant_values)) fail(offset, *gap);
  }

  void expect_close(std::size_t open_offset) {
    skip_space();
    if (!at_end() && peek() == ')') {
      ++pos_;
      return;
    }
    fail(pos_, "expected ')' to close the '(' " + distance_back(open_offset) + found_suffix());
  }

  // Where an earlier position is, relative to the error's own one: the
  // caller reports file:line:column for the error, and nobody counts offsets.
  std::string distance_back(std::size_t earlier) const {
    const std::size_t distance = pos_ - earlier;
    return std::to_string(distance) + (distance == 1 ? " character" : " characters") + " earlier";
  }

  // GiNaC raises exact numbers to exact powers exactly, so 2^1e308 or 9^9^9 would never end:
  // the size of a constant power is checked from doubles before GiNaC sees it. A power of an
  // expression of the variables is bounded too, since the discretisation expands it.
  // Returns true if the power is 0 (a zero base to a positive constant power), which the caller
  // returns as the number 0: GiNaC would keep e.g. 0^K and fail (0/0) differentiating it.
  bool check_power(const GiNaC::ex& base, const GiNaC::ex& exponent, std::size_t offset, const std::string& what) {
    const std::optional<double> b = constant_value(base, table_.constant_values);
    const std::optional<double> e = constant_value(exponent, table_.constant_values);
    if (b && *b == 0 && !(e && *e > 0)) {
      fail(offset, what + " raises 0 to a power that is not a positive constant: undefined for exponents <= 0");
    }
    if (b && *b < 0 && !(e && std::nearbyint(*e) == *e)) {
      fail(offset, what + " raises a negative constant to a power that is not a constant integer: not a real number");
    }
    if (!e) {
      // GiNaC expands a^(x + c) into a^x * a^c, raising the constant c exactly: bound a^c as a
      // constant power (2.5e29^(x - 1.5e29) would never end). The constant terms are read off the
      // sum as GiNaC holds it (it distributes numeric factors itself); expanding the exponent here
      // would itself never end on e.g. 2^(((x+v+u+1)^32)^32).
      // The same holds for the constant term an expansion of the exponent would give: GiNaC
      // expands 2^((u + 11^30)^2) into 2^(u^2) * 2^(2*11^30*u) * 2^(11^60) when abs() asks for
      // the real part; that term is the exponent's value with every variable at 0.
      if (b && std::fabs(*b) != 1 && *b != 0) {
        double constant_term = 0;
        if (GiNaC::is_a<GiNaC::add>(exponent)) {
          for (std::size_t i = 0; i < exponent.nops(); ++i) {
            if (const std::optional<double> c = constant_value(exponent.op(i), table_.constant_values)) constant_term += *c;
          }
        }
        const std::optional<double> at_zero = value_with_variables_at_zero(exponent);
        const double largest = at_zero && std::fabs(*at_zero) > std::fabs(constant_term) ? *at_zero : constant_term;
        if (constant_power_out_of_range(constant_power_log10(*b, largest), largest)) {
          fail(offset, what + ": the constant part of the exponent gives a factor outside the double range");
        }
      }
      const int nesting = 1 + std::max(variable_exponent_nesting(base, table_.constant_values),
                                       variable_exponent_nesting(exponent, table_.constant_values));
      if (nesting > kMaxVariableExponentNesting) {
        fail(offset, what + ": powers with a variable exponent nest " + std::to_string(nesting) + " deep here (limit " +
                         std::to_string(kMaxVariableExponentNesting) + "; their derivatives would not end in reasonable time)");
      }
      return false;
    }
    if (!std::isfinite(*e)) fail(offset, what + ": the exponent is outside the double range");
    if (!b) {
      if (std::fabs(*e) > kMaxVariablePowerExponent) {
        std::ostringstream shown;
        shown << exponent;
        fail(offset, what + ": exponent " + shown.str() + " is too large for a power of a variable expression (limit " +
                         std::to_string(kMaxVariablePowerExponent) + "; its expansion would not end in reasonable time)");
      }
      check_expanded_degree(offset, what, base, *e);
      return false;
    }
    if (*b == 0 || std::fabs(*b) == 1) {
      if (std::fabs(*e) > 1e6) fail(offset, what + ": the exponent is too large (limit 1e6)");
      return *b == 0;
    }
    const double log10_magnitude = constant_power_log10(*b, *e);
    if (constant_power_out_of_range(log10_magnitude, *e)) {
      fail(offset, what + " gives a value outside the double range (about 1e" +
                       std::to_string(static_cast<long long>(std::max(-1e18, std::min(log10_magnitude, 1e18)))) + ")");
    }
    return false;
  }

  // e with every variable set to 0 and the named constants to their values, in doubles (none if
  // that is undefined, e.g. 0^-1 or log(u), or not a real number; +-inf if it overflows).
  std::optional<double> value_with_variables_at_zero(const GiNaC::ex& e) const {
    GiNaC::exmap values = table_.constant_values;
    for (const auto& [name, symbol] : table_.symbols) {
      if (!values.count(symbol)) values[symbol] = 0;
    }
    return evaluate_in_doubles(e, values);
  }

  // GiNaC evaluates eagerly and throws on e.g. 1/0, log(0), tan(pi/2); report
  // those at the operator or function name. Complex results (log(-1), (-1)^0.5)
  // are rejected too: the emitted solver works in real arithmetic. Only powers
  // and functions can turn real operands complex, so only they are checked.
  enum class RealCheck { kNeeded, kNotNeeded };
  template <typename Build>
  GiNaC::ex evaluate(std::size_t offset, const std::string& what, RealCheck check, Build build) {
    GiNaC::ex result;
    try {
      result = build();
    } catch (const std::exception& e) {
      fail(offset, "cannot evaluate " + what + ": " + e.what());
    }
    if (check == RealCheck::kNeeded && contains_imaginary(result)) fail(offset, what + " gives a complex value here");
    // Before any evalf below: GiNaC's floats have no exponent limit, so evaluating
    // exp(-exp(2^47)) would first build exp(2^47) and then need an integer of terabytes.
    if (has_part_beyond_double_range(result, table_.constant_values)) {
      fail(offset, what + " gives a value outside the double range");
    }
    check_combined_exponent(offset, what, result);
    if (!table_.constant_values.empty() || exceeds_double_range(result)) {
      // The constants' values can make a divisor exactly 0 (v / (K*u - 3*u) with K = 3): GiNaC
      // throws while substituting them.
      GiNaC::ex with_constants, numeric;
      try {
        with_constants = result.subs(table_.constant_values);
        if (check == RealCheck::kNeeded) numeric = with_constants.evalf();
      } catch (const std::exception& e) {
        fail(offset, what + " is undefined with the constants' values: " + e.what());
      }
      if (exceeds_double_range(with_constants)) fail(offset, what + " gives a value outside the double range");
      if (check == RealCheck::kNeeded && contains_imaginary(numeric)) {
        fail(offset, what + " gives a complex value here with the constants' values");
      }
    }
    return result;
  }

  // A power of a variable expression with an integer exponent expands into a polynomial of
  // degree deg(base) * |exponent|, bounded by kMaxExpandedDegree.
  void check_expanded_degree(std::size_t offset, const std::string& what, const GiNaC::ex& base, double exponent) const {
    if (std::nearbyint(exponent) != exponent) return;
    const double degree = expanded_degree(base, table_.constant_values) * std::fabs(exponent);
    if (degree <= kMaxExpandedDegree) return;
    fail(offset, what + ": the power is a polynomial of degree " + std::to_string(static_cast<long long>(std::min(degree, 1e18))) +
                     " once expanded (limit " + std::to_string(kMaxExpandedDegree) +
                     "; its expansion would not end in reasonable time)");
  }

  // GiNaC merges powers of one base as it builds them, ((x + u)^32)^32 into (x + u)^1024 and
  // (x + u)^32 * (x + u)^32 into (x + u)^64, past the bounds check_power put on each: the merged
  // power is bounded the same way, its exponent and its expanded degree (abs() expanding
  // (x + 6*u + 1)^32768 never ended). Only the top level can merge, and every level passes through
  // here once.
  void check_combined_exponent(std::size_t offset, const std::string& what, const GiNaC::ex& result) const {
    auto check = [&](const GiNaC::ex& factor) {
      if (!GiNaC::is_a<GiNaC::power>(factor) || !GiNaC::is_a<GiNaC::numeric>(factor.op(1))) return;
      if (constant_value(factor.op(0), table_.constant_values)) return;
      const GiNaC::numeric& exponent = GiNaC::ex_to<GiNaC::numeric>(factor.op(1));
      if (!exponent.is_real()) return;
      if (GiNaC::abs(exponent) > kMaxVariablePowerExponent) {
        std::ostringstream shown;
        shown << exponent;
        fail(offset, what + " merges powers of one variable expression into exponent " + shown.str() +
                         ", too large for a power of a variable expression (limit " +
                         std::to_string(kMaxVariablePowerExponent) + "; its expansion would not end in reasonable time)");
      }
      check_expanded_degree(offset, what, factor.op(0), exponent.to_double());
    };
    if (GiNaC::is_a<GiNaC::mul>(result)) {
      for (std::size_t i = 0; i < result.nops(); ++i) check(result.op(i));
    } else {
      check(result);
    }
  }

  std::string known_symbols() const {
    if (table_.symbols.empty()) return "no symbols are declared";
    std::string names = "known: ";
    bool first = true;
    for (const auto& entry : table_.symbols) {
      if (!first) names += ", ";
      names += entry.first;
      first = false;
    }
    return names;
  }

  std::string found_suffix() const {
    if (at_end()) return ", found end of input";
    return ", found '" + character_at(text_, pos_) + "'";
  }

  class NestingGuard {
   public:
    NestingGuard(Parser& parser, std::size_t offset) : parser_(parser) {
      if (++parser_.depth_ > kMaxNesting) {
        fail(offset, "expression nested too deeply (limit " + std::to_string(kMaxNesting) + ")");
      }
    }
    ~NestingGuard() { --parser_.depth_; }
    NestingGuard(const NestingGuard&) = delete;
    NestingGuard& operator=(const NestingGuard&) = delete;

   private:
    Parser& parser_;
  };

  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return text_[pos_]; }
  void skip_space() {
    while (!at_end() && is_space(peek())) ++pos_;
  }

  const std::string& text_;
  const SymbolTable& table_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

ParseResult parse_expression(const std::string& text, const SymbolTable& table) {
  ParseResult result;
  try {
    result.expression = Parser(text, table).parse_all();
  } catch (const ParseFailure& failure) {
    result.error = failure.error;
  } catch (const std::exception& e) {
    result.error = SourceError{0, std::string("internal error while parsing: ") + e.what()};
  } catch (...) {
    result.error = SourceError{0, "internal error while parsing"};
  }
  return result;
}

}  // namespace mpcgen::symbolic
