// The Python interface of one emitted solver, written once over its Traits: a `Solver` class that
// keeps the Workspace (and so the warm start) between calls, numpy arrays in and out, and the GIL
// released while solving. mpcgen_add_python_module() (cmake/mpcgen_python.cmake) compiles it with
// PYBIND11_MODULE(<module>, m) { mpcgen_python::define_module<<name>::Traits>(m); }.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace mpcgen_python {

namespace py = pybind11;

template <class Scalar>
using Array = py::array_t<Scalar, py::array::c_style | py::array::forcecast>;

inline std::string shape_text(const std::vector<py::ssize_t>& shape) {
  std::string text = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) text += (i ? ", " : "") + std::to_string(shape[i]);
  return text + (shape.size() == 1 ? ",)" : ")");
}

// Copies `value` (anything numpy converts to an array) of exactly `shape` into `out`.
template <class Scalar>
void copy_in(const py::handle& value, const char* field, const std::vector<py::ssize_t>& shape, Scalar* out) {
  const Array<Scalar> array = py::cast<Array<Scalar>>(value);
  const std::vector<py::ssize_t> got(array.shape(), array.shape() + array.ndim());
  if (got != shape) {
    throw py::value_error(std::string(field) + ": expected shape " + shape_text(shape) + ", got " + shape_text(got));
  }
  const Scalar* data = array.data();
  for (py::ssize_t k = 0; k < array.size(); ++k) out[k] = data[k];
}

template <class Scalar>
py::array_t<Scalar> copy_out(const Scalar* data, const std::vector<py::ssize_t>& shape) {
  py::array_t<Scalar> array(shape);
  Scalar* out = array.mutable_data();
  for (py::ssize_t k = 0; k < array.size(); ++k) out[k] = data[k];
  return array;
}

struct Result {
  py::object status;          // the module's Status enum
  std::string status_text;    // to_string(status)
  py::array u, z, slack;      // Solution
  int iterations = 0;         // Info
  int active_constraints = 0;
  double objective = 0;
  double primal_residual = 0;
  double dual_residual = 0;
  std::string invalid_input;  // why the status is invalid_input ("none" otherwise)
};

// The run-time data (Traits::kRuntimeFields) as a dict: field name -> array of shape
// (per_stage,) for one value, (stages, per_stage) per stage.
template <class Traits>
py::dict runtime_data_dict(const typename Traits::RuntimeData& data) {
  using Scalar = typename Traits::Scalar;
  py::dict out;
  const Scalar* flat = reinterpret_cast<const Scalar*>(&data);
  for (int k = 0; k < Traits::kNumRuntimeFields; ++k) {
    const auto& f = Traits::runtime_field(k);
    const std::vector<py::ssize_t> shape =
        f.stages == 1 ? std::vector<py::ssize_t>{f.per_stage} : std::vector<py::ssize_t>{f.stages, f.per_stage};
    out[f.name] = copy_out<Scalar>(flat + f.offset, shape);
  }
  return out;
}

// Overwrites the fields named in `values` (unknown names and wrong shapes are errors).
template <class Traits>
void copy_runtime_data(const py::dict& values, typename Traits::RuntimeData& data) {
  using Scalar = typename Traits::Scalar;
  Scalar* flat = reinterpret_cast<Scalar*>(&data);
  for (const auto& item : values) {
    const std::string name = py::cast<std::string>(item.first);
    int found = -1;
    for (int k = 0; k < Traits::kNumRuntimeFields; ++k)
      if (name == Traits::runtime_field(k).name) found = k;
    if (found < 0) throw py::key_error("data: '" + name + "' is not a run-time field of this solver");
    const auto& f = Traits::runtime_field(found);
    const std::vector<py::ssize_t> shape =
        f.stages == 1 ? std::vector<py::ssize_t>{f.per_stage} : std::vector<py::ssize_t>{f.stages, f.per_stage};
    copy_in<Scalar>(item.second, ("data['" + name + "']").c_str(), shape, flat + f.offset);
  }
}

template <class Traits>
class Solver {
 public:
  using Scalar = typename Traits::Scalar;
  using Input = typename Traits::Input;

  Solver() : state_(new State{}) { state_->settings = Traits::default_settings(); }

  typename Traits::Settings& settings() { return state_->settings; }
  void set_settings(const typename Traits::Settings& settings) { state_->settings = settings; }

  void reset() {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(state_->mutex);
    Traits::reset(state_->workspace);
  }

