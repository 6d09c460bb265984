#include "double_evaluation.h"

#include "function_table.h"

#include <cmath>
#include <string>

namespace mpcgen::symbolic {
namespace {

// Every part is evaluated, even when a sibling has no value, so that `overflowed` (when given)
// learns of any part whose value leaves the double range.
std::optional<double> evaluate(const GiNaC::ex& e, const GiNaC::exmap& symbol_values, bool* overflowed);

std::optional<double> evaluate_node(const GiNaC::ex& e, const GiNaC::exmap& symbol_values, bool* overflowed) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
    if (!n.is_real()) return std::nullopt;
    return n.to_double();
  }
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    const auto found = symbol_values.find(e);
    if (found == symbol_values.end()) return std::nullopt;
    return evaluate(found->second, symbol_values, overflowed);
  }
  if (GiNaC::is_a<GiNaC::constant>(e)) return evaluate(e.evalf(), symbol_values, overflowed);  // pi
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    const bool sum = GiNaC::is_a<GiNaC::add>(e);
    std::optional<double> result = sum ? 0.0 : 1.0;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const std::optional<double> term = evaluate(e.op(i), symbol_values, overflowed);
      if (!term) result = std::nullopt;
      if (result) result = sum ? *result + *term : *result * *term;
    }
    return result;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const std::optional<double> base = evaluate(e.op(0), symbol_values, overflowed);
    const std::optional<double> exponent = evaluate(e.op(1), symbol_values, overflowed);
    if (!base || !exponent || (*base == 0 && *exponent < 0)) return std::nullopt;  // 1/0 is a pole, not an overflow
    return std::pow(*base, *exponent);
  }
  if (GiNaC::is_a<GiNaC::function>(e) && (e.nops() == 1 || e.nops() == 2)) {
    const std::optional<double> a = evaluate(e.op(0), symbol_values, overflowed);
    const std::optional<double> b = e.nops() == 2 ? evaluate(e.op(1), symbol_values, overflowed) : std::optional<double>(0.0);
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    const FunctionSpec* spec = find_function(name);
    if (!a || !b || !spec || spec->arity != e.nops()) return std::nullopt;
    if (name == "log" && *a == 0) return std::nullopt;  // a pole, not an overflow
    return spec->in_doubles(*a, *b);
  }
  for (std::size_t i = 0; i < e.nops(); ++i) (void)evaluate(e.op(i), symbol_values, overflowed);
  return std::nullopt;
}

std::optional<double> evaluate(const GiNaC::ex& e, const GiNaC::exmap& symbol_values, bool* overflowed) {
  const std::optional<double> value = evaluate_node(e, symbol_values, overflowed);
  if (overflowed != nullptr && value && std::isinf(*value)) *overflowed = true;
  return value;
}

}  // namespace

std::optional<double> evaluate_in_doubles(const GiNaC::ex& e, const GiNaC::exmap& symbol_values) {
  const std::optional<double> value = evaluate(e, symbol_values, nullptr);
  if (!value || std::isnan(*value)) return std::nullopt;
  return value;
}

bool has_part_beyond_double_range(const GiNaC::ex& e, const GiNaC::exmap& symbol_values) {
  bool overflowed = false;
  (void)evaluate(e, symbol_values, &overflowed);
  return overflowed;
}

}  // namespace mpcgen::symbolic
