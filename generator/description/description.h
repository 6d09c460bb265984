// The problem description as read from YAML: checked for shape, names and ranges, with the
// source location of everything a later stage may still have to complain about
// (expressions are parsed symbolically only when lowering to the IR).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "diagnostics.h"

namespace mpcgen {

enum class ModelType { kNonlinear, kLinear };
enum class Discretization { kEuler, kRk4 };
enum class Precision { kDouble, kFloat };
// What the first input change u_0 - u_{-1} is taken against: the applied input u_prev, nothing
// (u_0 free of u_prev), or, for rate rows only, u_prev with its own slack.
enum class FirstStep { kApplied, kFree, kSoft };
// Whether a weight or a set's limits are folded into the emitted code (kLiteral) or given at
// solve time in Input::data: one value for the whole horizon, or one per stage.
enum class RuntimeKind { kLiteral, kHorizon, kStage };
// Where the model is linearised: at the reference (zref_i, uref_i), or at the previous
// solution shifted by one stage (real-time iteration), falling back to the reference.
enum class Linearization { kReference, kShifted };
// solver.method: the condensed QP in the inputs by the dual active-set method, or the stage-wise
// QP (states kept) by an interior-point method with a Riccati recursion (linear in Hp).
enum class QpMethod { kCondensedActiveSet, kRiccatiInteriorPoint };

struct NamedConstant {
  std::string name;
  double value = 0;  // SI units
  std::string source_text;  // as written, e.g. "2278 kg"
  SourceLocation where;
};

struct DynamicsEquation {
  int state = -1;            // index into Model::states
  std::string expression;    // right-hand side of d(state)/dt, as written
  SourceLocation where;      // location of expression[0]
};

struct Model {
  ModelType type = ModelType::kNonlinear;
  std::vector<std::string> states, inputs, parameters;
  std::vector<NamedConstant> constants;
  std::vector<DynamicsEquation> dynamics;  // one per state, in state order
  Discretization discretization = Discretization::kEuler;
  double sampling_time = 0;                // Ts [s]
};

// A symmetric positive (semi)definite weight, stored dense row-major.
struct WeightMatrix {
  int size = 0;
  bool diagonal = true;
  std::vector<double> values;  // size*size entries (the default when run-time)
  RuntimeKind runtime = RuntimeKind::kLiteral;
  double at(int r, int c) const { return values[static_cast<std::size_t>(r * size + c)]; }
};

// soft: { weight, quadratic_weight, slack: per_row | shared }. Per row (the default), every row
// side costs rho*v + q*v^2 for its own violation v, in the QP's dual (no slack variable); shared,
// one slack variable s bounds every violation of the set and costs rho*s + q*s^2.
struct SoftPenalty {
  double linear_weight = 0;     // exact-penalty weight rho
  double quadratic_weight = 0;  // q (per row: 0 unless given; shared: 1 unless given)
  bool shared = false;          // slack: shared
};

struct InputBound { int input; double lower, upper; };  // SI, absolute
struct InputRate { int input; double per_step; double as_written; };  // |u_{i+1} - u_i| <= per_step = as_written * rate_unit
struct TubeLimit { int state; double epsilon; };        // |z_i - zref_i| <= epsilon
struct StateBound { int state; double lower, upper; };  // lower <= z_i <= upper

template <class Limit>
struct ConstraintSet {
  std::vector<Limit> limits;
  std::optional<SoftPenalty> soft;
  RuntimeKind runtime = RuntimeKind::kLiteral;  // the limits (their literals are the defaults)
  bool soft_runtime = false;                    // the soft penalties, one value for the horizon
  bool empty() const { return limits.empty(); }
};

// One row of a general linear constraint lower <= C z + D u <= upper: the states (columns of C)
// and inputs (columns of D) whose coefficients may be nonzero, and its default bounds. The
// coefficients themselves are given per stage at solve time.
struct GeneralRow {
  std::string name;                  // identifier: general_row::<name> / terminal_row::<name>
  std::vector<int> states, inputs;   // structurally nonzero columns, ascending
  double lower = -1e20, upper = 1e20;  // default bounds [SI]; +-1e20 = none
  SourceLocation where;
};

struct GeneralConstraints {
  std::vector<GeneralRow> rows;
  std::optional<SoftPenalty> soft;
  bool empty() const { return rows.empty(); }
};

// z_Hp[s] = target[s] for the listed states: the reference zref_Hp or Input::terminal_target.
struct TerminalEquality {
  std::vector<int> states;
  bool to_reference = true;
  std::optional<SoftPenalty> soft;
  bool empty() const { return states.empty(); }
};

struct Constraints {
  ConstraintSet<InputBound> input_bounds;
  ConstraintSet<InputRate> input_rates;
  double rate_unit = 1;  // per_step = (limit as written, SI) * rate_unit: Ts for 'per: second', 1 for 'per: step'
  FirstStep rate_first_step = FirstStep::kApplied;  // the rate rows on u_0 - u_prev
  std::optional<SoftPenalty> rate_first_step_soft;  // their penalty when kSoft
  ConstraintSet<TubeLimit> tube;
  ConstraintSet<StateBound> state_bounds;
  GeneralConstraints general;                 // stages i = 0..Hp-1 (stage 0 only for rows with inputs)
  ConstraintSet<StateBound> terminal_bounds;  // lower <= z_Hp <= upper
  GeneralConstraints terminal_general;        // lower <= C z_Hp <= upper (no inputs)
  TerminalEquality terminal_equality;
};

struct SolverOptions {
  double tolerance = 1e-9;
  int max_iterations = 200;
  bool warm_start = true;
  // warm_start: shifted: the remembered active set moved one stage on after each solve.
  bool shift_warm_start = false;
  // The condensed QP's pricing after a few active-set changes: steepest edge, for QPs whose cold
  // starts take many changes (templates/qp/dual_active_set.inc, STEEPEST EDGE).
  bool steepest_edge = false;
  Precision precision = Precision::kDouble;
  Linearization linearization = Linearization::kReference;
  QpMethod method = QpMethod::kCondensedActiveSet;
  // QP solves per call of solve(): each one after the first re-linearises at the last solution.
  int sqp_iterations = 1;
  // Whether linearize() takes its point from the workspace (not always the reference).
  bool linearizes_at_point() const { return linearization == Linearization::kShifted || sqp_iterations > 1; }
};

struct Description {
  std::string file;         // path as given on the command line
  std::string file_name;    // base name, for the DO NOT EDIT banner
  std::string name;         // C++ identifier; namespace of the emitted code
  std::string summary;      // optional one-line description
  Model model;
  int horizon = 0;          // Hp
  int control_horizon = 0;  // Hc (defaults to Hp)
  // horizon.blocks: stages per optimised input move, summing to Hp; empty: the moves are
  // u_0 .. u_{Hc-1}, the last one held to the end (no move blocking).
  std::vector<int> blocks;
  std::vector<double> stage_durations;  // [s] per stage 0..Hp-1; empty: every stage lasts Ts
  WeightMatrix Q, R, P;
  // > 0: the terminal weight is the cost-to-go of this many further stages of the last stage's
  // linearisation under unconstrained LQ control, ending in P (a Riccati recursion in solve()).
  int terminal_riccati_stages = 0;
  bool R_singular = false;  // R is only semidefinite: the QP Hessian may be singular
  WeightMatrix S;           // input-change weight; size 0 = no input-change cost
  FirstStep S_first_step = FirstStep::kApplied;  // u_{-1} = u_prev, or no term on u_0 (kFree)
  Constraints constraints;
  SolverOptions solver;

  // Any weight, limit or penalty given at solve time (Input::data).
  bool has_runtime_data() const {
    const Constraints& c = constraints;
    const auto set = [](const auto& s) { return s.runtime != RuntimeKind::kLiteral || s.soft_runtime; };
    return Q.runtime != RuntimeKind::kLiteral || R.runtime != RuntimeKind::kLiteral || P.runtime != RuntimeKind::kLiteral ||
           S.runtime != RuntimeKind::kLiteral || set(c.input_bounds) || set(c.input_rates) || set(c.tube) ||
           set(c.state_bounds);
  }
};

}  // namespace mpcgen
