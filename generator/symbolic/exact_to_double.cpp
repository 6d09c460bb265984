#include "exact_to_double.h"

#include <cmath>

namespace mpcgen::symbolic {
namespace {

// GiNaC::Digits is a process-wide setting; restore it on every exit path.
class ScopedDigits {
 public:
  explicit ScopedDigits(long digits) : saved_(GiNaC::Digits) { GiNaC::Digits = digits; }
  ~ScopedDigits() { GiNaC::Digits = saved_; }
  ScopedDigits(const ScopedDigits&) = delete;
  ScopedDigits& operator=(const ScopedDigits&) = delete;

 private:
  long saved_;
};

constexpr long kEvaluationDigits = 50;

}  // namespace

std::optional<double> exact_to_double(const GiNaC::ex& value) {
  try {
    GiNaC::ex numeric_value = value;
    if (!GiNaC::is_a<GiNaC::numeric>(numeric_value) ||
        !GiNaC::ex_to<GiNaC::numeric>(numeric_value).is_rational()) {
      ScopedDigits digits(kEvaluationDigits);
      numeric_value = value.evalf();
    }
    if (!GiNaC::is_a<GiNaC::numeric>(numeric_value)) return std::nullopt;
    const GiNaC::numeric& number = GiNaC::ex_to<GiNaC::numeric>(numeric_value);
    if (!number.is_real()) return std::nullopt;
    const double rounded = number.to_double();
    if (!std::isfinite(rounded)) return std::nullopt;
    if (rounded == 0.0 && !number.is_zero()) return std::nullopt;  // underflow
    return rounded;
  } catch (...) {
    return std::nullopt;
  }
}

}  // namespace mpcgen::symbolic
