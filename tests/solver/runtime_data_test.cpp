// Run-time problem data (Input::data): with the defaults the solver is the literal one
// (runtime_literal.yaml) to 1e-12; with random weights and limits it matches Ipopt on a dense
// formulation with per-stage data written here; bad data gives kInvalidInput and its reason.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "ipopt_qp.h"
#include "runtime_data.h"
#include "runtime_literal.h"
#include "runtime_per_row.h"
#include "runtime_per_row_literal.h"
#include "runtime_riccati.h"
#include "runtime_riccati_literal.h"
#include "test_instances.h"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
namespace ref = mpcgen::reference;
using R = runtime_data::Traits;
using L = runtime_literal::Traits;

constexpr int kNx = R::kNumStates, kNu = R::kNumInputs, kHp = R::kHorizon, kHc = R::kControlHorizon;
constexpr double kTs = 0.1;

// A perturbed planar double integrator per stage, a drifting reference and an initial state and
// previous input far enough off that bounds, rates and the soft tube and speed bound act.
template <class In>
void random_model(std::mt19937& rng, In& in) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < kHp; ++i) {
    for (int r = 0; r < kNx; ++r) {
      for (int c = 0; c < kNx; ++c) in.A[i][r][c] = (r == c ? 1.0 : 0.0) + 0.02 * unit(rng);
      for (int c = 0; c < kNu; ++c) in.B[i][r][c] = 0.01 * unit(rng);
      in.c[i][r] = 0.01 * unit(rng);
    }
    in.A[i][0][2] += kTs;
    in.A[i][1][3] += kTs;
    in.B[i][0][0] += 0.5 * kTs * kTs;
    in.B[i][1][1] += 0.5 * kTs * kTs;
    in.B[i][2][0] += kTs;
    in.B[i][3][1] += kTs;
  }
  const double speed = 1.2 * unit(rng);
  for (int i = 0; i <= kHp; ++i) {
    in.zref[i][0] = speed * kTs * i + 0.3 * unit(rng);
    in.zref[i][1] = 0.5 * unit(rng);
    in.zref[i][2] = speed;
    in.zref[i][3] = 0;
    if (i < kHp) {
      for (int q = 0; q < kNu; ++q) in.uref[i][q] = 0.2 * unit(rng);
    }
  }
  for (int s = 0; s < kNx; ++s) in.x0[s] = in.zref[0][s] + 2 * unit(rng);
  for (int q = 0; q < kNu; ++q) in.u_prev[q] = 0.95 * unit(rng);
}

// Random valid data: full positive semidefinite Q_i, positive R_i, P, positive definite S,
// bounds around zero per step, rates, tube half-widths per stage, the speed bound and penalties.
void random_data(std::mt19937& rng, runtime_data::RuntimeData& d) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < kHp; ++i) {
    MatrixXd M = MatrixXd::NullaryExpr(kNx, 2, [&]() { return 2 * unit(rng) - 1; });
    MatrixXd Q = 3 * M * M.transpose();  // rank 2: semidefinite
    for (int s = 0; s < kNx; ++s) Q(s, s) += 0.5 * unit(rng);
    for (int r = 0; r < kNx; ++r)
      for (int c = 0; c < kNx; ++c) d.Q[i][r][c] = Q(r, c);
    for (int q = 0; q < kNu; ++q) d.R[i][q] = 0.01 + 0.5 * unit(rng);
  }
  for (int s = 0; s < kNx; ++s) d.P[s] = 60 * unit(rng);
  const double s01 = 0.5 * unit(rng);
  d.S[0][0] = 0.5 + 2 * unit(rng);
  d.S[1][1] = 0.5 + 2 * unit(rng);
  d.S[0][1] = d.S[1][0] = s01 * std::sqrt(d.S[0][0] * d.S[1][1]);
  for (int j = 0; j < kHc; ++j) {
    d.input_bounds[j].ax = {-0.4 - 0.8 * unit(rng), 0.4 + 0.8 * unit(rng)};
    d.input_bounds[j].ay = {-0.4 - 0.8 * unit(rng), 0.4 + 0.8 * unit(rng)};
  }
  d.input_rates.ax = 1 + 3 * unit(rng);  // per second
  d.input_rates.ay = 1 + 3 * unit(rng);
  for (int i = 0; i <= kHp; ++i) {
    d.tube[i].x = 0.1 + 0.6 * unit(rng);
    d.tube[i].y = 0.1 + 0.6 * unit(rng);
  }
  d.state_bounds.vx = {-0.5 - unit(rng), 0.5 + unit(rng)};
  d.tube_soft = {20 + 200 * unit(rng), 1 + 20 * unit(rng)};
}

