// Test-side access to a generated solver: its IR manifest (<name>.json, the documented QP
// layout and weights) and its per-stage matrices as Eigen objects.
#pragma once

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "dense_reference.h"

namespace solver_access {

// The manifest <MPCGEN_GENERATED_DIR>/<name>/<name>.json. Defined in solver_access.cpp: the JSON
// parser is the costliest template of the test suite to compile, once is enough.
nlohmann::json manifest(const std::string& name);

// A square matrix from the manifest's rows.
Eigen::MatrixXd matrix(const nlohmann::json& rows);

// Moves the previous input inside the hard input bounds (shrunk by `margin`): with hard rates,
// a previous input outside the bounds makes the QP infeasible, which is tested separately.
template <class T>
void keep_previous_input_feasible(const nlohmann::json& ir, typename T::Input& in, double margin = 1e-3) {
  const auto& layout = ir["qp_layout"];
  for (int q = 0; q < T::kNumInputs; ++q) {
    const double lo = layout["input_box_lower"][q].template get<double>();
    const double hi = layout["input_box_upper"][q].template get<double>();
    if (lo > -1e20 && in.u_prev[q] < lo + margin) in.u_prev[q] = lo + margin;
    if (hi < 1e20 && in.u_prev[q] > hi - margin) in.u_prev[q] = hi - margin;
  }
}

template <class T>
std::vector<dense_reference::Stage> stages(const typename T::Workspace& ws) {
  std::vector<dense_reference::Stage> out;
  for (int i = 0; i < T::kHorizon; ++i) {
    typename T::Scalar A[T::kNumStates][T::kNumStates], B[T::kNumStates][T::kNumInputs], c[T::kNumStates];
    T::stage_matrices(ws, i, A, B, c);
    dense_reference::Stage s{Eigen::MatrixXd(T::kNumStates, T::kNumStates), Eigen::MatrixXd(T::kNumStates, T::kNumInputs),
                             Eigen::VectorXd(T::kNumStates)};
    for (int r = 0; r < T::kNumStates; ++r) {
      for (int k = 0; k < T::kNumStates; ++k) s.A(r, k) = A[r][k];
      for (int k = 0; k < T::kNumInputs; ++k) s.B(r, k) = B[r][k];
      s.c(r) = c[r];
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace solver_access
