// The description reader's eigenvalue check (generator/description/smallest_eigenvalue.cpp) on
// matrices whose spectrum is known by construction.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "description/smallest_eigenvalue.h"

namespace {

// H diag(lambda) H with the Householder reflection H = I - 2 v v' / v'v: eigenvalues lambda.
std::vector<double> with_spectrum(const std::vector<double>& lambda, const std::vector<double>& v) {
  const int n = static_cast<int>(lambda.size());
  double vv = 0;
  for (double x : v) vv += x * x;
  std::vector<double> h(static_cast<std::size_t>(n * n)), a(static_cast<std::size_t>(n * n), 0.0);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) h[static_cast<std::size_t>(r * n + c)] = (r == c ? 1.0 : 0.0) - 2 * v[static_cast<std::size_t>(r)] * v[static_cast<std::size_t>(c)] / vv;
  }
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      for (int k = 0; k < n; ++k) {
        a[static_cast<std::size_t>(r * n + c)] += h[static_cast<std::size_t>(r * n + k)] * lambda[static_cast<std::size_t>(k)] * h[static_cast<std::size_t>(k * n + c)];
      }
    }
  }
  return a;
}

TEST(SmallestEigenvalue, TwoByTwo) {
  EXPECT_NEAR(mpcgen::smallest_eigenvalue({2, 1, 1, 2}, 2), 1.0, 1e-15);
  EXPECT_NEAR(mpcgen::smallest_eigenvalue({1, 2, 2, 1}, 2), -1.0, 1e-15);
}

TEST(SmallestEigenvalue, DiagonalAndZero) {
  EXPECT_EQ(mpcgen::smallest_eigenvalue({7}, 1), 7.0);
  EXPECT_EQ(mpcgen::smallest_eigenvalue({3, 0, 0, 0, -4, 0, 0, 0, 5}, 3), -4.0);
  EXPECT_EQ(mpcgen::smallest_eigenvalue(std::vector<double>(16, 0.0), 4), 0.0);
}

TEST(SmallestEigenvalue, ReflectedSpectra) {
  EXPECT_NEAR(mpcgen::smallest_eigenvalue(with_spectrum({3, -1, 2}, {1, 2, 3}), 3), -1.0, 1e-13);
  EXPECT_NEAR(mpcgen::smallest_eigenvalue(with_spectrum({10, 1e-3, 4, 4, 7, 2}, {1, -1, 2, 0.5, 3, -2}), 6), 1e-3, 1e-13);
  // Semidefinite: a zero eigenvalue among large ones stays zero to rounding of the largest.
  EXPECT_NEAR(mpcgen::smallest_eigenvalue(with_spectrum({1e4, 0, 5e3, 1}, {2, 1, -1, 3}), 4), 0.0, 1e-11);
}

}  // namespace
