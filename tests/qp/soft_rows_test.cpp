// Soft rows of the dual active-set QP solver (templates/qp/dual_active_set.inc, SOFT ROWS): an
// exact penalty rho·v + q·v² per row side, v its violation, handled in the dual (multiplier
// capped by rho) with no slack variable. Checked against analytic solutions and against Ipopt
// on the equivalent QP with one explicit slack variable per soft row.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "dual_active_set_host.h"
#include "random_qp.h"
#include "test_instances.h"

namespace {

using mpcgen::reference::solve_with_ipopt;
using qp_testing::RefQp;

// E: steepest edge (STEEPEST EDGE).
template <int N, int M, bool E = false>
struct SoftProblem {
  qp_host::DenseQp<N, M, (M > 0 ? M : 1) * N, true> qp;
  qp_host::QpWorkspace<N, M, true, E> ws;
  qp_host::QpResult<N, M> result;
  SoftProblem() {
    qp_host::qp_reset(ws);
    for (int r = 0; r < M; ++r) qp.row_penalty[r] = qp.row_quadratic[r] = 0;
  }
  qp_host::QpStatus solve(bool warm = false) {
    return qp_host::qp_solve(qp, qp_host::QpSettings{1e-10, 1000, warm, 0}, ws, result);
  }
};

// min ½(x − c)² + ρ·max(0, x − 1) + q·max(0, x − 1)²: the row x ≤ 1 saturates for c > 1 + ρ.
double analytic_1d(double c, double rho, double q) {
  if (c <= 1) return c;
  if (c <= 1 + rho) return 1;
  return (c - rho + 2 * q) / (1 + 2 * q);
}

void set_1d(SoftProblem<1, 1>& p, double c, double rho, double q) {
  p.qp.h(0, 0) = 1;
  p.qp.f[0] = -c;
  p.qp.lb[0] = -1e20;
  p.qp.ub[0] = 1e20;
  p.qp.row_begin[0] = 0;
  p.qp.row_end[0] = 1;
  qp_host::qp_pack_rows(p.qp);
  p.qp.coefficient(0, 0) = 1;
  p.qp.lbA[0] = -1e20;
  p.qp.ubA[0] = 1;
  p.qp.row_penalty[0] = rho;
  p.qp.row_quadratic[0] = q;
}

TEST(QpSoftRows, OneRowAgainstAnalyticSolution) {
  for (double q : {0.0, 0.5, 10.0}) {
    for (double c : {-2.0, 0.5, 1.0, 1.5, 3.0, 3.5, 10.0}) {
      SoftProblem<1, 1> p;
      set_1d(p, c, 2.0, q);
      ASSERT_EQ(p.solve(), qp_host::QpStatus::kOptimal) << "c " << c << " q " << q;
      const double x = analytic_1d(c, 2.0, q);
      EXPECT_NEAR(p.result.x[0], x, 1e-12) << "c " << c << " q " << q;
      // y = ∂penalty: x − c + y = 0
      EXPECT_NEAR(p.result.y_rows[0], c - x, 1e-12) << "c " << c << " q " << q;
      const double v = std::max(0.0, x - 1);
      EXPECT_NEAR(p.result.objective, 0.5 * x * x - c * x + 2.0 * v + q * v * v, 1e-12);
      EXPECT_EQ(p.result.primal_residual, 0.0);
    }
  }
}

// Two variables, two soft rows that saturate and a hard bound that pushes one back inside:
// min ½‖x − (5, 5)‖² + ρ·max(0, x₀ − 1) + ρ·max(0, x₀ + x₁ − 2), x₁ ≤ 0.5 (hard).
// ρ = 1: x₁ = 0.5 (bound), x₀ + x₁ − 2 > 0 and x₀ − 1 > 0 ⇒ x₀ = 5 − 2ρ = 3.
TEST(QpSoftRows, SaturatedRowsWithHardBound) {
  SoftProblem<2, 2> p;
  p.qp.h(0, 0) = p.qp.h(1, 1) = 1;
  p.qp.h(0, 1) = 0;
  p.qp.f[0] = p.qp.f[1] = -5;
  p.qp.lb[0] = p.qp.lb[1] = -1e20;
  p.qp.ub[0] = 1e20;
  p.qp.ub[1] = 0.5;
  p.qp.row_begin[0] = 0;
  p.qp.row_end[0] = 1;
  p.qp.row_begin[1] = 0;
  p.qp.row_end[1] = 2;
  qp_host::qp_pack_rows(p.qp);
  p.qp.coefficient(0, 0) = 1;
  p.qp.coefficient(1, 0) = p.qp.coefficient(1, 1) = 1;
  p.qp.lbA[0] = p.qp.lbA[1] = -1e20;
  p.qp.ubA[0] = 1;
  p.qp.ubA[1] = 2;
  p.qp.row_penalty[0] = p.qp.row_penalty[1] = 1;
  ASSERT_EQ(p.solve(), qp_host::QpStatus::kOptimal);
  EXPECT_NEAR(p.result.x[0], 3, 1e-12);
  EXPECT_NEAR(p.result.x[1], 0.5, 1e-12);
  EXPECT_NEAR(p.result.y_rows[0], 1, 1e-12);
  EXPECT_NEAR(p.result.y_rows[1], 1, 1e-12);
  EXPECT_NEAR(p.result.y_bounds[1], 5 - 0.5 - 1, 1e-12);
  // A larger penalty on the coupled row: ρ₁ = 10 keeps it at its bound, x₀ + x₁ = 2, x₁ = 0.5
  // ⇒ x₀ = 1.5 > 1 (row 0 saturated, y₀ = 1), y₁ = 5 − 1.5 − 1 = 2.5 < 10.
  p.qp.row_penalty[1] = 10;
  ASSERT_EQ(p.solve(true), qp_host::QpStatus::kOptimal);  // warm: starts from the saturation above
  EXPECT_NEAR(p.result.x[0], 1.5, 1e-12);
  EXPECT_NEAR(p.result.x[1], 0.5, 1e-12);
  EXPECT_NEAR(p.result.y_rows[0], 1, 1e-12);
  EXPECT_NEAR(p.result.y_rows[1], 2.5, 1e-12);
}

// A mirror row (DenseQp::row_mirror) with quadratic penalties, both rows saturated, so that H_eff
// takes the mirror's negated first coefficient: min ½‖x − (1, 10)‖² + Σᵣ ρvᵣ + q vᵣ², v₀ the
// violation of x₀ + x₁ ≤ 1 and v₁ that of −x₀ + x₁ ≤ 1 (row 1 mirrors row 0), ρ = 1, q = ½.
// Stationarity with both saturated: (1 + 4q)x = c − ρ(a₀ + a₁) + 2q(a₀ + a₁) ⇒ x = (1/3, 10/3),
// v = (8/3, 2), y = ρ + 2q·v = (11/3, 3).
TEST(QpSoftRows, MirroredRowsWithQuadraticPenaltiesAgainstAnalyticSolution) {
  SoftProblem<2, 2> p;
  p.qp.h(0, 0) = p.qp.h(1, 1) = 1;
  p.qp.h(0, 1) = 0;
  p.qp.f[0] = -1;
  p.qp.f[1] = -10;
  p.qp.lb[0] = p.qp.lb[1] = -1e20;
  p.qp.ub[0] = p.qp.ub[1] = 1e20;
  for (int r = 0; r < 2; ++r) {
    p.qp.row_begin[r] = 0;
    p.qp.row_end[r] = 2;
    p.qp.lbA[r] = -1e20;
    p.qp.ubA[r] = 1;
    p.qp.row_penalty[r] = 1;
    p.qp.row_quadratic[r] = 0.5;
  }
  p.qp.row_mirror[1] = true;
  ASSERT_TRUE(qp_host::qp_pack_rows(p.qp));
  p.qp.coefficient(0, 0) = p.qp.coefficient(0, 1) = 1;
  ASSERT_EQ(p.solve(), qp_host::QpStatus::kOptimal);
  EXPECT_NEAR(p.result.x[0], 1.0 / 3, 1e-12);
  EXPECT_NEAR(p.result.x[1], 10.0 / 3, 1e-12);
  EXPECT_NEAR(p.result.y_rows[0], 11.0 / 3, 1e-12);
  EXPECT_NEAR(p.result.y_rows[1], 3, 1e-12);
  EXPECT_NEAR(p.result.objective, 0.5 * (1.0 / 9 + 100.0 / 9) - 1.0 / 3 - 100.0 / 3 + (8.0 / 3 + 32.0 / 9) + (2 + 2), 1e-12);
}

// The shifted warm start moves saturations with their rows: row 1's saturation to row 0, and
// row 1 (which no row moves to) starts unsaturated. The warm solve from there still ends at the
// penalised problem's solution.
TEST(QpSoftRows, ShiftedWarmStartMovesSaturations) {
  SoftProblem<1, 2> p;
  p.qp.h(0, 0) = 1;
  p.qp.f[0] = -5;
  p.qp.lb[0] = -1e20;
  p.qp.ub[0] = 1e20;
  for (int r = 0; r < 2; ++r) {
    p.qp.row_begin[r] = 0;
    p.qp.row_end[r] = 1;
  }
  qp_host::qp_pack_rows(p.qp);
  p.qp.coefficient(0, 0) = p.qp.coefficient(1, 0) = 1;
  p.qp.lbA[0] = p.qp.lbA[1] = -1e20;
  // min ½x² − 5x + 10·max(0, x − 3) + max(0, x − 1): x = 3, where 3 − 5 + 1 + y₀ = 0 gives
  // y₀ = 1 ≤ 10 on row 0, and row 1 is violated with its multiplier at its cap ρ₁ = 1.
  p.qp.ubA[0] = 3;
  p.qp.ubA[1] = 1;
  p.qp.row_penalty[0] = 10;
  p.qp.row_penalty[1] = 1;
  ASSERT_EQ(p.solve(true), qp_host::QpStatus::kOptimal);
  EXPECT_NEAR(p.result.x[0], 3, 1e-12);
  ASSERT_EQ(p.ws.saturated[0], 0);
  ASSERT_EQ(p.ws.saturated[1], 2);  // the upper side of row 1
  const int to_earlier[3] = {-1, 0, -1};
  qp_host::qp_shift_warm_start(p.qp, p.ws, to_earlier);
  EXPECT_EQ(p.ws.saturated[0], 2);
  EXPECT_EQ(p.ws.saturated[1], 0);
  // Row 0 now starts saturated although its penalty holds it: the solve ends that saturation.
  ASSERT_EQ(p.solve(true), qp_host::QpStatus::kOptimal);
  EXPECT_NEAR(p.result.x[0], 3, 1e-12);
  EXPECT_NEAR(p.result.y_rows[0], 1, 1e-12);
  EXPECT_NEAR(p.result.y_rows[1], 1, 1e-12);
}

// A saturation that must end: warm started from a solve where the row was violated, the
// next problem has its minimiser inside; the reversal enters and the saturation ends.
TEST(QpSoftRows, WarmStartedSaturationEnds) {
  for (double q : {0.0, 3.0}) {
    SoftProblem<1, 1> p;
    set_1d(p, 10, 2.0, q);
    ASSERT_EQ(p.solve(true), qp_host::QpStatus::kOptimal);
    EXPECT_EQ(p.ws.saturated[0], 2);
    for (double c : {0.2, 2.5, 8.0, -1.0}) {
      set_1d(p, c, 2.0, q);
      ASSERT_EQ(p.solve(true), qp_host::QpStatus::kOptimal) << c;
      EXPECT_NEAR(p.result.x[0], analytic_1d(c, 2.0, q), 1e-12) << c << " q " << q;
      EXPECT_NEAR(p.result.y_rows[0], c - p.result.x[0], 1e-12) << c << " q " << q;
    }
  }
}

// The soft QP as an explicit-slack QP for Ipopt: one slack s_r ≥ 0 per soft row with cost
// ρ s + q s², lbA − s ≤ a x ≤ ubA + s (one slack serves both sides: at most one is violated).
RefQp explicit_slacks(const RefQp& qp, const Eigen::VectorXd& rho, const Eigen::VectorXd& quad) {
  const int n = static_cast<int>(qp.H.rows()), m = static_cast<int>(qp.A.rows());
  RefQp out;
  out.H = Eigen::MatrixXd::Zero(n + m, n + m);
  out.H.topLeftCorner(n, n) = qp.H;
  out.f = Eigen::VectorXd::Zero(n + m);
  out.f.head(n) = qp.f;
  out.lb = Eigen::VectorXd::Constant(n + m, 0.0);
  out.ub = Eigen::VectorXd::Constant(n + m, 0.0);
  out.lb.head(n) = qp.lb;
  out.ub.head(n) = qp.ub;
  out.A = Eigen::MatrixXd::Zero(2 * m, n + m);
  out.lbA = Eigen::VectorXd::Constant(2 * m, -1e20);
  out.ubA = Eigen::VectorXd::Constant(2 * m, 1e20);
  for (int r = 0; r < m; ++r) {
    out.A.block(2 * r, 0, 1, n) = qp.A.row(r);
    out.A.block(2 * r + 1, 0, 1, n) = qp.A.row(r);
    out.lbA[2 * r] = qp.lbA[r];
    out.ubA[2 * r + 1] = qp.ubA[r];
    if (rho[r] > 0) {
      out.A(2 * r, n + r) = 1;
      out.A(2 * r + 1, n + r) = -1;
      out.H(n + r, n + r) = 2 * quad[r];
      out.f[n + r] = rho[r];
      out.ub[n + r] = 1e20;
    }
  }
  // Ipopt needs no strict convexity in s (the penalty is linear): fine for an interior point.
  return out;
}

// kMirrors: some rows are the row before with the first coefficient negated, which to_fixed()
// stores as mirror rows (DenseQp::row_mirror); their quadratic penalty enters H_eff by them.
// max_iterations_allowed: solves that may end at max_iterations (quadratic weights: see
// QuadraticPenaltyAgainstIpoptExplicitSlacks); every other one must be optimal and agree.
template <bool kQuadratic, bool kSteepestEdge = false, bool kMirrors = false>
void random_against_ipopt(int instances, int max_iterations_allowed = 0) {
  constexpr int N = 10, M = 16;
  int saturated_instances = 0;
  int weighted_instances = 0;  // solves long enough to form the steepest-edge weights
  int mirrored_rows = 0;
  int at_max_iterations = 0;
  for (int trial = 0; trial < test_instances(instances); ++trial) {
    qp_testing::RandomQpOptions o;
    o.n = N;
    o.m = M;
    o.target_scale = 4.0;
    o.mirrored_pair_fraction = kMirrors ? 0.5 : 0.0;
    RefQp ref = qp_testing::random_mpc_qp(9000 + static_cast<std::uint64_t>(trial), o);
    std::mt19937_64 rng(77 + static_cast<std::uint64_t>(trial));
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    Eigen::VectorXd rho = Eigen::VectorXd::Zero(M), quad = Eigen::VectorXd::Zero(M);
    for (int r = 0; r < M; ++r) {
      if (uni(rng) < 0.6) {  // soft, with penalties from "barely binding" to "almost hard"
        rho[r] = std::pow(10.0, -1.0 + 3.0 * uni(rng));
        if (kQuadratic) quad[r] = std::pow(10.0, -1.0 + 2.0 * uni(rng));
      }
    }
    // Make the soft rows tighter so that they are violated.
    for (int r = 0; r < M; ++r) {
      if (rho[r] == 0) continue;
      if (ref.lbA[r] > -1e20 && ref.ubA[r] < 1e20) {
        const double mid = 0.5 * (ref.lbA[r] + ref.ubA[r]), half = 0.25 * (ref.ubA[r] - ref.lbA[r]);
        ref.lbA[r] = mid - half;
        ref.ubA[r] = mid + half;
      }
    }
    auto p = std::make_unique<SoftProblem<N, M, kSteepestEdge>>();
    qp_testing::to_fixed<N, M>(ref, p->qp);
    for (int r = 0; r < M; ++r) mirrored_rows += p->qp.row_mirror[r] ? 1 : 0;
    for (int r = 0; r < M; ++r) {
      p->qp.row_penalty[r] = rho[r];
      p->qp.row_quadratic[r] = quad[r];
    }
    const auto status = p->solve(trial % 2 == 1);
    weighted_instances += p->ws.edge_valid ? 1 : 0;
    const auto expected = solve_with_ipopt(explicit_slacks(ref, rho, quad));
    ASSERT_TRUE(expected.ok) << "trial " << trial;
    if (status == qp_host::QpStatus::kMaxIterations && at_max_iterations < max_iterations_allowed) {
      ++at_max_iterations;
      continue;
    }
    EXPECT_EQ(status, qp_host::QpStatus::kOptimal) << "trial " << trial;
    if (status != qp_host::QpStatus::kOptimal) continue;
    bool violated = false;
    for (int r = 0; r < M; ++r) {
      if (rho[r] > 0 && expected.x[N + r] > 1e-6) violated = true;
    }
    saturated_instances += violated ? 1 : 0;
    for (int i = 0; i < N; ++i) EXPECT_NEAR(p->result.x[i], expected.x[i], 1e-6) << "trial " << trial << " x" << i;
    EXPECT_NEAR(p->result.objective, expected.objective, 1e-6 * (1 + std::abs(expected.objective))) << "trial " << trial;
    // Row multipliers: the explicit QP's two half rows carry the soft row's y together. (Not with
    // mirror rows: where the variable of a mirrored pair's first column sits at a bound, the two
    // rows are one on that face and share their multiplier in any proportion; x is unique.)
    for (int r = 0; r < (kMirrors ? 0 : M); ++r) {
      const double y = expected.y_rows[2 * r] + expected.y_rows[2 * r + 1];
      EXPECT_NEAR(p->result.y_rows[r], y, 1e-5 * (1 + std::abs(y))) << "trial " << trial << " row " << r;
    }
  }
  // The test is about violated soft rows: most instances must have some.
  EXPECT_GE(saturated_instances, test_instances(instances) * 3 / 4);
  if (kMirrors) EXPECT_GE(mirrored_rows, test_instances(instances) * 2);
  if (kSteepestEdge) {
    std::printf("[ stats    ] %d of %d solves formed the steepest-edge weights\n", weighted_instances,
                test_instances(instances));
    EXPECT_GE(weighted_instances, test_instances(instances) / 2);
  }
}

TEST(QpSoftRows, L1PenaltyAgainstIpoptExplicitSlacks) { random_against_ipopt<false>(200); }
// With quadratic weights a saturation that begins or ends restarts the method (SOFT ROWS). A
// cold solve's restart used to begin from an empty set, take the same path to the same restart
// and end at max_iterations: 29 of these 200, every one a cold solve. Restarting from the set
// reached so far leaves 4 (and 5 of the mirrored 200) cycling through a few saturations until
// max_iterations: a known limit of the restarts, bounded here so that it cannot grow unseen.
TEST(QpSoftRows, QuadraticPenaltyAgainstIpoptExplicitSlacks) { random_against_ipopt<true>(200, 4); }
TEST(QpSoftRows, QuadraticPenaltyOnMirroredRowsAgainstIpopt) { random_against_ipopt<true, false, true>(200, 5); }
TEST(QpSoftRows, L1PenaltyWithSteepestEdgeAgainstIpopt) { random_against_ipopt<false, true>(200); }
TEST(QpSoftRows, L1PenaltyOnMirroredRowsAgainstIpopt) { random_against_ipopt<false, false, true>(200); }
TEST(QpSoftRows, L1PenaltyOnMirroredRowsWithSteepestEdgeAgainstIpopt) { random_against_ipopt<false, true, true>(200); }

// A soft row that contradicts a hard bound is paid for, not infeasible.
TEST(QpSoftRows, ContradictingSoftRowIsNotInfeasible) {
  SoftProblem<1, 1> p;
  set_1d(p, 0, 3.0, 0.0);
  p.qp.lbA[0] = 5;  // soft x ≥ 5
  p.qp.ubA[0] = 1e20;
  p.qp.ub[0] = 2;  // hard x ≤ 2 against soft x ≥ 5
  EXPECT_EQ(p.solve(), qp_host::QpStatus::kOptimal);
  EXPECT_NEAR(p.result.x[0], 2, 1e-12);
  EXPECT_NEAR(p.result.y_rows[0], -3, 1e-12);
  EXPECT_NEAR(p.result.y_bounds[0], 1, 1e-12);
}

}  // namespace
