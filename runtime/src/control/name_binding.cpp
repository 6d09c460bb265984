#include "mpcgen/sim/control/name_binding.h"

#include <stdexcept>

namespace mpcgen::sim {

namespace {

[[noreturn]] void unknown(const char* kind, const std::string& name, const std::string& variant,
                          const char* known) {
  throw std::invalid_argument(variant + ": the harness has no " + kind + " named '" + name +
                              "' (known: " + known + ")");
}

}  // namespace

StateField bind_state_reference(const std::string& n, const std::string& variant) {
  if (n == "X") return &StageReference::X;
  if (n == "Y") return &StageReference::Y;
  if (n == "psi") return &StageReference::psi;
  if (n == "v") return &StageReference::v;
  if (n == "vx") return &StageReference::vx;
  if (n == "vy") return &StageReference::vy;
  if (n == "r") return &StageReference::r;
  unknown("state", n, variant, "X, Y, psi, v, vx, vy, r");
}

MeasuredField bind_measured_state(const std::string& n, const std::string& variant) {
  if (n == "X") return &VehicleState::X;
  if (n == "Y") return &VehicleState::Y;
  if (n == "psi") return &VehicleState::psi;
  // The kinematic model's v is measured as the body-frame longitudinal speed: on the dynamic
  // plant that is the speed component along the heading the kinematic model moves along.
  if (n == "v" || n == "vx") return &VehicleState::vx;
  if (n == "vy") return &VehicleState::vy;
  if (n == "r") return &VehicleState::r;
  unknown("state", n, variant, "X, Y, psi, v, vx, vy, r");
}

StateField bind_input_reference(const std::string& n, const std::string& variant) {
  if (n == "delta") return &StageReference::delta;
  if (n == "a") return &StageReference::a;
  unknown("input", n, variant, "delta, a");
}

CommandField bind_command(const std::string& n, const std::string& variant) {
  if (n == "delta") return &Command::delta;
  if (n == "a") return &Command::a;
  unknown("input", n, variant, "delta, a");
}

StateField bind_parameter(const std::string& n, const std::string& variant) {
  if (n == "a") return &StageReference::a_param;
  unknown("parameter", n, variant, "a");
}

}  // namespace mpcgen::sim
