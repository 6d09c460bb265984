// |x| of a real expression: a GiNaC function named and printed "abs".
//
// GiNaC's own abs() is made for complex expressions: evaluating it asks for the real part of its
// argument's exponent or exponential, which expands that argument (abs() of a power whose
// exponent is long never ended, and each level of a derivative repeated it). Every symbol of a
// description is real, so |x| needs none of that: this one evaluates numbers, folds abs(abs(x))
// and arguments GiNaC knows to be non-negative, and differentiates to x / |x|.
#pragma once

#include <ginac/ginac.h>

namespace mpcgen::symbolic {

DECLARE_FUNCTION_1P(real_abs)

}  // namespace mpcgen::symbolic
