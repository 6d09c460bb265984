// The horizon sweep's stage-wise solver at Hp = 100 (mpcbench/horizon_sweep.h) on the thesis-corner
// closed loop: warm-started, cold and shifted, every step gives the condensed method's plan to
// rounding level, and the warm start answers most steps. (A warm start that accepted a set on
// the KKT tests alone left plans 6.4e-7 off here.)
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "mpcbench/horizon_sweep.h"
#include "test_instances.h"

namespace mpcbench {
namespace {

TEST(HorizonSweep, StagewisePlansAtHp100MatchTheCondensedMethodWarmColdAndShifted) {
  // The whole corner (966 steps); under the sanitizer step (MPCGEN_TEST_INSTANCE_DIVISOR) its
  // first 3 s (300 steps, a tenth of them still left to the interior point by the warm start).
  const bool reduced = test_instances(100) < 100;
  std::vector<MethodRow> rows;
  try {
    rows = run_horizon_sweep(1, reduced ? 3.0 : 0.0, 100);
  } catch (const std::runtime_error& e) {
    GTEST_SKIP() << e.what();
  }
  ASSERT_EQ(rows.size(), 4u) << "the condensed method and three stage-wise starts";
  EXPECT_EQ(rows[0].method, "condensed active set");
  for (const auto& r : rows) {
    std::printf("[ %s ] %d steps, %d from the warm start, max |du| against the condensed plans %.1e\n", r.method.c_str(),
                r.steps, r.warm_solves, r.max_input_difference);
    EXPECT_EQ(r.horizon, 100);
    EXPECT_GT(r.steps, reduced ? 200 : 500) << r.method;
    EXPECT_EQ(r.not_optimal, 0) << r.method;
    EXPECT_LE(r.max_input_difference, 5e-9) << r.method << ": plans off the condensed method's";
  }
  EXPECT_EQ(rows[2].method, "Riccati interior point, no warm start");
  EXPECT_EQ(rows[2].warm_solves, 0);
  for (const int i : {1, 3}) {
    EXPECT_GE(rows[i].warm_solves, rows[i].steps / 2) << rows[i].method << ": the warm start rarely answers";
    EXPECT_LE(rows[i].iterations.median, 0.0) << rows[i].method << ": the median step should need no interior-point iteration";
  }
}

}  // namespace
}  // namespace mpcbench
