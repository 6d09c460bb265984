#include "mpcgen/sim/vehicle/tyre_model.h"

#include <cmath>

namespace mpcgen::sim {

double pacejka_lateral_force(const PacejkaCoefficients& k, double alpha) {
  const double ba = k.B * alpha;
  return -k.D * std::sin(k.C * std::atan(ba - k.E * (ba - std::atan(ba))));
}

PacejkaCoefficients pacejka_for_axle(double cornering_stiffness, double axle_load, double mu,
                                     double shape_c, double curvature_e) {
  PacejkaCoefficients k;
  k.C = shape_c;
  k.D = mu * axle_load;
  k.B = cornering_stiffness / (shape_c * k.D);
  k.E = curvature_e;
  return k;
}

TyreModel TyreModel::linear(const VehicleParams& p) {
  TyreModel t;
  t.kind_ = Kind::kLinear;
  t.cf_ = p.cf;
  t.cr_ = p.cr;
  return t;
}

TyreModel TyreModel::pacejka(const VehicleParams& p) {
  TyreModel t;
  t.kind_ = Kind::kPacejka;
  t.cf_ = p.cf;
  t.cr_ = p.cr;
  t.front_ = pacejka_for_axle(p.cf, p.front_axle_load(), p.mu, p.pacejka_c, p.pacejka_e);
  t.rear_ = pacejka_for_axle(p.cr, p.rear_axle_load(), p.mu, p.pacejka_c, p.pacejka_e);
  return t;
}

double TyreModel::front_force(double alpha) const {
  return kind_ == Kind::kLinear ? -cf_ * alpha : pacejka_lateral_force(front_, alpha);
}

double TyreModel::rear_force(double alpha) const {
  return kind_ == Kind::kLinear ? -cr_ * alpha : pacejka_lateral_force(rear_, alpha);
}

}  // namespace mpcgen::sim
