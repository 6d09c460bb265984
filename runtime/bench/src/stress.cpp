// Random QPs with known answers for mpcbench --stress (mpcbench/stress.h, docs/stress.md).
#include "mpcbench/stress.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace mpcbench {

namespace {

using Real = long double;
constexpr Real kInfinity = 1e20L;  // the solvers' "no bound"

bool finite_side(Real b) { return b > -kInfinity && b < kInfinity; }

// The unscaled problem being built, with the multipliers that make (x*, y) a KKT point
// (OSQP convention: H x + f + A'y_rows + y_bounds = 0, y > 0 on an active upper side).
struct Builder {
  int n = 0, m = 0;
  std::vector<RowSpan> spans;
  std::vector<Real> H, A, lbA, ubA, lb, ub, x, y_rows, y_bounds;
  std::vector<char> row_fixed;  // the row's coefficients are final (a duplicate or a combination)
  std::mt19937_64 rng;
  // The smallest infeasibility gap (relative, as a power of ten) and the largest row and column
  // scalings: a float solver's 24-bit mantissa cannot tell a gap of 1e-5 from rounding, nor
  // resolve rows scaled 1e16 apart, so its instances stay within what float can decide.
  Real smallest_gap = -5, row_scaling = 8, column_scaling = 3;

  Real uniform(Real lo, Real hi) { return lo + (hi - lo) * std::uniform_real_distribution<double>(0.0, 1.0)(rng); }
  Real gauss() { return std::normal_distribution<double>(0.0, 1.0)(rng); }
  bool chance(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p; }
  int pick(int count) { return static_cast<int>(std::uniform_int_distribution<int>(0, count - 1)(rng)); }
  Real power_of_ten(Real lo, Real hi) { return std::pow(10.0L, uniform(lo, hi)); }

  Real& a(int r, int j) { return A[static_cast<std::size_t>(r) * n + j]; }
  Real& h(int i, int j) { return H[static_cast<std::size_t>(i) * n + j]; }
  Real row_value(int r, const std::vector<Real>& v) {
    Real s = 0;
    for (int j = spans[r].begin; j < spans[r].end; ++j) s += a(r, j) * v[j];
    return s;
  }
  // Row r's coefficients are tied to another row's: it mirrors the row before, or the next row
  // mirrors it. Such rows keep the coefficients init_problem() gives them.
  bool mirror_linked(int r) const { return spans[r].mirror || (r + 1 < m && spans[r + 1].mirror); }
  // Row r's span holds the nonzeros of row s.
  bool nested(int s, int r) const {
    return s != r && spans[s].begin >= spans[r].begin && spans[s].end <= spans[r].end && spans[s].end > spans[s].begin;
  }
};

void init_problem(Builder& b) {
  const int n = b.n;
  b.H.assign(static_cast<std::size_t>(n) * n, 0);
  const int k = std::max(1, n / 2 + b.pick(n / 2 + 1));
  std::vector<Real> G(static_cast<std::size_t>(k) * n);
  for (auto& g : G) g = b.gauss();
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) {
      Real s = 0;
      for (int t = 0; t < k; ++t) s += G[static_cast<std::size_t>(t) * n + i] * G[static_cast<std::size_t>(t) * n + j];
      b.h(i, j) = b.h(j, i) = s / k;
    }
  for (int i = 0; i < n; ++i) b.h(i, i) += b.uniform(0.05L, 1.0L);
  b.A.assign(static_cast<std::size_t>(b.m) * n, 0);
  for (int r = 0; r < b.m; ++r)
    for (int j = b.spans[r].begin; j < b.spans[r].end; ++j) {
      Real v = b.gauss();
      if (std::fabs(v) < 1e-2L) v = 0.5L;
      b.a(r, j) = v;
    }
  for (int r = 1; r < b.m; ++r) {  // (the random values drawn for a mirror row are replaced)
    if (!b.spans[r].mirror) continue;
    for (int j = b.spans[r].begin; j < b.spans[r].end; ++j) b.a(r, j) = b.a(r - 1, j);
    if (b.spans[r].end > b.spans[r].begin) b.a(r, b.spans[r].begin) = -b.a(r, b.spans[r].begin);
  }
  b.x.resize(n);
  for (auto& v : b.x) v = b.gauss();
  b.lbA.assign(b.m, -kInfinity);
  b.ubA.assign(b.m, kInfinity);
  b.lb.assign(n, -kInfinity);
  b.ub.assign(n, kInfinity);
  b.y_rows.assign(b.m, 0);
  b.y_bounds.assign(n, 0);
  b.row_fixed.assign(b.m, 0);
}

