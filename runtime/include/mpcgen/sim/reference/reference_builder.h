// find_input() of thesis fig. 6.1.1: reference states and inputs at the selected waypoints.
#pragma once

#include <vector>

#include "mpcgen/sim/road/path.h"
#include "mpcgen/sim/reference/speed_profile.h"
#include "mpcgen/sim/reference/stage_reference.h"
#include "mpcgen/sim/vehicle/vehicle_params.h"
#include "mpcgen/sim/reference/waypoint_finder.h"

namespace mpcgen::sim {

enum class ReferenceModel {
  // Thesis 5.6.2: delta_ref = atan(L kappa) (the thesis's atan(L dtheta / (Ts v)) with the heading
  // change per stage written as the path's curvature); vy = 0, r = v kappa.
  kKinematic,
  // Steady-state cornering of the linear bicycle: delta_ref = atan(L kappa) + K_us v^2 kappa,
  // vy_ref = v kappa (lr - m lf v^2 / (L Cr)), r_ref = v kappa, and psi_ref = path heading minus
  // the steady side-slip angle atan(vy / vx), so the reference does not fight the slip a
  // cornering car needs.
  kSteadyState,
};

struct AccelerationLimits {
  double min = -5.0;  // [m/s^2]
  double max = 1.0;
};

class ReferenceBuilder {
 public:
  ReferenceBuilder(const Path& path, const SpeedProfile& profile, VehicleParams params,
                   ReferenceModel model, AccelerationLimits limits = {});

  // One StageReference per stage: at the selected waypoints, or interpolated between waypoints
  // at the stages' arc lengths when the selection says so. psi_ref is unwrapped to lie within pi
  // of the vehicle heading at stage 0 and continuous along the horizon.
  void build(const WaypointSelection& stages, double vehicle_psi, std::vector<StageReference>& out) const;

  ReferenceModel model() const { return model_; }

 private:
  const Path& path_;
  const SpeedProfile& profile_;
  VehicleParams params_;
  ReferenceModel model_;
  AccelerationLimits limits_;
};

// The steering angle that holds curvature kappa at speed v under the given model.
double reference_steering(const VehicleParams& p, ReferenceModel model, double kappa, double v);

}  // namespace mpcgen::sim
