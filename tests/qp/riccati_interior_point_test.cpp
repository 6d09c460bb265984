// Tests of the emitted Riccati interior-point OCP solver (templates/qp/riccati_interior_point.inc)
// against independent references: the equivalent dense QP (variables [u_0, x_1, u_1, …, x_N, g,
// one slack per soft row side], dynamics as equality rows) solved by the polished Ipopt reference
// (tests/reference/ipopt_qp.h), and an Eigen dense KKT solve for the unconstrained LQ problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "ipopt_qp.h"
#include "riccati_interior_point_host.h"
#include "test_instances.h"

namespace {

using mpcgen::reference::DenseQp;
using mpcgen::reference::solve_with_ipopt;

constexpr double kInf = 1e20;

// Everything one solve needs, on the heap (N = 20 problems are tens of kB). Value-initialised:
// all data zero, then every row made inactive (no bounds, no slack).
template <class S, int N, int NX, int NU, int NC, int NCN, int NG>
struct Case {
  typename S::template Problem<N, NX, NU, NC, NCN, NG> p;
  typename S::template Workspace<N, NX, NU, NC, NCN, NG> ws;
  typename S::template Result<N, NX, NU, NC, NCN, NG> res;
  void clear_rows() {
    for (int k = 0; k < N; ++k)
      for (int i = 0; i < (NC > 0 ? NC : 1); ++i) {
        p.lower[k][i] = -kInf;
        p.upper[k][i] = kInf;
        p.slack[k][i] = -1;
      }
    for (int i = 0; i < (NCN > 0 ? NCN : 1); ++i) {
      p.lowerN[i] = -kInf;
      p.upperN[i] = kInf;
      p.slackN[i] = -1;
    }
  }
};

struct Double {
  template <int N, int NX, int NU, int NC, int NCN, int NG>
  using Problem = ocp_host::ocp::Ocp<N, NX, NU, NC, NCN, NG>;
  template <int N, int NX, int NU, int NC, int NCN, int NG>
  using Workspace = ocp_host::ocp::OcpWorkspace<N, NX, NU, NC, NCN, NG>;
  template <int N, int NX, int NU, int NC, int NCN, int NG>
  using Result = ocp_host::ocp::OcpResult<N, NX, NU, NC, NCN, NG>;
  using Settings = ocp_host::ocp::OcpSettings;
  using Status = ocp_host::ocp::OcpStatus;
};
struct Float {
  template <int N, int NX, int NU, int NC, int NCN, int NG>
  using Problem = ocp_host_float::ocp::Ocp<N, NX, NU, NC, NCN, NG>;
  template <int N, int NX, int NU, int NC, int NCN, int NG>
  using Workspace = ocp_host_float::ocp::OcpWorkspace<N, NX, NU, NC, NCN, NG>;
  template <int N, int NX, int NU, int NC, int NCN, int NG>
  using Result = ocp_host_float::ocp::OcpResult<N, NX, NU, NC, NCN, NG>;
  using Settings = ocp_host_float::ocp::OcpSettings;
  using Status = ocp_host_float::ocp::OcpStatus;
};

template <int N, int NX, int NU, int NC, int NCN, int NG>
using DCase = Case<Double, N, NX, NU, NC, NCN, NG>;
using Status = ocp_host::ocp::OcpStatus;

template <class C>
std::unique_ptr<C> make_case() {
  auto c = std::make_unique<C>();  // value-initialised: zero
  c->clear_rows();
  return c;
}

template <class C>
Status solve(C& c, double tol = 1e-9, int max_iterations = 100, bool warm_start = false, bool shift = false) {
  return ocp_host::ocp::ocp_solve(c.p, ocp_host::ocp::OcpSettings{tol, max_iterations, warm_start, shift}, c.ws, c.res);
}

// --- the dense equivalent -----------------------------------------------------------------

// Index maps of the dense QP: u_k, x_k (k ≥ 1), g, then one slack per soft row side.
template <int N, int NX, int NU>
struct Layout {
  static int u(int k) { return k * (NU + NX); }
  static int x(int k) { return (k - 1) * (NU + NX) + NU; }
  static constexpr int kStages = N * (NU + NX);
};

struct Dense {
  DenseQp qp;
  double constant = 0;  // the objective's x_0 terms
};

template <class P, int N, int NX, int NU, int NC, int NCN, int NG>
Dense to_dense(const P& p) {
  using L = Layout<N, NX, NU>;
  auto finite = [](double v) { return v > -kInf && v < kInf; };
  // Soft sides first (they add variables).
  int soft = 0;
  auto count_soft = [&](double pen, signed char sl, double lo, double up) {
    if (pen > 0 && sl < 0) soft += int(finite(lo)) + int(finite(up));
  };
  for (int k = 0; k < N; ++k)
    for (int i = 0; i < NC; ++i) count_soft(p.penalty[k][i], p.slack[k][i], p.lower[k][i], p.upper[k][i]);
  for (int i = 0; i < NCN; ++i) count_soft(p.penaltyN[i], p.slackN[i], p.lowerN[i], p.upperN[i]);
  const int n = L::kStages + NG + soft;
  Dense d;
  DenseQp& qp = d.qp;
  qp.H = Eigen::MatrixXd::Zero(n, n);
  qp.f = Eigen::VectorXd::Zero(n);
  qp.lb = Eigen::VectorXd::Constant(n, -kInf);
  qp.ub = Eigen::VectorXd::Constant(n, kInf);
  Eigen::VectorXd x0(NX);
  for (int i = 0; i < NX; ++i) x0[i] = p.x0[i];
  for (int k = 0; k <= N; ++k) {
    if (k >= 1) {
      for (int i = 0; i < NX; ++i) {
        qp.f[L::x(k) + i] = p.q[k][i];
        for (int j = 0; j < NX; ++j) qp.H(L::x(k) + i, L::x(k) + j) = p.Q[k][i][j];
      }
    } else {
      for (int i = 0; i < NX; ++i) {
        d.constant += p.q[0][i] * x0[i];
        for (int j = 0; j < NX; ++j) d.constant += 0.5 * x0[i] * p.Q[0][i][j] * x0[j];
      }
    }
    if (k < N) {
      for (int a = 0; a < NU; ++a) {
        qp.f[L::u(k) + a] = p.r[k][a];
        for (int b = 0; b < NU; ++b) qp.H(L::u(k) + a, L::u(k) + b) = p.R[k][a][b];
        for (int j = 0; j < NX; ++j) {
          if (k == 0) {
            qp.f[L::u(0) + a] += p.S[0][a][j] * x0[j];
          } else {
            qp.H(L::u(k) + a, L::x(k) + j) = p.S[k][a][j];
            qp.H(L::x(k) + j, L::u(k) + a) = p.S[k][a][j];
          }
        }
      }
    }
  }
  for (int j = 0; j < NG; ++j) {
    qp.H(L::kStages + j, L::kStages + j) = p.Hg[j];
    qp.f[L::kStages + j] = p.fg[j];
    qp.lb[L::kStages + j] = 0;
  }
  std::vector<Eigen::VectorXd> rows;
  std::vector<double> lo, up;
  auto new_row = [&]() {
    rows.push_back(Eigen::VectorXd::Zero(n));
    return rows.size() - 1;
  };
  for (int k = 0; k < N; ++k) {  // dynamics: x_{k+1} − A x_k − B u_k = b_k (+ A x_0 at k = 0)
    for (int i = 0; i < NX; ++i) {
      const size_t r = new_row();
      double rhs = p.b[k][i];
      rows[r][L::x(k + 1) + i] = 1;
      for (int j = 0; j < NX; ++j) {
        if (k == 0) rhs += p.A[0][i][j] * x0[j];
        else rows[r][L::x(k) + j] -= p.A[k][i][j];
      }
      for (int a = 0; a < NU; ++a) rows[r][L::u(k) + a] -= p.B[k][i][a];
      lo.push_back(rhs);
      up.push_back(rhs);
    }
  }
  int next_soft = L::kStages + NG;
  auto add = [&](int k, const double* c, const double* dd, double lower, double upper, double pen, int sl) {
    if (!finite(lower) && !finite(upper)) return;
    Eigen::VectorXd a = Eigen::VectorXd::Zero(n);
    double constant = 0;
    for (int j = 0; j < NX; ++j) {
      if (k == 0) constant += c[j] * x0[j];
      else a[L::x(k) + j] = c[j];
    }
    if (dd != nullptr)
      for (int b = 0; b < NU; ++b) a[L::u(k) + b] = dd[b];
    const double l = finite(lower) ? lower - constant : -kInf, u = finite(upper) ? upper - constant : kInf;
    if (sl >= 0 || pen > 0) {
      for (int s = 0; s < 2; ++s) {
        if (!finite(s == 0 ? lower : upper)) continue;
        const size_t r = new_row();
        rows[r] = a;
        int var = -1;
        if (sl >= 0) {
          var = L::kStages + sl;
        } else {
          var = next_soft++;
          qp.f[var] = pen;
          qp.lb[var] = 0;
        }
        rows[r][var] = s == 0 ? 1.0 : -1.0;  // lower − g ≤ value, value ≤ upper + g
        lo.push_back(s == 0 ? l : -kInf);
        up.push_back(s == 0 ? kInf : u);
      }
    } else {
      const size_t r = new_row();
      rows[r] = a;
      lo.push_back(l);
      up.push_back(u);
    }
  };
  for (int k = 0; k < N; ++k)
    for (int i = 0; i < NC; ++i)
      add(k, p.C[k][i], p.D[k][i], p.lower[k][i], p.upper[k][i], p.penalty[k][i], p.slack[k][i]);
  for (int i = 0; i < NCN; ++i) add(N, p.CN[i], nullptr, p.lowerN[i], p.upperN[i], p.penaltyN[i], p.slackN[i]);
  const int m = int(rows.size());
  qp.A = Eigen::MatrixXd::Zero(m, n);
  qp.lbA.resize(m);
  qp.ubA.resize(m);
  for (int r = 0; r < m; ++r) {
    qp.A.row(r) = rows[r].transpose();
    qp.lbA[r] = lo[r];
    qp.ubA[r] = up[r];
  }
  return d;
}

// Our result as the dense QP's variable vector (the soft slacks as the rows' violations).
template <class P, class R, int N, int NX, int NU, int NC, int NCN, int NG>
Eigen::VectorXd to_vector(const P& p, const R& res, int n) {
  using L = Layout<N, NX, NU>;
  Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < N; ++k) {
    for (int a = 0; a < NU; ++a) z[L::u(k) + a] = double(res.u[k][a]);
    for (int i = 0; i < NX; ++i) z[L::x(k + 1) + i] = double(res.x[k + 1][i]);
  }
  for (int j = 0; j < NG; ++j) z[L::kStages + j] = double(res.g[j]);
  int next = L::kStages + NG;
  auto finite = [](double v) { return v > -kInf && v < kInf; };
  auto add = [&](const double* c, const double* d, const double* x, const double* u, double lower, double upper,
                 double pen, signed char sl) {
    if (!(pen > 0) || sl >= 0) return;
    double value = 0;
    for (int j = 0; j < NX; ++j) value += c[j] * x[j];
    if (d != nullptr)
      for (int b = 0; b < NU; ++b) value += d[b] * u[b];
    if (finite(lower)) z[next++] = std::max(0.0, lower - value);
    if (finite(upper)) z[next++] = std::max(0.0, value - upper);
  };
  for (int k = 0; k < N; ++k)
    for (int i = 0; i < NC; ++i)
      add(p.C[k][i], p.D[k][i], res.x[k], res.u[k], p.lower[k][i], p.upper[k][i], p.penalty[k][i], p.slack[k][i]);
  for (int i = 0; i < NCN; ++i)
    add(p.CN[i], nullptr, res.x[N], nullptr, p.lowerN[i], p.upperN[i], p.penaltyN[i], p.slackN[i]);
  return z;
}

