// A small canonical expression representation that the CSE printer works on
// instead of GiNaC trees.
//
// Why: GiNaC orders the operands of sums and products by hash values seeded
// from type_info addresses and symbol creation order, and it also picks the
// sign of sums by that order: inside a product it strips the "unit" of every
// sum, so c*(t - u) may be stored as -(u - t)*c in one run and as (t - u)*c
// in the next. Generated code must be byte-identical regardless, so GiNaC
// trees are converted into nodes that depend only on the mathematical
// structure and the symbols' access strings:
//
//  * sums hold (numeric coefficient, term) pairs plus a numeric constant;
//    terms carry no numeric factor, like terms are combined, terms are sorted
//    in the order below, and the first term's coefficient is positive. A sum
//    whose first coefficient would be negative is stored as the product
//    -1*(its negation);
//  * products hold a numeric coefficient and factors; nested products are
//    flattened, numeric factors multiplied into the coefficient, equal bases
//    combined, integer powers of products distributed (so -1*(...) factors
//    become a sign of the coefficient), factors sorted;
//  * powers hold base and exponent; function calls their name and arguments
//    in position.
//
// Order of sum terms and product factors: constants (pi), symbols by access
// string, powers of symbols by the base's access string, then everything else
// by a structural 64-bit key (a collision falls back to a structural text).
// Nothing depends on GiNaC's operand order, on node ids or on memory addresses.
#pragma once

#include "symbol_access.h"

#include <ginac/ginac.h>

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace mpcgen::symbolic {

// Index into a CanonicalForm's node table. Equal ids <=> equal canonical
// expressions; the numeric value of an id depends on conversion order and must
// never influence output.
using NodeId = std::size_t;

enum class NodeKind { kNumber, kConstant, kSymbol, kSum, kProduct, kPower, kFunction };

struct Term {
  GiNaC::numeric coefficient;
  NodeId node;  // never a number, sum, or product with a coefficient other than 1
};

struct Node {
  NodeKind kind;
  std::string name;             // symbol: access string; constant: GiNaC name; function: name
  GiNaC::ex value;              // number: the numeric; constant: the constant; function: a GiNaC
                                // form of the call (for error messages only)
  GiNaC::numeric coefficient;   // sum: the constant term; product: the numeric factor
  std::vector<Term> terms;      // sum: sorted, at least one, the first coefficient positive
  std::vector<NodeId> operands; // product: sorted factors; power: base, exponent; function: arguments
  std::uint64_t key = 0;        // structural, independent of GiNaC and of ids
};

// The numeric of a kNumber node.
inline const GiNaC::numeric& numeric_of(const Node& node) { return GiNaC::ex_to<GiNaC::numeric>(node.value); }

class CanonicalForm {
 public:
  explicit CanonicalForm(const SymbolAccess& access) : access_(access) {}

  // Throws std::invalid_argument when a symbol has no access string or an
  // expression type (relation, matrix, ...) cannot appear in generated code.
  NodeId convert(const GiNaC::ex& e);

  // References stay valid while further nodes are added.
  const Node& node(NodeId id) const { return nodes_[id]; }

  // (c, u) with node(id) == c*u and u free of a numeric factor: a product
  // c*f1*...*fn with c != 1 gives (c, f1*...*fn); everything else (1, id).
  std::pair<GiNaC::numeric, NodeId> split(NodeId id);

 private:
  NodeId number(const GiNaC::numeric& value);
  NodeId sum(const std::vector<Term>& terms, GiNaC::numeric constant);
  NodeId product(GiNaC::numeric coefficient, const std::vector<NodeId>& factors);
  NodeId power(NodeId base, NodeId exponent);

  void add_term(const GiNaC::numeric& coefficient, NodeId id, std::vector<Term>& terms,
                GiNaC::numeric& constant);
  void sort(std::vector<NodeId>& ids) const;
  void sort(std::vector<Term>& terms) const;
  bool before(NodeId a, NodeId b) const;
  std::string structural_text(NodeId id) const;  // tie-break for equal keys only

  // Adds `node` unless an equal one exists; computes its key.
  NodeId intern(Node node);

  const SymbolAccess& access_;
  std::deque<Node> nodes_;
  std::map<std::string, NodeId> by_signature_;
  std::map<GiNaC::ex, NodeId, GiNaC::ex_is_less> converted_;
  std::map<NodeId, std::pair<GiNaC::numeric, NodeId>> splits_;
};

}  // namespace mpcgen::symbolic
