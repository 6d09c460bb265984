// Deadline mode (Settings::deadline_changes, docs/emitted-api.md): every input a solve returns,
// kDeadline included, satisfies the hard input bounds and hard rate limits (at step 0 against
// u_prev) as the description states them (the manifest's qp_layout), over random sequences of
// solves that hit the limit, with and without a previous plan and warm start.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "dyn_coupled_hp25_free.h"
#include "kin_lat_hp25_float.h"
#include "kin_lat_hp25_free.h"
#include "scenario.h"
#include "solver_access.h"
#include "variants.h"

namespace {

using DeadlineVariants =
    ::testing::Types<kin_lat_hp10::Traits, kin_lat_hp25::Traits, kin_lat_hp30::Traits, kin_coupled_hp25::Traits,
                     dyn_lat_hp25::Traits, dyn_coupled_hp25::Traits, unicycle::Traits, double_integrator::Traits,
                     kin_lat_robust::Traits, dyn_coupled_robust::Traits, kin_lat_robust_riccati::Traits,
                     kin_lat_hp25_free::Traits, dyn_coupled_hp25_free::Traits, kin_lat_hp25_float::Traits>;

template <class T>
class DeadlineTest : public ::testing::Test {};
TYPED_TEST_SUITE(DeadlineTest, DeadlineVariants, VariantName);

// The hard limits of input q: its box, and its hard rate rows per step (step 0: the first-step
// rows when the description gives step 0 its own, else the same rows as every step).
struct HardLimits {
  std::vector<double> lower, upper;            // per input; ±1e20 none
  std::vector<double> rate_lower, rate_upper;  // per input, steps >= 1; ±1e20 none
  std::vector<double> first_lower, first_upper;  // per input, step 0 against u_prev
};

HardLimits hard_limits(const nlohmann::json& ir, const std::vector<std::string>& inputs) {
  const auto& layout = ir["qp_layout"];
  HardLimits h;
  const std::size_t nu = inputs.size();
  h.lower = layout["input_box_lower"].get<std::vector<double>>();
  h.upper = layout["input_box_upper"].get<std::vector<double>>();
  h.rate_lower.assign(nu, -1e20);
  h.rate_upper.assign(nu, 1e20);
  auto rates = [&](const nlohmann::json& rows, std::vector<double>& lo, std::vector<double>& hi) {
    for (const auto& row : rows) {
      if (row["kind"] != "rate" || row["slack"].get<int>() >= 0 || row.value("soft_set", -1) >= 0) continue;  // soft
      for (std::size_t q = 0; q < nu; ++q)
        if (row["input"].get<std::string>() == inputs[q]) {
          lo[q] = std::max(lo[q], row["lower"].get<double>());
          hi[q] = std::min(hi[q], row["upper"].get<double>());
        }
    }
  };
  rates(layout["input_rows"], h.rate_lower, h.rate_upper);
  if (layout.contains("first_step_rows")) {
    h.first_lower.assign(nu, -1e20);
    h.first_upper.assign(nu, 1e20);
    rates(layout["first_step_rows"], h.first_lower, h.first_upper);
  } else {
    h.first_lower = h.rate_lower;
    h.first_upper = h.rate_upper;
  }
  return h;
}

TYPED_TEST(DeadlineTest, EveryReturnedInputIsWithinTheHardInputLimits) {
  using T = TypeParam;
  using Scalar = typename T::Scalar;
  const nlohmann::json ir = solver_access::manifest(T::kName);
  std::vector<std::string> inputs;
  for (int q = 0; q < T::kNumInputs; ++q) inputs.push_back(T::input_name(q));
  const HardLimits h = hard_limits(ir, inputs);
  const double rounding = sizeof(Scalar) < sizeof(double) ? 1e-5 : 1e-11;
  auto within = [rounding](double v, double lo, double hi) {
    return (lo <= -1e20 || v >= lo - rounding * (1 + std::fabs(lo))) &&
           (hi >= 1e20 || v <= hi + rounding * (1 + std::fabs(hi)));
  };

  static typename T::Workspace ws{};
  typename T::Solution sol{};
  typename T::Info info{};
  std::mt19937 rng(20);
  int deadlines = 0, solves = 0;
  for (int sequence = 0; sequence < 40; ++sequence) {
    T::reset(ws);
    auto settings = T::default_settings();
    settings.deadline_changes = 1 + sequence % 3;
    settings.warm_start = sequence % 2 == 0;
    scenario::Builder<T> b;
    b.build(rng);
    solver_access::keep_previous_input_feasible<T>(ir, b.input);
    for (int step = 0; step < 5; ++step) {
      const auto status = T::solve(b.input, settings, ws, sol, info);
      ++solves;
      ASSERT_NE(status, T::Status::kInvalidInput);
      if (status != T::Status::kOptimal && status != T::Status::kDeadline) break;  // e.g. infeasible: not a deadline
      deadlines += status == T::Status::kDeadline;
      if (status == T::Status::kDeadline) EXPECT_LE(info.iterations, settings.deadline_changes);
      const std::string where = std::string(T::to_string(status)) + ", sequence " + std::to_string(sequence) +
                                ", step " + std::to_string(step);
      for (int q = 0; q < T::kNumInputs; ++q) {
        for (int i = 0; i < T::kHorizon; ++i) {
          ASSERT_TRUE(std::isfinite(static_cast<double>(sol.u[i][q]))) << where;
          EXPECT_TRUE(within(sol.u[i][q], h.lower[q], h.upper[q])) << where << ": u[" << i << "][" << q << "] = " << sol.u[i][q];
        }
        const double first = static_cast<double>(sol.u[0][q]) - static_cast<double>(b.input.u_prev[q]);
        EXPECT_TRUE(within(first, h.first_lower[q], h.first_upper[q]))
            << where << ": u[0] - u_prev = " << first << " for input " << q;
        if (T::kUniformStages)
          for (int j = 1; j < T::kControlHorizon; ++j) {
            const double change = static_cast<double>(sol.u[j][q]) - static_cast<double>(sol.u[j - 1][q]);
            EXPECT_TRUE(within(change, h.rate_lower[q], h.rate_upper[q])) << where << ": step " << j;
          }
      }
      // The next period: the input just returned was applied, the reference moved on a little.
      for (int q = 0; q < T::kNumInputs; ++q) b.input.u_prev[q] = sol.u[0][q];
      for (int s = 0; s < T::kNumStates; ++s) b.input.x0[s] = sol.z[1][s];
    }
  }
  EXPECT_GT(deadlines, solves / 4) << "the limit should be hit in most solves";
}

// A solve that meets the limit is not a deadline: with a generous limit the result is the same as
// without deadline mode.
TYPED_TEST(DeadlineTest, AGenerousLimitChangesNothing) {
  using T = TypeParam;
  const nlohmann::json ir = solver_access::manifest(T::kName);
  static typename T::Workspace ws{}, plain{};
  typename T::Solution sol{}, plain_sol{};
  typename T::Info info{}, plain_info{};
  std::mt19937 rng(21);
  for (int trial = 0; trial < 10; ++trial) {
    scenario::Builder<T> b;
    b.build(rng);
    solver_access::keep_previous_input_feasible<T>(ir, b.input);
    T::reset(ws);
    T::reset(plain);
    auto settings = T::default_settings();
    const auto plain_status = T::solve(b.input, settings, plain, plain_sol, plain_info);
    settings.deadline_changes = settings.max_iterations;
    const auto status = T::solve(b.input, settings, ws, sol, info);
    if (plain_status == T::Status::kMaxIterations) EXPECT_EQ(status, T::Status::kDeadline);
    else EXPECT_EQ(status, plain_status);
    if (status == T::Status::kOptimal)
      for (int q = 0; q < T::kNumInputs; ++q) EXPECT_EQ(sol.u[0][q], plain_sol.u[0][q]);
  }
}

}  // namespace