double inf_norm(const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

// Solves with Ipopt and compares x, u, g and the objective (relative to the solution's size).
template <int N, int NX, int NU, int NC, int NCN, int NG>
void expect_matches_ipopt(const DCase<N, NX, NU, NC, NCN, NG>& c, double rel = 1e-6, const char* what = "") {
  const Dense d = to_dense<decltype(c.p), N, NX, NU, NC, NCN, NG>(c.p);
  const auto ref = solve_with_ipopt(d.qp);
  ASSERT_TRUE(ref.ok) << what;
  const Eigen::VectorXd ours = to_vector<decltype(c.p), decltype(c.res), N, NX, NU, NC, NCN, NG>(c.p, c.res, int(d.qp.f.size()));
  const int stages = Layout<N, NX, NU>::kStages + NG;  // x, u, g (the soft slacks follow from them)
  const double scale = 1 + inf_norm(ref.x.head(stages));
  EXPECT_LE(inf_norm(ours.head(stages) - ref.x.head(stages)), rel * scale) << what;
  const double ref_objective = ref.objective + d.constant;
  EXPECT_NEAR(c.res.objective, ref_objective, rel * (1 + std::fabs(ref_objective))) << what;
  // Our objective is the dense objective at our point.
  EXPECT_NEAR(c.res.objective, mpcgen::reference::objective(d.qp, ours) + d.constant,
              1e-9 * (1 + std::fabs(ref_objective)))
      << what;
}

// --- random data ----------------------------------------------------------------------------

struct Rng {
  std::mt19937 gen;
  explicit Rng(unsigned seed) : gen(seed) {}
  double uniform(double a = -1, double b = 1) { return std::uniform_real_distribution<double>(a, b)(gen); }
};

// Random dynamics with spectral radius about `radius`, PSD stage costs [Q S'; S R] ≻ 0, linear
// terms, small offsets, and x_0.
template <int N, int NX, int NU, int NC, int NCN, int NG>
void random_lq(DCase<N, NX, NU, NC, NCN, NG>& c, Rng& rng, double radius, bool time_varying = true) {
  auto& p = c.p;
  Eigen::MatrixXd a0(NX, NX), b0(NX, NU);
  for (int k = 0; k < N; ++k) {
    if (k == 0 || time_varying) {
      for (int i = 0; i < NX; ++i) {
        for (int j = 0; j < NX; ++j) a0(i, j) = rng.uniform();
        for (int j = 0; j < NU; ++j) b0(i, j) = rng.uniform();
      }
      const double rho = a0.eigenvalues().cwiseAbs().maxCoeff();
      a0 *= radius / rho;
    }
    for (int i = 0; i < NX; ++i) {
      for (int j = 0; j < NX; ++j) p.A[k][i][j] = a0(i, j);
      for (int j = 0; j < NU; ++j) p.B[k][i][j] = b0(i, j);
      p.b[k][i] = 0.05 * rng.uniform();
    }
  }
  for (int k = 0; k <= N; ++k) {
    const int n = k < N ? NX + NU : NX;
    Eigen::MatrixXd w(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) w(i, j) = rng.uniform();
    const Eigen::MatrixXd h = 0.3 * w * w.transpose() + 0.2 * Eigen::MatrixXd::Identity(n, n);
    for (int i = 0; i < NX; ++i) {
      for (int j = 0; j < NX; ++j) p.Q[k][i][j] = h(i, j);
      p.q[k][i] = 0.1 * rng.uniform();
    }
    if (k < N) {
      for (int a = 0; a < NU; ++a) {
        for (int b = 0; b < NU; ++b) p.R[k][a][b] = h(NX + a, NX + b);
        for (int j = 0; j < NX; ++j) p.S[k][a][j] = h(NX + a, j);
        p.r[k][a] = 0.1 * rng.uniform();
      }
    }
  }
  for (int i = 0; i < NX; ++i) p.x0[i] = 2 * rng.uniform();
}

// Rows 0 … NU−1 of every stage: input bounds |u| ≤ umax.
template <int N, int NX, int NU, int NC, int NCN, int NG>
void input_bounds(DCase<N, NX, NU, NC, NCN, NG>& c, double umax) {
  static_assert(NC >= NU, "room for the input bounds");
  for (int k = 0; k < N; ++k)
    for (int a = 0; a < NU; ++a) {
      c.p.D[k][a][a] = 1;
      c.p.lower[k][a] = -umax;
      c.p.upper[k][a] = umax;
    }
}

// Counts the row sides of the result that are violated (soft) or active.
template <int N, int NX, int NU, int NC, int NCN, int NG>
int violated_soft_sides(const DCase<N, NX, NU, NC, NCN, NG>& c, double margin = 1e-4) {
  int count = 0;
  for (int k = 0; k <= N; ++k) {
    for (int i = 0; i < (k < N ? NC : NCN); ++i) {
      const bool stage = k < N;
      const double pen = stage ? c.p.penalty[k][i] : c.p.penaltyN[i];
      const signed char sl = stage ? c.p.slack[k][i] : c.p.slackN[i];
      if (!(pen > 0) && sl < 0) continue;
      const double* cr = stage ? c.p.C[k][i] : c.p.CN[i];
      double value = 0;
      for (int j = 0; j < NX; ++j) value += cr[j] * c.res.x[k][j];
      if (stage)
        for (int a = 0; a < NU; ++a) value += c.p.D[k][i][a] * c.res.u[k][a];
      const double lo = stage ? c.p.lower[k][i] : c.p.lowerN[i], up = stage ? c.p.upper[k][i] : c.p.upperN[i];
      if (value < lo - margin || value > up + margin) ++count;
    }
  }
  return count;
}

// Bitwise the same result (field by field: the struct has padding).
template <int N, int NX, int NU, int NG, class R>
void expect_same_result(const R& a, const R& b) {
  EXPECT_EQ(std::memcmp(a.x, b.x, sizeof(a.x)), 0);
  EXPECT_EQ(std::memcmp(a.u, b.u, sizeof(a.u)), 0);
  if (NG > 0) EXPECT_EQ(std::memcmp(a.g, b.g, sizeof(a.g)), 0);
  EXPECT_EQ(std::memcmp(&a.objective, &b.objective, sizeof(a.objective)), 0);
  EXPECT_EQ(std::memcmp(&a.primal_residual, &b.primal_residual, sizeof(a.primal_residual)), 0);
  EXPECT_EQ(std::memcmp(&a.dual_residual, &b.dual_residual, sizeof(a.dual_residual)), 0);
  EXPECT_EQ(a.iterations, b.iterations);
}

void report(const char* name, int iterations) { std::printf("[ %s ] %d iterations\n", name, iterations); }

// --- tests ----------------------------------------------------------------------------------

// No inequalities: one Newton step is the exact solution; compare with an Eigen KKT solve of the
// dense equality-constrained QP.
TEST(RiccatiInteriorPoint, UnconstrainedLqMatchesDenseKkt) {
  constexpr int N = 15, NX = 4, NU = 2;
  for (unsigned seed : {1u, 2u, 3u}) {
    auto c = make_case<DCase<N, NX, NU, 0, 0, 0>>();
    Rng rng(seed);
    random_lq(*c, rng, seed == 2 ? 1.3 : 0.9);
    ASSERT_EQ(solve(*c), Status::kOptimal);
    const Dense d = to_dense<decltype(c->p), N, NX, NU, 0, 0, 0>(c->p);
    const int n = int(d.qp.f.size()), m = int(d.qp.A.rows());
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + m, n + m);
    kkt.topLeftCorner(n, n) = d.qp.H;
    kkt.topRightCorner(n, m) = d.qp.A.transpose();
    kkt.bottomLeftCorner(m, n) = d.qp.A;
    Eigen::VectorXd rhs(n + m);
    rhs << -d.qp.f, d.qp.lbA;
    const Eigen::VectorXd z = kkt.fullPivLu().solve(rhs).head(n);
    const Eigen::VectorXd ours = to_vector<decltype(c->p), decltype(c->res), N, NX, NU, 0, 0, 0>(c->p, c->res, n);
    EXPECT_LE(inf_norm(ours - z), 1e-9 * (1 + inf_norm(z))) << "seed " << seed;
    EXPECT_NEAR(c->res.objective, 0.5 * z.dot(d.qp.H * z) + d.qp.f.dot(z) + d.constant,
                1e-9 * (1 + std::fabs(c->res.objective)));
    EXPECT_LE(c->res.iterations, 1);
    EXPECT_LE(c->res.primal_residual, 1e-10);
    EXPECT_LE(c->res.dual_residual, 1e-9);
  }
}

