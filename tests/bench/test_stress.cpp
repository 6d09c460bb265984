// mpcbench --stress's instances (mpcbench/stress.h): their own certificates, the verdicts, and the
// QPs it found answered wrongly by the solver, kept as regressions.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mpcbench/bench_driver.h"
#include "mpcbench/stress.h"
#include "mpcbench/stress_run.h"

namespace mpcbench {
namespace {

VariantBench* solver_named(const std::string& name) {
  static const auto benches = make_variant_benches();
  for (const auto& b : benches)
    if (b->name() == name) return b.get();
  return nullptr;
}

TEST(StressInstances, EveryConstructionCarriesAValidCertificate) {
  VariantBench* s = solver_named("kin_coupled_hp25");
  if (!s) GTEST_SKIP() << "kin_coupled_hp25 is not built";
  for (int c = 0; c < kNumStressCategories; ++c)
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
      const StressInstance inst =
          make_stress_instance(static_cast<StressCategory>(c), s->num_variables(), s->row_spans(), seed);
      EXPECT_EQ(check_certificate(inst), "") << category_name(static_cast<StressCategory>(c)) << " seed " << seed;
      EXPECT_EQ(inst.feasible, c != static_cast<int>(StressCategory::kInfeasible));
    }
}

// A solver's mirrored rows (the second side of a shared-slack row, DenseQp::row_mirror) stay
// mirrors in every category: the row before with its first coefficient negated, so that the
// instance fits the solver's row storage.
TEST(StressInstances, MirroredRowsStayMirrors) {
  VariantBench* s = solver_named("dyn_coupled_hp25");
  if (!s) GTEST_SKIP() << "dyn_coupled_hp25 is not built";
  const auto& spans = s->row_spans();
  const int n = s->num_variables();
  int mirrors = 0;
  for (const auto& span : spans) mirrors += span.mirror ? 1 : 0;
  ASSERT_EQ(mirrors, 50);
  for (int c = 0; c < kNumStressCategories; ++c)
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      const StressInstance inst = make_stress_instance(static_cast<StressCategory>(c), n, spans, seed);
      for (std::size_t r = 1; r < spans.size(); ++r) {
        if (!spans[r].mirror) continue;
        const int b = spans[r].begin;
        ASSERT_NE(inst.qp.a(r, b), 0.0);
        EXPECT_EQ(inst.qp.a(r, b), -inst.qp.a(r - 1, b)) << category_name(static_cast<StressCategory>(c)) << " row " << r;
        for (int j = b + 1; j < spans[r].end; ++j)
          EXPECT_EQ(inst.qp.a(r, j), inst.qp.a(r - 1, j)) << category_name(static_cast<StressCategory>(c)) << " row " << r;
      }
    }
}

TEST(StressInstances, VerdictsFollowTheConstruction) {
  VariantBench* s = solver_named("kin_lat_hp10");
  if (!s) GTEST_SKIP() << "kin_lat_hp10 is not built";
  const StressInstance feasible = make_stress_instance(StressCategory::kWellConditioned, s->num_variables(), s->row_spans(), 3);
  const StressInstance infeasible = make_stress_instance(StressCategory::kInfeasible, s->num_variables(), s->row_spans(), 3);
  std::vector<double> star(feasible.x_star.begin(), feasible.x_star.end());  // unscaled: column scale 1
  const StressTolerances tol = stress_tolerances(false);
  EXPECT_EQ(judge(feasible, "optimal", star, tol).outcome, StressOutcome::kAgrees);
  std::vector<double> moved = star;
  moved[0] += 0.1;
  EXPECT_EQ(judge(feasible, "optimal", moved, tol).outcome, StressOutcome::kWrongOptimal);
  EXPECT_EQ(judge(feasible, "infeasible", star, tol).outcome, StressOutcome::kWrongInfeasible);
  EXPECT_EQ(judge(feasible, "max_iterations", star, tol).outcome, StressOutcome::kMaxIterations);
  EXPECT_EQ(judge(infeasible, "infeasible", star, tol).outcome, StressOutcome::kAgrees);
  EXPECT_EQ(judge(infeasible, "optimal", star, tol).outcome, StressOutcome::kWrongOptimal);
}

