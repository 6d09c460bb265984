// General stage rows (constraints.general) and the rows on z_Hp (constraints.terminal_bounds,
// terminal_general, terminal_equality) against Ipopt on the textbook dense formulation of
// tests/solver/mpc_reference.h, on >= 200 random instances per solver with the rows active, with
// both QP methods (the *_ipm twins: solver.method riccati_interior_point); and the bad data that
// must give Status::kInvalidInput.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "general_rows.h"
#include "general_rows_blocked.h"
#include "general_rows_blocked_ipm.h"
#include "general_rows_ipm.h"
#include "mpc_reference.h"
#include "soft_rows.h"
#include "soft_rows_ipm.h"
#include "soft_rows_per_row.h"
#include "soft_rows_per_row_ipm.h"
#include "terminal_rows.h"
#include "terminal_rows_ipm.h"
#include "test_instances.h"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
namespace ref = mpcgen::reference;

MatrixXd diagonal(std::initializer_list<double> values) {
  VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v(i++) = x;
  return v.asDiagonal();
}

// The problems of tests/solver/problems/{general_rows,general_rows_blocked,terminal_rows,soft_rows,soft_rows_per_row}.yaml,
// written again.
mpc_reference::Problem base_problem(int hp, int hc, double u_limit) {
  mpc_reference::Problem p;
  p.hp = hp;
  p.hc = hc;
  p.Q = diagonal({5, 5, 1, 1});
  p.R = diagonal({0.1, 0.2});
  p.P = diagonal({50, 50, 10, 10});
  p.u_lower = VectorXd::Constant(2, -u_limit);
  p.u_upper = VectorXd::Constant(2, u_limit);
  return p;
}

// Which of the problems a solver solves (a condensed solver and its stage-wise twin solve the same).
enum class Problem { kGeneral, kGeneralBlocked, kTerminal, kSoft, kSoftPerRow };
template <class T>
constexpr Problem kProblem = Problem::kGeneral;
// A solver and its stage-wise twin (namespace <name>_ipm) solve the same problem.
#define CONSTRAINT_ROWS_PROBLEM(name, problem)                                \
  template <>                                                                 \
  constexpr Problem kProblem<name::Traits> = Problem::problem;                \
  template <>                                                                 \
  constexpr Problem kProblem<name##_ipm::Traits> = Problem::problem;
CONSTRAINT_ROWS_PROBLEM(general_rows_blocked, kGeneralBlocked)
CONSTRAINT_ROWS_PROBLEM(terminal_rows, kTerminal)
CONSTRAINT_ROWS_PROBLEM(soft_rows, kSoft)
CONSTRAINT_ROWS_PROBLEM(soft_rows_per_row, kSoftPerRow)
#undef CONSTRAINT_ROWS_PROBLEM

mpc_reference::Problem problem_of(Problem which) {
  switch (which) {
    case Problem::kGeneral: {
      auto p = base_problem(12, 8, 1);
      p.rate = VectorXd::Constant(2, 0.3);
      p.row_has_inputs = {false, true, true};  // lane, friction, braking
      return p;
    }
    case Problem::kGeneralBlocked: {
      auto p = problem_of(Problem::kGeneral);
      p.hc = 4;
      p.blocks = {1, 2, 4, 5};
      return p;
    }
    case Problem::kTerminal: {
      auto p = base_problem(12, 8, 3);
      p.terminal_box_states = {0};
      p.terminal_box_lower = VectorXd::Constant(1, -0.4);
      p.terminal_box_upper = VectorXd::Constant(1, 0.6);
      p.terminal_rows = 1;
      p.terminal_equal_states = {2, 3};
      return p;
    }
    case Problem::kSoft: {
      auto p = base_problem(10, 10, 1);
      p.row_has_inputs = {false, true};  // corridor, push
      p.general_soft = true;
      p.general_penalty = {50, 5};
      p.terminal_rows = 1;
      p.terminal_rows_soft = true;
      p.terminal_rows_penalty = {30, 3};
      p.terminal_equal_states = {0, 1};
      p.terminal_equal_soft = true;
      p.terminal_equal_penalty = {40, 10};
      return p;
    }
    case Problem::kSoftPerRow: {  // soft_rows.yaml with each set soft per row (exact L1, no quadratic term)
      auto p = problem_of(Problem::kSoft);
      p.general_penalty = {50, 0, true};
      p.terminal_rows_penalty = {30, 0, true};
      p.terminal_equal_penalty = {40, 0, true};
      return p;
    }
  }
  return {};
}

