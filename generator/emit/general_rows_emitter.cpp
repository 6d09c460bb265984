#include "emit/general_rows_emitter.h"

#include "emit/number_format.h"

namespace mpcgen {
namespace {

std::string str(int v) { return std::to_string(v); }

class Writer {
 public:
  explicit Writer(const ProblemIR& ir) : ir_(ir), d_(ir.description), precision_(d_.solver.precision) {}

  GeneralRowsCode run() {
    GeneralRowsCode code;
    if (!ir_.has_general() && !ir_.has_terminal()) return code;
    tables(code.header_tables);
    fields(code.input_fields);
    visits(code.layout_visits);
    functions(code.functions);
    if (ir_.has_general()) {
      // Step k's column starts at its first stage (stage k without move blocking).
      code.column_at_step.push_back(ir_.move_blocking ? "general_row_coefficients(in, ws, q, first, k, u, col);"
                                                      : "general_row_coefficients(in, ws, q, k, k, u, col);");
      code.column_at_stage.push_back("general_row_coefficients(in, ws, q, i, k, u, col);");
      code.bounds.push_back("for (int i = 0; i < kHorizon; ++i) general_row_bounds(in, ws, q, i);");
    }
    if (ir_.has_terminal()) {
      code.column_at_end.push_back("terminal_row_coefficients(in, ws, q, col);");
      code.bounds.push_back("terminal_row_bounds(in, ws, q);");
    }
    checks(code.checks);
    defaults(code.defaults);
    return code;
  }

 private:
  const ProblemIR& ir_;
  const Description& d_;
  Precision precision_;

  const GeneralConstraints& general() const { return d_.constraints.general; }
  const GeneralConstraints& terminal_general() const { return d_.constraints.terminal_general; }
  bool terminal_target() const { return !d_.constraints.terminal_equality.empty() && !d_.constraints.terminal_equality.to_reference; }

  std::string bound_literal(double v) const {
    if (v <= -1e20) return "-kNoBound";
    if (v >= 1e20) return "kNoBound";
    return cpp_literal(v, precision_);
  }

  static std::string pattern_row(const std::vector<int>& columns, int size) {
    std::string out = "{";
    for (int c = 0; c < size; ++c) {
      bool on = false;
      for (int k : columns) on = on || k == c;
      out += std::string(c ? ", " : "") + (on ? "true" : "false");
    }
    return out + "}";
  }

  void tables(std::vector<std::string>& out) const {
    const auto set = [&](const GeneralConstraints& g, const std::string& count, const std::string& space,
                         const std::string& prefix, bool with_inputs) {
      if (g.empty()) return;
      out.push_back("constexpr int " + count + " = " + str(static_cast<int>(g.rows.size())) + ";");
      out.push_back("namespace " + space + " {");
      for (std::size_t k = 0; k < g.rows.size(); ++k) out.push_back("constexpr int " + g.rows[k].name + " = " + str(static_cast<int>(k)) + ";");
      out.push_back("}  // namespace " + space);
      out.push_back("// Which coefficients may be nonzero (the description's 'states'" + std::string(with_inputs ? " and 'inputs'" : "") +
                    "); solve() returns kInvalidInput for a nonzero entry outside them.");
      out.push_back("constexpr bool k" + prefix + "PatternC[" + count + "][kNumStates] = {");
      for (const auto& r : g.rows) out.push_back("    " + pattern_row(r.states, ir_.nx) + ",");
      out.push_back("};");
      if (!with_inputs) return;
      out.push_back("constexpr bool k" + prefix + "PatternD[" + count + "][kNumInputs] = {");
      for (const auto& r : g.rows) out.push_back("    " + pattern_row(r.inputs, ir_.nu) + ",");
      out.push_back("};");
    };
    set(general(), "kNumGeneralRows", "general_row", "General", true);
    set(terminal_general(), "kNumTerminalRows", "terminal_row", "Terminal", false);
  }

