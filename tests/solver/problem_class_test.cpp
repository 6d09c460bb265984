// The problem-class options (input-change cost S, the first-step rate row applied / free /
// soft, move blocking) against Ipopt on the textbook dense formulation of
// tests/solver/mpc_reference.h, on >= 200 random instances per solver, with the new terms and
// rows active; each problem also with the Riccati interior-point method (the *_ipm twins).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <type_traits>

#include "blocked_as_control_horizon.h"
#include "blocked_stages_ipm.h"
#include "rate_first_soft_ipm.h"
#ifdef MPCGEN_ALL_PROBLEM_CLASS_TWINS  // (a sanitizer build has two twins)
#include "blocked_change_cost_ipm.h"
#include "blocked_first_soft_ipm.h"
#include "change_cost_applied_ipm.h"
#include "change_cost_free_ipm.h"
#include "tracker_r0_ipm.h"
#endif
#include "blocked_change_cost.h"
#include "blocked_first_soft.h"
#include "blocked_stages.h"
#include "change_cost_applied.h"
#include "change_cost_free.h"
#include "mpc_reference.h"
#include "rate_first_soft.h"
#include "tracker_r0.h"
#include "tracker_r0_singular.h"
#include "test_instances.h"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using mpc_reference::FirstStep;
namespace ref = mpcgen::reference;

MatrixXd diagonal(std::initializer_list<double> values) {
  VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v(i++) = x;
  return v.asDiagonal();
}

// The problem each test description states (tests/solver/problems/*.yaml), written again here.
mpc_reference::Problem common_problem(int hp, int hc) {
  mpc_reference::Problem p;
  p.hp = hp;
  p.hc = hc;
  p.Q = diagonal({5, 5, 1, 1});
  p.R = diagonal({0.1, 0.2});
  p.P = diagonal({50, 50, 10, 10});
  p.u_lower = VectorXd::Constant(2, -1);
  p.u_upper = VectorXd::Constant(2, 1);
  p.rate = VectorXd::Constant(2, 0.3);
  return p;
}

template <class T>
mpc_reference::Problem problem_of();

template <>
mpc_reference::Problem problem_of<change_cost_applied::Traits>() {
  auto p = common_problem(12, 8);
  p.S = (MatrixXd(2, 2) << 2, 0.5, 0.5, 1).finished();
  return p;
}

template <>
mpc_reference::Problem problem_of<change_cost_free::Traits>() {
  auto p = common_problem(12, 8);
  p.S = diagonal({3, 1});
  p.S_from_applied = false;
  p.rate_first_step = FirstStep::kFree;
  return p;
}

template <>
mpc_reference::Problem problem_of<rate_first_soft::Traits>() {
  auto p = common_problem(12, 8);
  p.bounds_soft = true;
  p.bounds_penalty = {500, 10};
  p.rate_first_step = FirstStep::kSoft;
  p.first_step_penalty = {20, 5};
  return p;
}

// Move blocking: the blocks' stage counts, as horizon.blocks gives them.
template <>
mpc_reference::Problem problem_of<blocked_change_cost::Traits>() {
  auto p = common_problem(12, 5);
  p.blocks = {1, 1, 2, 3, 5};
  p.S = (MatrixXd(2, 2) << 2, 0.5, 0.5, 1).finished();
  return p;
}

template <>
mpc_reference::Problem problem_of<blocked_first_soft::Traits>() {
  auto p = common_problem(12, 3);
  p.blocks = {2, 3, 7};
  p.bounds_soft = true;
  p.bounds_penalty = {500, 10};
  p.rate_first_step = FirstStep::kSoft;
  p.first_step_penalty = {20, 5};
  return p;
}

