#include "cse_printer.h"

#include "canonical_form.h"
#include "cpp_literal.h"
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

// The exponent if it prints as a product (|n| <= kMaxProductPower), else 0.
long small_integer(const GiNaC::numeric& exponent) {
  if (!exponent.is_integer() || GiNaC::abs(exponent) > kMaxProductPower) return 0;
  return exponent.to_long();
}

class CsePrinter {
 public:
  CsePrinter(const SymbolAccess& access, const CseOptions& options) : form_(access), options_(options) {}

  CseCode print(const std::vector<Assignment>& assignments) {
    std::vector<NodeId> values;
    for (const Assignment& assignment : assignments) values.push_back(form_.convert(assignment.value));
    for (const NodeId value : values) count(value);

    CseCode code;
    for (const NodeId id : post_order_) {
      if (!is_hoisted(id)) continue;
      const std::string definition = print_node(id).text;  // before naming: defines the node itself
      const std::string name = options_.temporary_prefix + std::to_string(code.temporary_count++);
      code.lines.push_back("const " + options_.scalar_type + " " + name + " = " + definition + ";");
      names_.emplace(id, name);
    }
    for (std::size_t i = 0; i < assignments.size(); ++i) {
      code.lines.push_back(assignments[i].lvalue + " = " + print_expression(values[i]).text + ";");
    }
    return code;
  }

 private:
  // Symbols and numbers are cheaper to repeat than to name.
  bool is_trivial(NodeId id) const {
    const NodeKind kind = form_.node(id).kind;
    return kind == NodeKind::kSymbol || kind == NodeKind::kNumber || kind == NodeKind::kConstant;
  }

  // An integer power printed as a product or a quotient of products repeats its base.
  bool repeats_base(const Node& n) const {
    if (n.kind != NodeKind::kPower || form_.node(n.operands[1]).kind != NodeKind::kNumber) return false;
    const long power = small_integer(numeric_of(form_.node(n.operands[1])));
    return power >= 2 || power <= -2;
  }

  // Counts occurrences; a repeated subtree is not walked again, so its own
  // parts are not counted as repeated merely because their parent is.
  // Numeric factors are not part of what is shared: 2*x*y and -x*y both use x*y,
  // a - b and b - a (stored as -1*(a - b)) both use a - b.
  void count(NodeId id) {
    const auto [coefficient, unit] = form_.split(id);
    if (unit != id) return count(unit);
    if (is_trivial(id)) return;
    const Node& n = form_.node(id);
    if (n.kind == NodeKind::kFunction) check_function(n);
    const auto [entry, first_use] = uses_.emplace(id, 0);
    ++entry->second;
    if (!first_use) return;
    if (repeats_base(n)) {
      const NodeId base = form_.split(n.operands[0]).second;
      if (!is_trivial(base)) repeated_bases_.insert(base);
    }
    if (n.kind == NodeKind::kSum) {
      for (const Term& term : n.terms) count(term.node);
    } else {
      for (const NodeId operand : n.operands) count(operand);
    }
    post_order_.push_back(id);
  }

  bool is_hoisted(NodeId id) const {
    const auto found = uses_.find(id);
    if (found == uses_.end()) return false;
    return found->second >= 2 || form_.node(id).kind == NodeKind::kFunction || repeated_bases_.count(id) != 0;
  }

  bool is_named(NodeId id) const { return names_.count(id) != 0; }

  // A temporary's name once it is defined, the expression itself otherwise.
  Printed print_expression(NodeId id) {
    const auto [coefficient, unit] = form_.split(id);
    if (unit != id) return print_scaled(coefficient, unit);
    const auto named = names_.find(id);
    if (named != names_.end()) return {named->second, kAtom};
    return print_node(id);
  }

  // coefficient*unit: -t0, 2.0*t0, 2.0*x*y, -a + b (for -1*(a - b)).
  Printed print_scaled(const GiNaC::numeric& coefficient, NodeId unit) {
    const Node& n = form_.node(unit);
    if (coefficient.is_equal(GiNaC::numeric(-1)) && n.kind == NodeKind::kSum && !is_named(unit)) {
      return print_sum(n, true);
    }
    return print_product(coefficient, factors_of(unit));
  }

  // The factors a term or scaled unit multiplies its coefficient with.
  std::vector<NodeId> factors_of(NodeId unit) const {
    const Node& n = form_.node(unit);
    if (is_named(unit) || n.kind != NodeKind::kProduct) return {unit};
    return n.operands;
  }

