#include "mpcgen/sim/control/variant_registry.h"

#include <stdexcept>

namespace mpcgen::sim {

void VariantRegistry::add(const std::string& name, Factory factory, bool thesis_study) {
  if (!factories_.emplace(name, std::move(factory)).second)
    throw std::invalid_argument("variant '" + name + "' registered twice");
  thesis_study_[name] = thesis_study;
}

std::unique_ptr<Controller> VariantRegistry::create(const std::string& name) const {
  const auto it = factories_.find(name);
  if (it == factories_.end()) {
    std::string known;
    for (const auto& [n, f] : factories_) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown controller variant '" + name + "' (built: " +
                                (known.empty() ? "none" : known) + ")");
  }
  return it->second();
}

std::vector<std::string> VariantRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& [n, f] : factories_) out.push_back(n);
  return out;
}

std::vector<std::string> VariantRegistry::thesis_study_names() const {
  std::vector<std::string> out;
  for (const auto& [n, in_study] : thesis_study_)
    if (in_study) out.push_back(n);
  return out;
}

}  // namespace mpcgen::sim
