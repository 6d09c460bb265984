// Lateral axle force as a function of slip angle: linear (thesis 4.2.1) or Pacejka's magic
// formula, which saturates at mu * Fz the way a real road does.
#pragma once

#include "mpcgen/sim/vehicle/vehicle_params.h"

namespace mpcgen::sim {

// F(alpha) = -D sin(C atan(B alpha - E (B alpha - atan(B alpha)))); the minus sign gives the
// thesis convention F = -C alpha near zero slip.
struct PacejkaCoefficients {
  double B = 0.0;  // stiffness factor [1/rad]
  double C = 0.0;  // shape factor
  double D = 0.0;  // peak force [N] = mu * Fz
  double E = 0.0;  // curvature factor
};

double pacejka_lateral_force(const PacejkaCoefficients& k, double alpha);

// Chooses D = mu Fz and B = stiffness / (C D), so the slope at zero slip equals the linear tyre's
// cornering stiffness and the two plants agree for small slip. C = 1.9, E = 0.97 are Pacejka's
// passenger-car dry-road shape values.
PacejkaCoefficients pacejka_for_axle(double cornering_stiffness, double axle_load, double mu,
                                     double shape_c = 1.9, double curvature_e = 0.97);

class TyreModel {
 public:
  enum class Kind { kLinear, kPacejka };

  static TyreModel linear(const VehicleParams& p);
  static TyreModel pacejka(const VehicleParams& p);

  Kind kind() const { return kind_; }
  double front_force(double alpha) const;  // F12 [N]
  double rear_force(double alpha) const;   // F34 [N]
  const PacejkaCoefficients& front_pacejka() const { return front_; }
  const PacejkaCoefficients& rear_pacejka() const { return rear_; }

 private:
  Kind kind_ = Kind::kLinear;
  double cf_ = 0.0, cr_ = 0.0;
  PacejkaCoefficients front_, rear_;
};

}  // namespace mpcgen::sim
