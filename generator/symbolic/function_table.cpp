#include "function_table.h"

#include <array>
#include <cmath>

#include "real_abs.h"

namespace mpcgen::symbolic {
namespace {

using Args = std::vector<GiNaC::ex>;

const std::array<FunctionSpec, 15> kFunctions = {{
    {"sin", 1, [](const Args& a) -> GiNaC::ex { return GiNaC::sin(a[0]); },
     [](double a, double) { return std::sin(a); }},
    {"cos", 1, [](const Args& a) -> GiNaC::ex { return GiNaC::cos(a[0]); },
     [](double a, double) { return std::cos(a); }},
    {"tan", 1, [](const Args& a) -> GiNaC::ex { return GiNaC::tan(a[0]); },
     [](double a, double) { return std::tan(a); }},
    {"asin", 1, [](const Args& a) -> GiNaC::ex { return GiNaC::asin(a[0]); },
     [](double a, double) { return std::asin(a); }},
    {"acos", 1, [](const Args& a) -> GiNaC::ex { return GiNaC::acos(a[0]); },
     [](double a, double) { return std::acos(a); }},
    {"atan", 1, [](const Args& a) -> GiNaC::ex { return GiNaC::atan(a[0]); },
     [](double a, double) { return std::atan(a); }},
    {"atan2", 2, [](const Args& a) -> GiNaC::ex { return GiNaC::atan2(a[0], a[1]); },
     [](double a, double b) { return std::atan2(a, b); }},  // atan2(y, x)
    {"sinh", 1, [](const Args& a) -> GiNaC::ex { return GiNaC::sinh(a[0]); },
     [](double a, double) { return std::sinh(a); }},
    {"cosh", 1, [](const Args& a) -> GiNaC::ex { return GiNaC::cosh(a[0]); },
     [](double a, double) { return std::cosh(a); }},
    {"tanh", 1, [](const Args& a) -> GiNaC::ex { return GiNaC::tanh(a[0]); },
     [](double a, double) { return std::tanh(a); }},
    {"exp", 1, [](const Args& a) -> GiNaC::ex { return GiNaC::exp(a[0]); },
     [](double a, double) { return std::exp(a); }},
    {"log", 1, [](const Args& a) -> GiNaC::ex { return GiNaC::log(a[0]); },
     [](double a, double) { return std::log(a); }},
    {"sqrt", 1, [](const Args& a) -> GiNaC::ex { return GiNaC::sqrt(a[0]); },
     [](double a, double) { return std::sqrt(a); }},
    {"abs", 1, [](const Args& a) -> GiNaC::ex { return real_abs(a[0]); },
     [](double a, double) { return std::fabs(a); }},  // real_abs.h: not GiNaC::abs
    {"pow", 2, [](const Args& a) -> GiNaC::ex { return GiNaC::pow(a[0], a[1]); },
     [](double a, double b) { return std::pow(a, b); }},
}};

struct RejectedFunction {
  const char* name;
  const char* reason;
};

const std::array<RejectedFunction, 8> kRejected = {{
    {"min", "it is not differentiable; use a soft constraint or a smooth approximation"},
    {"max", "it is not differentiable; use a soft constraint or a smooth approximation"},
    {"sign", "it is not differentiable"},
    {"floor", "it is not differentiable"},
    {"ceil", "it is not differentiable"},
    {"round", "it is not differentiable"},
    {"mod", "it is not differentiable"},
    {"fmod", "it is not differentiable"},
}};

}  // namespace

const FunctionSpec* find_function(const std::string& name) {
  for (const FunctionSpec& spec : kFunctions) {
    if (name == spec.name) return &spec;
  }
  return nullptr;
}

const char* rejected_function_reason(const std::string& name) {
  for (const RejectedFunction& rejected : kRejected) {
    if (name == rejected.name) return rejected.reason;
  }
  return nullptr;
}

std::string supported_function_names() {
  std::string names;
  for (const FunctionSpec& spec : kFunctions) {
    if (!names.empty()) names += ", ";
    names += spec.name;
  }
  return names;
}

}  // namespace mpcgen::symbolic