template <class T>
mpc_reference::Problem problem_of() { return problem_of(kProblem<T>); }

template <class T>
constexpr bool kSoftProblem = kProblem<T> == Problem::kSoft || kProblem<T> == Problem::kSoftPerRow;
template <class T>
constexpr bool kGeneralOnly = kProblem<T> == Problem::kGeneral || kProblem<T> == Problem::kGeneralBlocked;

constexpr double kNone = 1e20;

// A random instance whose hard rows hold along a random plan that meets the input bounds and
// rates (so it is feasible), with bounds placed close to that plan so that they bind.
template <class T>
mpc_reference::Data random_instance(std::mt19937& rng, typename T::Input& in, const mpc_reference::Problem& p) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0), fraction(0.0, 1.0);
  const double ts = static_cast<double>(T::kSamplingTime);
  const int hp = T::kHorizon, nx = 4, nu = 2;
  mpc_reference::Data d;
  for (int i = 0; i < hp; ++i) {
    MatrixXd A = MatrixXd::Identity(nx, nx);
    A(0, 2) = A(1, 3) = ts;
    A += 0.02 * MatrixXd::NullaryExpr(nx, nx, [&]() { return unit(rng); });
    MatrixXd B(nx, nu);
    B << 0.5 * ts * ts, 0, 0, 0.5 * ts * ts, ts, 0, 0, ts;
    B += 0.01 * MatrixXd::NullaryExpr(nx, nu, [&]() { return unit(rng); });
    d.A.push_back(A);
    d.B.push_back(B);
    d.c.push_back(0.01 * VectorXd::NullaryExpr(nx, [&]() { return unit(rng); }));
  }
  const double speed = unit(rng);
  for (int i = 0; i <= hp; ++i) {
    VectorXd z(nx);
    z << speed * ts * i + 0.3 * unit(rng), 0.5 * unit(rng), speed, 0;
    d.zref.push_back(z);
    if (i < hp) d.uref.push_back(0.2 * VectorXd::NullaryExpr(nu, [&]() { return unit(rng); }));
  }
  d.x0 = d.zref[0] + VectorXd::NullaryExpr(nx, [&]() { return 0.5 * unit(rng); });
  d.u_prev = 0.9 * VectorXd::NullaryExpr(nu, [&]() { return unit(rng); });

  // The plan: inputs within the bounds and (with margin) the rates, held after Hc (or over a block).
  const double limit = p.u_upper(0), rate = p.rate.size() > 0 ? 0.9 * p.rate(0) : 2 * limit;
  std::vector<VectorXd> u_plan, z_plan{d.x0};
  VectorXd last = d.u_prev;
  for (int i = 0; i < hp; ++i) {
    if (i == 0 || mpc_reference::control_step(p, i) != mpc_reference::control_step(p, i - 1)) {
      VectorXd u = last + rate * VectorXd::NullaryExpr(nu, [&]() { return unit(rng); });
      last = u.cwiseMax(-0.9 * limit).cwiseMin(0.9 * limit);
    }
    u_plan.push_back(last);
  }
  for (int i = 0; i < hp; ++i) {
    if (i == hp - 1 && !p.terminal_box_states.empty()) {  // place z_Hp[x] inside the terminal box
      const double x = d.A[static_cast<std::size_t>(i)].row(0).dot(z_plan.back()) + d.B[static_cast<std::size_t>(i)].row(0).dot(u_plan.back());
      d.c[static_cast<std::size_t>(i)](0) = -0.3 + 0.8 * fraction(rng) - x;
    }
    const std::size_t s = static_cast<std::size_t>(i);
    z_plan.push_back(d.A[s] * z_plan.back() + d.B[s] * u_plan[s] + d.c[s]);
  }

  // General rows: random coefficients in the declared pattern, bounds near the plan's values
  // (hard rows hold there; soft rows may be violated by it).
  const int rows = static_cast<int>(p.row_has_inputs.size());
  for (int i = 0; i < hp; ++i) {
    MatrixXd C = MatrixXd::Zero(rows, nx), D = MatrixXd::Zero(rows, nu);
    VectorXd lower = VectorXd::Constant(rows, -kNone), upper = VectorXd::Constant(rows, kNone);
    const double angle = 3.2 * unit(rng), other = 3.2 * unit(rng);
    if (rows == 3) {  // general_rows: lane (x, y), friction (ax, ay), braking (vy, ay)
      C(0, 0) = std::cos(angle);
      C(0, 1) = std::sin(angle);
      D(1, 0) = std::cos(other);
      D(1, 1) = std::sin(other);
      C(2, 3) = 1;
      D(2, 1) = 0.5 + 0.5 * fraction(rng);
    } else if (rows == 2) {  // soft_rows: corridor (x, y), push (vx, ax)
      C(0, 0) = std::cos(angle);
      C(0, 1) = std::sin(angle);
      C(1, 2) = 1;
      D(1, 0) = 0.2 + 0.3 * fraction(rng);
    }
    const VectorXd value = C * z_plan[static_cast<std::size_t>(i)] + D * u_plan[static_cast<std::size_t>(i)];
    if (rows == 3) {
      upper(0) = value(0) + 0.05 * fraction(rng);
      lower(1) = value(1) - 0.05 * fraction(rng);
      upper(1) = value(1) + 0.05 * fraction(rng);
      lower(2) = value(2) - 0.05 * fraction(rng);
    } else if (rows == 2) {
      lower(0) = value(0) - 0.3 * fraction(rng);
      upper(0) = std::max(lower(0), value(0) + 0.1 * unit(rng) + 0.05);
      upper(1) = value(1) - 0.1 * fraction(rng);
    }
    d.C.push_back(C);
    d.D.push_back(D);
    d.lower.push_back(lower);
    d.upper.push_back(upper);
  }
  const VectorXd& end = z_plan.back();
  if (p.terminal_rows > 0) {
    d.terminal_C = MatrixXd::Zero(1, nx);
    d.terminal_lower = VectorXd::Constant(1, -kNone);
    d.terminal_upper = VectorXd::Constant(1, kNone);
    if (p.terminal_rows_soft) {  // soft_rows: heading (vx, vy), two-sided
      d.terminal_C(0, 2) = unit(rng);
      d.terminal_C(0, 3) = unit(rng);
      const double v = d.terminal_C.row(0).dot(end);
      d.terminal_lower(0) = v - 0.2 * fraction(rng);
      d.terminal_upper(0) = v + 0.1 * unit(rng);
      if (d.terminal_upper(0) < d.terminal_lower(0)) d.terminal_upper(0) = d.terminal_lower(0);
    } else {  // terminal_rows: stop_line (x, vx), upper only
      d.terminal_C(0, 0) = 1;
      d.terminal_C(0, 2) = 0.2 + 0.5 * fraction(rng);
      d.terminal_upper(0) = d.terminal_C.row(0).dot(end) + 0.05 * fraction(rng);
    }
  }
  if (!p.terminal_equal_states.empty()) {
    if (p.terminal_equal_soft) {
      d.terminal_target = d.zref[static_cast<std::size_t>(hp)] + VectorXd::NullaryExpr(nx, [&]() { return 0.5 * unit(rng); });
    } else {
      for (int s : p.terminal_equal_states) d.zref[static_cast<std::size_t>(hp)](s) = end(s);  // reachable by the plan
    }
  }

  // The same instance in the emitted Input.
  for (int i = 0; i < hp; ++i) {
    const std::size_t s = static_cast<std::size_t>(i);
    for (int r = 0; r < nx; ++r) {
      for (int k = 0; k < nx; ++k) in.A[i][r][k] = d.A[s](r, k);
      for (int k = 0; k < nu; ++k) in.B[i][r][k] = d.B[s](r, k);
      in.c[i][r] = d.c[s](r);
    }
    for (int q = 0; q < nu; ++q) in.uref[i][q] = d.uref[s](q);
  }
  for (int i = 0; i <= hp; ++i) {
    for (int s = 0; s < nx; ++s) in.zref[i][s] = d.zref[static_cast<std::size_t>(i)](s);
  }
  for (int s = 0; s < nx; ++s) in.x0[s] = d.x0(s);
  for (int q = 0; q < nu; ++q) in.u_prev[q] = d.u_prev(q);
  if constexpr (kProblem<T> != Problem::kTerminal) {
    for (int i = 0; i < hp; ++i) {
      for (int r = 0; r < rows; ++r) {
        const std::size_t s = static_cast<std::size_t>(i);
        for (int k = 0; k < nx; ++k) in.general_C[i][r][k] = d.C[s](r, k);
        for (int k = 0; k < nu; ++k) in.general_D[i][r][k] = d.D[s](r, k);
        in.general_lower[i][r] = d.lower[s](r);
        in.general_upper[i][r] = d.upper[s](r);
      }
    }
  }
  if constexpr (!kGeneralOnly<T>) {
    for (int k = 0; k < nx; ++k) in.terminal_C[0][k] = d.terminal_C(0, k);
    in.terminal_lower[0] = d.terminal_lower(0);
    in.terminal_upper[0] = d.terminal_upper(0);
  }
  if constexpr (kSoftProblem<T>) {
    for (int s = 0; s < nx; ++s) in.terminal_target[s] = d.terminal_target(s);
  }
  return d;
}

