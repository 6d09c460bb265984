// Cyclic Jacobi rotations (Golub & Van Loan, Matrix Computations, 8.5): each rotation zeroes one
// off-diagonal pair, the off-diagonal mass falls quadratically, the diagonal converges to the
// eigenvalues to rounding. Written here rather than taken from Eigen: weights have a few rows,
// and SelfAdjointEigenSolver<MatrixXd> was the costliest template of the generator to compile
// (12 s of 34 for the description reader at -O3, 29 s of 57 under the fuzzers' sanitizers).
#include "description/smallest_eigenvalue.h"

#include <algorithm>
#include <cmath>

namespace mpcgen {

double smallest_eigenvalue(std::vector<double> a, int n) {
  auto at = [&a, n](int r, int c) -> double& { return a[static_cast<std::size_t>(r * n + c)]; };
  for (int r = 0; r < n; ++r) {
    for (int c = r + 1; c < n; ++c) at(r, c) = at(c, r) = 0.5 * (at(r, c) + at(c, r));
  }
  double total = 0;
  for (double v : a) total += v * v;
  for (int sweep = 0; sweep < 64; ++sweep) {
    double off = 0;
    for (int p = 0; p < n; ++p) {
      for (int q = p + 1; q < n; ++q) off += at(p, q) * at(p, q);
    }
    if (off <= 1e-32 * total) break;
    for (int p = 0; p < n; ++p) {
      for (int q = p + 1; q < n; ++q) {
        if (at(p, q) == 0) continue;
        // A <- Jᵀ A J with J the rotation in the (p, q) plane for which (Jᵀ A J)_pq = 0.
        const double theta = (at(q, q) - at(p, p)) / (2 * at(p, q));
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < n; ++k) {
          const double kp = at(k, p), kq = at(k, q);
          at(k, p) = c * kp - s * kq;
          at(k, q) = s * kp + c * kq;
        }
        for (int k = 0; k < n; ++k) {
          const double pk = at(p, k), qk = at(q, k);
          at(p, k) = c * pk - s * qk;
          at(q, k) = s * pk + c * qk;
        }
      }
    }
  }
  double smallest = at(0, 0);
  for (int i = 1; i < n; ++i) smallest = std::min(smallest, at(i, i));
  return smallest;
}

}  // namespace mpcgen
