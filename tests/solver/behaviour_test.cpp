// Status handling of the emitted solvers: invalid input, infeasible hard constraints,
// the iteration cap, and warm starts that reproduce cold-start solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "scenario.h"
#include "solver_access.h"
#include "variants.h"

namespace {

template <class T>
class BehaviourTest : public ::testing::Test {};
TYPED_TEST_SUITE(BehaviourTest, AllVariants, VariantName);

TYPED_TEST(BehaviourTest, NanOrInfInputIsRejectedAndInputIsHeld) {
  using T = TypeParam;
  static typename T::Workspace ws{};
  typename T::Solution sol{};
  typename T::Info info{};
  std::mt19937 rng(3);
  for (int field = 0; field < 4; ++field) {
    scenario::Builder<T> b;
    b.build(rng);
    const double bad = field % 2 ? std::numeric_limits<double>::infinity() : std::nan("");
    if (field == 0) b.input.x0[0] = bad;
    if (field == 1) b.input.zref[T::kHorizon][1] = bad;
    if (field == 2) b.input.uref[3][0] = bad;
    if (field == 3) b.input.u_prev[0] = bad;
    EXPECT_EQ(T::solve(b.input, T::default_settings(), ws, sol, info), T::Status::kInvalidInput) << "field " << field;
    for (int q = 0; q < T::kNumInputs; ++q) EXPECT_TRUE(std::isfinite(sol.u[0][q]));
  }
}

TYPED_TEST(BehaviourTest, ModelUndefinedAtReferenceIsInvalidInput) {
  using T = TypeParam;
  if (std::string(T::kName).rfind("dyn_", 0) != 0) GTEST_SKIP() << "only the dynamic bicycle divides by vx";
  static typename T::Workspace ws{};
  typename T::Solution sol{};
  typename T::Info info{};
  std::mt19937 rng(4);
  scenario::Builder<T> b;
  b.build(rng);
  b.input.zref[2][3] = 0;  // vx = 0: the slip angles are undefined
  b.input.zref[2][4] = 0;
  b.input.zref[2][5] = 0;
  EXPECT_EQ(T::solve(b.input, T::default_settings(), ws, sol, info), T::Status::kInvalidInput);
}

TYPED_TEST(BehaviourTest, HardBoundsUnreachableWithinRateIsInfeasible) {
  using T = TypeParam;
  const nlohmann::json ir = solver_access::manifest(T::kName);
  bool hard_rate_row = false;
  for (const auto& spec : ir["qp_layout"]["input_rows"]) {
    if (spec["kind"] == "rate" && spec["input"].template get<std::string>() == T::input_name(0)) {
      if (spec["slack"].template get<int>() >= 0 || spec.value("soft_set", -1) >= 0) GTEST_SKIP() << "soft rates keep this QP feasible";
      hard_rate_row = true;
    }
  }
  if (!hard_rate_row) GTEST_SKIP() << "no rate row on the first input: u_prev does not constrain this QP";
  static typename T::Workspace ws{};
  typename T::Solution sol{};
  typename T::Info info{};
  std::mt19937 rng(8);
  scenario::Builder<T> b;
  b.build(rng);
  b.input.u_prev[0] = 100;  // far outside the hard bound of input 0, unreachable at its rate limit
  T::reset(ws);
  EXPECT_EQ(T::solve(b.input, T::default_settings(), ws, sol, info), T::Status::kInfeasible);
  for (int q = 0; q < T::kNumInputs; ++q) EXPECT_TRUE(std::isfinite(sol.u[0][q]));
}

TYPED_TEST(BehaviourTest, IterationCapIsReported) {
  using T = TypeParam;
  static typename T::Workspace ws{};
  typename T::Solution sol{};
  typename T::Info info{};
  std::mt19937 rng(9);
  auto settings = T::default_settings();
  settings.max_iterations = 1;
  settings.warm_start = false;
  int capped = 0;
  for (int trial = 0; trial < 20; ++trial) {
    scenario::Builder<T> b;
    b.build(rng);
    const auto status = T::solve(b.input, settings, ws, sol, info);
    ASSERT_TRUE(status == T::Status::kOptimal || status == T::Status::kMaxIterations);
    capped += status == T::Status::kMaxIterations;
    for (int q = 0; q < T::kNumInputs; ++q) EXPECT_TRUE(std::isfinite(sol.u[0][q]));
  }
  EXPECT_GT(capped, 0);
}

TYPED_TEST(BehaviourTest, WarmStartGivesColdStartSolutionInFewerIterations) {
  using T = TypeParam;
  static typename T::Workspace warm{}, cold{};
  typename T::Solution warm_sol{}, cold_sol{};
  typename T::Info warm_info{}, cold_info{};
  std::mt19937 rng(10);
  scenario::Builder<T> b;
  scenario::Knobs knobs;
  knobs.max_curvature = 0.4;
  b.build(rng, knobs);
  auto warm_settings = T::default_settings();
  warm_settings.warm_start = true;
  auto cold_settings = warm_settings;
  cold_settings.warm_start = false;
  long warm_iterations = 0, cold_iterations = 0;
  // A sequence of slowly moving problems, as in closed loop.
  for (int step = 0; step < 30; ++step) {
    for (int i = 0; i <= T::kHorizon; ++i) b.input.zref[i][1] += 0.002;
    b.input.x0[0] += 0.001;
    ASSERT_EQ(T::solve(b.input, warm_settings, warm, warm_sol, warm_info), T::Status::kOptimal);
    ASSERT_EQ(T::solve(b.input, cold_settings, cold, cold_sol, cold_info), T::Status::kOptimal);
    for (int i = 0; i < T::kHorizon; ++i) {
      for (int q = 0; q < T::kNumInputs; ++q) EXPECT_NEAR(warm_sol.u[i][q], cold_sol.u[i][q], 1e-9);
    }
    if (step > 0) {
      warm_iterations += warm_info.iterations;
      cold_iterations += cold_info.iterations;
    }
  }
  // Linearised at the shifted plan, consecutive QPs differ by their linearisation as well, and the
  // previous active set is measured to be a worse start here (2794 against 2034 changes for
  // unicycle_park_shifted): the solutions must still agree, the count is not compared.
  if (solver_access::manifest(T::kName)["solver"].value("linearization", std::string("reference")) == "shifted") return;
  EXPECT_LE(warm_iterations, cold_iterations);
}

TYPED_TEST(BehaviourTest, PredictionFollowsTheLinearisedModel) {
  using T = TypeParam;
  static typename T::Workspace ws{};
  typename T::Solution sol{};
  typename T::Info info{};
  std::mt19937 rng(12);
  scenario::Builder<T> b;
  b.build(rng);
  ASSERT_EQ(T::solve(b.input, T::default_settings(), ws, sol, info), T::Status::kOptimal);
  for (int s = 0; s < T::kNumStates; ++s) EXPECT_EQ(sol.z[0][s], b.input.x0[s]);
  for (int i = 0; i < T::kHorizon; ++i) {
    typename T::Scalar A[T::kNumStates][T::kNumStates], B[T::kNumStates][T::kNumInputs], c[T::kNumStates];
    T::stage_matrices(ws, i, A, B, c);
    for (int r = 0; r < T::kNumStates; ++r) {
      double next = b.input.zref[i + 1][r] + c[r];
      for (int k = 0; k < T::kNumStates; ++k) next += A[r][k] * (sol.z[i][k] - b.input.zref[i][k]);
      for (int k = 0; k < T::kNumInputs; ++k) next += B[r][k] * (sol.u[i][k] - b.input.uref[i][k]);
      EXPECT_NEAR(sol.z[i + 1][r], next, 1e-9 * (1 + std::fabs(next)));
    }
    if (i >= T::kControlHorizon) {
      for (int q = 0; q < T::kNumInputs; ++q) EXPECT_NEAR(sol.u[i][q], sol.u[T::kControlHorizon - 1][q], 1e-12);
    }
  }
}

}  // namespace