  Result solve(const py::object& x0, const py::object& zref, const py::object& uref, const py::object& u_prev,
               const py::object& param, const py::object& A, const py::object& B, const py::object& c,
               const py::object& data) {
    constexpr py::ssize_t nx = Traits::kNumStates, nu = Traits::kNumInputs, hp = Traits::kHorizon;
    auto input = std::make_unique<Input>();  // zero-initialised: omitted fields are zero
    copy_in<Scalar>(x0, "x0", {nx}, &input->x0[0]);
    copy_in<Scalar>(zref, "zref", {hp + 1, nx}, &input->zref[0][0]);
    if (!uref.is_none()) copy_in<Scalar>(uref, "uref", {hp, nu}, &input->uref[0][0]);
    if (!u_prev.is_none()) copy_in<Scalar>(u_prev, "u_prev", {nu}, &input->u_prev[0]);
    if (Traits::kNumParameters > 0) {
      if (param.is_none()) throw py::type_error("param: required, shape " + shape_text({hp, Traits::kNumParameters}));
      copy_in<Scalar>(param, "param", {hp, Traits::kNumParameters}, &input->param[0][0]);
    } else if (!param.is_none()) {
      throw py::type_error("param: this solver's model has no parameters");
    }
    copy_linear_model(*input, A, B, c);
    if constexpr (Traits::kHasRuntimeData) {
      Traits::default_data(*input);  // fields not given keep the description's values
      if (!data.is_none()) copy_runtime_data<Traits>(py::cast<py::dict>(data), input->data);
    } else if (!data.is_none()) {
      throw py::type_error("data: this solver has no run-time data (every weight and limit is literal)");
    }

    auto solution = std::make_unique<typename Traits::Solution>();
    typename Traits::Info info{};
    typename Traits::Status status;
    {
      py::gil_scoped_release release;  // other Python threads run while this one solves
      std::lock_guard<std::mutex> lock(state_->mutex);
      status = Traits::solve(*input, state_->settings, state_->workspace, *solution, info);
    }
    Result result;
    result.status = py::cast(status);
    result.status_text = Traits::to_string(status);
    result.u = copy_out<Scalar>(&solution->u[0][0], {hp, nu});
    result.z = copy_out<Scalar>(&solution->z[0][0], {hp + 1, nx});
    constexpr py::ssize_t slacks = sizeof(solution->slack) / sizeof(solution->slack[0]);
    result.slack = copy_out<Scalar>(&solution->slack[0], {slacks});
    result.iterations = info.iterations;
    result.active_constraints = info.active_constraints;
    result.objective = info.objective;
    result.primal_residual = info.primal_residual;
    result.dual_residual = info.dual_residual;
    result.invalid_input = Traits::to_string(info.invalid_input);
    return result;
  }

 private:
  struct State {
    typename Traits::Workspace workspace;  // kept between calls: it holds the warm start
    typename Traits::Settings settings;
    std::mutex mutex;                      // one solve at a time per workspace
  };

  template <class In>
  static void copy_linear_model(In& input, const py::object& A, const py::object& B, const py::object& c) {
    constexpr py::ssize_t nx = Traits::kNumStates, nu = Traits::kNumInputs, hp = Traits::kHorizon;
    if constexpr (Traits::kLinearModel) {
      if (A.is_none() || B.is_none()) throw py::type_error("A and B: required by a linear model");
      copy_in<Scalar>(A, "A", {hp, nx, nx}, &input.A[0][0][0]);
      copy_in<Scalar>(B, "B", {hp, nx, nu}, &input.B[0][0][0]);
      if (!c.is_none()) copy_in<Scalar>(c, "c", {hp, nx}, &input.c[0][0]);
    } else {
      (void)input;
      if (!A.is_none() || !B.is_none() || !c.is_none()) {
        throw py::type_error("A, B, c: only a linear model takes them (this one is linearised by the solver)");
      }
    }
  }

  std::unique_ptr<State> state_;
};

template <class Traits>
std::vector<std::string> names(const char* (*name_of)(int), int count) {
  std::vector<std::string> result;
  for (int i = 0; i < count; ++i) result.emplace_back(name_of(i));
  return result;
}

