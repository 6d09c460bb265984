// An operand order for GiNaC sums and products that depends only on the
// expression's structure and the symbols' access strings.
//
// Why: GiNaC sorts the operands of x + y by hash values that derive from the
// order in which symbols were created, so the same model built twice may
// store it as y + x. Generated code must be byte-identical regardless, so
// the CSE printer walks and prints operands in this order instead.
#pragma once

#include "symbol_access.h"

#include <ginac/ginac.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace mpcgen::symbolic {

class DeterministicOrder {
 public:
  // Throws std::invalid_argument when a symbol has no access string or an
  // expression type (relation, matrix, ...) cannot appear in generated code.
  explicit DeterministicOrder(const SymbolAccess& access) : access_(access) {}

  // Operands of `e` (memoized). Sums and products: symbols by access string,
  // then other subexpressions by structural key, then the numeric
  // coefficient. Powers and function arguments keep their positional order.
  const std::vector<GiNaC::ex>& children(const GiNaC::ex& e);

  // Structural 64-bit FNV-based key, independent of creation order (memoized).
  std::uint64_t key(const GiNaC::ex& e);

  // Access string of a symbol.
  const std::string& access(const GiNaC::ex& symbol) const;

 private:
  bool before(const GiNaC::ex& a, const GiNaC::ex& b);
  std::string canonical_text(const GiNaC::ex& e);  // tie-break for equal keys only

  const SymbolAccess& access_;
  std::map<GiNaC::ex, std::uint64_t, GiNaC::ex_is_less> keys_;
  std::map<GiNaC::ex, std::vector<GiNaC::ex>, GiNaC::ex_is_less> children_;
};

}  // namespace mpcgen::symbolic
