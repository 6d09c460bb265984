#include <gtest/gtest.h>

#include <cmath>

#include "mpcgen/sim/vehicle/plant.h"

namespace mpcgen::sim {
namespace {

VehicleState moving(double v) {
  VehicleState s;
  s.vx = v;
  return s;
}

TEST(KinematicPlant, DrivesStraightAtConstantSpeed) {
  KinematicPlant plant{VehicleParams{}};
  plant.reset(moving(10.0));
  for (int i = 0; i < 100; ++i) plant.advance({0.0, 0.0}, 0.01);
  EXPECT_NEAR(plant.state().X, 10.0, 1e-12);
  EXPECT_NEAR(plant.state().Y, 0.0, 1e-12);
  EXPECT_NEAR(plant.state().vx, 10.0, 1e-12);
}

TEST(KinematicPlant, AccelerationIntegratesToSpeedAndDistance) {
  KinematicPlant plant{VehicleParams{}};
  plant.reset(moving(5.0));
  plant.advance({0.0, 1.0}, 2.0);
  EXPECT_NEAR(plant.state().vx, 7.0, 1e-12);
  EXPECT_NEAR(plant.state().X, 5.0 * 2.0 + 0.5 * 1.0 * 4.0, 1e-9);
}

TEST(KinematicPlant, ConstantSteeringDrivesCircleOfRadiusLOverTanDelta) {
  const VehicleParams p;
  const double delta = 0.2, v = 5.0;
  const double radius = p.wheelbase() / std::tan(delta);
  KinematicPlant plant{p};
  plant.reset(moving(v));
  for (int i = 0; i < 500; ++i) {
    plant.advance({delta, 0.0}, 0.01);
    const VehicleState& s = plant.state();
    // The circle is centred to the left of the start: (0, R).
    ASSERT_NEAR(std::hypot(s.X, s.Y - radius), radius, 1e-8) << "step " << i;
  }
  EXPECT_NEAR(plant.state().psi, v / radius * 5.0, 1e-9);
}

TEST(DynamicPlant, DrivesStraightWithoutSlip) {
  for (PlantKind kind : {PlantKind::kDynamicLinear, PlantKind::kDynamicPacejka}) {
    auto plant = make_plant(kind, VehicleParams{});
    plant->reset(moving(12.0));
    plant->advance({0.0, 0.0}, 1.0);
    EXPECT_NEAR(plant->state().X, 12.0, 1e-9);
    EXPECT_NEAR(plant->state().Y, 0.0, 1e-12);
    EXPECT_NEAR(plant->state().vy, 0.0, 1e-12);
    EXPECT_NEAR(plant->state().r, 0.0, 1e-12);
  }
}

// Steady-state cornering of the linear bicycle: r = v delta / (L + K_us v^2),
// K_us = m / L (lr / Cf - lf / Cr). Small steering keeps the small-angle formula exact to ~0.1%.
double steady_yaw_rate_after(PlantKind kind, double v, double delta) {
  const VehicleParams p;
  auto plant = make_plant(kind, p);
  plant->reset(moving(v));
  for (int i = 0; i < 2000; ++i) {  // 20 s: the yaw mode settles in well under a second
    const VehicleState& s = plant->state();
    plant->advance({delta, 20.0 * (v - s.vx)}, 0.01);  // hold the speed against tyre drag
  }
  return plant->state().r;
}

TEST(DynamicPlant, LinearTyresMatchUndersteerGradientFormula) {
  const VehicleParams p;
  for (double v : {8.0, 15.0, 25.0}) {
    const double delta = 0.02;
    const double expected = v * delta / (p.wheelbase() + p.understeer_gradient() * v * v);
    EXPECT_NEAR(steady_yaw_rate_after(PlantKind::kDynamicLinear, v, delta), expected, 2e-3 * expected)
        << "v = " << v;
  }
}

TEST(DynamicPlant, PacejkaTyresAgreeWithLinearAtSmallSlip) {
  const VehicleParams p;
  const double v = 15.0, delta = 0.005;
  const double expected = v * delta / (p.wheelbase() + p.understeer_gradient() * v * v);
  EXPECT_NEAR(steady_yaw_rate_after(PlantKind::kDynamicPacejka, v, delta), expected, 1e-2 * expected);
}

TEST(TyreModel, PacejkaSaturatesAtFrictionTimesLoadWithLinearSlope) {
  const VehicleParams p;
  const TyreModel tyres = TyreModel::pacejka(p);
  const double peak = p.mu * p.front_axle_load();
  for (double alpha = -1.5; alpha <= 1.5; alpha += 1e-3)
    ASSERT_LE(std::fabs(tyres.front_force(alpha)), peak * (1 + 1e-12)) << alpha;
  EXPECT_NEAR(tyres.front_force(1e-6) / 1e-6, -p.cf, 1e-3 * p.cf);
  EXPECT_NEAR(tyres.rear_force(-1e-6) / -1e-6, -p.cr, 1e-3 * p.cr);
  double max_force = 0.0;
  for (double alpha = 0.0; alpha <= 0.6; alpha += 1e-4)
    max_force = std::max(max_force, std::fabs(tyres.front_force(alpha)));
  EXPECT_NEAR(max_force, peak, 1e-6 * peak);
}

// RK4 is fourth order: halving the sub-step divides the error by ~16.
TEST(DynamicPlant, Rk4ConvergesAtFourthOrder) {
  VehicleState start = moving(10.0);
  start.vy = 0.3;
  start.r = 0.4;
  auto final_state = [&](double substep) {
    DynamicPlant plant{VehicleParams{}, TyreModel::pacejka(VehicleParams{}), substep};
    plant.reset(start);
    plant.advance({0.08, 0.5}, 0.64);
    return plant.state();
  };
  const VehicleState exact = final_state(1e-5);
  auto error = [&](double h) {
    const VehicleState s = final_state(h);
    return std::hypot(s.X - exact.X, s.Y - exact.Y) + std::fabs(s.psi - exact.psi) +
           std::fabs(s.vy - exact.vy) + std::fabs(s.r - exact.r);
  };
  const double e1 = error(0.016), e2 = error(0.008), e3 = error(0.004);
  // Observed order log2(e(h) / e(h/2)) within half an order of 4.
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.5) << e1 << " " << e2;
  EXPECT_NEAR(std::log2(e2 / e3), 4.0, 0.5) << e2 << " " << e3;
}

TEST(Plant, ParsesNames) {
  EXPECT_EQ(parse_plant_kind("kinematic"), PlantKind::kKinematic);
  EXPECT_EQ(parse_plant_kind("linear"), PlantKind::kDynamicLinear);
  EXPECT_EQ(parse_plant_kind("pacejka"), PlantKind::kDynamicPacejka);
  EXPECT_THROW(parse_plant_kind("boat"), std::invalid_argument);
}

}  // namespace
}  // namespace mpcgen::sim