template <class Traits>
void define_module(py::module_& m) {
  using Scalar = typename Traits::Scalar;
  using Status = typename Traits::Status;
  using Settings = typename Traits::Settings;
  m.doc() = std::string("mpcgen solver ") + Traits::kName + " (see docs/emitted-api.md)";
  m.attr("name") = Traits::kName;
  m.attr("num_states") = Traits::kNumStates;
  m.attr("num_inputs") = Traits::kNumInputs;
  m.attr("num_parameters") = Traits::kNumParameters;
  m.attr("horizon") = Traits::kHorizon;
  m.attr("control_horizon") = Traits::kControlHorizon;
  m.attr("sampling_time") = static_cast<double>(Traits::kSamplingTime);
  m.attr("linear_model") = Traits::kLinearModel;
  m.attr("dtype") = py::dtype::of<Scalar>();
  m.attr("state_names") = names<Traits>(&Traits::state_name, Traits::kNumStates);
  m.attr("input_names") = names<Traits>(&Traits::input_name, Traits::kNumInputs);
  m.attr("parameter_names") = names<Traits>(&Traits::parameter_name, Traits::kNumParameters);

  py::enum_<Status>(m, "Status")
      .value("optimal", Status::kOptimal)
      .value("max_iterations", Status::kMaxIterations)
      .value("infeasible", Status::kInfeasible)
      .value("invalid_input", Status::kInvalidInput)
      .value("numerical_failure", Status::kNumericalFailure)
      .value("deadline", Status::kDeadline);

  py::class_<Settings>(m, "Settings")
      .def(py::init([] { return Traits::default_settings(); }), "the description's defaults")
      .def_readwrite("tolerance", &Settings::tolerance)
      .def_readwrite("max_iterations", &Settings::max_iterations)
      .def_readwrite("warm_start", &Settings::warm_start)
      .def_readwrite("deadline_changes", &Settings::deadline_changes)
      .def_readwrite("shift_warm_start", &Settings::shift_warm_start);

  py::class_<Result>(m, "Result", py::module_local())  // one C++ type shared by every solver module
      .def_readonly("status", &Result::status)
      .def_readonly("status_text", &Result::status_text)
      .def_readonly("u", &Result::u, "optimal inputs, shape (horizon, num_inputs); apply u[0]")
      .def_readonly("z", &Result::z, "predicted states, shape (horizon + 1, num_states)")
      .def_readonly("slack", &Result::slack)
      .def_readonly("iterations", &Result::iterations)
      .def_readonly("active_constraints", &Result::active_constraints)
      .def_readonly("objective", &Result::objective)
      .def_readonly("primal_residual", &Result::primal_residual)
      .def_readonly("dual_residual", &Result::dual_residual)
      .def_readonly("invalid_input", &Result::invalid_input, "why the status is invalid_input ('none' otherwise)")
      .def("__repr__", [](const Result& r) {
        return "<Result " + r.status_text + ", " + std::to_string(r.iterations) + " iterations>";
      });

  py::class_<Solver<Traits>>(m, "Solver")
      .def(py::init<>())
      .def_property("settings", &Solver<Traits>::settings, &Solver<Traits>::set_settings,
                    py::return_value_policy::reference_internal)
      .def("reset", &Solver<Traits>::reset, "forget the warm-start active set")
      .def("solve", &Solver<Traits>::solve, py::arg("x0"), py::arg("zref"), py::arg("uref") = py::none(),
           py::arg("u_prev") = py::none(), py::arg("param") = py::none(), py::arg("A") = py::none(),
           py::arg("B") = py::none(), py::arg("c") = py::none(), py::arg("data") = py::none(),
           "solve one MPC problem; omitted uref, u_prev and c are zero; data: {field: array} of run-time "
           "weights and limits (default_data() shows the fields, omitted ones keep their defaults)");

  // The run-time data's fields with the description's values (empty without run-time data).
  m.def("default_data", [] {
    if constexpr (Traits::kHasRuntimeData) {
      auto input = std::make_unique<typename Traits::Input>();
      Traits::default_data(*input);
      return runtime_data_dict<Traits>(input->data);
    } else {
      return py::dict();
    }
  });
  {
    py::dict members;  // what each stage's values of a field are, in order
    for (int k = 0; k < Traits::kNumRuntimeFields; ++k) members[Traits::runtime_field(k).name] = Traits::runtime_field(k).members;
    m.attr("runtime_fields") = members;
  }

  if constexpr (!Traits::kLinearModel) {  // a linear model's dynamics are the caller's A, B, c
  m.def(
      "discrete_dynamics",
      [](const py::object& z, const py::object& u, const py::object& p) {
        constexpr py::ssize_t nx = Traits::kNumStates, nu = Traits::kNumInputs;
        Scalar zs[nx], us[nu], ps[Traits::kParameterSlots] = {}, next[nx];
        copy_in<Scalar>(z, "z", {nx}, zs);
        copy_in<Scalar>(u, "u", {nu}, us);
        if (!p.is_none()) copy_in<Scalar>(p, "p", {Traits::kNumParameters}, ps);
        Traits::discrete_dynamics(zs, us, ps, next);
        return copy_out<Scalar>(next, {nx});
      },
      py::arg("z"), py::arg("u"), py::arg("p") = py::none(), "the discretised model, z_next = g(z, u, p)");
  }
}

}  // namespace mpcgen_python