// How many rows of the reference QP are active (or, soft, violated) at x.
int binding_rows(const ref::DenseQp& qp, const VectorXd& x, int first_row) {
  int count = 0;
  const VectorXd values = qp.A * x;
  for (int r = first_row; r < values.size(); ++r) {
    count += (qp.lbA(r) > -kNone / 2 && values(r) < qp.lbA(r) + 1e-7) || (qp.ubA(r) < kNone / 2 && values(r) > qp.ubA(r) - 1e-7);
  }
  return count;
}

template <class T>
class ConstraintRowsTest : public ::testing::Test {};
using ConstraintRowsSolvers =
    ::testing::Types<general_rows::Traits, general_rows_blocked::Traits, terminal_rows::Traits, soft_rows::Traits,
                     soft_rows_per_row::Traits, general_rows_ipm::Traits, general_rows_blocked_ipm::Traits,
                     terminal_rows_ipm::Traits, soft_rows_ipm::Traits, soft_rows_per_row_ipm::Traits>;
struct SolverName {
  template <class T>
  static std::string GetName(int) { return T::kName; }
};
TYPED_TEST_SUITE(ConstraintRowsTest, ConstraintRowsSolvers, SolverName);

TYPED_TEST(ConstraintRowsTest, SolutionsMatchIpoptOnTheDenseFormulation) {
  using T = TypeParam;
  const mpc_reference::Problem problem = problem_of<T>();
  std::mt19937 rng(17);
  static typename T::Workspace ws{};
  static typename T::Input in{};
  typename T::Solution sol{};
  typename T::Info info{};
  typename T::Settings settings = T::default_settings();
  const int kInstances = test_instances(200);
  // Per-row soft sets make the cost piecewise linear along the rows: where the polish cannot
  // certify the stage-wise method's iterate (KKT error 1e-9, objective within 3e-10 of Ipopt's),
  // its plan is determined to a few 1e-6 only (8.3e-6 at most seen in 200 instances).
  const double plan_tolerance = T::kStagewiseMethod && kProblem<T> == Problem::kSoftPerRow ? 2e-5 : 1e-6;
  double largest_difference = 0;
  int binding = 0, most_binding = 0, slack_positive = 0;
  for (int trial = 0; trial < kInstances; ++trial) {
    const mpc_reference::Data data = random_instance<T>(rng, in, problem);
    settings.warm_start = trial % 2 == 1;
    const auto status = T::solve(in, settings, ws, sol, info);
    ASSERT_EQ(status, T::Status::kOptimal) << "trial " << trial << ": " << T::to_string(status);

    const mpc_reference::Reference reference = mpc_reference::build(problem, data);
    const ref::IpoptQpResult expected = ref::solve_with_ipopt(reference.qp, 1e-10);
    ASSERT_TRUE(expected.ok) << "Ipopt failed on trial " << trial;
    for (int i = 0; i < T::kHorizon; ++i) {  // each stage's input is its control step's
      const int j = mpc_reference::control_step(problem, i);
      for (int q = 0; q < T::kNumInputs; ++q) {
        ASSERT_NEAR(sol.u[i][q], expected.x(j * T::kNumInputs + q), plan_tolerance) << "u_" << i << "[" << q << "], trial " << trial;
        largest_difference = std::max(largest_difference, std::fabs(sol.u[i][q] - expected.x(j * T::kNumInputs + q)));
      }
    }
    for (int k = 0; k < reference.num_slacks; ++k) {
      EXPECT_NEAR(sol.slack[k], expected.x(reference.num_inputs + k), plan_tolerance) << "slack " << k << ", trial " << trial;
      slack_positive += sol.slack[k] > 1e-6;
    }
    // Per row: Solution::slack[set] is the largest violation of the set's rows.
    double elastic_cost = 0;
    std::vector<double> largest(static_cast<std::size_t>(T::kNumSoftSets > 0 ? T::kNumSoftSets : 1), 0.0);
    for (const auto& e : reference.elastic) {
      const double v = std::max(0.0, expected.x(e.variable));
      elastic_cost += e.penalty * v;
      largest[static_cast<std::size_t>(e.soft_set)] = std::max(largest[static_cast<std::size_t>(e.soft_set)], v);
    }
    if (!reference.elastic.empty()) {
      for (int k = 0; k < T::kNumSoftSets; ++k) {
        EXPECT_NEAR(sol.slack[k], largest[static_cast<std::size_t>(k)], plan_tolerance) << "set " << k << ", trial " << trial;
        slack_positive += sol.slack[k] > 1e-6;
      }
    }
    const double cost = mpc_reference::mpc_cost(problem, data, expected.x) + elastic_cost;
    EXPECT_NEAR(info.objective, cost, 1e-7 * (1 + std::fabs(cost))) << "trial " << trial;
    // Rows of the new sets that bind at the optimum (the rate rows come first in the reference).
    const int rate_rows = problem.rate.size() > 0 ? problem.hc * T::kNumInputs : 0;
    const int count = binding_rows(reference.qp, expected.x, rate_rows);
    binding += count > 0;
    most_binding = std::max(most_binding, count);
  }
  EXPECT_GE(binding, kInstances / 2) << "the new rows must bind in most instances";
  if (kSoftProblem<T>) EXPECT_GE(slack_positive, kInstances / 10);
  std::printf("[ %s ] new rows binding in %d of %d instances (at most %d rows), positive slacks %d, largest |u - u_ipopt| %.1e\n",
              T::kName, binding, kInstances, most_binding, slack_positive, largest_difference);
}