// Badly scaled kin_lat_hp25-sized QPs the solver once called optimal: after refinement an active
// side of a row scaled by ~1e-8 was violated 276 and 4e4 times its tolerance (seeds 1212, 2172), a
// bound with a multiplier of 5.6e10 was left 2e-4 inside (complementarity, seed 9927), and an
// inactive side was pushed past its tolerance (6722). The final check missed them: it measured
// violations against the largest |bound| of the whole QP and had no complementarity test.
TEST(StressRegressions, BadlyScaledQpsAreNeverWronglyOptimal) {
  VariantBench* s = solver_named("kin_lat_hp25");
  if (!s) GTEST_SKIP() << "kin_lat_hp25 is not built";
  for (std::uint64_t seed : {1212u, 2172u, 6722u, 9927u}) {
    const StressInstance inst =
        make_stress_instance(StressCategory::kBadlyScaled, s->num_variables(), s->row_spans(), 1000 + seed);
    ASSERT_EQ(check_certificate(inst), "");
    const SolveQpReport r = s->solve(inst.qp, 1);
    const StressVerdict v = judge(inst, r.status, r.x, stress_tolerances(false));
    EXPECT_NE(v.outcome, StressOutcome::kWrongOptimal) << "seed " << seed << ": " << r.status << ", violation "
                                                       << v.violation << ", objective error " << v.objective_error;
  }
}

// Feasible QPs answered "infeasible" by a certificate whose gap was the rounding of its own sum
// (5.7e-16 and 1.1e-6 of |b_p| + Σ|r_j b_j| in double and float): instances of
// `mpcbench --stress 3000 --seed 14` (#70, #146) and `--stress 20000 --seed 1` (#671, #13895);
// and one whose gap 1.0e-15 was below what eᵀx amounts to at the iterate, Σ|eₖxₖ| = 3e-15
// (`--stress 100000 --seed 1` #35957).
TEST(StressRegressions, FeasibleQpsAreNeverCertifiedInfeasible) {
  struct Case {
    const char* solver;
    StressCategory category;
    std::uint64_t seed;
    long long instance;
  };
  for (const Case& c : {Case{"axis_jerk_hp40", StressCategory::kBadlyScaled, 14, 70},
                        Case{"dyn_coupled_hp25_float", StressCategory::kRankDeficient, 14, 146},
                        Case{"dyn_coupled_hp25_float", StressCategory::kRankDeficient, 1, 671},
                        Case{"axis_jerk_hp40", StressCategory::kBadlyScaled, 1, 13895},
                        Case{"dyn_lat_hp25", StressCategory::kBadlyScaled, 1, 35957}}) {
    VariantBench* s = solver_named(c.solver);
    if (!s) GTEST_SKIP() << c.solver << " is not built";
    const StressInstance inst = make_stress_instance(c.category, s->num_variables(), s->row_spans(),
                                                     stress_instance_seed(c.seed, c.instance), s->single_precision());
    ASSERT_EQ(check_certificate(inst), "");
    ASSERT_TRUE(inst.feasible);
    const SolveQpReport r = s->solve(inst.qp, 1);
    EXPECT_NE(r.status, "infeasible") << c.solver << " #" << c.instance << " of seed " << c.seed;
  }
}

// A feasible badly scaled QP whose optimum holds x₃ at its upper bound against a gradient of
// 6.6e12: the steps left x₃ 3.7e-10 inside (within the tolerance), which cost 2.4e-6 of the
// objective (`--stress 100000 --seed 1` #90400). Active bounds are now met exactly.
TEST(StressRegressions, ActiveBoundsAreMetExactly) {
  VariantBench* s = solver_named("point_mass");
  if (!s) GTEST_SKIP() << "point_mass is not built";
  const StressInstance inst = make_stress_instance(StressCategory::kBadlyScaled, s->num_variables(), s->row_spans(),
                                                   stress_instance_seed(1, 90400), s->single_precision());
  ASSERT_EQ(check_certificate(inst), "");
  const SolveQpReport r = s->solve(inst.qp, 1);
  const StressVerdict v = judge(inst, r.status, r.x, stress_tolerances(false));
  EXPECT_EQ(v.outcome, StressOutcome::kAgrees) << r.status << ", violation " << v.violation << ", objective error "
                                               << v.objective_error;
}

}  // namespace
}  // namespace mpcbench
