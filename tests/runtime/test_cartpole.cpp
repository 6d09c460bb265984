// The cart-pole of issue #9 in closed loop: the plant is the model itself, integrated with RK4
// at Ts/4 here (independently of the solver's own discretisation), started at x = 0.5 m,
// theta = 0.3 rad, for 10 s. Two choices decide whether the cart comes back inside its soft
// limit |x| <= 1 m, and all four combinations run here:
//   - the soft set: one exact penalty per row (examples/cartpole/cartpole.yaml) or one slack
//     shared by the set (cartpole_shared.yaml, the reproducer);
//   - the terminal weight: P as given, or the cost-to-go of 500 further stages (terminal_riccati).
// The cart is non-minimum phase from F to x (to move in, it first moves out); over the 0.8 s
// horizon with P alone, the per-row penalty of that excursion outweighs coming back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cartpole.h"
#include "cartpole_row_short.h"
#include "cartpole_shared.h"
#include "cartpole_shared_tail.h"

namespace {

constexpr double kM = 1.0, km = 0.1, kl = 0.5, kg = 9.81;

void cartpole_rhs(const double z[4], double F, double dz[4]) {
  const double s = std::sin(z[2]), c = std::cos(z[2]);
  const double den = kM + km * s * s;
  dz[0] = z[1];
  dz[1] = (F + km * s * (kl * z[3] * z[3] - kg * c)) / den;
  dz[2] = z[3];
  dz[3] = ((kM + km) * kg * s - c * (F + km * kl * z[3] * z[3] * s)) / (kl * den);
}

void rk4(double z[4], double F, double h) {
  double k1[4], k2[4], k3[4], k4[4], t[4];
  cartpole_rhs(z, F, k1);
  for (int i = 0; i < 4; ++i) t[i] = z[i] + 0.5 * h * k1[i];
  cartpole_rhs(t, F, k2);
  for (int i = 0; i < 4; ++i) t[i] = z[i] + 0.5 * h * k2[i];
  cartpole_rhs(t, F, k3);
  for (int i = 0; i < 4; ++i) t[i] = z[i] + h * k3[i];
  cartpole_rhs(t, F, k4);
  for (int i = 0; i < 4; ++i) z[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

struct LoopResult {
  double x = 0, theta = 0;     // after 10 s
  double max_x = 0;            // largest |x| over the run
  double last_slack = 0;       // Solution::slack[0] of the last solve
  int non_optimal = 0;
};

template <class S>
LoopResult run_closed_loop(double seconds) {
  static typename S::Workspace ws{};  // ~100 kB: not on the stack
  S::reset(ws);
  typename S::Input in{};
  typename S::Solution sol{};
  typename S::Info info{};
  const auto settings = S::default_settings();
  double z[4] = {0.5, 0, 0.3, 0};
  double u_prev = 0;
  LoopResult r;
  const int steps = static_cast<int>(std::lround(seconds / S::kSamplingTime));
  for (int k = 0; k < steps; ++k) {
    for (int s = 0; s < 4; ++s) in.x0[s] = z[s];
    in.u_prev[0] = u_prev;  // references: all zero (upright, cart at 0, F = 0)
    const auto status = S::solve(in, settings, ws, sol, info);
    if (status != S::Status::kOptimal) ++r.non_optimal;
    const double F = sol.u[0][0];
    for (int sub = 0; sub < 4; ++sub) rk4(z, F, S::kSamplingTime / 4);
    u_prev = F;
    r.max_x = std::max(r.max_x, std::abs(z[0]));
    r.last_slack = sol.slack[0];
  }
  r.x = z[0];
  r.theta = z[2];
  return r;
}

void report(const char* what, const LoopResult& r) {
  std::printf("%s: x(10 s) = %.4f m, theta(10 s) = %.5f rad, max |x| = %.4f m, slack = %.3g\n", what, r.x, r.theta,
              r.max_x, r.last_slack);
}

// The target: |x| <= 1.02 m and |theta| < 0.05 rad after 10 s, every solve optimal.
TEST(CartPole, PerRowSoftBoundRecovers) {
  const LoopResult r = run_closed_loop<cartpole::Traits>(10.0);
  report("per row, cost-to-go", r);
  EXPECT_EQ(r.non_optimal, 0);
  EXPECT_LE(std::abs(r.x), 1.02);
  EXPECT_LT(std::abs(r.theta), 0.05);
}

// The reproducer of issue #9: with one slack for the whole set, once the set is violated every
// further violation up to the slack is free, and with P alone the cart stays outside.
TEST(CartPole, SharedSlackDoesNotRecover) {
  const LoopResult r = run_closed_loop<cartpole_shared::Traits>(10.0);
  report("shared, P alone", r);
  EXPECT_EQ(r.non_optimal, 0);
  EXPECT_GT(std::abs(r.x), 1.02);
}

// Why the example has a cost-to-go: per row with P alone the loop rests outside the bound
// (the MPC's own optimum: the excursion outwards costs more penalty than the return saves).
TEST(CartPole, PerRowWithoutCostToGoRestsOutside) {
  const LoopResult r = run_closed_loop<cartpole_row_short::Traits>(10.0);
  report("per row, P alone", r);
  EXPECT_EQ(r.non_optimal, 0);
  EXPECT_GT(std::abs(r.x), 1.02);
  EXPECT_LT(std::abs(r.x), 1.27);  // but closer than the shared slack's resting point
}

// With the cost-to-go the shared slack comes back as well (its Q term is no longer outweighed).
TEST(CartPole, SharedSlackWithCostToGoRecovers) {
  const LoopResult r = run_closed_loop<cartpole_shared_tail::Traits>(10.0);
  report("shared, cost-to-go", r);
  EXPECT_EQ(r.non_optimal, 0);
  EXPECT_LE(std::abs(r.x), 1.02);
}

}  // namespace