// Bad run-time data: kInvalidInput, and the solve holds the previous input.
template <class T, class Corrupt>
void expect_invalid(Corrupt corrupt, const char* what) {
  std::mt19937 rng(3);
  static typename T::Workspace ws{};
  static typename T::Input in{};
  typename T::Solution sol{};
  typename T::Info info{};
  random_instance<T>(rng, in, problem_of<T>());
  ASSERT_EQ(T::solve(in, T::default_settings(), ws, sol, info), T::Status::kOptimal) << what;
  corrupt(in);
  EXPECT_EQ(T::solve(in, T::default_settings(), ws, sol, info), T::Status::kInvalidInput) << what;
  EXPECT_EQ(T::check_input(in), T::Status::kInvalidInput) << what;
  EXPECT_EQ(sol.u[0][0], in.u_prev[0]) << what;
}

TEST(ConstraintRowsBadData, GeneralRowsGiveInvalidInput) {
  using T = general_rows::Traits;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_invalid<T>([&](T::Input& in) { in.general_C[3][general_rows::general_row::lane][general_rows::state::x] = nan; }, "NaN in C");
  expect_invalid<T>([&](T::Input& in) { in.general_D[0][general_rows::general_row::friction][general_rows::input::ay] = INFINITY; },
                    "Inf in D");
  expect_invalid<T>([&](T::Input& in) { in.general_C[2][general_rows::general_row::lane][general_rows::state::vx] = 0.5; },
                    "a nonzero C entry outside the declared pattern");
  expect_invalid<T>([&](T::Input& in) { in.general_D[5][general_rows::general_row::braking][general_rows::input::ax] = 1; },
                    "a nonzero D entry outside the declared pattern");
  expect_invalid<T>([&](T::Input& in) {
    in.general_lower[4][general_rows::general_row::friction] = 0.5;
    in.general_upper[4][general_rows::general_row::friction] = 0.4;
  }, "lower > upper");
  expect_invalid<T>([&](T::Input& in) { in.general_upper[7][general_rows::general_row::lane] = nan; }, "NaN bound");
}