// Gram–Schmidt basis of the active normals, to keep the well-conditioned active sets independent.
struct Basis {
  int n;
  std::vector<std::vector<Real>> q;
  bool add_if_independent(std::vector<Real> v) {
    Real norm0 = 0;
    for (Real c : v) norm0 += c * c;
    norm0 = std::sqrt(norm0);
    if (!(norm0 > 0) || static_cast<int>(q.size()) >= n) return false;
    for (int pass = 0; pass < 2; ++pass)
      for (const auto& e : q) {
        Real d = 0;
        for (int i = 0; i < n; ++i) d += e[i] * v[i];
        for (int i = 0; i < n; ++i) v[i] -= d * e[i];
      }
    Real norm = 0;
    for (Real c : v) norm += c * c;
    norm = std::sqrt(norm);
    if (norm < 0.1L * norm0) return false;
    for (Real& c : v) c /= norm;
    q.push_back(std::move(v));
    return true;
  }
};

struct Options {
  double weak_fraction = 0;       // active sides with multiplier 0
  double equality_fraction = 0;   // active rows / bounds with both sides equal
  double special_rows = 0;        // rows made duplicates (degenerate) or combinations (rank-deficient)
  bool combinations = false;      // special rows are combinations, not duplicates
  bool huge_multiplier = false;   // one active side with a multiplier of 1e6 .. 1e12
};

// Sides: 0 lower, 1 upper. Active side of row r at x*, with multiplier u >= 0.
void activate_row(Builder& b, int r, int side, Real u, bool equality) {
  const Real v = b.row_value(r, b.x);
  const Real width = b.chance(0.3) ? kInfinity : b.uniform(0.1L, 2.0L) * (1 + std::fabs(v));
  if (side == 0) {
    b.lbA[r] = v;
    b.ubA[r] = equality ? v : (width >= kInfinity ? kInfinity : v + width);
    b.y_rows[r] = -u;
  } else {
    b.ubA[r] = v;
    b.lbA[r] = equality ? v : (width >= kInfinity ? -kInfinity : v - width);
    b.y_rows[r] = u;
  }
}
void activate_bound(Builder& b, int i, int side, Real u, bool equality) {
  const Real v = b.x[i];
  const Real width = b.chance(0.3) ? kInfinity : b.uniform(0.1L, 2.0L);
  if (side == 0) {
    b.lb[i] = v;
    b.ub[i] = equality ? v : (width >= kInfinity ? kInfinity : v + width);
    b.y_bounds[i] = -u;
  } else {
    b.ub[i] = v;
    b.lb[i] = equality ? v : (width >= kInfinity ? -kInfinity : v - width);
    b.y_bounds[i] = u;
  }
}
void inactive_row(Builder& b, int r) {
  const Real v = b.row_value(r, b.x);
  const Real scale = 1 + std::fabs(v);
  b.lbA[r] = b.chance(0.25) ? -kInfinity : v - b.power_of_ten(-2, 0.5L) * scale;
  b.ubA[r] = b.chance(0.25) ? kInfinity : v + b.power_of_ten(-2, 0.5L) * scale;
}
void inactive_bound(Builder& b, int i) {
  b.lb[i] = b.chance(0.3) ? -kInfinity : b.x[i] - b.power_of_ten(-2, 0.5L);
  b.ub[i] = b.chance(0.3) ? kInfinity : b.x[i] + b.power_of_ten(-2, 0.5L);
}

