// Solver inputs recorded from the thesis corner closed loop (runtime/, issue 3): the QPs the
// embedded checks solve are the ones a controller meets on the road, not synthetic ones.
//
// record_corner<T>() runs the thesis configuration of variant T (or of the variant it extends; its first row in
// thesis_runs(), table 7.2.4 for dyn_coupled_hp25, 7.1.2 for kin_lat_hp25) with a wrapper around
// T's Traits whose solve() stores every Input before solving, then keeps `count` of them evenly
// spread over the run. convert_input() rounds a double Input to another solver's Input of the
// same shape (the float twin).
#pragma once

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/control/generated_mpc.h"
#include "mpcgen/sim/vehicle/plant.h"
#include "mpcgen/sim/road/thesis_corner.h"
#include "mpcgen/sim/thesis/thesis_runs.h"

namespace corner_recording {

template <class T>
struct Recording : T {
  static inline std::vector<typename T::Input> inputs;
  static typename T::Status solve(const typename T::Input& in, const typename T::Settings& s,
                                  typename T::Workspace& w, typename T::Solution& sol, typename T::Info& info) {
    inputs.push_back(in);
    return T::solve(in, s, w, sol, info);
  }
};

inline const mpcgen::sim::ThesisRun& thesis_run_of(const std::string& variant) {
  const mpcgen::sim::ThesisRun* first = nullptr;
  for (const auto& run : mpcgen::sim::thesis_runs()) {
    if (run.variant != variant) continue;
    // The decoupled / coupled v_max rows on the dynamic plant are the most demanding ones.
    if (run.table == "7.2.4" || run.table == "7.1.2") return run;
    if (!first) first = &run;
  }
  if (!first) throw std::runtime_error("no thesis run uses variant " + variant);
  return *first;
}

// `count` inputs spread evenly over the closed loop (all of them when count <= 0), on the thesis
// run of `run_variant` (T's own by default; a variant the thesis does not have, such as a longer
// horizon, drives the run of the one it extends).
template <class T>
std::vector<typename T::Input> record_corner(int count, const std::string& run_variant = T::kName) {
  using namespace mpcgen::sim;
  const ThesisRun& run = thesis_run_of(run_variant);
  const VehicleParams params{};
  auto plant = make_plant(run.plant, params);
  Scenario scenario = scenario_for(run, params);
  scenario.record_log = false;
  Recording<T>::inputs.clear();
  GeneratedMpc<Recording<T>> controller(T::kName);
  run_closed_loop(make_thesis_corner(), *plant, controller, scenario, params);
  std::vector<typename T::Input> all = std::move(Recording<T>::inputs);
  Recording<T>::inputs.clear();
  if (count <= 0 || static_cast<std::size_t>(count) >= all.size()) return all;
  std::vector<typename T::Input> picked;
  for (int k = 0; k < count; ++k) picked.push_back(all[(all.size() - 1) * static_cast<std::size_t>(k) / static_cast<std::size_t>(count - 1 > 0 ? count - 1 : 1)]);
  return picked;
}

template <class To, class From>
typename To::Input convert_input(const typename From::Input& in) {
  static_assert(To::kNumStates == From::kNumStates && To::kNumInputs == From::kNumInputs &&
                    To::kHorizon == From::kHorizon && To::kParameterSlots == From::kParameterSlots,
                "convert_input needs two solvers of the same shape");
  using S = typename To::Scalar;
  typename To::Input out{};
  for (int j = 0; j < To::kNumStates; ++j) out.x0[j] = static_cast<S>(in.x0[j]);
  for (int i = 0; i <= To::kHorizon; ++i)
    for (int j = 0; j < To::kNumStates; ++j) out.zref[i][j] = static_cast<S>(in.zref[i][j]);
  for (int i = 0; i < To::kHorizon; ++i) {
    for (int j = 0; j < To::kNumInputs; ++j) out.uref[i][j] = static_cast<S>(in.uref[i][j]);
    for (int j = 0; j < To::kParameterSlots; ++j) out.param[i][j] = static_cast<S>(in.param[i][j]);
  }
  for (int j = 0; j < To::kNumInputs; ++j) out.u_prev[j] = static_cast<S>(in.u_prev[j]);
  return out;
}

// The error of an input trajectory relative to the size of the reference solution, per input
// channel j: max_i |u_ij - uref_ij| / max(max_i |uref_ij|, floor), then the largest over j.
// With the default floor of 1 (SI units: rad, m/s^2) this is the usual mixed test: relative for
// channels larger than 1, absolute below. Rounding the input to float alone moves the double
// solution by up to ~1e-6 absolute, so a pure relative test on a channel that is ~0 over the
// whole horizon (delta on a straight) would measure the input rounding, not the solver.
template <class Su, class Sr, int Hp, int Nu>
double relative_u_error(const Su (&u)[Hp][Nu], const Sr (&u_ref)[Hp][Nu], double floor = 1.0) {
  double worst = 0;
  for (int j = 0; j < Nu; ++j) {
    double err = 0, scale = floor;
    for (int i = 0; i < Hp; ++i) {
      const double r = static_cast<double>(u_ref[i][j]);
      const double d = static_cast<double>(u[i][j]) - r;
      err = std::fabs(d) > err ? std::fabs(d) : err;
      scale = std::fabs(r) > scale ? std::fabs(r) : scale;
    }
    worst = err / scale > worst ? err / scale : worst;
  }
  return worst;
}

}  // namespace corner_recording