  void fields(std::vector<std::string>& out) const {
    if (!general().empty()) {
      out.push_back("// constraints.general: general_lower[i][r] <= C_i[r] z_i + D_i[r] u_i <= general_upper[i][r] for the");
      out.push_back("// stages i = 0 .. Hp-1 (r = general_row::<name>; at i = 0 only the rows with input columns apply,");
      out.push_back("// with z_0 = x0). SI units. A bound of magnitude >= 1e20 (or infinite) is no bound;");
      out.push_back("// fill_constraint_defaults() writes the description's bounds.");
      out.push_back("Scalar general_C[kHorizon][kNumGeneralRows][kNumStates];");
      out.push_back("Scalar general_D[kHorizon][kNumGeneralRows][kNumInputs];");
      out.push_back("Scalar general_lower[kHorizon][kNumGeneralRows];");
      out.push_back("Scalar general_upper[kHorizon][kNumGeneralRows];");
    }
    if (!terminal_general().empty()) {
      out.push_back("// constraints.terminal_general: terminal_lower[r] <= C[r] z_Hp <= terminal_upper[r], r = terminal_row::<name>.");
      out.push_back("Scalar terminal_C[kNumTerminalRows][kNumStates];");
      out.push_back("Scalar terminal_lower[kNumTerminalRows];");
      out.push_back("Scalar terminal_upper[kNumTerminalRows];");
    }
    if (terminal_target()) {
      out.push_back("// constraints.terminal_equality (target: input): z_Hp[s] = terminal_target[s] for its states.");
      out.push_back("Scalar terminal_target[kNumStates];");
    }
  }

  static const char* flag(bool b) { return b ? "true" : "false"; }

  void visits(std::vector<std::string>& out) const {
    if (ir_.has_general()) {
      out.push_back("{");
      out.push_back("  const int base = " + str(ir_.general_rows_offset) + ";  // stage 0: the general rows with input columns");
      out.push_back("  (void)base;");
      for (const auto& r : ir_.general_first_rows) {
        out.push_back("  visit(base + " + str(r.local_row) + ", general_row_span(0, false, true, " + str(r.slack) + "), " +
                      flag(r.slack >= 0) + ", -1);");
      }
      out.push_back("}");
      out.push_back("for (int i = 1; i < kHorizon; ++i) {");
      out.push_back("  const int base = " + str(ir_.general_rows_offset + ir_.general_first_rows_count) + " + (i - 1) * " +
                    str(ir_.general_rows_per_stage) + ";");
      // Stage 1's rows have no row one stage earlier: stage 0 keeps only the rows with input columns.
      out.push_back("  const int shifted_base = i > 1 ? base - " + str(ir_.general_rows_per_stage) + " : -1;");
      out.push_back("  (void)shifted_base;");
      for (const auto& r : ir_.general_rows) {
        out.push_back("  visit(base + " + str(r.local_row) + ", general_row_span(i, " + flag(!r.states.empty()) + ", " +
                      flag(!r.inputs.empty()) + ", " + str(r.slack) + "), " + flag(r.slack >= 0) +
                      ", shifted_base < 0 ? -1 : shifted_base + " + str(r.local_row) + ");");
      }
      out.push_back("}");
    }
    for (const auto& r : ir_.terminal_rows) {
      const std::string row = str(ir_.terminal_rows_offset + r.local_row);
      out.push_back("visit(" + row + ", state_row_span(kHorizon, " + str(r.slack) + "), " + flag(r.slack >= 0) + ", " + row +
                    ");  // on z_Hp, shifted to itself");
    }
  }

  // sum_s C[r][s] * z[s] over the structural nonzeros.
  static std::string product(const std::string& matrix, const std::vector<int>& columns, const std::string& vector) {
    std::string out;
    for (std::size_t k = 0; k < columns.size(); ++k) {
      out += (k ? " + " : "") + matrix + "[" + str(columns[k]) + "] * " + vector + "[" + str(columns[k]) + "]";
    }
    return out.empty() ? "Scalar(0)" : out;
  }

