#include "emit/storage.h"

#include <algorithm>

namespace mpcgen {
namespace {

int variable_of(const ProblemIR& ir, int k, int q) { return static_cast<int>(ir.slacks.size()) + k * ir.nu + q; }
int control_step_of(const ProblemIR& ir, int i) { return ir.step_of[static_cast<std::size_t>(i)]; }

// Byte layout with natural alignment: each member aligned to its own size, the struct to its
// largest member.
class Layout {
 public:
  void add(std::size_t count, std::size_t size) {
    if (count == 0) return;
    offset_ = align(offset_, size) + count * size;
    alignment_ = std::max(alignment_, size);
  }
  void add_struct(const Layout& inner) {
    offset_ = align(offset_, inner.alignment_) + inner.size();
    alignment_ = std::max(alignment_, inner.alignment_);
  }
  std::size_t size() const { return align(offset_, alignment_); }

 private:
  static std::size_t align(std::size_t v, std::size_t a) { return (v + a - 1) / a * a; }
  std::size_t offset_ = 0;
  std::size_t alignment_ = 1;
};

}  // namespace

int input_row_values(const ProblemIR& ir, const InputRowSpec& spec, int j) {
  const int begin = spec.is_rate && j > 0 ? variable_of(ir, j - 1, 0) : variable_of(ir, j, 0);
  const int end = variable_of(ir, j, 0) + ir.nu;
  return end - (spec.slack >= 0 ? spec.slack : begin);  // (a soft row's second side mirrors it: no values)
}

int state_row_values(const ProblemIR& ir, const StateRowSpec& spec, int i) {
  const int begin = spec.slack >= 0 ? spec.slack : static_cast<int>(ir.slacks.size());
  const int end = variable_of(ir, control_step_of(ir, i - 1), 0) + ir.nu;
  return end - begin;
}

SolverStorage solver_storage(const ProblemIR& ir) {
  SolverStorage s;
  const int n = ir.num_variables, m = ir.num_constraints, hp = ir.horizon;
  const int row_slots = std::max(m, 1);
  for (int j = 0; j < ir.control_horizon; ++j)
    for (const auto& spec : ir.input_rows) s.row_values += input_row_values(ir, spec, j);
  for (int i = 1; i <= hp; ++i)
    for (const auto& spec : ir.state_rows) s.row_values += state_row_values(ir, spec, i);
  const auto span_values = [](int begin, int end, int slack) { return end - (slack >= 0 ? slack : begin); };
  for (const auto& spec : ir.general_first_rows) s.row_values += span_values(variable_of(ir, 0, 0), variable_of(ir, 0, 0) + ir.nu, spec.slack);
  for (int i = 1; i < hp; ++i) {
    for (const auto& spec : ir.general_rows) {
      const int begin = spec.states.empty() ? variable_of(ir, control_step_of(ir, i), 0) : static_cast<int>(ir.slacks.size());
      const int end = variable_of(ir, control_step_of(ir, spec.inputs.empty() ? i - 1 : i), 0) + ir.nu;
      s.row_values += span_values(begin, end, spec.slack);
    }
  }
  for (const auto& spec : ir.terminal_rows) {
    s.row_values += span_values(static_cast<int>(ir.slacks.size()), variable_of(ir, control_step_of(ir, hp - 1), 0) + ir.nu, spec.slack);
  }
  s.row_values = std::max(s.row_values, 1);
  s.hessian_values = n * (n + 1) / 2;
  s.j_values = n * n;
  s.r_values = n * (n + 1) / 2;
  s.scalar_bytes = ir.description.solver.precision == Precision::kDouble ? 8 : 4;
  const std::size_t f = s.scalar_bytes, i4 = 4;
  const auto z = static_cast<std::size_t>(ir.nx), u = static_cast<std::size_t>(ir.nu);
  const auto H = static_cast<std::size_t>(hp);

  // Soft rows (DenseQp/QpWorkspace with kSoftRows): row penalties, the saturated sides, f_eff and
  // H_eff; without them one element each.
  const bool soft = ir.soft_rows;
  const int soft_slots = soft && m > 0 ? m : 1;
  Layout qp;  // DenseQp<N, M, K, kSoftRows>
  qp.add(static_cast<std::size_t>(s.hessian_values + n + s.row_values + 2 * row_slots + 2 * n), f);
  // row_begin, row_end, row_start: DenseQp::RowIndex, short when K and N fit in it.
  const std::size_t row_index = std::max(s.row_values, n) <= 32767 ? 2 : 4;
  qp.add(static_cast<std::size_t>(3 * row_slots), row_index);
  qp.add(static_cast<std::size_t>(2 * soft_slots), f);
  qp.add(static_cast<std::size_t>(row_slots), 1);  // row_mirror (bool)
  // QpWorkspace::kLazyReflectors (templates/qp/dual_active_set.inc, LAZY J), at least one slot.
  const int lazy_slots = n >= 24 ? 2 : 1;
  Layout qp_workspace;  // QpWorkspace<N, M, kSoftRows>
  qp_workspace.add(static_cast<std::size_t>(s.j_values + s.r_values + 8 * n + lazy_slots * n + lazy_slots +
                                            lazy_slots * (lazy_slots + 1) / 2),
                   f);
  qp_workspace.add(static_cast<std::size_t>(n + 1), i4);        // active, active_count
  qp_workspace.add(static_cast<std::size_t>(m + n), 1);         // group_side (signed char)
  qp_workspace.add(static_cast<std::size_t>(n + 1 + 2 * lazy_slots + 1), i4);  // previous_active … lazy_count
  qp_workspace.add(static_cast<std::size_t>(soft_slots), 1);    // saturated (signed char)
  qp_workspace.add(static_cast<std::size_t>((soft ? n : 1) + (soft ? s.hessian_values : 1)), f);
  // edge_weight (with solver.steepest_edge one per group and then one per row, else one),
  // edge_valid and row_values.
  qp_workspace.add(static_cast<std::size_t>(ir.description.solver.steepest_edge ? 2 * m + n : 1), f);
  qp_workspace.add(2, 1);
  Layout qp_result;  // QpResult<N, M>
  qp_result.add(static_cast<std::size_t>(n + row_slots + n), f);
  qp_result.add(2, i4);
  qp_result.add(3, f);
  const std::size_t columns = stage_major_columns(ir) ? static_cast<std::size_t>(n) * z : (H + 1) * z;
  Layout workspace;  // Workspace
  workspace.add(H * static_cast<std::size_t>(std::max(ir.A.num_variable, 1) + std::max(ir.B.num_variable, 1)) +
                    H * z + H * u + 2 * (H + 1) * z + columns + H * u * z + 1 +
                    (ir.description.terminal_riccati_stages > 0 ? z * z : 0) +  // terminal_weight
                    (ir.description.R_singular ? 3 * static_cast<std::size_t>(n) : 0),  // proximal_linear, _diagonal, _center
                f);
  if (ir.description.solver.linearizes_at_point()) {  // linearization_z, linearization_u, has_linearization_point
    workspace.add(H * (z + u), f);
    workspace.add(1, 1);
  }
  workspace.add_struct(qp);
  workspace.add_struct(qp_workspace);
  workspace.add_struct(qp_result);
  workspace.add(H * u, f);  // previous_plan (deadline mode's fallback)
  workspace.add(1, 1);      // has_previous_plan
  s.workspace_bytes = workspace.size();
  return s;
}

bool stage_major_columns(const ProblemIR& ir) {
  return !ir.move_blocking && ir.control_horizon == ir.horizon && !ir.has_general() && !ir.has_terminal();
}

}  // namespace mpcgen
