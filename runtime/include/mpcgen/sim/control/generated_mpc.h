// Adapter from a generated solver (docs/emitted-api.md) to Controller. The solver's states,
// inputs and parameters are matched by name once, at construction, to fields of VehicleState,
// StageReference and Command, so any variant that uses these names plugs in unchanged.
//
// Expected Traits shape (static members of NAME::Traits):
//   types Scalar, Input, Settings, Solution, Info, Workspace, Status;
//   constants kNumStates, kNumInputs, kNumParameters, kParameterSlots, kHorizon, kSamplingTime;
//   names by state_name(i), input_name(i), parameter_name(i) (as mpcgen emits them) or by
//   arrays kStateNames, kInputNames, kParameterNames;
//   functions solve(const Input&, const Settings&, Workspace&, Solution&, Info&) -> Status and
//   default_settings() -> Settings. reset(Workspace&) and to_string(Status) are taken from Traits
//   when it has them, else from the solver's namespace (found through the argument's type).
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "mpcgen/sim/control/controller.h"
#include "mpcgen/sim/control/name_binding.h"

namespace mpcgen::sim {

namespace generated_mpc_detail {

template <class T, class = void>
struct has_static_reset : std::false_type {};
template <class T>
struct has_static_reset<T, std::void_t<decltype(T::reset(std::declval<typename T::Workspace&>()))>>
    : std::true_type {};
template <class T, class = void>
struct has_static_to_string : std::false_type {};
template <class T>
struct has_static_to_string<T, std::void_t<decltype(T::to_string(std::declval<typename T::Status>()))>>
    : std::true_type {};

// Solvers with run-time data (mpcgen's Traits::default_data) start from the description's values.
template <class T, class = void>
struct has_default_data : std::false_type {};
template <class T>
struct has_default_data<T, std::void_t<decltype(T::default_data(std::declval<typename T::Input&>()))>>
    : std::true_type {};

// Solvers with a flat description of their run-time data (Traits::runtime_field, kRuntimeFields).
template <class T, class = void>
struct has_runtime_fields : std::false_type {};
template <class T>
struct has_runtime_fields<T, std::void_t<decltype(T::runtime_field(0)), decltype(T::kNumRuntimeFields),
                                         decltype(std::declval<typename T::Input&>().data)>>
    : std::true_type {};

template <class T, class = void>
struct has_stage_duration : std::false_type {};
template <class T>
struct has_stage_duration<T, std::void_t<decltype(T::stage_duration(0))>> : std::true_type {};

template <class T, class = void>
struct has_name_functions : std::false_type {};
template <class T>
struct has_name_functions<T, std::void_t<decltype(T::state_name(0)), decltype(T::input_name(0)),
                                         decltype(T::parameter_name(0))>> : std::true_type {};

// Names via state_name(i) / input_name(i) / parameter_name(i) (what mpcgen emits), else via the
// kStateNames / kInputNames / kParameterNames arrays.
template <class Traits>
std::string state_name(int i) {
  if constexpr (has_name_functions<Traits>::value) return Traits::state_name(i);
  else return Traits::kStateNames[i];
}
template <class Traits>
std::string input_name(int i) {
  if constexpr (has_name_functions<Traits>::value) return Traits::input_name(i);
  else return Traits::kInputNames[i];
}
template <class Traits>
std::string parameter_name(int i) {
  if constexpr (has_name_functions<Traits>::value) return Traits::parameter_name(i);
  else return Traits::kParameterNames[i];
}

template <class Traits>
void reset_workspace(typename Traits::Workspace& ws) {
  if constexpr (has_static_reset<Traits>::value)
    Traits::reset(ws);
  else
    reset(ws);  // NAME::reset, by argument-dependent lookup
}

// Solvers emitted before deadline mode (and the test doubles) have no Settings::deadline_changes.
template <class Settings, class = void>
struct has_deadline_changes : std::false_type {};
template <class Settings>
struct has_deadline_changes<Settings, std::void_t<decltype(std::declval<Settings&>().deadline_changes)>>
    : std::true_type {};

template <class Traits>
const char* status_text(typename Traits::Status s) {
  if constexpr (has_static_to_string<Traits>::value)
    return Traits::to_string(s);
  else
    return to_string(s);  // NAME::to_string, by argument-dependent lookup
}

}  // namespace generated_mpc_detail

template <class Traits>
class GeneratedMpc : public Controller {
 public:
  using Scalar = typename Traits::Scalar;

