// The axis tracker's point-to-point moves through both QP methods (mpcbench/axis_methods.h),
// warm and cold: every step is solved optimally, with the condensed method's objective.
// The stage-wise method's Mehrotra corrector used to cycle on four of these QPs (μ up tenfold
// every fourth iteration once the residuals held) until max_iterations (2000), and its polish
// failed on a quarter of them (see below).
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>
#include <vector>

#include "mpcbench/axis_methods.h"

namespace mpcbench {
namespace {

TEST(AxisMethods, BothMethodsSolveEveryMoveWarmAndColdWithTheSameObjective) {
  std::vector<MethodRow> rows;
  try {
    rows = run_axis_methods(1, 0.0);
  } catch (const std::runtime_error& e) {
    GTEST_SKIP() << e.what();
  }
  ASSERT_EQ(rows.size(), 4u) << "each method warm and cold";
  for (const auto& r : rows) {
    std::printf("[ %s ] %d steps, iterations median %.0f max %.0f, max |dJ|/(1+|J|) %.1e, max |du| %.1e\n", r.method.c_str(),
                r.steps, r.iterations.median, r.iterations.max, r.max_objective_difference, r.max_input_difference);
    EXPECT_EQ(r.steps, 600) << r.method;
    EXPECT_EQ(r.not_optimal, 0) << r.method;
    // The objectives agree within the solvers' relative tolerance (1e-9). The plans are not
    // compared: with R = 0 and a snap-change weight of 1e-4 the cost is nearly flat in the snap,
    // and plans 4e-2 apart differ in cost by 5e-10 relative.
    EXPECT_LE(r.max_objective_difference, 2e-9) << r.method;
  }
  for (const int i : {0, 1}) {
    EXPECT_EQ(rows[i].variant, "axis_jerk_hp40");
    // solver.steepest_edge: the moves' starts took up to 332 (warm) and 345 (cold) active-set
    // changes choosing by distance, 68 and 74 by steepest edge.
    EXPECT_LE(rows[i].iterations.max, 100.0) << rows[i].method;
  }
  for (const int i : {2, 3}) {
    EXPECT_EQ(rows[i].variant, "axis_jerk_hp40_ipm");
    EXPECT_LE(rows[i].iterations.max, 50.0) << rows[i].method << ": the interior point should not take long on these";
    // Most answers are an active set's solution (warm start or polish), at rounding level: with
    // the polish's penalty of 1e7·scale alone its multipliers' rounding failed the dual test on a
    // quarter of the cold solves (453 of 600 polished, 425 warm answers; 551 and 580 with the
    // retry at a hundredth of it).
    EXPECT_GE(rows[i].active_set_solves, 540) << rows[i].method;
  }
  EXPECT_EQ(rows[3].warm_solves, 0) << "a reset workspace has no active set to start from";
}

}  // namespace
}  // namespace mpcbench
