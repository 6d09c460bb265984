// Tests of the emitted dual active-set QP solver (templates/qp/dual_active_set.inc) against
// analytic solutions and the polished Ipopt reference (tests/reference/ipopt_qp.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "dual_active_set_host.h"
#include "ipopt_qp.h"
#include "random_qp.h"
#include "test_instances.h"

namespace {

using mpcgen::reference::IpoptQpResult;
using mpcgen::reference::kkt_residuals;
using mpcgen::reference::KktResiduals;
using mpcgen::reference::solve_with_ipopt;
using qp_testing::RandomQpOptions;
using qp_testing::RefQp;
using qp_testing::to_fixed;

constexpr double kInf = 1e20;

// Everything one solve needs (allocated on the heap by the callers: N = 50 is ~100 kB).
// K: stored row coefficients (default: every row dense); E: steepest edge (STEEPEST EDGE).
template <int N, int M, int K = (M > 0 ? M : 1) * N, bool E = false>
struct Problem {
  qp_host::DenseQp<N, M, K> qp;
  qp_host::QpWorkspace<N, M, false, E> ws;
  qp_host::QpResult<N, M> result;
  Problem() { qp_host::qp_reset(ws); }
};

template <int N, int M>
struct ProblemF {
  qp_host_float::DenseQp<N, M> qp;
  qp_host_float::QpWorkspace<N, M> ws;
  qp_host_float::QpResult<N, M> result;
  ProblemF() { qp_host_float::qp_reset(ws); }
};

qp_host::QpSettings settings(double tol = 1e-10, int max_iterations = 1000, bool warm = false) {
  return qp_host::QpSettings{tol, max_iterations, warm, 0};
}

template <int N, int M, class Result>
void result_vectors(const Result& r, int m, Eigen::VectorXd& x, Eigen::VectorXd& yr,
                    Eigen::VectorXd& yb) {
  x.resize(N);
  yb.resize(N);
  yr.resize(m);
  for (int i = 0; i < N; ++i) {
    x[i] = static_cast<double>(r.x[i]);
    yb[i] = static_cast<double>(r.y_bounds[i]);
  }
  for (int j = 0; j < m; ++j) yr[j] = static_cast<double>(r.y_rows[j]);
}

// Empty reference QP with infinite bounds.
RefQp empty_qp(int n, int m) {
  RefQp qp;
  qp.H = Eigen::MatrixXd::Identity(n, n);
  qp.f = Eigen::VectorXd::Zero(n);
  qp.A = Eigen::MatrixXd::Zero(m, n);
  qp.lbA = Eigen::VectorXd::Constant(m, -kInf);
  qp.ubA = Eigen::VectorXd::Constant(m, kInf);
  qp.lb = Eigen::VectorXd::Constant(n, -kInf);
  qp.ub = Eigen::VectorXd::Constant(n, kInf);
  return qp;
}

template <int N, int M, int K, bool E>
qp_host::QpStatus solve_fixed(const RefQp& ref, Problem<N, M, K, E>& p, const qp_host::QpSettings& s) {
  to_fixed<N, M>(ref, p.qp);
  return qp_host::qp_solve(p.qp, s, p.ws, p.result);
}

// ---- (a) unconstrained -----------------------------------------------------------------------

template <int N, int M>
void check_unconstrained(std::uint64_t seed) {
  RandomQpOptions o;
  o.n = N;
  o.m = M;
  RefQp ref = qp_testing::random_mpc_qp(seed, o);
  ref.lb.setConstant(-kInf);
  ref.ub.setConstant(kInf);
  ref.lbA.setConstant(-kInf);
  ref.ubA.setConstant(kInf);
  const Eigen::VectorXd expected = -ref.H.llt().solve(ref.f);
  auto p = std::make_unique<Problem<N, M>>();
  ASSERT_EQ(solve_fixed(ref, *p, settings()), qp_host::QpStatus::kOptimal);
  EXPECT_EQ(p->result.iterations, 0);
  EXPECT_EQ(p->result.active_count, 0);
  double err = 0;
  for (int i = 0; i < N; ++i) err = std::max(err, std::fabs(p->result.x[i] - expected[i]));
  EXPECT_LE(err, 1e-12 * (1.0 + expected.lpNorm<Eigen::Infinity>()));
  EXPECT_LE(p->result.dual_residual, 1e-11);
  EXPECT_EQ(p->result.primal_residual, 0.0);
  EXPECT_NEAR(p->result.objective, 0.5 * ref.f.dot(expected), 1e-10 * (1 + std::fabs(ref.f.dot(expected))));
}

TEST(DualActiveSet, UnconstrainedIsNewtonStepNoRows) { check_unconstrained<10, 0>(1); }
TEST(DualActiveSet, UnconstrainedIsNewtonStepInfiniteRows) { check_unconstrained<25, 30>(2); }
TEST(DualActiveSet, UnconstrainedIsNewtonStepLarge) { check_unconstrained<50, 0>(3); }

// ---- (b) analytic 2-variable cases ------------------------------------------------------------

TEST(DualActiveSet, TwoVariableBox) {
  // min ½‖x‖² − 2x₁ + 3x₂ on [−1, 1]²: x* = (1, −1); Hx + f + y = 0 ⇒ y = (1, −2).
  RefQp ref = empty_qp(2, 0);
  ref.f << -2, 3;
  ref.lb << -1, -1;
  ref.ub << 1, 1;
  Problem<2, 0> p;
  ASSERT_EQ(solve_fixed(ref, p, settings()), qp_host::QpStatus::kOptimal);
  EXPECT_DOUBLE_EQ(p.result.x[0], 1.0);
  EXPECT_DOUBLE_EQ(p.result.x[1], -1.0);
  EXPECT_NEAR(p.result.y_bounds[0], 1.0, 1e-14);   // upper side active ⇒ y > 0
  EXPECT_NEAR(p.result.y_bounds[1], -2.0, 1e-14);  // lower side active ⇒ y < 0
  EXPECT_EQ(p.result.active_count, 2);
  EXPECT_NEAR(p.result.objective, 0.5 * 2 - 2 - 3, 1e-14);
}

TEST(DualActiveSet, TwoVariableCoupledBoxAndRow) {
  // H = [[2, 1], [1, 2]], f = (−6, −6), x ≤ 1.5 (bounds), x₁ + x₂ ≤ 2 (row).
  // Unconstrained: x = (2, 2). With the row active and symmetry: x = (1, 1),
  // Hx + f = (−3, −3) = −y_row·(1, 1) ⇒ y_row = 3 > 0 (upper side), bounds inactive.
  RefQp ref = empty_qp(2, 1);
  ref.H << 2, 1, 1, 2;
  ref.f << -6, -6;
  ref.ub << 1.5, 1.5;
  ref.A << 1, 1;
  ref.ubA << 2;
  Problem<2, 1> p;
  ASSERT_EQ(solve_fixed(ref, p, settings()), qp_host::QpStatus::kOptimal);
  EXPECT_NEAR(p.result.x[0], 1.0, 1e-14);
  EXPECT_NEAR(p.result.x[1], 1.0, 1e-14);
  EXPECT_NEAR(p.result.y_rows[0], 3.0, 1e-13);
  EXPECT_EQ(p.result.y_bounds[0], 0.0);
  EXPECT_EQ(p.result.y_bounds[1], 0.0);
  // A lower-side row: min ½‖x‖² s.t. x₁ − x₂ ≥ 1 ⇒ x = (½, −½), x + y·(1, −1) = 0 ⇒ y = −½.
  RefQp ref2 = empty_qp(2, 1);
  ref2.A << 1, -1;
  ref2.lbA << 1;
  Problem<2, 1> p2;
  ASSERT_EQ(solve_fixed(ref2, p2, settings()), qp_host::QpStatus::kOptimal);
  EXPECT_NEAR(p2.result.x[0], 0.5, 1e-15);
  EXPECT_NEAR(p2.result.x[1], -0.5, 1e-15);
  EXPECT_NEAR(p2.result.y_rows[0], -0.5, 1e-15);  // x + y·a = 0 with a = (1, −1)
}

TEST(DualActiveSet, DegenerateVertexWithDependentConstraints) {
  // x₁ ≤ ½, x₂ ≤ ½ (bounds), x₁ + x₂ ≤ 1 (row) and a duplicate of that row; all four are
  // active at x* = (½, ½) but only two are independent. f = −(10, 10), H = I.
  RefQp ref = empty_qp(2, 2);
  ref.f << -10, -10;
  ref.ub << 0.5, 0.5;
  ref.A << 1, 1, 1, 1;
  ref.ubA << 1, 1;
  Problem<2, 2> p;
  ASSERT_EQ(solve_fixed(ref, p, settings()), qp_host::QpStatus::kOptimal);
  EXPECT_NEAR(p.result.x[0], 0.5, 1e-14);
  EXPECT_NEAR(p.result.x[1], 0.5, 1e-14);
  EXPECT_LE(p.result.active_count, 2);
  Eigen::VectorXd x, yr, yb;
  result_vectors<2, 2>(p.result, 2, x, yr, yb);
  const KktResiduals k = kkt_residuals(ref, x, yr, yb);
  EXPECT_LE(k.max(), 1e-13);
  EXPECT_LE(p.result.dual_residual, 1e-13);
}

TEST(DualActiveSet, DependentNormalForcesDrop) {
  // min ½‖x‖² + 3x₁ + 3x₂, x ≥ 1, x₁ + x₂ ≥ 1. From x = (−3, −3) the row is the most violated
  // (7/√2 > 4) and is added: x = (½, ½). Then x₁ ≥ 1 (full step to (1, 0)), then x₂ ≥ 1, whose
  // normal e₂ = (1, 1) − e₁ is in the span of the active normals: z = 0, a pure dual step drops
  // the row, and x₂ ≥ 1 is added. 4 steps: add, add, drop, add.
  RefQp ref = empty_qp(2, 1);
  ref.f << 3, 3;  // unconstrained x = (−3, −3)
  ref.lb << 1, 1;
  ref.A << 1, 1;
  ref.lbA << 1;
  Problem<2, 1> p;
  ASSERT_EQ(solve_fixed(ref, p, settings()), qp_host::QpStatus::kOptimal);
  EXPECT_NEAR(p.result.x[0], 1.0, 1e-14);
  EXPECT_NEAR(p.result.x[1], 1.0, 1e-14);
  EXPECT_NEAR(p.result.y_rows[0], 0.0, 1e-14);  // row x₁ + x₂ = 2 > 1 inactive at the end
  EXPECT_NEAR(p.result.y_bounds[0], -4.0, 1e-13);
  EXPECT_NEAR(p.result.y_bounds[1], -4.0, 1e-13);
  EXPECT_EQ(p.result.iterations, 4);
  EXPECT_EQ(p.result.active_count, 2);
}

TEST(DualActiveSet, EqualBoundsAndEqualityRows) {
  // lb == ub on x₀ and an equality row x₁ + x₂ + x₃ = 1 (two inequalities each).
  RefQp ref = empty_qp(4, 1);
  ref.H.diagonal() << 1, 2, 3, 4;
  ref.f << 1, -1, 2, -3;
  ref.lb[0] = ref.ub[0] = 0.25;
  ref.A << 0, 1, 1, 1;
  ref.lbA << 1;
  ref.ubA << 1;
  Problem<4, 1> p;
  ASSERT_EQ(solve_fixed(ref, p, settings()), qp_host::QpStatus::kOptimal);
  const IpoptQpResult r = solve_with_ipopt(ref);
  ASSERT_TRUE(r.ok);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(p.result.x[i], r.x[i], 1e-10) << i;
  EXPECT_NEAR(p.result.x[0], 0.25, 1e-15);
  EXPECT_NEAR(p.result.x[1] + p.result.x[2] + p.result.x[3], 1.0, 1e-14);
  Eigen::VectorXd x, yr, yb;
  result_vectors<4, 1>(p.result, 1, x, yr, yb);
  EXPECT_LE(kkt_residuals(ref, x, yr, yb).max(), 1e-12);
}

TEST(DualActiveSet, DependentEqualities) {
  // x₀ fixed at 0.3 (lb == ub), x₀ + x₁ = 1 twice, and 2x₀ + 2x₁ = 2: four equalities (eight
  // inequalities) of rank 2. min ½‖x‖² + (1, 2, 3)ᵀx ⇒ x = (0.3, 0.7, −3).
  RefQp ref = empty_qp(3, 3);
  ref.f << 1, 2, 3;
  ref.lb[0] = ref.ub[0] = 0.3;
  ref.A << 1, 1, 0, 1, 1, 0, 2, 2, 0;
  ref.lbA << 1, 1, 2;
  ref.ubA << 1, 1, 2;
  Problem<3, 3> p;
  ASSERT_EQ(solve_fixed(ref, p, settings()), qp_host::QpStatus::kOptimal);
  EXPECT_NEAR(p.result.x[0], 0.3, 1e-15);
  EXPECT_NEAR(p.result.x[1], 0.7, 1e-15);
  EXPECT_NEAR(p.result.x[2], -3.0, 1e-15);
  EXPECT_EQ(p.result.active_count, 2);
  Eigen::VectorXd x, yr, yb;
  result_vectors<3, 3>(p.result, 3, x, yr, yb);
  EXPECT_LE(kkt_residuals(ref, x, yr, yb).max(), 1e-14);
}

TEST(DualActiveSet, RoundedLinearDependence) {
  // Rows 4..11 are combinations 0.1·aᵢ − 0.7·aⱼ (+ 0.3·aₖ) of rows 0..3, rounded; x̂ is
  // feasible (rows 0..3 tight, the others with slack 0, 0.02 or 0.04) and f pushes x out
  // through the combination rows. Four combinations become active first; the next violated one
  // is dependent on them only up to rounding (‖d₂‖/‖d‖ ~ 1e-16, not 0), so the dependence test
  // must turn it into a dual step + drop instead of a huge primal step.
  constexpr int n = 8, m = 12;
  std::mt19937_64 rng(42);
  std::normal_distribution<double> g(0.0, 1.0);
  RefQp ref = empty_qp(n, m);
  Eigen::MatrixXd G(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) G(i, j) = g(rng);
  ref.H = G.transpose() * G + 0.1 * Eigen::MatrixXd::Identity(n, n);
  for (int r = 0; r < 4; ++r)
    for (int j = 0; j < n; ++j) ref.A(r, j) = g(rng);
  for (int r = 4; r < m; ++r) {
    const int i = r % 4, j = (r + 1) % 4, k = (r + 2) % 4;
    ref.A.row(r) = 0.1 * ref.A.row(i) - 0.7 * ref.A.row(j) + (r >= 8 ? 0.3 : 0.0) * ref.A.row(k);
  }
  Eigen::VectorXd xhat(n);
  for (int j = 0; j < n; ++j) xhat[j] = g(rng);
  ref.ubA = ref.A * xhat;
  for (int r = 4; r < m; ++r) ref.ubA[r] += 0.02 * (r % 3);
  ref.f = -ref.H * (xhat + 3.0 * ref.A.bottomRows(m - 4).colwise().sum().transpose());
  Problem<n, m> p;
  ASSERT_EQ(solve_fixed(ref, p, settings()), qp_host::QpStatus::kOptimal);
  EXPECT_LE(p.result.active_count, 4);  // at most rank(A) = 4 independent normals
  EXPECT_GT(p.result.iterations, p.result.active_count);  // the dependent step dropped one
  Eigen::VectorXd x, yr, yb;
  result_vectors<n, m>(p.result, m, x, yr, yb);
  const KktResiduals k = kkt_residuals(ref, x, yr, yb);
  EXPECT_LE(k.max(), 1e-9);
  const IpoptQpResult r = solve_with_ipopt(ref);
  ASSERT_TRUE(r.ok);
  EXPECT_LE((x - r.x).lpNorm<Eigen::Infinity>(), 1e-8);
}

TEST(DualActiveSet, ZeroRowIsHarmlessWhenFeasible) {
  RefQp ref = empty_qp(3, 2);
  ref.f << 1, 2, 3;
  ref.lbA << -1, -kInf;  // row 0 is all zeros: 0 ∈ [−1, 1]
  ref.ubA << 1, 0.5;
  ref.A.row(1) << 0, -1, 0;  // −x₂ ≤ 0.5 ⇒ x₂ ≥ −0.5
  Problem<3, 2> p;
  ASSERT_EQ(solve_fixed(ref, p, settings()), qp_host::QpStatus::kOptimal);
  EXPECT_NEAR(p.result.x[0], -1.0, 1e-15);
  EXPECT_NEAR(p.result.x[1], -0.5, 1e-15);
  EXPECT_NEAR(p.result.x[2], -3.0, 1e-15);
  // The same zero row demanding 0 ≥ 1 is infeasible.
  ref.lbA[0] = 1;
  ref.ubA[0] = 2;
  Problem<3, 2> q;
  EXPECT_EQ(solve_fixed(ref, q, settings()), qp_host::QpStatus::kInfeasible);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(q.result.x[i]));
}

