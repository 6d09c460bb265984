// Random MPC-like QPs for the dual active-set tests and benchmark, and conversion between the
// Eigen reference problem (mpcgen::reference::DenseQp) and the fixed-size emitted-solver problem.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <type_traits>

#include "ipopt_qp.h"

namespace qp_testing {

using mpcgen::reference::kNoBound;
using RefQp = mpcgen::reference::DenseQp;

struct RandomQpOptions {
  int n = 10;
  int m = 20;                    // general rows (≤ the fixed-size M used later)
  double target_scale = 3.0;     // unconstrained minimiser ~ (0.05…1)·this far out
  double infinite_bound_fraction = 0.1;
  double fixed_variable_fraction = 0.0;   // lb == ub
  double equality_row_fraction = 0.0;     // lbA == ubA
  double duplicate_row_fraction = 0.0;    // exact copies of an earlier row (incl. bounds)
  double one_sided_fraction = 0.2;
  double condition_floor = 0.05;          // smallest diagonal regularisation in H
  double row_width_scale = 1.0;           // > 1: looser rows ⇒ fewer active constraints
  // Rows replaced by the row before with its first nonzero negated (the two sides of a row with a
  // shared slack), which to_fixed() stores as mirror rows (DenseQp::row_mirror).
  double mirrored_pair_fraction = 0.0;
};

// Looser rows and a closer unconstrained minimiser: solutions on faces, not vertices, reached
// with more drops.
inline RandomQpOptions face_qp_options() {
  RandomQpOptions o;
  o.row_width_scale = 6.0;
  o.target_scale = 1.5;
  return o;
}

// Fixed variables (lb == ub), equality rows, exact duplicate rows, more infinite bounds.
inline RandomQpOptions degenerate_qp_options() {
  RandomQpOptions o;
  o.fixed_variable_fraction = 0.1;
  o.equality_row_fraction = 0.08;
  o.duplicate_row_fraction = 0.15;
  o.infinite_bound_fraction = 0.3;
  return o;
}

// H = GᵀG + diag(r) (strictly convex), box bounds around a feasible x̂, rows of three kinds:
//   difference rows  |x_{k+1} − x_k| ≤ c      (span [k, k+2), rate constraints)
//   prefix rows      a over [0, e)             (condensed state constraints: depend on u_0..u_e)
//   dense rows       a over [0, n)
// all containing x̂ (so the QP is feasible), and f = −H x_target with x_target far outside.
// If feasible_point is given, x̂ is stored there.
inline RefQp random_mpc_qp(std::uint64_t seed, const RandomQpOptions& o,
                           Eigen::VectorXd* feasible_point = nullptr) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const int n = o.n, m = o.m;
  RefQp qp;
  const int k = std::max(2, n / 2);
  Eigen::MatrixXd G(k, n);
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < n; ++j) G(i, j) = gauss(rng);
  qp.H = G.transpose() * G;
  for (int i = 0; i < n; ++i) qp.H(i, i) += o.condition_floor + uni(rng);
  qp.H = 0.5 * (qp.H + qp.H.transpose()).eval();

  Eigen::VectorXd xhat(n), target(n);
  const double u_spread = uni(rng);
  const double spread = o.target_scale * (0.05 + 0.95 * u_spread * u_spread);  // varies the active-set size
  for (int i = 0; i < n; ++i) {
    xhat[i] = uni(rng) - 0.5;
    target[i] = spread * gauss(rng);
  }
  if (feasible_point != nullptr) *feasible_point = xhat;
  qp.f = -qp.H * target;

  qp.lb.resize(n);
  qp.ub.resize(n);
  for (int i = 0; i < n; ++i) {
    qp.lb[i] = -1.0 - 0.5 * uni(rng);
    qp.ub[i] = 1.0 + 0.5 * uni(rng);
    const double r = uni(rng);
    if (r < o.infinite_bound_fraction / 2) qp.lb[i] = -kNoBound;
    else if (r < o.infinite_bound_fraction) qp.ub[i] = kNoBound;
    else if (r < o.infinite_bound_fraction + o.fixed_variable_fraction) qp.lb[i] = qp.ub[i] = xhat[i];
  }

  qp.A = Eigen::MatrixXd::Zero(m, n);
  qp.lbA.resize(m);
  qp.ubA.resize(m);
  for (int r = 0; r < m; ++r) {
    if (r > 0 && uni(rng) < o.duplicate_row_fraction) {
      const int src = static_cast<int>(uni(rng) * r);
      qp.A.row(r) = qp.A.row(src);
      qp.lbA[r] = qp.lbA[src];
      qp.ubA[r] = qp.ubA[src];
      // A copied equality stays one inequality: duplicated equalities violate LICQ and make
      // Ipopt fail (the dual active-set solver itself copes; see the dedicated test).
      if (qp.lbA[r] == qp.ubA[r]) qp.ubA[r] = kNoBound;
      continue;
    }
    const double kind = uni(rng);
    const bool difference_row = kind < 0.4 && n > 1;
    double width;
    if (difference_row) {
      const int c = static_cast<int>(uni(rng) * (n - 1));
      qp.A(r, c) = -1.0;
      qp.A(r, c + 1) = 1.0;
      width = 0.05 + 0.3 * uni(rng);
    } else if (kind < 0.8) {  // prefix row
      const int e = 1 + static_cast<int>(uni(rng) * n);
      for (int j = 0; j < e; ++j) qp.A(r, j) = gauss(rng) * std::pow(0.9, e - 1 - j);
      width = 0.1 + uni(rng);
    } else {  // dense row
      for (int j = 0; j < n; ++j) qp.A(r, j) = gauss(rng);
      width = 0.2 + 2.0 * uni(rng);
    }
    width *= o.row_width_scale;
    const double v = qp.A.row(r).dot(xhat);
    qp.lbA[r] = v - width * uni(rng) - 1e-3;
    qp.ubA[r] = v + width * uni(rng) + 1e-3;
    const double s = uni(rng);
    // Equalities only on rows with random coefficients: two equal difference rows would be a
    // duplicated equality (see above).
    if (s < o.equality_row_fraction && !difference_row) {
      qp.lbA[r] = qp.ubA[r] = v;
    } else if (s < o.equality_row_fraction + o.one_sided_fraction) {
      if (uni(rng) < 0.5) qp.lbA[r] = -kNoBound;
      else qp.ubA[r] = kNoBound;
    }
  }
  if (o.mirrored_pair_fraction > 0.0) {
    // Its own generator, so that the other rows are those of the same seed without pairs; the
    // pair's bounds are the first row's, moved by the change of the value at x̂ (still feasible).
    std::mt19937_64 pair_rng(seed ^ 0x9e3779b97f4a7c15ULL);
    for (int r = 1; r < m; ++r) {
      if (!(uni(pair_rng) < o.mirrored_pair_fraction)) continue;
      int first = 0;
      while (first < n && qp.A(r - 1, first) == 0.0) ++first;
      if (first == n) continue;
      qp.A.row(r) = qp.A.row(r - 1);
      qp.A(r, first) = -qp.A(r - 1, first);
      const double shift = qp.A.row(r).dot(xhat) - qp.A.row(r - 1).dot(xhat);
      qp.lbA[r] = qp.lbA[r - 1] <= -kNoBound ? -kNoBound : qp.lbA[r - 1] + shift;
      qp.ubA[r] = qp.ubA[r - 1] >= kNoBound ? kNoBound : qp.ubA[r - 1] + shift;
      ++r;  // (the next row stays a row of its own)
    }
  }
  return qp;
}

