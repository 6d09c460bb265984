#include "mpcgen/sim/thesis/thesis_runs.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace mpcgen::sim {

namespace {

ThesisFigures fig(double dz, double zmax, double tsol, double udev) { return {false, dz, zmax, tsol, udev}; }
const ThesisFigures kFails{true, 0, 0, 0, 0};

std::vector<ThesisRun> make_runs() {
  using P = PlantKind;
  using S = Strategy;
  using F = ProfileKind;
  std::vector<ThesisRun> runs = {
      {"6.5.1", "CVXGEN MPC row, cruise 10 m/s", "kin_lat_hp25", P::kKinematic, S::kCruise,
       F::kConstant, 10.0, fig(0, 0, 8.8, 0)},
      {"7.1.2", "Hp = 10", "kin_lat_hp10", P::kKinematic, S::kDecoupled, F::kVmax, 0, fig(0.7, 10.3, 2.4, 0.2)},
      {"7.1.2", "Hp = 25", "kin_lat_hp25", P::kKinematic, S::kDecoupled, F::kVmax, 0, fig(0.3, 1.1, 9.4, 0.2)},
      {"7.1.2", "Hp = 30", "kin_lat_hp30", P::kKinematic, S::kDecoupled, F::kVmax, 0, fig(0.3, 1.2, 11.2, 0.2)},
      {"7.1.3", "kinematic decoupled on dynamic plant", "kin_lat_hp25", P::kDynamicLinear, S::kDecoupled,
       F::kVmax, 0, fig(12.4, 35.2, 9.6, 0.5)},
      {"7.1.5", "dynamic decoupled", "dyn_lat_hp25", P::kDynamicLinear, S::kDecoupled, F::kVmax, 0,
       fig(9.0, 25.6, 9.4, 0.4)},
      {"7.2.2", "kinematic coupled", "kin_coupled_hp25", P::kDynamicLinear, S::kCoupled, F::kVmax, 0,
       fig(11.5, 34.1, 9.9, 0.6)},
      {"7.2.4", "dynamic coupled", "dyn_coupled_hp25", P::kDynamicLinear, S::kCoupled, F::kVmax, 0,
       fig(11.4, 29.7, 10.7, 0.8)},
  };
  // Table 7.3.1: constant cornering speed, kinematic and dynamic lateral MPC on the dynamic plant.
  const ThesisFigures kin_731[] = {fig(11.8, 52.3, 9.8, 0.4), fig(12.6, 56.3, 9.9, 0.6), fig(13.3, 59.9, 9.8, 0.9),
                                   fig(16.7, 63.3, 9.9, 2.52), fig(38.3, 98.2, 9.9, 3.8), kFails, kFails};
  const ThesisFigures dyn_731[] = {fig(14.3, 48.9, 9.9, 0.4), fig(15.7, 55.1, 9.8, 0.6), fig(17.1, 61.9, 9.9, 0.9),
                                   fig(19.1, 69.2, 9.9, 1.5), fig(20.8, 76.8, 9.8, 2.1), fig(22.3, 85.6, 9.9, 3.0),
                                   kFails};
  for (int i = 0; i < 7; ++i) {
    const double v = 10.0 + i;
    const std::string speed = std::to_string(10 + i) + " m/s";
    runs.push_back({"7.3.1", "kinematic, " + speed, "kin_lat_hp25", P::kDynamicLinear, S::kCruise, F::kConstant, v,
                    kin_731[i]});
    runs.push_back({"7.3.1", "dynamic, " + speed, "dyn_lat_hp25", P::kDynamicLinear, S::kCruise, F::kConstant, v,
                    dyn_731[i]});
  }
  // Table 7.4.1: both speed profiles, all four strategies.
  const struct { const char* label; const char* variant; Strategy strategy; ThesisFigures vmax, braking; } t741[] = {
      {"kin. decoupled", "kin_lat_hp25", S::kDecoupled, fig(12.4, 35.2, 9.6, 0.5), fig(10.5, 33.3, 8.9, 0.5)},
      {"kin. coupled", "kin_coupled_hp25", S::kCoupled, fig(11.5, 34.1, 9.9, 0.6), fig(10.2, 32.5, 9.8, 0.6)},
      {"dyn. decoupled", "dyn_lat_hp25", S::kDecoupled, fig(9.0, 25.6, 9.4, 0.4), fig(8.4, 24.5, 9.6, 0.6)},
      {"dyn. coupled", "dyn_coupled_hp25", S::kCoupled, fig(11.4, 29.7, 10.7, 0.8), fig(8.4, 26.8, 10.8, 0.5)},
  };
  for (const auto& r : t741) {
    runs.push_back({"7.4.1", std::string(r.label) + ", vmax", r.variant, P::kDynamicLinear, r.strategy, F::kVmax, 0,
                    r.vmax});
    runs.push_back({"7.4.1", std::string(r.label) + ", new", r.variant, P::kDynamicLinear, r.strategy, F::kBraking,
                    0, r.braking});
  }
  // Plotted runs: the thesis's figures 7.1.1 (kinematic, decoupled) and 7.1.2 (dynamic,
  // decoupled), the best coupled run of Table 7.4.1 and a constant-speed run that leaves the road.
  const struct { const char* table; const char* label; } figures[] = {
      {"7.1.2", "Hp = 25"}, {"7.1.5", "dynamic decoupled"}, {"7.4.1", "dyn. coupled, new"},
      {"7.3.1", "dynamic, 12 m/s"}};
  for (const auto& f : figures)
    for (ThesisRun& r : runs)
      if (r.table == f.table && r.label == f.label) r.figure = true;
  return runs;
}

}  // namespace

const std::vector<ThesisRun>& thesis_runs() {
  static const std::vector<ThesisRun> runs = make_runs();
  return runs;
}

std::string thesis_table_caption(const std::string& table) {
  static const struct { const char* table; const char* caption; } captions[] = {
      {"6.5.1", "Simulations using kinematic MPC on a kinematic vehicle model and cruise controller at v = 10 m/s"},
      {"7.1.2", "Performance comparison for different horizons"},
      {"7.1.3", "Performance indicators for kinematic decoupled control with Hp = 25"},
      {"7.1.5", "Performance indicators for decoupled dynamic controller with Hp = 25"},
      {"7.2.2", "Performance indicators for coupled control with Hp = 25"},
      {"7.2.4", "Performance indicators for coupled dynamic controller with Hp = 25"},
      {"7.3.1", "Stability test during constant cornering speed"},
      {"7.4.1", "Controller performance for two different speed profiles"},
  };
  for (const auto& c : captions)
    if (table == c.table) return c.caption;
  return "";
}

std::string thesis_figure_text(double value) {
  char buf[32];
  if (value == 0.0) return "0";
  const double tenths = value * 10.0;
  std::snprintf(buf, sizeof buf, std::fabs(tenths - std::round(tenths)) < 1e-9 ? "%.1f" : "%.2f", value);
  return buf;
}

const ThesisRun* find_thesis_run(const std::string& table, const std::string& label) {
  for (const ThesisRun& r : thesis_runs())
    if (r.table == table && r.label == label) return &r;
  return nullptr;
}

Scenario scenario_for(const ThesisRun& run, const VehicleParams& params) {
  Scenario s;
  s.strategy = run.strategy;
  s.profile = run.profile;
  s.profile_settings.mu = params.mu;
  s.profile_settings.gravity = params.gravity;
  s.profile_settings.constant_speed = run.cruise_speed;
  s.record_log = false;
  return s;
}

}  // namespace mpcgen::sim
