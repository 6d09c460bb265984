// Every thesis solver's QP solutions against Ipopt on the same QPs (>= 200 instances per
// variant), with instances in which input bounds, input rates and the tube are active.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "ipopt_qp.h"
#include "scenario.h"
#include "solver_access.h"
#include "variants.h"

namespace {

using Eigen::VectorXd;
namespace ref = mpcgen::reference;

template <class T>
class QpIpoptTest : public ::testing::Test {};
TYPED_TEST_SUITE(QpIpoptTest, AllVariants, VariantName);

// The rows of T's QP that are soft per row (row_penalty > 0: each side costs rho v + q v^2 for
// its violation v, held in the QP solver's dual).
template <class T>
std::vector<int> soft_rows(const typename T::Workspace& ws) {
  std::vector<int> rows;
  if constexpr (T::kSoftRows) {
    for (int r = 0; r < T::kNumConstraints; ++r)
      if (ws.qp.row_penalty[r] > 0 && ws.qp.row_penalty[r] < 1e20) rows.push_back(r);
  } else {
    (void)ws;
  }
  return rows;
}

// T's QP as Ipopt gets it. A row soft per row is written out the textbook way, with two elastic
// variables v_lo, v_hi >= 0 after T's variables: lbA <= a.x + v_lo - v_hi <= ubA, each costing
// rho v + q v^2.
template <class T>
ref::DenseQp to_reference(const typename T::Workspace& ws) {
  const auto& q = ws.qp;
  const std::vector<int> soft = soft_rows<T>(ws);
  const int n = T::kNumVariables, m = T::kNumConstraints, n_all = n + 2 * static_cast<int>(soft.size());
  ref::DenseQp out{Eigen::MatrixXd::Zero(n_all, n_all), VectorXd::Zero(n_all), Eigen::MatrixXd::Zero(m, n_all), VectorXd(m), VectorXd(m),
                   VectorXd::Zero(n_all), VectorXd::Constant(n_all, ref::kNoBound)};
  for (int r = 0; r < n; ++r) {
    out.f(r) = q.f[r];
    out.lb(r) = q.lb[r];
    out.ub(r) = q.ub[r];
    for (int c = 0; c < n; ++c) out.H(r, c) = q.h(r, c);
  }
  for (int r = 0; r < m; ++r) {
    out.lbA(r) = q.lbA[r];
    out.ubA(r) = q.ubA[r];
    for (int c = 0; c < n; ++c) out.A(r, c) = q.a_at(r, c);
  }
  if constexpr (T::kSoftRows) {
    for (std::size_t k = 0; k < soft.size(); ++k) {
      const int r = soft[k];
      for (int side = 0; side < 2; ++side) {
        const int v = n + 2 * static_cast<int>(k) + side;
        out.A(r, v) = side == 0 ? 1.0 : -1.0;
        out.f(v) = q.row_penalty[r];
        out.H(v, v) = 2 * q.row_quadratic[r];
      }
    }
  }
  return out;
}

// Our solution in the reference's variables: each elastic variable at its row side's violation,
// and the multiplier of its bound v >= 0 from its stationarity (rho + 2q v + c y_row + y_v = 0,
// c = +-1): complementarity and sign then test that a violated side carries exactly rho + 2q v.
struct Extended {
  VectorXd x, y_bounds;
};
Extended extend(const ref::DenseQp& qp, int n, const VectorXd& x, const VectorXd& y_rows, const VectorXd& y_bounds) {
  const int n_all = static_cast<int>(qp.f.size());
  Extended e{VectorXd::Zero(n_all), VectorXd::Zero(n_all)};
  e.x.head(n) = x;
  e.y_bounds.head(n) = y_bounds;
  for (int v = n; v < n_all; ++v) {
    int r = 0;
    while (qp.A(r, v) == 0) ++r;
    const double c = qp.A(r, v), value = qp.A.row(r).head(n).dot(x);
    e.x(v) = c > 0 ? std::max(0.0, qp.lbA(r) - value) : std::max(0.0, value - qp.ubA(r));
    e.y_bounds(v) = -(qp.f(v) + qp.H(v, v) * e.x(v) + c * y_rows(r));
  }
  return e;
}

// Which constraint kinds are active at x (within 1e-7 of a bound).
struct ActiveKinds {
  bool input_bound = false, rate = false, tube = false;
};

template <class T>
ActiveKinds active_kinds(const nlohmann::json& ir, const ref::DenseQp& qp, const VectorXd& x) {
  ActiveKinds k;
  const auto& layout = ir["qp_layout"];
  const int ns = static_cast<int>(layout["slacks"].size());
  auto at_bound = [](double value, double lo, double hi) {
    return (lo > -1e20 && value - lo < 1e-7) || (hi < 1e20 && hi - value < 1e-7);
  };
  for (int v = ns; v < T::kNumVariables; ++v) k.input_bound |= at_bound(x(v), qp.lb(v), qp.ub(v));
  const VectorXd Ax = qp.A * x;
  const int per_step = layout["input_rows_per_step"];
  for (int j = 0; j < T::kControlHorizon; ++j) {
    for (const auto& spec : layout["input_rows"]) {
      const int row = layout["input_rows_offset"].template get<int>() + j * per_step + spec["local_row"].template get<int>();
      const int rows = spec["slack"].template get<int>() < 0 ? 1 : 2;
      for (int h = 0; h < rows; ++h) {
        bool active = at_bound(Ax(row + h), qp.lbA(row + h), qp.ubA(row + h));
        (spec["kind"] == "rate" ? k.rate : k.input_bound) |= active;
      }
    }
  }
  const int per_stage = layout["state_rows_per_stage"];
  for (int i = 1; i <= T::kHorizon; ++i) {
    for (const auto& spec : layout["state_rows"]) {
      if (spec["kind"] != "tube") continue;
      const int row = layout["state_rows_offset"].template get<int>() + (i - 1) * per_stage + spec["local_row"].template get<int>();
      const int rows = spec["slack"].template get<int>() < 0 ? 1 : 2;
      for (int h = 0; h < rows; ++h) k.tube |= at_bound(Ax(row + h), qp.lbA(row + h), qp.ubA(row + h));
    }
  }
  return k;
}

TYPED_TEST(QpIpoptTest, SolutionsMatchIpoptOn200Instances) {
  using T = TypeParam;
  const nlohmann::json ir = solver_access::manifest(T::kName);
  std::mt19937 rng(2024);
  static typename T::Workspace ws{};
  typename T::Solution sol{};
  typename T::Info info{};
  typename T::Settings settings = T::default_settings();
  int with_bound = 0, with_rate = 0, with_tube = 0, most_iterations = 0;
  constexpr int kInstances = 200;
  for (int trial = 0; trial < kInstances; ++trial) {
    scenario::Knobs knobs;
    knobs.max_curvature = trial % 3 == 0 ? 0.6 : 0.25;  // sharp arcs push steering onto its bound
    scenario::Builder<T> b;
    b.build(rng, knobs);
    solver_access::keep_previous_input_feasible<T>(ir, b.input);
    settings.warm_start = trial % 2 == 1;  // half warm-started from the previous, unrelated instance
    const auto status = T::solve(b.input, settings, ws, sol, info);
    ASSERT_EQ(status, T::Status::kOptimal) << "trial " << trial << ": " << T::to_string(status) << " after "
                                           << info.iterations << " iterations, primal residual "
                                           << info.primal_residual << ", warm start " << settings.warm_start;

    most_iterations = std::max(most_iterations, info.iterations);
    const ref::DenseQp qp = to_reference<T>(ws);
    // Ipopt to 1e-10, then its active-set polish makes the reference exact to rounding.
    const ref::IpoptQpResult expected = ref::solve_with_ipopt(qp, 1e-10);
    ASSERT_TRUE(expected.ok) << "Ipopt failed on trial " << trial;
    const auto& result = ws.qp_result;
    VectorXd x(T::kNumVariables), y_rows(T::kNumConstraints), y_bounds(T::kNumVariables);
    for (int v = 0; v < T::kNumVariables; ++v) {
      x(v) = result.x[v];
      y_bounds(v) = result.y_bounds[v];
    }
    for (int r = 0; r < T::kNumConstraints; ++r) y_rows(r) = result.y_rows[r];

    const Extended ours = extend(qp, T::kNumVariables, x, y_rows, y_bounds);
    const int ns = static_cast<int>(ir["qp_layout"]["slacks"].size());
    const ref::KktResiduals expected_kkt = expected.kkt;
    for (int v = ns; v < T::kNumVariables; ++v) {
      ASSERT_NEAR(x(v), expected.x(v), 1e-6) << "input variable " << v << ", trial " << trial << ", iterations "
                                             << result.iterations << ", Ipopt polished " << expected.polished
                                             << ", KKT ours " << ref::kkt_residuals(qp, ours.x, y_rows, ours.y_bounds).max()
                                             << ", Ipopt's " << expected_kkt.max();
    }
    const double objective = ref::objective(qp, ours.x);
    ASSERT_NEAR(objective, expected.objective, 1e-8 * std::max(1.0, std::fabs(expected.objective))) << "trial " << trial;
    const ref::KktResiduals kkt = ref::kkt_residuals(qp, ours.x, y_rows, ours.y_bounds);
    const double scale = 1 + qp.H.cwiseAbs().maxCoeff();
    EXPECT_LT(kkt.stationarity, 1e-7 * scale) << "trial " << trial;
    EXPECT_LT(kkt.primal, 1e-8) << "trial " << trial;
    EXPECT_LT(kkt.complementarity, 1e-7 * scale) << "trial " << trial;
    EXPECT_LT(kkt.sign, 1e-8 * scale) << "trial " << trial;

    // The reported MPC cost is the QP objective plus the condensing constant.
    EXPECT_NEAR(info.objective, objective + ws.objective_constant, 1e-9 * (1 + std::fabs(info.objective)));
    const ActiveKinds active = active_kinds<T>(ir, qp, expected.x);
    with_bound += active.input_bound;
    with_rate += active.rate;
    with_tube += active.tube;
  }
  // The instances must exercise every constraint kind the variant has.
  const auto& layout = ir["qp_layout"];
  bool has_rate = false, has_tube = false;
  for (const auto& spec : layout["input_rows"]) has_rate |= spec["kind"] == "rate";
  for (const auto& spec : layout["state_rows"]) has_tube |= spec["kind"] == "tube";
  EXPECT_GE(with_bound, 10) << "instances with an active input bound";
  if (has_rate) EXPECT_GE(with_rate, 10) << "instances with an active input rate";
  if (has_tube) EXPECT_GE(with_tube, 10) << "instances with an active tube";
  std::printf("[ %s ] active input bound in %d, rate in %d, tube in %d of %d instances; at most %d iterations\n",
              T::kName, with_bound, with_rate, with_tube, kInstances, most_iterations);
}

}  // namespace