// The QP of seed `seed` with the options of `base` at the size n × m.
inline RefQp random_mpc_qp(std::uint64_t seed, RandomQpOptions base, int n, int m) {
  base.n = n;
  base.m = m;
  return random_mpc_qp(seed, base);
}

// One step of a drifting QP sequence (consecutive MPC problems): f moves by a few percent, the
// feasible point x̂ moves by ~0.01 and the finite row bounds follow it (A δ), so every QP of the
// sequence stays feasible. H, A and the box are unchanged.
template <class Rng>
void drift_step(RefQp& qp, Eigen::VectorXd& xhat, const Eigen::VectorXd& f0, Rng& rng,
                double f_step = 0.02, double x_step = 0.01) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  const int n = static_cast<int>(qp.f.size());
  const int m = static_cast<int>(qp.A.rows());
  Eigen::VectorXd delta(n);
  for (int i = 0; i < n; ++i) {
    qp.f[i] += f_step * gauss(rng) * (1.0 + std::fabs(f0[i]));
    const double moved = std::clamp(xhat[i] + x_step * gauss(rng), -0.9, 0.9);
    delta[i] = moved - xhat[i];
    xhat[i] = moved;
  }
  for (int j = 0; j < m; ++j) {
    const double d = qp.A.row(j).dot(delta);
    if (qp.lbA[j] > -kNoBound) qp.lbA[j] += d;
    if (qp.ubA[j] < kNoBound) qp.ubA[j] += d;
  }
}

