#pragma once

#include <cstddef>

#include "ir/problem_ir.h"

namespace mpcgen {

// What an emitted solver's Workspace stores, counted from the IR: the manifest's static
// footprint. It mirrors the member lists of templates/solver.h.mustache (struct Workspace) and
// templates/qp/dual_active_set.inc (DenseQp, QpWorkspace, QpResult); a test compares
// workspace_bytes with sizeof(Workspace) of every generated solver, so the two cannot drift.
struct SolverStorage {
  int hessian_values = 0;  // upper triangle of H
  int row_values = 0;      // A's rows over their structural spans (kNumRowValues)
  int j_values = 0;        // J = L⁻ᵀQ, dense n × n
  int r_values = 0;        // the triangle of R
  std::size_t scalar_bytes = 0;
  std::size_t workspace_bytes = 0;  // sizeof(Workspace) with natural alignment
};

SolverStorage solver_storage(const ProblemIR& ir);

// Whether the condensing moves its prediction-matrix columns stage by stage (all columns driven
// so far through A_i at once, Workspace::columns) rather than one column at a time
// (Workspace::column): where each input step drives one stage and no general or terminal row
// takes coefficients column by column.
bool stage_major_columns(const ProblemIR& ir);

// The stored QP row values of one input-row spec at control step j and of one state-row spec
// at stage i: the length of the row's span (the same rule as layout:: in the emitted header); a
// soft spec's second side mirrors the first and stores none.
int input_row_values(const ProblemIR& ir, const InputRowSpec& spec, int j);
int state_row_values(const ProblemIR& ir, const StateRowSpec& spec, int i);

}  // namespace mpcgen
