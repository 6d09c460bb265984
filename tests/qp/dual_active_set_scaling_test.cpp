// Scale awareness of the dual active-set QP solver (templates/qp/dual_active_set.inc): scaling
// the objective (H, f) by s changes neither the minimiser nor its status, and scaling a row
// (a, lbA, ubA) changes neither either. The reference is Ipopt on the unscaled QP. And a point
// whose KKT residuals miss the tolerance is never reported optimal (huge gradient entries).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "dual_active_set_host.h"
#include "ipopt_qp.h"
#include "random_qp.h"
#include "test_instances.h"

namespace {

using qp_testing::RandomQpOptions;
using qp_testing::RefQp;

constexpr int kN = 10, kM = 24;

struct Problem {
  qp_host::DenseQp<kN, kM> qp;
  qp_host::QpWorkspace<kN, kM> ws;
  qp_host::QpResult<kN, kM> result;
  Problem() { qp_host::qp_reset(ws); }
};

qp_host::QpStatus solve(const RefQp& ref, Problem& p) {
  qp_testing::to_fixed<kN, kM>(ref, p.qp);
  qp_host::qp_reset(p.ws);
  return qp_host::qp_solve(p.qp, qp_host::QpSettings{1e-9, 1000, false, 0}, p.ws, p.result);
}

RefQp random_qp(std::uint64_t seed) {
  RandomQpOptions o;
  o.n = kN;
  o.m = kM;
  return qp_testing::random_mpc_qp(seed, o);
}

class ObjectiveScale : public ::testing::TestWithParam<double> {};

TEST_P(ObjectiveScale, SameMinimiserAsTheUnscaledQp) {
  const double s = GetParam();
  auto p = std::make_unique<Problem>();
  for (std::uint64_t seed = 31000; seed < 31000 + static_cast<std::uint64_t>(test_instances(40)); ++seed) {
    const RefQp ref = random_qp(seed);
    const mpcgen::reference::IpoptQpResult expected = mpcgen::reference::solve_with_ipopt(ref);
    ASSERT_TRUE(expected.ok) << "seed " << seed;
    RefQp scaled = ref;
    scaled.H *= s;
    scaled.f *= s;
    ASSERT_EQ(solve(scaled, *p), qp_host::QpStatus::kOptimal) << "seed " << seed << " scale " << s;
    double error = 0;
    for (int i = 0; i < kN; ++i) error = std::max(error, std::fabs(p->result.x[i] - expected.x[i]));
    EXPECT_LE(error, 1e-6 * (1 + expected.x.lpNorm<Eigen::Infinity>())) << "seed " << seed << " scale " << s;
  }
}

INSTANTIATE_TEST_SUITE_P(DualActiveSetScaling, ObjectiveScale, ::testing::Values(1e-15, 1e-8, 1e8, 1e15));

class RowScale : public ::testing::TestWithParam<double> {};

TEST_P(RowScale, SameMinimiserAsTheUnscaledQp) {
  const double s = GetParam();
  auto p = std::make_unique<Problem>();
  for (std::uint64_t seed = 32000; seed < 32000 + static_cast<std::uint64_t>(test_instances(40)); ++seed) {
    const RefQp ref = random_qp(seed);
    const mpcgen::reference::IpoptQpResult expected = mpcgen::reference::solve_with_ipopt(ref);
    ASSERT_TRUE(expected.ok) << "seed " << seed;
    RefQp scaled = ref;
    for (int r = 0; r < kM; r += 2) {  // every other row, so the rows differ in scale
      scaled.A.row(r) *= s;
      if (std::fabs(scaled.lbA[r]) < 1e20) scaled.lbA[r] *= s;
      if (std::fabs(scaled.ubA[r]) < 1e20) scaled.ubA[r] *= s;
    }
    ASSERT_EQ(solve(scaled, *p), qp_host::QpStatus::kOptimal) << "seed " << seed << " scale " << s;
    double error = 0;
    for (int i = 0; i < kN; ++i) error = std::max(error, std::fabs(p->result.x[i] - expected.x[i]));
    EXPECT_LE(error, 1e-6 * (1 + expected.x.lpNorm<Eigen::Infinity>())) << "seed " << seed << " scale " << s;
  }
}

INSTANTIATE_TEST_SUITE_P(DualActiveSetScaling, RowScale, ::testing::Values(1e-6, 1e6));

// One gradient entry of 1e18: whatever status is returned, `optimal` must come with a point that
// is primal feasible and whose objective is no worse than that of Ipopt's (polished) solution.
TEST(DualActiveSetScaling, HugeGradientEntryIsOptimalOnlyWithAMinimiser) {
  auto p = std::make_unique<Problem>();
  int optimal = 0;
  for (std::uint64_t seed = 33000; seed < 33020; ++seed) {
    RefQp ref = random_qp(seed);
    ref.f[3] = 1e18;
    const qp_host::QpStatus status = solve(ref, *p);
    if (status != qp_host::QpStatus::kOptimal) continue;
    ++optimal;
    Eigen::VectorXd x(kN);
    for (int i = 0; i < kN; ++i) x[i] = p->result.x[i];
    EXPECT_LE(mpcgen::reference::kkt_residuals(ref, x, Eigen::VectorXd::Zero(kM), Eigen::VectorXd::Zero(kN)).primal,
              1e-6)
        << "seed " << seed;
    const mpcgen::reference::IpoptQpResult r = mpcgen::reference::solve_with_ipopt(ref);
    if (r.ok) {
      EXPECT_LE(p->result.objective, r.objective + 1e-9 * std::fabs(r.objective)) << "seed " << seed;
    }
  }
  std::printf("[ stats    ] f[3] = 1e18: %d of 20 reported optimal\n", optimal);
}

}  // namespace