// Random stable and unstable systems, input bounds active at the optimum, rows on (x, u) at every
// stage incl. k = 0 (where x_0 is data) and a terminal box.
TEST(RiccatiInteriorPoint, InputBoundsRandomSystemsMatchIpopt) {
  constexpr int N = 20, NX = 4, NU = 2, NC = 3, NCN = 2;
  int max_iterations = 0, total = 0, count = 0, infeasible = 0, with_active = 0, polished = 0;
  const int instances = test_instances(12);
  for (int seed = 0; seed < instances; ++seed) {
    auto c = make_case<DCase<N, NX, NU, NC, NCN, 0>>();
    Rng rng(100u + unsigned(seed));
    random_lq(*c, rng, seed % 2 ? 1.08 : 0.85, seed % 3 != 0);
    for (int i = 0; i < NX; ++i) c->p.x0[i] *= 0.5;
    input_bounds(*c, 0.25);
    for (int k = 0; k < N; ++k) {  // a mixed row, one side only
      for (int j = 0; j < NX; ++j) c->p.C[k][2][j] = rng.uniform();
      c->p.D[k][2][0] = 0.5;
      c->p.upper[k][2] = 1.5;
    }
    for (int i = 0; i < NCN; ++i) {
      c->p.CN[i][i] = 1;
      c->p.lowerN[i] = -2;
      c->p.upperN[i] = 2;
    }
    const Status st = solve(*c);
    const Dense d = to_dense<decltype(c->p), N, NX, NU, NC, NCN, 0>(c->p);
    const auto ref = solve_with_ipopt(d.qp);
    if (!ref.ok && ref.ipopt_status == 2 /* Infeasible_Problem_Detected */) {  // the terminal box is out of reach
      EXPECT_EQ(st, Status::kInfeasible) << "seed " << seed;
      ++infeasible;
      continue;
    }
    ASSERT_EQ(st, Status::kOptimal) << "seed " << seed;
    int active = 0;
    for (int k = 0; k < N; ++k)
      for (int a = 0; a < NU; ++a) active += std::fabs(std::fabs(c->res.u[k][a]) - 0.25) < 1e-6;
    with_active += active > 0;
    EXPECT_LE(c->res.primal_residual, 1e-8);
    EXPECT_LE(c->res.dual_residual, 1e-7);
    // The active-set polish: rounding-level agreement with the (polished) Ipopt reference.
    expect_matches_ipopt(*c, c->res.polished ? 1e-9 : 1e-6, ("seed " + std::to_string(seed)).c_str());
    polished += c->res.polished;
    max_iterations = std::max(max_iterations, c->res.iterations);
    total += c->res.iterations;
    ++count;
  }
  EXPECT_GE(polished, count * 3 / 4) << "the polish is rarely accepted";
  std::printf("[ input bounds ] iterations: mean %.1f, max %d (%d feasible, %d infeasible)\n", double(total) / count,
              max_iterations, count, infeasible);
  EXPECT_GE(count, instances - 3);
  EXPECT_GE(with_active, count / 2) << "too few instances with an input bound active";
  EXPECT_LE(max_iterations, 30);
}

