// cost.terminal_riccati against the textbook: with no constraint active, the MPC over Hp stages
// whose terminal weight is the cost-to-go of 200 further stages is the LQ controller of Hp + 200
// stages, so u_0 = -K x0 with K from Eigen's Riccati recursion on the hand-written Euler model.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "axis_riccati_tail.h"

namespace {

TEST(TerminalRiccati, FirstInputIsTheLqGainOfTheLongerHorizon) {
  using namespace axis_riccati_tail;
  const double ts = 0.1;
  Eigen::Matrix2d A;
  A << 1, ts, 0, 1;
  Eigen::Vector2d B(0, ts);
  const Eigen::Matrix2d Q = Eigen::Vector2d(1, 0.1).asDiagonal();
  const double R = 0.1;
  Eigen::Matrix2d V = Q;  // P = Q in the description
  auto riccati_step = [&](const Eigen::Matrix2d& X) {
    const double S = R + B.dot(X * B);
    const Eigen::RowVector2d BtXA = B.transpose() * X * A;
    return Eigen::Matrix2d(Q + A.transpose() * X * A - BtXA.transpose() * BtXA / S);
  };
  for (int t = 0; t < 200; ++t) V = riccati_step(V);               // the tail: P_Hp
  for (int i = kHorizon - 1; i >= 1; --i) V = riccati_step(V);      // stages Hp-1 .. 1
  const Eigen::RowVector2d K = (B.transpose() * V * A) / (R + B.dot(V * B));

  static Workspace ws{};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    Input in{};
    in.x0[state::p] = unit(rng);
    in.x0[state::v] = unit(rng);
    in.u_prev[input::a] = 0;
    Solution sol{};
    Info info{};
    ASSERT_EQ(solve(in, default_settings(), ws, sol, info), Status::kOptimal);
    ASSERT_EQ(info.active_constraints, 0) << "the bounds are meant to stay inactive";
    const double expected = -K.dot(Eigen::Vector2d(in.x0[0], in.x0[1]));
    EXPECT_NEAR(sol.u[0][input::a], expected, 1e-9 * (1 + std::fabs(expected))) << "trial " << trial;
  }
}

}  // namespace
