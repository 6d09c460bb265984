// mpcbench --passes: another timed pass over a report's recorded QPs keeps each QP's minimum, so
// that no order statistic of any phase can rise, and leaves everything else as it was. Only that
// invariant is checked, never the size of a time.
#include <gtest/gtest.h>

#include <string>

#include "mpcbench/bench_driver.h"
#include "mpcgen/sim/road/thesis_corner.h"
#include "mpcgen/sim/thesis/thesis_runs.h"

namespace mpcbench {
namespace {

void expect_not_above(const Stats& after, const Stats& before, const std::string& what) {
  EXPECT_EQ(after.count, before.count) << what;
  EXPECT_LE(after.min, before.min) << what;
  EXPECT_LE(after.median, before.median) << what;
  EXPECT_LE(after.p99, before.p99) << what;
  EXPECT_LE(after.max, before.max) << what;
}

TEST(Retime, AnotherPassKeepsEachQpsMinimum) {
  const auto benches = make_variant_benches();
  VariantBench* bench = nullptr;
  for (const auto& b : benches)
    if (b->name() == "kin_lat_hp10") bench = b.get();
  if (!bench) GTEST_SKIP() << "kin_lat_hp10 is not built";
  const mpcgen::sim::ThesisRun* corner = nullptr;
  for (const auto& run : mpcgen::sim::thesis_runs())
    if (run.variant == "kin_lat_hp10" && run.table != "7.3.1" && !corner) corner = &run;
  ASSERT_NE(corner, nullptr);
  RunOptions options;
  options.max_time = 1.5;
  options.analyse.repeats = 1;
  options.analyse.ipopt_every = 4;  // (some QPs with Ipopt: their ratios move with the QP's time)
  VariantReport rep = bench->run(*corner, mpcgen::sim::make_thesis_corner(), {}, options, nullptr);
  ASSERT_TRUE(rep.retimer);
  ASSERT_GT(rep.ipopt_count, 0);
  const VariantReport before = rep;
  rep.retimer->retime(rep);
  rep.retimer->retime(rep);
  EXPECT_EQ(rep.passes, 3);
  expect_not_above(rep.check, before.check, "check_input");
  expect_not_above(rep.linearize, before.linearize, "linearize");
  expect_not_above(rep.condense, before.condense, "condense");
  expect_not_above(rep.qp_warm, before.qp_warm, "QP warm");
  expect_not_above(rep.qp_cold, before.qp_cold, "QP cold");
  expect_not_above(rep.recover, before.recover, "recover");
  expect_not_above(rep.step_warm, before.step_warm, "step warm");
  expect_not_above(rep.step_cold, before.step_cold, "step cold");
  expect_not_above(rep.qp_warm_subset, before.qp_warm_subset, "QP warm on Ipopt's QPs");
  // Ipopt is not timed again, and what the first pass checked stays.
  EXPECT_EQ(rep.ipopt.median, before.ipopt.median);
  EXPECT_GE(rep.ratio_qp_warm, before.ratio_qp_warm);
  EXPECT_EQ(rep.steps, before.steps);
  EXPECT_EQ(rep.nonoptimal_warm, before.nonoptimal_warm);
  EXPECT_EQ(rep.iterations_warm.median, before.iterations_warm.median);
  EXPECT_EQ(rep.max_du, before.max_du);
}

}  // namespace
}  // namespace mpcbench
