// mpcbench --stress (docs/stress.md): random QPs of a generated solver's size and row layout
// whose answer is known by construction, and the verdict on what the solver returned.
//
// Every feasible instance is built from its solution: a point x* and an active set with
// multipliers u* >= 0 are drawn first, the active sides get b_k = n_k'x*, the others a positive
// slack, and f = -H x* + sum u*_k n_k, all in long double. (x*, u*) is then an exact KKT point,
// and because H is positive definite x* is the unique minimiser. An infeasible instance carries a
// Farkas certificate u >= 0 with sum u_k n_k = 0 and sum u_k b_k > 0, checked in long double on
// the rounded data. Badly scaled instances are a well-conditioned or degenerate one in the
// variables x = D x~, objective times sigma and rows times r_k; the verdict maps x~ back.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mpcbench/qp_file.h"

namespace mpcbench {

struct RowSpan {
  int begin, end;  // row r of A is zero outside columns [begin, end)
  // The row is the row before with its first coefficient negated (the solver stores it as a
  // mirror, DenseQp::row_mirror, with no values of its own): the instances keep that.
  bool mirror = false;
};

enum class StressCategory : int {
  kWellConditioned = 0,  // H of condition <= ~1e3, independent active normals, multipliers 0.1 .. 10
  kDegenerate,           // weakly active sides (u* = 0), equality rows, fixed variables, exact duplicate rows (ties)
  kBadlyScaled,          // a well-conditioned or degenerate instance scaled by 1e-15 .. 1e15
  kInfeasible,           // a row beyond what the box allows, or two parallel rows with disjoint ranges
  kRankDeficient,        // rows that are combinations of other active rows and bounds; more active sides than n
};
constexpr int kNumStressCategories = 5;
const char* category_name(StressCategory c);

enum class StressOutcome : int {
  kAgrees = 0,         // optimal within tolerance of x*, or infeasible for an infeasible instance
  kWrongOptimal,       // "optimal" for an infeasible instance, or a point that is not optimal
  kWrongInfeasible,    // "infeasible" for a feasible instance
  kMaxIterations,      // the iteration cap (counted, not wrong: the status says so)
  kNumericalFailure,   // numerical_failure (counted, not wrong: the status says so)
  kOtherStatus,        // any other status
};
constexpr int kNumStressOutcomes = 6;
const char* outcome_name(StressOutcome o);

struct StressInstance {
  StressCategory category{};
  QpData qp;             // what the solver gets (the scaled data, rounded to double)
  bool feasible = true;
  // Feasible: the unscaled problem in long double, its minimiser and optimal value, and the scaling
  // x = D x~ that maps the solver's variables back.
  std::vector<long double> H, f, A, lbA, ubA, lb, ub, x_star, column_scale;
  long double objective_star = 0;
  long double objective_size = 0;  // |x*|'|H||x*|/2 + |f|'|x*|: what the objective is measured against
  // Infeasible: the Farkas multipliers on the solver's data (per row and bound: lower, upper side).
  std::vector<long double> farkas_rows_lower, farkas_rows_upper, farkas_lower, farkas_upper;
};

// One instance; deterministic in (seed, category, n, spans, precision). m = spans.size(). For a
// float solver the infeasibility gaps are at least 1e-2 (relative) and the rows and columns are
// scaled by at most 1e2 and 1e1: what single precision can decide (see docs/stress.md).
StressInstance make_stress_instance(StressCategory category, int n, const std::vector<RowSpan>& spans,
                                    std::uint64_t seed, bool single_precision = false);

// The certificate of the instance itself (a self-check of the construction): for a feasible
// instance the KKT conditions of (x*, y*) on the unscaled long double data, for an infeasible one
// the Farkas conditions on the rounded data the solver gets. Empty when it holds, else what failed.
std::string check_certificate(const StressInstance& instance);

struct StressTolerances {
  double feasibility = 1e-6;  // violation / (1 + |b|) in the unscaled problem
  double objective = 1e-6;    // |J(x) - J*| / (1 + |J*| + objective_size)
};
// Tolerances for a solver of the given precision (float: 1e-3).
StressTolerances stress_tolerances(bool single_precision);

// The verdict on `status` ("optimal", "infeasible", ...) and the solver's x (in the solver's variables).
struct StressVerdict {
  StressOutcome outcome{};
  double violation = 0;        // largest relative violation (feasible instances, optimal claims)
  double objective_error = 0;  // relative objective error
};
StressVerdict judge(const StressInstance& instance, const std::string& status, const std::vector<double>& x,
                    const StressTolerances& tolerances);

}  // namespace mpcbench