// The problem of docs/problem-format.md with the data of `in`, as a dense QP in
// x = [u_0 .. u_{Hc-1}; s_tube; s_speed] (absolute inputs), states simulated forward.
struct Dense {
  ref::DenseQp qp;
  double constant = 0;  // the MPC cost is the QP objective plus this
};

Dense dense_problem(const runtime_data::Input& in) {
  const auto& d = in.data;
  const int nw = kHc * kNu, n = nw + 2, tube_slack = nw, speed_slack = nw + 1;
  MatrixXd H = MatrixXd::Zero(n, n);
  VectorXd f = VectorXd::Zero(n);
  double constant = 0;
  const auto add_square = [&](const MatrixXd& M, const VectorXd& offset, const MatrixXd& W) {
    H += 2 * M.transpose() * W * M;
    f += 2 * M.transpose() * W * offset;
    constant += offset.dot(W * offset);
  };
  const auto select = [&](int i) {
    MatrixXd E = MatrixXd::Zero(kNu, n);
    E.block(0, std::min(i, kHc - 1) * kNu, kNu, kNu).setIdentity();
    return E;
  };
  std::vector<MatrixXd> rows;  // rows of A, with bounds
  std::vector<double> lower, upper;
  const auto add_row = [&](const VectorXd& a, double lo, double hi) {
    rows.push_back(a.transpose());
    lower.push_back(lo);
    upper.push_back(hi);
  };
  MatrixXd Z = MatrixXd::Zero(kNx, n);
  VectorXd z = Eigen::Map<const VectorXd>(in.x0, kNx);
  for (int i = 0; i < kHp; ++i) {
    const MatrixXd E = select(i);
    const VectorXd uref = Eigen::Map<const VectorXd>(in.uref[i], kNu);
    add_square(E, -uref, VectorXd(Eigen::Map<const VectorXd>(d.R[i], kNu)).asDiagonal());
    const MatrixXd A = Eigen::Map<const Eigen::Matrix<double, kNx, kNx, Eigen::RowMajor>>(&in.A[i][0][0]);
    const MatrixXd B = Eigen::Map<const Eigen::Matrix<double, kNx, kNu, Eigen::RowMajor>>(&in.B[i][0][0]);
    Z = (A * Z + B * E).eval();
    z = (A * z + Eigen::Map<const VectorXd>(in.c[i], kNx)).eval();
    const VectorXd zref = Eigen::Map<const VectorXd>(in.zref[i + 1], kNx);
    const MatrixXd W = i + 1 == kHp ? MatrixXd(VectorXd(Eigen::Map<const VectorXd>(d.P, kNx)).asDiagonal())
                                    : MatrixXd(Eigen::Map<const Eigen::Matrix<double, kNx, kNx, Eigen::RowMajor>>(&d.Q[i + 1][0][0]));
    add_square(Z, z - zref, W);
    // Tube on x, y around zref_{i+1} and the speed bound, each softened by its shared slack.
    const double half[2] = {d.tube[i + 1].x, d.tube[i + 1].y};
    for (int s = 0; s < 2; ++s) {
      VectorXd a = Z.row(s).transpose();
      const double offset = z(s) - zref(s);
      a(tube_slack) = -1;
      add_row(a, -ref::kNoBound, half[s] - offset);
      a(tube_slack) = 1;
      add_row(a, -half[s] - offset, ref::kNoBound);
    }
    VectorXd a = Z.row(2).transpose();
    a(speed_slack) = -1;
    add_row(a, -ref::kNoBound, d.state_bounds.vx.upper - z(2));
    a(speed_slack) = 1;
    add_row(a, d.state_bounds.vx.lower - z(2), ref::kNoBound);
  }
  const MatrixXd S = Eigen::Map<const Eigen::Matrix<double, kNu, kNu, Eigen::RowMajor>>(&d.S[0][0]);
  const double rates[2] = {d.input_rates.ax * kTs, d.input_rates.ay * kTs};
  for (int j = 0; j < kHc; ++j) {
    const MatrixXd D = select(j) - (j > 0 ? select(j - 1) : MatrixXd::Zero(kNu, n));
    const VectorXd shift = j > 0 ? VectorXd::Zero(kNu) : VectorXd(-Eigen::Map<const VectorXd>(in.u_prev, kNu));
    add_square(D, shift, S);
    for (int q = 0; q < kNu; ++q) add_row(D.row(q).transpose(), -rates[q] - shift(q), rates[q] - shift(q));
  }
  VectorXd lb = VectorXd::Constant(n, -ref::kNoBound), ub = VectorXd::Constant(n, ref::kNoBound);
  for (int j = 0; j < kHc; ++j) {
    lb(j * kNu) = d.input_bounds[j].ax.lower;
    ub(j * kNu) = d.input_bounds[j].ax.upper;
    lb(j * kNu + 1) = d.input_bounds[j].ay.lower;
    ub(j * kNu + 1) = d.input_bounds[j].ay.upper;
  }
  lb(tube_slack) = lb(speed_slack) = 0;
  H(tube_slack, tube_slack) += 2 * d.tube_soft.quadratic_weight;
  f(tube_slack) += d.tube_soft.weight;
  H(speed_slack, speed_slack) += 2 * 5.0;  // state_bounds.soft stays literal (runtime_data.yaml)
  f(speed_slack) += 200.0;
  Dense out;
  const int m = static_cast<int>(rows.size());
  out.qp = {H, f, MatrixXd(m, n), VectorXd(m), VectorXd(m), lb, ub};
  for (int r = 0; r < m; ++r) {
    out.qp.A.row(r) = rows[static_cast<std::size_t>(r)];
    out.qp.lbA(r) = lower[static_cast<std::size_t>(r)];
    out.qp.ubA(r) = upper[static_cast<std::size_t>(r)];
  }
  out.constant = constant;
  return out;
}