  void functions(std::vector<std::string>& out) const {
    if (ir_.has_general()) {
      out.push_back("// Column col = (step k, input u) of the general rows of stage i >= k: C_i column_i, nonzero once");
      out.push_back("// step k has moved the state (i > k), plus D_i e_u where step k drives stage i. Only the");
      out.push_back("// declared nonzeros are multiplied, and only the rows whose span holds col are written.");
      if (ir_.move_blocking) out.push_back("// With move blocking, step k is a block: its column starts at the block's first stage, not at k.");
      out.push_back("[[maybe_unused]] void general_row_coefficients(const Input& in, const Workspace& ws, Qp& q, int i, int k, int u, int col) {");
      out.push_back(ir_.move_blocking ? "  const bool moved = i > layout::first_stage_of(k);" : "  const bool moved = i > k;");
      out.push_back("  const bool driven = control_step_of(i) == k;");
      out.push_back("  const Scalar* z = ws.column[i];");
      out.push_back("  (void)moved; (void)driven; (void)z; (void)in; (void)q; (void)u; (void)col;");
      out.push_back("  if (i == 0) {");
      for (const auto& r : ir_.general_first_rows) {
        out.push_back("    q.coefficient(" + str(ir_.general_rows_offset + r.local_row) + ", col) = in.general_D[0][" + str(r.row) + "][u];");
      }
      out.push_back("    return;");
      out.push_back("  }");
      out.push_back("  const int base = " + str(ir_.general_rows_offset + ir_.general_first_rows_count) + " + (i - 1) * " +
                    str(ir_.general_rows_per_stage) + ";");
      out.push_back("  (void)base;");
      for (const auto& r : ir_.general_rows) {
        const std::string target = "q.coefficient(base + " + str(r.local_row) + ", col)";
        const std::string c = product("in.general_C[i][" + str(r.row) + "]", r.states, "z");
        const std::string dterm = "in.general_D[i][" + str(r.row) + "][u]";
        if (r.inputs.empty()) out.push_back("  if (moved) " + target + " = " + c + ";");
        else if (r.states.empty()) out.push_back("  if (driven) " + target + " = " + dterm + ";");
        else out.push_back("  " + target + " = (moved ? " + c + " : Scalar(0)) + (driven ? " + dterm + " : Scalar(0));");
      }
      out.push_back("}");
      out.push_back("");
      out.push_back("// The bounds of the general rows of stage i, less their value at w = 0 (the free response and");
      out.push_back("// the reference inputs of the step that drives stage i).");
      out.push_back("[[maybe_unused]] void general_row_bounds(const Input& in, const Workspace& ws, Qp& q, int i) {");
      out.push_back("  Scalar z[kNumStates];");
      out.push_back("  for (int s = 0; s < kNumStates; ++s) z[s] = in.zref[i][s] + ws.free_response[i][s];");
      out.push_back("  const Scalar* u = in.uref[control_step_of(i)];");
      out.push_back("  (void)z; (void)u;");
      const auto value = [&](const GeneralRowSpec& r, const std::string& stage) {
        const std::string row = "in.general_C[" + stage + "][" + str(r.row) + "]";
        std::string v = r.states.empty() ? "" : product(row, r.states, "z");
        if (!r.inputs.empty()) v += (v.empty() ? "" : " + ") + product("in.general_D[" + stage + "][" + str(r.row) + "]", r.inputs, "u");
        return v;
      };
      out.push_back("  if (i == 0) {");
      for (const auto& r : ir_.general_first_rows) {
        out.push_back("    bound_row(q, " + str(ir_.general_rows_offset + r.local_row) + ", " + str(r.slack) + ", in.general_lower[0][" +
                      str(r.row) + "], in.general_upper[0][" + str(r.row) + "], " + value(r, "0") + ");");
      }
      out.push_back("    return;");
      out.push_back("  }");
      out.push_back("  const int base = " + str(ir_.general_rows_offset + ir_.general_first_rows_count) + " + (i - 1) * " +
                    str(ir_.general_rows_per_stage) + ";");
      for (const auto& r : ir_.general_rows) {
        out.push_back("  bound_row(q, base + " + str(r.local_row) + ", " + str(r.slack) + ", in.general_lower[i][" + str(r.row) +
                      "], in.general_upper[i][" + str(r.row) + "], " + value(r, "i") + ");");
      }
      out.push_back("}");
      out.push_back("");
    }
    if (ir_.has_terminal()) {
      out.push_back("// Column col of the rows on z_Hp (terminal bounds, general rows, equalities): from column_Hp.");
      out.push_back("[[maybe_unused]] void terminal_row_coefficients(const Input& in, const Workspace& ws, Qp& q, int col) {");
      out.push_back("  const Scalar* z = ws.column[kHorizon];");
      out.push_back("  (void)in;");
      for (const auto& r : ir_.terminal_rows) {
        const std::string target = "  q.coefficient(" + str(ir_.terminal_rows_offset + r.local_row) + ", col) = ";
        if (r.kind == TerminalKind::kGeneral) {
          const GeneralRowSpec& g = ir_.terminal_general_rows[static_cast<std::size_t>(r.general)];
          out.push_back(target + product("in.terminal_C[" + str(g.row) + "]", g.states, "z") + ";");
        } else {
          out.push_back(target + "z[" + str(r.state) + "];");
        }
      }
      out.push_back("}");
      out.push_back("");
      out.push_back("// The bounds of the rows on z_Hp less their value at w = 0; an equality has lbA = ubA.");
      out.push_back("[[maybe_unused]] void terminal_row_bounds(const Input& in, const Workspace& ws, Qp& q) {");
      out.push_back("  Scalar z[kNumStates];");
      out.push_back("  for (int s = 0; s < kNumStates; ++s) z[s] = in.zref[kHorizon][s] + ws.free_response[kHorizon][s];");
      for (const auto& r : ir_.terminal_rows) {
        const std::string row = str(ir_.terminal_rows_offset + r.local_row), slack = str(r.slack);
        const std::string state = "z[" + str(r.state) + "]";
        if (r.kind == TerminalKind::kBound) {
          out.push_back("  bound_row(q, " + row + ", " + slack + ", Scalar(" + cpp_literal(r.lower, precision_) + "), Scalar(" +
                        cpp_literal(r.upper, precision_) + "), " + state + ");");
        } else if (r.kind == TerminalKind::kGeneral) {
          const GeneralRowSpec& g = ir_.terminal_general_rows[static_cast<std::size_t>(r.general)];
          out.push_back("  bound_row(q, " + row + ", " + slack + ", in.terminal_lower[" + str(g.row) + "], in.terminal_upper[" +
                        str(g.row) + "], " + product("in.terminal_C[" + str(g.row) + "]", g.states, "z") + ");");
        } else {
          const std::string target = (terminal_target() ? "in.terminal_target[" : "in.zref[kHorizon][") + str(r.state) + "]";
          out.push_back("  bound_row(q, " + row + ", " + slack + ", " + target + ", " + target + ", " + state + ");");
        }
      }
      out.push_back("}");
      out.push_back("");
    }
  }

