#include "mpcgen/sim/control/variant_registry.h"

#include <stdexcept>

namespace mpcgen::sim {

void VariantRegistry::add(const std::string& name, Factory factory, bool thesis_study) {
  if (!entries_.emplace(name, Entry{std::move(factory), thesis_study}).second)
    throw std::invalid_argument("variant '" + name + "' registered twice");
}

std::unique_ptr<Controller> VariantRegistry::create(const std::string& name) const {
  const auto it = entries_.find(name);
  if (it == entries_.end()) {
    std::string known;
    for (const auto& [n, e] : entries_) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown controller variant '" + name + "' (built: " +
                                (known.empty() ? "none" : known) + ")");
  }
  return it->second.factory();
}

std::vector<std::string> VariantRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& [n, e] : entries_) out.push_back(n);
  return out;
}

std::vector<std::string> VariantRegistry::thesis_study_names() const {
  std::vector<std::string> out;
  for (const auto& [n, e] : entries_)
    if (e.thesis_study) out.push_back(n);
  return out;
}

}  // namespace mpcgen::sim