// ---- (c) random MPC-like QPs against Ipopt ----------------------------------------------------

struct RandomStats {
  int count = 0;
  int polished = 0;
  double max_x_error = 0;
  double max_obj_error = 0;
  double max_kkt = 0;
  double total_active = 0;
  int total_iterations = 0;
  int reference_failures = 0;  // Ipopt + polish failed: the KKT certificate alone is checked
};

template <int N, int M, int K = (M > 0 ? M : 1) * N, bool E = false>
void run_random(std::uint64_t seed0, int count, const RandomQpOptions& base, RandomStats& st,
                bool allow_reference_failure = false) {
  auto p = std::make_unique<Problem<N, M, K, E>>();
  for (int t = 0; t < test_instances(count); ++t) {
    const std::uint64_t seed = seed0 + static_cast<std::uint64_t>(t);
    const RefQp ref = qp_testing::random_mpc_qp(seed, base, N, M);
    const IpoptQpResult r = solve_with_ipopt(ref);
    if (!allow_reference_failure) {
      ASSERT_TRUE(r.ok) << "Ipopt failed, seed " << seed << " status " << r.ipopt_status;
    }
    qp_host::qp_reset(p->ws);
    const auto status = solve_fixed(ref, *p, settings(1e-10));
    ASSERT_EQ(status, qp_host::QpStatus::kOptimal) << "seed " << seed;

    Eigen::VectorXd x, yr, yb;
    result_vectors<N, M>(p->result, M, x, yr, yb);
    const double x_err = (x - r.x).lpNorm<Eigen::Infinity>();
    const double obj_err = std::fabs(p->result.objective - r.objective) / std::max(1.0, std::fabs(r.objective));
    const KktResiduals k = kkt_residuals(ref, x, yr, yb);
    if (r.ok) {
      EXPECT_LE(x_err, r.polished ? 1e-8 : 1e-6) << "seed " << seed;
      EXPECT_LE(obj_err, 1e-8) << "seed " << seed;
    } else {
      ++st.reference_failures;  // convex QP: the KKT checks below certify optimality on their own
    }
    EXPECT_LE(k.stationarity, 1e-8) << "seed " << seed;
    EXPECT_LE(k.primal, 1e-8) << "seed " << seed;
    EXPECT_LE(k.complementarity, 1e-8) << "seed " << seed;
    EXPECT_LE(k.sign, 0.0) << "seed " << seed;  // never a multiplier on a non-existent side
    // The solver's own residuals agree with the independent evaluation.
    EXPECT_NEAR(p->result.dual_residual, k.stationarity, 1e-9) << "seed " << seed;
    EXPECT_NEAR(p->result.primal_residual, k.primal, 1e-9) << "seed " << seed;
    EXPECT_NEAR(p->result.objective, mpcgen::reference::objective(ref, x), 1e-9 * (1 + std::fabs(r.objective)));

    ++st.count;
    st.polished += r.polished ? 1 : 0;
    if (r.ok) {
      st.max_x_error = std::max(st.max_x_error, x_err);
      st.max_obj_error = std::max(st.max_obj_error, obj_err);
    }
    st.max_kkt = std::max(st.max_kkt, k.max());
    st.total_active += p->result.active_count;
    st.total_iterations += p->result.iterations;
  }
}