// State rows that cannot be met: soft per row (L1 penalty, violated at the optimum) and relaxed
// by shared slacks g (two of them, one also on a terminal row).
TEST(RiccatiInteriorPoint, SoftRowsAndSharedSlacksMatchIpopt) {
  constexpr int N = 20, NX = 4, NU = 2, NC = 4, NCN = 2, NG = 2;
  int max_iterations = 0, polished = 0;
  for (unsigned seed : {7u, 8u, 9u, 10u}) {
    auto c = make_case<DCase<N, NX, NU, NC, NCN, NG>>();
    Rng rng(seed);
    random_lq(*c, rng, 1.05);
    input_bounds(*c, 0.3);
    for (int i = 0; i < NX; ++i) c->p.x0[i] = 3.0 * (i % 2 ? -1 : 1);
    for (int k = 0; k < N; ++k) {
      c->p.C[k][2][0] = 1;  // soft: |x_0| ≤ 0.5, penalty 2
      c->p.lower[k][2] = -0.5;
      c->p.upper[k][2] = 0.5;
      c->p.penalty[k][2] = 2.0;
      c->p.C[k][3][1] = 1;  // slack 0 or 1: x_1 + u_0 ≥ −0.4 (one side)
      c->p.D[k][3][0] = 1;
      c->p.lower[k][3] = -0.4;
      c->p.slack[k][3] = static_cast<signed char>(k < N / 2 ? 0 : 1);
    }
    c->p.CN[0][2] = 1;  // terminal: x_2 ∈ [−0.1, 0.1] relaxed by g_1; x_3 ≤ −2 soft
    c->p.lowerN[0] = -0.1;
    c->p.upperN[0] = 0.1;
    c->p.slackN[0] = 1;
    c->p.CN[1][3] = 1;
    c->p.upperN[1] = -2;
    c->p.penaltyN[1] = 5;
    c->p.Hg[0] = 10;
    c->p.fg[0] = 1;
    c->p.Hg[1] = 1;
    c->p.fg[1] = 0.5;
    ASSERT_EQ(solve(*c), Status::kOptimal) << "seed " << seed;
    EXPECT_GT(violated_soft_sides(*c), 0) << "seed " << seed;
    EXPECT_GT(c->res.g[0] + c->res.g[1], 1e-3) << "seed " << seed << ": no slack in use";
    EXPECT_LE(c->res.primal_residual, 1e-8);
    expect_matches_ipopt(*c, c->res.polished ? 1e-9 : 1e-6, ("seed " + std::to_string(seed)).c_str());
    if (c->res.polished) EXPECT_LE(c->res.primal_residual, 1e-12) << "seed " << seed;
    polished += c->res.polished;
    max_iterations = std::max(max_iterations, c->res.iterations);
  }
  EXPECT_GE(polished, 3) << "the polish is rarely accepted";
  report("soft rows and shared slacks, max", max_iterations);
}

