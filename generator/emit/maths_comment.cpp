#include "emit/maths_comment.h"

#include "emit/number_format.h"

namespace mpcgen {
namespace {

std::string list_text(const std::vector<double>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + round_trip(v[i]);
  return out;
}

std::string names_text(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

std::string weight_text(const WeightMatrix& W) {
  if (W.diagonal) {
    std::vector<double> diagonal;
    for (int i = 0; i < W.size; ++i) diagonal.push_back(W.at(i, i));
    return "diag(" + list_text(diagonal) + ")";
  }
  std::string out = "[";
  for (int r = 0; r < W.size; ++r) {
    std::vector<double> row;
    for (int c = 0; c < W.size; ++c) row.push_back(W.at(r, c));
    out += (r ? "; " : "") + list_text(row);
  }
  return out + "]";
}

}  // namespace

std::vector<std::string> maths_comment(const ProblemIR& ir) {
  const Description& d = ir.description;
  const Model& m = d.model;
  std::vector<std::string> out;
  auto add = [&out](const std::string& line) { out.push_back(line); };
  add("Solver '" + d.name + "'" + (d.summary.empty() ? "" : ": " + d.summary));
  add("");
  add("States z = [" + names_text(m.states) + "], inputs u = [" + names_text(m.inputs) + "], parameters p = [" +
      names_text(m.parameters) + "]");
  for (const auto& c : m.constants) add("Constant " + c.name + " = " + round_trip(c.value) + "  (" + c.source_text + ")");
  if (ir.move_blocking) {
    std::string lengths;
    for (int b : d.blocks) lengths += (lengths.empty() ? "" : ", ") + std::to_string(b);
    add("Sampling time Ts = " + round_trip(m.sampling_time) + " s, prediction horizon Hp = " + std::to_string(ir.horizon) +
        ", move blocking with Nb = " + std::to_string(ir.control_horizon) + " blocks of [" + lengths + "] stages:");
    add("block b holds one input u_b over stages s_b .. s_{b+1} - 1 (s_0 = 0, s_Nb = Hp), so u_i = u_b for i in block b");
  } else {
    add("Sampling time Ts = " + round_trip(m.sampling_time) + " s, prediction horizon Hp = " + std::to_string(ir.horizon) +
        ", control horizon Hc = " + std::to_string(ir.control_horizon));
  }
  if (!ir.uniform_stages) {
    std::string blocks;
    for (std::size_t i = 0; i < ir.stage_durations.size();) {
      std::size_t end = i;
      while (end < ir.stage_durations.size() && ir.stage_durations[end] == ir.stage_durations[i]) ++end;
      blocks += (blocks.empty() ? "" : ", ") + std::to_string(end - i) + " x " + round_trip(ir.stage_durations[i]) + " s";
      i = end;
    }
    add("Stage durations dt_i: " + blocks + "; stage i is discretised with step dt_i, its costs are");
    add(ir.move_blocking ? "weighted by dt_i / Ts and the rate limit between u_{b-1} and u_b is scaled by dt_{s_b - 1} / Ts (dt_{-1} = Ts)"
                         : "weighted by dt_i / Ts and the rate limit between u_{j-1} and u_j is scaled by dt_{j-1} / Ts (dt_{-1} = Ts)");
  }
  add("");
  if (ir.is_linear()) {
    add("Model (given per stage at solve time): z_{i+1} = A_i z_i + B_i u_i + c_i");
  } else {
    add("Model dz/dt = f(z, u, p):");
    for (const auto& eq : m.dynamics) add("  d" + m.states[static_cast<std::size_t>(eq.state)] + "/dt = " + eq.expression);
    add(m.discretization == Discretization::kEuler ? "Discretised by explicit Euler: g(z, u, p) = z + Ts f(z, u, p)"
                                                   : "Discretised by classic Runge-Kutta 4: g(z, u, p) = z + Ts/6 (k1 + 2 k2 + 2 k3 + k4)");
  }
  add("");
  if (d.solver.linearizes_at_point()) {
    const bool shifted = d.solver.linearization == Linearization::kShifted;
    add(std::string("Linearised at a point (zbar_i, ubar_i): ") +
        (shifted ? "the previous solution shifted by one stage (real-time iteration; the last stage"
                 : "the references (zref_i, uref_i) first,"));
    if (shifted) add("repeated), or the references on the first solve, after reset() and after a solve that was not optimal;");
    if (d.solver.sqp_iterations > 1)
      add("then " + std::to_string(d.solver.sqp_iterations - 1) + " more time(s) at the last QP solution within the same solve (SQP iterations);");
    add("with dz_i = z_i - zref_i and du_i = u_i - uref_i:");
    add("  dz_{i+1} = A_i dz_i + B_i du_i + c_i,   A_i = dg/dz, B_i = dg/du at (zbar_i, ubar_i, p_i),");
    add("  c_i = g(zbar_i, ubar_i, p_i) - zref_{i+1} - A_i (zbar_i - zref_i) - B_i (ubar_i - uref_i)");
  } else {
    add("Linearised at the references, with dz_i = z_i - zref_i and du_i = u_i - uref_i:");
    add("  dz_{i+1} = A_i dz_i + B_i du_i + c_i,   A_i = dg/dz, B_i = dg/du at (zref_i, uref_i, p_i),");
    add("  c_i = g(zref_i, uref_i, p_i) - zref_{i+1}  (exact for references that are not dynamically consistent)");
  }
  add("");
  add("MPC problem solved every sampling period:");
  std::string cost = "  minimise  sum_{i=1}^{Hp-1} dz_i' Q dz_i + dz_Hp' P dz_Hp + sum_{i=0}^{Hp-1} du_i' R du_i";
  if (!ir.slacks.empty()) cost += " + sum_k (rho_k s_k + q_k s_k^2)";
  if (ir.soft_rows) cost += " + sum_rows rho_r v_r";
  add(cost);
  if (d.S.size > 0 && ir.move_blocking) {
    add(d.S_first_step == FirstStep::kFree ? "            + sum_{b=1}^{Nb-1} (u_b - u_{b-1})' S (u_b - u_{b-1})  (no change within a block)"
                                           : "            + sum_{b=0}^{Nb-1} (u_b - u_{b-1})' S (u_b - u_{b-1}),  u_{-1} = u_prev  (no change within a block)");
  } else if (d.S.size > 0) {
    add(d.S_first_step == FirstStep::kFree ? "            + sum_{j=1}^{Hc-1} (u_j - u_{j-1})' S (u_j - u_{j-1})"
                                           : "            + sum_{j=0}^{Hc-1} (u_j - u_{j-1})' S (u_j - u_{j-1}),  u_{-1} = u_prev");
  }
  add(ir.move_blocking ? "  subject to  dz_0 = x0 - zref_0, the linearised dynamics, u_i = u_b for every stage i of block b,"
                       : "  subject to  dz_0 = x0 - zref_0, the linearised dynamics, u_i = u_{Hc-1} for i >= Hc,");
  const Constraints& c = d.constraints;
  for (const auto& b : c.input_bounds.limits) {
    add("    " + round_trip(b.lower) + " <= " + m.inputs[static_cast<std::size_t>(b.input)] + "_i <= " + round_trip(b.upper) +
        (c.input_bounds.soft ? "  (soft)" : ""));
  }
  for (const auto& r : c.input_rates.limits) {
    if (ir.move_blocking) {
      add("    |" + m.inputs[static_cast<std::size_t>(r.input)] + "_b - " + m.inputs[static_cast<std::size_t>(r.input)] +
          "_{b-1}| <= " + round_trip(r.per_step) + " per step at stage s_b, " +
          (c.rate_first_step == FirstStep::kFree   ? std::string("b = 1..Nb-1 (no row on u_0)")
           : c.rate_first_step == FirstStep::kSoft ? std::string("b = 0..Nb-1, with u_{-1} = u_prev (soft at b = 0)")
                                                   : std::string("b = 0..Nb-1, with u_{-1} = u_prev")) +
          (c.input_rates.soft ? "  (soft)" : ""));
      continue;
    }
    add("    |" + m.inputs[static_cast<std::size_t>(r.input)] + "_j - " + m.inputs[static_cast<std::size_t>(r.input)] +
        "_{j-1}| <= " + round_trip(r.per_step) + " per step, " +
        (c.rate_first_step == FirstStep::kFree   ? std::string("j = 1..Hc-1 (no row on u_0)")
         : c.rate_first_step == FirstStep::kSoft ? std::string("j = 0..Hc-1, with u_{-1} = u_prev (soft at j = 0)")
                                                 : std::string("j = 0..Hc-1, with u_{-1} = u_prev")) +
        (c.input_rates.soft ? "  (soft)" : ""));
  }
  for (const auto& t : c.tube.limits) {
    add("    |" + m.states[static_cast<std::size_t>(t.state)] + "_i - zref_i| <= " + round_trip(t.epsilon) + ", i = 1..Hp" +
        (c.tube.soft ? "  (soft)" : ""));
  }
  for (const auto& b : c.state_bounds.limits) {
    add("    " + round_trip(b.lower) + " <= " + m.states[static_cast<std::size_t>(b.state)] + "_i <= " + round_trip(b.upper) +
        ", i = 1..Hp" + (c.state_bounds.soft ? "  (soft)" : ""));
  }
  const auto row_text = [&](const GeneralRow& r, const std::string& stage) {
    std::string text;
    for (int s : r.states) text += (text.empty() ? "" : " + ") + ("C[" + r.name + "][" + m.states[static_cast<std::size_t>(s)] + "] " + m.states[static_cast<std::size_t>(s)] + "_" + stage);
    for (int q : r.inputs) text += (text.empty() ? "" : " + ") + ("D[" + r.name + "][" + m.inputs[static_cast<std::size_t>(q)] + "] " + m.inputs[static_cast<std::size_t>(q)] + "_" + stage);
    return text;
  };
  for (const auto& r : c.general.rows) {
    add("    lower_i <= " + row_text(r, "i") + " <= upper_i, i = " + (r.inputs.empty() ? "1" : "0") +
        "..Hp-1, coefficients and bounds from Input::general_*" + (c.general.soft ? "  (soft)" : ""));
  }
  for (const auto& b : c.terminal_bounds.limits) {
    add("    " + round_trip(b.lower) + " <= " + m.states[static_cast<std::size_t>(b.state)] + "_Hp <= " + round_trip(b.upper) +
        (c.terminal_bounds.soft ? "  (soft)" : ""));
  }
  for (const auto& r : c.terminal_general.rows) {
    add("    lower <= " + row_text(r, "Hp") + " <= upper, from Input::terminal_*" + (c.terminal_general.soft ? "  (soft)" : ""));
  }
  for (int s : c.terminal_equality.states) {
    add("    " + m.states[static_cast<std::size_t>(s)] + "_Hp = " +
        (c.terminal_equality.to_reference ? "zref_Hp" : "Input::terminal_target") + "[" + m.states[static_cast<std::size_t>(s)] + "]" +
        (c.terminal_equality.soft ? "  (soft)" : ""));
  }
  for (std::size_t k = 0; k < ir.slacks.size(); ++k) {
    add("    soft set " + ir.slacks[k].constraint_set + ": every row relaxed by s_" + std::to_string(k) + " >= 0, rho = " +
        round_trip(ir.slacks[k].linear_weight) + ", q = " + round_trip(ir.slacks[k].quadratic_weight));
  }
  for (const auto& s : ir.soft_sets) {
    if (s.slack >= 0) continue;
    add("    soft set " + s.constraint_set + " (per row): each row side costs rho v_r for its own violation v_r >= 0, rho = " +
        round_trip(s.linear_weight) + " (in the QP's dual: no slack variable)");
  }
  add("  Q = " + weight_text(d.Q) + ", R = " + weight_text(d.R) + ", P = " + weight_text(d.P) +
      (d.S.size > 0 ? ", S = " + weight_text(d.S) : ""));
  if (d.has_runtime_data()) {
    add("  Given at solve time in Input::data (RuntimeData; the values above are its defaults, default_data()):");
    std::string fields;
    const auto kind = [](RuntimeKind k) { return k == RuntimeKind::kStage ? " (per stage)" : " (one for the horizon)"; };
    for (const auto& [name, w] : {std::pair<const char*, const WeightMatrix*>{"Q", &d.Q}, {"R", &d.R}, {"P", &d.P}, {"S", &d.S}}) {
      if (w->size > 0 && w->runtime != RuntimeKind::kLiteral) fields += std::string(fields.empty() ? "" : ", ") + name + kind(w->runtime);
    }
    const auto set = [&](const char* name, const auto& s) {
      if (!s.empty() && s.runtime != RuntimeKind::kLiteral) fields += std::string(fields.empty() ? "" : ", ") + name + kind(s.runtime);
      if (s.soft && s.soft_runtime) fields += std::string(fields.empty() ? "" : ", ") + name + "_soft";
    };
    set("input_bounds", c.input_bounds);
    set("input_rates", c.input_rates);
    set("tube", c.tube);
    set("state_bounds", c.state_bounds);
    add("    " + fields);
  }
  if (d.terminal_riccati_stages > 0) {
    add("  The terminal weight is not P itself but P_Hp, the cost-to-go of " + std::to_string(d.terminal_riccati_stages) +
        " further stages of the last stage's");
    add("  linearisation (A, B) = (A_{Hp-1}, B_{Hp-1}) under unconstrained LQ control, computed every solve by");
    add("  P <- w Q + A'PA - A'PB (w R + B'PB)^-1 B'PA from P, with w = dt_{Hp-1} / Ts");
  }
  add("");
  if (d.solver.method == QpMethod::kRiccatiInteriorPoint) {
    add("Kept stage-wise (solver.method: riccati_interior_point): stage k's variables du_k = u_k - uref_k and x_k = z_k - zref_k");
    add("(with p_k = u_{k-1}, p_0 = u_prev, appended when a rate row, the input-change cost or a held input needs it), the");
    add("dynamics as equalities, each row on one stage, solved by a Mehrotra predictor-corrector interior-point method whose");
    add("Newton steps are backward Riccati recursions over the stages: O(Hp) time and memory, no warm start.");
    return out;
  }
  if (ir.move_blocking) {
    add("Condensed into a dense QP in x = [s; w_0 .. w_{Nb-1}], w_b = u_b - uref_b (n = " + std::to_string(ir.num_variables) +
        ", m = " + std::to_string(ir.num_constraints) + " rows;");
    add("uref_b is stage b's reference, a fixed offset like any other, which keeps the rows' formulas of the unblocked layout):");
  } else {
    add("Condensed into a dense QP in x = [s; w_0 .. w_{Hc-1}], w_j = u_j - uref_j (n = " + std::to_string(ir.num_variables) +
        ", m = " + std::to_string(ir.num_constraints) + " rows):");
  }
  add("  minimise 1/2 x'Hx + f'x  subject to  lbA <= A x <= ubA,  lb <= x <= ub;");
  add("  the MPC cost is the QP objective plus a constant (Info::objective reports the MPC cost).");
  add("Solved by a Goldfarb-Idnani dual active-set method, warm-started from the previous active set.");
  if (d.R_singular) {
    add(std::string("R is only semidefinite, so H may be singular: if it is, the QP is solved with H + eps I, eps = ") +
        (d.solver.precision == Precision::kFloat ? "1e-3" : "1e-8") + " max_i H_ii,");
    add("and refined by proximal-point steps until x stops moving (Info::hessian_singular, Info::proximal_steps);");
    add("if a Cholesky factorisation finds no curvature below eps / 10, the QP is solved as it stands.");
  }
  return out;
}

}  // namespace mpcgen
