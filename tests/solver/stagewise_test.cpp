// The Riccati interior-point method (solver.method: riccati_interior_point) against the
// condensed dual active-set method on the same problems: each pair is a checked-in solver of
// generated/ and its twin written at build time by cmake/description_variants.cmake (same
// description, the other method). The condensed solvers agree with Ipopt (solver_ipopt_test);
// the problem-class twins are checked against Ipopt directly (problem_class_test). Also: the
// deadline fallback, and statuses for bad and infeasible problems.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <type_traits>

#include "dyn_coupled_hp25.h"
#include "dyn_coupled_hp25_ipm.h"
#include "dyn_coupled_hp25_row_soft.h"
#include "dyn_coupled_hp25_row_soft_ipm.h"
#include "dyn_coupled_hp25_runtime.h"
#include "dyn_coupled_hp25_runtime_ipm.h"
#include "dyn_coupled_hp25_shifted.h"
#include "dyn_coupled_hp25_shifted_ipm.h"
#include "dyn_lat_hp25_free.h"
#include "dyn_lat_hp25_free_ipm.h"
#include "kin_coupled_hp25.h"
#include "kin_coupled_hp25_ipm.h"
#include "kin_lat_hp25_float.h"
#include "kin_lat_hp25_float_ipm.h"
#include "kin_lat_hp25_riccati.h"
#include "kin_lat_hp25_riccati_ipm.h"
#include "mpcbench/twin_input.h"
#include "scenario.h"
#include "test_instances.h"

