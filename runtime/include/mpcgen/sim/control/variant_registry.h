// Named controller variants. Generated solvers are registered by listing their names in
// runtime/CMakeLists.txt (MPCGEN_SIM_VARIANTS); tests and users may add their own at run time.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mpcgen/sim/control/controller.h"
#include "mpcgen/sim/control/generated_mpc.h"

namespace mpcgen::sim {

class VariantRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Controller>()>;

  // `thesis_study`: a controller for the thesis's car and corner study (the default variants of
  // `mpcsim --robustness`); false for the others (another car, a longer horizon), driven by name.
  void add(const std::string& name, Factory factory, bool thesis_study = true);
  template <class Traits>
  void add_generated(const std::string& name, bool thesis_study = true) {
    add(name, [name] { return std::make_unique<GeneratedMpc<Traits>>(name); }, thesis_study);
  }

  bool contains(const std::string& name) const { return entries_.count(name) != 0; }
  // Throws std::invalid_argument listing the known names if `name` is not registered.
  std::unique_ptr<Controller> create(const std::string& name) const;
  std::vector<std::string> names() const;
  std::vector<std::string> thesis_study_names() const;

 private:
  struct Entry {
    Factory factory;
    bool thesis_study;
  };
  std::map<std::string, Entry> entries_;
};

// Every generated solver this build links (the ones whose mpcgen_solver_<name> target exists).
// Defined in the generated registered_variants.cpp of the mpcgen_sim_variants library.
VariantRegistry& generated_variants();

}  // namespace mpcgen::sim