Real multiplier(Builder& b, const Options& o) { return b.chance(o.weak_fraction) ? 0 : b.power_of_ten(-1, 1); }

// A feasible instance with minimiser b.x (see stress.h).
void build_feasible(Builder& b, const Options& o) {
  init_problem(b);
  const int n = b.n, m = b.m;
  // Special rows are filled in after the active set, from rows and bounds already decided.
  std::vector<char> special(m, 0);
  for (int r = 0; r < m; ++r) special[r] = b.chance(o.special_rows) && !b.mirror_linked(r);

  std::vector<char> row_active(m, 0), bound_active(n, 0);
  // Candidate sides in random order; the active set has a random size up to n.
  std::vector<int> candidates;
  for (int r = 0; r < m; ++r)
    if (!special[r]) candidates.push_back(r);
  for (int i = 0; i < n; ++i) candidates.push_back(m + i);
  std::shuffle(candidates.begin(), candidates.end(), b.rng);
  const int target = o.combinations ? n - b.pick(std::max(1, n / 4)) : b.pick(n + 1);
  Basis basis{n, {}};
  int active = 0;
  for (int c : candidates) {
    if (active >= target) break;
    std::vector<Real> normal(n, 0);
    if (c < m)
      for (int j = b.spans[c].begin; j < b.spans[c].end; ++j) normal[j] = b.a(c, j);
    else
      normal[c - m] = 1;
    if (!basis.add_if_independent(normal)) continue;
    const int side = b.pick(2);
    const bool equality = b.chance(o.equality_fraction);
    if (c < m) {
      activate_row(b, c, side, multiplier(b, o), equality);
      row_active[c] = 1;
    } else {
      activate_bound(b, c - m, side, multiplier(b, o), equality);
      bound_active[c - m] = 1;
    }
    ++active;
  }
  for (int r = 0; r < m; ++r)
    if (!special[r] && !row_active[r]) inactive_row(b, r);
  for (int i = 0; i < n; ++i)
    if (!bound_active[i]) inactive_bound(b, i);

  for (int r = 0; r < m; ++r) {
    if (!special[r]) continue;
    // Earlier ordinary rows whose nonzeros lie inside this row's span.
    std::vector<int> inside;
    for (int s = 0; s < m; ++s)
      if (!special[s] && b.nested(s, r) && (!o.combinations || row_active[s])) inside.push_back(s);
    if (!o.combinations) {
      if (inside.empty()) {
        inactive_row(b, r);
        continue;
      }
      // An exact copy, bounds included: the same violation as its original at every point (a tie).
      const int s = inside[b.pick(static_cast<int>(inside.size()))];
      for (int j = b.spans[r].begin; j < b.spans[r].end; ++j) b.a(r, j) = 0;
      for (int j = b.spans[s].begin; j < b.spans[s].end; ++j) b.a(r, j) = b.a(s, j);
      b.lbA[r] = b.lbA[s];
      b.ubA[r] = b.ubA[s];
      b.y_rows[r] = 0;
      if (row_active[s]) {  // the same side active, with a multiplier of its own
        const Real value = b.row_value(s, b.x), u = multiplier(b, o);
        const bool lower = b.lbA[s] == value, upper = b.ubA[s] == value;
        b.y_rows[r] = lower && upper ? (b.chance(0.5) ? u : -u) : (upper ? u : -u);
      }
      b.row_fixed[r] = 1;
      continue;
    }
    // A combination of active rows inside the span and active bounds on its columns: its normal
    // lies in the span of the active normals, and it is active too.
    std::vector<int> parts;  // rows s, or m + i for a bound
    for (int s : inside) parts.push_back(s);
    for (int i = b.spans[r].begin; i < b.spans[r].end; ++i)
      if (bound_active[i]) parts.push_back(m + i);
    if (parts.size() < 2) {
      inactive_row(b, r);
      continue;
    }
    std::shuffle(parts.begin(), parts.end(), b.rng);
    const int count = std::min<int>(static_cast<int>(parts.size()), 2 + b.pick(2));
    for (int j = b.spans[r].begin; j < b.spans[r].end; ++j) b.a(r, j) = 0;
    for (int t = 0; t < count; ++t) {
      const Real c = (b.chance(0.5) ? 1 : -1) * b.uniform(0.2L, 2.0L);
      const int p = parts[t];
      if (p < m)
        for (int j = b.spans[p].begin; j < b.spans[p].end; ++j) b.a(r, j) += c * b.a(p, j);
      else
        b.a(r, p - m) += c;
    }
    b.row_fixed[r] = 1;
    activate_row(b, r, b.pick(2), multiplier(b, o), b.chance(o.equality_fraction));
  }

  if (o.huge_multiplier) {
    std::vector<int> actives;
    for (int r = 0; r < m; ++r)
      if (b.y_rows[r] != 0) actives.push_back(r);
    for (int i = 0; i < n; ++i)
      if (b.y_bounds[i] != 0) actives.push_back(m + i);
    if (!actives.empty()) {
      const int c = actives[b.pick(static_cast<int>(actives.size()))];
      Real& y = c < m ? b.y_rows[c] : b.y_bounds[c - m];
      y *= b.power_of_ten(6, 12);
    }
  }
}

