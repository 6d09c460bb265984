// The steepest-edge weights of the dual active-set QP solver (STEEPEST EDGE in
// templates/qp/dual_active_set.inc): after a long solve, each kept weight wₖ = ‖J₂ᵀnₖ‖² must equal
// nₖᵀ(H⁻¹ − H⁻¹N(NᵀH⁻¹N)⁻¹NᵀH⁻¹)nₖ for the final active normals N, computed here with Eigen from
// H and the active set alone, not from the solver's factors. The solutions themselves are checked
// against Ipopt by the random suites of dual_active_set_test.cpp, which run the same long solves.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>

#include "dual_active_set_host.h"
#include "random_qp.h"
#include "test_instances.h"

namespace {

using qp_testing::RandomQpOptions;
using qp_testing::RefQp;

template <int N, int M>
struct Problem {
  qp_host::DenseQp<N, M> qp;
  qp_host::QpWorkspace<N, M, false, true> ws;
  qp_host::QpResult<N, M> result;
  Problem() { qp_host::qp_reset(ws); }
};

// The normal of group g (row g < M, else the bound on x[g − M]); the sign does not matter here.
Eigen::VectorXd group_normal(const RefQp& ref, int g) {
  const int m = static_cast<int>(ref.A.rows());
  if (g < m) return ref.A.row(g).transpose();
  Eigen::VectorXd e = Eigen::VectorXd::Zero(ref.H.rows());
  e[g - m] = 1.0;
  return e;
}

struct WeightStats {
  int kept = 0;               // solves long enough to form the weights
  int dropped_after = 0;      // of those, solves that dropped more sides than changes came before
  double worst = 0;           // largest |w − reference| / nᵀH⁻¹n
};

template <int N, int M>
void check_weights(std::uint64_t seed0, int count, const RandomQpOptions& base, WeightStats& st) {
  constexpr int kBefore = qp_host::QpDualActiveSet<N, M, M * N, false, true>::kSteepestEdgeAfter;
  auto p = std::make_unique<Problem<N, M>>();
  for (int t = 0; t < test_instances(count); ++t) {
    const std::uint64_t seed = seed0 + static_cast<std::uint64_t>(t);
    const RefQp ref = qp_testing::random_mpc_qp(seed, base, N, M);
    qp_testing::to_fixed<N, M>(ref, p->qp);
    qp_host::qp_reset(p->ws);
    const qp_host::QpSettings settings{1e-10, 1000, false, 0};
    EXPECT_EQ(qp_host::qp_solve(p->qp, settings, p->ws, p->result), qp_host::QpStatus::kOptimal) << "seed " << seed;
    if (!p->ws.edge_valid) continue;
    ++st.kept;
    // adds − drops = the final active count and adds + drops = the changes: more drops than the
    // changes before the weights were formed means some drop updated them.
    const int drops = (p->result.iterations - p->result.active_count) / 2;
    if (drops > kBefore) ++st.dropped_after;
    const Eigen::MatrixXd Hinv = ref.H.inverse();
    const int q = p->ws.active_count;
    Eigen::MatrixXd normals(N, q);
    for (int a = 0; a < q; ++a) normals.col(a) = group_normal(ref, p->ws.active[a] / 2);
    const Eigen::MatrixXd HinvN = Hinv * normals;
    const Eigen::MatrixXd reduced = Hinv - HinvN * (normals.transpose() * HinvN).ldlt().solve(HinvN.transpose());
    for (int g = 0; g < M + N; ++g) {
      const Eigen::VectorXd n = group_normal(ref, g);
      const double expected = n.dot(reduced * n);
      const double scale = n.dot(Hinv * n);
      const double error = std::fabs(p->ws.edge_weight[g] - expected) / scale;
      st.worst = std::max(st.worst, error);
      EXPECT_LE(error, 1e-9) << "seed " << seed << " group " << g << ": weight " << p->ws.edge_weight[g]
                             << ", reduced inverse Hessian " << expected;
    }
  }
}

void print_stats(const char* name, const WeightStats& st) {
  std::printf("[ stats    ] %s: %d solves kept weights, %d dropped sides after, worst relative error %.2e\n",
              name, st.kept, st.dropped_after, st.worst);
}

TEST(SteepestEdge, KeptWeightsAreTheReducedInverseHessianNorms) {
  WeightStats st;
  check_weights<50, 120>(3000, 30, RandomQpOptions{}, st);
  check_weights<25, 60>(2000, 30, RandomQpOptions{}, st);
  print_stats("vertex-like n=25/50", st);
  EXPECT_GE(st.kept, test_instances(30));  // long cold solves: at least half of them get that far
}

TEST(SteepestEdge, DropsKeepTheWeights) {
  WeightStats st;
  check_weights<50, 120>(3500, 40, qp_testing::face_qp_options(), st);
  check_weights<50, 120>(3000, 40, RandomQpOptions{}, st);
  print_stats("faces and vertices n=50", st);
  EXPECT_GE(st.dropped_after, 1);
}

}  // namespace