// The stage-wise method checks the same data (one check_input for both methods).
TEST(ConstraintRowsBadData, StagewiseRowsGiveInvalidInput) {
  using T = general_rows_ipm::Traits;
  expect_invalid<T>([&](T::Input& in) { in.general_C[2][general_rows_ipm::general_row::lane][general_rows_ipm::state::vx] = 0.5; },
                    "a nonzero C entry outside the declared pattern (stage-wise)");
  using S = terminal_rows_ipm::Traits;
  expect_invalid<S>([&](S::Input& in) { in.terminal_lower[0] = in.terminal_upper[0] + 1; }, "terminal lower > upper (stage-wise)");
}

TEST(ConstraintRowsBadData, TerminalRowsGiveInvalidInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using T = terminal_rows::Traits;
  expect_invalid<T>([&](T::Input& in) { in.terminal_C[terminal_rows::terminal_row::stop_line][terminal_rows::state::vx] = nan; },
                    "NaN in the terminal C");
  expect_invalid<T>([&](T::Input& in) { in.terminal_C[terminal_rows::terminal_row::stop_line][terminal_rows::state::y] = 1; },
                    "a terminal C entry outside the pattern");
  expect_invalid<T>([&](T::Input& in) { in.terminal_lower[0] = in.terminal_upper[0] + 1; }, "terminal lower > upper");
  using S = soft_rows::Traits;
  expect_invalid<S>([&](S::Input& in) { in.terminal_target[soft_rows::state::y] = nan; }, "NaN terminal target");
}