// f = -(H x* + A'y_rows + y_bounds), the gradient that makes (x*, y) a KKT point.
std::vector<Real> gradient(Builder& b) {
  std::vector<Real> f(b.n, 0);
  for (int i = 0; i < b.n; ++i) {
    Real s = b.y_bounds[i];
    for (int j = 0; j < b.n; ++j) s += b.h(i, j) * b.x[j];
    f[i] = -s;
  }
  for (int r = 0; r < b.m; ++r)
    if (b.y_rows[r] != 0)
      for (int j = b.spans[r].begin; j < b.spans[r].end; ++j) f[j] -= b.a(r, j) * b.y_rows[r];
  return f;
}

// The scaled problem, rounded to double: x = D x~, objective times sigma, row r times r_r.
QpData round_scaled(const Builder& b, const std::vector<Real>& f, Real sigma, const std::vector<Real>& d,
                    const std::vector<Real>& row_scale) {
  QpData q;
  q.n = b.n;
  q.m = b.m;
  const int n = b.n;
  q.H.resize(static_cast<std::size_t>(n) * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      q.H[static_cast<std::size_t>(i) * n + j] =
          static_cast<double>(sigma * d[i] * b.H[static_cast<std::size_t>(i) * n + j] * d[j]);
  q.f.resize(n);
  for (int i = 0; i < n; ++i) q.f[i] = static_cast<double>(sigma * d[i] * f[i]);
  q.A.assign(static_cast<std::size_t>(b.m) * n, 0.0);
  q.lbA.resize(b.m);
  q.ubA.resize(b.m);
  auto side = [](Real v, Real scale) {
    if (!finite_side(v)) return v < 0 ? -1e20 : 1e20;
    return static_cast<double>(v * scale);
  };
  for (int r = 0; r < b.m; ++r) {
    for (int j = b.spans[r].begin; j < b.spans[r].end; ++j)
      q.A[static_cast<std::size_t>(r) * n + j] = static_cast<double>(row_scale[r] * b.A[static_cast<std::size_t>(r) * n + j] * d[j]);
    q.lbA[r] = side(b.lbA[r], row_scale[r]);
    q.ubA[r] = side(b.ubA[r], row_scale[r]);
  }
  q.lb.resize(n);
  q.ub.resize(n);
  for (int i = 0; i < n; ++i) {
    q.lb[i] = side(b.lb[i], 1 / d[i]);
    q.ub[i] = side(b.ub[i], 1 / d[i]);
  }
  return q;
}

std::uint64_t mix(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  std::uint64_t h = seed ^ (a * 0x9E3779B97F4A7C15ULL) ^ (b * 0xC2B2AE3D27D4EB4FULL);
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ULL;
  h ^= h >> 29;
  return h;
}

// An infeasible instance: a feasible one with one contradiction and its Farkas multipliers.
void build_infeasible(Builder& b, StressInstance& inst) {
  build_feasible(b, Options{});
  const int n = b.n, m = b.m;
  inst.farkas_rows_lower.assign(m, 0);
  inst.farkas_rows_upper.assign(m, 0);
  inst.farkas_lower.assign(n, 0);
  inst.farkas_upper.assign(n, 0);
  std::vector<std::pair<int, int>> pairs;  // (r, s): s's span contains r's nonzeros (s is rewritten)
  for (int r = 0; r < m; ++r)
    for (int s = 0; s < m; ++s)
      if (b.nested(r, s) && !b.mirror_linked(s)) pairs.push_back({r, s});
  const int kind = m == 0 ? 0 : (pairs.empty() || b.chance(0.5) ? 1 : 2);
  if (kind == 0) {  // lb_i > ub_i
    const int i = b.pick(n);
    b.ub[i] = b.x[i];
    b.lb[i] = b.x[i] + b.power_of_ten(b.smallest_gap, 0) * (1 + std::fabs(b.x[i]));
    inst.farkas_lower[i] = inst.farkas_upper[i] = 1;
    return;
  }
  if (kind == 1) {  // row r above the largest a'x the box allows
    const int r = b.pick(m);
    Real top = 0;
    for (int j = b.spans[r].begin; j < b.spans[r].end; ++j) {
      if (!finite_side(b.lb[j])) b.lb[j] = b.x[j] - b.uniform(0.1L, 2.0L);
      if (!finite_side(b.ub[j])) b.ub[j] = b.x[j] + b.uniform(0.1L, 2.0L);
      const Real c = b.a(r, j);
      top += c > 0 ? c * b.ub[j] : c * b.lb[j];
      if (c > 0) inst.farkas_upper[j] = c;
      if (c < 0) inst.farkas_lower[j] = -c;
    }
    b.lbA[r] = top + b.power_of_ten(b.smallest_gap, 0) * (1 + std::fabs(top));
    b.ubA[r] = b.chance(0.5) ? kInfinity : b.lbA[r] + b.uniform(0.1L, 2.0L);
    inst.farkas_rows_lower[r] = 1;
    return;
  }
  // Row s = alpha * row r with a range disjoint from row r's.
  const auto [r, s] = pairs[b.pick(static_cast<int>(pairs.size()))];
  const Real alpha = (b.chance(0.5) ? 1 : -1) * b.power_of_ten(-1, 1);
  for (int j = b.spans[s].begin; j < b.spans[s].end; ++j) b.a(s, j) = 0;
  for (int j = b.spans[r].begin; j < b.spans[r].end; ++j) b.a(s, j) = alpha * b.a(r, j);
  const Real top = b.row_value(r, b.x) + b.uniform(0, 1);
  b.ubA[r] = top;
  if (b.lbA[r] > top) b.lbA[r] = -kInfinity;
  const Real beyond = top + b.power_of_ten(b.smallest_gap, 0) * (1 + std::fabs(top));  // a'x >= beyond from row s
  if (alpha > 0) {
    b.lbA[s] = alpha * beyond;
    b.ubA[s] = b.chance(0.5) ? kInfinity : b.lbA[s] + b.uniform(0.1L, 2.0L);
    inst.farkas_rows_lower[s] = 1;
  } else {
    b.ubA[s] = alpha * beyond;
    b.lbA[s] = b.chance(0.5) ? -kInfinity : b.ubA[s] - b.uniform(0.1L, 2.0L);
    inst.farkas_rows_upper[s] = 1;
  }
  inst.farkas_rows_upper[r] = std::fabs(alpha);
}

}  // namespace

