// The thesis corner driven by a controller on a fresh plant, the scenario the closed-loop tests
// share.
#pragma once

#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/road/thesis_corner.h"

namespace mpcgen::sim {

inline RunResult drive(Controller& c, PlantKind plant_kind, Strategy strategy, ProfileKind profile,
                       double cruise = 10.0, double initial_offset = 0.0) {
  const Path path = make_thesis_corner();
  auto plant = make_plant(plant_kind, VehicleParams{});
  Scenario scenario;
  scenario.strategy = strategy;
  scenario.profile = profile;
  scenario.profile_settings.constant_speed = cruise;
  scenario.initial_offset = initial_offset;
  return run_closed_loop(path, *plant, c, scenario);
}

}  // namespace mpcgen::sim
