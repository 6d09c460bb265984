#include "real_abs.h"

namespace mpcgen::symbolic {
namespace {

GiNaC::ex real_abs_eval(const GiNaC::ex& x) {
  if (GiNaC::is_exactly_a<GiNaC::numeric>(x)) return GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(x));
  if (is_ex_the_function(x, real_abs) || x.info(GiNaC::info_flags::nonnegative)) return x;
  return real_abs(x).hold();
}

GiNaC::ex real_abs_evalf(const GiNaC::ex& x) {
  if (GiNaC::is_exactly_a<GiNaC::numeric>(x)) return GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(x));
  return real_abs(x).hold();
}

GiNaC::ex real_abs_derivative(const GiNaC::ex& x, unsigned /*parameter*/) { return x / real_abs(x); }
GiNaC::ex real_abs_itself(const GiNaC::ex& x) { return real_abs(x).hold(); }
GiNaC::ex real_abs_imaginary_part(const GiNaC::ex&) { return 0; }

}  // namespace

// Named "abs" beside GiNaC's own (overloaded(2): two functions may carry the name), so the
// printers and the derivative checks, which go by name, treat both alike.
REGISTER_FUNCTION(real_abs, eval_func(real_abs_eval)
                                .evalf_func(real_abs_evalf)
                                .derivative_func(real_abs_derivative)
                                .real_part_func(real_abs_itself)
                                .imag_part_func(real_abs_imaginary_part)
                                .conjugate_func(real_abs_itself)
                                .set_name("abs", "{\\rm abs}")
                                .overloaded(2))

}  // namespace mpcgen::symbolic
