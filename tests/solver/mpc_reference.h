// The MPC problem of a linear-model solver written out the textbook way: a dense QP in the
// absolute inputs U = [u_0; ...; u_{Hc-1}] (and one variable per slack), built from the
// problem's definition in docs/problem-format.md with explicit prediction matrices. It shares
// nothing with the emitted condensing (which works in deviations w_j = u_j - uref_j), so
// solving it with Ipopt is an independent reference for the emitted solvers' solutions.
// build(), selector() and mpc_cost() are defined in mpc_reference.cpp (compiled once).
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
MatrixXd selector(const Problem& p, int nu, int n, int i);

// The dense QP of the problem over x = [U; shared slacks; elastic variables], for Ipopt.
Reference build(const Problem& p, const Data& d);

// The MPC cost of docs/problem-format.md at inputs U and slacks s, by simulation.
double mpc_cost(const Problem& p, const Data& d, const VectorXd& x);

}  // namespace mpc_reference