// R = 0 (only semidefinite), states without cost (Q = diag(1, 0, 1, 0)), a terminal cost and input
// bounds: strictly convex in the inputs only through the dynamics and the terminal cost.
TEST(RiccatiInteriorPoint, ZeroInputWeightWithTerminalCostMatchesIpopt) {
  constexpr int N = 20, NX = 4, NU = 2, NC = 2;
  for (unsigned seed : {21u, 22u, 23u}) {
    auto c = make_case<DCase<N, NX, NU, NC, 0, 0>>();
    Rng rng(seed);
    random_lq(*c, rng, 0.95);
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < NX; ++i) {
        for (int j = 0; j < NX; ++j) c->p.Q[k][i][j] = (i == j && (i % 2 == 0 || k == N)) ? 1.0 : 0.0;
        c->p.q[k][i] = 0;
      }
      if (k < N)
        for (int a = 0; a < NU; ++a) {
          for (int b = 0; b < NU; ++b) c->p.R[k][a][b] = 0;
          for (int j = 0; j < NX; ++j) c->p.S[k][a][j] = 0;
          c->p.r[k][a] = 0;
        }
    }
    input_bounds(*c, 0.5);
    ASSERT_EQ(solve(*c), Status::kOptimal) << "seed " << seed;
    expect_matches_ipopt(*c, 1e-6, ("seed " + std::to_string(seed)).c_str());
    report("R = 0", c->res.iterations);
  }
}

// Hard equality rows (lower == upper): an input combination fixed at every stage and a terminal
// state, together with input bounds.
TEST(RiccatiInteriorPoint, EqualityRowsMatchIpopt) {
  constexpr int N = 20, NX = 4, NU = 2, NC = 3, NCN = 1;
  for (unsigned seed : {31u, 32u, 33u}) {
    auto c = make_case<DCase<N, NX, NU, NC, NCN, 0>>();
    Rng rng(seed);
    random_lq(*c, rng, 0.9);
    input_bounds(*c, 1.0);
    for (int k = 0; k < N; ++k) {
      c->p.D[k][2][0] = 1;
      c->p.D[k][2][1] = -0.5;
      c->p.C[k][2][3] = 0.2;
      c->p.lower[k][2] = c->p.upper[k][2] = 0.1;
    }
    c->p.CN[0][0] = 1;
    c->p.lowerN[0] = c->p.upperN[0] = 0.05;
    ASSERT_EQ(solve(*c), Status::kOptimal) << "seed " << seed;
    EXPECT_LE(c->res.primal_residual, 1e-8);
    EXPECT_NEAR(c->res.x[N][0], 0.05, 1e-8);
    expect_matches_ipopt(*c, 1e-6, ("seed " + std::to_string(seed)).c_str());
    report("equality rows", c->res.iterations);
  }
}

// Hard rows that contradict each other on a state: never optimal.
TEST(RiccatiInteriorPoint, InfeasibleHardRowsAreNotOptimal) {
  constexpr int N = 10, NX = 3, NU = 1, NC = 3;
  for (unsigned seed : {41u, 42u}) {
    auto c = make_case<DCase<N, NX, NU, NC, 0, 0>>();
    Rng rng(seed);
    random_lq(*c, rng, 0.9);
    input_bounds(*c, 1.0);
    // x_5[0] ≤ −1 and x_5[0] ≥ 1 as two rows.
    c->p.C[5][1][0] = 1;
    c->p.upper[5][1] = -1;
    c->p.C[5][2][0] = 1;
    c->p.lower[5][2] = 1;
    const Status st = solve(*c, 1e-9, 200);
    EXPECT_NE(st, Status::kOptimal) << "seed " << seed;
    EXPECT_TRUE(st == Status::kInfeasible || st == Status::kMaxIterations) << int(st);
    std::printf("[ infeasible ] status %d after %d iterations\n", int(st), c->res.iterations);
    for (int k = 0; k <= N; ++k)
      for (int i = 0; i < NX; ++i) EXPECT_TRUE(std::isfinite(c->res.x[k][i]));
  }
  {  // input bounds that cannot hold: |u| ≤ 1 with u ≥ 2 (lower > upper on one row is found up front)
    auto c = make_case<DCase<N, NX, NU, NC, 0, 0>>();
    Rng rng(43);
    random_lq(*c, rng, 0.9);
    input_bounds(*c, 1.0);
    c->p.D[3][1][0] = 1;
    c->p.lower[3][1] = 2;
    const Status st = solve(*c, 1e-9, 200);
    EXPECT_NE(st, Status::kOptimal);
    std::printf("[ infeasible inputs ] status %d after %d iterations\n", int(st), c->res.iterations);
    c->p.lower[3][1] = 3;
    c->p.upper[3][1] = 2;
    EXPECT_EQ(solve(*c), Status::kInfeasible);
  }
}