void print_stats(const char* name, const RandomStats& st) {
  std::printf("[ stats    ] %s: %d QPs, %d Ipopt points polished, max |x-x_ipopt| %.2e, "
              "max rel obj err %.2e, max KKT %.2e, mean active %.1f, mean iterations %.1f, "
              "reference failures %d\n",
              name, st.count, st.polished, st.max_x_error, st.max_obj_error, st.max_kkt,
              st.total_active / std::max(1, st.count),
              static_cast<double>(st.total_iterations) / std::max(1, st.count), st.reference_failures);
}

TEST(DualActiveSetRandom, Size10) {
  RandomStats st;
  run_random<10, 24>(1000, 110, RandomQpOptions{}, st);
  print_stats("n=10 m=24", st);
  EXPECT_GE(st.total_active / st.count, 4.0);  // many active constraints
}

TEST(DualActiveSetRandom, Size25) {
  RandomStats st;
  run_random<25, 60>(2000, 110, RandomQpOptions{}, st);
  print_stats("n=25 m=60", st);
  EXPECT_GE(st.total_active / st.count, 10.0);
}

TEST(DualActiveSetRandom, Size50) {
  RandomStats st;
  run_random<50, 120>(3000, 110, RandomQpOptions{}, st);
  print_stats("n=50 m=120", st);
  EXPECT_GE(st.total_active / st.count, 20.0);
}

