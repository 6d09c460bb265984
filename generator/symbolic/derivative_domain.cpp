#include "derivative_domain.h"

namespace mpcgen::symbolic {

bool positive_by_form(const GiNaC::ex& e, bool strict) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(e);
    return n.is_real() && (strict ? n.is_positive() : !n.is_negative());
  }
  if (GiNaC::is_a<GiNaC::add>(e)) {  // all terms >= 0, one of them > 0 for strict
    bool any_positive = false;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      if (!positive_by_form(e.op(i), false)) return false;
      any_positive = any_positive || positive_by_form(e.op(i), true);
    }
    return !strict || any_positive;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    for (std::size_t i = 0; i < e.nops(); ++i) {
      if (!positive_by_form(e.op(i), strict)) return false;
    }
    return true;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const GiNaC::ex exponent = e.op(1);
    if (positive_by_form(e.op(0), true)) return true;
    const bool even = GiNaC::is_a<GiNaC::numeric>(exponent) && GiNaC::ex_to<GiNaC::numeric>(exponent).is_even();
    return !strict && even;
  }
  if (GiNaC::is_a<GiNaC::function>(e)) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    if (name == "exp" || name == "cosh") return true;
    if (name == "abs") return !strict || positive_by_form(e.op(0), true);
  }
  return false;
}

std::optional<std::string> derivative_gap(const std::string& function, const std::vector<GiNaC::ex>& arguments,
                                          const std::vector<std::string>& text, const GiNaC::exmap& constant_values) {
  auto value = [&](std::size_t i) { return arguments[i].subs(constant_values); };
  auto is_constant = [&](std::size_t i) { return GiNaC::is_a<GiNaC::numeric>(value(i).evalf()); };
  const std::string where = " the model is linearised at every reference, so a solve there would fail";
  if (function == "abs" && !is_constant(0) && !positive_by_form(value(0))) {
    return "abs has no derivative where its argument is 0;" + where +
           "; use a smooth form such as sqrt((" + text[0] + ")^2 + c) with a small constant c > 0";
  }
  if (function == "sqrt" && !is_constant(0) && !positive_by_form(value(0))) {
    return "sqrt has no derivative where its argument is 0;" + where + "; if '" + text[0] +
           "' stays positive, show it: e.g. sqrt(" + text[0] + " + c) with a small constant c > 0";
  }
  if (function == "pow" && !is_constant(0) && !positive_by_form(value(0))) {
    const GiNaC::ex exact = value(1);
    const GiNaC::ex exponent = exact.evalf();
    const bool numeric = GiNaC::is_a<GiNaC::numeric>(exponent);
    const bool whole = GiNaC::is_a<GiNaC::numeric>(exact) && GiNaC::ex_to<GiNaC::numeric>(exact).is_integer();
    const bool smooth = numeric && (whole || GiNaC::ex_to<GiNaC::numeric>(exponent) >= 1);
    if (!smooth) {
      return "a power with " + std::string(numeric ? "a fractional exponent below 1" : "a variable exponent") +
             " has no derivative where its base is 0;" + where + "; if '" + text[0] +
             "' stays positive, show it: e.g. (" + text[0] + " + c)^" + text[1] + " with a small constant c > 0";
    }
  }
  if (function == "atan2" && !(is_constant(0) && is_constant(1)) && !positive_by_form(value(0)) && !positive_by_form(value(1))) {
    return "atan2 has no derivative where both arguments are 0;" + where +
           "; write it so that one argument is positive by its form (e.g. atan(y/x) where x > 0 is known), or keep the origin out of the model";
  }
  return std::nullopt;
}

}  // namespace mpcgen::symbolic