// Copy an Eigen QP into a fixed-size emitted-solver QP (Qp = NS::DenseQp<N, M, K> for any Scalar).
// Rows m..M−1 are padding (zero, unbounded). row_begin/row_end are the first/last nonzero + 1;
// a row equal to the row before but for its first coefficient, negated, is stored as that row's
// mirror (DenseQp::row_mirror: no values of its own); the rows are packed with qp_pack_rows
// (which must succeed: K must hold every span).
template <int N, int M, class Qp>
void to_fixed(const RefQp& ref, Qp& qp) {
  using S = std::remove_reference_t<decltype(qp.H[0])>;
  const int m = static_cast<int>(ref.A.rows());
  auto bound = [](double v) {
    if (v >= kNoBound) return static_cast<S>(1e20);
    if (v <= -kNoBound) return static_cast<S>(-1e20);
    return static_cast<S>(v);
  };
  for (int i = 0; i < N; ++i) {
    qp.f[i] = static_cast<S>(ref.f[i]);
    qp.lb[i] = bound(ref.lb[i]);
    qp.ub[i] = bound(ref.ub[i]);
    for (int j = i; j < N; ++j) qp.h(i, j) = static_cast<S>(ref.H(i, j));
  }
  for (int r = 0; r < (M > 0 ? M : 1); ++r) {
    qp.row_begin[r] = 0;
    qp.row_end[r] = 0;
    qp.row_mirror[r] = false;
    qp.lbA[r] = static_cast<S>(-1e20);
    qp.ubA[r] = static_cast<S>(1e20);
    if (r >= m || r >= M) continue;
    int b = N, e = 0;
    for (int j = 0; j < N; ++j) {
      if (ref.A(r, j) != 0.0) {
        b = std::min(b, j);
        e = j + 1;
      }
    }
    qp.row_begin[r] = b < e ? b : 0;
    qp.row_end[r] = b < e ? e : 0;
    qp.lbA[r] = bound(ref.lbA[r]);
    qp.ubA[r] = bound(ref.ubA[r]);
    bool mirror = r > 0 && b < e && !qp.row_mirror[r - 1] && qp.row_begin[r - 1] == b && qp.row_end[r - 1] == e &&
                  ref.A(r, b) == -ref.A(r - 1, b);
    for (int j = b + 1; mirror && j < e; ++j) mirror = ref.A(r, j) == ref.A(r - 1, j);
    qp.row_mirror[r] = mirror;
  }
  if (!qp_pack_rows(qp)) {
    std::fprintf(stderr, "to_fixed: the rows do not fit the QP's row storage\n");
    std::abort();
  }
  for (int r = 0; r < std::min(m, M); ++r) {
    if (qp.row_mirror[r]) continue;  // (row r − 1's values)
    for (int j = qp.row_begin[r]; j < qp.row_end[r]; ++j) qp.coefficient(r, j) = static_cast<S>(ref.A(r, j));
  }
}

}  // namespace qp_testing
