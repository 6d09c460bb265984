#include "canonical_form.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace mpcgen::symbolic {
namespace {

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;
  }
  return hash;
}

std::uint64_t mix(std::uint64_t hash, std::uint64_t value) {
  return hash ^ (value + 0x9e3779b97f4a7c15ull + (hash << 6) + (hash >> 2));
}

// GiNaC prints rationals as "-3/2" and constants by name: neither depends on
// creation order.
std::string ginac_text(const GiNaC::ex& e) {
  std::ostringstream out;
  out << e;
  return out.str();
}

bool is_one(const GiNaC::numeric& n) { return n.is_equal(GiNaC::numeric(1)); }

// Operand groups, in this order: pi*x, x*y^2/z, x + y*z + 1.
enum Rank : int { kConstantRank, kSymbolRank, kSymbolPowerRank, kOtherRank, kNumberRank };

}  // namespace

NodeId CanonicalForm::intern(Node node) {
  std::string signature = std::to_string(static_cast<int>(node.kind)) + "|" + node.name + "|";
  std::uint64_t key = fnv1a(std::to_string(static_cast<int>(node.kind)));
  switch (node.kind) {
    case NodeKind::kNumber:
    case NodeKind::kConstant: {
      const std::string text = ginac_text(node.value);
      signature += text;
      key = mix(key, fnv1a(text));
      break;
    }
    case NodeKind::kSymbol:
      key = mix(key, fnv1a(node.name));
      break;
    case NodeKind::kSum: {
      for (const Term& term : node.terms) {
        const std::string text = ginac_text(term.coefficient);
        signature += std::to_string(term.node) + "*" + text + ";";
        key = mix(mix(key, nodes_[term.node].key), fnv1a(text));
      }
      const std::string text = ginac_text(node.coefficient);
      signature += "+" + text;
      key = mix(key, fnv1a(text));
      break;
    }
    case NodeKind::kProduct:
    case NodeKind::kPower:
    case NodeKind::kFunction: {
      if (node.kind == NodeKind::kFunction) key = mix(key, fnv1a(node.name));
      if (node.kind == NodeKind::kProduct) {
        const std::string text = ginac_text(node.coefficient);
        signature += text + ";";
        key = mix(key, fnv1a(text));
      }
      for (const NodeId operand : node.operands) {
        signature += std::to_string(operand) + ";";
        key = mix(key, nodes_[operand].key);
      }
      break;
    }
  }
  const auto found = by_signature_.find(signature);
  if (found != by_signature_.end()) return found->second;
  node.key = key;
  nodes_.push_back(std::move(node));
  const NodeId id = nodes_.size() - 1;
  by_signature_.emplace(std::move(signature), id);
  return id;
}

NodeId CanonicalForm::convert(const GiNaC::ex& e) {
  const auto cached = converted_.find(e);
  if (cached != converted_.end()) return cached->second;

  NodeId id;
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    const auto found = access_.find(e);
    if (found == access_.end()) {
      throw std::invalid_argument("symbol '" + ginac_text(e) + "' has no C++ access string");
    }
    Node node{NodeKind::kSymbol, found->second, e, 0, {}, {}, 0};
    id = intern(std::move(node));
  } else if (GiNaC::is_a<GiNaC::numeric>(e)) {
    id = number(GiNaC::ex_to<GiNaC::numeric>(e));
  } else if (GiNaC::is_a<GiNaC::constant>(e)) {
    Node node{NodeKind::kConstant, ginac_text(e), e, 0, {}, {}, 0};
    id = intern(std::move(node));
  } else if (GiNaC::is_a<GiNaC::add>(e)) {
    std::vector<Term> terms;
    for (std::size_t i = 0; i < e.nops(); ++i) terms.push_back({1, convert(e.op(i))});
    id = sum(terms, 0);
  } else if (GiNaC::is_a<GiNaC::mul>(e)) {
    std::vector<NodeId> factors;
    for (std::size_t i = 0; i < e.nops(); ++i) factors.push_back(convert(e.op(i)));
    id = product(1, factors);
  } else if (GiNaC::is_a<GiNaC::power>(e)) {
    id = power(convert(e.op(0)), convert(e.op(1)));
  } else if (GiNaC::is_a<GiNaC::function>(e)) {
    Node node{NodeKind::kFunction, GiNaC::ex_to<GiNaC::function>(e).get_name(), e, 0, {}, {}, 0};
    for (std::size_t i = 0; i < e.nops(); ++i) node.operands.push_back(convert(e.op(i)));
    id = intern(std::move(node));
  } else {
    throw std::invalid_argument("cannot generate code for a GiNaC " +
                                std::string(GiNaC::ex_to<GiNaC::basic>(e).class_name()) + ": " +
                                ginac_text(e));
  }
  converted_.emplace(e, id);
  return id;
}

