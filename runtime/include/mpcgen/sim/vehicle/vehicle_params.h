// Vehicle and road constants shared by plants, reference generation and the speed profiler.
// Defaults: Cadillac SRX from M. Althoff and J. M. Dolan, "Online Verification of Automated Road
// Vehicles Using Reachability Analysis", IEEE Trans. Robotics 30(4), 2014 (the thesis gives none).
#pragma once

namespace mpcgen::sim {

struct VehicleParams {
  double mass = 2278.0;         // m [kg]
  double yaw_inertia = 3210.0;  // Iz [kg m^2]
  double lf = 1.292;            // CoG to front axle [m]
  double lr = 1.515;            // CoG to rear axle [m]
  double cf = 1.08e5;           // front axle cornering stiffness [N/rad]
  double cr = 1.08e5;           // rear axle cornering stiffness [N/rad]
  double gravity = 9.81;        // g [m/s^2]
  double mu = 0.7;              // road friction coefficient
  double pacejka_c = 1.9;       // Pacejka shape factor C (tyre_model.h)
  double pacejka_e = 0.97;      // Pacejka curvature factor E

  double wheelbase() const { return lf + lr; }
  // Static axle loads: the Pacejka tyre saturates at mu times these.
  double front_axle_load() const { return mass * gravity * lr / wheelbase(); }
  double rear_axle_load() const { return mass * gravity * lf / wheelbase(); }
  // Understeer gradient K_us [rad/(m/s^2)] of the linear bicycle: delta = L kappa + K_us v^2 kappa.
  double understeer_gradient() const { return mass / wheelbase() * (lr / cf - lf / cr); }
};

}  // namespace mpcgen::sim