template <class From, class In>
void copy_common(const From& from, In& to) {
  std::copy(&from.x0[0], &from.x0[0] + kNx, &to.x0[0]);
  std::copy(&from.u_prev[0], &from.u_prev[0] + kNu, &to.u_prev[0]);
  std::copy(&from.zref[0][0], &from.zref[0][0] + (kHp + 1) * kNx, &to.zref[0][0]);
  std::copy(&from.uref[0][0], &from.uref[0][0] + kHp * kNu, &to.uref[0][0]);
  std::copy(&from.A[0][0][0], &from.A[0][0][0] + kHp * kNx * kNx, &to.A[0][0][0]);
  std::copy(&from.B[0][0][0], &from.B[0][0][0] + kHp * kNx * kNu, &to.B[0][0][0]);
  std::copy(&from.c[0][0], &from.c[0][0] + kHp * kNx, &to.c[0][0]);
}

// A run-time solver with its defaults against its literal twin, on 200 instances.
template <class Runtime, class Literal>
void expect_same_as_literal(unsigned seed) {
  std::mt19937 rng(seed);
  static typename Runtime::Workspace ws_r{};
  static typename Literal::Workspace ws_l{};
  static typename Runtime::Input in_r{};
  static typename Literal::Input in_l{};
  typename Runtime::Solution sol_r{};
  typename Literal::Solution sol_l{};
  typename Runtime::Info info_r{};
  typename Literal::Info info_l{};
  Runtime::default_data(in_r);
  int active = 0;
  for (int trial = 0; trial < test_instances(200); ++trial) {
    random_model(rng, in_r);
    copy_common(in_r, in_l);
    const auto status_r = Runtime::solve(in_r, Runtime::default_settings(), ws_r, sol_r, info_r);
    const auto status_l = Literal::solve(in_l, Literal::default_settings(), ws_l, sol_l, info_l);
    ASSERT_EQ(static_cast<int>(status_r), static_cast<int>(status_l)) << "trial " << trial;
    ASSERT_EQ(static_cast<int>(status_r), 0) << "trial " << trial << ": " << Runtime::to_string(status_r);
    EXPECT_EQ(info_r.iterations, info_l.iterations) << "trial " << trial;
    EXPECT_EQ(info_r.active_constraints, info_l.active_constraints) << "trial " << trial;
    active += info_r.active_constraints > 0;
    for (int i = 0; i < kHp; ++i)
      for (int q = 0; q < kNu; ++q) ASSERT_NEAR(sol_r.u[i][q], sol_l.u[i][q], 1e-12) << "u_" << i << ", trial " << trial;
    for (int k = 0; k < Runtime::kNumSoftSets; ++k) EXPECT_NEAR(sol_r.slack[k], sol_l.slack[k], 1e-12);
    EXPECT_NEAR(info_r.objective, info_l.objective, 1e-12 * (1 + std::fabs(info_l.objective))) << "trial " << trial;
  }
  EXPECT_GE(active, test_instances(200) * 3 / 4);
}

