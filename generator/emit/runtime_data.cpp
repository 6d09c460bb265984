#include "emit/runtime_data.h"

#include "emit/number_format.h"

namespace mpcgen {
namespace {

bool is_runtime(RuntimeKind kind) { return kind != RuntimeKind::kLiteral; }
bool per_stage(RuntimeKind kind) { return kind == RuntimeKind::kStage; }

std::string join_words(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

// A weight field: its name, what it weights and over which stages it is indexed.
struct WeightField {
  const char* name;
  const WeightMatrix* weight;
  const char* stages;        // "kHorizon" or "kControlHorizon"; unused for one value
  const char* size;          // "kNumStates" or "kNumInputs"
  int first_stage;           // the first stage whose entry is used (checked)
  bool definite;             // must be positive definite (R of a solver emitted for definite R)
  const char* meaning;
};

std::vector<WeightField> weight_fields(const ProblemIR& ir) {
  const Description& d = ir.description;
  std::vector<WeightField> fields = {
      {"Q", &d.Q, "kHorizon", "kNumStates", 1, false, "stage state weight Q_i, i = 1..Hp-1 (entry 0 unused)"},
      {"R", &d.R, "kHorizon", "kNumInputs", 0, !d.R_singular, "input weight R_i, i = 0..Hp-1"},
      {"P", &d.P, "", "kNumStates", 0, false, "terminal state weight P"},
      {"S", &d.S, "kControlHorizon", "kNumInputs", 0, false,
       ir.move_blocking ? "input-change weight S_b on u_b - u_{b-1} between blocks, b = 0..Nb-1"
                        : "input-change weight S_j on u_j - u_{j-1}, j = 0..Hc-1"},
  };
  std::vector<WeightField> runtime;
  for (const auto& f : fields) {
    if (f.weight->size > 0 && is_runtime(f.weight->runtime)) runtime.push_back(f);
  }
  return runtime;
}

// A constraint set with run-time limits.
struct LimitSet {
  const char* field;
  const char* type;
  const char* stages;  // array length when per stage
  int first_stage;     // first entry used
  bool interval;       // [lower, upper] per entry, else one non-negative limit
  RuntimeKind runtime;
  std::vector<std::string> names;
  std::vector<double> lower, upper;  // defaults (upper only for a limit)
  std::string meaning;
};

std::vector<LimitSet> limit_sets(const ProblemIR& ir) {
  const Description& d = ir.description;
  const Constraints& c = d.constraints;
  std::vector<LimitSet> sets;
  if (!c.input_bounds.empty() && is_runtime(c.input_bounds.runtime)) {
    LimitSet s{"input_bounds", "InputBoundLimits", "kControlHorizon", 0, true, c.input_bounds.runtime, {}, {}, {},
               ir.move_blocking ? "lower <= u_b <= upper [SI], per block b = 0..Nb-1" : "lower <= u_j <= upper [SI], j = 0..Hc-1"};
    for (const auto& b : c.input_bounds.limits) {
      s.names.push_back(d.model.inputs[static_cast<std::size_t>(b.input)]);
      s.lower.push_back(b.lower);
      s.upper.push_back(b.upper);
    }
    sets.push_back(s);
  }
  if (!c.input_rates.empty() && is_runtime(c.input_rates.runtime)) {
    LimitSet s{"input_rates", "InputRateLimits", "kControlHorizon", 0, false, c.input_rates.runtime, {}, {}, {},
               ir.move_blocking ? (c.rate_unit == 1 ? "|u_b - u_{b-1}| <= limit per step, between blocks b = 0..Nb-1"
                                                    : "|u_b - u_{b-1}| <= limit * Ts, the limit per second [SI/s], between blocks b = 0..Nb-1")
               : c.rate_unit == 1 ? "|u_j - u_{j-1}| <= limit per step, j = 0..Hc-1"
                                  : "|u_j - u_{j-1}| <= limit * Ts, the limit per second [SI/s], j = 0..Hc-1"};
    for (const auto& r : c.input_rates.limits) {
      s.names.push_back(d.model.inputs[static_cast<std::size_t>(r.input)]);
      s.lower.push_back(0);
      s.upper.push_back(r.as_written);
    }
    sets.push_back(s);
  }
  if (!c.tube.empty() && is_runtime(c.tube.runtime)) {
    LimitSet s{"tube", "TubeLimits", "kHorizon + 1", 1, false, c.tube.runtime, {}, {}, {},
               "|z_i - zref_i| <= half-width [SI], i = 1..Hp (entry 0 unused)"};
    for (const auto& t : c.tube.limits) {
      s.names.push_back(d.model.states[static_cast<std::size_t>(t.state)]);
      s.lower.push_back(0);
      s.upper.push_back(t.epsilon);
    }
    sets.push_back(s);
  }
  if (!c.state_bounds.empty() && is_runtime(c.state_bounds.runtime)) {
    LimitSet s{"state_bounds", "StateBoundLimits", "kHorizon + 1", 1, true, c.state_bounds.runtime, {}, {}, {},
               "lower <= z_i <= upper [SI], i = 1..Hp (entry 0 unused)"};
    for (const auto& b : c.state_bounds.limits) {
      s.names.push_back(d.model.states[static_cast<std::size_t>(b.state)]);
      s.lower.push_back(b.lower);
      s.upper.push_back(b.upper);
    }
    sets.push_back(s);
  }
  return sets;
}

struct PenaltyField {
  std::string field;
  SoftPenalty defaults;
};

std::vector<PenaltyField> penalty_fields(const ProblemIR& ir) {
  const Constraints& c = ir.description.constraints;
  std::vector<PenaltyField> out;
  const auto add = [&out](const char* name, const auto& set) {
    if (set.soft && set.soft_runtime) out.push_back({std::string(name) + "_soft", *set.soft});
  };
  add("input_bounds", c.input_bounds);
  add("input_rates", c.input_rates);
  add("tube", c.tube);
  add("state_bounds", c.state_bounds);
  return out;
}

// "in.data.tube" or "in.data.tube[i]".
std::string field_access(const char* field, RuntimeKind kind, const char* stage) {
  return std::string("in.data.") + field + (per_stage(kind) ? std::string("[") + stage + "]" : "");
}

const char* stage_loop_bound(const char* stages) { return stages; }

}  // namespace

RuntimeDataCode runtime_data_code(const ProblemIR& ir) {
  const Description& d = ir.description;
  const Precision precision = d.solver.precision;
  const auto literal = [precision](double v) { return cpp_literal(v, precision); };
  RuntimeDataCode code;
  const auto weights = weight_fields(ir);
  const auto sets = limit_sets(ir);
  const auto penalties = penalty_fields(ir);
  if (weights.empty() && sets.empty() && penalties.empty()) {
    code.types.push_back("// Every weight and limit of this solver is literal (folded into the code): no run-time data.");
    code.types.push_back("struct RuntimeData {};");
    return code;
  }
  bool intervals = false;
  for (const auto& s : sets) intervals = intervals || s.interval;
  if (intervals) code.types.push_back("struct Interval { Scalar lower; Scalar upper; };");
  for (const auto& s : sets) {
    std::string members;
    for (const auto& n : s.names) members += " " + std::string(s.interval ? "Interval " : "Scalar ") + n + ";";
    code.types.push_back("struct " + std::string(s.type) + " {" + members + " };  // " + s.meaning);
  }
  if (!penalties.empty()) {
    code.types.push_back("// rho s + q s^2 on a shared slack s (rho >= 0, q > 0), or rho v on each row side's violation v of a");
    code.types.push_back("// set soft per row (rho > 0, q = 0: exact L1).");
    code.types.push_back("struct SoftPenalty { Scalar weight; Scalar quadratic_weight; };");
  }
  code.types.push_back("// The problem data given at solve time (the description's 'runtime' keys), in SI units;");
  code.types.push_back("// default_data() fills the description's values. Weights are indexed by state:: / input::");
  code.types.push_back("// (diagonal: W[k] is W_kk; full: W[r][c], symmetric); limits are named by state or input.");
  code.types.push_back("struct RuntimeData {");
  for (const auto& w : weights) {
    const std::string stage = per_stage(w.weight->runtime) ? std::string("[") + w.stages + "]" : "";
    const std::string shape = w.weight->diagonal ? std::string("[") + w.size + "]" : std::string("[") + w.size + "][" + w.size + "]";
    code.types.push_back(std::string("  Scalar ") + w.name + stage + shape + ";  // " + w.meaning +
                         (w.weight->diagonal ? ", its diagonal" : "") +
                         (w.definite ? "; positive definite" : "; positive semidefinite"));
    // Defaults.
    const std::string index = per_stage(w.weight->runtime) ? "[i]" : "";
    if (per_stage(w.weight->runtime)) code.defaults.push_back(std::string("for (int i = 0; i < ") + w.stages + "; ++i) {");
    const std::string indent = per_stage(w.weight->runtime) ? "  " : "";
    for (int r = 0; r < w.weight->size; ++r) {
      if (w.weight->diagonal) {
        code.defaults.push_back(indent + "data." + w.name + index + "[" + std::to_string(r) + "] = " + literal(w.weight->at(r, r)) + ";");
        continue;
      }
      for (int c = 0; c < w.weight->size; ++c) {
        code.defaults.push_back(indent + "data." + w.name + index + "[" + std::to_string(r) + "][" + std::to_string(c) +
                                "] = " + literal(w.weight->at(r, c)) + ";");
      }
    }
    if (per_stage(w.weight->runtime)) code.defaults.push_back("}");
    const int per = w.weight->diagonal ? w.weight->size : w.weight->size * w.weight->size;
    code.fields.push_back(std::string("{\"") + w.name + "\", static_cast<int>(offsetof(RuntimeData, " + w.name +
                          ") / sizeof(Scalar)), " + (per_stage(w.weight->runtime) ? w.stages : "1") + ", " +
                          std::to_string(per) + ", \"" + (w.weight->diagonal ? "diagonal" : "row-major") + "\"},");
  }
  for (const auto& s : sets) {
    const std::string stage = per_stage(s.runtime) ? std::string("[") + s.stages + "]" : "";
    code.types.push_back(std::string("  ") + s.type + " " + s.field + stage + ";");
    const std::string index = per_stage(s.runtime) ? "[i]" : "";
    if (per_stage(s.runtime)) code.defaults.push_back(std::string("for (int i = 0; i < ") + s.stages + "; ++i) {");
    const std::string indent = per_stage(s.runtime) ? "  " : "";
    std::vector<std::string> members;
    for (std::size_t k = 0; k < s.names.size(); ++k) {
      const std::string target = indent + "data." + s.field + index + "." + s.names[k];
      if (s.interval) {
        code.defaults.push_back(target + " = {" + literal(s.lower[k]) + ", " + literal(s.upper[k]) + "};");
        members.push_back(s.names[k] + ".lower");
        members.push_back(s.names[k] + ".upper");
      } else {
        code.defaults.push_back(target + " = " + literal(s.upper[k]) + ";");
        members.push_back(s.names[k]);
      }
    }
    if (per_stage(s.runtime)) code.defaults.push_back("}");
    code.fields.push_back(std::string("{\"") + s.field + "\", static_cast<int>(offsetof(RuntimeData, " + s.field +
                          ") / sizeof(Scalar)), " + (per_stage(s.runtime) ? s.stages : "1") + ", " +
                          std::to_string(members.size()) + ", \"" + join_words(members) + "\"},");
  }
  for (const auto& p : penalties) {
    code.types.push_back("  SoftPenalty " + p.field + (p.defaults.shared ? ";  // of the set's shared slack" : ";  // of each row of the set (per row)"));
    code.defaults.push_back("data." + p.field + " = {" + literal(p.defaults.linear_weight) + ", " +
                            literal(p.defaults.quadratic_weight) + "};");
    code.fields.push_back("{\"" + p.field + "\", static_cast<int>(offsetof(RuntimeData, " + p.field +
                          ") / sizeof(Scalar)), 1, 2, \"weight quadratic_weight\"},");
  }
  code.types.push_back("};");
  return code;
}

std::vector<Kernel> runtime_data_kernels(const ProblemIR& ir) {
  std::vector<Kernel> kernels;
  const auto weights = weight_fields(ir);
  const auto sets = limit_sets(ir);
  const auto penalties = penalty_fields(ir);
  if (weights.empty() && sets.empty() && penalties.empty()) return kernels;
  for (const auto& w : weights) {
    const int n = w.weight->size;
    Kernel apply{std::string("y = ") + w.name + " x with the run-time " + w.name + " (w: its diagonal, or the matrix row by row)",
                 std::string("inline void apply_") + w.name + "(const Scalar* w, const Scalar* x, Scalar* y)", {}};
    for (int r = 0; r < n; ++r) {
      std::string sum;
      if (w.weight->diagonal) {
        sum = "w[" + std::to_string(r) + "] * x[" + std::to_string(r) + "]";
      } else {
        for (int c = 0; c < n; ++c) {
          sum += (c ? " + " : "") + std::string("w[") + std::to_string(r * n + c) + "] * x[" + std::to_string(c) + "]";
        }
      }
      apply.lines.push_back("y[" + std::to_string(r) + "] = " + sum + ";");
    }
    kernels.push_back(apply);
    Kernel at{std::string("the run-time ") + w.name + " of a stage",
              std::string("inline const Scalar* ") + w.name + "_at(const Input& in, int stage)", {"(void)stage;"}};
    const std::string element = std::string("in.data.") + w.name + (per_stage(w.weight->runtime) ? "[stage]" : "");
    at.lines.push_back("return " + (w.weight->diagonal ? element : "&" + element + "[0][0]") + ";");
    kernels.push_back(at);
  }
  Kernel check{"the first reason the run-time data is invalid, or kNone",
               "InvalidInput check_data(const RuntimeData& data)", {"InvalidInput reason = InvalidInput::kNone;"}};
  for (const auto& w : weights) {
    const std::string test = std::string(w.weight->diagonal ? "check_diagonal" : "check_matrix") + "(data." + w.name +
                             (per_stage(w.weight->runtime) ? "[i]" : "") + ", " + (w.definite ? "true" : "false") + ")";
    if (per_stage(w.weight->runtime)) {
      check.lines.push_back("for (int i = " + std::to_string(w.first_stage) + "; i < " + w.stages + "; ++i) note(reason, " + test + ");");
    } else {
      check.lines.push_back("note(reason, " + test + ");");
    }
  }
  for (const auto& s : sets) {
    std::vector<std::string> tests;
    const std::string base = std::string("data.") + s.field + (per_stage(s.runtime) ? "[i]" : "");
    for (const auto& n : s.names) {
      tests.push_back(std::string(s.interval ? "check_interval(" : "check_limit(") + base + "." + n + ")");
    }
    if (per_stage(s.runtime)) check.lines.push_back("for (int i = " + std::to_string(s.first_stage) + "; i < " + stage_loop_bound(s.stages) + "; ++i) {");
    for (const auto& t : tests) check.lines.push_back(std::string(per_stage(s.runtime) ? "  " : "") + "note(reason, " + t + ");");
    if (per_stage(s.runtime)) check.lines.push_back("}");
  }
  for (const auto& p : penalties) check.lines.push_back("note(reason, check_penalty(data." + p.field + ", " + (p.defaults.shared ? "false" : "true") + "));");
  check.lines.push_back("return reason;");
  kernels.push_back(check);
  return kernels;
}

std::string box_limit(const ProblemIR& ir, int input, bool upper) {
  const Description& d = ir.description;
  const auto& set = d.constraints.input_bounds;
  if (!is_runtime(set.runtime)) {
    const double v = upper ? ir.input_upper[static_cast<std::size_t>(input)] : ir.input_lower[static_cast<std::size_t>(input)];
    return cpp_literal(v, d.solver.precision);
  }
  return field_access("input_bounds", set.runtime, "j") + "." + d.model.inputs[static_cast<std::size_t>(input)] +
         (upper ? ".upper" : ".lower");
}

std::string input_row_limit(const ProblemIR& ir, const InputRowSpec& spec, bool upper) {
  const Description& d = ir.description;
  const Precision precision = d.solver.precision;
  if (!spec.is_rate) {
    if (!is_runtime(d.constraints.input_bounds.runtime)) return cpp_literal(upper ? spec.upper : spec.lower, precision);
    return field_access("input_bounds", d.constraints.input_bounds.runtime, "j") + "." +
           d.model.inputs[static_cast<std::size_t>(spec.input)] + (upper ? ".upper" : ".lower");
  }
  const auto& rates = d.constraints.input_rates;
  if (!is_runtime(rates.runtime)) return cpp_literal(upper ? spec.upper : spec.lower, precision);
  std::string limit = field_access("input_rates", rates.runtime, "j") + "." + d.model.inputs[static_cast<std::size_t>(spec.input)];
  if (d.constraints.rate_unit != 1) limit = limit + " * " + cpp_literal(d.constraints.rate_unit, precision);
  return upper ? limit : "-(" + limit + ")";
}

std::string state_row_limit(const ProblemIR& ir, const StateRowSpec& spec, bool upper) {
  const Description& d = ir.description;
  const auto& set = spec.relative_to_reference ? d.constraints.tube.runtime : d.constraints.state_bounds.runtime;
  if (!is_runtime(set)) return cpp_literal(upper ? spec.upper : spec.lower, d.solver.precision);
  const std::string& name = d.model.states[static_cast<std::size_t>(spec.state)];
  if (spec.relative_to_reference) {
    const std::string limit = field_access("tube", set, "i") + "." + name;
    return upper ? limit : "-" + limit;
  }
  return field_access("state_bounds", set, "i") + "." + name + (upper ? ".upper" : ".lower");
}

std::string soft_penalty(const ProblemIR& ir, const std::string& constraint_set, double value, bool quadratic) {
  const Constraints& c = ir.description.constraints;
  const bool runtime = (constraint_set == "input_bounds" && c.input_bounds.soft_runtime) ||
                       (constraint_set == "input_rates" && c.input_rates.soft_runtime) ||
                       (constraint_set == "tube" && c.tube.soft_runtime) ||
                       (constraint_set == "state_bounds" && c.state_bounds.soft_runtime);
  if (!runtime) return cpp_literal(value, ir.description.solver.precision);
  return "in.data." + constraint_set + "_soft." + (quadratic ? "quadratic_weight" : "weight");
}

std::string slack_penalty(const ProblemIR& ir, int slack, bool quadratic) {
  const SlackVariable& s = ir.slacks[static_cast<std::size_t>(slack)];
  return soft_penalty(ir, s.constraint_set, quadratic ? s.quadratic_weight : s.linear_weight, quadratic);
}

}  // namespace mpcgen