std::pair<GiNaC::numeric, NodeId> CanonicalForm::split(NodeId id) {
  const Node& n = nodes_[id];
  if (n.kind != NodeKind::kProduct || is_one(n.coefficient)) return {1, id};
  const auto cached = splits_.find(id);
  if (cached != splits_.end()) return cached->second;
  NodeId unit = n.operands.front();
  if (n.operands.size() > 1) {
    Node unit_node{NodeKind::kProduct, "", 0, 1, {}, n.operands, 0};
    unit = intern(std::move(unit_node));
  }
  return splits_.emplace(id, std::make_pair(n.coefficient, unit)).first->second;
}

NodeId CanonicalForm::number(const GiNaC::numeric& value) {
  return intern(Node{NodeKind::kNumber, "", value, 0, {}, {}, 0});
}

void CanonicalForm::add_term(const GiNaC::numeric& coefficient, NodeId id, std::vector<Term>& terms,
                             GiNaC::numeric& constant) {
  if (coefficient.is_zero()) return;
  const Node& n = nodes_[id];
  if (n.kind == NodeKind::kNumber) {
    constant = constant + coefficient * numeric_of(n);
  } else if (n.kind == NodeKind::kSum) {
    for (const Term& term : n.terms) terms.push_back({coefficient * term.coefficient, term.node});
    constant = constant + coefficient * n.coefficient;
  } else if (n.kind == NodeKind::kProduct && !is_one(n.coefficient)) {
    const auto [factor, unit] = split(id);
    add_term(coefficient * factor, unit, terms, constant);  // the unit may be a sum
  } else {
    terms.push_back({coefficient, id});
  }
}

NodeId CanonicalForm::sum(const std::vector<Term>& input, GiNaC::numeric constant) {
  std::vector<Term> flat;
  for (const Term& term : input) add_term(term.coefficient, term.node, flat, constant);

  // Combine like terms (GiNaC did, but only for terms whose signs it chose alike).
  std::map<NodeId, GiNaC::numeric> combined;
  for (const Term& term : flat) {
    auto& coefficient = combined.emplace(term.node, 0).first->second;
    coefficient = coefficient + term.coefficient;
  }
  std::vector<Term> terms;
  for (const auto& [node, coefficient] : combined) {
    if (!coefficient.is_zero()) terms.push_back({coefficient, node});
  }
  sort(terms);  // the map's id order is arbitrary

  if (terms.empty()) return number(constant);
  if (terms.size() == 1 && constant.is_zero()) return product(terms.front().coefficient, {terms.front().node});
  const bool negated = terms.front().coefficient.is_negative();
  if (negated) {
    for (Term& term : terms) term.coefficient = -term.coefficient;
    constant = -constant;
  }
  Node node{NodeKind::kSum, "", 0, constant, std::move(terms), {}, 0};
  const NodeId id = intern(std::move(node));
  if (!negated) return id;
  Node negation{NodeKind::kProduct, "", 0, -1, {}, {id}, 0};
  return intern(std::move(negation));
}

NodeId CanonicalForm::product(GiNaC::numeric coefficient, const std::vector<NodeId>& input) {
  std::vector<NodeId> flat;
  for (const NodeId id : input) {
    const Node& n = nodes_[id];
    if (n.kind == NodeKind::kNumber) {
      coefficient = coefficient * numeric_of(n);
    } else if (n.kind == NodeKind::kProduct) {
      coefficient = coefficient * n.coefficient;
      flat.insert(flat.end(), n.operands.begin(), n.operands.end());
    } else {
      flat.push_back(id);
    }
  }

  // Combine equal bases: x*x^-1 -> 1, E*E -> E^2 (also when GiNaC saw E and -E).
  std::map<NodeId, GiNaC::numeric> exponents;
  for (const NodeId id : flat) {
    const Node& n = nodes_[id];
    NodeId base = id;
    GiNaC::numeric exponent = 1;
    if (n.kind == NodeKind::kPower && nodes_[n.operands[1]].kind == NodeKind::kNumber) {
      base = n.operands[0];
      exponent = numeric_of(nodes_[n.operands[1]]);
    }
    auto& total = exponents.emplace(base, 0).first->second;
    total = total + exponent;
  }
  std::vector<NodeId> factors;
  for (const auto& [base, exponent] : exponents) {
    if (exponent.is_zero()) continue;
    const NodeId factor = power(base, number(exponent));
    const Node& n = nodes_[factor];
    if (n.kind == NodeKind::kNumber) {
      coefficient = coefficient * numeric_of(n);
    } else if (n.kind == NodeKind::kProduct) {
      coefficient = coefficient * n.coefficient;
      factors.insert(factors.end(), n.operands.begin(), n.operands.end());
    } else {
      factors.push_back(factor);
    }
  }
  sort(factors);  // the map's id order is arbitrary

  if (coefficient.is_zero()) return number(0);
  if (factors.empty()) return number(coefficient);
  if (is_one(coefficient) && factors.size() == 1) return factors.front();
  Node node{NodeKind::kProduct, "", 0, coefficient, {}, std::move(factors), 0};
  return intern(std::move(node));
}