// Infinite bounds mean no bound: the same solution as the description's "no bound" (1e20).
TEST(ConstraintRowsRunTimeData, InfiniteBoundsAreNoBounds) {
  using T = general_rows::Traits;
  std::mt19937 rng(5);
  static T::Workspace ws{};
  static T::Input in{};
  T::Solution a{}, b{};
  T::Info info{};
  random_instance<T>(rng, in, problem_of<T>());
  ASSERT_EQ(T::solve(in, T::default_settings(), ws, a, info), T::Status::kOptimal);
  for (int i = 0; i < T::kHorizon; ++i) in.general_lower[i][general_rows::general_row::lane] = -INFINITY;
  ASSERT_EQ(T::solve(in, T::default_settings(), ws, b, info), T::Status::kOptimal);
  for (int j = 0; j < T::kHorizon; ++j) {
    for (int q = 0; q < T::kNumInputs; ++q) EXPECT_NEAR(a.u[j][q], b.u[j][q], 1e-12);
  }
}

// fill_constraint_defaults() writes the description's bounds (general_rows.yaml, terminal_rows.yaml).
TEST(ConstraintRowsRunTimeData, DefaultsAreTheDescriptionsBounds) {
  static general_rows::Input in{};
  general_rows::fill_constraint_defaults(in);
  using general_rows::general_row::braking;
  using general_rows::general_row::friction;
  using general_rows::general_row::lane;
  for (int i = 0; i < general_rows::kHorizon; ++i) {
    EXPECT_LE(in.general_lower[i][lane], -1e20);
    EXPECT_EQ(in.general_upper[i][lane], 1.0);
    EXPECT_EQ(in.general_lower[i][friction], -0.8);
    EXPECT_EQ(in.general_upper[i][friction], 0.8);
    EXPECT_EQ(in.general_lower[i][braking], -1.5);
    EXPECT_GE(in.general_upper[i][braking], 1e20);
  }
  static terminal_rows::Input t{};
  terminal_rows::Traits::fill_constraint_defaults(t);
  EXPECT_LE(t.terminal_lower[0], -1e20);
  EXPECT_EQ(t.terminal_upper[0], 0.5);
}