// 4 stages of 0.1 s, then 8 of 0.3 s (Ts = 0.1 s); block b's rate row allows the change over
// the stage before its first stage s_b (one Ts from u_prev).
template <>
mpc_reference::Problem problem_of<blocked_stages::Traits>() {
  auto p = common_problem(12, 6);
  p.blocks = {1, 1, 2, 2, 3, 3};
  p.S = (MatrixXd(2, 2) << 2, 0.5, 0.5, 1).finished();
  const std::vector<double> dt = {0.1, 0.1, 0.1, 0.1, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3};
  for (double t : dt) p.stage_weights.push_back(t / 0.1);
  int first = 0;
  for (int length : p.blocks) {
    p.rate_scales.push_back(first == 0 ? 1.0 : dt[static_cast<std::size_t>(first - 1)] / 0.1);
    first += length;
  }
  return p;
}

template <>
mpc_reference::Problem problem_of<blocked_as_control_horizon::Traits>() {
  auto p = problem_of<change_cost_applied::Traits>();
  p.blocks = {1, 1, 1, 1, 1, 1, 1, 5};
  return p;
}

template <>
mpc_reference::Problem problem_of<tracker_r0::Traits>() {
  auto p = common_problem(12, 8);
  p.R = MatrixXd::Zero(2, 2);
  p.S = diagonal({0.5, 0.5});
  return p;
}

template <>
mpc_reference::Problem problem_of<tracker_r0_singular::Traits>() {
  auto p = common_problem(12, 12);
  p.Q = diagonal({5, 5, 0, 0});
  p.R = MatrixXd::Zero(2, 2);
  p.P = diagonal({50, 50, 0, 0});
  return p;
}

// The same problems solved by the Riccati interior-point method (solver.method, written at build
// time by cmake/description_variants.cmake).
#ifdef MPCGEN_ALL_PROBLEM_CLASS_TWINS
template <>
mpc_reference::Problem problem_of<change_cost_applied_ipm::Traits>() { return problem_of<change_cost_applied::Traits>(); }
template <>
mpc_reference::Problem problem_of<change_cost_free_ipm::Traits>() { return problem_of<change_cost_free::Traits>(); }
template <>
mpc_reference::Problem problem_of<tracker_r0_ipm::Traits>() { return problem_of<tracker_r0::Traits>(); }
template <>
mpc_reference::Problem problem_of<blocked_change_cost_ipm::Traits>() { return problem_of<blocked_change_cost::Traits>(); }
template <>
mpc_reference::Problem problem_of<blocked_first_soft_ipm::Traits>() { return problem_of<blocked_first_soft::Traits>(); }
#endif
template <>
mpc_reference::Problem problem_of<rate_first_soft_ipm::Traits>() { return problem_of<rate_first_soft::Traits>(); }
template <>
mpc_reference::Problem problem_of<blocked_stages_ipm::Traits>() { return problem_of<blocked_stages::Traits>(); }

