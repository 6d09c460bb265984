// The MPC problem of a linear-model solver written out the textbook way: a dense QP in the
// absolute inputs U = [u_0; ...; u_{Hc-1}] (and one variable per slack), built from the
// problem's definition in docs/problem-format.md with explicit prediction matrices. It shares
// nothing with the emitted condensing (which works in deviations w_j = u_j - uref_j), so
// solving it with Ipopt is an independent reference for the emitted solvers' solutions.
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <vector>

#include "ipopt_qp.h"

namespace mpc_reference {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Penalty {
  double linear = 0, quadratic = 0;  // rho s + q s^2 on one shared slack s
  bool per_row = false;              // instead rho v on each row side's own violation v (exact L1)
};

enum class FirstStep { kApplied, kFree, kSoft };

struct Problem {
  int hp = 0, hc = 0;
  // Move blocking: stage counts of the hc blocks, each holding one input (empty: u_0 .. u_{hc-1},
  // the last held to the end). The rate rows then lie between consecutive blocks.
  std::vector<int> blocks;
  // Unequal stages (horizon.stage_durations): the cost of stage i (R on u_i, Q on z_i) weighted by
  // stage_weights[i] = dt_i / Ts, and the rate row into control step j allowing rate_scales[j]
  // times the limit (empty: every stage lasts Ts).
  std::vector<double> stage_weights, rate_scales;
  MatrixXd Q, R, P, S;                     // S with no rows: no input-change cost
  bool S_from_applied = true;              // the change u_0 - u_prev is weighted
  VectorXd u_lower, u_upper;               // absolute input bounds (empty: none)
  bool bounds_soft = false;                // one shared slack for all input-bound rows
  Penalty bounds_penalty;
  VectorXd rate;                           // |u_j - u_{j-1}| <= rate (empty: none)
  FirstStep rate_first_step = FirstStep::kApplied;
  Penalty first_step_penalty;              // its own slack when kSoft
  // General rows lower_i <= C_i z_i + D_i u_i <= upper_i (constraints.general), i = 0..Hp-1;
  // at i = 0 only the rows with inputs (row_has_inputs). One shared slack when soft.
  std::vector<bool> row_has_inputs;  // one per general row (empty: none)
  bool general_soft = false;
  Penalty general_penalty;
  // On z_Hp: box bounds on chosen states, general rows C z_Hp, equalities z_Hp[s] = target[s].
  std::vector<int> terminal_box_states;
  VectorXd terminal_box_lower, terminal_box_upper;
  bool terminal_box_soft = false;
  Penalty terminal_box_penalty;
  int terminal_rows = 0;
  bool terminal_rows_soft = false;
  Penalty terminal_rows_penalty;
  std::vector<int> terminal_equal_states;
  bool terminal_equal_soft = false;
  Penalty terminal_equal_penalty;
};

struct Data {
  std::vector<MatrixXd> A, B;  // hp stages
  std::vector<VectorXd> c;
  VectorXd x0, u_prev;
  std::vector<VectorXd> zref;  // hp + 1
  std::vector<VectorXd> uref;  // hp
  std::vector<MatrixXd> C, D;              // general rows per stage (hp)
  std::vector<VectorXd> lower, upper;      // their bounds per stage
  MatrixXd terminal_C;                     // terminal general rows
  VectorXd terminal_lower, terminal_upper;
  VectorXd terminal_target;                // empty: zref_Hp
};

// The shared slacks after the input-bound and first-step ones, in the emitted order (a set soft
// per row has none).
struct ExtraSlacks {
  int general = -1, terminal_box = -1, terminal_rows = -1, terminal_equal = -1, count = 0;
};
inline ExtraSlacks extra_slacks(const Problem& p, int first) {
  ExtraSlacks e;
  int next = first;
  if (!p.row_has_inputs.empty() && p.general_soft && !p.general_penalty.per_row) e.general = next++;
  if (!p.terminal_box_states.empty() && p.terminal_box_soft && !p.terminal_box_penalty.per_row) e.terminal_box = next++;
  if (p.terminal_rows > 0 && p.terminal_rows_soft && !p.terminal_rows_penalty.per_row) e.terminal_rows = next++;
  if (!p.terminal_equal_states.empty() && p.terminal_equal_soft && !p.terminal_equal_penalty.per_row) e.terminal_equal = next++;
  e.count = next - first;
  return e;
}

// The index of each soft set in Solution::slack (description order: input bounds, the first
// step's rates, general rows, terminal bounds, terminal rows, terminal equalities); -1 if hard.
struct SoftSetIndices {
  int bounds = -1, first_step = -1, general = -1, terminal_box = -1, terminal_rows = -1, terminal_equal = -1;
};
inline SoftSetIndices soft_set_indices(const Problem& p) {
  SoftSetIndices s;
  int next = 0;
  if (p.u_lower.size() > 0 && p.bounds_soft) s.bounds = next++;
  if (p.rate.size() > 0 && p.rate_first_step == FirstStep::kSoft) s.first_step = next++;
  if (!p.row_has_inputs.empty() && p.general_soft) s.general = next++;
  if (!p.terminal_box_states.empty() && p.terminal_box_soft) s.terminal_box = next++;
  if (p.terminal_rows > 0 && p.terminal_rows_soft) s.terminal_rows = next++;
  if (!p.terminal_equal_states.empty() && p.terminal_equal_soft) s.terminal_equal = next++;
  return s;
}

// The elastic variable of one side of a row soft per row: v >= 0 relaxes the side, at rho v.
struct ElasticVariable {
  int variable = 0;  // index in x
  int soft_set = 0;  // index in Solution::slack
  double penalty = 0;
};

struct Reference {
  mpcgen::reference::DenseQp qp;
  int num_inputs = 0;   // the first hc * nu variables are U
  int num_slacks = 0;   // then the shared slacks
  std::vector<ElasticVariable> elastic;  // then one variable per side of every per-row soft row
};

inline double stage_weight(const Problem& p, int i) {
  return p.stage_weights.empty() ? 1.0 : p.stage_weights[static_cast<std::size_t>(i)];
}
inline double rate_scale(const Problem& p, int j) { return p.rate_scales.empty() ? 1.0 : p.rate_scales[static_cast<std::size_t>(j)]; }

inline int control_step(const Problem& p, int i) {
  if (p.blocks.empty()) return std::min(i, p.hc - 1);
  int step = 0;
  for (int end = p.blocks[0]; end <= i; end += p.blocks[static_cast<std::size_t>(step)]) ++step;
  return step;
}

// x = [U; s]: the selector E_i with u_i = E_i x.
inline MatrixXd selector(const Problem& p, int nu, int n, int i) {
  MatrixXd E = MatrixXd::Zero(nu, n);
  E.block(0, control_step(p, i) * nu, nu, nu).setIdentity();
  return E;
}

inline Reference build(const Problem& p, const Data& d) {
  const int nx = static_cast<int>(d.x0.size()), nu = static_cast<int>(d.u_prev.size());
  const bool first_soft = p.rate.size() > 0 && p.rate_first_step == FirstStep::kSoft;
  const int ns_inputs = (p.bounds_soft ? 1 : 0) + (first_soft ? 1 : 0);
  const ExtraSlacks extra = extra_slacks(p, p.hc * nu + ns_inputs);
  const int ns = ns_inputs + extra.count;
  const int bound_slack = p.bounds_soft ? p.hc * nu : -1;
  const int first_slack = first_soft ? p.hc * nu + (p.bounds_soft ? 1 : 0) : -1;
  const int n = p.hc * nu + ns;
  MatrixXd H = MatrixXd::Zero(n, n);
  VectorXd f = VectorXd::Zero(n);
  auto add_square = [&](const MatrixXd& M, const VectorXd& offset, const MatrixXd& W) {  // (M x + offset)' W (M x + offset)
    H += 2 * M.transpose() * W * M;
    f += 2 * M.transpose() * W * offset;
  };
  // z_i = Z x + z_const, simulated forward.
  MatrixXd Z = MatrixXd::Zero(nx, n);
  VectorXd z_const = d.x0;
  std::vector<MatrixXd> Zs;
  std::vector<VectorXd> z_consts;
  for (int i = 0; i < p.hp; ++i) {
    Zs.push_back(Z);
    z_consts.push_back(z_const);
    const MatrixXd E = selector(p, nu, n, i);
    add_square(E, -d.uref[static_cast<std::size_t>(i)], stage_weight(p, i) * p.R);
    Z = (d.A[static_cast<std::size_t>(i)] * Z + d.B[static_cast<std::size_t>(i)] * E).eval();
    z_const = (d.A[static_cast<std::size_t>(i)] * z_const + d.c[static_cast<std::size_t>(i)]).eval();
    add_square(Z, z_const - d.zref[static_cast<std::size_t>(i + 1)], i + 1 == p.hp ? p.P : MatrixXd(stage_weight(p, i + 1) * p.Q));
  }
  if (p.S.rows() > 0) {
    for (int j = p.S_from_applied ? 0 : 1; j < p.hp; ++j) {
      const MatrixXd D = selector(p, nu, n, j) - (j > 0 ? selector(p, nu, n, j - 1) : MatrixXd::Zero(nu, n));
      add_square(D, j > 0 ? VectorXd::Zero(nu) : VectorXd(-d.u_prev), p.S);
    }
  }
  VectorXd lb = VectorXd::Constant(n, -mpcgen::reference::kNoBound), ub = VectorXd::Constant(n, mpcgen::reference::kNoBound);
  std::vector<VectorXd> rows;
  std::vector<double> lower, upper;
  struct ElasticRow {
    VectorXd a;
    double lower, upper;
    int soft_set;
    double penalty;
  };
  std::vector<ElasticRow> elastic_rows;  // given their variables once every row is known
  const SoftSetIndices sets = soft_set_indices(p);
  auto add_row = [&](const VectorXd& a, double lo, double hi, int slack, int per_row_set = -1, double penalty = 0) {
    if (per_row_set >= 0) {
      elastic_rows.push_back({a, lo, hi, per_row_set, penalty});
      return;
    }
    if (slack < 0) {
      rows.push_back(a);
      lower.push_back(lo);
      upper.push_back(hi);
      return;
    }
    VectorXd up = a, down = a;
    up(slack) = -1;  // a x - s <= hi
    down(slack) = 1;  // a x + s >= lo
    rows.push_back(up);
    lower.push_back(-mpcgen::reference::kNoBound);
    upper.push_back(hi);
    rows.push_back(down);
    lower.push_back(lo);
    upper.push_back(mpcgen::reference::kNoBound);
  };
  for (int j = 0; j < p.hc; ++j) {
    for (int q = 0; q < nu; ++q) {
      const int v = j * nu + q;
      if (p.u_lower.size() > 0) {
        if (p.bounds_soft) {
          VectorXd a = VectorXd::Zero(n);
          a(v) = 1;
          add_row(a, p.u_lower(q), p.u_upper(q), bound_slack);
        } else {
          lb(v) = p.u_lower(q);
          ub(v) = p.u_upper(q);
        }
      }
      if (p.rate.size() > 0 && !(j == 0 && p.rate_first_step == FirstStep::kFree)) {
        VectorXd a = VectorXd::Zero(n);
        a(v) = 1;
        double shift = 0;
        if (j > 0) a(v - nu) = -1;
        else shift = d.u_prev(q);
        const double limit = rate_scale(p, j) * p.rate(q);
        add_row(a, shift - limit, shift + limit, j == 0 && first_soft ? first_slack : -1);
      }
    }
  }
  auto penalise = [&](int slack, const Penalty& penalty) {
    if (slack < 0) return;
    H(slack, slack) += 2 * penalty.quadratic;
    f(slack) += penalty.linear;
    lb(slack) = 0;
  };
  // General rows on (z_i, u_i): (C Z_i + D E_i) x within the bounds less C z_const_i.
  for (int i = 0; i < p.hp; ++i) {
    for (std::size_t r = 0; r < p.row_has_inputs.size(); ++r) {
      if (i == 0 && !p.row_has_inputs[r]) continue;
      const auto row = static_cast<Eigen::Index>(r);
      const MatrixXd& C = d.C[static_cast<std::size_t>(i)];
      const MatrixXd& D = d.D[static_cast<std::size_t>(i)];
      const VectorXd a = (C.row(row) * Zs[static_cast<std::size_t>(i)] + D.row(row) * selector(p, nu, n, i)).transpose();
      const double shift = C.row(row).dot(z_consts[static_cast<std::size_t>(i)]);
      add_row(a, d.lower[static_cast<std::size_t>(i)](row) - shift, d.upper[static_cast<std::size_t>(i)](row) - shift, extra.general,
              p.general_penalty.per_row ? sets.general : -1, p.general_penalty.linear);
    }
  }
  // z_Hp = Z x + z_const after the loop.
  for (std::size_t k = 0; k < p.terminal_box_states.size(); ++k) {
    const int s = p.terminal_box_states[k];
    add_row(Z.row(s).transpose(), p.terminal_box_lower(static_cast<Eigen::Index>(k)) - z_const(s),
            p.terminal_box_upper(static_cast<Eigen::Index>(k)) - z_const(s), extra.terminal_box,
            p.terminal_box_penalty.per_row ? sets.terminal_box : -1, p.terminal_box_penalty.linear);
  }
  for (int r = 0; r < p.terminal_rows; ++r) {
    const double shift = d.terminal_C.row(r).dot(z_const);
    add_row((d.terminal_C.row(r) * Z).transpose(), d.terminal_lower(r) - shift, d.terminal_upper(r) - shift, extra.terminal_rows,
            p.terminal_rows_penalty.per_row ? sets.terminal_rows : -1, p.terminal_rows_penalty.linear);
  }
  for (int s : p.terminal_equal_states) {
    const double target = d.terminal_target.size() > 0 ? d.terminal_target(s) : d.zref[static_cast<std::size_t>(p.hp)](s);
    add_row(Z.row(s).transpose(), target - z_const(s), target - z_const(s), extra.terminal_equal,
            p.terminal_equal_penalty.per_row ? sets.terminal_equal : -1, p.terminal_equal_penalty.linear);
  }
  penalise(bound_slack, p.bounds_penalty);
  penalise(first_slack, p.first_step_penalty);
  penalise(extra.general, p.general_penalty);
  penalise(extra.terminal_box, p.terminal_box_penalty);
  penalise(extra.terminal_rows, p.terminal_rows_penalty);
  penalise(extra.terminal_equal, p.terminal_equal_penalty);

  Reference out;
  out.num_inputs = p.hc * nu;
  out.num_slacks = ns;
  // Per-row soft rows: one elastic variable v >= 0 per finite side, a x + v >= lower and
  // a x - v <= upper, costing rho v (the textbook elastic form of the exact L1 penalty).
  int n_all = n;
  for (const ElasticRow& e : elastic_rows) n_all += (e.lower > -mpcgen::reference::kNoBound / 2) + (e.upper < mpcgen::reference::kNoBound / 2);
  const int m = static_cast<int>(rows.size()) + static_cast<int>(2 * elastic_rows.size());
  out.qp = {MatrixXd::Zero(n_all, n_all), VectorXd::Zero(n_all), MatrixXd::Zero(m, n_all), VectorXd(m), VectorXd(m),
            VectorXd::Constant(n_all, -mpcgen::reference::kNoBound), VectorXd::Constant(n_all, mpcgen::reference::kNoBound)};
  out.qp.H.topLeftCorner(n, n) = H;
  out.qp.f.head(n) = f;
  out.qp.lb.head(n) = lb;
  out.qp.ub.head(n) = ub;
  int r = 0;
  for (; r < static_cast<int>(rows.size()); ++r) {
    out.qp.A.row(r).head(n) = rows[static_cast<std::size_t>(r)].transpose();
    out.qp.lbA(r) = lower[static_cast<std::size_t>(r)];
    out.qp.ubA(r) = upper[static_cast<std::size_t>(r)];
  }
  int v = n;
  for (const ElasticRow& e : elastic_rows) {
    for (int side = 0; side < 2; ++side) {
      const bool finite = side == 0 ? e.lower > -mpcgen::reference::kNoBound / 2 : e.upper < mpcgen::reference::kNoBound / 2;
      out.qp.A.row(r).head(n) = e.a.transpose();
      out.qp.lbA(r) = side == 0 ? e.lower : -mpcgen::reference::kNoBound;
      out.qp.ubA(r) = side == 0 ? mpcgen::reference::kNoBound : e.upper;
      if (finite) {
        out.qp.A(r, v) = side == 0 ? 1.0 : -1.0;
        out.qp.lb(v) = 0;
        out.qp.f(v) = e.penalty;
        out.elastic.push_back({v, e.soft_set, e.penalty});
        ++v;
      }
      ++r;
    }
  }
  return out;
}

// The MPC cost of docs/problem-format.md at inputs U and slacks s, by simulation.
inline double mpc_cost(const Problem& p, const Data& d, const VectorXd& x) {
  const int nu = static_cast<int>(d.u_prev.size());
  double cost = 0;
  VectorXd z = d.x0;
  auto u_at = [&](int i) { return VectorXd(x.segment(control_step(p, i) * nu, nu)); };
  for (int i = 0; i < p.hp; ++i) {
    const VectorXd u = u_at(i);
    const VectorXd du = u - d.uref[static_cast<std::size_t>(i)];
    cost += stage_weight(p, i) * du.dot(p.R * du);
    if (p.S.rows() > 0 && (i > 0 || p.S_from_applied)) {
      const VectorXd change = u - (i > 0 ? u_at(i - 1) : d.u_prev);
      cost += change.dot(p.S * change);
    }
    z = (d.A[static_cast<std::size_t>(i)] * z + d.B[static_cast<std::size_t>(i)] * u + d.c[static_cast<std::size_t>(i)]).eval();
    const VectorXd dz = z - d.zref[static_cast<std::size_t>(i + 1)];
    cost += i + 1 == p.hp ? dz.dot(p.P * dz) : stage_weight(p, i + 1) * dz.dot(p.Q * dz);
  }
  int slack = p.hc * nu;
  if (p.bounds_soft) {
    cost += p.bounds_penalty.linear * x(slack) + p.bounds_penalty.quadratic * x(slack) * x(slack);
    ++slack;
  }
  if (p.rate.size() > 0 && p.rate_first_step == FirstStep::kSoft) {
    cost += p.first_step_penalty.linear * x(slack) + p.first_step_penalty.quadratic * x(slack) * x(slack);
    ++slack;
  }
  const ExtraSlacks extra = extra_slacks(p, slack);
  const auto penalty = [&](int k, const Penalty& w) { return k < 0 ? 0.0 : w.linear * x(k) + w.quadratic * x(k) * x(k); };
  cost += penalty(extra.general, p.general_penalty) + penalty(extra.terminal_box, p.terminal_box_penalty) +
          penalty(extra.terminal_rows, p.terminal_rows_penalty) + penalty(extra.terminal_equal, p.terminal_equal_penalty);
  return cost;
}

}  // namespace mpc_reference
