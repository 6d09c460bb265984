// The bench report's machine unit (issue #12): Eigen's fixed-size 51×51 Cholesky factorisation and
// solve of a dense SPD system (dyn_coupled_hp25's QP size), timed in the same run as the solvers.
// A step time divided by it compares across machines better than the time itself.
#pragma once

namespace mpcbench {

inline constexpr int kCalibrationSize = 51;
inline constexpr int kCalibrationRepeats = 1001;

// Median over `repeats` timings, µs (NaN when repeats < 1).
double eigen_cholesky_solve_median_us(int repeats = kCalibrationRepeats);

}  // namespace mpcbench
