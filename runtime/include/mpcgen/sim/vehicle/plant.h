// The vehicle() block of thesis fig. 6.1.1: holds the true state and advances it under a command.
#pragma once

#include <memory>
#include <string>

#include "mpcgen/sim/vehicle/tyre_model.h"
#include "mpcgen/sim/vehicle/vehicle_params.h"
#include "mpcgen/sim/vehicle/vehicle_state.h"

namespace mpcgen::sim {

class Plant {
 public:
  virtual ~Plant() = default;
  virtual std::string name() const = 0;
  virtual void reset(const VehicleState& state) = 0;
  virtual const VehicleState& state() const = 0;
  // Holds u constant (zero-order hold) for dt seconds.
  virtual void advance(const Command& u, double dt) = 0;
};

// Default RK4 sub-step: 1 ms, ten per 10 ms controller period.
inline constexpr double kDefaultMaxSubstep = 1e-3;

// Thesis 4.1.1: X' = v cos psi, Y' = v sin psi, psi' = v tan(delta) / L, v' = a.
class KinematicPlant : public Plant {
 public:
  explicit KinematicPlant(VehicleParams params, double max_substep = kDefaultMaxSubstep);
  std::string name() const override { return "kinematic"; }
  void reset(const VehicleState& state) override;
  const VehicleState& state() const override { return state_; }
  void advance(const Command& u, double dt) override;

 private:
  VehicleParams params_;
  double max_substep_;
  VehicleState state_;
};

// Thesis 4.2.1, bicycle model with the acceleration input a acting at the CoG.
class DynamicPlant : public Plant {
 public:
  DynamicPlant(VehicleParams params, TyreModel tyres, double max_substep = kDefaultMaxSubstep);
  std::string name() const override;
  void reset(const VehicleState& state) override;
  const VehicleState& state() const override { return state_; }
  void advance(const Command& u, double dt) override;

  // Slip angles use max(vx, kMinSlipSpeed) so the model stays finite near standstill; the
  // simulated scenarios never drive that slowly.
  static constexpr double kMinSlipSpeed = 1.0;

 private:
  VehicleParams params_;
  TyreModel tyres_;
  double max_substep_;
  VehicleState state_;
};

enum class PlantKind { kKinematic, kDynamicLinear, kDynamicPacejka };

PlantKind parse_plant_kind(const std::string& text);  // "kinematic", "linear", "pacejka"
std::unique_ptr<Plant> make_plant(PlantKind kind, const VehicleParams& params,
                                  double max_substep = kDefaultMaxSubstep);

}  // namespace mpcgen::sim
