#include "cse_printer.h"

#include "cpp_literal.h"
#include "deterministic_order.h"
#include "exact_to_double.h"

#include <array>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace mpcgen::symbolic {
namespace {

// Binding strength of a printed C++ expression, to parenthesise minimally.
enum Precedence : int {
  kSum = 1,      // a + b
  kNegated = 2,  // -a*b (unary minus applied to a product)
  kProduct = 3,  // a*b, a/b
  kAtom = 4,     // names, calls, z[0], non-negative literals
};

struct Printed {
  std::string text;
  int precedence;
};

// Integer powers up to this magnitude print as repeated products.
constexpr long kMaxProductPower = 4;

// GiNaC functions that have a <cmath> counterpart of the same name.
constexpr std::array<const char*, 12> kCmathFunctions = {
    "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp", "log",
};

std::string parenthesized(const Printed& printed, int minimum) {
  return printed.precedence >= minimum ? printed.text : "(" + printed.text + ")";
}

std::string join(const std::vector<std::string>& parts, const std::string& separator) {
  std::string text;
  for (std::size_t i = 0; i < parts.size(); ++i) text += (i == 0 ? "" : separator) + parts[i];
  return text;
}

std::string describe(const GiNaC::ex& e) {
  std::ostringstream out;
  out << e;
  return out.str();
}

// Symbols, numbers and `c*symbol` are cheaper to repeat than to name.
bool is_trivial(const GiNaC::ex& e) {
  if (GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::numeric>(e) ||
      GiNaC::is_a<GiNaC::constant>(e)) {
    return true;
  }
  if (GiNaC::is_a<GiNaC::mul>(e) && e.nops() == 2) {
    return (GiNaC::is_a<GiNaC::symbol>(e.op(0)) && GiNaC::is_a<GiNaC::numeric>(e.op(1))) ||
           (GiNaC::is_a<GiNaC::numeric>(e.op(0)) && GiNaC::is_a<GiNaC::symbol>(e.op(1)));
  }
  return false;
}

// The exponent if it prints as a product (|n| <= kMaxProductPower), else 0.
long small_integer(const GiNaC::numeric& exponent) {
  if (!exponent.is_integer() || GiNaC::abs(exponent) > kMaxProductPower) return 0;
  return exponent.to_long();
}

// An integer power printed as a product or a quotient of products repeats its base.
bool repeats_base(const GiNaC::ex& e) {
  if (!GiNaC::is_a<GiNaC::power>(e) || !GiNaC::is_a<GiNaC::numeric>(e.op(1))) return false;
  const long n = small_integer(GiNaC::ex_to<GiNaC::numeric>(e.op(1)));
  return n >= 2 || n <= -2;
}

// The numeric coefficient of a product (1 if none).
GiNaC::numeric coefficient_of(const GiNaC::ex& product) {
  for (std::size_t i = 0; i < product.nops(); ++i) {
    if (GiNaC::is_a<GiNaC::numeric>(product.op(i))) return GiNaC::ex_to<GiNaC::numeric>(product.op(i));
  }
  return 1;
}

class CsePrinter {
 public:
  CsePrinter(const SymbolAccess& access, const CseOptions& options)
      : order_(access), options_(options) {}

  CseCode print(const std::vector<Assignment>& assignments) {
    for (const Assignment& assignment : assignments) count(assignment.value);

    CseCode code;
    for (const GiNaC::ex& e : post_order_) {
      if (!is_hoisted(e)) continue;
      const std::string definition = print_node(e).text;  // before naming: defines e itself
      const std::string name = options_.temporary_prefix + std::to_string(code.temporary_count++);
      code.lines.push_back("const " + options_.scalar_type + " " + name + " = " + definition + ";");
      names_.emplace(e, name);
    }
    for (const Assignment& assignment : assignments) {
      code.lines.push_back(assignment.lvalue + " = " + print_expression(assignment.value).text + ";");
    }
    return code;
  }