TEST(DualActiveSetRandom, PackedRowsSize50) {
  // Rows stored over their spans only, one after another (as the emitted solvers store them):
  // 3/4 of the dense storage, so row r does not start at r·N.
  RandomStats st;
  run_random<50, 120, 50 * 120 * 3 / 4>(3000, 60, RandomQpOptions{}, st);
  print_stats("packed rows n=50 m=120", st);
  EXPECT_GE(st.total_active / st.count, 20.0);
}

// Rows stored as mirrors of the row before (the two sides of a shared-slack row, as the emitted
// solvers store them): the same Ipopt agreement, with the distance and the steepest-edge rule
// (whose weights multiply J by the rows).
TEST(DualActiveSetRandom, MirroredRows) {
  RandomQpOptions o;
  o.mirrored_pair_fraction = 0.4;
  int mirrors = 0;
  for (std::uint64_t seed = 3000; seed < 3010; ++seed) {
    const RefQp ref = qp_testing::random_mpc_qp(seed, o, 50, 120);
    auto p = std::make_unique<Problem<50, 120>>();
    to_fixed<50, 120>(ref, p->qp);
    for (int r = 0; r < 120; ++r) mirrors += p->qp.row_mirror[r] ? 1 : 0;
  }
  EXPECT_GE(mirrors, 10 * 120 / 5);  // (≈ 0.4 / 1.4 of the rows)
  RandomStats st;
  run_random<50, 120>(3000, 60, o, st);
  run_random<50, 120, 50 * 120, true>(3000, 30, o, st);
  run_random<25, 60, 25 * 60, true>(5000, 30, [] {
    RandomQpOptions d = qp_testing::degenerate_qp_options();
    d.mirrored_pair_fraction = 0.4;
    return d;
  }(), st, true);
  print_stats("mirrored rows n=25/50", st);
  EXPECT_GE(st.total_active / st.count, 10.0);
}

// The steepest-edge rule (STEEPEST EDGE) changes the path only: the same Ipopt agreement, on
// vertex-like, face and degenerate QPs.
TEST(DualActiveSetRandom, SteepestEdge) {
  RandomStats st;
  run_random<50, 120, 50 * 120, true>(3000, 60, RandomQpOptions{}, st);
  run_random<50, 120, 50 * 120, true>(3500, 40, qp_testing::face_qp_options(), st);
  run_random<25, 60, 25 * 60, true>(5000, 40, qp_testing::degenerate_qp_options(), st, true);
  print_stats("steepest edge n=25/50", st);
}

TEST(DualActiveSetLayout, PackRowsPlacesRowsAfterEachOtherAndRejectsOverflow) {
  auto qp = std::make_unique<qp_host::DenseQp<4, 2, 5>>();
  qp->row_begin[0] = 0;
  qp->row_end[0] = 2;
  qp->row_begin[1] = 1;
  qp->row_end[1] = 4;
  qp->a[0] = 7.0;
  ASSERT_TRUE(qp_host::qp_pack_rows(*qp));
  EXPECT_EQ(qp->row_start[0], 0);
  EXPECT_EQ(qp->row_start[1], 2);
  EXPECT_EQ(qp->a[0], 0.0);  // zeroed
  qp->coefficient(1, 3) = 2.5;
  EXPECT_EQ(qp->a[4], 2.5);
  EXPECT_EQ(qp->a_at(1, 3), 2.5);
  EXPECT_EQ(qp->a_at(1, 0), 0.0);  // outside the span
  qp->row_end[1] = 5;  // past N
  EXPECT_FALSE(qp_host::qp_pack_rows(*qp));
  qp->row_end[1] = 4;
  qp->row_begin[0] = 0;
  qp->row_end[0] = 3;  // 3 + 3 values > 5
  EXPECT_FALSE(qp_host::qp_pack_rows(*qp));
}

// A mirror row (DenseQp::row_mirror) shares the row before's storage and negates its first
// coefficient; qp_pack_rows refuses a mirror with another span or at row 0.
TEST(DualActiveSetLayout, MirrorRowSharesTheStorageWithItsFirstCoefficientNegated) {
  auto qp = std::make_unique<qp_host::DenseQp<4, 3, 5>>();
  const int spans[3][2] = {{0, 3}, {0, 3}, {2, 4}};
  for (int r = 0; r < 3; ++r) {
    qp->row_begin[r] = spans[r][0];
    qp->row_end[r] = spans[r][1];
  }
  qp->row_mirror[1] = true;
  ASSERT_TRUE(qp_host::qp_pack_rows(*qp));  // 3 + 2 values: row 1 needs none of its own
  EXPECT_EQ(qp->row_start[1], qp->row_start[0]);
  EXPECT_EQ(qp->row_start[2], 3);
  qp->coefficient(0, 0) = -1.0;
  qp->coefficient(0, 2) = 4.0;
  const auto& read = *qp;
  EXPECT_EQ(read.coefficient(0, 0), -1.0);
  EXPECT_EQ(read.coefficient(1, 0), 1.0);  // negated
  EXPECT_EQ(read.coefficient(1, 2), 4.0);  // shared
  EXPECT_EQ(read.a_at(1, 0), 1.0);
  EXPECT_EQ(read.a_at(1, 3), 0.0);  // outside the span
  qp->row_end[1] = 2;  // not row 0's span
  EXPECT_FALSE(qp_host::qp_pack_rows(*qp));
  qp->row_end[1] = 3;
  qp->row_mirror[0] = true;  // row 0 has no row before it
  EXPECT_FALSE(qp_host::qp_pack_rows(*qp));
}