namespace {

template <class C, class S>
struct Pair {
  using Condensed = C;
  using Stagewise = S;
};

// A solver that linearises at its last solution (solver.linearization: shifted) carries the point
// in its workspace; the twin is given the condensed solver's point, so that both solve one QP.
template <class W, class = void>
struct HasLinearizationPoint : std::false_type {};
template <class W>
struct HasLinearizationPoint<W, std::void_t<decltype(W::has_linearization_point)>> : std::true_type {};

template <class To, class From>
void copy_linearization_point(const From& from, To& to) {
  if constexpr (HasLinearizationPoint<From>::value) {
    static_assert(sizeof(from.linearization_z) == sizeof(to.linearization_z) && sizeof(from.linearization_u) == sizeof(to.linearization_u));
    std::memcpy(to.linearization_z, from.linearization_z, sizeof to.linearization_z);
    std::memcpy(to.linearization_u, from.linearization_u, sizeof to.linearization_u);
    to.has_linearization_point = from.has_linearization_point;
  }
}

template <class P>
class StagewiseTwinTest : public ::testing::Test {};
using Twins = ::testing::Types<Pair<dyn_coupled_hp25::Traits, dyn_coupled_hp25_ipm::Traits>,
                               Pair<dyn_coupled_hp25_row_soft::Traits, dyn_coupled_hp25_row_soft_ipm::Traits>,
                               Pair<dyn_coupled_hp25_runtime::Traits, dyn_coupled_hp25_runtime_ipm::Traits>,
                               Pair<dyn_coupled_hp25_shifted::Traits, dyn_coupled_hp25_shifted_ipm::Traits>,
                               Pair<dyn_lat_hp25_free::Traits, dyn_lat_hp25_free_ipm::Traits>,
                               Pair<kin_coupled_hp25::Traits, kin_coupled_hp25_ipm::Traits>,
                               Pair<kin_lat_hp25_riccati::Traits, kin_lat_hp25_riccati_ipm::Traits>,
                               Pair<kin_lat_hp25_float::Traits, kin_lat_hp25_float_ipm::Traits>>;
struct TwinName {
  template <class P>
  static std::string GetName(int) { return P::Stagewise::kName; }
};
TYPED_TEST_SUITE(StagewiseTwinTest, Twins, TwinName);

// Same plan, cost and soft-set slacks as the condensed method, on instances that push the input
// bounds, the rates and the tube active; a closed loop of solves for the shifted linearisation.
TYPED_TEST(StagewiseTwinTest, PlansMatchTheCondensedMethod) {
  using C = typename TypeParam::Condensed;
  using S = typename TypeParam::Stagewise;
  static_assert(S::kStagewiseMethod && !C::kStagewiseMethod, "a condensed solver and its stage-wise twin");
  // Double: the interior point's active-set polish gives the condensed method's solution to
  // rounding level (largest seen 8.4e-10 on dyn_coupled_hp25, whose tube rows are the worst
  // conditioned; 5e-9 leaves room for another compiler's rounding). Float: no polish, and
  // an interior point stops about sqrt(eps) from the active bounds: within 1e-2 of the float
  // condensed method, whose own error is 1e-4 (embed.FloatAgreement).
  constexpr bool single = sizeof(typename S::Scalar) < sizeof(double);
  const double tolerance = single ? 1e-2 : 5e-9;
  static typename C::Workspace cws{};
  static typename S::Workspace sws{};
  static typename S::Input sin{};
  typename C::Solution csol{};
  typename S::Solution ssol{};
  typename C::Info cinfo{};
  typename S::Info sinfo{};
  C::reset(cws);
  S::reset(sws);
  std::mt19937 rng(3);
  int compared = 0, most_iterations = 0, slack_positive = 0;
  double largest_difference = 0;  // |Δu| / max(1, max |u|), the quantity the tolerance bounds
  for (int trial = 0; trial < test_instances(100); ++trial) {
    scenario::Builder<C> b;
    b.build(rng);
    mpcbench::copy_twin_input(b.input, sin);
    copy_linearization_point(cws, sws);
    const auto cstatus = C::solve(b.input, C::default_settings(), cws, csol, cinfo);
    const auto sstatus = S::solve(sin, S::default_settings(), sws, ssol, sinfo);
    if (cstatus != C::Status::kOptimal) continue;  // compared where the reference is optimal
    ASSERT_EQ(sstatus, S::Status::kOptimal) << "trial " << trial << ": " << S::to_string(sstatus);
    ++compared;
    const double objective = static_cast<double>(cinfo.objective);
    EXPECT_NEAR(sinfo.objective, objective, (single ? 1e-3 : 1e-10) * (1 + std::fabs(objective))) << "trial " << trial;
    most_iterations = std::max(most_iterations, sinfo.iterations);
    double scale = 1;
    for (int i = 0; i < C::kHorizon; ++i)
      for (int q = 0; q < C::kNumInputs; ++q) scale = std::max(scale, std::fabs(static_cast<double>(csol.u[i][q])));
    for (int i = 0; i < C::kHorizon; ++i) {
      for (int q = 0; q < C::kNumInputs; ++q) {
        ASSERT_NEAR(ssol.u[i][q], csol.u[i][q], tolerance * scale) << "u_" << i << "[" << q << "], trial " << trial;
        largest_difference = std::max(largest_difference, std::fabs(static_cast<double>(ssol.u[i][q] - csol.u[i][q])) / scale);
      }
    }
    for (int i = 0; i <= C::kHorizon; ++i) {
      for (int s = 0; s < C::kNumStates; ++s) {
        ASSERT_NEAR(ssol.z[i][s], csol.z[i][s], tolerance * (1 + std::fabs(static_cast<double>(csol.z[i][s]))))
            << "z_" << i << "[" << s << "], trial " << trial;
      }
    }
    for (int k = 0; k < C::kNumSoftSets; ++k) {
      EXPECT_NEAR(ssol.slack[k], csol.slack[k], tolerance * (1 + std::fabs(static_cast<double>(csol.slack[k])))) << "slack " << k;
      slack_positive += csol.slack[k] > 1e-6;
    }
  }
  // (The float condensed solver reaches its tolerance on fewer of these hard instances.)
  EXPECT_GE(compared, test_instances(100) * (single ? 1 : 3) / (single ? 2 : 4));
  std::printf("[ %s ] %d instances compared, largest scaled |du| %.1e, at most %d interior-point iterations, a soft set "
              "violated in %d\n", S::kName, compared, largest_difference, most_iterations, slack_positive);
}

// Deadline mode: the fallback plan holds the hard input bounds and rates like an optimal plan.
TEST(StagewiseDeadline, FallbackHoldsTheInputBoundsAndRates) {
  using T = dyn_coupled_hp25_ipm::Traits;
  static T::Workspace ws{};
  T::Solution sol{};
  T::Info info{};
  T::reset(ws);
  std::mt19937 rng(9);
  scenario::Knobs knobs;
  knobs.max_previous_input_offset = 0.005;  // within one step's rate of the reference: every QP is feasible
  int deadlines = 0;
  const double rate = 40.0 * M_PI / 180.0 * static_cast<double>(T::kSamplingTime);  // delta: 40 deg/s
  for (int trial = 0; trial < test_instances(40); ++trial) {
    scenario::Builder<T> b;
    b.build(rng, knobs);
    T::Settings settings = T::default_settings();
    settings.deadline_changes = trial % 4 == 0 ? 0 : 2;  // 0: an optimal solve, a plan for the next
    const auto status = T::solve(b.input, settings, ws, sol, info);
    ASSERT_TRUE(status == T::Status::kOptimal || status == T::Status::kDeadline) << T::to_string(status);
    deadlines += status == T::Status::kDeadline;
    for (int i = 0; i < T::kHorizon; ++i) {
      EXPECT_LE(std::fabs(sol.u[i][0]), 45.0 * M_PI / 180.0 + 1e-9) << "delta_" << i;
      EXPECT_GE(sol.u[i][1], -5 - 1e-9) << "a_" << i;
      EXPECT_LE(sol.u[i][1], 1 + 1e-9) << "a_" << i;
      const double before = i > 0 ? sol.u[i - 1][0] : b.input.u_prev[0];
      EXPECT_LE(std::fabs(sol.u[i][0] - before), rate + 1e-9) << "delta_" << i << " - delta_" << i - 1;
    }
  }
  EXPECT_GE(deadlines, test_instances(40) / 2);
}

// The warm start (Settings::warm_start): the same QP again is answered by its own active set with
// no interior-point iteration and the same plan; reset() and warm_start = false leave the
// interior point alone.
TEST(StagewiseWarmStart, SameQpAnsweredByItsSetResetAndSettingForgetIt) {
  using T = dyn_coupled_hp25_ipm::Traits;
  static T::Workspace ws{};
  T::Solution first{}, again{};
  T::Info info{};
  T::reset(ws);
  std::mt19937 rng(12);
  scenario::Knobs knobs;
  knobs.max_previous_input_offset = 0.005;
  int compared = 0;
  for (int trial = 0; trial < test_instances(10); ++trial) {
    scenario::Builder<T> b;
    b.build(rng, knobs);
    T::Settings settings = T::default_settings();
    ASSERT_TRUE(settings.warm_start) << "examples/thesis/dyn_coupled_hp25.yaml asks for it";
    T::reset(ws);
    EXPECT_FALSE(ws.ocp_workspace.has_warm);
    if (T::solve(b.input, settings, ws, first, info) != T::Status::kOptimal) continue;
    ++compared;
    EXPECT_EQ(ws.ocp_result.warm_rounds, 0) << "nothing kept after reset()";
    EXPECT_GT(info.iterations, 0);
    ASSERT_TRUE(ws.ocp_workspace.has_warm);
    ASSERT_EQ(T::solve(b.input, settings, ws, again, info), T::Status::kOptimal);
    EXPECT_TRUE(ws.ocp_result.warm) << "trial " << trial << ": the QP's own active set did not answer it";
    EXPECT_EQ(ws.ocp_result.warm_rounds, 1) << "trial " << trial;
    EXPECT_EQ(info.iterations, 0) << "trial " << trial;
    for (int i = 0; i < T::kHorizon; ++i)
      for (int q = 0; q < T::kNumInputs; ++q)
        EXPECT_NEAR(again.u[i][q], first.u[i][q], 1e-9 * (1 + std::fabs(first.u[i][q]))) << "u_" << i << "[" << q << "]";
    settings.warm_start = false;
    ASSERT_EQ(T::solve(b.input, settings, ws, again, info), T::Status::kOptimal);
    EXPECT_EQ(ws.ocp_result.warm_rounds, 0) << "warm_start = false tried the kept set";
    EXPECT_GT(info.iterations, 0);
  }
  EXPECT_GE(compared, test_instances(10) / 2);
}

// Bad input is refused before the QP; a hard rate row the previous input cannot meet within the
// input bounds leaves an infeasible QP, which must not be reported optimal.
TEST(StagewiseStatus, BadInputAndInfeasibleRows) {
  using T = dyn_coupled_hp25_ipm::Traits;
  static T::Workspace ws{};
  T::Solution sol{};
  T::Info info{};
  T::reset(ws);
  std::mt19937 rng(2);
  scenario::Builder<T> b;
  b.build(rng);
  b.input.x0[0] = NAN;
  EXPECT_EQ(T::solve(b.input, T::default_settings(), ws, sol, info), T::Status::kInvalidInput);
  b.build(rng);
  b.input.u_prev[0] = 2.0;  // 115 deg: the bound 45 deg is 70 deg away, the rate allows 0.4 deg per step
  const auto status = T::solve(b.input, T::default_settings(), ws, sol, info);
  EXPECT_NE(status, T::Status::kOptimal) << T::to_string(status);
  EXPECT_TRUE(status == T::Status::kInfeasible || status == T::Status::kMaxIterations) << T::to_string(status);
}

}  // namespace