NodeId CanonicalForm::power(NodeId base, NodeId exponent) {
  const Node& e = nodes_[exponent];
  if (e.kind == NodeKind::kNumber) {
    const GiNaC::numeric n = numeric_of(e);
    if (n.is_zero()) return number(1);
    if (is_one(n)) return base;
    const Node& b = nodes_[base];
    if (n.is_integer()) {
      if (b.kind == NodeKind::kNumber) return number(numeric_of(b).power(n));
      // (c*x*y)^n -> c^n*x^n*y^n; in particular (-E)^2 -> E^2, (-E)^3 -> -E^3.
      if (b.kind == NodeKind::kProduct) {
        std::vector<NodeId> factors;
        for (const NodeId factor : b.operands) factors.push_back(power(factor, exponent));
        return product(b.coefficient.power(n), factors);
      }
      // (x^a)^n -> x^(a*n) for integer n.
      if (b.kind == NodeKind::kPower && nodes_[b.operands[1]].kind == NodeKind::kNumber) {
        return power(b.operands[0], number(numeric_of(nodes_[b.operands[1]]) * n));
      }
    }
  }
  Node node{NodeKind::kPower, "", 0, 0, {}, {base, exponent}, 0};
  return intern(std::move(node));
}

namespace {

Rank rank_of(const std::deque<Node>& nodes, const Node& n) {
  switch (n.kind) {
    case NodeKind::kConstant: return kConstantRank;
    case NodeKind::kSymbol: return kSymbolRank;
    case NodeKind::kNumber: return kNumberRank;
    case NodeKind::kPower:
      return nodes[n.operands[0]].kind == NodeKind::kSymbol ? kSymbolPowerRank : kOtherRank;
    default: return kOtherRank;
  }
}

}  // namespace

bool CanonicalForm::before(NodeId a, NodeId b) const {
  if (a == b) return false;
  const Node& x = nodes_[a];
  const Node& y = nodes_[b];
  const Rank rank_x = rank_of(nodes_, x);
  const Rank rank_y = rank_of(nodes_, y);
  if (rank_x != rank_y) return rank_x < rank_y;
  // Symbols and their powers sort by access string, so that the code reads naturally.
  if (rank_x == kSymbolRank && x.name != y.name) return x.name < y.name;
  if (rank_x == kSymbolPowerRank) {
    const std::string& base_x = nodes_[x.operands[0]].name;
    const std::string& base_y = nodes_[y.operands[0]].name;
    if (base_x != base_y) return base_x < base_y;
  }
  if (x.key != y.key) return x.key < y.key;
  return structural_text(a) < structural_text(b);  // a 64-bit collision: practically never
}

void CanonicalForm::sort(std::vector<NodeId>& ids) const {
  std::sort(ids.begin(), ids.end(), [this](NodeId a, NodeId b) { return before(a, b); });
}

void CanonicalForm::sort(std::vector<Term>& terms) const {
  std::sort(terms.begin(), terms.end(), [this](const Term& a, const Term& b) { return before(a.node, b.node); });
}

std::string CanonicalForm::structural_text(NodeId id) const {
  const Node& n = nodes_[id];
  switch (n.kind) {
    case NodeKind::kNumber:
    case NodeKind::kConstant: return ginac_text(n.value);
    case NodeKind::kSymbol: return n.name;
    case NodeKind::kSum: {
      std::string text = "sum(";
      for (const Term& term : n.terms) text += ginac_text(term.coefficient) + "*" + structural_text(term.node) + ",";
      return text + ginac_text(n.coefficient) + ")";
    }
    case NodeKind::kProduct:
    case NodeKind::kPower:
    case NodeKind::kFunction: {
      std::string text = n.kind == NodeKind::kProduct ? "product(" + ginac_text(n.coefficient)
                         : n.kind == NodeKind::kPower ? "power("
                                                      : "function:" + n.name + "(";
      for (std::size_t i = 0; i < n.operands.size(); ++i) {
        text += (i == 0 && n.kind != NodeKind::kProduct ? "" : ",") + structural_text(n.operands[i]);
      }
      return text + ")";
    }
  }
  return {};
}

}  // namespace mpcgen::symbolic
