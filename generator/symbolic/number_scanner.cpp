#include "number_scanner.h"

#include "exact_to_double.h"

namespace mpcgen::symbolic {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool is_digit_at(const std::string& text, std::size_t offset) {
  return offset < text.size() && is_digit(text[offset]);
}

// Beyond this decimal exponent a double is certainly inf or 0; rejecting it
// early also keeps "1e999999999" from building a gigantic exact integer.
constexpr long kMaxDecimalExponent = 400;

ScannedNumber fail(std::size_t end, std::size_t offset, std::string message) {
  ScannedNumber result;
  result.end = end;
  result.error = SourceError{offset, std::move(message)};
  return result;
}

}  // namespace

bool starts_number(const std::string& text, std::size_t offset) {
  if (is_digit_at(text, offset)) return true;
  return offset < text.size() && text[offset] == '.' && is_digit_at(text, offset + 1);
}

ScannedNumber scan_number(const std::string& text, std::size_t offset) {
  std::size_t pos = offset;
  std::string digits;  // integer and fraction digits, without the point
  long fraction_digits = 0;
  while (is_digit_at(text, pos)) digits += text[pos++];
  if (pos < text.size() && text[pos] == '.') {
    ++pos;
    while (is_digit_at(text, pos)) {
      digits += text[pos++];
      ++fraction_digits;
    }
  }

  long exponent = 0;
  if (pos < text.size() && (text[pos] == 'e' || text[pos] == 'E')) {
    const std::size_t exponent_offset = pos;
    ++pos;
    bool negative = false;
    if (pos < text.size() && (text[pos] == '+' || text[pos] == '-')) negative = text[pos++] == '-';
    if (!is_digit_at(text, pos)) {
      return fail(pos, exponent_offset,
                  std::string("expected digits after exponent '") + text[exponent_offset] + "'");
    }
    while (is_digit_at(text, pos)) {
      // Saturate: anything this large is out of range anyway (checked below).
      if (exponent < 100000) exponent = exponent * 10 + (text[pos] - '0');
      ++pos;
    }
    if (negative) exponent = -exponent;
  }

  const std::size_t first_significant = digits.find_first_not_of('0');
  ScannedNumber result;
  result.end = pos;
  if (first_significant == std::string::npos) {
    result.value = 0;
    return result;
  }
  digits.erase(0, first_significant);
  const long scale = exponent - fraction_digits;
  // Decimal exponent of the leading significant digit.
  const long magnitude = static_cast<long>(digits.size()) - 1 + scale;
  const std::string out_of_range =
      "number '" + text.substr(offset, pos - offset) + "' is out of the range of double";
  if (magnitude > kMaxDecimalExponent || magnitude < -kMaxDecimalExponent) {
    return fail(pos, offset, out_of_range);
  }
  const GiNaC::numeric mantissa(digits.c_str());
  result.value = mantissa.mul(GiNaC::numeric(10).power(GiNaC::numeric(scale)));
  if (!exact_to_double(result.value)) return fail(pos, offset, out_of_range);
  return result;
}

}  // namespace mpcgen::symbolic
