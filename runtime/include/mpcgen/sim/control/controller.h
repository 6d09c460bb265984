// The MPC() block: anything that turns the measured state and the horizon's references into a
// command. GeneratedMpc<Traits> adapts every generated solver to this interface.
#pragma once

#include <string>
#include <vector>

#include "mpcgen/sim/reference/reference_builder.h"
#include "mpcgen/sim/reference/stage_reference.h"
#include "mpcgen/sim/vehicle/vehicle_state.h"

namespace mpcgen::sim {

struct ControllerInput {
  const VehicleState& state;
  const std::vector<StageReference>& stages;  // horizon() + 1 entries: zref_0 .. zref_Hp
  const Command& u_prev;                      // command applied during the previous period
};

// One scalar of a generated solver's run-time data (docs/emitted-api.md "Run-time data") that holds
// a single value for the whole horizon: "Q.X", "R.delta", "P.psi", "tube_soft.weight".
struct RuntimeValue {
  std::string name;
  double value = 0.0;
};

struct ControllerOutput {
  Command u;               // u*_0; `a` is only meaningful if commands_acceleration()
  int iterations = 0;      // solver iterations
  int status = 0;          // solver status code, 0 = optimal
  const char* status_text = "optimal";
  bool deadline = false;   // the solve hit its work bound (deadline mode): u is the solver's admissible fallback
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  virtual int horizon() const = 0;             // Hp
  virtual double sampling_time() const = 0;    // Ts [s]
  // Start time of each stage 0..Hp relative to now [s]: i Ts unless the stages differ in length
  // (horizon.stage_durations); the references are spaced along the road by these times.
  virtual std::vector<double> stage_times() const {
    std::vector<double> t(static_cast<std::size_t>(horizon()) + 1);
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<double>(i) * sampling_time();
    return t;
  }
  virtual bool commands_acceleration() const = 0;  // has input "a": the coupled strategy
  virtual ReferenceModel reference_model() const = 0;  // how find_input should build references
  virtual void reset() = 0;                    // forget warm starts
  // Deadline mode: at most `changes` active-set changes per solve (Settings::deadline_changes,
  // docs/emitted-api.md). False if the controller has no such setting.
  virtual bool set_deadline_changes(int changes) {
    (void)changes;
    return false;
  }
  // The run-time values the controller solves with now (empty: none), in the order of the
  // solver's RuntimeData.
  virtual std::vector<RuntimeValue> runtime_values() const { return {}; }
  // Solves with `value` for the run-time value `name` from now on (reset() keeps it). False if
  // the controller has no such value.
  virtual bool set_runtime_value(const std::string& name, double value) {
    (void)name;
    (void)value;
    return false;
  }
  virtual ControllerOutput compute(const ControllerInput& input) = 0;
};

}  // namespace mpcgen::sim