  Printed print_node(NodeId id) {
    const Node& n = form_.node(id);
    switch (n.kind) {
      case NodeKind::kSymbol: return {n.name, kAtom};
      case NodeKind::kNumber:
      case NodeKind::kConstant: return print_constant(n.value);
      case NodeKind::kSum: return print_sum(n, false);
      case NodeKind::kProduct: return print_product(n.coefficient, n.operands);
      case NodeKind::kPower: {
        const Node& exponent = form_.node(n.operands[1]);
        if (exponent.kind == NodeKind::kNumber) return print_power(n.operands[0], numeric_of(exponent));
        return {"std::pow(" + print_expression(n.operands[0]).text + ", " + print_expression(n.operands[1]).text +
                    ")",
                kAtom};
      }
      case NodeKind::kFunction: return print_function(n);
    }
    throw std::logic_error("unknown node kind");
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

  // Terms with a negative coefficient print as subtraction: a - 2.0*b; the
  // constant term comes last. `negate` prints -e instead.
  Printed print_sum(const Node& n, bool negate) {
    std::string text;
    bool first = true;
    auto append = [&](bool negative, const Printed& printed) {
      if (first) {
        text = negative ? "-" + parenthesized(printed, kProduct) : printed.text;
      } else {
        text += negative ? " - " + parenthesized(printed, kProduct) : " + " + parenthesized(printed, kNegated);
      }
      first = false;
    };
    for (const Term& term : n.terms) {
      const GiNaC::numeric coefficient = negate ? -term.coefficient : term.coefficient;
      const bool negative = coefficient.is_negative();
      append(negative, print_product(negative ? -coefficient : coefficient, factors_of(term.node)));
    }
    const GiNaC::numeric constant = negate ? -n.coefficient : n.coefficient;
    if (!constant.is_zero()) {
      const bool negative = constant.is_negative();
      append(negative, print_constant(negative ? -constant : constant));
    }
    return {text, kSum};
  }

  // coefficient*factors. Factors with negative exponents go to the
  // denominator: 2.0*a/(b*b); constants (pi) are folded into the coefficient
  // so that it is rounded once.
  Printed print_product(GiNaC::numeric coefficient, const std::vector<NodeId>& factors) {
    if (!coefficient.is_real()) {
      throw std::invalid_argument("constant " + describe(coefficient) + " is not a finite real double");
    }
    GiNaC::ex constants = 1;
    std::vector<Printed> numerator;
    std::vector<Printed> denominator;
    for (const NodeId factor : factors) {
      const Node& n = form_.node(factor);
      if (n.kind == NodeKind::kNumber) {
        coefficient = coefficient * numeric_of(n);
      } else if (n.kind == NodeKind::kConstant) {
        constants *= n.value;
      } else if (!is_named(factor) && n.kind == NodeKind::kPower &&
                 form_.node(n.operands[1]).kind == NodeKind::kNumber &&
                 numeric_of(form_.node(n.operands[1])).is_negative()) {
        denominator.push_back(print_power(n.operands[0], -numeric_of(form_.node(n.operands[1]))));
      } else {
        numerator.push_back(print_expression(factor));
      }
    }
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

  Printed print_power(NodeId base, const GiNaC::numeric& exponent) {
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

  static void check_function(const Node& n) {
    bool known = n.name == "abs";
    for (const char* cmath_name : kCmathFunctions) known = known || n.name == cmath_name;
    if (!known) {
      throw std::invalid_argument("function '" + n.name + "' in " + describe(n.value) +
                                  " has no C++ counterpart (conjugate/csgn come from complex "
                                  "symbols: use GiNaC::realsymbol)");
    }
  }

  Printed print_function(const Node& n) {
    std::vector<std::string> arguments;
    for (const NodeId argument : n.operands) arguments.push_back(print_expression(argument).text);
    return {"std::" + n.name + "(" + join(arguments, ", ") + ")", kAtom};
  }

  CanonicalForm form_;
  const CseOptions& options_;
  std::map<NodeId, int> uses_;
  std::set<NodeId> repeated_bases_;
  std::vector<NodeId> post_order_;
  std::map<NodeId, std::string> names_;
};

}  // namespace

CseCode print_with_cse(const std::vector<Assignment>& assignments, const SymbolAccess& access,
                       const CseOptions& options) {
  return CsePrinter(access, options).print(assignments);
}

}  // namespace mpcgen::symbolic