 private:
  // Counts occurrences; a repeated subtree is not walked again, so its own
  // parts are not counted as repeated merely because their parent is.
  void count(const GiNaC::ex& e) {
    if (is_trivial(e)) {
      order_.key(e);  // validates symbols and types early
      return;
    }
    const auto [entry, first_use] = uses_.emplace(e, 0);
    ++entry->second;
    if (!first_use) return;
    if (repeats_base(e) && !is_trivial(e.op(0))) repeated_bases_.insert(e.op(0));
    for (const GiNaC::ex& child : order_.children(e)) count(child);
    post_order_.push_back(e);
  }

  bool is_hoisted(const GiNaC::ex& e) const {
    const auto found = uses_.find(e);
    if (found == uses_.end()) return false;
    return found->second >= 2 || GiNaC::is_a<GiNaC::function>(e) || repeated_bases_.count(e) != 0;
  }

  // A temporary's name once it is defined, the expression itself otherwise.
  Printed print_expression(const GiNaC::ex& e) {
    const auto named = names_.find(e);
    if (named != names_.end()) return {named->second, kAtom};
    return print_node(e);
  }

  Printed print_node(const GiNaC::ex& e) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) return {order_.access(e), kAtom};
    if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e)) return print_constant(e);
    if (GiNaC::is_a<GiNaC::add>(e)) return print_sum(e);
    if (GiNaC::is_a<GiNaC::mul>(e)) return print_product(e, false);
    if (GiNaC::is_a<GiNaC::power>(e)) {
      const GiNaC::ex exponent = e.op(1);
      if (GiNaC::is_a<GiNaC::numeric>(exponent)) {
        return print_power(e.op(0), GiNaC::ex_to<GiNaC::numeric>(exponent));
      }
      return {"std::pow(" + print_expression(e.op(0)).text + ", " + print_expression(exponent).text + ")",
              kAtom};
    }
    if (GiNaC::is_a<GiNaC::function>(e)) return print_function(e);
    order_.key(e);  // throws the descriptive "cannot generate code" error
    throw std::invalid_argument("cannot generate code for " + describe(e));
  }

  Printed print_constant(const GiNaC::ex& e) {
    const std::optional<double> value = exact_to_double(e);
    if (!value) throw std::invalid_argument("constant " + describe(e) + " is not a finite real double");
    return print_literal(*value);
  }

  Printed print_literal(double value) {
    const std::string text = cpp_floating_literal(value, options_.literal_suffix);
    return {text, text[0] == '-' ? kNegated : kAtom};
  }

  // Terms with a negative coefficient print as subtraction: a - 2.0*b.
  Printed print_sum(const GiNaC::ex& e) {
    std::string text;
    bool first = true;
    for (const GiNaC::ex& term : order_.children(e)) {
      bool negative = false;
      Printed printed;
      if (names_.count(term) != 0) {
        printed = print_expression(term);
      } else if (GiNaC::is_a<GiNaC::numeric>(term) && GiNaC::ex_to<GiNaC::numeric>(term).is_negative()) {
        negative = true;
        printed = print_constant(-term);
      } else if (GiNaC::is_a<GiNaC::mul>(term) && coefficient_of(term).is_negative()) {
        negative = true;
        printed = print_product(term, true);
      } else {
        printed = print_expression(term);
      }
      if (first) {
        text = negative ? "-" + parenthesized(printed, kProduct) : printed.text;
      } else {
        text += negative ? " - " + parenthesized(printed, kProduct) : " + " + parenthesized(printed, kNegated);
      }
      first = false;
    }
    return {text, kSum};
  }

  // Factors with negative exponents go to the denominator: 2.0*a/(b*b).
  // `negate` prints -e instead (used by print_sum for subtraction).
  Printed print_product(const GiNaC::ex& e, bool negate) {
    GiNaC::numeric coefficient = 1;
    GiNaC::ex constants = 1;  // pi etc., folded into the coefficient so it is rounded once
    std::vector<Printed> numerator;
    std::vector<Printed> denominator;
    for (const GiNaC::ex& factor : order_.children(e)) {
      if (GiNaC::is_a<GiNaC::numeric>(factor)) {
        coefficient = GiNaC::ex_to<GiNaC::numeric>(factor);
      } else if (GiNaC::is_a<GiNaC::constant>(factor)) {
        constants *= factor;
      } else if (names_.count(factor) == 0 && GiNaC::is_a<GiNaC::power>(factor) &&
                 GiNaC::is_a<GiNaC::numeric>(factor.op(1)) &&
                 GiNaC::ex_to<GiNaC::numeric>(factor.op(1)).is_negative()) {
        denominator.push_back(print_power(factor.op(0), -GiNaC::ex_to<GiNaC::numeric>(factor.op(1))));
      } else {
        numerator.push_back(print_expression(factor));
      }
    }
    if (negate) coefficient = -coefficient;
    const bool negative = coefficient.is_negative();  // GiNaC's constants are all positive
    const GiNaC::ex magnitude = GiNaC::abs(coefficient) * constants;
    if (!magnitude.is_equal(1)) numerator.insert(numerator.begin(), print_constant(magnitude));
    if (numerator.empty()) numerator.push_back(print_literal(1.0));

    Printed result;
    if (numerator.size() == 1 && denominator.empty()) {
      result = numerator.front();
    } else {
      std::vector<std::string> parts;
      for (const Printed& part : numerator) parts.push_back(parenthesized(part, kProduct));
      result = {join(parts, "*"), kProduct};
      if (denominator.size() == 1) {
        result.text += "/" + parenthesized(denominator.front(), kAtom);
      } else if (!denominator.empty()) {
        parts.clear();
        for (const Printed& part : denominator) parts.push_back(parenthesized(part, kProduct));
        result.text += "/(" + join(parts, "*") + ")";
      }
    }
    if (negative) return {"-" + parenthesized(result, kProduct), kNegated};
    return result;
  }

  Printed print_power(const GiNaC::ex& base, const GiNaC::numeric& exponent) {
    const Printed printed_base = print_expression(base);
    const long n = small_integer(exponent);
    if (n == 1) return printed_base;
    if (n != 0) {
      const long magnitude = n < 0 ? -n : n;
      const std::vector<std::string> copies(static_cast<std::size_t>(magnitude),
                                            parenthesized(printed_base, kAtom));
      const Printed product{join(copies, "*"), magnitude == 1 ? kAtom : kProduct};
      if (n > 0) return product;
      return {print_literal(1.0).text + "/" + parenthesized(product, kAtom), kProduct};
    }
    if (exponent == GiNaC::numeric(1, 2)) return {"std::sqrt(" + printed_base.text + ")", kAtom};
    if (exponent == GiNaC::numeric(-1, 2)) {
      return {print_literal(1.0).text + "/std::sqrt(" + printed_base.text + ")", kProduct};
    }
    return {"std::pow(" + printed_base.text + ", " + print_constant(exponent).text + ")", kAtom};
  }

  Printed print_function(const GiNaC::ex& e) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    bool known = name == "abs";
    for (const char* cmath_name : kCmathFunctions) known = known || name == cmath_name;
    if (!known) {
      throw std::invalid_argument("function '" + name + "' in " + describe(e) +
                                  " has no C++ counterpart (conjugate/csgn come from complex "
                                  "symbols: use GiNaC::realsymbol)");
    }
    std::vector<std::string> arguments;
    for (const GiNaC::ex& argument : order_.children(e)) arguments.push_back(print_expression(argument).text);
    return {"std::" + name + "(" + join(arguments, ", ") + ")", kAtom};
  }

  DeterministicOrder order_;
  const CseOptions& options_;
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> uses_;
  std::set<GiNaC::ex, GiNaC::ex_is_less> repeated_bases_;
  std::vector<GiNaC::ex> post_order_;
  std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> names_;
};

}  // namespace

CseCode print_with_cse(const std::vector<Assignment>& assignments, const SymbolAccess& access,
                       const CseOptions& options) {
  return CsePrinter(access, options).print(assignments);
}

}  // namespace mpcgen::symbolic
