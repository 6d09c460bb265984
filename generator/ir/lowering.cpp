#include "ir/lowering.h"

#include <cmath>
#include <stdexcept>

#include "ir/discretization.h"
#include "symbolic/expression_parser.h"

namespace mpcgen {
namespace {

constexpr double kInfinity = 1e20;  // the QP's "no bound", as in the QP file format

bool depends_on_any(const GiNaC::ex& e, const std::vector<GiNaC::realsymbol>& symbols) {
  for (const auto& s : symbols) {
    if (e.has(s)) return true;
  }
  return false;
}

// A row of the model or its Jacobians that GiNaC cannot evaluate with the constants' values
// (e.g. 0/0 in the derivative of sqrt(3*K*u - 9*u) with K = 3); lower_dynamics locates it.
struct RowEvaluationError {
  std::size_t row;
  std::string message;
};

JacobianStructure classify(const std::vector<GiNaC::ex>& g, const std::vector<GiNaC::realsymbol>& wrt,
                           const std::vector<GiNaC::realsymbol>& variables, const GiNaC::exmap& constant_values) {
  JacobianStructure J;
  J.rows = static_cast<int>(g.size());
  J.cols = static_cast<int>(wrt.size());
  for (std::size_t row = 0; row < g.size(); ++row) {
    const GiNaC::ex& gi = g[row];
    for (const auto& s : wrt) try {
      JacobianEntry entry;
      entry.expression = gi.diff(s);
      if (entry.expression.is_zero()) {
        entry.kind = EntryKind::kZero;
      } else if (!depends_on_any(entry.expression, variables)) {
        const GiNaC::ex value = entry.expression.subs(constant_values).evalf();
        if (!GiNaC::is_a<GiNaC::numeric>(value)) {
          entry.kind = EntryKind::kVariable;
        } else {
          entry.constant = GiNaC::ex_to<GiNaC::numeric>(value).to_double();
          entry.kind = entry.constant == 0 ? EntryKind::kZero
                       : entry.constant == 1 ? EntryKind::kOne : EntryKind::kConstant;
        }
      } else {
        entry.kind = EntryKind::kVariable;
      }
      if (entry.kind == EntryKind::kVariable) entry.value_index = J.num_variable++;
      J.entries.push_back(entry);
    } catch (const std::exception& e) {
      throw RowEvaluationError{row, e.what()};
    }
  }
  return J;
}

// Linear models give A_i, B_i at solve time: every entry is a per-stage value.
JacobianStructure dense_structure(int rows, int cols) {
  JacobianStructure J;
  J.rows = rows;
  J.cols = cols;
  for (int k = 0; k < rows * cols; ++k) {
    JacobianEntry entry;
    entry.kind = EntryKind::kVariable;
    entry.value_index = J.num_variable++;
    J.entries.push_back(entry);
  }
  return J;
}

// The discretisation and differentiation multiply constants together (Ts/6, 2*L, ...), so a
// description whose every expression is in range can still produce a literal or a Jacobian
// constant outside the double range: report it at the dynamics entry of its row.
void check_emitted_numbers(const Description& d, const ProblemIR& ir, const GiNaC::exmap& constant_values) {
  const auto check = [&](const GiNaC::ex& e, std::size_t row, const std::string& what) {
    const auto& eq = d.model.dynamics[row];
    bool out_of_range = false;
    try {
      const GiNaC::ex value = e.subs(constant_values);
      out_of_range = symbolic::exceeds_double_range(e) || symbolic::exceeds_double_range(value) ||
                     symbolic::exceeds_double_range(value.evalf());
    } catch (const std::exception& error) {  // e.g. 0/0 once the constants are substituted
      throw DescriptionError(eq.where, "in the dynamics of '" + d.model.states[static_cast<std::size_t>(eq.state)] +
                                           "': " + what + " cannot be evaluated with the constants' values (" +
                                           error.what() + ")");
    }
    if (out_of_range) {
      throw DescriptionError(eq.where, "in the dynamics of '" + d.model.states[static_cast<std::size_t>(eq.state)] +
                                           "': " + what + " has a number outside the double range");
    }
  };
  std::vector<std::size_t> row_of_state(ir.discrete_rhs.size(), 0);
  for (std::size_t k = 0; k < d.model.dynamics.size(); ++k) row_of_state[static_cast<std::size_t>(d.model.dynamics[k].state)] = k;
  for (std::size_t i = 0; i < ir.discrete_rhs.size(); ++i) {
    check(ir.discrete_rhs[i], row_of_state[i], "the discretised model");
    for (const auto* J : {&ir.A, &ir.B}) {
      for (int j = 0; j < J->cols; ++j) {
        const JacobianEntry& entry = J->entries[i * static_cast<std::size_t>(J->cols) + static_cast<std::size_t>(j)];
        check(entry.expression, row_of_state[i], "its Jacobian");
        if (entry.kind == EntryKind::kConstant && !std::isfinite(entry.constant)) {
          throw DescriptionError(d.model.dynamics[row_of_state[i]].where, "in the dynamics of '" + d.model.states[i] +
                                                                            "': its Jacobian has a number outside the double range");
        }
      }
    }
  }
}

void lower_dynamics(const Description& d, ProblemIR& ir) {
  symbolic::SymbolTable table;
  for (const auto& s : ir.state_symbols) table.symbols[s.get_name()] = s;
  for (const auto& s : ir.input_symbols) table.symbols[s.get_name()] = s;
  for (const auto& s : ir.parameter_symbols) table.symbols[s.get_name()] = s;
  table.require_derivatives = true;  // a derivative undefined at a reference would fail every solve there
  for (std::size_t i = 0; i < ir.constant_symbols.size(); ++i) {
    table.symbols[ir.constant_symbols[i].get_name()] = ir.constant_symbols[i];
    table.constant_values[ir.constant_symbols[i]] = GiNaC::numeric(d.model.constants[i].value);
  }
  for (const auto& eq : d.model.dynamics) {
    const symbolic::ParseResult parsed = symbolic::parse_expression(eq.expression, table);
    if (!parsed.ok()) {
      throw DescriptionError(eq.where.shifted(static_cast<int>(parsed.error->offset)),
                             "in the dynamics of '" + d.model.states[static_cast<std::size_t>(eq.state)] +
                                 "': " + parsed.error->message);
    }
    ir.continuous_rhs.push_back(parsed.expression);
  }
  ir.discrete_rhs = discretize(ir.continuous_rhs, ir.state_symbols, ir.sampling_time_symbol, d.model.discretization);

  GiNaC::exmap constant_values;
  for (std::size_t i = 0; i < ir.constant_symbols.size(); ++i) {
    constant_values[ir.constant_symbols[i]] = GiNaC::numeric(d.model.constants[i].value);
  }
  std::vector<GiNaC::realsymbol> variables = ir.state_symbols;
  if (ir.uniform_stages) {
    constant_values[ir.sampling_time_symbol] = GiNaC::numeric(d.model.sampling_time);
  } else {
    variables.push_back(ir.sampling_time_symbol);  // the step differs between stages
  }
  variables.insert(variables.end(), ir.input_symbols.begin(), ir.input_symbols.end());
  variables.insert(variables.end(), ir.parameter_symbols.begin(), ir.parameter_symbols.end());
  try {
    ir.A = classify(ir.discrete_rhs, ir.state_symbols, variables, constant_values);
    ir.B = classify(ir.discrete_rhs, ir.input_symbols, variables, constant_values);
  } catch (const RowEvaluationError& e) {
    const auto& eq = d.model.dynamics[e.row];
    throw DescriptionError(eq.where, "in the dynamics of '" + d.model.states[e.row] +
                                         "': its Jacobian cannot be evaluated with the constants' values (" +
                                         e.message + ")");
  }
  check_emitted_numbers(d, ir, constant_values);
}

// The soft set's index in ir.soft_sets (-1: hard); a shared one also gets its slack variable.
int add_soft_set(ProblemIR& ir, const std::optional<SoftPenalty>& soft, const std::string& set) {
  if (!soft) return -1;
  SoftSet s{set, soft->linear_weight, soft->quadratic_weight, -1};
  if (soft->shared) {
    s.slack = static_cast<int>(ir.slacks.size());
    ir.slacks.push_back({set, soft->linear_weight, soft->quadratic_weight});
  } else {
    ir.soft_rows = true;
  }
  ir.soft_sets.push_back(s);
  return static_cast<int>(ir.soft_sets.size()) - 1;
}

// ir.row_soft_set from the row offsets laid out above: the QP rows a per-row soft set penalises.
void assign_row_soft_sets(ProblemIR& ir) {
  ir.row_soft_set.assign(static_cast<std::size_t>(ir.num_constraints), -1);
  auto mark = [&ir](int first_row, const auto& spec) {
    if (!spec.per_row()) return;
    const std::size_t r = static_cast<std::size_t>(first_row + spec.local_row);
    if (r >= ir.row_soft_set.size()) throw std::logic_error("soft row outside the QP rows");
    ir.row_soft_set[r] = spec.soft_set;
  };
  for (int j = 0; j < ir.control_horizon; ++j) {
    const bool first = ir.distinct_first_step && j == 0;
    const int base = !ir.distinct_first_step ? j * ir.input_rows_per_stage
                     : first                 ? 0
                                             : ir.first_step_rows_count + (j - 1) * ir.input_rows_per_stage;
    for (const auto& s : first ? ir.first_step_rows : ir.input_rows) mark(base, s);
  }
  for (int i = 1; i <= ir.horizon; ++i)
    for (const auto& s : ir.state_rows) mark(ir.state_rows_offset + (i - 1) * ir.state_rows_per_stage, s);
  for (const auto& s : ir.general_first_rows) mark(ir.general_rows_offset, s);
  for (int i = 1; i < ir.horizon; ++i)
    for (const auto& s : ir.general_rows)
      mark(ir.general_rows_offset + ir.general_first_rows_count + (i - 1) * ir.general_rows_per_stage, s);
  for (const auto& s : ir.terminal_rows) mark(ir.terminal_rows_offset, s);
}

void lay_out_qp(const Description& d, ProblemIR& ir) {
  const Constraints& c = d.constraints;
  // Slacks come first in x, so that every row's nonzero columns form one contiguous span.
  const int input_bound_set = add_soft_set(ir, c.input_bounds.soft, "input_bounds");
  const int rate_set = add_soft_set(ir, c.input_rates.soft, "input_rates");
  const int first_rate_set = c.rate_first_step == FirstStep::kSoft && !c.input_rates.empty()
                                 ? add_soft_set(ir, c.rate_first_step_soft, "input_rates_first_step")
                                 : -1;
  const int tube_set = add_soft_set(ir, c.tube.soft, "tube");
  const int state_bound_set = add_soft_set(ir, c.state_bounds.soft, "state_bounds");
  const int general_set = add_soft_set(ir, c.general.soft, "general");
  const int terminal_bound_set = add_soft_set(ir, c.terminal_bounds.soft, "terminal_bounds");
  const int terminal_general_set = add_soft_set(ir, c.terminal_general.soft, "terminal_general");
  const int terminal_equality_set = add_soft_set(ir, c.terminal_equality.soft, "terminal_equality");
  auto slack_of = [&ir](int set) { return set < 0 ? -1 : ir.soft_sets[static_cast<std::size_t>(set)].slack; };
  const int input_bound_slack = slack_of(input_bound_set), rate_slack = slack_of(rate_set);
  const int first_rate_slack = slack_of(first_rate_set), tube_slack = slack_of(tube_set);
  const int state_bound_slack = slack_of(state_bound_set), general_slack = slack_of(general_set);
  const int terminal_bound_slack = slack_of(terminal_bound_set);
  const int terminal_general_slack = slack_of(terminal_general_set);
  const int terminal_equality_slack = slack_of(terminal_equality_set);
  ir.num_variables = static_cast<int>(ir.slacks.size()) + ir.control_horizon * ir.nu;

  ir.input_lower.assign(static_cast<std::size_t>(ir.nu), -kInfinity);
  ir.input_upper.assign(static_cast<std::size_t>(ir.nu), kInfinity);
  int row = 0;
  auto rows_of = [](int slack) { return slack < 0 ? 1 : 2; };  // a soft two-sided row splits in two
  for (const auto& b : c.input_bounds.limits) {
    if (input_bound_set < 0) {
      ir.input_lower[static_cast<std::size_t>(b.input)] = b.lower;
      ir.input_upper[static_cast<std::size_t>(b.input)] = b.upper;
    } else {
      ir.input_rows.push_back({false, b.input, b.lower, b.upper, input_bound_slack, row, input_bound_set});
      row += rows_of(input_bound_slack);
    }
  }
  for (const auto& r : c.input_rates.limits) {
    ir.input_rows.push_back({true, r.input, -r.per_step, r.per_step, rate_slack, row, rate_set});
    row += rows_of(rate_slack);
  }
  ir.input_rows_per_stage = row;
  ir.input_rows_offset = 0;

  ir.distinct_first_step = c.rate_first_step != FirstStep::kApplied && !c.input_rates.empty();
  if (ir.distinct_first_step) {
    row = 0;
    for (InputRowSpec spec : ir.input_rows) {
      if (spec.is_rate && c.rate_first_step == FirstStep::kFree) continue;
      if (spec.is_rate) {
        spec.slack = first_rate_slack;
        spec.soft_set = first_rate_set;
      }
      spec.local_row = row;
      row += rows_of(spec.slack);
      ir.first_step_rows.push_back(spec);
    }
    ir.first_step_rows_count = row;
  }

  row = 0;
  for (const auto& t : c.tube.limits) {
    ir.state_rows.push_back({t.state, true, -t.epsilon, t.epsilon, tube_slack, row, tube_set});
    row += rows_of(tube_slack);
  }
  for (const auto& b : c.state_bounds.limits) {
    ir.state_rows.push_back({b.state, false, b.lower, b.upper, state_bound_slack, row, state_bound_set});
    row += rows_of(state_bound_slack);
  }
  ir.state_rows_per_stage = row;
  ir.state_rows_offset = ir.distinct_first_step
                             ? ir.first_step_rows_count + ir.input_rows_per_stage * (ir.control_horizon - 1)
                             : ir.input_rows_per_stage * ir.control_horizon;
  ir.num_constraints = ir.state_rows_offset + ir.state_rows_per_stage * ir.horizon;

  ir.general_rows_offset = ir.num_constraints;
  int first_row = 0;
  row = 0;
  for (std::size_t k = 0; k < c.general.rows.size(); ++k) {
    const GeneralRow& g = c.general.rows[k];
    GeneralRowSpec spec{static_cast<int>(k), g.states, g.inputs, general_slack, row, general_set};
    ir.general_rows.push_back(spec);
    row += rows_of(general_slack);
    if (!g.inputs.empty()) {
      spec.local_row = first_row;
      ir.general_first_rows.push_back(spec);
      first_row += rows_of(general_slack);
    }
  }
  ir.general_first_rows_count = first_row;
  ir.general_rows_per_stage = row;
  ir.terminal_rows_offset = ir.general_rows_offset + first_row + row * (ir.horizon - 1);

  row = 0;
  for (const auto& b : c.terminal_bounds.limits) {
    ir.terminal_rows.push_back({TerminalKind::kBound, b.state, -1, b.lower, b.upper, terminal_bound_slack, row, terminal_bound_set});
    row += rows_of(terminal_bound_slack);
  }
  for (std::size_t k = 0; k < c.terminal_general.rows.size(); ++k) {
    const GeneralRow& g = c.terminal_general.rows[k];
    ir.terminal_general_rows.push_back({static_cast<int>(k), g.states, {}, terminal_general_slack, 0, terminal_general_set});
    ir.terminal_rows.push_back({TerminalKind::kGeneral, -1, static_cast<int>(k), 0, 0, terminal_general_slack, row,
                                terminal_general_set});
    row += rows_of(terminal_general_slack);
  }
  for (int s : c.terminal_equality.states) {
    ir.terminal_rows.push_back({TerminalKind::kEquality, s, -1, 0, 0, terminal_equality_slack, row, terminal_equality_set});
    row += rows_of(terminal_equality_slack);
  }
  ir.terminal_rows_count = row;
  ir.num_constraints = ir.terminal_rows_offset + ir.terminal_rows_count;
  assign_row_soft_sets(ir);
}

}  // namespace

ProblemIR lower(const Description& d) {
  ProblemIR ir;
  ir.description = d;
  ir.nx = static_cast<int>(d.model.states.size());
  ir.nu = static_cast<int>(d.model.inputs.size());
  ir.np = static_cast<int>(d.model.parameters.size());
  ir.horizon = d.horizon;
  ir.control_horizon = d.control_horizon;
  ir.move_blocking = !d.blocks.empty();
  ir.step_start.push_back(0);
  for (int k = 0; k < ir.control_horizon; ++k) {
    const int length = ir.move_blocking ? d.blocks[static_cast<std::size_t>(k)] : (k + 1 < ir.control_horizon ? 1 : d.horizon - k);
    ir.step_start.push_back(ir.step_start.back() + length);
    ir.step_of.insert(ir.step_of.end(), static_cast<std::size_t>(length), k);
  }
  if (ir.step_start.back() != d.horizon) throw std::logic_error("the control steps do not cover the prediction horizon");
  ir.sampling_time = d.model.sampling_time;
  ir.stage_durations = d.stage_durations;
  if (ir.stage_durations.empty()) ir.stage_durations.assign(static_cast<std::size_t>(d.horizon), d.model.sampling_time);
  for (double t : ir.stage_durations) ir.uniform_stages = ir.uniform_stages && t == d.model.sampling_time;
  for (const auto& n : d.model.states) ir.state_symbols.emplace_back(n);
  for (const auto& n : d.model.inputs) ir.input_symbols.emplace_back(n);
  for (const auto& n : d.model.parameters) ir.parameter_symbols.emplace_back(n);
  for (const auto& c : d.model.constants) ir.constant_symbols.emplace_back(c.name);
  ir.sampling_time_symbol = GiNaC::realsymbol("Ts");

  if (ir.is_linear()) {
    ir.A = dense_structure(ir.nx, ir.nx);
    ir.B = dense_structure(ir.nx, ir.nu);
  } else {
    lower_dynamics(d, ir);
  }
  lay_out_qp(d, ir);
  return ir;
}

}  // namespace mpcgen
