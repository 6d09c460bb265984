// Prints a list of assignments as C++ statements with common-subexpression
// elimination.
//
// Expressions are first converted into a CanonicalForm (canonical_form.h),
// which depends neither on GiNaC's operand order nor on the signs GiNaC picks
// for sums, so that mathematically identical input prints identically.
// Every subexpression that occurs more than once (across all assignments,
// numeric factors aside: 2*x*y and -x*y share x*y, a - b and b - a share
// a - b), every function call, and every base that a small integer power
// prints twice (x^2 -> t*t) is hoisted into `const Scalar tN = ...;`.
// Temporaries are numbered in the post-order of a walk over the assignments
// in the given order, operands visited in the canonical order, so the output
// is byte-identical across runs, machines and symbol creation orders.
//
// Printing: x^2 -> x*x (|n| <= 4 as products), x^-1 -> 1.0/x, x^(1/2) ->
// std::sqrt(x), other powers std::pow(x, 2.5); functions as std::sin etc.;
// numbers as shortest round-trip floating literals with `literal_suffix`.
// With Scalar = float and suffix "f" nothing is promoted to double: every
// literal carries the suffix and every function is the std:: overload.
#pragma once

#include "symbol_access.h"

#include <ginac/ginac.h>

#include <cstddef>
#include <string>
#include <vector>

namespace mpcgen::symbolic {

struct Assignment {
  std::string lvalue;  // e.g. "A[0][2]"
  GiNaC::ex value;
};

struct CseOptions {
  std::string scalar_type = "Scalar";  // type of the temporaries
  std::string literal_suffix;          // "" for double, "f" for float
  std::string temporary_prefix = "t";  // temporaries are <prefix>0, <prefix>1, ...
};

struct CseCode {
  std::vector<std::string> lines;     // statements, no indentation: temporaries, then assignments
  std::size_t temporary_count = 0;
};

// Throws std::invalid_argument if an expression contains a symbol missing
// from `access`, a function without a C++ counterpart (e.g. conjugate, which
// GiNaC produces when differentiating abs of a non-real symbol), a non-real
// or non-finite number, or a non-scalar object.
CseCode print_with_cse(const std::vector<Assignment>& assignments, const SymbolAccess& access,
                       const CseOptions& options = {});

}  // namespace mpcgen::symbolic
