// Vehicle and tyre parameters by name (the presets) or from a YAML file (docs/simulator.md):
//   mass: 3.74            # kg
//   yaw_inertia: 0.04712  # kg m^2
//   lf: 0.15875           # m, CoG to front axle
//   lr: 0.17145           # m, CoG to rear axle
//   cf: 94.3              # N/rad, front axle cornering stiffness
//   cr: 100.9             # N/rad, rear axle cornering stiffness
//   mu: 1.0489            # road friction coefficient
//   pacejka_c: 1.9        # optional, Pacejka shape factor
//   pacejka_e: 0.97       # optional, Pacejka curvature factor
//   gravity: 9.81         # optional, m/s^2
// Every key but the optional ones is required; an unknown key, a missing one or a value that is
// not a positive finite number is an error naming FILE:LINE:COLUMN.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "mpcgen/sim/vehicle/vehicle_params.h"

namespace mpcgen::sim {

class VehicleFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "srx": the Cadillac SRX of the thesis reproduction (VehicleParams' defaults);
// "f1tenth": the 1:10 car of the F1TENTH gym (f1tenth_gym, f110_env.py default parameters);
// "bmw320i": the BMW 320i of the CommonRoad vehicle models (vehicle 2) on the thesis's road.
std::vector<std::string> vehicle_preset_names();
VehicleParams vehicle_preset(const std::string& name);  // throws std::invalid_argument

VehicleParams parse_vehicle_yaml(const std::string& text, const std::string& file);
VehicleParams load_vehicle_yaml(const std::string& file);

// A preset name, or else a YAML file.
VehicleParams vehicle_from_option(const std::string& preset_or_file);

}  // namespace mpcgen::sim