  explicit GeneratedMpc(std::string name)
      : name_(std::move(name)), storage_(std::make_unique<Storage>()) {
    for (int i = 0; i < Traits::kNumStates; ++i) {
      const std::string s = generated_mpc_detail::state_name<Traits>(i);
      state_ref_[i] = bind_state_reference(s, name_);
      state_meas_[i] = bind_measured_state(s, name_);
      if (s == "vy") dynamic_ = true;
    }
    for (int i = 0; i < Traits::kNumInputs; ++i) {
      const std::string s = generated_mpc_detail::input_name<Traits>(i);
      input_ref_[i] = bind_input_reference(s, name_);
      input_cmd_[i] = bind_command(s, name_);
      if (s == "a") commands_a_ = true;
    }
    for (int i = 0; i < Traits::kNumParameters; ++i)
      param_[i] = bind_parameter(generated_mpc_detail::parameter_name<Traits>(i), name_);
    storage_->settings = Traits::default_settings();
    bind_runtime_values();
    reset();
  }

  std::string name() const override { return name_; }
  int horizon() const override { return Traits::kHorizon; }
  double sampling_time() const override { return static_cast<double>(Traits::kSamplingTime); }
  std::vector<double> stage_times() const override {
    if constexpr (generated_mpc_detail::has_stage_duration<Traits>::value) {
      std::vector<double> t(static_cast<std::size_t>(Traits::kHorizon) + 1, 0.0);
      for (int i = 0; i < Traits::kHorizon; ++i)
        t[static_cast<std::size_t>(i) + 1] = t[static_cast<std::size_t>(i)] + static_cast<double>(Traits::stage_duration(i));
      return t;
    } else {
      return Controller::stage_times();
    }
  }
  bool commands_acceleration() const override { return commands_a_; }
  ReferenceModel reference_model() const override {
    return dynamic_ ? ReferenceModel::kSteadyState : ReferenceModel::kKinematic;
  }
  bool set_deadline_changes(int changes) override {
    if constexpr (generated_mpc_detail::has_deadline_changes<typename Traits::Settings>::value) {
      storage_->settings.deadline_changes = changes;
      return true;
    } else {
      (void)changes;
      return false;
    }
  }
  void reset() override {
    generated_mpc_detail::reset_workspace<Traits>(storage_->workspace);
    storage_->input = {};
    if constexpr (generated_mpc_detail::has_default_data<Traits>::value) Traits::default_data(storage_->input);
    for (const RuntimeSlot& slot : runtime_slots_)
      if (slot.overridden) runtime_scalars()[slot.offset] = static_cast<Scalar>(slot.value);
  }

  std::vector<RuntimeValue> runtime_values() const override {
    std::vector<RuntimeValue> out;
    for (const RuntimeSlot& slot : runtime_slots_)
      out.push_back({slot.name, static_cast<double>(runtime_scalars()[slot.offset])});
    return out;
  }
  bool set_runtime_value(const std::string& name, double value) override {
    for (RuntimeSlot& slot : runtime_slots_)
      if (slot.name == name) {
        slot.overridden = true;
        slot.value = value;
        runtime_scalars()[slot.offset] = static_cast<Scalar>(value);
        return true;
      }
    return false;
  }

  ControllerOutput compute(const ControllerInput& in) override {
    if (static_cast<int>(in.stages.size()) < Traits::kHorizon + 1)
      throw std::invalid_argument(name_ + ": needs " + std::to_string(Traits::kHorizon + 1) + " stages");
    auto& q = storage_->input;
    for (int j = 0; j < Traits::kNumStates; ++j) q.x0[j] = static_cast<Scalar>(in.state.*state_meas_[j]);
    for (int i = 0; i <= Traits::kHorizon; ++i)
      for (int j = 0; j < Traits::kNumStates; ++j) q.zref[i][j] = static_cast<Scalar>(in.stages[i].*state_ref_[j]);
    for (int i = 0; i < Traits::kHorizon; ++i) {
      for (int j = 0; j < Traits::kNumInputs; ++j) q.uref[i][j] = static_cast<Scalar>(in.stages[i].*input_ref_[j]);
      for (int j = 0; j < Traits::kNumParameters; ++j) q.param[i][j] = static_cast<Scalar>(in.stages[i].*param_[j]);
    }
    for (int j = 0; j < Traits::kNumInputs; ++j) q.u_prev[j] = static_cast<Scalar>(in.u_prev.*input_cmd_[j]);

    observe_input(q);
    const auto status = Traits::solve(q, storage_->settings, storage_->workspace, storage_->solution,
                                      storage_->info);
    ControllerOutput out;
    out.u = in.u_prev;
    // Statuses 0 (optimal), 1 (iteration limit) and "deadline" (the fallback within the hard input
    // limits) come with a usable u; after the others, or a non-finite u, the stage-0 reference input
    // is applied so one bad solve does not crash the car.
    out.status_text = generated_mpc_detail::status_text<Traits>(status);
    out.deadline = std::string(out.status_text) == "deadline";
    bool usable = static_cast<int>(status) <= 1 || out.deadline;
    for (int j = 0; j < Traits::kNumInputs; ++j) {
      const double u = static_cast<double>(storage_->solution.u[0][j]);
      usable = usable && std::isfinite(u);
      out.u.*input_cmd_[j] = u;
    }
    if (!usable)
      for (int j = 0; j < Traits::kNumInputs; ++j) out.u.*input_cmd_[j] = in.stages[0].*input_ref_[j];
    out.iterations = storage_->info.iterations;
    out.status = static_cast<int>(status);
    return out;
  }


