// The Octave/MATLAB interface of one emitted solver, written once over its Traits, called like
// CVXGEN's csolve:  [u, info] = <name>(params [, settings])
//   params    struct with the Input fields: x0 (nx), zref ((Hp+1) x nx), uref (Hp x nu), u_prev (nu),
//             param (Hp x np, models with parameters), and for linear models A (nx x nx x Hp),
//             B (nx x nu x Hp), c (Hp x nx); omitted uref, u_prev and c are zero; for solvers
//             with run-time data, data: a struct of RuntimeData fields (docs/emitted-api.md), each
//             stages x per_stage (a vector for one value), omitted ones the description's.
//   settings  optional struct: tolerance, max_iterations, warm_start, deadline_changes, shift_warm_start
//             (omitted: the description's).
//   u         Hp x nu, apply u(1, :).
//   info      struct: status ('optimal', ...), status_code, iterations, active_constraints,
//             objective, primal_residual, dual_residual, z ((Hp+1) x nx), slack, invalid_input.
// The Workspace is static: it keeps the warm start between calls until `clear <name>`.
// mpcgen_add_octave_mex() (cmake/mpcgen_octave.cmake) compiles it with mkoctfile --mex.
#pragma once

#include <mex.h>

#include <cstdio>
#include <cstring>

