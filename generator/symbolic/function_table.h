// The functions an expression may call, by name and arity.
//
// Only smooth (or almost everywhere differentiable) functions are offered:
// the generator differentiates the model to linearise it, so e.g. min/max
// are rejected with a reason instead of being silently accepted.
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <string>
#include <vector>

namespace mpcgen::symbolic {

struct FunctionSpec {
  const char* name;
  std::size_t arity;
  GiNaC::ex (*build)(const std::vector<GiNaC::ex>& arguments);  // arguments.size() == arity
  double (*in_doubles)(double a, double b);  // its <cmath> value at (a) or (a, b)
};

// nullptr if `name` is not a supported function.
const FunctionSpec* find_function(const std::string& name);

// Why a well-known function is deliberately not offered; nullptr if it is not
// one of those.
const char* rejected_function_reason(const std::string& name);

// "sin, cos, ...", in table order, for error messages.
std::string supported_function_names();

}  // namespace mpcgen::symbolic