 protected:
  // Sees every filled solver input just before its solve: tools that record the closed loop's
  // QPs (the benchmarks) override it instead of copying this adapter.
  virtual void observe_input(const typename Traits::Input& input) { (void)input; }

 private:
  // A horizon-wide scalar of the run-time data: where it sits among RuntimeData's Scalars and
  // the value that replaces the description's (default_data) after every reset.
  struct RuntimeSlot {
    std::string name;
    int offset = 0;
    bool overridden = false;
    double value = 0.0;
  };

  // RuntimeData as the flat Scalars kRuntimeFields describes (empty without run-time data).
  Scalar* runtime_scalars() {
    if constexpr (generated_mpc_detail::has_runtime_fields<Traits>::value)
      return reinterpret_cast<Scalar*>(&storage_->input.data);
    else
      return nullptr;
  }
  const Scalar* runtime_scalars() const { return const_cast<GeneratedMpc*>(this)->runtime_scalars(); }

  // Names the fields with one value for the whole horizon (stages == 1): a diagonal weight's
  // entries by state (Q, P) or input (R, S), a named field's by its members. Per-stage fields and
  // full matrices are left out.
  void bind_runtime_values() {
    if constexpr (generated_mpc_detail::has_runtime_fields<Traits>::value) {
      for (int f = 0; f < Traits::kNumRuntimeFields; ++f) {
        const auto& field = Traits::runtime_field(f);
        if (field.stages != 1) continue;
        const std::string name = field.name, members = field.members;
        std::vector<std::string> entries;
        if (members == "diagonal") {
          const bool by_state = field.per_stage == Traits::kNumStates && (name == "Q" || name == "P");
          const bool by_input = field.per_stage == Traits::kNumInputs && (name == "R" || name == "S");
          for (int i = 0; i < field.per_stage && (by_state || by_input); ++i)
            entries.push_back(by_state ? generated_mpc_detail::state_name<Traits>(i)
                                       : generated_mpc_detail::input_name<Traits>(i));
        } else if (members != "row-major") {
          std::size_t start = 0;
          while (start < members.size()) {
            const std::size_t end = std::min(members.find(' ', start), members.size());
            entries.push_back(members.substr(start, end - start));
            start = end + 1;
          }
        }
        if (static_cast<int>(entries.size()) != field.per_stage) continue;
        for (int i = 0; i < field.per_stage; ++i)
          runtime_slots_.push_back({name + "." + entries[static_cast<std::size_t>(i)], field.offset + i});
      }
    }
  }

  // Heap-allocated once: workspaces of long horizons are too big for the stack.
  struct Storage {
    typename Traits::Input input{};
    typename Traits::Settings settings{};
    typename Traits::Workspace workspace{};
    typename Traits::Solution solution{};
    typename Traits::Info info{};
  };

  std::string name_;
  std::unique_ptr<Storage> storage_;
  StateField state_ref_[Traits::kNumStates]{};
  MeasuredField state_meas_[Traits::kNumStates]{};
  StateField input_ref_[Traits::kNumInputs]{};
  CommandField input_cmd_[Traits::kNumInputs]{};
  StateField param_[Traits::kParameterSlots]{};
  std::vector<RuntimeSlot> runtime_slots_;
  bool dynamic_ = false;
  bool commands_a_ = false;
};

}  // namespace mpcgen::sim