// A perturbed planar double integrator per stage, a drifting reference, and a previous input
// far enough from the optimum that the first-step rows and the change cost matter. With
// `inputs_move_positions` false the inputs drive only the velocities (Euler), so the last input
// moves no weighted state of tracker_r0_singular.
template <class T>
mpc_reference::Data random_instance(std::mt19937& rng, typename T::Input& in, bool inputs_move_positions = true) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double ts = static_cast<double>(T::kSamplingTime);
  mpc_reference::Data d;
  for (int i = 0; i < T::kHorizon; ++i) {
    MatrixXd A = MatrixXd::Identity(4, 4);
    A(0, 2) = A(1, 3) = ts;
    A += 0.02 * MatrixXd::NullaryExpr(4, 4, [&]() { return unit(rng); });
    MatrixXd B(4, 2);
    B << 0.5 * ts * ts, 0, 0, 0.5 * ts * ts, ts, 0, 0, ts;
    B += 0.01 * MatrixXd::NullaryExpr(4, 2, [&]() { return unit(rng); });
    if (!inputs_move_positions) B.topRows(2).setZero();
    const VectorXd c = 0.01 * VectorXd::NullaryExpr(4, [&]() { return unit(rng); });
    d.A.push_back(A);
    d.B.push_back(B);
    d.c.push_back(c);
    for (int r = 0; r < 4; ++r) {
      for (int k = 0; k < 4; ++k) in.A[i][r][k] = A(r, k);
      for (int k = 0; k < 2; ++k) in.B[i][r][k] = B(r, k);
      in.c[i][r] = c(r);
    }
  }
  const double speed = unit(rng);
  for (int i = 0; i <= T::kHorizon; ++i) {
    VectorXd z(4);
    z << speed * ts * i + 0.3 * unit(rng), 0.5 * unit(rng), speed, 0;
    d.zref.push_back(z);
    for (int s = 0; s < 4; ++s) in.zref[i][s] = z(s);
    if (i < T::kHorizon) {
      VectorXd u = 0.2 * VectorXd::NullaryExpr(2, [&]() { return unit(rng); });
      d.uref.push_back(u);
      for (int q = 0; q < 2; ++q) in.uref[i][q] = u(q);
    }
  }
  d.x0 = d.zref[0] + VectorXd::NullaryExpr(4, [&]() { return 2 * unit(rng); });
  d.u_prev = 0.95 * VectorXd::NullaryExpr(2, [&]() { return unit(rng); });
  for (int s = 0; s < 4; ++s) in.x0[s] = d.x0(s);
  for (int q = 0; q < 2; ++q) in.u_prev[q] = d.u_prev(q);
  return d;
}

template <class T>
class ProblemClassTest : public ::testing::Test {};
using ProblemClassSolvers =
    ::testing::Types<change_cost_applied::Traits, change_cost_free::Traits, rate_first_soft::Traits, tracker_r0::Traits,
                     blocked_change_cost::Traits, blocked_first_soft::Traits, blocked_as_control_horizon::Traits,
                     blocked_stages::Traits, rate_first_soft_ipm::Traits, blocked_stages_ipm::Traits
#ifdef MPCGEN_ALL_PROBLEM_CLASS_TWINS
                     , change_cost_applied_ipm::Traits, change_cost_free_ipm::Traits, tracker_r0_ipm::Traits, blocked_change_cost_ipm::Traits, blocked_first_soft_ipm::Traits
#endif
                     >;
struct SolverName {
  template <class T>
  static std::string GetName(int) { return T::kName; }
};
TYPED_TEST_SUITE(ProblemClassTest, ProblemClassSolvers, SolverName);