TEST(RuntimeData, DefaultsGiveTheLiteralSolverTo1e12) { expect_same_as_literal<R, L>(3); }

// Every weight run-time (each shape) under a Riccati terminal weight, with soft input bounds.
TEST(RuntimeData, DefaultsGiveTheLiteralRiccatiSolverTo1e12) {
  static_assert(runtime_riccati::kHorizon == kHp && runtime_riccati::kControlHorizon == kHc);
  expect_same_as_literal<runtime_riccati::Traits, runtime_riccati_literal::Traits>(4);
}

// The soft sets per row, the tube's penalty run-time.
TEST(RuntimeData, PerRowPenaltiesGiveTheLiteralSolverTo1e12) {
  static_assert(runtime_per_row::kHorizon == kHp && runtime_per_row::kControlHorizon == kHc);
  static_assert(runtime_per_row::kNumSlacks == 0 && runtime_per_row::kSoftRows, "both sets soft per row");
  expect_same_as_literal<runtime_per_row::Traits, runtime_per_row_literal::Traits>(6);
}

// A per-row penalty must be positive (0 would make its rows hard) and have no quadratic term.
TEST(RuntimeData, BadPerRowPenaltyGivesItsReason) {
  using P = runtime_per_row::Traits;
  std::mt19937 rng(8);
  static P::Workspace ws{};
  static P::Input in{};
  P::Solution sol{};
  P::Info info{};
  random_model(rng, in);
  P::default_data(in);
  ASSERT_EQ(P::solve(in, P::default_settings(), ws, sol, info), P::Status::kOptimal);
  in.data.tube_soft.weight = 0;
  EXPECT_EQ(P::solve(in, P::default_settings(), ws, sol, info), P::Status::kInvalidInput);
  EXPECT_EQ(info.invalid_input, P::InvalidInput::kPenaltyNotPositive);
  in.data.tube_soft.weight = 100;
  in.data.tube_soft.quadratic_weight = 1;
  EXPECT_EQ(P::solve(in, P::default_settings(), ws, sol, info), P::Status::kInvalidInput);
  EXPECT_EQ(info.invalid_input, P::InvalidInput::kQuadraticPenaltyPerRow);
  EXPECT_STREQ(P::to_string(P::InvalidInput::kQuadraticPenaltyPerRow), "quadratic_penalty_per_row");
}