// The solver refuses a mirror row whose storage is not its row before's (set after packing).
TEST(DualActiveSetLayout, MirrorRowWithItsOwnStorageIsANumericalFailure) {
  RandomQpOptions o;
  o.n = 10;
  o.m = 24;
  o.mirrored_pair_fraction = 0.5;
  const RefQp ref = qp_testing::random_mpc_qp(78, o);
  auto p = std::make_unique<Problem<10, 24>>();
  to_fixed<10, 24>(ref, p->qp);
  int mirror = -1;
  for (int r = 0; r < 24 && mirror < 0; ++r)
    if (p->qp.row_mirror[r]) mirror = r;
  ASSERT_GE(mirror, 1);
  EXPECT_EQ(qp_host::qp_solve(p->qp, settings(), p->ws, p->result), qp_host::QpStatus::kOptimal);
  p->qp.row_start[mirror] = static_cast<qp_host::DenseQp<10, 24>::RowIndex>(p->qp.row_start[mirror - 1] + 1);
  EXPECT_EQ(qp_host::qp_solve(p->qp, settings(), p->ws, p->result), qp_host::QpStatus::kNumericalFailure);
}

TEST(DualActiveSetLayout, RowsOutsideTheStorageAreANumericalFailureNotARead) {
  RandomQpOptions o;
  o.n = 10;
  o.m = 24;
  const RefQp ref = qp_testing::random_mpc_qp(77, o);
  auto p = std::make_unique<Problem<10, 24>>();
  to_fixed<10, 24>(ref, p->qp);
  p->qp.row_start[3] = 24 * 10;  // past the storage
  EXPECT_EQ(qp_host::qp_solve(p->qp, settings(), p->ws, p->result), qp_host::QpStatus::kNumericalFailure);
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(std::isfinite(p->result.x[i]));
}

TEST(DualActiveSetRandom, PartiallyActive) {
  const RandomQpOptions o = qp_testing::face_qp_options();
  RandomStats st;
  run_random<25, 60>(2500, 40, o, st);
  run_random<50, 120>(3500, 40, o, st);
  print_stats("partially active n=25/50", st);
  EXPECT_LE(st.total_active / st.count, 30.0);  // genuinely not vertex solutions on average
}

TEST(DualActiveSetRandom, DegenerateFeatures) {
  const RandomQpOptions o = qp_testing::degenerate_qp_options();
  RandomStats st;
  run_random<10, 24>(4000, 40, o, st, true);
  run_random<25, 60>(5000, 40, o, st, true);
  print_stats("degenerate n=10/25", st);
  EXPECT_LE(st.reference_failures, st.count / 20);  // the reference itself must mostly work
}

TEST(DualActiveSetRandom, BoundsOnly) {
  RandomStats st;
  run_random<25, 0>(6000, 30, RandomQpOptions{}, st);
  print_stats("n=25 bounds only", st);
}

// J stays implicit (L⁻ᵀ times at most two reflectors, LAZY J in the header) while a solve only
// adds constraints, at most two; the third addition or the first drop forms it. QPs whose
// A warm start from more than two sides forms J at once. QPs cut to end with 0 … 5 active rows,
// half of them warm-started from the previous one: every one must agree with Ipopt, and each
// path must be taken.
TEST(DualActiveSetLazyJ, ImplicitAndFormedJGiveTheReferenceSolution) {
  constexpr int N = 30, M = 60;
  static_assert(qp_host::QpWorkspace<N, M>::kLazyReflectors == 2, "this size starts with J implicit");
  auto p = std::make_unique<Problem<N, M>>();
  int ended_implicit[3] = {0, 0, 0}, formed_by_additions = 0, formed_by_a_drop = 0, formed_at_once = 0;
  for (int t = 0; t < test_instances(240); ++t) {
    RandomQpOptions o;
    o.n = N;
    o.m = M;
    const std::uint64_t seed = 9100 + static_cast<std::uint64_t>(t);
    Eigen::VectorXd feasible;
    RefQp ref = qp_testing::random_mpc_qp(seed, o, &feasible);
    // Every row loose at the unconstrained minimiser x* and at the generator's feasible point x̂,
    // except t % 6 rows, cut from x* halfway or nine tenths of the way towards x̂ (so x̂ stays
    // feasible; the deeper cuts make the first constraints added leave again); no box bounds.
    const Eigen::VectorXd unconstrained = -ref.H.llt().solve(ref.f);
    const Eigen::VectorXd at_minimiser = ref.A * unconstrained, at_feasible = ref.A * feasible;
    // Every third instance also keeps the generator's box (around x̂) on a few variables.
    const Eigen::VectorXd box_lower = ref.lb, box_upper = ref.ub;
    ref.lb.setConstant(-kInf);
    ref.ub.setConstant(kInf);
    for (int c = 0; t % 3 == 0 && c < 1 + t % 4; ++c) {
      const int k = (t + 11 * c) % N;
      ref.lb[k] = box_lower[k];
      ref.ub[k] = box_upper[k];
    }
    for (int j = 0; j < M; ++j) {
      ref.lbA[j] = std::min(at_minimiser[j], at_feasible[j]) - 10.0;
      ref.ubA[j] = std::max(at_minimiser[j], at_feasible[j]) + 10.0;
    }
    std::mt19937_64 pick(seed);
    const int first = static_cast<int>(pick() % M);
    for (int c = 0; c < t % 6; ++c) {
      const int j = (first + 7 * c) % M;  // distinct rows
      const double depth = t % 12 < 6 ? 0.5 : 0.9;
      const double cut = at_minimiser[j] + depth * (at_feasible[j] - at_minimiser[j]);
      if (at_minimiser[j] > at_feasible[j]) ref.ubA[j] = cut;
      else ref.lbA[j] = cut;
    }
    const IpoptQpResult r = solve_with_ipopt(ref);
    ASSERT_TRUE(r.ok) << "Ipopt failed, seed " << seed << " status " << r.ipopt_status;
    // Every other solve warm-starts from the previous instance's active set.
    const bool warm = t % 2 == 1;
    if (!warm) qp_host::qp_reset(p->ws);
    const bool warm_from_many = warm && p->ws.previous_count > 2;  // J is formed at once
    ASSERT_EQ(solve_fixed(ref, *p, settings(1e-10, 1000, warm)), qp_host::QpStatus::kOptimal) << "seed " << seed;
    Eigen::VectorXd x, yr, yb;
    result_vectors<N, M>(p->result, M, x, yr, yb);
    EXPECT_LE((x - r.x).lpNorm<Eigen::Infinity>(), r.polished ? 1e-8 : 1e-6) << "seed " << seed;
    const KktResiduals k = kkt_residuals(ref, x, yr, yb);
    EXPECT_LE(k.max(), 1e-8) << "seed " << seed;
    // Each step adds or drops one constraint: no drop happened iff the steps equal the additions.
    const int active = p->result.active_count, steps = p->result.iterations;
    const bool only_additions = steps == active;
    EXPECT_EQ(p->ws.lazy_count >= 0, only_additions && active <= 2 && !warm_from_many) << "seed " << seed;
    if (p->ws.lazy_count >= 0) ++ended_implicit[active];
    else if (warm_from_many) ++formed_at_once;
    else if (only_additions) ++formed_by_additions;
    else ++formed_by_a_drop;
  }
  std::printf("[ lazy J   ] ended implicit with 0/1/2 active: %d/%d/%d, formed by a third addition: %d, "
              "by a drop: %d, at once (warm start from more than two sides): %d\n", ended_implicit[0],
              ended_implicit[1], ended_implicit[2], formed_by_additions, formed_by_a_drop, formed_at_once);
  if (test_instances(240) == 240) {
    for (int a = 0; a < 3; ++a) EXPECT_GT(ended_implicit[a], 0) << a << " active";
    EXPECT_GT(formed_by_additions, 0);
    EXPECT_GT(formed_at_once, 0);
  }
}

