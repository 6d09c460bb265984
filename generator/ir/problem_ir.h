// The problem IR: everything the emitters need, derived once from a Description.
// Emitters and templates only print what is here; no fact about the problem is computed twice.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "description/description.h"

namespace mpcgen {

// Structure of one Jacobian entry of the discrete model, known at generation time.
enum class EntryKind { kZero, kOne, kConstant, kVariable };

struct JacobianEntry {
  EntryKind kind = EntryKind::kZero;
  double constant = 0;      // value for kConstant (and 1 for kOne)
  int value_index = -1;     // slot in the per-stage value array for kVariable
  GiNaC::ex expression;     // d g_row / d var_col (constants kept symbolic)
};

struct JacobianStructure {
  int rows = 0, cols = 0;
  std::vector<JacobianEntry> entries;  // row-major
  int num_variable = 0;                // entries evaluated per stage
  const JacobianEntry& at(int r, int c) const { return entries[static_cast<std::size_t>(r * cols + c)]; }
};

// One slack variable per soft constraint set (an L-infinity exact penalty): the set's rows
// may all be violated by at most the slack, which costs linear_weight*s + quadratic_weight*s^2.
struct SlackVariable {
  std::string constraint_set;  // "input_bounds", "input_rates", "tube", "state_bounds"
  double linear_weight = 0;
  double quadratic_weight = 0;
};

// Every soft constraint set, in the order of Solution::slack: a shared slack variable (slack >= 0)
// or one exact penalty per row in the QP's dual (slack = -1, soft.shared false).
struct SoftSet {
  std::string constraint_set;
  double linear_weight = 0;
  double quadratic_weight = 0;
  int slack = -1;  // QP variable of a shared slack
};

// A constraint on the input change u_j - u_{j-1} (u_{-1} = u_prev) or, for soft input
// bounds, on u_j itself; instantiated for every control step j < Hc (with move blocking, the
// change is between consecutive blocks, at the first stage of block j).
struct InputRowSpec {
  bool is_rate = true;
  int input = 0;
  double lower = 0, upper = 0;  // absolute (bounds) or on the change (rates)
  int slack = -1;               // QP variable index of a shared slack, -1 = none
  int local_row = 0;            // first row of this spec within one stage's block
  int soft_set = -1;            // index into ProblemIR::soft_sets, -1 = hard
  bool per_row() const { return soft_set >= 0 && slack < 0; }
};

// A constraint on one predicted state z_i, i = 1..Hp: either on the deviation from the
// reference (a tube, relative_to_reference) or absolute (state bounds).
struct StateRowSpec {
  int state = 0;
  bool relative_to_reference = true;
  double lower = 0, upper = 0;
  int slack = -1;
  int local_row = 0;
  int soft_set = -1;
  bool per_row() const { return soft_set >= 0 && slack < 0; }
};

// A general linear row lower <= C_i z_i + D_i u_i <= upper of constraints.general at one stage,
// or lower <= C z_Hp <= upper of constraints.terminal_general; the coefficients and bounds are
// Input data, only the structurally nonzero columns are multiplied.
struct GeneralRowSpec {
  int row = 0;                      // index of the row in its set (the Input arrays' index)
  std::vector<int> states, inputs;  // structurally nonzero columns of C and D
  int slack = -1;
  int local_row = 0;
  int soft_set = -1;
  bool per_row() const { return soft_set >= 0 && slack < 0; }
};

// A row on z_Hp: an absolute bound (terminal_bounds), a general row (terminal_general) or an
// equality to zref_Hp or Input::terminal_target (terminal_equality, lbA = ubA).
enum class TerminalKind { kBound, kGeneral, kEquality };
struct TerminalRowSpec {
  TerminalKind kind = TerminalKind::kBound;
  int state = -1;                // kBound, kEquality
  int general = -1;              // kGeneral: index into terminal_general_rows
  double lower = 0, upper = 0;   // kBound
  int slack = -1;
  int local_row = 0;
  int soft_set = -1;
  bool per_row() const { return soft_set >= 0 && slack < 0; }
};

struct ProblemIR {
  Description description;

  int nx = 0, nu = 0, np = 0;
  int horizon = 0, control_horizon = 0;
  // The control steps (the optimised input moves) and the stages each drives: step k holds its
  // input over stages step_start[k] .. step_start[k + 1] - 1 (step_start[Hc] = Hp). Without
  // horizon.blocks, step k < Hc - 1 is stage k and the last step holds to the end; with it
  // (move_blocking), every step is one block.
  bool move_blocking = false;
  std::vector<int> step_start;  // Hc + 1 entries
  std::vector<int> step_of;     // per stage 0..Hp-1: the control step that drives it
  double sampling_time = 0;
  // Duration of each stage 0..Hp-1 [s]: all Ts unless horizon.stage_durations says otherwise.
  // With unequal stages the discretisation step is a per-stage value (Ts stays a symbol), the
  // stage costs are weighted by duration / Ts and the rate limits scale with the duration.
  std::vector<double> stage_durations;
  bool uniform_stages = true;

  // Symbols of the expressions below, in declaration order.
  std::vector<GiNaC::realsymbol> state_symbols, input_symbols, parameter_symbols, constant_symbols;
  GiNaC::realsymbol sampling_time_symbol;

  std::vector<GiNaC::ex> continuous_rhs;  // f(z, u, p), one per state (nonlinear models)
  std::vector<GiNaC::ex> discrete_rhs;    // g(z, u, p) after discretisation
  JacobianStructure A, B;                 // dg/dz, dg/du

  // QP layout: x = [slacks..., w_0, ..., w_{Hc-1}], w_j = u_j - uref_j.
  std::vector<SlackVariable> slacks;
  std::vector<SoftSet> soft_sets;
  bool soft_rows = false;  // some set is soft per row: the QP carries row penalties
  std::vector<int> row_soft_set;  // per QP row: its per-row soft set, -1 if hard or split (shared slack)
  int num_variables = 0;
  std::vector<double> input_lower, input_upper;  // hard input bounds (box on w); +-inf if none
  std::vector<InputRowSpec> input_rows;  // per stage j < Hc
  int input_rows_per_stage = 0;
  // When the rate rows on u_0 - u_prev are dropped or get their own slack, step 0 has its own
  // rows (first_step_rows, first_step_rows_count of them) and steps 1..Hc-1 follow them.
  bool distinct_first_step = false;
  std::vector<InputRowSpec> first_step_rows;
  int first_step_rows_count = 0;
  std::vector<StateRowSpec> state_rows;  // per stage i = 1..Hp
  int state_rows_per_stage = 0;
  int input_rows_offset = 0, state_rows_offset = 0;
  // General rows: stage 0 holds only the rows with input columns (z_0 is the measurement, so a
  // row on states alone would be a constant), stages 1..Hp-1 hold every row.
  std::vector<GeneralRowSpec> general_first_rows, general_rows;
  int general_first_rows_count = 0, general_rows_per_stage = 0, general_rows_offset = 0;
  std::vector<GeneralRowSpec> terminal_general_rows;  // the rows of terminal_general (local_row unused)
  std::vector<TerminalRowSpec> terminal_rows;         // on z_Hp, after the general rows
  int terminal_rows_count = 0, terminal_rows_offset = 0;
  int num_constraints = 0;

  bool has_general() const { return !general_rows.empty() || !general_first_rows.empty(); }
  bool has_terminal() const { return !terminal_rows.empty(); }

  bool is_linear() const { return description.model.type == ModelType::kLinear; }
};

}  // namespace mpcgen