TEST(RuntimeData, RandomDataMatchesIpoptOn200Instances) {
  std::mt19937 rng(17);
  static R::Workspace ws{};
  static R::Input in{};
  R::Solution sol{};
  R::Info info{};
  R::Settings settings = R::default_settings();
  int bounds_active = 0, tube_violated = 0, rates_active = 0;
  for (int trial = 0; trial < test_instances(200); ++trial) {
    random_model(rng, in);
    random_data(rng, in.data);
    // Every step's bounds contain [-0.4, 0.4] and u_0 may move 0.1 from u_prev: feasible.
    for (int q = 0; q < kNu; ++q) in.u_prev[q] *= 0.45;
    settings.warm_start = trial % 2 == 1;
    ASSERT_EQ(R::solve(in, settings, ws, sol, info), R::Status::kOptimal) << "trial " << trial;
    ASSERT_EQ(info.invalid_input, R::InvalidInput::kNone);
    const Dense dense = dense_problem(in);
    const ref::IpoptQpResult expected = ref::solve_with_ipopt(dense.qp, 1e-10);
    ASSERT_TRUE(expected.ok) << "Ipopt failed on trial " << trial;
    for (int j = 0; j < kHc; ++j)
      for (int q = 0; q < kNu; ++q)
        ASSERT_NEAR(sol.u[j][q], expected.x(j * kNu + q), 1e-6) << "u_" << j << "[" << q << "], trial " << trial;
    EXPECT_NEAR(sol.slack[0], expected.x(kHc * kNu), 1e-6) << "trial " << trial;
    EXPECT_NEAR(sol.slack[1], expected.x(kHc * kNu + 1), 1e-6) << "trial " << trial;
    const double cost = 0.5 * expected.x.dot(dense.qp.H * expected.x) + dense.qp.f.dot(expected.x) + dense.constant;
    EXPECT_NEAR(info.objective, cost, 1e-7 * (1 + std::fabs(cost))) << "trial " << trial;
    for (int j = 0; j < kHc; ++j) {
      bounds_active += std::fabs(sol.u[j][0] - in.data.input_bounds[j].ax.lower) < 1e-7 ||
                       std::fabs(sol.u[j][0] - in.data.input_bounds[j].ax.upper) < 1e-7;
    }
    rates_active += std::fabs(std::fabs(sol.u[0][0] - in.u_prev[0]) - in.data.input_rates.ax * kTs) < 1e-7;
    tube_violated += sol.slack[0] > 1e-6;
  }
  EXPECT_GE(bounds_active, test_instances(200) / 10);
  EXPECT_GE(rates_active, test_instances(200) / 10);
  EXPECT_GE(tube_violated, test_instances(200) / 10);
  std::printf("[ runtime_data ] per-step input bound active %d times, first rate active in %d, tube violated in %d of %d\n",
              bounds_active, rates_active, tube_violated, test_instances(200));
}