TEST(RiccatiInteriorPoint, NonFiniteDataIsNumericalFailure) {
  constexpr int N = 5, NX = 2, NU = 1, NC = 1;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (int which = 0; which < 5; ++which) {
    auto c = make_case<DCase<N, NX, NU, NC, 0, 0>>();
    Rng rng(51);
    random_lq(*c, rng, 0.9);
    input_bounds(*c, 1.0);
    switch (which) {
      case 0: c->p.A[2][1][0] = nan; break;
      case 1: c->p.Q[3][0][0] = inf; break;
      case 2: c->p.x0[1] = nan; break;
      case 3: c->p.upper[1][0] = nan; break;
      default: c->p.D[4][0][0] = -inf; break;
    }
    EXPECT_EQ(solve(*c), Status::kNumericalFailure) << which;
    for (int k = 0; k <= N; ++k)
      for (int i = 0; i < NX; ++i) EXPECT_TRUE(std::isfinite(c->res.x[k][i])) << which;
  }
  {  // infinite bounds are allowed (no side)
    auto c = make_case<DCase<N, NX, NU, NC, 0, 0>>();
    Rng rng(52);
    random_lq(*c, rng, 0.9);
    input_bounds(*c, 1.0);
    c->p.upper[2][0] = inf;
    c->p.lower[2][0] = -inf;
    EXPECT_EQ(solve(*c), Status::kOptimal);
  }
}

// The float instantiation on a small problem, against the double solve.
TEST(RiccatiInteriorPoint, FloatSolvesSmallProblem) {
  constexpr int N = 10, NX = 3, NU = 1, NC = 2, NCN = 1, NG = 1;
  auto c = make_case<DCase<N, NX, NU, NC, NCN, NG>>();
  Rng rng(61);
  random_lq(*c, rng, 0.95);
  input_bounds(*c, 0.3);
  for (int k = 0; k < N; ++k) {
    c->p.C[k][1][0] = 1;
    c->p.upper[k][1] = 0.2;
    c->p.penalty[k][1] = 1.0;
  }
  c->p.CN[0][1] = 1;
  c->p.lowerN[0] = -0.05;
  c->p.upperN[0] = 0.05;
  c->p.slackN[0] = 0;
  c->p.Hg[0] = 2;
  c->p.fg[0] = 0.5;
  ASSERT_EQ(solve(*c), Status::kOptimal);
  expect_matches_ipopt(*c, 1e-6, "double");

  auto f = std::make_unique<Case<Float, N, NX, NU, NC, NCN, NG>>();
  f->clear_rows();
  // Copy the data field by field (float <- double).
  auto copy = [](auto& dst, const auto& src) {
    float* d = reinterpret_cast<float*>(&dst);
    const double* s = reinterpret_cast<const double*>(&src);
    for (size_t i = 0; i < sizeof(src) / sizeof(double); ++i) d[i] = float(s[i]);
  };
  copy(f->p.x0, c->p.x0);
  copy(f->p.A, c->p.A);
  copy(f->p.B, c->p.B);
  copy(f->p.b, c->p.b);
  copy(f->p.Q, c->p.Q);
  copy(f->p.S, c->p.S);
  copy(f->p.R, c->p.R);
  copy(f->p.q, c->p.q);
  copy(f->p.r, c->p.r);
  copy(f->p.C, c->p.C);
  copy(f->p.D, c->p.D);
  copy(f->p.lower, c->p.lower);
  copy(f->p.upper, c->p.upper);
  copy(f->p.CN, c->p.CN);
  copy(f->p.lowerN, c->p.lowerN);
  copy(f->p.upperN, c->p.upperN);
  copy(f->p.penalty, c->p.penalty);
  copy(f->p.penaltyN, c->p.penaltyN);
  copy(f->p.Hg, c->p.Hg);
  copy(f->p.fg, c->p.fg);
  std::memcpy(f->p.slack, c->p.slack, sizeof(c->p.slack));
  std::memcpy(f->p.slackN, c->p.slackN, sizeof(c->p.slackN));
  const auto st = ocp_host_float::ocp::ocp_solve(f->p, ocp_host_float::ocp::OcpSettings{1e-5f, 100, false, false}, f->ws, f->res);
  ASSERT_EQ(st, ocp_host_float::ocp::OcpStatus::kOptimal);
  double err = 0, size = 0;
  for (int k = 0; k <= N; ++k)
    for (int i = 0; i < NX; ++i) {
      err = std::max(err, std::fabs(double(f->res.x[k][i]) - c->res.x[k][i]));
      size = std::max(size, std::fabs(c->res.x[k][i]));
    }
  for (int k = 0; k < N; ++k)
    for (int a = 0; a < NU; ++a) {
      err = std::max(err, std::fabs(double(f->res.u[k][a]) - c->res.u[k][a]));
      size = std::max(size, std::fabs(c->res.u[k][a]));
    }
  err = std::max(err, std::fabs(double(f->res.g[0]) - c->res.g[0]));
  EXPECT_LE(err, 1e-4 * (1 + size));
  EXPECT_NEAR(double(f->res.objective), c->res.objective, 1e-4 * (1 + std::fabs(c->res.objective)));
  report("float", f->res.iterations);
}

