#include "mpcgen/sim/vehicle/plant.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mpcgen/sim/vehicle/rk4.h"

namespace mpcgen::sim {

KinematicPlant::KinematicPlant(VehicleParams params, double max_substep)
    : params_(params), max_substep_(max_substep) {}

void KinematicPlant::reset(const VehicleState& state) {
  state_ = state;
  state_.vy = 0.0;  // the kinematic model has no side slip or independent yaw rate
  state_.r = 0.0;
}

void KinematicPlant::advance(const Command& u, double dt) {
  const double wheelbase = params_.wheelbase();
  const double tan_delta = std::tan(u.delta);
  auto f = [&](const StateVector<4>& z) {
    return StateVector<4>{z[3] * std::cos(z[2]), z[3] * std::sin(z[2]), z[3] * tan_delta / wheelbase,
                          u.a};
  };
  const StateVector<4> z =
      rk4_integrate<4>(f, {state_.X, state_.Y, state_.psi, state_.vx}, dt, max_substep_);
  state_.X = z[0];
  state_.Y = z[1];
  state_.psi = z[2];
  state_.vx = z[3];
  state_.r = z[3] * tan_delta / wheelbase;  // reported for logging; not an integrated state
}

DynamicPlant::DynamicPlant(VehicleParams params, TyreModel tyres, double max_substep)
    : params_(params), tyres_(tyres), max_substep_(max_substep) {}

std::string DynamicPlant::name() const {
  return tyres_.kind() == TyreModel::Kind::kLinear ? "dynamic-linear" : "dynamic-pacejka";
}

void DynamicPlant::reset(const VehicleState& state) { state_ = state; }

void DynamicPlant::advance(const Command& u, double dt) {
  const VehicleParams& p = params_;
  const double sd = std::sin(u.delta), cd = std::cos(u.delta);
  auto f = [&](const StateVector<6>& z) {
    const double psi = z[2], vx = z[3], vy = z[4], r = z[5];
    const double vx_slip = std::max(vx, kMinSlipSpeed);
    const double alpha_front = std::atan((vy + p.lf * r) / vx_slip) - u.delta;
    const double alpha_rear = std::atan((vy - p.lr * r) / vx_slip);
    const double f12 = tyres_.front_force(alpha_front);
    const double f34 = tyres_.rear_force(alpha_rear);
    return StateVector<6>{vx * std::cos(psi) - vy * std::sin(psi),
                          vx * std::sin(psi) + vy * std::cos(psi),
                          r,
                          r * vy - f12 * sd / p.mass + u.a,
                          -r * vx + (f34 + f12 * cd) / p.mass,
                          (p.lf * f12 * cd - p.lr * f34) / p.yaw_inertia};
  };
  const StateVector<6> z = rk4_integrate<6>(
      f, {state_.X, state_.Y, state_.psi, state_.vx, state_.vy, state_.r}, dt, max_substep_);
  state_ = {z[0], z[1], z[2], z[3], z[4], z[5]};
}

PlantKind parse_plant_kind(const std::string& text) {
  if (text == "kinematic") return PlantKind::kKinematic;
  if (text == "linear" || text == "dynamic" || text == "dynamic-linear") return PlantKind::kDynamicLinear;
  if (text == "pacejka" || text == "dynamic-pacejka") return PlantKind::kDynamicPacejka;
  throw std::invalid_argument("unknown plant '" + text + "' (expected kinematic, linear or pacejka)");
}

std::unique_ptr<Plant> make_plant(PlantKind kind, const VehicleParams& params, double max_substep) {
  switch (kind) {
    case PlantKind::kKinematic:
      return std::make_unique<KinematicPlant>(params, max_substep);
    case PlantKind::kDynamicLinear:
      return std::make_unique<DynamicPlant>(params, TyreModel::linear(params), max_substep);
    case PlantKind::kDynamicPacejka:
      return std::make_unique<DynamicPlant>(params, TyreModel::pacejka(params), max_substep);
  }
  throw std::invalid_argument("unknown plant kind");
}

}  // namespace mpcgen::sim
