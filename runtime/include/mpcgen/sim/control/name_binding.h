// Maps the names a problem description gives its states, inputs and parameters to the harness's
// fields. Unknown names throw std::invalid_argument naming the variant, so a new variant with a
// new state fails loudly at start-up instead of being fed zeros.
#pragma once

#include <string>

#include "mpcgen/sim/reference/stage_reference.h"
#include "mpcgen/sim/vehicle/vehicle_state.h"

namespace mpcgen::sim {

using StateField = double StageReference::*;
using MeasuredField = double VehicleState::*;
using CommandField = double Command::*;

StateField bind_state_reference(const std::string& name, const std::string& variant);   // X Y psi v vx vy r
MeasuredField bind_measured_state(const std::string& name, const std::string& variant);  // v -> vx
StateField bind_input_reference(const std::string& name, const std::string& variant);   // delta a
CommandField bind_command(const std::string& name, const std::string& variant);         // delta a
StateField bind_parameter(const std::string& name, const std::string& variant);         // a -> a_param

}  // namespace mpcgen::sim