namespace mpcgen_octave {

// mexErrMsgIdAndTxt does not return (it unwinds past this frame), so messages live in static storage.
[[noreturn]] inline void fail(const char* id, const char* format, const char* field, long a = 0, long b = 0,
                              long c = 0, long d = 0, long e = 0, long f = 0) {
  static char message[256];
  std::snprintf(message, sizeof message, format, field, a, b, c, d, e, f);
  mexErrMsgIdAndTxt(id, "%s", message);
  for (;;) {
  }
}

inline const mxArray* field_of(const mxArray* s, const char* name) {
  return s == nullptr ? nullptr : mxGetField(s, 0, name);
}

// Copies field `name` of `params`, a real double array of rows x cols (x pages), into C storage
// out[page][row][col] (row-major per page): Octave's column-major (i, j, k) is element
// i + j*rows + k*rows*cols. A vector (rows == 1 or cols == 1 requested as n x 1) may be a row
// or a column.
template <class Scalar>
bool copy_in(const mxArray* params, const char* name, long rows, long cols, long pages, Scalar* out, bool required) {
  const mxArray* a = field_of(params, name);
  if (a == nullptr || mxIsEmpty(a)) {
    if (required) fail("mpcgen:missingField", "params.%s: required", name);
    return false;
  }
  if (!mxIsDouble(a) || mxIsComplex(a) || mxIsSparse(a)) fail("mpcgen:type", "params.%s: expected a real double array", name);
  const mwSize nd = mxGetNumberOfDimensions(a);
  const mwSize* dims = mxGetDimensions(a);
  const long got_rows = static_cast<long>(dims[0]), got_cols = static_cast<long>(dims[1]);
  const long got_pages = nd > 2 ? static_cast<long>(mxGetNumberOfElements(a) / (dims[0] * dims[1])) : 1;
  const bool vector = cols == 1 && pages == 1;
  const bool ok = vector ? static_cast<long>(mxGetNumberOfElements(a)) == rows && (got_rows == 1 || got_cols == 1)
                         : got_rows == rows && got_cols == cols && got_pages == pages && (pages > 1 || nd == 2);
  if (!ok) {
    fail("mpcgen:shape", "params.%s: expected %ldx%ldx%ld, got %ldx%ldx%ld", name, rows, cols, pages, got_rows,
         got_cols, got_pages);
  }
  const double* data = mxGetPr(a);
  for (long k = 0; k < pages; ++k)
    for (long i = 0; i < rows; ++i)
      for (long j = 0; j < cols; ++j) out[(k * rows + i) * cols + j] = static_cast<Scalar>(data[i + j * rows + k * rows * cols]);
  return true;
}

template <class Scalar>
mxArray* matrix_out(const Scalar* values, long rows, long cols) {  // values row-major rows x cols
  mxArray* a = mxCreateDoubleMatrix(rows, cols, mxREAL);
  double* data = mxGetPr(a);
  for (long i = 0; i < rows; ++i)
    for (long j = 0; j < cols; ++j) data[i + j * rows] = static_cast<double>(values[i * cols + j]);
  return a;
}

inline double scalar_setting(const mxArray* settings, const char* name, double fallback) {
  const mxArray* a = field_of(settings, name);
  if (a == nullptr) return fallback;
  if (mxGetNumberOfElements(a) != 1 || !(mxIsDouble(a) || mxIsLogical(a))) {
    fail("mpcgen:settings", "settings.%s: expected a scalar", name);
  }
  return mxGetScalar(a);
}

template <class Traits>
struct Storage {
  static inline typename Traits::Workspace workspace{};  // kept between calls: the warm start
  static inline typename Traits::Input input{};
  static inline typename Traits::Solution solution{};
  static inline bool at_exit_registered = false;
  // Octave may keep the library loaded after `clear <name>`; this runs then, so a cleared
  // function starts cold as a freshly loaded one does.
  static void forget() {
    Traits::reset(workspace);
    at_exit_registered = false;
  }
};

// params.data: the run-time weights and limits by field name (Traits::kRuntimeFields), over the
// description's defaults.
template <class Traits>
void copy_runtime_data(const mxArray* params, typename Traits::Input& input) {
  using Scalar = typename Traits::Scalar;
  const mxArray* data = field_of(params, "data");
  if constexpr (Traits::kHasRuntimeData) {
    Traits::default_data(input);
    if (data == nullptr) return;
    if (!mxIsStruct(data)) fail("mpcgen:type", "params.%s: expected a struct of run-time fields", "data");
    for (int f = 0; f < mxGetNumberOfFields(data); ++f) {
      const char* name = mxGetFieldNameByNumber(data, f);
      bool known = false;
      for (int k = 0; k < Traits::kNumRuntimeFields; ++k) known = known || std::strcmp(name, Traits::runtime_field(k).name) == 0;
      if (!known) fail("mpcgen:field", "params.data.%s: not a run-time field of this solver", name);
    }
    Scalar* flat = reinterpret_cast<Scalar*>(&input.data);
    for (int k = 0; k < Traits::kNumRuntimeFields; ++k) {
      const auto& field = Traits::runtime_field(k);
      const bool one = field.stages == 1;
      copy_in<Scalar>(data, field.name, one ? field.per_stage : field.stages, one ? 1 : field.per_stage, 1, flat + field.offset,
                      false);
    }
  } else {
    (void)input;
    if (data != nullptr) fail("mpcgen:field", "params.%s: this solver has no run-time data", "data");
  }
}

template <class Traits>
void mex_function(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  using Scalar = typename Traits::Scalar;
  constexpr long nx = Traits::kNumStates, nu = Traits::kNumInputs, hp = Traits::kHorizon;
  auto& workspace = Storage<Traits>::workspace;
  auto& input = Storage<Traits>::input;
  auto& solution = Storage<Traits>::solution;
  if (!Storage<Traits>::at_exit_registered) {
    mexAtExit(&Storage<Traits>::forget);
    Storage<Traits>::at_exit_registered = true;
  }

  if (nrhs < 1 || nrhs > 2 || !mxIsStruct(prhs[0]) || (nrhs == 2 && !mxIsStruct(prhs[1]))) {
    fail("mpcgen:usage", "usage: [u, info] = %s(params [, settings]) with params and settings structs", Traits::kName);
  }
  if (nlhs > 2) fail("mpcgen:usage", "%s returns at most [u, info]", Traits::kName);
  const mxArray* params = prhs[0];
  input = typename Traits::Input{};
  copy_in<Scalar>(params, "x0", nx, 1, 1, &input.x0[0], true);
  copy_in<Scalar>(params, "zref", hp + 1, nx, 1, &input.zref[0][0], true);
  copy_in<Scalar>(params, "uref", hp, nu, 1, &input.uref[0][0], false);
  copy_in<Scalar>(params, "u_prev", nu, 1, 1, &input.u_prev[0], false);
  if (Traits::kNumParameters > 0) {
    copy_in<Scalar>(params, "param", hp, Traits::kNumParameters, 1, &input.param[0][0], true);
  }
  if constexpr (Traits::kLinearModel) {
    // Octave's A(:, :, i) is stage i's matrix: copy page by page, transposing each into C order.
    copy_in<Scalar>(params, "A", nx, nx, hp, &input.A[0][0][0], true);
    copy_in<Scalar>(params, "B", nx, nu, hp, &input.B[0][0][0], true);
    copy_in<Scalar>(params, "c", hp, nx, 1, &input.c[0][0], false);
  }

  copy_runtime_data<Traits>(params, input);

  typename Traits::Settings settings = Traits::default_settings();
  if (nrhs == 2) {
    settings.tolerance = static_cast<Scalar>(scalar_setting(prhs[1], "tolerance", settings.tolerance));
    settings.max_iterations = static_cast<int>(scalar_setting(prhs[1], "max_iterations", settings.max_iterations));
    settings.warm_start = scalar_setting(prhs[1], "warm_start", settings.warm_start ? 1.0 : 0.0) != 0.0;
    settings.deadline_changes = static_cast<int>(scalar_setting(prhs[1], "deadline_changes", settings.deadline_changes));
    settings.shift_warm_start = scalar_setting(prhs[1], "shift_warm_start", settings.shift_warm_start ? 1.0 : 0.0) != 0.0;
  }
  typename Traits::Info info{};
  const typename Traits::Status status = Traits::solve(input, settings, workspace, solution, info);

  plhs[0] = matrix_out<Scalar>(&solution.u[0][0], hp, nu);
  if (nlhs > 1) {
    const char* names[] = {"status", "status_code", "iterations", "active_constraints", "objective",
                           "primal_residual", "dual_residual", "z", "slack", "invalid_input"};
    mxArray* s = mxCreateStructMatrix(1, 1, sizeof names / sizeof names[0], names);
    mxSetField(s, 0, "status", mxCreateString(Traits::to_string(status)));
    mxSetField(s, 0, "status_code", mxCreateDoubleScalar(static_cast<double>(status)));
    mxSetField(s, 0, "iterations", mxCreateDoubleScalar(info.iterations));
    mxSetField(s, 0, "active_constraints", mxCreateDoubleScalar(info.active_constraints));
    mxSetField(s, 0, "objective", mxCreateDoubleScalar(info.objective));
    mxSetField(s, 0, "primal_residual", mxCreateDoubleScalar(info.primal_residual));
    mxSetField(s, 0, "dual_residual", mxCreateDoubleScalar(info.dual_residual));
    mxSetField(s, 0, "z", matrix_out<Scalar>(&solution.z[0][0], hp + 1, nx));
    constexpr long slacks = sizeof(solution.slack) / sizeof(solution.slack[0]);
    mxSetField(s, 0, "slack", matrix_out<Scalar>(&solution.slack[0], slacks, 1));
    mxSetField(s, 0, "invalid_input", mxCreateString(Traits::to_string(info.invalid_input)));
    plhs[1] = s;
  }
}

}  // namespace mpcgen_octave