// A drop while J is implicit. min ½(x₀² + 100x₁² + Σ_{k≥2} x_k²) s.t. x₀ ≥ 1 (A), x₀ + 10x₁ ≥ 10
// (B): A is the more violated at x = 0 (distance 1 against 10/√101) and enters first; adding B
// then drives A's multiplier to zero (with both active it would be 1 − 9 = −8), so A leaves and
// the optimum is B's alone: x₀ = λ, 100x₁ = 10λ, λ + λ = 10, i.e. x = (5, 0.5, 0, …), u_B = 5.
TEST(DualActiveSetLazyJ, ADropFormsJAndGivesTheAnalyticOptimum) {
  constexpr int N = 30, M = 60;
  RefQp ref = empty_qp(N, M);
  ref.H(1, 1) = 100;
  ref.A(0, 0) = 1;
  ref.lbA[0] = 1;
  ref.A(1, 0) = 1;
  ref.A(1, 1) = 10;
  ref.lbA[1] = 10;
  auto p = std::make_unique<Problem<N, M>>();
  ASSERT_EQ(solve_fixed(ref, *p, settings()), qp_host::QpStatus::kOptimal);
  EXPECT_EQ(p->result.iterations, 3);  // add A, the partial step that drops it, add B
  EXPECT_EQ(p->result.active_count, 1);
  EXPECT_EQ(p->ws.lazy_count, -1);  // the drop formed J
  EXPECT_NEAR(p->result.x[0], 5.0, 1e-13);
  EXPECT_NEAR(p->result.x[1], 0.5, 1e-14);
  for (int k = 2; k < N; ++k) EXPECT_EQ(p->result.x[k], 0.0) << k;
  EXPECT_NEAR(p->result.y_rows[1], -5.0, 1e-12);  // lower side active: y = −u
  EXPECT_EQ(p->result.y_rows[0], 0.0);
}

// ---- (d) warm start ----------------------------------------------------------------------------

// A drifting sequence of QPs, each solved cold and warm, with the same solution. `moved` (if
// given) moves the remembered active set after each warm solve (qp_shift_warm_start), which may
// make the warm start worse but never its result.
template <int N, int M>
void run_warm_sequence(std::uint64_t seed, int steps, const int (*moved)[M + N] = nullptr) {
  RandomQpOptions o;
  o.n = N;
  o.m = M;
  Eigen::VectorXd xhat;
  const RefQp base = qp_testing::random_mpc_qp(seed, o, &xhat);
  std::mt19937_64 rng(seed + 77);
  auto cold = std::make_unique<Problem<N, M>>();
  auto warm = std::make_unique<Problem<N, M>>();
  int cold_total = 0, warm_total = 0, warm_worse = 0;
  RefQp ref = base;
  for (int s = 0; s < steps; ++s) {
    qp_testing::drift_step(ref, xhat, base.f, rng);  // like consecutive MPC problems
    qp_host::qp_reset(cold->ws);
    ASSERT_EQ(solve_fixed(ref, *cold, settings(1e-10, 1000, false)), qp_host::QpStatus::kOptimal);
    ASSERT_EQ(solve_fixed(ref, *warm, settings(1e-10, 1000, true)), qp_host::QpStatus::kOptimal);
    for (int i = 0; i < N; ++i) EXPECT_NEAR(warm->result.x[i], cold->result.x[i], 1e-9) << "step " << s;
    EXPECT_NEAR(warm->result.objective, cold->result.objective, 1e-9 * (1 + std::fabs(cold->result.objective)));
    EXPECT_LE(warm->result.dual_residual, 1e-8);
    EXPECT_LE(warm->result.primal_residual, 1e-10);
    if (s > 0) {  // the first warm solve has no previous active set
      cold_total += cold->result.iterations;
      warm_total += warm->result.iterations;
      warm_worse += warm->result.iterations > cold->result.iterations ? 1 : 0;
    }
    if (moved != nullptr) {
      qp_host::qp_shift_warm_start(warm->qp, warm->ws, *moved);
      for (int a = 0; a < warm->ws.previous_count; ++a) {
        ASSERT_GE(warm->ws.previous_active[a], 0);
        ASSERT_LT(warm->ws.previous_active[a], 2 * (M + N));
      }
    }
  }
  if (moved != nullptr) return;  // a scrambled preference need not beat a cold start
  std::printf("[ stats    ] warm start n=%d m=%d: %d steps, cold iterations %d, warm iterations %d, "
              "warm worse in %d steps\n", N, M, steps - 1, cold_total, warm_total, warm_worse);
  // The preference order is a heuristic (any violated constraint keeps GI correct), so a single
  // step may occasionally need more iterations; over the sequence warm start must clearly win.
  EXPECT_LT(warm_total, cold_total);
  EXPECT_LE(warm_worse, (steps - 1) / 10);
}

TEST(DualActiveSetWarmStart, SameSolutionFewerIterations10) { run_warm_sequence<10, 24>(7000, 40); }
TEST(DualActiveSetWarmStart, SameSolutionFewerIterations25) { run_warm_sequence<25, 60>(7100, 40); }
TEST(DualActiveSetWarmStart, SameSolutionFewerIterations50) { run_warm_sequence<50, 120>(7200, 40); }

TEST(DualActiveSetWarmStart, ResetForgetsActiveSet) {
  RandomQpOptions o;
  o.n = 25;
  o.m = 60;
  const RefQp ref = qp_testing::random_mpc_qp(7300, o);
  auto p = std::make_unique<Problem<25, 60>>();
  ASSERT_EQ(solve_fixed(ref, *p, settings(1e-10, 1000, true)), qp_host::QpStatus::kOptimal);
  const int cold_iterations = p->result.iterations;
  EXPECT_GT(p->ws.previous_count, 0);
  ASSERT_EQ(solve_fixed(ref, *p, settings(1e-10, 1000, true)), qp_host::QpStatus::kOptimal);
  EXPECT_GE(p->result.iterations, p->result.active_count);  // every active constraint is added
  EXPECT_LT(p->result.iterations, cold_iterations);         // but fewer are dropped again
  qp_host::qp_reset(p->ws);
  EXPECT_EQ(p->ws.previous_count, 0);
  ASSERT_EQ(solve_fixed(ref, *p, settings(1e-10, 1000, true)), qp_host::QpStatus::kOptimal);
  EXPECT_EQ(p->result.iterations, cold_iterations);
}

