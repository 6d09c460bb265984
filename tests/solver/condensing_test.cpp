// The emitted O(Hp^2) condensing against the textbook dense Eigen construction, on random
// LTV data from the thesis models: Hessian, gradient, constant, every constraint row and bound.
#include <gtest/gtest.h>

#include <random>

#include "dense_reference.h"
#include "scenario.h"
#include "solver_access.h"
#include "variants.h"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

template <class T>
class CondensingTest : public ::testing::Test {};
TYPED_TEST_SUITE(CondensingTest, AllVariants, VariantName);

double relative_error(const MatrixXd& a, const MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

TYPED_TEST(CondensingTest, MatchesDenseEigenConstruction) {
  using T = TypeParam;
  const nlohmann::json ir = solver_access::manifest(T::kName);
  const MatrixXd Q = solver_access::matrix(ir["cost"]["Q"]["matrix"]);
  const MatrixXd R = solver_access::matrix(ir["cost"]["R"]["matrix"]);
  const MatrixXd P = solver_access::matrix(ir["cost"]["P"]["matrix"]);
  const auto& layout = ir["qp_layout"];
  const int ns = static_cast<int>(layout["slacks"].size());
  const int nu = T::kNumInputs, nx = T::kNumStates, hp = T::kHorizon, hc = T::kControlHorizon;
  ASSERT_EQ(T::kNumVariables, ns + hc * nu);

  // Stages of unequal duration (manifest model.stage_durations): costs weighted by dt_i / Ts,
  // the rate limit between u_{j-1} and u_j scaled by dt_{j-1} / Ts (dt_{-1} = Ts).
  std::vector<double> stage_weight, rate_scale(static_cast<std::size_t>(hc), 1.0);
  if (ir["model"].contains("stage_durations")) {
    const double ts = ir["model"]["sampling_time"];
    for (const auto& dt : ir["model"]["stage_durations"]) stage_weight.push_back(dt.template get<double>() / ts);
    ASSERT_EQ(static_cast<int>(stage_weight.size()), hp);
    for (int j = 1; j < hc; ++j) rate_scale[static_cast<std::size_t>(j)] = stage_weight[static_cast<std::size_t>(j - 1)];
  }

  const int riccati_stages = ir["cost"].value("terminal_riccati_stages", 0);

  std::mt19937 rng(1234);
  static typename T::Workspace ws{};
  for (int trial = 0; trial < 20; ++trial) {
    scenario::Builder<T> b;
    b.build(rng);
    const auto& in = b.input;
    ASSERT_EQ(T::linearize(in, ws), T::Status::kOptimal);
    T::condense(in, ws);
    const auto stages = solver_access::stages<T>(ws);
    std::vector<VectorXd> held;
    for (int i = 0; i < hp; ++i) {
      VectorXd e(nu);
      for (int q = 0; q < nu; ++q) e(q) = in.uref[std::min(i, hc - 1)][q] - in.uref[i][q];
      held.push_back(e);
    }
    VectorXd dz0(nx);
    for (int s = 0; s < nx; ++s) dz0(s) = in.x0[s] - in.zref[0][s];
    const MatrixXd P_terminal =
        riccati_stages > 0 ? dense_reference::riccati_terminal_weight(stages.back(), Q, R, P, riccati_stages,
                                                                      stage_weight.empty() ? 1.0 : stage_weight.back())
                           : P;
    const dense_reference::Condensed ref =
        dense_reference::condense(stages, dz0, Q, R, P_terminal, hc, held, stage_weight);

    const auto& qp = ws.qp;
    MatrixXd H(T::kNumVariables, T::kNumVariables);
    VectorXd f(T::kNumVariables);
    for (int r = 0; r < T::kNumVariables; ++r) {
      f(r) = qp.f[r];
      for (int c = 0; c < T::kNumVariables; ++c) H(r, c) = qp.h(r, c);
    }
    EXPECT_LT(relative_error(H.bottomRightCorner(hc * nu, hc * nu), ref.H), 1e-12) << "trial " << trial;
    EXPECT_LT(relative_error(f.tail(hc * nu), ref.f), 1e-12) << "trial " << trial;
    EXPECT_NEAR(ws.objective_constant, ref.constant, 1e-10 * (1 + std::fabs(ref.constant)));
    for (int k = 0; k < ns; ++k) {
      EXPECT_DOUBLE_EQ(H(k, k), 2 * layout["slacks"][k]["quadratic_weight"].template get<double>());
      EXPECT_DOUBLE_EQ(f(k), layout["slacks"][k]["linear_weight"].template get<double>());
      EXPECT_EQ(qp.lb[k], 0.0);
      for (int c = 0; c < T::kNumVariables; ++c) {
        if (c != k) EXPECT_EQ(H(k, c), 0.0);
      }
    }

    // Box bounds on w_j = u_j - uref_j.
    const auto& box_lower = layout["input_box_lower"];
    const auto& box_upper = layout["input_box_upper"];
    for (int j = 0; j < hc; ++j) {
      for (int q = 0; q < nu; ++q) {
        const int var = ns + j * nu + q;
        const double lo = box_lower[q].template get<double>(), hi = box_upper[q].template get<double>();
        if (lo > -1e20) EXPECT_NEAR(qp.lb[var], lo - in.uref[j][q], 1e-14);
        if (hi < 1e20) EXPECT_NEAR(qp.ub[var], hi - in.uref[j][q], 1e-14);
      }
    }

    // A row's coefficient vector over x, checked for both halves of a soft row.
    auto check_row = [&](int row, const VectorXd& coefficients, int slack, double lower, double upper,
                         const std::string& what) {
      const int rows = slack < 0 ? 1 : 2;
      for (int half = 0; half < rows; ++half) {
        const int r = row + half;
        for (int c = 0; c < T::kNumVariables; ++c) {
          double expected = c >= ns ? coefficients(c - ns) : 0.0;
          if (c == slack) expected = half == 0 ? -1.0 : 1.0;
          // Outside its span a row stores nothing: its coefficient there is zero by definition,
          // so an expected nonzero outside the span fails here.
          ASSERT_NEAR(qp.a_at(r, c), expected, 1e-12 * (1 + coefficients.cwiseAbs().maxCoeff())) << what << " col " << c;
        }
        const double lo = slack < 0 || half == 1 ? lower : -1e20;
        const double hi = slack < 0 || half == 0 ? upper : 1e20;
        ASSERT_NEAR(qp.lbA[r], lo, 1e-10 * (1 + std::fabs(lo))) << what;
        ASSERT_NEAR(qp.ubA[r], hi, 1e-10 * (1 + std::fabs(hi))) << what;
      }
    };
    const int input_offset = layout["input_rows_offset"], input_per = layout["input_rows_per_step"];
    for (int j = 0; j < hc; ++j) {
      for (const auto& spec : layout["input_rows"]) {
        const int q = static_cast<int>(std::find(ir["inputs"].begin(), ir["inputs"].end(), spec["input"]) - ir["inputs"].begin());
        VectorXd a = VectorXd::Zero(hc * nu);
        a(j * nu + q) = 1;
        double value = in.uref[j][q];
        const double scale = spec["kind"] == "rate" ? rate_scale[static_cast<std::size_t>(j)] : 1.0;
        if (spec["kind"] == "rate") {
          if (j > 0) {
            a((j - 1) * nu + q) = -1;
            value -= in.uref[j - 1][q];
          } else {
            value -= in.u_prev[q];
          }
        }
        check_row(input_offset + j * input_per + spec["local_row"].template get<int>(), a, spec["slack"],
                  scale * spec["lower"].template get<double>() - value, scale * spec["upper"].template get<double>() - value,
                  "input row at step " + std::to_string(j));
      }
    }
    const int state_offset = layout["state_rows_offset"], state_per = layout["state_rows_per_stage"];
    for (int i = 1; i <= hp; ++i) {
      for (const auto& spec : layout["state_rows"]) {
        const int s = static_cast<int>(std::find(ir["states"].begin(), ir["states"].end(), spec["state"]) - ir["states"].begin());
        const VectorXd a = ref.Gamma.row((i - 1) * nx + s).transpose();
        double value = ref.free((i - 1) * nx + s) + (spec["kind"] == "tube" ? 0.0 : in.zref[i][s]);
        check_row(state_offset + (i - 1) * state_per + spec["local_row"].template get<int>(), a, spec["slack"],
                  spec["lower"].template get<double>() - value, spec["upper"].template get<double>() - value,
                  "state row at stage " + std::to_string(i));
      }
    }
    EXPECT_EQ(T::kNumConstraints, input_per * hc + state_per * hp);
  }
}

}  // namespace
