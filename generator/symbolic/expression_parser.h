// Parses a maths expression string ("v*cos(psi + beta)") into a GiNaC
// expression, with precise error offsets. GiNaC's own parser is not used
// because it reports no error position.
//
// Grammar (whitespace allowed between tokens):
//   sum     := product (('+' | '-') product)*
//   product := unary (('*' | '/') unary)*
//   unary   := ('-' | '+') unary | power
//   power   := primary ('^' unary)?          right-associative: 2^3^2 = 2^9
//   primary := number | identifier | identifier '(' sum (',' sum)* ')' | '(' sum ')'
// so -x^2 = -(x^2) and 2^-x = 2^(-x). Numbers become exact rationals (see
// number_scanner.h). `pi` is built in unless the symbol table defines it.
// Every intermediate constant must be a finite real double: 2^1e308, 9^9^9, 1e300*1e300,
// 0^x and sqrt(-1) are errors located at their operator, so no input makes the exact
// arithmetic run unbounded.
#pragma once

#include "source_error.h"

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <string>

namespace mpcgen::symbolic {

// What identifiers mean. A value may be a symbol (a state, an input, a
// parameter) or an already known constant expression. Use GiNaC::realsymbol
// for symbols: with complex symbols GiNaC differentiates abs() into
// conjugate() terms, which cannot be emitted.
struct SymbolTable {
  std::map<std::string, GiNaC::ex> symbols;
  // When set, calls whose derivative is undefined somewhere they are defined (abs at 0, sqrt and
  // fractional powers at 0, atan2 at the origin; derivative_domain.h) are rejected unless their
  // arguments' form rules that point out; the constants' values count for that.
  bool require_derivatives = false;
  // Numeric values of symbols that are named constants (they stay symbols in the result), so that
  // powers and values outside the double range are rejected at the operator, and so that the
  // derivative check above can use them.
  GiNaC::exmap constant_values = {};
};

// Largest |n| accepted in x^n when x depends on a state, input or parameter: larger powers
// are expanded by the discretisation and differentiation into expressions that take minutes.
constexpr int kMaxVariablePowerExponent = 32;

// Largest degree accepted for a power of a polynomial expression once expanded: the degree of the
// base times the exponent, ((x + 6*u + 1)^3 - 2)^32 being of degree 96. GiNaC expands the argument
// of abs() and the discretisation expands too; ((x + u)^3 - 2)^32 nested once more held gigabytes.
constexpr int kMaxExpandedDegree = 64;

// Deepest nesting accepted of powers whose exponent depends on a state, input or parameter (a
// tower such as 2^x^x^x: each level repeats the levels below it in its derivative, and a 98-character
// tower of ten levels kept GiNaC's differentiation running for minutes). Models use one level (a^x,
// x^y) or two.
constexpr int kMaxVariableExponentNesting = 3;

struct ParseResult {
  GiNaC::ex expression;              // valid when ok()
  std::optional<SourceError> error;  // set when parsing failed
  bool ok() const { return !error.has_value(); }
};

// No exception escapes. Errors carry the offset of the
// offending token and a message naming what was expected, e.g.
// "unknown symbol 'vz' (known: L, X, Y, delta, psi, v)".
ParseResult parse_expression(const std::string& text, const SymbolTable& table);

// True if some number in `e` is not a finite normal double (too large, or nonzero and
// smaller than 2^-1022, the smallest normal double), e.g. after substituting constants' values.
// exact_to_double converts every number this accepts.
bool exceeds_double_range(const GiNaC::ex& e);

}  // namespace mpcgen::symbolic
