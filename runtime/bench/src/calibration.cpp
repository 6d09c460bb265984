#include "mpcbench/calibration.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "mpcbench/report.h"

namespace mpcbench {

double eigen_cholesky_solve_median_us(int repeats) {
  if (repeats < 1) return std::numeric_limits<double>::quiet_NaN();
  using Matrix = Eigen::Matrix<double, kCalibrationSize, kCalibrationSize>;
  using Vector = Eigen::Matrix<double, kCalibrationSize, 1>;
  std::mt19937 rng(kCalibrationSize);
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  Matrix a;
  for (int r = 0; r < kCalibrationSize; ++r)
    for (int c = 0; c < kCalibrationSize; ++c) a(r, c) = entry(rng);
  static Matrix h;  // SPD, well conditioned
  h = a * a.transpose() + kCalibrationSize * Matrix::Identity();
  Vector b;
  for (int r = 0; r < kCalibrationSize; ++r) b(r) = entry(rng);
  // Read through a volatile pointer: the factorisation cannot be hoisted out of the timing loop.
  Matrix* volatile system = &h;
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(repeats));
  double sink = 0.0;
  for (int k = 0; k < repeats; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const Eigen::LLT<Matrix> llt(*system);
    const Vector x = llt.solve(b);
    const auto t1 = std::chrono::steady_clock::now();
    sink += x(k % kCalibrationSize);
    times.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  if (!std::isfinite(sink)) return std::numeric_limits<double>::quiet_NaN();
  return compute_stats(times).median;
}

}  // namespace mpcbench