// ---- (d') shifted warm start (qp_shift_warm_start) ------------------------------------------------

// Bounds only, x = clip(−f, ±1): upper bounds active on x₀ and x₁, the lower one on x₂. Moved one
// "stage" on (group g to g − 1), the upper side of x₁ lands on x₀ and the lower one of x₂ on x₁;
// x₀'s has no place and is dropped.
TEST(DualActiveSetShiftedWarmStart, MovesEachSideToItsGroupsImage) {
  Problem<3, 0> p;
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) p.qp.h(i, j) = i == j ? 1 : 0;
    p.qp.lb[i] = -1;
    p.qp.ub[i] = 1;
  }
  p.qp.f[0] = p.qp.f[1] = -5;
  p.qp.f[2] = 5;
  qp_host::qp_pack_rows(p.qp);
  ASSERT_EQ(qp_host::qp_solve(p.qp, settings(1e-10, 100, true), p.ws, p.result), qp_host::QpStatus::kOptimal);
  ASSERT_EQ(p.ws.previous_count, 3);
  const int to_earlier[3] = {-1, 0, 1};
  qp_host::qp_shift_warm_start(p.qp, p.ws, to_earlier);
  ASSERT_EQ(p.ws.previous_count, 2);
  std::vector<int> ids(p.ws.previous_active, p.ws.previous_active + 2);
  std::sort(ids.begin(), ids.end());
  // id = 2·group + side (0 lower, 1 upper): the upper side of x₀ and the lower side of x₁.
  EXPECT_EQ(ids, (std::vector<int>{2 * 0 + 1, 2 * 1 + 0}));
}

// Only the order in which violated constraints enter changes: from any moved active set, even a
// scrambled one, the warm solve of each QP of a drifting sequence ends where a cold one does.
TEST(DualActiveSetShiftedWarmStart, AnyMovedSetGivesTheColdSolution) {
  constexpr int N = 25, M = 60;
  int scrambled[M + N];
  for (int g = 0; g < M + N; ++g) scrambled[g] = g % 5 == 0 ? -1 : (7 * g + 3) % (M + N);
  run_warm_sequence<N, M>(7300, 30, &scrambled);
}

// ---- (e) infeasible ------------------------------------------------------------------------------

TEST(DualActiveSetStatus, ContradictoryRowsAreInfeasible) {
  // x₁ + x₂ ≥ 2 and x₁ + x₂ ≤ 1 as two different rows.
  RefQp ref = empty_qp(2, 2);
  ref.f << 1, -1;
  ref.A << 1, 1, 1, 1;
  ref.lbA << 2, -kInf;
  ref.ubA << kInf, 1;
  Problem<2, 2> p;
  EXPECT_EQ(solve_fixed(ref, p, settings()), qp_host::QpStatus::kInfeasible);
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(std::isfinite(p.result.x[i]));
  EXPECT_GT(p.result.primal_residual, 0.4);
  EXPECT_EQ(solve_with_ipopt(ref).ipopt_status, 2);  // Ipopt agrees: Infeasible_Problem_Detected
}

TEST(DualActiveSetStatus, RoundedContradictoryRowsAreInfeasible) {
  // a x ≥ 1 and (0.1·a) x ≤ 0.05 with a dense random a and H: contradictory, but the second
  // normal is −0.1 times the first only up to rounding, so ‖d₂‖ is ~1e-17·‖d‖ rather than 0.
  // Without the dependence tolerance this would be a huge primal step instead of kInfeasible.
  constexpr int n = 6;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  RefQp ref = empty_qp(n, 2);
  Eigen::MatrixXd G(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) G(i, j) = g(rng);
  ref.H = G.transpose() * G + 0.1 * Eigen::MatrixXd::Identity(n, n);
  for (int j = 0; j < n; ++j) {
    ref.A(0, j) = g(rng) / 3.0;
    ref.f[j] = g(rng);
  }
  ref.A.row(1) = 0.1 * ref.A.row(0);
  ref.lbA[0] = 1.0;
  ref.ubA[1] = 0.05;
  Problem<n, 2> p;
  EXPECT_EQ(solve_fixed(ref, p, settings()), qp_host::QpStatus::kInfeasible);
  for (int i = 0; i < n; ++i) EXPECT_TRUE(std::isfinite(p.result.x[i]));
  EXPECT_LT(p.result.primal_residual, 10.0);  // the last iterate is not blown up
}

TEST(DualActiveSetStatus, RowsAgainstBoxAreInfeasible) {
  // x ∈ [0, 1]³, x₁ + x₂ + x₃ ≥ 2, x₁ − x₂ ≥ 0.9, x₂ − x₃ ≥ 0.9: needs several steps to detect.
  RefQp ref = empty_qp(3, 3);
  ref.f << 0.3, -0.2, 0.1;
  ref.lb.setZero();
  ref.ub.setOnes();
  ref.A << 1, 1, 1, 1, -1, 0, 0, 1, -1;
  ref.lbA << 2, 0.9, 0.9;
  Problem<3, 3> p;
  EXPECT_EQ(solve_fixed(ref, p, settings()), qp_host::QpStatus::kInfeasible);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(p.result.x[i]));
  // Inconsistent box (lb > ub).
  ref.lbA.setConstant(-kInf);
  ref.lb[1] = 2;
  Problem<3, 3> q;
  EXPECT_EQ(solve_fixed(ref, q, settings()), qp_host::QpStatus::kInfeasible);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(q.result.x[i]));
}

// ---- (f) not positive definite / bad data ----------------------------------------------------------

TEST(DualActiveSetStatus, IndefiniteHessianIsNumericalFailure) {
  RefQp ref = empty_qp(3, 1);
  ref.H << 2, 0, 0, 0, -1, 0, 0, 0, 1;
  ref.f << 1, 1, 1;
  ref.lb.setConstant(-1);
  ref.ub.setConstant(2);
  Problem<3, 1> p;
  EXPECT_EQ(solve_fixed(ref, p, settings()), qp_host::QpStatus::kNumericalFailure);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(std::isfinite(p.result.x[i]));
    EXPECT_GE(p.result.x[i], -1.0);
    EXPECT_LE(p.result.x[i], 2.0);
  }
  EXPECT_TRUE(std::isfinite(p.result.dual_residual));
  // Positive semidefinite (singular) H is rejected as well.
  ref.H << 1, 1, 0, 1, 1, 0, 0, 0, 1;
  Problem<3, 1> q;
  EXPECT_EQ(solve_fixed(ref, q, settings()), qp_host::QpStatus::kNumericalFailure);
  // A NaN in the data.
  ref.H.setIdentity();
  ref.f[1] = std::nan("");
  Problem<3, 1> r;
  EXPECT_EQ(solve_fixed(ref, r, settings()), qp_host::QpStatus::kNumericalFailure);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(r.result.x[i]));
}

