#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "fake_solvers.h"
#include "mpcgen/sim/thesis/thesis_sensitivity.h"
#include "mpcgen/sim/vehicle/vehicle_file.h"

namespace mpcgen::sim {
namespace {

int changed_assumptions(const ReproductionSetup& a, const ReproductionSetup& b) {
  return (a.corner.radius != b.corner.radius) + (a.corner.angle_deg != b.corner.angle_deg) +
         (a.corner.transition_length != b.corner.transition_length) + (a.corner.spacing != b.corner.spacing) +
         (a.formulation != b.formulation) + (a.car != b.car);
}

TEST(ThesisSensitivity, EachSetChangesOneAssumption) {
  const ReproductionSetup baseline;
  const std::vector<AssumptionSet> sets = one_at_a_time_sets(baseline);
  ASSERT_GE(sets.size(), 7u);
  EXPECT_TRUE(sets.front().axis.empty());
  EXPECT_EQ(changed_assumptions(sets.front().setup, baseline), 0);
  std::vector<std::string> axes;
  for (std::size_t k = 1; k < sets.size(); ++k) {
    EXPECT_EQ(changed_assumptions(sets[k].setup, baseline), 1) << sets[k].axis << " " << sets[k].value;
    if (std::find(axes.begin(), axes.end(), sets[k].axis) == axes.end()) axes.push_back(sets[k].axis);
  }
  // The unknowns the issue names: the corner (radius, angle, easing), the first-step row, the car, the spacing.
  EXPECT_EQ(axes, (std::vector<std::string>{"corner radius", "corner angle", "easing length", "first-step rate row",
                                            "car", "waypoint spacing"}));
  const std::vector<AssumptionSet> grid = closest_set_grid(baseline);
  EXPECT_EQ(grid.size(), 5u * 6u * 3u * 3u);  // radius, easing, spacing, and SRX / SRX without the row / BMW
  for (const AssumptionSet& g : grid) EXPECT_FALSE(!g.setup.car.empty() && !g.setup.formulation.empty()) << g.value;
}

TEST(ThesisSensitivity, TheSecondCarIsCommonRoadsBmw320i) {
  const VehicleParams p = vehicle_preset("bmw320i");
  // 1.048 * 20.89 [1/rad] times the static front axle load 1093.3 * 9.81 * 1.422 / 2.578 = 5915.9 N.
  EXPECT_NEAR(p.cf, 1.2952e5, 10.0);
  EXPECT_NEAR(p.wheelbase(), 2.578, 1e-12);
  // Equal coefficients per newton of axle load make the linear bicycle neutral steer.
  EXPECT_NEAR(p.understeer_gradient(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.mu, VehicleParams{}.mu);  // the thesis's road
}

// The second car's controllers (written at build time by runtime/CMakeLists.txt) carry its
// constants: their IR (<name>.json) against the preset the study drives.
TEST(ThesisSensitivity, TheSecondCarsControllersAreMadeForIt) {
  const VehicleParams p = vehicle_preset("bmw320i");
  const std::map<std::string, double> expected{{"L", p.wheelbase()}, {"m", p.mass}, {"Iz", p.yaw_inertia},
                                               {"lf", p.lf}, {"lr", p.lr}, {"Cf", p.cf}, {"Cr", p.cr}};
  for (const char* variant : {"kin_lat_hp10", "kin_lat_hp25", "kin_lat_hp30", "kin_coupled_hp25", "dyn_lat_hp25",
                              "dyn_coupled_hp25"}) {
    const std::string name = std::string(variant) + "_bmw320i";
    std::ifstream in(std::string(MPCGEN_SECOND_CAR_SOLVERS) + "/" + name + "/" + name + ".json");
    ASSERT_TRUE(in) << name;
    const nlohmann::json ir = nlohmann::json::parse(in);
    ASSERT_FALSE(ir.at("constants").empty()) << name;
    for (const auto& constant : ir.at("constants")) {
      const std::string c = constant.at("name");
      ASSERT_TRUE(expected.count(c)) << name << ": " << c;
      EXPECT_NEAR(constant.at("value").get<double>(), expected.at(c), 1e-6 * expected.at(c)) << name << ": " << c;
    }
  }
}

ThesisComparison comparison(const ThesisRun& run, double dz, double zmax, double udev, bool fails) {
  ThesisComparison c;
  c.run = &run;
  c.built = true;
  c.result.indicators.completed = !fails;
  c.result.indicators.dz_cm = dz;
  c.result.indicators.zmax_cm = zmax;
  c.result.indicators.udev_deg = udev;
  return c;
}

TEST(ThesisSensitivity, DistanceSumsTheKinematicTablesOnly) {
  ThesisReproduction rep;
  for (const ThesisRun& run : thesis_runs()) {
    const ThesisFigures& t = run.thesis;
    const bool kinematic = run.table == "6.5.1" || run.table == "7.1.2";
    // Each kinematic run 1 cm off in dz, 2 cm in zmax, 0.1 deg in udev: 1 + 2 + 10 * 0.1 = 4.
    rep.runs.push_back(kinematic ? comparison(run, t.dz_cm + 1, t.zmax_cm - 2, t.udev_deg + 0.1, false)
                                 : comparison(run, 50, 500, 5, true));  // not counted
  }
  EXPECT_NEAR(kinematic_table_distance(rep), 4 * 4.0, 1e-9);
  for (ThesisComparison& c : rep.runs)
    if (c.run->table == "7.1.2" && c.run->label == "Hp = 10") c.result.indicators.completed = false;
  EXPECT_NEAR(kinematic_table_distance(rep), 3 * 4.0 + kFailedRunDistance, 1e-9);
}

ConclusionResult conclusion(const std::string& id, std::vector<std::pair<std::string, bool>> criteria) {
  ConclusionResult c;
  c.id = id;
  for (const auto& [text, holds] : criteria) {
    CriterionResult k;
    k.text = text;
    k.evaluated = true;
    k.holds = holds;
    c.criteria.push_back(k);
  }
  return c;
}

TEST(ThesisSensitivity, ACriterionDependsOnTheAxesThatFlipIt) {
  ThesisSensitivity s;
  auto add = [&](const std::string& axis, bool first, bool timing) {
    SensitivityCase c;
    c.set.axis = axis;
    c.conclusions = {conclusion("8.1", {{"zmax below 5 cm", first}, {"Tsol grows", timing}})};
    s.cases.push_back(c);
  };
  add("", true, true);
  add("corner radius", true, false);
  add("corner radius", false, true);
  add("car", false, false);
  add("waypoint spacing", true, true);
  const std::vector<CriterionDependence> deps = criterion_dependences(s);
  ASSERT_EQ(deps.size(), 2u);
  EXPECT_EQ(deps[0].axes, (std::vector<std::string>{"corner radius", "car"}));
  EXPECT_EQ(deps[0].outcomes, (std::vector<std::string>{"yes", "yes", "no", "no", "yes"}));
  EXPECT_TRUE(deps[1].timing);
  EXPECT_TRUE(deps[1].axes.empty());  // solve time is not the road's doing
}

VariantRegistry fake_registry() {
  VariantRegistry registry;
  registry.add_generated<fake::KinLat>("kin_lat_hp10");
  registry.add_generated<fake::KinLat>("kin_lat_hp25");
  registry.add_generated<fake::KinLat>("kin_lat_hp25_free");
  return registry;
}

TEST(ThesisSensitivity, RunsEachSetLikeASingleClosedLoop) {
  const VariantRegistry registry = fake_registry();
  ReproductionSetup baseline;
  std::vector<AssumptionSet> sets = one_at_a_time_sets(baseline);
  sets.erase(std::remove_if(sets.begin() + 1, sets.end(),
                            [](const AssumptionSet& a) { return a.axis != "easing length" && a.axis != "first-step rate row"; }),
             sets.end());
  ASSERT_EQ(sets.size(), 4u);
  std::vector<AssumptionSet> grid = {sets[0], sets[1]};
  const ThesisSensitivity s = run_thesis_sensitivity(registry, sets, grid);
  ASSERT_EQ(s.cases.size(), 4u);

  // The 7.1.2 Hp = 10 run under the 3 m easing, driven here directly.
  const ThesisRun* run = find_thesis_run("7.1.2", "Hp = 10");
  ASSERT_NE(run, nullptr);
  const AssumptionSet& easing = s.cases[1].set;
  ASSERT_EQ(easing.axis, "easing length");
  auto controller = registry.create("kin_lat_hp10");
  auto plant = make_plant(run->plant, easing.setup.params);
  const RunResult direct = run_closed_loop(make_thesis_corner(easing.setup.corner), *plant, *controller,
                                           scenario_for(*run, easing.setup.params), easing.setup.params);
  const ThesisComparison* ours = find_comparison(s.cases[1].rep, "7.1.2", "Hp = 10");
  ASSERT_NE(ours, nullptr);
  EXPECT_EQ(ours->result.indicators.zmax_cm, direct.indicators.zmax_cm);
  EXPECT_EQ(ours->result.indicators.steps, direct.indicators.steps);

  // Without the first-step row every run drives its _free counterpart: only kin_lat_hp25's have one.
  const SensitivityCase& free = s.cases[3];
  ASSERT_EQ(free.set.axis, "first-step rate row");
  for (const ThesisComparison& c : free.rep.runs) EXPECT_EQ(c.built, c.run->variant == "kin_lat_hp25") << c.run->label;

  // The grid's distances are those of the plain reproduction under each set, and the closest is the least.
  ASSERT_EQ(s.grid.size(), 2u);
  for (std::size_t k = 0; k < grid.size(); ++k)
    EXPECT_DOUBLE_EQ(s.grid[k].distance,
                     kinematic_table_distance(run_thesis_reproduction(registry, grid[k].setup, nullptr, {false, false, {}})));
  EXPECT_EQ(s.closest, s.grid[1].distance < s.grid[0].distance ? 1u : 0u);
  EXPECT_EQ(s.closest_case.rep.runs.size(), thesis_runs().size());

  const std::string md = thesis_sensitivity_markdown(s);
  EXPECT_NE(md.find("## Sensitivity to the assumptions"), std::string::npos);
  EXPECT_NE(md.find("| easing length | 3 m |"), std::string::npos);
  EXPECT_NE(md.find("**Every table under the closest set**"), std::string::npos);
  EXPECT_EQ(md, thesis_sensitivity_markdown(s));
}

}  // namespace
}  // namespace mpcgen::sim