const char* category_name(StressCategory c) {
  switch (c) {
    case StressCategory::kWellConditioned: return "well-conditioned";
    case StressCategory::kDegenerate: return "degenerate";
    case StressCategory::kBadlyScaled: return "badly scaled";
    case StressCategory::kInfeasible: return "infeasible";
    case StressCategory::kRankDeficient: return "rank-deficient";
  }
  return "?";
}

const char* outcome_name(StressOutcome o) {
  switch (o) {
    case StressOutcome::kAgrees: return "agrees";
    case StressOutcome::kWrongOptimal: return "wrong optimal";
    case StressOutcome::kWrongInfeasible: return "wrong infeasible";
    case StressOutcome::kMaxIterations: return "max iterations";
    case StressOutcome::kNumericalFailure: return "numerical failure";
    case StressOutcome::kOtherStatus: return "other status";
  }
  return "?";
}

StressTolerances stress_tolerances(bool single_precision) {
  StressTolerances t;
  if (single_precision) t.feasibility = t.objective = 1e-3;
  return t;
}

StressInstance make_stress_instance(StressCategory category, int n, const std::vector<RowSpan>& spans,
                                    std::uint64_t seed, bool single_precision) {
  Builder b;
  if (single_precision) {
    b.smallest_gap = -2;
    b.row_scaling = 2;
    b.column_scaling = 1;
  }
  b.n = n;
  b.m = static_cast<int>(spans.size());
  b.spans = spans;
  b.rng.seed(mix(seed, static_cast<std::uint64_t>(category) + 1, static_cast<std::uint64_t>(n) * 1000 + spans.size()));
  StressInstance inst;
  inst.category = category;
  Options o;
  switch (category) {
    case StressCategory::kWellConditioned: break;
    case StressCategory::kDegenerate:
      o.weak_fraction = 0.3;
      o.equality_fraction = 0.2;
      o.special_rows = 0.2;
      break;
    case StressCategory::kBadlyScaled:
      if (b.chance(0.5)) {
        o.weak_fraction = 0.3;
        o.equality_fraction = 0.2;
        o.special_rows = 0.2;
      }
      o.huge_multiplier = b.chance(1.0 / 3.0);
      break;
    case StressCategory::kRankDeficient:
      o.weak_fraction = 0.2;
      o.special_rows = 0.4;
      o.combinations = true;
      break;
    case StressCategory::kInfeasible: break;
  }
  if (category == StressCategory::kInfeasible) {
    inst.feasible = false;
    build_infeasible(b, inst);
  } else {
    build_feasible(b, o);
  }
  const std::vector<Real> f = gradient(b);
  // Scaling: badly scaled instances always, infeasible ones half of the time (rows and columns only).
  Real sigma = 1;
  std::vector<Real> d(n, 1), row_scale(b.m, 1);
  const bool scaled = category == StressCategory::kBadlyScaled || (category == StressCategory::kInfeasible && b.chance(0.5));
  if (scaled) {
    sigma = b.power_of_ten(-15, 15);
    for (auto& v : d) v = b.power_of_ten(-b.column_scaling, b.column_scaling);
    for (auto& v : row_scale) v = b.power_of_ten(-b.row_scaling, b.row_scaling);
    for (int r = 1; r < b.m; ++r)
      if (b.spans[r].mirror) row_scale[r] = row_scale[r - 1];  // (a mirror keeps its row's coefficients)
  }
  inst.qp = round_scaled(b, f, sigma, d, row_scale);
  if (!inst.feasible) {
    // The certificate on the scaled rows: a row's multiplier divides by its scale, a bound's by d_i
    // (the bound on x~_i is the bound on x_i divided by d_i; its normal in x-space is e_i / d_i).
    for (int r = 0; r < b.m; ++r) {
      inst.farkas_rows_lower[r] /= row_scale[r];
      inst.farkas_rows_upper[r] /= row_scale[r];
    }
    for (int i = 0; i < n; ++i) {
      inst.farkas_lower[i] *= d[i];
      inst.farkas_upper[i] *= d[i];
    }
    return inst;
  }
  inst.H = b.H;
  inst.f = f;
  inst.A = b.A;
  inst.lbA = b.lbA;
  inst.ubA = b.ubA;
  inst.lb = b.lb;
  inst.ub = b.ub;
  inst.x_star = b.x;
  inst.column_scale = d;
  Real quadratic = 0, linear = 0, size = 0;
  for (int i = 0; i < n; ++i) {
    Real hx = 0, habs = 0;
    for (int j = 0; j < n; ++j) {
      hx += b.h(i, j) * b.x[j];
      habs += std::fabs(b.h(i, j) * b.x[j]);
    }
    quadratic += b.x[i] * hx;
    linear += f[i] * b.x[i];
    size += 0.5L * std::fabs(b.x[i]) * habs + std::fabs(f[i] * b.x[i]);
  }
  inst.objective_star = 0.5L * quadratic + linear;
  inst.objective_size = size;
  // Stationarity needs the multipliers; keep them for check_certificate in the spare vectors.
  inst.farkas_rows_lower = b.y_rows;
  inst.farkas_lower = b.y_bounds;
  return inst;
}

