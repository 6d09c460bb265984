// mpcsim merge on hand-written job lines: the groups, counts and medians are computed by hand in
// the comments; malformed, duplicated and missing lines are located errors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mpcgen/sim/sweep/sweep_merge.h"

namespace mpcgen::sim::sweep {
namespace {

std::string line(int job, int jobs, const char* variant, const char* plant, double zmax, double dz, double udev,
                 double tsol, bool failure, bool completed, bool left_road, int steps, const char* sweep = "s") {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "{\"sweep\":\"%s\",\"job\":%d,\"jobs\":%d,\"variant\":\"%s\",\"plant\":\"%s\",\"speed\":10,"
                "\"result\":\"x\",\"failure\":%s,\"completed\":%s,\"left_road\":%s,\"steps\":%d,\"zmax_cm\":%g,"
                "\"dz_cm\":%g,\"udev_deg\":%g,\"tsol_median_us\":%g}\n",
                sweep, job, jobs, variant, plant, failure ? "true" : "false", completed ? "true" : "false",
                left_road ? "true" : "false", steps, zmax, dz, udev, tsol);
  return buffer;
}

// Five jobs in two files, out of order:
//   job variant plant zmax dz  udev tsol  failure completed left steps
//   0   a       p     1    0.5 0.1  10    no      yes       no   100
//   1   a       q     3    1.5 0.3  30    yes     no        yes  50
//   2   a       p     2    1.0 0.2  20    no      yes       no   100
//   3   b       p     9    9   9    9     yes     no        no   0     (no control step: not in medians)
//   4   b       q     5    2.5 0.5  50    no      yes       no   100
std::vector<LinesFile> five_jobs() {
  return {{"one.jsonl", line(3, 5, "b", "p", 9, 9, 9, 9, true, false, false, 0) +
                            line(0, 5, "a", "p", 1, 0.5, 0.1, 10, false, true, false, 100) + "\n" +
                            line(4, 5, "b", "q", 5, 2.5, 0.5, 50, false, true, false, 100)},
          {"two.jsonl", line(2, 5, "a", "p", 2, 1.0, 0.2, 20, false, true, false, 100) +
                            line(1, 5, "a", "q", 3, 1.5, 0.3, 30, true, false, true, 50)}};
}

TEST(SweepMerge, MedianOfOddAndEvenCounts) {
  EXPECT_EQ(median({3, 1, 2}), 2.0);
  EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_TRUE(std::isnan(median({})));
}

TEST(SweepMerge, GroupsByVariant) {
  const MergedTable t = merge_lines(five_jobs(), {"variant"}, false);
  EXPECT_EQ(t.lines, 5u);
  ASSERT_EQ(t.rows.size(), 2u);
  const GroupRow& a = t.rows[0];  // jobs 0, 1, 2
  EXPECT_EQ(a.key_values, std::vector<std::string>{"a"});
  EXPECT_EQ(a.runs, 3);
  EXPECT_EQ(a.ok, 2);
  EXPECT_EQ(a.completed, 2);
  EXPECT_EQ(a.left_road, 1);
  EXPECT_EQ(a.measured, 3);
  EXPECT_EQ(a.zmax_cm, 2.0);  // {1, 3, 2}
  EXPECT_EQ(a.dz_cm, 1.0);    // {0.5, 1.5, 1.0}
  EXPECT_DOUBLE_EQ(a.udev_deg, 0.2);
  EXPECT_EQ(a.tsol_median_us, 20.0);
  const GroupRow& b = t.rows[1];  // jobs 3 (no step), 4
  EXPECT_EQ(b.runs, 2);
  EXPECT_EQ(b.ok, 1);
  EXPECT_EQ(b.completed, 1);
  EXPECT_EQ(b.left_road, 0);
  EXPECT_EQ(b.measured, 1);
  EXPECT_EQ(b.zmax_cm, 5.0);
  EXPECT_EQ(b.tsol_median_us, 50.0);
  EXPECT_EQ(t.sweeps, std::vector<std::string>{"s: 5 of 5 jobs"});
}

TEST(SweepMerge, DefaultGroupsAreTheKeysThatVaryAndTablesAreExact) {
  const MergedTable t = merge_lines(five_jobs(), {}, false);
  EXPECT_EQ(t.keys, (std::vector<std::string>{"variant", "plant"}));  // speed is 10 everywhere
  ASSERT_EQ(t.rows.size(), 4u);  // (a,p): 0, 2; (a,q): 1; (b,p): 3; (b,q): 4
  EXPECT_EQ(t.rows[0].zmax_cm, 1.5);  // {1, 2}
  EXPECT_EQ(t.rows[0].dz_cm, 0.75);
  EXPECT_EQ(t.rows[0].tsol_median_us, 15.0);
  EXPECT_TRUE(std::isnan(t.rows[2].zmax_cm));  // (b,p) has no measured run
  EXPECT_EQ(merged_csv(t),
            "variant,plant,runs,ok,completed,left_road,measured,zmax_cm_median,dz_cm_median,udev_deg_median,"
            "tsol_median_us_median\n"
            "a,p,2,2,2,0,2,1.5,0.75,0.15,15\n"
            "a,q,1,0,0,1,1,3,1.5,0.3,30\n"
            "b,p,1,0,0,0,0,,,,\n"
            "b,q,1,1,1,0,1,5,2.5,0.5,50\n");
  const std::string md = merged_markdown(t, "mpcsim merge x");
  EXPECT_NE(md.find("Produced by `mpcsim merge x` from 5 job lines (s: 5 of 5 jobs)"), std::string::npos) << md;
  EXPECT_NE(md.find("| variant | plant | runs | ok | completed | left road | zmax median [cm] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| a | p | 2 | 2 | 2 | 0 | 1.50 | 0.75 | 0.150 | 15.0 |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| b | p | 1 | 0 | 0 | 0 | - | - | - | - |\n"), std::string::npos) << md;
}

TEST(SweepMerge, MissingJobsAreAnErrorUnlessAllowed) {
  std::vector<LinesFile> in = five_jobs();
  in.pop_back();  // jobs 1 and 2
  try {
    merge_lines(in, {}, false);
    FAIL();
  } catch (const MergeError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep s: 2 of 5 jobs wrote no line (jobs 1, 2)"), std::string::npos) << e.what();
  }
  const MergedTable t = merge_lines(in, {"variant"}, true);
  EXPECT_EQ(t.sweeps, std::vector<std::string>{"s: 3 of 5 jobs"});
  EXPECT_EQ(t.missing_jobs_total, std::vector<std::size_t>{2});
}

TEST(SweepMerge, MalformedLinesAreLocated) {
  auto error_of = [](const std::vector<LinesFile>& in, const std::vector<std::string>& by = {}) {
    try {
      merge_lines(in, by, true);
    } catch (const MergeError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string good = line(0, 2, "a", "p", 1, 1, 1, 1, false, true, false, 10);
  EXPECT_NE(error_of({{"f.jsonl", good + "{not json\n"}}).find("f.jsonl:2: error: not a JSON line"), std::string::npos);
  EXPECT_NE(error_of({{"f.jsonl", good + "[1,2]\n"}}).find("f.jsonl:2: error: not a JSON object"), std::string::npos);
  EXPECT_NE(error_of({{"f.jsonl", "\n{\"sweep\":\"s\",\"job\":1,\"jobs\":2}\n"}}).find("f.jsonl:2: error: the line has no 'failure'"),
            std::string::npos);
  EXPECT_NE(error_of({{"f.jsonl", good}, {"g.jsonl", good}}).find("g.jsonl:1: error: job 0 of sweep s is also at f.jsonl:1"),
            std::string::npos);
  EXPECT_NE(error_of({{"f.jsonl", line(3, 2, "a", "p", 1, 1, 1, 1, false, true, false, 10)}})
                .find("f.jsonl:1: error: job 3 of a sweep of 2 jobs"),
            std::string::npos);
  EXPECT_NE(error_of({{"f.jsonl", good}}, {"vehicle"}).find("f.jsonl:1: error: --by: the line has no field 'vehicle'"),
            std::string::npos);
  EXPECT_NE(error_of({{"f.jsonl", ""}}).find("f.jsonl: error: no job lines to merge"), std::string::npos);
}

TEST(SweepMerge, SeveralSweepsAreGroupedBySweep) {
  const std::vector<LinesFile> in{{"x.jsonl", line(0, 1, "a", "p", 1, 1, 1, 1, false, true, false, 10, "first") +
                                                  line(0, 1, "a", "p", 3, 3, 3, 3, false, true, false, 10, "second")}};
  const MergedTable t = merge_lines(in, {}, false);
  EXPECT_EQ(t.keys, std::vector<std::string>{"sweep"});
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1].zmax_cm, 3.0);
  EXPECT_EQ(t.sweeps, (std::vector<std::string>{"first: 1 of 1 jobs", "second: 1 of 1 jobs"}));
}

}  // namespace
}  // namespace mpcgen::sim::sweep
