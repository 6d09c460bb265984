#include "double_evaluation.h"

#include <cmath>
#include <string>

namespace mpcgen::symbolic {
namespace {

std::optional<double> function_value(const std::string& name, double a, double b) {
  if (name == "sin") return std::sin(a);
  if (name == "cos") return std::cos(a);
  if (name == "tan") return std::tan(a);
  if (name == "asin") return std::asin(a);
  if (name == "acos") return std::acos(a);
  if (name == "atan") return std::atan(a);
  if (name == "atan2") return std::atan2(a, b);
  if (name == "sinh") return std::sinh(a);
  if (name == "cosh") return std::cosh(a);
  if (name == "tanh") return std::tanh(a);
  if (name == "exp") return std::exp(a);
  if (name == "log") return a == 0 ? std::nullopt : std::optional<double>(std::log(a));  // a pole, not an overflow
  if (name == "sqrt") return std::sqrt(a);
  if (name == "abs") return std::fabs(a);
  return std::nullopt;
}

std::optional<double> evaluate(const GiNaC::ex& e, const GiNaC::exmap& symbol_values) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
    if (!n.is_real()) return std::nullopt;
    return n.to_double();
  }
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    const auto found = symbol_values.find(e);
    if (found == symbol_values.end()) return std::nullopt;
    return evaluate(found->second, symbol_values);
  }
  if (GiNaC::is_a<GiNaC::constant>(e)) return evaluate(e.evalf(), symbol_values);  // pi
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    const bool sum = GiNaC::is_a<GiNaC::add>(e);
    double result = sum ? 0.0 : 1.0;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const std::optional<double> term = evaluate(e.op(i), symbol_values);
      if (!term) return std::nullopt;
      result = sum ? result + *term : result * *term;
    }
    return result;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const std::optional<double> base = evaluate(e.op(0), symbol_values);
    const std::optional<double> exponent = evaluate(e.op(1), symbol_values);
    if (!base || !exponent || (*base == 0 && *exponent < 0)) return std::nullopt;  // 1/0 is a pole, not an overflow
    return std::pow(*base, *exponent);
  }
  if (GiNaC::is_a<GiNaC::function>(e) && (e.nops() == 1 || e.nops() == 2)) {
    const std::optional<double> a = evaluate(e.op(0), symbol_values);
    const std::optional<double> b = e.nops() == 2 ? evaluate(e.op(1), symbol_values) : std::optional<double>(0.0);
    if (!a || !b) return std::nullopt;
    return function_value(GiNaC::ex_to<GiNaC::function>(e).get_name(), *a, *b);
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> evaluate_in_doubles(const GiNaC::ex& e, const GiNaC::exmap& symbol_values) {
  const std::optional<double> value = evaluate(e, symbol_values);
  if (!value || std::isnan(*value)) return std::nullopt;
  return value;
}

}  // namespace mpcgen::symbolic