// The finiteness check reads every stored value: a NaN, +∞ or −∞ in any entry of H's triangle,
// of f or of a row's coefficients (rows of 13 values: the check's blocks of eight and its tail)
// makes the solve a numerical failure with a finite x; the same QP without it is optimal.
template <class P, class S, class Settings>
void expect_each_non_finite_value_refused(const RefQp& ref, const Settings& s) {
  constexpr int kOptimal = 0, kNumericalFailure = 3;  // QpStatus of either instantiation
  auto clean = std::make_unique<P>();
  qp_testing::to_fixed<13, 3>(ref, clean->qp);
  ASSERT_EQ(static_cast<int>(qp_solve(clean->qp, s, clean->ws, clean->result)), kOptimal);
  const S bad[] = {std::numeric_limits<S>::quiet_NaN(), std::numeric_limits<S>::infinity(),
                   -std::numeric_limits<S>::infinity()};
  int refused = 0, tried = 0;
  // `values`: the array to spoil, one entry at a time, in a fresh copy of the clean QP.
  auto spoil_each = [&](auto values, int count) {
    for (int k = 0; k < count; ++k)
      for (S v : bad) {
        auto p = std::make_unique<P>();
        p->qp = clean->qp;
        values(p->qp)[k] = v;
        ++tried;
        if (static_cast<int>(qp_solve(p->qp, s, p->ws, p->result)) == kNumericalFailure) ++refused;
        for (int i = 0; i < 13; ++i) EXPECT_TRUE(std::isfinite(static_cast<double>(p->result.x[i])));
      }
  };
  spoil_each([](auto& qp) { return qp.H; }, 13 * 14 / 2);
  spoil_each([](auto& qp) { return qp.f; }, 13);
  spoil_each([](auto& qp) { return qp.a; }, 3 * 13);
  EXPECT_EQ(tried, 3 * (91 + 13 + 39));
  EXPECT_EQ(refused, tried);
}

TEST(DualActiveSetStatus, EveryNonFiniteValueIsRefused) {
  RandomQpOptions o;
  o.n = 13;
  o.m = 3;
  RefQp ref = qp_testing::random_mpc_qp(4242, o);
  ref.A = Eigen::MatrixXd::Constant(3, 13, 0.5) + Eigen::MatrixXd::Identity(3, 13);  // dense rows
  ref.lbA.setConstant(-kInf);
  ref.ubA = Eigen::VectorXd::Constant(3, 10.0);
  expect_each_non_finite_value_refused<Problem<13, 3>, double>(ref, settings());
  expect_each_non_finite_value_refused<ProblemF<13, 3>, float>(ref, qp_host_float::QpSettings{1e-5f, 1000, false, 0});
}

// QpSettings::pivot_floor: a positive definite H whose Cholesky factor has a pivot at or below
// the floor is refused as not positive definite (the semidefinite-R solvers' singularity test);
// without the floor the same QP is solved, to x = −H⁻¹f inside the box.
TEST(DualActiveSetStatus, PivotFloorRefusesASmallPivot) {
  RefQp ref = empty_qp(2, 0);
  ref.H << 1, 0, 0, 1e-6;
  ref.f << -0.5, -1e-7;
  ref.lb.setConstant(-1);
  ref.ub.setConstant(1);
  Problem<2, 0> plain, floored, above;
  ASSERT_EQ(solve_fixed(ref, plain, settings()), qp_host::QpStatus::kOptimal);
  EXPECT_NEAR(plain.result.x[0], 0.5, 1e-12);
  EXPECT_NEAR(plain.result.x[1], 0.1, 1e-9);
  qp_host::QpSettings s = settings();
  s.pivot_floor = 1e-5;  // above the second pivot, 1e-6
  EXPECT_EQ(solve_fixed(ref, floored, s), qp_host::QpStatus::kNumericalFailure);
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(std::isfinite(floored.result.x[i]));
  s.pivot_floor = 1e-7;  // below it
  EXPECT_EQ(solve_fixed(ref, above, s), qp_host::QpStatus::kOptimal);
}

// ---- (g) iteration limit --------------------------------------------------------------------------

TEST(DualActiveSetStatus, MaxIterationsKeepsLastIterate) {
  RandomQpOptions o;
  o.n = 25;
  o.m = 60;
  const RefQp ref = qp_testing::random_mpc_qp(8000, o);
  auto full = std::make_unique<Problem<25, 60>>();
  ASSERT_EQ(solve_fixed(ref, *full, settings()), qp_host::QpStatus::kOptimal);
  ASSERT_GT(full->result.iterations, 2);
  auto p = std::make_unique<Problem<25, 60>>();
  EXPECT_EQ(solve_fixed(ref, *p, settings(1e-10, 1)), qp_host::QpStatus::kMaxIterations);
  EXPECT_EQ(p->result.iterations, 1);
  for (int i = 0; i < 25; ++i) EXPECT_TRUE(std::isfinite(p->result.x[i]));
  EXPECT_GT(p->result.primal_residual, 1e-6);  // not yet feasible
  EXPECT_TRUE(std::isfinite(p->result.objective));
  // The iterate after one step lies on the first added constraint and is not the solution.
  double diff = 0;
  for (int i = 0; i < 25; ++i) diff = std::max(diff, std::fabs(p->result.x[i] - full->result.x[i]));
  EXPECT_GT(diff, 1e-6);
}

// ---- (h) float instantiation ------------------------------------------------------------------------

template <int N, int M>
void check_float(std::uint64_t seed) {
  RandomQpOptions o;
  o.n = N;
  o.m = M;
  o.condition_floor = 0.5;  // well scaled
  const RefQp ref = qp_testing::random_mpc_qp(seed, o);
  auto pd = std::make_unique<Problem<N, M>>();
  auto pf = std::make_unique<ProblemF<N, M>>();
  ASSERT_EQ(solve_fixed(ref, *pd, settings()), qp_host::QpStatus::kOptimal);
  to_fixed<N, M>(ref, pf->qp);
  const qp_host_float::QpSettings sf{1e-5f, 1000, false, 0};
  ASSERT_EQ(qp_host_float::qp_solve(pf->qp, sf, pf->ws, pf->result), qp_host_float::QpStatus::kOptimal)
      << "seed " << seed;
  double scale = 1.0, err = 0.0;
  for (int i = 0; i < N; ++i) {
    scale = std::max(scale, std::fabs(pd->result.x[i]));
    err = std::max(err, std::fabs(static_cast<double>(pf->result.x[i]) - pd->result.x[i]));
  }
  EXPECT_LE(err, 1e-4 * scale) << "seed " << seed;
  EXPECT_NEAR(static_cast<double>(pf->result.objective), pd->result.objective,
              1e-4 * std::max(1.0, std::fabs(pd->result.objective)));
}

TEST(DualActiveSetFloat, AgreesWithDouble) {
  for (std::uint64_t s = 0; s < 20; ++s) check_float<10, 24>(9000 + s);
  for (std::uint64_t s = 0; s < 10; ++s) check_float<25, 60>(9100 + s);
}

}  // namespace
