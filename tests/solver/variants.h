// The checked-in solvers, as GoogleTest type lists: every typed test runs on each.
#pragma once

#include <gtest/gtest.h>

#include "axis_jerk_hp40.h"  // R only semidefinite: its footprint (FootprintSemidefiniteR)
#include "double_integrator.h"
#include "dyn_coupled_hp25.h"
#include "dyn_coupled_robust.h"
#include "dyn_lat_hp25.h"
#include "kin_coupled_hp25.h"
#include "kin_lat_hp10.h"
#include "kin_lat_hp25.h"
#include "kin_lat_hp30.h"
#include "kin_lat_robust.h"
#include "kin_lat_robust_riccati.h"
#include "kin_coupled_robust.h"
#include "dyn_lat_robust.h"
#include "unicycle.h"
#include "unicycle_park_shifted.h"

// The thesis's vehicle models (their dynamics are checked against hand-written references).
using ThesisVariants = ::testing::Types<kin_lat_hp10::Traits, kin_lat_hp25::Traits, kin_lat_hp30::Traits,
                                        kin_coupled_hp25::Traits, dyn_lat_hp25::Traits, dyn_coupled_hp25::Traits>;
// Every model given by its dynamics: the thesis variants and the RK4 example with Hc < Hp.
using NonlinearVariants = ::testing::Types<kin_lat_hp10::Traits, kin_lat_hp25::Traits, kin_lat_hp30::Traits,
                                           kin_coupled_hp25::Traits, dyn_lat_hp25::Traits, dyn_coupled_hp25::Traits,
                                           unicycle::Traits>;
// The thesis models over a horizon of unequal stages (examples/robust/).
using RobustVariants = ::testing::Types<kin_lat_robust::Traits, kin_coupled_robust::Traits, dyn_lat_robust::Traits,
                                        dyn_coupled_robust::Traits>;
// Every checked-in solver, including the linear model whose A_i, B_i, c_i come at solve time
// (of the robust variants, the two whose models differ most, and the one with a Riccati
// terminal weight over unequal stages, and a solver linearised at its shifted previous plan).
using AllVariants = ::testing::Types<kin_lat_hp10::Traits, kin_lat_hp25::Traits, kin_lat_hp30::Traits,
                                     kin_coupled_hp25::Traits, dyn_lat_hp25::Traits, dyn_coupled_hp25::Traits,
                                     unicycle::Traits, double_integrator::Traits, kin_lat_robust::Traits,
                                     dyn_coupled_robust::Traits, kin_lat_robust_riccati::Traits,
                                     unicycle_park_shifted::Traits>;

struct VariantName {
  template <class T>
  static std::string GetName(int) { return T::kName; }
};
