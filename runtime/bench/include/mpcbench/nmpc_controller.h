// NmpcController<Traits>: the NMPC reference (nmpc_solver.h) as a closed-loop Controller. It
// derives from GeneratedMpc<Traits> so the solver Input is filled by the same name binding as the
// LTV controller (captured in observe_input); the generated LTV solve still runs (a few µs, inside
// the measured step) and its u is used only as the fallback when Ipopt fails.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include "mpcbench/nmpc_solver.h"
#include "mpcgen/sim/control/generated_mpc.h"
#include "mpcgen/sim/control/name_binding.h"

namespace mpcbench {

// The problem of variant Traits: weights and layout from its manifest, g = discrete_dynamics.
template <class Traits>
NmpcProblem nmpc_problem() {
  using Scalar = typename Traits::Scalar;
  NmpcProblem p = load_nmpc_problem(Traits::kName);
  if (p.nx != Traits::kNumStates || p.nu != Traits::kNumInputs || p.horizon != Traits::kHorizon)
    throw std::runtime_error(std::string(Traits::kName) + ": manifest does not match the solver");
  p.dynamics = [](const double* z, const double* u, const double* param, double* z_next) {
    Scalar zs[Traits::kNumStates], us[Traits::kNumInputs], ps[Traits::kParameterSlots], zn[Traits::kNumStates];
    for (int k = 0; k < Traits::kNumStates; ++k) zs[k] = static_cast<Scalar>(z[k]);
    for (int k = 0; k < Traits::kNumInputs; ++k) us[k] = static_cast<Scalar>(u[k]);
    for (int k = 0; k < Traits::kParameterSlots; ++k) ps[k] = static_cast<Scalar>(param[k]);
    Traits::discrete_dynamics(zs, us, ps, zn);
    for (int k = 0; k < Traits::kNumStates; ++k) z_next[k] = static_cast<double>(zn[k]);
  };
  return p;
}

// A solver Input as NmpcData.
template <class Traits>
NmpcData nmpc_data(const typename Traits::Input& in) {
  constexpr int nx = Traits::kNumStates, nu = Traits::kNumInputs, N = Traits::kHorizon,
                np = Traits::kParameterSlots;
  NmpcData d;
  d.x0.assign(in.x0, in.x0 + nx);
  for (int i = 0; i <= N; ++i) d.zref.insert(d.zref.end(), in.zref[i], in.zref[i] + nx);
  for (int i = 0; i < N; ++i) {
    d.uref.insert(d.uref.end(), in.uref[i], in.uref[i] + nu);
    d.param.insert(d.param.end(), in.param[i], in.param[i] + np);
  }
  d.u_prev.assign(in.u_prev, in.u_prev + nu);
  return d;
}

template <class Traits>
class NmpcController : public mpcgen::sim::GeneratedMpc<Traits> {
  using Base = mpcgen::sim::GeneratedMpc<Traits>;

 public:
  explicit NmpcController(const std::string& name, NmpcSettings settings = {})
      : Base(name), solver_(nmpc_problem<Traits>(), settings) {
    for (int j = 0; j < Traits::kNumInputs; ++j)
      command_[j] = mpcgen::sim::bind_command(Traits::input_name(j), name);
  }

  std::string name() const override { return "nmpc:" + Base::name(); }
  void reset() override {
    Base::reset();
    solver_.reset();
  }

  mpcgen::sim::ControllerOutput compute(const mpcgen::sim::ControllerInput& in) override {
    mpcgen::sim::ControllerOutput out = Base::compute(in);  // fills input_ (observe_input); LTV u
    const NmpcResult& r = solver_.solve(nmpc_data<Traits>(input_));
    bool usable = r.ok;
    for (int j = 0; j < Traits::kNumInputs; ++j) usable = usable && std::isfinite(r.u[static_cast<std::size_t>(j)]);
    if (usable)
      for (int j = 0; j < Traits::kNumInputs; ++j) out.u.*command_[j] = r.u[static_cast<std::size_t>(j)];
    else
      ++failures_;  // keeps the LTV solver's u
    out.iterations = r.iterations;
    out.status = usable ? 0 : (r.ipopt_status == -1 ? 1 : 4);
    out.status_text = usable ? "optimal" : "ipopt failed";
    return out;
  }

  int failures() const { return failures_; }  // steps where Ipopt failed (the LTV u was applied)

 protected:
  void observe_input(const typename Traits::Input& input) override { input_ = input; }

 private:
  NmpcSolver solver_;
  typename Traits::Input input_{};
  mpcgen::sim::CommandField command_[Traits::kNumInputs]{};
  int failures_ = 0;
};

}  // namespace mpcbench
