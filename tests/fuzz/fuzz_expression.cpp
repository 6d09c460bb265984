// Fuzz target: the expression parser (generator/symbolic) on one line of maths, then the
// derivatives the generator takes (by every symbol). Parse errors must point into the text and
// never be internal; a parsed expression must hold only finite real numbers, and no part whose
// value overflows a double, with the constant K = 3 substituted, and differentiating it must not throw.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "fuzz_check.h"
#include "symbolic/double_evaluation.h"
#include "symbolic/expression_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;  // descriptions hold one line per state; longer texts only slow the search
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const GiNaC::realsymbol x("x"), v("v"), u("u"), K("K");
  mpcgen::symbolic::SymbolTable table;
  table.symbols = {{"x", x}, {"v", v}, {"u", u}, {"K", K}};
  table.constant_values[K] = GiNaC::numeric(3);
  const mpcgen::symbolic::ParseResult parsed = mpcgen::symbolic::parse_expression(text, table);
  if (!parsed.ok()) {
    if (parsed.error->offset > text.size()) mpcgen_fuzz::finding("error offset past the end of the text");
    if (parsed.error->message.rfind("internal error", 0) == 0) mpcgen_fuzz::finding(parsed.error->message);
    return 0;
  }
  try {
    // Derivatives may leave the double range or be 0/0 with the constant's value (sqrt(3*K*u - 9*u)
    // at K = 3): the generator reports those at the dynamics entry (fuzz_description checks
    // that). Taking them must not throw.
    for (const GiNaC::realsymbol& s : {x, v, u}) (void)parsed.expression.diff(s);
    if (mpcgen::symbolic::exceeds_double_range(parsed.expression.subs(table.constant_values)) ||
        mpcgen::symbolic::has_part_beyond_double_range(parsed.expression, table.constant_values))
      mpcgen_fuzz::finding("accepted an expression with a number outside the double range");
  } catch (const std::exception& e) {
    mpcgen_fuzz::finding(std::string("differentiating a parsed expression threw: ") + e.what());
  }
  return 0;
}