  void checks(std::vector<std::string>& out) const {
    // Bounds: no NaN, lower <= upper (infinite is allowed: no bound). Coefficients: finite, and
    // zero outside the declared pattern (they would be ignored).
    const auto bounds = [&](const std::string& lower, const std::string& upper, const std::string& indent) {
      out.push_back(indent + "if (std::isnan(" + lower + ") || std::isnan(" + upper +
                    ")) return invalid(InvalidInput::kNonFiniteConstraint);");
      out.push_back(indent + "if (" + lower + " > " + upper + ") return invalid(InvalidInput::kLowerAboveUpper);");
    };
    const auto coefficients = [&](const std::string& value, const std::string& pattern, const std::string& indent) {
      out.push_back(indent + "if (!std::isfinite(" + value + ")) return invalid(InvalidInput::kNonFiniteConstraint);");
      out.push_back(indent + "if (!" + pattern + " && " + value + " != Scalar(0)) return invalid(InvalidInput::kCoefficientOutsidePattern);");
    };
    if (!general().empty()) {
      out.push_back("for (int i = 0; i < kHorizon; ++i) {");
      out.push_back("  for (int r = 0; r < kNumGeneralRows; ++r) {");
      bounds("in.general_lower[i][r]", "in.general_upper[i][r]", "    ");
      out.push_back("    for (int s = 0; s < kNumStates; ++s) {");
      coefficients("in.general_C[i][r][s]", "kGeneralPatternC[r][s]", "      ");
      out.push_back("    }");
      out.push_back("    for (int q = 0; q < kNumInputs; ++q) {");
      coefficients("in.general_D[i][r][q]", "kGeneralPatternD[r][q]", "      ");
      out.push_back("    }");
      out.push_back("  }");
      out.push_back("}");
    }
    if (!terminal_general().empty()) {
      out.push_back("for (int r = 0; r < kNumTerminalRows; ++r) {");
      bounds("in.terminal_lower[r]", "in.terminal_upper[r]", "  ");
      out.push_back("  for (int s = 0; s < kNumStates; ++s) {");
      coefficients("in.terminal_C[r][s]", "kTerminalPatternC[r][s]", "    ");
      out.push_back("  }");
      out.push_back("}");
    }
    if (terminal_target()) {
      for (int s : d_.constraints.terminal_equality.states) {
        out.push_back("if (!std::isfinite(in.terminal_target[" + str(s) + "])) return invalid(InvalidInput::kNonFiniteConstraint);");
      }
    }
  }

  void defaults(std::vector<std::string>& out) const {
    if (!general().empty()) {
      out.push_back("for (int i = 0; i < kHorizon; ++i) {");
      for (std::size_t k = 0; k < general().rows.size(); ++k) {
        const GeneralRow& r = general().rows[k];
        out.push_back("  in.general_lower[i][" + str(static_cast<int>(k)) + "] = " + bound_literal(r.lower) + ";  // " + r.name);
        out.push_back("  in.general_upper[i][" + str(static_cast<int>(k)) + "] = " + bound_literal(r.upper) + ";");
      }
      out.push_back("}");
    }
    for (std::size_t k = 0; k < terminal_general().rows.size(); ++k) {
      const GeneralRow& r = terminal_general().rows[k];
      out.push_back("in.terminal_lower[" + str(static_cast<int>(k)) + "] = " + bound_literal(r.lower) + ";  // " + r.name);
      out.push_back("in.terminal_upper[" + str(static_cast<int>(k)) + "] = " + bound_literal(r.upper) + ";");
    }
    if (out.empty()) out.push_back("(void)in;");
  }
};

}  // namespace

GeneralRowsCode emit_general_rows(const ProblemIR& ir) { return Writer(ir).run(); }

}  // namespace mpcgen