TYPED_TEST(ProblemClassTest, SolutionsMatchIpoptOnTheDenseFormulation) {
  using T = TypeParam;
  const mpc_reference::Problem problem = problem_of<T>();
  std::mt19937 rng(7);
  static typename T::Workspace ws{};
  static typename T::Input in{};
  typename T::Solution sol{};
  typename T::Info info{};
  typename T::Settings settings = T::default_settings();
  const int kInstances = test_instances(200);
  int first_rate_active = 0, first_rate_exceeded = 0, changes_weighted = 0, most_proximal_steps = 0;
  int later_rate_active = 0, scaled_rate_active = 0, bound_active = 0;
  int second = 1;  // the first stage of control step 1 (of the second block)
  while (second < T::kHorizon && mpc_reference::control_step(problem, second) == 0) ++second;
  for (int trial = 0; trial < kInstances; ++trial) {
    const mpc_reference::Data data = random_instance<T>(rng, in);
    settings.warm_start = trial % 2 == 1;
    const auto status = T::solve(in, settings, ws, sol, info);
    ASSERT_EQ(status, T::Status::kOptimal) << "trial " << trial << ": " << T::to_string(status);
    if constexpr (std::is_same_v<T, tracker_r0::Traits>) {
      EXPECT_FALSE(info.hessian_singular) << "trial " << trial;
      // H is positive definite: the QP is solved as it stands, without proximal steps.
      EXPECT_EQ(info.proximal_steps, 0) << "trial " << trial;
      most_proximal_steps = std::max(most_proximal_steps, info.proximal_steps);
    }

    const mpc_reference::Reference reference = mpc_reference::build(problem, data);
    const ref::IpoptQpResult expected = ref::solve_with_ipopt(reference.qp, 1e-10);
    ASSERT_TRUE(expected.ok) << "Ipopt failed on trial " << trial;
    // Every stage's input is that of its control step (held after Hc, or over its block).
    for (int i = 0; i < T::kHorizon; ++i) {
      const int j = mpc_reference::control_step(problem, i);
      for (int q = 0; q < T::kNumInputs; ++q) {
        ASSERT_NEAR(sol.u[i][q], expected.x(j * T::kNumInputs + q), 1e-6) << "u_" << i << "[" << q << "], trial " << trial;
      }
    }
    for (int k = 0; k < reference.num_slacks; ++k) {
      EXPECT_NEAR(sol.slack[k], expected.x(reference.num_inputs + k), 1e-6) << "slack " << k << ", trial " << trial;
    }
    // The reported cost is the MPC cost of the problem definition at the solution.
    const double cost = mpc_reference::mpc_cost(problem, data, expected.x);
    EXPECT_NEAR(info.objective, cost, 1e-7 * (1 + std::fabs(cost))) << "trial " << trial;

    const double first_change = (VectorXd::Map(&sol.u[0][0], 2) - data.u_prev).cwiseAbs().maxCoeff();
    first_rate_active += std::fabs(first_change - 0.3) < 1e-7;
    first_rate_exceeded += first_change > 0.3 + 1e-6;
    changes_weighted += (VectorXd::Map(&sol.u[second][0], 2) - VectorXd::Map(&sol.u[0][0], 2)).norm() > 1e-3;
    for (int i = 1; i < T::kHorizon; ++i) {  // a rate row between two later steps at its limit
      const double change = (VectorXd::Map(&sol.u[i][0], 2) - VectorXd::Map(&sol.u[i - 1][0], 2)).cwiseAbs().maxCoeff();
      const int j = mpc_reference::control_step(problem, i);
      const bool active = j != mpc_reference::control_step(problem, i - 1) && std::fabs(change - 0.3 * mpc_reference::rate_scale(problem, j)) < 1e-7;
      later_rate_active += active;
      scaled_rate_active += active && mpc_reference::rate_scale(problem, j) > 1;
    }
    for (int i = 0; i < T::kHorizon; ++i) bound_active += std::fabs(VectorXd::Map(&sol.u[i][0], 2).cwiseAbs().maxCoeff() - 1) < 1e-7;
  }
  // Each option must show in the instances: an active first-step row (applied), a first step
  // beyond the limit (free, soft), and inputs that change.
  if (problem.rate_first_step == FirstStep::kApplied) EXPECT_GE(first_rate_active, kInstances / 10);
  if (problem.rate_first_step != FirstStep::kApplied) EXPECT_GE(first_rate_exceeded, kInstances / 10);
  EXPECT_GE(changes_weighted, kInstances / 10);
  if (!problem.blocks.empty()) {  // the blocked instances bind the bounds and the rows between blocks too
    EXPECT_GE(later_rate_active, kInstances / 10);
    if (!problem.bounds_soft) EXPECT_GE(bound_active, kInstances / 10);
    if (!problem.rate_scales.empty()) EXPECT_GE(scaled_rate_active, kInstances / 10) << "a rate row after a longer stage must bind";
  }
  std::printf("[ %s ] first-step rate active in %d, exceeded in %d of %d instances; a later rate row active %d times "
              "(%d after a longer stage), an input at its bound at %d stages; at most %d proximal steps\n",
              T::kName, first_rate_active, first_rate_exceeded, kInstances, later_rate_active, scaled_rate_active, bound_active,
              most_proximal_steps);
}