// Each kind of bad data: the status is kInvalidInput with its reason, the inputs held at u_prev.
TEST(RuntimeData, BadDataGivesInvalidInputAndTheReason) {
  using Why = R::InvalidInput;
  std::mt19937 rng(5);
  static R::Workspace ws{};
  static R::Input good{};
  static R::Input in{};
  R::Solution sol{};
  R::Info info{};
  random_model(rng, good);
  R::default_data(good);
  ASSERT_EQ(R::solve(good, R::default_settings(), ws, sol, info), R::Status::kOptimal);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* what;
    void (*spoil)(R::Input&, double);
    Why reason;
  };
  const Case cases[] = {
      {"NaN in x0", [](R::Input& x, double v) { x.x0[1] = v; }, Why::kNonFiniteState},
      {"NaN in Q_3", [](R::Input& x, double v) { x.data.Q[3][1][1] = v; }, Why::kNonFiniteData},
      {"infinite tube", [](R::Input& x, double) { x.data.tube[4].y = std::numeric_limits<double>::infinity(); }, Why::kNonFiniteData},
      {"NaN penalty", [](R::Input& x, double v) { x.data.tube_soft.weight = v; }, Why::kNonFiniteData},
      {"lower > upper on u_2", [](R::Input& x, double) { x.data.input_bounds[2].ay = {0.5, 0.4}; }, Why::kLowerAboveUpper},
      {"speed lower > upper", [](R::Input& x, double) { x.data.state_bounds.vx = {1, -1}; }, Why::kLowerAboveUpper},
      {"negative tube", [](R::Input& x, double) { x.data.tube[1].x = -0.1; }, Why::kNegativeLimit},
      {"negative rate", [](R::Input& x, double) { x.data.input_rates.ay = -1; }, Why::kNegativeLimit},
      {"indefinite Q_2", [](R::Input& x, double) { x.data.Q[2][0][1] = x.data.Q[2][1][0] = 6; }, Why::kWeightNotSemidefinite},
      {"negative Q_5 entry", [](R::Input& x, double) { x.data.Q[5][3][3] = -1e-3; }, Why::kWeightNotSemidefinite},
      {"asymmetric Q_1", [](R::Input& x, double) { x.data.Q[1][0][2] = 0.5; }, Why::kWeightNotSymmetric},
      {"indefinite S", [](R::Input& x, double) { x.data.S[0][1] = x.data.S[1][0] = 2; }, Why::kWeightNotSemidefinite},
      {"negative P entry", [](R::Input& x, double) { x.data.P[2] = -1; }, Why::kWeightNotSemidefinite},
      {"negative R_0 entry", [](R::Input& x, double) { x.data.R[0][1] = -0.1; }, Why::kWeightNotSemidefinite},
      {"zero R_7 (emitted for definite R)", [](R::Input& x, double) { x.data.R[7][0] = 0; }, Why::kInputWeightNotDefinite},
      {"zero quadratic penalty", [](R::Input& x, double) { x.data.tube_soft.quadratic_weight = 0; }, Why::kPenaltyNotPositive},
      {"negative penalty", [](R::Input& x, double) { x.data.tube_soft.weight = -1; }, Why::kPenaltyNotPositive},
  };
  for (const Case& c : cases) {
    in = good;
    c.spoil(in, nan);
    for (int i = 0; i < kHp; ++i) sol.u[i][0] = sol.u[i][1] = 12345;
    EXPECT_EQ(R::solve(in, R::default_settings(), ws, sol, info), R::Status::kInvalidInput) << c.what;
    EXPECT_EQ(info.invalid_input, c.reason) << c.what << ": " << R::to_string(info.invalid_input);
    EXPECT_EQ(R::check_input(in), R::Status::kInvalidInput) << c.what;
    for (int i = 0; i < kHp; ++i)
      for (int q = 0; q < kNu; ++q) EXPECT_EQ(sol.u[i][q], in.u_prev[q]) << c.what;
  }
  // Entry 0 of Q and of the tube are not used (z_0 is measured): not checked.
  in = good;
  in.data.Q[0][0][0] = nan;
  in.data.tube[0].x = -1;
  EXPECT_EQ(R::solve(in, R::default_settings(), ws, sol, info), R::Status::kOptimal);
  EXPECT_EQ(info.invalid_input, Why::kNone);
  EXPECT_STREQ(R::to_string(Why::kWeightNotSemidefinite), "weight_not_semidefinite");
}

// The header's field table matches the struct (what the bindings rely on).
TEST(RuntimeData, FieldTableCoversRuntimeData) {
  int scalars = 0;
  for (int k = 0; k < R::kNumRuntimeFields; ++k) {
    const auto& field = R::runtime_field(k);
    EXPECT_EQ(field.offset, scalars) << field.name;
    scalars += field.stages * field.per_stage;
  }
  EXPECT_EQ(static_cast<std::size_t>(scalars) * sizeof(double), sizeof(R::RuntimeData));
  EXPECT_EQ(L::kNumRuntimeFields, 0);
  EXPECT_FALSE(L::kHasRuntimeData);
}

}  // namespace