// Garbage (NaN bytes) in the workspace changes nothing: every value is written before it is read.
TEST(RiccatiInteriorPoint, ResultIndependentOfWorkspaceContents) {
  constexpr int N = 20, NX = 4, NU = 2, NC = 4, NCN = 1, NG = 1;
  auto c = make_case<DCase<N, NX, NU, NC, NCN, NG>>();
  Rng rng(71);
  random_lq(*c, rng, 1.1);
  input_bounds(*c, 0.4);
  for (int k = 0; k < N; ++k) {
    c->p.C[k][2][0] = 1;
    c->p.upper[k][2] = 0.3;
    c->p.penalty[k][2] = 1;
    c->p.C[k][3][1] = 1;
    c->p.lower[k][3] = -0.2;
    c->p.slack[k][3] = 0;
  }
  c->p.CN[0][0] = 1;
  c->p.lowerN[0] = c->p.upperN[0] = 0;
  c->p.Hg[0] = 3;
  ASSERT_EQ(solve(*c), Status::kOptimal);
  const auto clean = c->res;
  std::memset(static_cast<void*>(&c->ws), 0xff, sizeof(c->ws));  // NaN in every Scalar
  std::memset(static_cast<void*>(&c->res), 0xff, sizeof(c->res));
  ASSERT_EQ(solve(*c), Status::kOptimal);
  expect_same_result<N, NX, NU, NG>(clean, c->res);
}

// The long-horizon size (N = 100, NX = 8): converges, and a second solve with the same workspace
// gives the same answer (no state carried over).
TEST(RiccatiInteriorPoint, LongHorizonConverges) {
  constexpr int N = 100, NX = 8, NU = 2, NC = 4;
  auto c = make_case<DCase<N, NX, NU, NC, 0, 0>>();
  Rng rng(81);
  random_lq(*c, rng, 1.0, false);
  input_bounds(*c, 0.5);
  for (int k = 0; k < N; ++k) {
    c->p.C[k][2][0] = 1;
    c->p.lower[k][2] = -1;
    c->p.upper[k][2] = 1;
    c->p.C[k][3][1] = 1;
    c->p.lower[k][3] = -1;
    c->p.upper[k][3] = 1;
  }
  for (int i = 0; i < NX; ++i) c->p.x0[i] = 0.9 * (i % 2 ? -1 : 1);
  ASSERT_EQ(solve(*c), Status::kOptimal);
  report("N = 100", c->res.iterations);
  EXPECT_LE(c->res.iterations, 30);
  const auto first = c->res;
  ASSERT_EQ(solve(*c), Status::kOptimal);
  expect_same_result<N, NX, NU, 0>(first, c->res);
}

// A jerk-limited axis (position, velocity, acceleration, jerk; snap input) moving 3 m from rest:
// the velocity, acceleration and jerk bounds become active together along the move, and the
// curvature spans seven decades (terminal weight 2000, snap weight 2e-4).
TEST(RiccatiInteriorPoint, StiffAxisMoveMatchesIpopt) {
  constexpr int N = 40, NX = 4, NU = 1, NC = 4;
  const double ts = 0.05, target = 3.0;
  auto c = make_case<DCase<N, NX, NU, NC, 0, 0>>();
  auto& p = c->p;
  const double q_diag[NX] = {200, 2, 0.2, 0.02}, limits[NX] = {0, 2, 4, 20};
  for (int k = 0; k <= N; ++k) {
    for (int i = 0; i < NX; ++i) {
      p.Q[k][i][i] = (k == N ? 10 : 1) * q_diag[i];
      p.q[k][i] = i == 0 ? -p.Q[k][0][0] * target : 0.0;
    }
    if (k == N) break;
    // The chain's exact discretisation: x_{k+1} = exp(A ts) x_k + (∫ exp(A s) ds B) u_k.
    const double f[NX] = {1, ts, ts * ts / 2, ts * ts * ts / 6};
    for (int i = 0; i < NX; ++i) {
      for (int j = i; j < NX; ++j) p.A[k][i][j] = f[j - i];
      p.B[k][i][0] = f[NX - 1 - i] * ts / (NX - i);
    }
    p.R[k][0][0] = 2e-4;
    for (int i = 1; i < NX; ++i) {  // |v| <= 2, |a| <= 4, |j| <= 20
      p.C[k][i][i] = 1;
      p.lower[k][i] = -limits[i];
      p.upper[k][i] = limits[i];
    }
    p.D[k][0][0] = 1;  // |snap| <= 200
    p.lower[k][0] = -200;
    p.upper[k][0] = 200;
  }
  ASSERT_EQ(solve(*c), Status::kOptimal);
  report(c->res.polished ? "stiff axis move, polished" : "stiff axis move, not polished", c->res.iterations);
  EXPECT_LE(c->res.iterations, 30);
  expect_matches_ipopt(*c, 1e-7);
}

// --- warm start (see WARM START) ----------------------------------------------------------

