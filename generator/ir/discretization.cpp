#include "ir/discretization.h"

namespace mpcgen {
namespace {

// f evaluated at z + scale * k (a substitution of every state symbol).
std::vector<GiNaC::ex> evaluate_at(const std::vector<GiNaC::ex>& f, const std::vector<GiNaC::realsymbol>& states,
                                   const std::vector<GiNaC::ex>& k, const GiNaC::ex& scale) {
  GiNaC::exmap shift;
  for (std::size_t i = 0; i < states.size(); ++i) shift[states[i]] = states[i] + scale * k[i];
  std::vector<GiNaC::ex> out;
  for (const auto& fi : f) out.push_back(fi.subs(shift));
  return out;
}

}  // namespace

std::vector<GiNaC::ex> discretize(const std::vector<GiNaC::ex>& f, const std::vector<GiNaC::realsymbol>& states,
                                  const GiNaC::ex& h, Discretization method) {
  std::vector<GiNaC::ex> g;
  if (method == Discretization::kEuler) {
    // z+ = z + h f(z): the thesis's discretisation (section 5.6.4).
    for (std::size_t i = 0; i < states.size(); ++i) g.push_back(states[i] + h * f[i]);
    return g;
  }
  // Classic fourth-order Runge-Kutta, composed symbolically so that its Jacobians are exact.
  const auto& k1 = f;
  const auto k2 = evaluate_at(f, states, k1, h / 2);
  const auto k3 = evaluate_at(f, states, k2, h / 2);
  const auto k4 = evaluate_at(f, states, k3, h);
  for (std::size_t i = 0; i < states.size(); ++i) {
    g.push_back(states[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]));
  }
  return g;
}

}  // namespace mpcgen
