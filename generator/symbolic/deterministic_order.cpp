#include "deterministic_order.h"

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

bool is_sum_or_product(const GiNaC::ex& e) {
  return GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e);
}

// Printed form of numbers and constants: GiNaC prints rationals as "-3/2"
// and constants by name, neither depends on creation order.
std::string ginac_text(const GiNaC::ex& e) {
  std::ostringstream out;
  out << e;
  return out.str();
}

// Type tag of a node; also rejects what cannot appear in scalar C++ code.
std::string type_tag(const GiNaC::ex& e) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) return "symbol";
  if (GiNaC::is_a<GiNaC::numeric>(e)) return "numeric";
  if (GiNaC::is_a<GiNaC::constant>(e)) return "constant";
  if (GiNaC::is_a<GiNaC::add>(e)) return "add";
  if (GiNaC::is_a<GiNaC::mul>(e)) return "mul";
  if (GiNaC::is_a<GiNaC::power>(e)) return "power";
  if (GiNaC::is_a<GiNaC::function>(e)) return "function:" + GiNaC::ex_to<GiNaC::function>(e).get_name();
  throw std::invalid_argument("cannot generate code for a GiNaC " +
                              std::string(GiNaC::ex_to<GiNaC::basic>(e).class_name()) + ": " +
                              ginac_text(e));
}

// Operand groups, printed in this order: pi*x, x*y^2/z, x + y*z + 1.
enum Rank : int { kConstant, kSymbol, kSymbolPower, kOther, kNumeric };

Rank rank(const GiNaC::ex& e) {
  if (GiNaC::is_a<GiNaC::constant>(e)) return kConstant;
  if (GiNaC::is_a<GiNaC::symbol>(e)) return kSymbol;
  if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::symbol>(e.op(0))) return kSymbolPower;
  if (GiNaC::is_a<GiNaC::numeric>(e)) return kNumeric;
  return kOther;
}

}  // namespace

const std::string& DeterministicOrder::access(const GiNaC::ex& symbol) const {
  const auto found = access_.find(symbol);
  if (found == access_.end()) {
    throw std::invalid_argument("symbol '" + ginac_text(symbol) + "' has no C++ access string");
  }
  return found->second;
}

std::uint64_t DeterministicOrder::key(const GiNaC::ex& e) {
  const auto cached = keys_.find(e);
  if (cached != keys_.end()) return cached->second;

  const std::string tag = type_tag(e);
  std::uint64_t hash = fnv1a(tag);
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    hash = mix(hash, fnv1a(access(e)));
  } else if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e)) {
    hash = mix(hash, fnv1a(ginac_text(e)));
  } else {
    std::vector<std::uint64_t> child_keys;
    for (std::size_t i = 0; i < e.nops(); ++i) child_keys.push_back(key(e.op(i)));
    // Operand order of sums and products is GiNaC's, i.e. arbitrary.
    if (is_sum_or_product(e)) std::sort(child_keys.begin(), child_keys.end());
    for (const std::uint64_t child_key : child_keys) hash = mix(hash, child_key);
  }
  keys_.emplace(e, hash);
  return hash;
}

const std::vector<GiNaC::ex>& DeterministicOrder::children(const GiNaC::ex& e) {
  const auto cached = children_.find(e);
  if (cached != children_.end()) return cached->second;

  std::vector<GiNaC::ex> operands;
  if (!GiNaC::is_a<GiNaC::symbol>(e) && !GiNaC::is_a<GiNaC::numeric>(e) &&
      !GiNaC::is_a<GiNaC::constant>(e)) {
    for (std::size_t i = 0; i < e.nops(); ++i) operands.push_back(e.op(i));
  }
  if (is_sum_or_product(e)) {
    std::stable_sort(operands.begin(), operands.end(),
                     [this](const GiNaC::ex& a, const GiNaC::ex& b) { return before(a, b); });
  }
  return children_.emplace(e, std::move(operands)).first->second;
}

bool DeterministicOrder::before(const GiNaC::ex& a, const GiNaC::ex& b) {
  if (rank(a) != rank(b)) return rank(a) < rank(b);
  // Symbols and their powers sort by access string, so that the code reads naturally.
  if (rank(a) == kSymbol && access(a) != access(b)) return access(a) < access(b);
  if (rank(a) == kSymbolPower && access(a.op(0)) != access(b.op(0))) {
    return access(a.op(0)) < access(b.op(0));
  }
  const std::uint64_t key_a = key(a);
  const std::uint64_t key_b = key(b);
  if (key_a != key_b) return key_a < key_b;
  return canonical_text(a) < canonical_text(b);  // a 64-bit collision: practically never
}

std::string DeterministicOrder::canonical_text(const GiNaC::ex& e) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) return access(e);
  if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e)) return ginac_text(e);
  std::vector<std::string> parts;
  for (std::size_t i = 0; i < e.nops(); ++i) parts.push_back(canonical_text(e.op(i)));
  if (is_sum_or_product(e)) std::sort(parts.begin(), parts.end());
  std::string text = type_tag(e) + "(";
  for (std::size_t i = 0; i < parts.size(); ++i) text += (i == 0 ? "" : ",") + parts[i];
  return text + ")";
}

}  // namespace mpcgen::symbolic