// A receding-horizon sequence: each problem's x_0 is the last one's x_1 under its first input plus
// a disturbance, with input bounds, a tube row on x_0 relaxed by a shared slack, a soft row and a
// terminal box. Solved warm (the last solve's active set first; shifted or not) and cold in
// separate workspaces: the warm solves must match Ipopt as the polished cold ones do, and most of
// them must come from the warm start's active-set solve, without an interior-point iteration.
void run_receding_horizon(bool shift) {
  constexpr int N = 30, NX = 4, NU = 2, NC = 4, NCN = 2, NG = 1;
  auto warm = make_case<DCase<N, NX, NU, NC, NCN, NG>>();
  Rng rng(91);
  random_lq(*warm, rng, 1.02, false);
  input_bounds(*warm, 0.3);
  for (int k = 0; k < N; ++k) {
    warm->p.C[k][2][0] = 1;  // tube |x_0| ≤ 0.6, relaxed by g_0
    warm->p.lower[k][2] = -0.6;
    warm->p.upper[k][2] = 0.6;
    warm->p.slack[k][2] = 0;
    warm->p.C[k][3][1] = 1;  // soft x_1 ≤ 0.5, penalty 3
    warm->p.upper[k][3] = 0.5;
    warm->p.penalty[k][3] = 3;
  }
  for (int i = 0; i < NCN; ++i) {
    warm->p.CN[i][i] = 1;
    warm->p.lowerN[i] = -1;
    warm->p.upperN[i] = 1;
  }
  warm->p.Hg[0] = 20;
  warm->p.fg[0] = 2;
  for (int i = 0; i < NX; ++i) warm->p.x0[i] = 1.5 * (i % 2 ? -1 : 1);
  auto cold = make_case<DCase<N, NX, NU, NC, NCN, NG>>();
  int warm_solves = 0, fallbacks = 0, active_steps = 0;
  const int steps = test_instances(40);
  for (int step = 0; step < steps; ++step) {
    cold->p = warm->p;
    ASSERT_EQ(solve(*warm, 1e-9, 100, true, shift), Status::kOptimal) << "step " << step;
    ASSERT_EQ(solve(*cold), Status::kOptimal) << "step " << step;
    const std::string what = "step " + std::to_string(step);
    expect_matches_ipopt(*warm, warm->res.warm || warm->res.polished ? 1e-9 : 1e-6, what.c_str());
    if (warm->res.warm) {
      ++warm_solves;
      EXPECT_EQ(warm->res.iterations, 0) << what;
      EXPECT_GE(warm->res.warm_rounds, 1) << what;
      EXPECT_LE(warm->res.primal_residual, 1e-12) << what;
    } else if (step > 0) {
      ++fallbacks;
      EXPECT_GE(warm->res.warm_rounds, 1) << what << ": a kept set was not tried";
    }
    if (step == 0) EXPECT_EQ(warm->res.warm_rounds, 0) << "nothing kept before the first solve";
    // The same optimum as the cold solve (both exact solutions of one active set when polished).
    for (int k = 0; k < N; ++k)
      for (int a = 0; a < NU; ++a)
        EXPECT_NEAR(warm->res.u[k][a], cold->res.u[k][a], warm->res.warm && cold->res.polished ? 1e-9 : 1e-6) << what;
    for (int a = 0; a < NU; ++a) active_steps += std::fabs(std::fabs(warm->res.u[0][a]) - 0.3) < 1e-9;
    // Next problem: x_0 ← x_1 plus a disturbance (the same dynamics and constraints).
    double x1[NX];
    for (int i = 0; i < NX; ++i) {
      x1[i] = warm->p.b[0][i] + 0.05 * rng.uniform();
      for (int j = 0; j < NX; ++j) x1[i] += warm->p.A[0][i][j] * warm->p.x0[j];
      for (int a = 0; a < NU; ++a) x1[i] += warm->p.B[0][i][a] * warm->res.u[0][a];
    }
    for (int i = 0; i < NX; ++i) warm->p.x0[i] = x1[i];
  }
  std::printf("[ receding horizon%s ] %d of %d solves from the warm start, %d fell back to the interior point, "
              "an input bound active at stage 0 in %d\n", shift ? ", shifted" : "", warm_solves, steps, fallbacks, active_steps);
  EXPECT_GE(warm_solves, steps / 2) << "the warm start rarely gives the solution";
  EXPECT_GT(active_steps, 0) << "no input bound active: the sequence does not test active sets";
}

TEST(RiccatiInteriorPointWarmStart, RecedingHorizonMatchesIpoptAndTheColdSolves) { run_receding_horizon(false); }
TEST(RiccatiInteriorPointWarmStart, ShiftedSetMatchesIpoptAndTheColdSolves) { run_receding_horizon(true); }

// A kept active set from another problem (the inputs at their other bounds, a soft row added):
// the corrections or, failing them, the interior point must still give the optimum; and a failed
// solve forgets the set.
TEST(RiccatiInteriorPointWarmStart, WrongSetStillGivesTheOptimum) {
  constexpr int N = 20, NX = 4, NU = 2, NC = 3, NCN = 0, NG = 0;
  int corrected = 0, fell_back = 0;
  for (unsigned seed : {11u, 12u, 13u, 14u, 15u, 16u}) {
    auto c = make_case<DCase<N, NX, NU, NC, NCN, NG>>();
    Rng rng(seed);
    random_lq(*c, rng, 1.05);
    input_bounds(*c, 0.2);
    for (int k = 0; k < N; ++k) {
      c->p.r[k][0] = 5;  // pushes u_0 to its lower bound at every stage
      c->p.r[k][1] = -5;
    }
    ASSERT_EQ(solve(*c, 1e-9, 100, true), Status::kOptimal) << "seed " << seed;
    ASSERT_TRUE(c->ws.has_warm);
    for (int k = 0; k < N; ++k) {
      c->p.r[k][0] = -5 + (k % 3);  // now towards the other bounds, some stages inside
      c->p.r[k][1] = 5 - 2 * (k % 2);
      c->p.C[k][2][0] = 1;  // and a soft x_0 ≤ 0.4 (x_0 itself may be above it)
      c->p.upper[k][2] = 0.4;
      c->p.penalty[k][2] = 1;
    }
    ASSERT_EQ(solve(*c, 1e-9, 100, true), Status::kOptimal) << "seed " << seed;
    EXPECT_GE(c->res.warm_rounds, 1);
    expect_matches_ipopt(*c, c->res.warm || c->res.polished ? 1e-9 : 1e-6, ("seed " + std::to_string(seed)).c_str());
    corrected += c->res.warm;
    fell_back += !c->res.warm;
  }
  std::printf("[ wrong set ] %d corrected by the warm start, %d solved by the interior point\n", corrected, fell_back);
  // A failed solve (infeasible: lower > upper on a hard row) forgets the kept set.
  auto c = make_case<DCase<N, NX, NU, NC, NCN, NG>>();
  Rng rng(17);
  random_lq(*c, rng, 1.0);
  input_bounds(*c, 0.2);
  ASSERT_EQ(solve(*c, 1e-9, 100, true), Status::kOptimal);
  ASSERT_TRUE(c->ws.has_warm);
  c->p.lower[3][0] = 0.5;
  c->p.upper[3][0] = 0.1;
  EXPECT_EQ(solve(*c, 1e-9, 100, true), Status::kInfeasible);
  EXPECT_FALSE(c->ws.has_warm);
  EXPECT_EQ(c->res.warm_rounds, 0) << "the infeasible rows are found before any warm attempt";
}

}  // namespace