// Blocks of 1, ..., 1, Hp - Hc + 1 are horizon.control: Hc (the blocked solver and the
// control-horizon one agree on the same instances).
TEST(ProblemClassMoveBlocking, BlocksOfOneThenTheRestMatchTheControlHorizon) {
  using B = blocked_as_control_horizon::Traits;
  using C = change_cost_applied::Traits;
  static_assert(B::kHorizon == C::kHorizon && B::kControlHorizon == C::kControlHorizon && B::kNumVariables == C::kNumVariables);
  std::mt19937 rng_b(19), rng_c(19);
  static B::Workspace ws_b{};
  static C::Workspace ws_c{};
  static B::Input in_b{};
  static C::Input in_c{};
  B::Solution sol_b{};
  C::Solution sol_c{};
  B::Info info_b{};
  C::Info info_c{};
  for (int trial = 0; trial < test_instances(50); ++trial) {
    random_instance<B>(rng_b, in_b);
    random_instance<C>(rng_c, in_c);
    ASSERT_EQ(B::solve(in_b, B::default_settings(), ws_b, sol_b, info_b), B::Status::kOptimal) << "trial " << trial;
    ASSERT_EQ(C::solve(in_c, C::default_settings(), ws_c, sol_c, info_c), C::Status::kOptimal) << "trial " << trial;
    for (int i = 0; i < B::kHorizon; ++i) {
      for (int q = 0; q < B::kNumInputs; ++q) ASSERT_NEAR(sol_b.u[i][q], sol_c.u[i][q], 1e-9) << "u_" << i << ", trial " << trial;
    }
    EXPECT_NEAR(info_b.objective, info_c.objective, 1e-9 * (1 + std::fabs(info_c.objective))) << "trial " << trial;
  }
}

// Deadline mode on a blocked solver: the fallback (the previous plan shifted one stage, block b
// taking the input planned at its first stage + 1) holds one input per block within the hard
// bounds and the rate limits between blocks, like an optimal plan.
TEST(ProblemClassMoveBlocking, DeadlineFallbackHoldsEachBlockWithinBoundsAndRates) {
  using T = blocked_stages::Traits;
  const mpc_reference::Problem problem = problem_of<T>();
  std::mt19937 rng(23);
  static T::Workspace ws{};
  static T::Input in{};
  T::Solution sol{};
  T::Info info{};
  T::Settings settings = T::default_settings();
  int deadlines = 0;
  for (int trial = 0; trial < test_instances(100); ++trial) {
    random_instance<T>(rng, in);
    settings.deadline_changes = trial % 4 == 0 ? 0 : 1 + trial % 3;  // 0: an optimal solve, a plan for the next
    const auto status = T::solve(in, settings, ws, sol, info);
    ASSERT_TRUE(status == T::Status::kOptimal || status == T::Status::kDeadline) << "trial " << trial << ": " << T::to_string(status);
    deadlines += status == T::Status::kDeadline;
    for (int i = 0; i < T::kHorizon; ++i) {
      const int j = mpc_reference::control_step(problem, i);
      for (int q = 0; q < T::kNumInputs; ++q) {
        EXPECT_LE(std::fabs(sol.u[i][q]), 1 + 1e-9) << "u_" << i << ", trial " << trial;
        const double before = i > 0 ? sol.u[i - 1][q] : in.u_prev[q];
        const bool boundary = i == 0 || j != mpc_reference::control_step(problem, i - 1);
        if (boundary) EXPECT_LE(std::fabs(sol.u[i][q] - before), 0.3 * mpc_reference::rate_scale(problem, j) + 1e-9) << "u_" << i << ", trial " << trial;
        else EXPECT_NEAR(sol.u[i][q], before, 1e-12) << "u_" << i << " within its block, trial " << trial;
      }
    }
  }
  EXPECT_GE(deadlines, test_instances(100) / 2);
}