std::string check_certificate(const StressInstance& inst) {
  std::ostringstream why;
  const QpData& q = inst.qp;
  const int n = q.n, m = q.m;
  if (!inst.feasible) {
    // sum u_k n_k = 0 and sum u_k b_k > 0, on the rounded (scaled) data.
    std::vector<Real> combination(n, 0), size(n, 0);
    Real value = 0, value_size = 0;
    auto add = [&](Real u, int column_or_row, bool row, int sign, double bound) {
      if (u == 0) return;
      if (row) {
        for (int j = 0; j < n; ++j) {
          const Real c = sign * u * static_cast<Real>(q.a(column_or_row, j));
          combination[j] += c;
          size[j] += std::fabs(c);
        }
      } else {
        combination[column_or_row] += sign * u;
        size[column_or_row] += u;
      }
      value += sign * u * static_cast<Real>(bound);
      value_size += std::fabs(u * static_cast<Real>(bound));
    };
    for (int r = 0; r < m; ++r) {
      add(inst.farkas_rows_lower[r], r, true, 1, q.lbA[r]);
      add(inst.farkas_rows_upper[r], r, true, -1, q.ubA[r]);
    }
    for (int i = 0; i < n; ++i) {
      add(inst.farkas_lower[i], i, false, 1, q.lb[i]);
      add(inst.farkas_upper[i], i, false, -1, q.ub[i]);
    }
    Real worst = 0, total = 0;
    for (int j = 0; j < n; ++j) {
      worst = std::max(worst, std::fabs(combination[j]));
      total += size[j];
    }
    if (worst > 1e-12L * (total + value_size)) why << "sum u n = " << static_cast<double>(worst) << " is not 0; ";
    if (!(value > 1e-9L * value_size)) why << "sum u b = " << static_cast<double>(value) << " is not positive; ";
    return why.str();
  }
  // Stationarity, feasibility and complementarity of (x*, y) in the unscaled problem.
  const std::vector<Real>& y_rows = inst.farkas_rows_lower;
  const std::vector<Real>& y_bounds = inst.farkas_lower;
  Real worst = 0, magnitude = 0;
  for (int i = 0; i < n; ++i) {
    Real s = inst.f[i] + y_bounds[i], size = std::fabs(inst.f[i]) + std::fabs(y_bounds[i]);
    for (int j = 0; j < n; ++j) {
      s += inst.H[static_cast<std::size_t>(i) * n + j] * inst.x_star[j];
      size += std::fabs(inst.H[static_cast<std::size_t>(i) * n + j] * inst.x_star[j]);
    }
    for (int r = 0; r < m; ++r) {
      s += inst.A[static_cast<std::size_t>(r) * n + i] * y_rows[r];
      size += std::fabs(inst.A[static_cast<std::size_t>(r) * n + i] * y_rows[r]);
    }
    worst = std::max(worst, std::fabs(s));
    magnitude = std::max(magnitude, size);
  }
  if (worst > 1e-14L * magnitude) why << "stationarity " << static_cast<double>(worst) << "; ";
  auto side_check = [&](Real v, Real lo, Real hi, Real y, const char* what, int k) {
    const Real tol = 1e-14L * (1 + std::fabs(v));
    if ((finite_side(lo) && v < lo - tol) || (finite_side(hi) && v > hi + tol)) why << what << " " << k << " violated; ";
    if ((y < 0 && !(finite_side(lo) && std::fabs(v - lo) <= tol)) || (y > 0 && !(finite_side(hi) && std::fabs(v - hi) <= tol)))
      why << what << " " << k << " has a multiplier but is not active; ";
  };
  for (int r = 0; r < m; ++r) {
    Real v = 0;
    for (int j = 0; j < n; ++j) v += inst.A[static_cast<std::size_t>(r) * n + j] * inst.x_star[j];
    side_check(v, inst.lbA[r], inst.ubA[r], y_rows[r], "row", r);
  }
  for (int i = 0; i < n; ++i) side_check(inst.x_star[i], inst.lb[i], inst.ub[i], y_bounds[i], "bound", i);
  return why.str();
}

