#include "mpcgen/sim/reference/reference_builder.h"

#include <algorithm>
#include <cmath>

namespace mpcgen::sim {

namespace {

double unwrap_near(double angle, double reference) {
  return reference + std::remainder(angle - reference, 2.0 * M_PI);
}

}  // namespace

double reference_steering(const VehicleParams& p, ReferenceModel model, double kappa, double v) {
  const double kinematic = std::atan(p.wheelbase() * kappa);
  if (model == ReferenceModel::kKinematic) return kinematic;
  return kinematic + p.understeer_gradient() * v * v * kappa;
}

ReferenceBuilder::ReferenceBuilder(const Path& path, const SpeedProfile& profile, VehicleParams params,
                                   ReferenceModel model, AccelerationLimits limits)
    : path_(path), profile_(profile), params_(params), model_(model), limits_(limits) {}

void ReferenceBuilder::build(const WaypointSelection& stages, double vehicle_psi,
                             std::vector<StageReference>& out) const {
  const std::size_t n = stages.index.size();
  out.resize(n);
  double previous_psi = vehicle_psi;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = stages.index[i];
    double x = path_[k].x, y = path_[k].y, heading = path_[k].heading, kappa = path_[k].curvature;
    double v = profile_.speed[k], accel = profile_.acceleration[k];
    if (stages.interpolated) {
      const PathPoint p = interpolate_at(path_, stages.s[i], k > 0 ? k - 1 : 0);
      const std::size_t a = p.segment, b = a + 1;
      x = p.x, y = p.y, heading = p.heading, kappa = p.curvature;
      v = profile_.speed[a] + p.t * (profile_.speed[b] - profile_.speed[a]);
      accel = profile_.acceleration[a] + p.t * (profile_.acceleration[b] - profile_.acceleration[a]);
    }
    StageReference& ref = out[i];
    ref.waypoint = k;
    ref.X = x;
    ref.Y = y;
    ref.v = v;
    ref.vx = v;
    ref.r = v * kappa;
    ref.vy = 0.0;
    if (model_ == ReferenceModel::kSteadyState) {
      const VehicleParams& p = params_;
      ref.vy = v * kappa * (p.lr - p.mass * p.lf * v * v / (p.wheelbase() * p.cr));
      if (v > 0.0) heading -= std::atan2(ref.vy, v);
    }
    ref.psi = unwrap_near(heading, previous_psi);
    previous_psi = ref.psi;
    ref.delta = reference_steering(params_, model_, kappa, v);
    ref.a = std::clamp(accel, limits_.min, limits_.max);
    ref.a_param = ref.a;
  }
}

}  // namespace mpcgen::sim
