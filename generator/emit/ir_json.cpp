#include "emit/ir_json.h"

#include <cstdint>
#include <cstdio>

#include "emit/storage.h"
#include "version.h"

namespace mpcgen {
namespace {

using Json = nlohmann::ordered_json;

const char* kind_name(EntryKind kind) {
  switch (kind) {
    case EntryKind::kZero: return "zero";
    case EntryKind::kOne: return "one";
    case EntryKind::kConstant: return "constant";
    case EntryKind::kVariable: return "variable";
  }
  return "?";
}

Json structure(const JacobianStructure& J) {
  Json rows = Json::array();
  for (int r = 0; r < J.rows; ++r) {
    Json row = Json::array();
    for (int c = 0; c < J.cols; ++c) {
      const JacobianEntry& e = J.at(r, c);
      Json entry = {{"kind", kind_name(e.kind)}};
      if (e.kind == EntryKind::kConstant) entry["value"] = e.constant;
      // Expressions are not printed here: GiNaC's own printing order varies between runs
      // (its hashes are seeded from addresses); the emitted .cpp has them, deterministically.
      if (e.kind == EntryKind::kVariable) entry["slot"] = e.value_index;
      row.push_back(entry);
    }
    rows.push_back(row);
  }
  return {{"rows", J.rows}, {"cols", J.cols}, {"variable_entries", J.num_variable}, {"entries", rows}};
}

Json weight(const WeightMatrix& W) {
  Json rows = Json::array();
  for (int r = 0; r < W.size; ++r) {
    Json row = Json::array();
    for (int c = 0; c < W.size; ++c) row.push_back(W.at(r, c));
    rows.push_back(row);
  }
  return {{"diagonal", W.diagonal}, {"matrix", rows}};
}

}  // namespace

Json ir_to_json(const ProblemIR& ir) {
  const Description& d = ir.description;
  Json j;
  j["format"] = "mpcgen-ir-1";
  j["generator_version"] = kMpcgenVersion;
  j["name"] = d.name;
  j["description_file"] = d.file_name;
  j["summary"] = d.summary;
  j["dimensions"] = {{"states", ir.nx}, {"inputs", ir.nu}, {"parameters", ir.np}, {"horizon", ir.horizon},
                     {"control_horizon", ir.control_horizon}, {"variables", ir.num_variables},
                     {"constraints", ir.num_constraints}, {"slacks", ir.slacks.size()}};
  if (ir.move_blocking) j["dimensions"]["blocks"] = d.blocks;
  j["states"] = d.model.states;
  j["inputs"] = d.model.inputs;
  j["parameters"] = d.model.parameters;
  Json constants = Json::array();
  for (const auto& c : d.model.constants) constants.push_back({{"name", c.name}, {"value", c.value}, {"as_written", c.source_text}});
  j["constants"] = constants;
  Json model = {{"type", ir.is_linear() ? "linear" : "nonlinear"}, {"sampling_time", ir.sampling_time}};
  if (!ir.uniform_stages) model["stage_durations"] = ir.stage_durations;
  if (!ir.is_linear()) {
    model["discretization"] = d.model.discretization == Discretization::kEuler ? "euler" : "rk4";
    Json dynamics = Json::object();
    for (const auto& eq : d.model.dynamics) dynamics[d.model.states[static_cast<std::size_t>(eq.state)]] = eq.expression;
    model["dynamics"] = dynamics;
  }
  j["model"] = model;
  j["jacobian_A"] = structure(ir.A);
  j["jacobian_B"] = structure(ir.B);
  j["cost"] = {{"Q", weight(d.Q)}, {"R", weight(d.R)}, {"P", weight(d.P)}};
  if (d.terminal_riccati_stages > 0) j["cost"]["terminal_riccati_stages"] = d.terminal_riccati_stages;
  if (d.R_singular) j["cost"]["R_singular"] = true;  // the QP is regularised (only when set, like S)
  if (d.S.size > 0) {  // only when present, so that the manifests of problems without it keep their hash
    j["cost"]["S"] = weight(d.S);
    j["cost"]["S_first_step"] = d.S_first_step == FirstStep::kFree ? "free" : "applied";
  }
  if (d.has_runtime_data()) {  // only when present, so that literal problems keep their hash
    const Constraints& c = d.constraints;
    const auto kind = [](RuntimeKind k) { return k == RuntimeKind::kHorizon ? "horizon" : k == RuntimeKind::kStage ? "stage" : "literal"; };
    Json runtime = Json::object();
    for (const auto& [name, w] : {std::pair<const char*, const WeightMatrix*>{"Q", &d.Q}, {"R", &d.R}, {"P", &d.P}, {"S", &d.S}}) {
      if (w->size > 0 && w->runtime != RuntimeKind::kLiteral) runtime[name] = kind(w->runtime);
    }
    const auto set = [&](const char* name, const auto& s) {
      if (!s.empty() && s.runtime != RuntimeKind::kLiteral) runtime[name] = kind(s.runtime);
      if (s.soft && s.soft_runtime) runtime[std::string(name) + "_soft"] = "horizon";
    };
    set("input_bounds", c.input_bounds);
    set("input_rates", c.input_rates);
    set("tube", c.tube);
    set("state_bounds", c.state_bounds);
    j["runtime_data"] = runtime;
  }
  Json slacks = Json::array();
  for (const auto& s : ir.slacks) slacks.push_back({{"set", s.constraint_set}, {"linear_weight", s.linear_weight}, {"quadratic_weight", s.quadratic_weight}});
  auto input_row_list = [&](const std::vector<InputRowSpec>& rows) {
    Json list = Json::array();
    for (const auto& r : rows) {
      list.push_back({{"kind", r.is_rate ? "rate" : "bound"}, {"input", d.model.inputs[static_cast<std::size_t>(r.input)]},
                      {"lower", r.lower}, {"upper", r.upper}, {"slack", r.slack}, {"local_row", r.local_row}});
      if (ir.soft_rows) list.back()["soft_set"] = r.soft_set;  // only then, so other manifests keep their hash
    }
    return list;
  };
  const Json input_rows = input_row_list(ir.input_rows);
  Json state_rows = Json::array();
  for (const auto& r : ir.state_rows) {
    state_rows.push_back({{"kind", r.relative_to_reference ? "tube" : "bound"}, {"state", d.model.states[static_cast<std::size_t>(r.state)]},
                          {"lower", r.lower}, {"upper", r.upper}, {"slack", r.slack}, {"local_row", r.local_row}});
    if (ir.soft_rows) state_rows.back()["soft_set"] = r.soft_set;
  }
  j["qp_layout"] = {{"slacks", slacks},
                    {"input_box_lower", ir.input_lower},
                    {"input_box_upper", ir.input_upper},
                    {"input_rows", input_rows},
                    {"input_rows_per_step", ir.input_rows_per_stage},
                    {"input_rows_offset", ir.input_rows_offset},
                    {"state_rows", state_rows},
                    {"state_rows_per_stage", ir.state_rows_per_stage},
                    {"state_rows_offset", ir.state_rows_offset}};
  if (ir.soft_rows) {  // Solution::slack's sets; each shared (its slack variable) or per row
    Json sets = Json::array();
    for (const auto& s : ir.soft_sets) {
      sets.push_back({{"set", s.constraint_set}, {"per_row", s.slack < 0}, {"slack", s.slack}, {"linear_weight", s.linear_weight},
                      {"quadratic_weight", s.quadratic_weight}});
    }
    j["qp_layout"]["soft_sets"] = sets;
  }
  if (ir.distinct_first_step) {  // step 0's rows, then steps 1..Hc-1 at input_rows_offset + first_step_rows_count
    j["qp_layout"]["first_step"] = d.constraints.rate_first_step == FirstStep::kFree ? "free" : "soft";
    j["qp_layout"]["first_step_rows"] = input_row_list(ir.first_step_rows);
    j["qp_layout"]["first_step_rows_count"] = ir.first_step_rows_count;
  }
  if (ir.has_general() || ir.has_terminal()) {  // only when present, so that other manifests keep their hash
    auto names = [](const std::vector<int>& indices, const std::vector<std::string>& all) {
      Json list = Json::array();
      for (int k : indices) list.push_back(all[static_cast<std::size_t>(k)]);
      return list;
    };
    auto general_set = [&](const GeneralConstraints& g) {
      Json rows = Json::array();
      for (const auto& r : g.rows) {
        rows.push_back({{"name", r.name}, {"states", names(r.states, d.model.states)}, {"inputs", names(r.inputs, d.model.inputs)},
                        {"default_lower", r.lower}, {"default_upper", r.upper}});
      }
      return rows;
    };
    j["qp_layout"]["general_rows"] = general_set(d.constraints.general);
    j["qp_layout"]["general_rows_offset"] = ir.general_rows_offset;
    j["qp_layout"]["general_first_rows_count"] = ir.general_first_rows_count;
    j["qp_layout"]["general_rows_per_stage"] = ir.general_rows_per_stage;
    Json terminal = Json::array();
    for (const auto& r : ir.terminal_rows) {
      Json row = {{"kind", r.kind == TerminalKind::kBound ? "bound" : r.kind == TerminalKind::kGeneral ? "general" : "equality"},
                  {"slack", r.slack}, {"local_row", r.local_row}};
      if (ir.soft_rows) row["soft_set"] = r.soft_set;
      if (r.kind == TerminalKind::kBound) {
        row["state"] = d.model.states[static_cast<std::size_t>(r.state)];
        row["lower"] = r.lower;
        row["upper"] = r.upper;
      } else if (r.kind == TerminalKind::kEquality) {
        row["state"] = d.model.states[static_cast<std::size_t>(r.state)];
        row["target"] = d.constraints.terminal_equality.to_reference ? "reference" : "input";
      } else {
        row["row"] = d.constraints.terminal_general.rows[static_cast<std::size_t>(r.general)].name;
      }
      terminal.push_back(row);
    }
    j["qp_layout"]["terminal_general_rows"] = general_set(d.constraints.terminal_general);
    j["qp_layout"]["terminal_rows"] = terminal;
    j["qp_layout"]["terminal_rows_offset"] = ir.terminal_rows_offset;
  }
  j["solver"] = {{"tolerance", d.solver.tolerance}, {"max_iterations", d.solver.max_iterations},
                 {"warm_start", d.solver.warm_start},
                 {"precision", d.solver.precision == Precision::kDouble ? "double" : "float"}};
  if (d.solver.shift_warm_start) j["solver"]["warm_start"] = "shifted";  // only then: other IRs keep their hash
  if (d.solver.steepest_edge) j["solver"]["steepest_edge"] = true;     // likewise
  // Only when not the default, so the IR (and its hash) of a reference-linearised solver is unchanged.
  if (d.solver.linearizes_at_point()) {
    j["solver"]["linearization"] = d.solver.linearization == Linearization::kShifted ? "shifted" : "reference";
    j["solver"]["sqp_iterations"] = d.solver.sqp_iterations;
  }
  if (d.solver.method == QpMethod::kRiccatiInteriorPoint) {
    j["solver"]["method"] = "riccati_interior_point";
    // The storage model counts the condensed QP's layout; a stage-wise solver's Workspace is
    // measured by sizeof (mpcbench --horizon-sweep) instead.
    return j;
  }
  // The static part of the footprint follows from the description; the stack of solve(), the
  // .text bytes and the compile time depend on the compiler and are measured by mpcbench.
  const SolverStorage storage = solver_storage(ir);
  j["footprint"] = {{"workspace_bytes", storage.workspace_bytes},
                    {"scalar_bytes", storage.scalar_bytes},
                    {"hessian_values", storage.hessian_values},
                    {"row_values", storage.row_values},
                    {"j_values", storage.j_values},
                    {"r_values", storage.r_values},
                    {"measured_by", "mpcbench (stack of solve(), .text bytes, compile time)"}};
  return j;
}

std::string ir_hash(const Json& ir_json) {
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a: tiny, stable, no dependency
  for (const unsigned char c : ir_json.dump()) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx", static_cast<unsigned long long>(hash));
  return text;
}

}  // namespace mpcgen