// With the first step free and no change cost on it, u_0 does not depend on u_prev at all.
TEST(ProblemClassFreeFirstStep, FirstInputIgnoresThePreviousInput) {
  using T = change_cost_free::Traits;
  std::mt19937 rng(11);
  static T::Workspace ws{};
  static T::Input in{};
  T::Solution a{}, b{};
  T::Info info{};
  random_instance<T>(rng, in);
  in.u_prev[0] = -1;
  ASSERT_EQ(T::solve(in, T::default_settings(), ws, a, info), T::Status::kOptimal);
  in.u_prev[0] = 1;
  ASSERT_EQ(T::solve(in, T::default_settings(), ws, b, info), T::Status::kOptimal);
  for (int j = 0; j < T::kHorizon; ++j) {
    for (int q = 0; q < T::kNumInputs; ++q) EXPECT_NEAR(a.u[j][q], b.u[j][q], 1e-12);
  }
}

// R = 0 with a singular Hessian: the regularised solver reaches Ipopt's optimal cost, reports that
// the solution may not be unique, and agrees on the inputs the cost determines (all but the last).
TEST(ProblemClassSemidefiniteR, SingularHessianMatchesIpoptOn200Instances) {
  using T = tracker_r0_singular::Traits;
  const mpc_reference::Problem problem = problem_of<T>();
  std::mt19937 rng(13);
  static T::Workspace ws{};
  static T::Input in{};
  T::Solution sol{};
  T::Info info{};
  T::Settings settings = T::default_settings();
  int most_steps = 0, bound_active = 0;
  for (int trial = 0; trial < test_instances(200); ++trial) {
    const mpc_reference::Data data = random_instance<T>(rng, in, false);
    settings.warm_start = trial % 2 == 1;
    ASSERT_EQ(T::solve(in, settings, ws, sol, info), T::Status::kOptimal) << "trial " << trial;
    EXPECT_TRUE(info.hessian_singular) << "trial " << trial;
    most_steps = std::max(most_steps, info.proximal_steps);

    const mpc_reference::Reference reference = mpc_reference::build(problem, data);
    const ref::IpoptQpResult expected = ref::solve_with_ipopt(reference.qp, 1e-10);
    ASSERT_TRUE(expected.ok) << "Ipopt failed on trial " << trial;
    VectorXd x(reference.num_inputs);
    for (int j = 0; j < T::kHorizon; ++j) {
      for (int q = 0; q < T::kNumInputs; ++q) x(j * T::kNumInputs + q) = sol.u[j][q];
    }
    const double cost = mpc_reference::mpc_cost(problem, data, x);
    const double best = mpc_reference::mpc_cost(problem, data, expected.x);
    EXPECT_NEAR(cost, best, 1e-8 * (1 + best)) << "trial " << trial;
    EXPECT_NEAR(info.objective, best, 1e-7 * (1 + best)) << "trial " << trial;
    for (int v = 0; v < reference.num_inputs - T::kNumInputs; ++v) {
      ASSERT_NEAR(x(v), expected.x(v), 1e-6) << "variable " << v << ", trial " << trial;
    }
    // Every constraint holds, the non-unique last input included.
    const VectorXd rows = reference.qp.A * x;
    for (int r = 0; r < rows.size(); ++r) {
      EXPECT_GE(rows(r), reference.qp.lbA(r) - 1e-8) << "row " << r << ", trial " << trial;
      EXPECT_LE(rows(r), reference.qp.ubA(r) + 1e-8) << "row " << r << ", trial " << trial;
    }
    EXPECT_LE(x.cwiseAbs().maxCoeff(), 1 + 1e-9) << "trial " << trial;
    bound_active += std::fabs(x.cwiseAbs().maxCoeff() - 1) < 1e-7;
  }
  EXPECT_GE(bound_active, test_instances(200) / 10);
  std::printf("[ tracker_r0_singular ] at most %d proximal steps, an input bound active in %d of %d instances\n",
              most_steps, bound_active, test_instances(200));
}

}  // namespace