StressVerdict judge(const StressInstance& inst, const std::string& status, const std::vector<double>& x_solver,
                    const StressTolerances& tol) {
  StressVerdict v;
  if (status == "max_iterations") {
    v.outcome = StressOutcome::kMaxIterations;
    return v;
  }
  if (status == "numerical_failure") {
    v.outcome = StressOutcome::kNumericalFailure;
    return v;
  }
  if (status == "infeasible") {
    v.outcome = inst.feasible ? StressOutcome::kWrongInfeasible : StressOutcome::kAgrees;
    return v;
  }
  if (status != "optimal") {
    v.outcome = StressOutcome::kOtherStatus;
    return v;
  }
  if (!inst.feasible) {
    v.outcome = StressOutcome::kWrongOptimal;
    return v;
  }
  const int n = inst.qp.n, m = inst.qp.m;
  std::vector<Real> x(n);
  for (int i = 0; i < n; ++i) x[i] = inst.column_scale[i] * static_cast<Real>(x_solver[i]);
  Real violation = 0;
  auto check = [&violation](Real value, Real lo, Real hi) {
    if (finite_side(lo)) violation = std::max(violation, (lo - value) / (1 + std::fabs(lo)));
    if (finite_side(hi)) violation = std::max(violation, (value - hi) / (1 + std::fabs(hi)));
  };
  for (int r = 0; r < m; ++r) {
    Real value = 0;
    for (int j = 0; j < n; ++j) value += inst.A[static_cast<std::size_t>(r) * n + j] * x[j];
    check(value, inst.lbA[r], inst.ubA[r]);
  }
  for (int i = 0; i < n; ++i) check(x[i], inst.lb[i], inst.ub[i]);
  Real objective = 0;
  for (int i = 0; i < n; ++i) {
    Real hx = 0;
    for (int j = 0; j < n; ++j) hx += inst.H[static_cast<std::size_t>(i) * n + j] * x[j];
    objective += x[i] * (0.5L * hx + inst.f[i]);
  }
  const Real error = std::fabs(objective - inst.objective_star) / (1 + std::fabs(inst.objective_star) + inst.objective_size);
  v.violation = static_cast<double>(violation);
  v.objective_error = static_cast<double>(error);
  const bool finite = std::isfinite(v.violation) && std::isfinite(v.objective_error);
  v.outcome = finite && violation <= tol.feasibility && error <= tol.objective ? StressOutcome::kAgrees
                                                                               : StressOutcome::kWrongOptimal;
  return v;
}

}  // namespace mpcbench
