// Evaluation of a GiNaC expression in plain double arithmetic.
#pragma once

#include <ginac/ginac.h>

#include <optional>

namespace mpcgen::symbolic {

// The value of `e` computed in doubles, with each symbol replaced by the value of its entry in
// `symbol_values` (itself evaluated in doubles). Returns nullopt if a symbol has no entry, a
// function is unknown, a number is not real, the result is NaN or it meets a pole (1/0, log(0));
// an overflow gives +-inf.
//
// Hand-written because GiNaC substitutes exactly and evaluates eagerly: setting u = 0 in
// 2^((u + 2)^(u + 2^32)) makes it build 2^(2^32) as an exact integer and then raise 2 to it, which
// never ends; no library evaluates a GiNaC tree in floating point without building it first.
std::optional<double> evaluate_in_doubles(const GiNaC::ex& e, const GiNaC::exmap& symbol_values);

// True if some part of `e` that has a value in doubles (with `symbol_values` as above) overflows
// to +-inf, e.g. exp(1000) or the exp(2^47) inside x*exp(-exp(2^47)). GiNaC's floats have no
// exponent limit, so its evalf would compute such a part, and the exp() around it can then need
// an integer of terabytes; this test, in doubles, is how callers know evalf is safe.
bool has_part_beyond_double_range(const GiNaC::ex& e, const GiNaC::exmap& symbol_values);

}  // namespace mpcgen::symbolic