// An equality row has lbA = ubA in the QP, and the solution meets it.
TEST(ConstraintRowsTerminal, EqualityRowsAreEqualBoundsAndHold) {
  using T = terminal_rows::Traits;
  std::mt19937 rng(9);
  static T::Workspace ws{};
  static T::Input in{};
  T::Solution sol{};
  T::Info info{};
  random_instance<T>(rng, in, problem_of<T>());
  ASSERT_EQ(T::solve(in, T::default_settings(), ws, sol, info), T::Status::kOptimal);
  const int last = T::kNumConstraints - 1;  // the rows on z_Hp come last: ..., vx, vy equalities
  for (int r : {last - 1, last}) EXPECT_EQ(ws.qp.lbA[r], ws.qp.ubA[r]) << "row " << r;
  for (int s : {terminal_rows::state::vx, terminal_rows::state::vy}) {
    EXPECT_NEAR(sol.z[T::kHorizon][s], in.zref[T::kHorizon][s], 1e-8);
  }
}

// The stage-wise method meets the equalities too (rows with lower = upper on z_Hp).
TEST(ConstraintRowsTerminal, StagewiseEqualityRowsHold) {
  using T = terminal_rows_ipm::Traits;
  std::mt19937 rng(9);
  static T::Workspace ws{};
  static T::Input in{};
  T::Solution sol{};
  T::Info info{};
  for (int trial = 0; trial < 20; ++trial) {
    random_instance<T>(rng, in, problem_of<T>());
    ASSERT_EQ(T::solve(in, T::default_settings(), ws, sol, info), T::Status::kOptimal) << "trial " << trial;
    for (int s : {terminal_rows_ipm::state::vx, terminal_rows_ipm::state::vy}) {
      EXPECT_NEAR(sol.z[T::kHorizon][s], in.zref[T::kHorizon][s], 1e-8) << "trial " << trial;
    }
  }
}

}  // namespace
