// Hand-written stand-ins for generated solvers: the same Traits shape as docs/emitted-api.md, with
// a Stanley-like steering law instead of a QP, so the closed loop can be tested without mpcgen.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstring>

namespace fake {

enum class Status : int { kOptimal = 0, kMaxIterations = 1, kInfeasible = 2 };
inline const char* to_string(Status s) {
  return s == Status::kOptimal ? "optimal" : s == Status::kMaxIterations ? "max_iterations" : "infeasible";
}

// Layout supplies the names and dimensions; the steering law only uses X, Y, psi, v|vx, delta, a.
template <class Layout>
struct Traits {
  using Scalar = double;
  static constexpr int kNumStates = Layout::kNumStates;
  static constexpr int kNumInputs = Layout::kNumInputs;
  static constexpr int kNumParameters = Layout::kNumParameters;
  static constexpr int kParameterSlots = kNumParameters > 0 ? kNumParameters : 1;
  static constexpr int kHorizon = Layout::kHorizon;
  static constexpr Scalar kSamplingTime = 0.01;
  static constexpr const char* const* kStateNames = Layout::kStateNames;
  static constexpr const char* const* kInputNames = Layout::kInputNames;
  static constexpr const char* const* kParameterNames = Layout::kParameterNames;
  using Status = fake::Status;

  struct Input {
    Scalar x0[kNumStates];
    Scalar zref[kHorizon + 1][kNumStates];
    Scalar uref[kHorizon][kNumInputs];
    Scalar u_prev[kNumInputs];
    Scalar param[kHorizon][kParameterSlots];
  };
  struct Settings { Scalar tolerance; int max_iterations; bool warm_start; };
  struct Solution { Scalar u[kHorizon][kNumInputs]; Scalar z[kHorizon + 1][kNumStates]; };
  struct Info { int iterations; int active_constraints; Scalar objective; Scalar primal_residual; Scalar dual_residual; };
  struct Workspace { int solves; };

  static inline Input last_input{};  // for tests of the adapter's name mapping
  static inline bool fail_next = false;  // the next solve reports infeasible with a NaN u

  static Settings default_settings() { return {1e-9, 50, true}; }
  static void reset(Workspace& ws) { ws.solves = 0; }
  static const char* to_string(Status s) { return fake::to_string(s); }

  static int index_of(const char* const* names, int n, const char* name) {
    for (int i = 0; i < n; ++i)
      if (std::strcmp(names[i], name) == 0) return i;
    return -1;
  }

  static Status solve(const Input& in, const Settings&, Workspace& ws, Solution& sol, Info& info) {
    last_input = in;
    ++ws.solves;
    const int ix = index_of(kStateNames, kNumStates, "X"), iy = index_of(kStateNames, kNumStates, "Y");
    const int ipsi = index_of(kStateNames, kNumStates, "psi");
    int iv = index_of(kStateNames, kNumStates, "v");
    if (iv < 0) iv = index_of(kStateNames, kNumStates, "vx");
    const int id = index_of(kInputNames, kNumInputs, "delta"), ia = index_of(kInputNames, kNumInputs, "a");
    const Scalar* z0 = in.x0;
    const Scalar* r0 = in.zref[0];
    const double lateral = -std::sin(r0[ipsi]) * (z0[ix] - r0[ix]) + std::cos(r0[ipsi]) * (z0[iy] - r0[iy]);
    const double heading = z0[ipsi] - r0[ipsi];
    const double v = std::max(1.0, z0[iv]);
    const double delta = in.uref[0][id] - std::atan(1.0 * lateral / v) - heading;
    for (int i = 0; i < kHorizon; ++i) {
      sol.u[i][id] = std::clamp(delta, -0.78, 0.78);
      if (ia >= 0) sol.u[i][ia] = std::clamp(in.uref[0][ia] + 2.0 * (in.zref[1][iv] - z0[iv]), -5.0, 1.0);
    }
    info = {1, 0, 0.0, 0.0, 0.0};
    if (fail_next) {
      fail_next = false;
      sol.u[0][id] = std::nan("");
      return Status::kInfeasible;
    }
    return Status::kOptimal;
  }
};

struct KinLatLayout {
  static constexpr int kNumStates = 4, kNumInputs = 1, kNumParameters = 1, kHorizon = 10;
  static constexpr const char* kStateNames[] = {"X", "Y", "psi", "v"};
  static constexpr const char* kInputNames[] = {"delta"};
  static constexpr const char* kParameterNames[] = {"a"};
};
struct KinCoupledLayout {
  static constexpr int kNumStates = 4, kNumInputs = 2, kNumParameters = 0, kHorizon = 25;
  static constexpr const char* kStateNames[] = {"X", "Y", "psi", "v"};
  static constexpr const char* kInputNames[] = {"delta", "a"};
  static constexpr const char* kParameterNames[] = {""};
};
struct DynLatLayout {
  static constexpr int kNumStates = 6, kNumInputs = 1, kNumParameters = 1, kHorizon = 25;
  static constexpr const char* kStateNames[] = {"X", "Y", "psi", "vx", "vy", "r"};
  static constexpr const char* kInputNames[] = {"delta"};
  static constexpr const char* kParameterNames[] = {"a"};
};
// Like DynLat, but reset and to_string only as namespace functions (the emitted API's free
// functions), to exercise the adapter's fallback.
struct DynLatFree {
  using Base = Traits<DynLatLayout>;
  using Scalar = Base::Scalar;
  static constexpr int kNumStates = Base::kNumStates, kNumInputs = Base::kNumInputs;
  static constexpr int kNumParameters = Base::kNumParameters, kParameterSlots = Base::kParameterSlots;
  static constexpr int kHorizon = Base::kHorizon;
  static constexpr Scalar kSamplingTime = Base::kSamplingTime;
  static constexpr const char* const* kStateNames = Base::kStateNames;
  static constexpr const char* const* kInputNames = Base::kInputNames;
  static constexpr const char* const* kParameterNames = Base::kParameterNames;
  using Status = Base::Status;
  using Input = Base::Input;
  using Settings = Base::Settings;
  using Solution = Base::Solution;
  using Info = Base::Info;
  struct Workspace { Base::Workspace inner; int resets = 0; };
  static Settings default_settings() { return Base::default_settings(); }
  static Status solve(const Input& in, const Settings& s, Workspace& ws, Solution& sol, Info& info) {
    return Base::solve(in, s, ws.inner, sol, info);
  }
};
inline void reset(DynLatFree::Workspace& ws) { ++ws.resets; }

struct UnknownStateLayout {
  static constexpr int kNumStates = 4, kNumInputs = 1, kNumParameters = 0, kHorizon = 5;
  static constexpr const char* kStateNames[] = {"X", "Y", "psi", "omega"};
  static constexpr const char* kInputNames[] = {"delta"};
  static constexpr const char* kParameterNames[] = {""};
};

using KinLat = Traits<KinLatLayout>;
using KinCoupled = Traits<KinCoupledLayout>;
using DynLat = Traits<DynLatLayout>;
using UnknownState = Traits<UnknownStateLayout>;

}  // namespace fake
