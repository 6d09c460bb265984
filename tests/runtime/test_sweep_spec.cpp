// Sweep specs: grid and list expansion (counts, order, defaults, resolved strategies) and the
// located errors of malformed specs. The registry holds fake solvers: nothing is simulated.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>

#include "fake_solvers.h"
#include "mpcgen/sim/sweep/sweep_job.h"
#include "mpcgen/sim/sweep/sweep_spec.h"

namespace mpcgen::sim::sweep {
namespace {

VariantRegistry fake_registry() {
  VariantRegistry r;
  r.add_generated<fake::KinLat>("fake_kin_lat");
  r.add_generated<fake::DynLat>("fake_dyn_lat");
  r.add_generated<fake::KinCoupled>("fake_kin_coupled");
  return r;
}

TEST(SweepSpec, GridExpandsLastKeyFastestThenListRunsInOrder) {
  const std::string text =
      "name: order\n"
      "defaults: {plant: kinematic, speed: 7}\n"
      "grid:\n"
      "  variant: [fake_kin_lat, fake_dyn_lat]\n"
      "  speed: [5, 10, 15]\n"
      "  offset: 0.2\n"
      "runs:\n"
      "  - {variant: fake_kin_coupled}\n"
      "  - {variant: fake_kin_lat, strategy: cruise, cruise_speed: 4}\n";
  const SweepSpec spec = parse_sweep_spec(text, "order.yaml", fake_registry());
  EXPECT_EQ(spec.name, "order");
  ASSERT_EQ(spec.jobs.size(), 2u * 3u + 2u);
  const char* variants[] = {"fake_kin_lat", "fake_kin_lat", "fake_kin_lat", "fake_dyn_lat", "fake_dyn_lat", "fake_dyn_lat"};
  const double speeds[] = {5, 10, 15, 5, 10, 15};
  for (std::size_t k = 0; k < 6; ++k) {
    const SweepJob& j = spec.jobs[k];
    EXPECT_EQ(j.index, k);
    EXPECT_EQ(j.settings.variant, variants[k]) << k;
    EXPECT_EQ(j.settings.speed, speeds[k]) << k;
    EXPECT_EQ(j.settings.offset, 0.2) << k;
    EXPECT_EQ(j.settings.plant, "kinematic") << k;  // from defaults
    EXPECT_EQ(j.settings.strategy, "decoupled") << k;  // auto: lateral variant, no cruise speed
    EXPECT_EQ(j.line, 3);
    EXPECT_EQ(j.column, 1);
  }
  const SweepJob& coupled = spec.jobs[6];
  EXPECT_EQ(coupled.settings.variant, "fake_kin_coupled");
  EXPECT_EQ(coupled.settings.strategy, "coupled");
  EXPECT_EQ(coupled.settings.speed, 7.0);   // defaults, not the grid
  EXPECT_EQ(coupled.settings.offset, 0.0);  // the grid's offset does not reach the list
  EXPECT_EQ(coupled.line, 8);
  EXPECT_EQ(coupled.column, 5);
  const SweepJob& cruise = spec.jobs[7];
  EXPECT_EQ(cruise.settings.strategy, "cruise");
  EXPECT_EQ(cruise.settings.cruise_speed, 4.0);
  EXPECT_EQ(cruise.line, 9);
}

TEST(SweepSpec, ListOnlyAndGridOnlyCounts) {
  const VariantRegistry r = fake_registry();
  EXPECT_EQ(parse_sweep_spec("runs:\n  - {variant: fake_kin_lat}\n", "a.yaml", r).jobs.size(), 1u);
  const SweepSpec grid = parse_sweep_spec(
      "grid:\n  variant: fake_kin_lat\n  plant: [kinematic, linear, pacejka]\n  transition: [0, 3]\n"
      "  profile: [vmax, braking]\n  accelerated_stages: [false, true]\n",
      "dir/b.yaml", r);
  EXPECT_EQ(grid.name, "b");  // the file's stem without a name key
  ASSERT_EQ(grid.jobs.size(), 3u * 2u * 2u * 2u);
  EXPECT_EQ(grid.jobs[1].settings.accelerated_stages, true);
  EXPECT_EQ(grid.jobs[2].settings.profile, "braking");
  EXPECT_EQ(grid.jobs[4].settings.transition, 3.0);
  EXPECT_EQ(grid.jobs[8].settings.plant, "linear");
  EXPECT_EQ(grid.jobs[23].settings.plant, "pacejka");
}

TEST(SweepSpec, CsvRoadsResolveAgainstTheSpecFolder) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mpcgen_sweep_spec_road";
  std::filesystem::create_directories(dir);
  {
    std::ofstream road(dir / "straight.csv");
    for (int i = 0; i <= 100; ++i) road << i * 0.2 << ",0\n";
  }
  const SweepSpec spec = parse_sweep_spec("runs:\n  - {variant: fake_kin_lat, road: straight.csv}\n",
                                          (dir / "s.yaml").string(), fake_registry());
  EXPECT_EQ(spec.jobs[0].settings.road, "straight.csv");
  EXPECT_EQ(spec.jobs[0].settings.road_file, (dir / "straight.csv").string());
  std::filesystem::remove_all(dir);
}

TEST(SweepSpec, CornerAndVehicleKeysReachTheJob) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mpcgen_sweep_spec_vehicle";
  std::filesystem::create_directories(dir);
  {
    std::ofstream car(dir / "car.yaml");
    car << "mass: 1500\nyaw_inertia: 2500\nlf: 1.2\nlr: 1.4\ncf: 9e4\ncr: 9e4\nmu: 0.7\n";
  }
  const SweepSpec spec = parse_sweep_spec(
      "grid:\n  variant: fake_kin_lat\n  corner_radius: [5, 10]\n  corner_angle: 180\n  vehicle: [bmw320i, car.yaml]\n",
      (dir / "s.yaml").string(), fake_registry());
  ASSERT_EQ(spec.jobs.size(), 4u);
  const RunSettings& bmw10 = spec.jobs[2].settings;
  EXPECT_EQ(bmw10.corner_radius, 10.0);
  EXPECT_EQ(job_vehicle(bmw10).mass, 1093.3);
  EXPECT_EQ(job_vehicle(spec.jobs[3].settings).mass, 1500.0);
  EXPECT_EQ(spec.jobs[3].settings.vehicle_file, (dir / "car.yaml").string());
  // 30 m in and out, and an arc of R (angle) with the 6 m transitions: R angle + 6 m between them.
  EXPECT_NEAR(job_road(bmw10).length(), 60.0 + 10.0 * M_PI + 6.0, 0.05);
  EXPECT_NEAR(job_road(spec.jobs[0].settings).length(), 60.0 + 5.0 * M_PI + 6.0, 0.05);
  const std::string line = run_job_line(spec, 2, fake_registry());
  EXPECT_NE(line.find("\"corner_radius\":10.0,\"corner_angle\":180.0,\"corner_spacing\":0.045,\"vehicle\":\"bmw320i\""),
            std::string::npos) << line;
  std::filesystem::remove_all(dir);
}

struct Malformed {
  const char* label;
  const char* text;
  const char* message;  // must appear in the error, location first
};

void PrintTo(const Malformed& m, std::ostream* out) { *out << m.label; }  // names the ctest case

class MalformedSpec : public testing::TestWithParam<Malformed> {};

TEST_P(MalformedSpec, IsALocatedError) {
  const Malformed& m = GetParam();
  try {
    parse_sweep_spec(m.text, "bad.yaml", fake_registry());
    FAIL() << "accepted";
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find(m.message), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Sweep, MalformedSpec,
    testing::Values(
        Malformed{"UnknownGridKey", "grid:\n  variant: fake_kin_lat\n  sped: [5]\n",
                  "bad.yaml:3:3: error: unknown key 'sped' in grid (expected variant, plant, road"},
        Malformed{"UnknownTopKey", "grids:\n  speed: 5\n", "bad.yaml:1:1: error: unknown key 'grids' in the spec"},
        Malformed{"SpeedOutOfRange", "grid:\n  variant: fake_kin_lat\n  speed: [5, -1]\n",
                  "bad.yaml:3:14: error: 'speed': '-1' is outside (0, 100]"},
        Malformed{"NotANumber", "runs:\n  - {variant: fake_kin_lat, offset: abc}\n",
                  "bad.yaml:2:37: error: 'offset': 'abc' is not a number"},
        Malformed{"NanNumber", "runs:\n  - {variant: fake_kin_lat, max_time: nan}\n",
                  "bad.yaml:2:39: error: 'max_time': 'nan' is not a finite number"},
        Malformed{"UnknownVariant", "runs:\n  - variant: kin_lat_hp99\n",
                  "bad.yaml:2:14: error: 'kin_lat_hp99' is not a variant of this build (expected fake_dyn_lat, "
                  "fake_kin_coupled or fake_kin_lat)"},
        Malformed{"UnknownPlant", "grid:\n  variant: fake_kin_lat\n  plant: [linear, bicycle]\n",
                  "bad.yaml:3:19: error: 'bicycle' is not a plant (expected kinematic, linear or pacejka)"},
        Malformed{"YamlSyntax", "grid:\n  speed: [5, 10\n", "bad.yaml:3:1: error:"},
        Malformed{"DuplicateKey", "grid:\n  speed: 5\n  speed: 6\n", "bad.yaml:3:3: error: 'speed' appears twice in grid"},
        Malformed{"EmptyList", "grid:\n  variant: fake_kin_lat\n  offset: []\n",
                  "bad.yaml:3:11: error: 'offset' lists no values: the grid would be empty"},
        Malformed{"NoValue", "grid:\n  variant:\n", "bad.yaml:2:3: error: 'variant' has no value"},
        Malformed{"NothingToRun", "name: x\ndefaults: {speed: 5}\n",
                  "bad.yaml:1:1: error: the spec has neither 'grid' nor 'runs'"},
        Malformed{"NotAMapping", "- speed: 5\n", "bad.yaml:1:1: error: a sweep spec is a mapping"},
        Malformed{"BadName", "name: two words\nruns:\n  - {variant: fake_kin_lat}\n",
                  "bad.yaml:1:7: error: name must be a non-empty word"},
        Malformed{"ListInARun", "runs:\n  - {variant: fake_kin_lat, speed: [5, 6]}\n",
                  "bad.yaml:2:36: error: a run sets one value per key: 'speed' lists several"},
        Malformed{"RunsNotAList", "runs: {variant: fake_kin_lat}\n", "bad.yaml:1:7: error: 'runs' must be a non-empty list"},
        Malformed{"NotABoolean", "runs:\n  - {variant: fake_kin_lat, accelerated_stages: yes}\n",
                  "bad.yaml:2:49: error: 'accelerated_stages': 'yes' is not true or false"},
        Malformed{"CoupledStrategyOfALateralVariant",
                  "grid:\n  variant: [fake_kin_coupled, fake_kin_lat]\n  strategy: coupled\n",
                  "bad.yaml:1:1: error: job 1 (fake_kin_lat, linear): fake_kin_lat has no acceleration input"},
        Malformed{"LateralStrategyOfACoupledVariant", "runs:\n  - {variant: fake_kin_lat}\n  - {variant: fake_kin_coupled, strategy: decoupled}\n",
                  "bad.yaml:3:5: error: job 1 (fake_kin_coupled, linear): fake_kin_coupled commands the acceleration"},
        Malformed{"CruiseWithoutSpeed", "runs:\n  - {variant: fake_kin_lat, strategy: cruise}\n",
                  "bad.yaml:2:5: error: job 0 (fake_kin_lat, linear): the cruise strategy needs a cruise_speed"},
        Malformed{"TransitionLongerThanTheCorner", "runs:\n  - {variant: fake_kin_lat, transition: 900}\n",
                  "bad.yaml:2:5: error: job 0 (fake_kin_lat, linear): corner of radius 7 m, 200 deg, transition 900 m: "
                  "corner transitions are longer"},
        Malformed{"UnknownVehicle", "runs:\n  - {variant: fake_kin_lat, vehicle: tesla}\n",
                  "bad.yaml:2:38: error: vehicle 'tesla' is neither a preset (srx, f1tenth or bmw320i) nor a vehicle "
                  "file that loads"},
        Malformed{"ZeroCornerRadius", "runs:\n  - {variant: fake_kin_lat, corner_radius: 0}\n",
                  "bad.yaml:2:44: error: 'corner_radius': '0' is outside (0, 1000]"},
        Malformed{"MissingRoadFile", "runs:\n  - {variant: fake_kin_lat, road: no_such_road.csv}\n",
                  "bad.yaml:2:35: error: road 'no_such_road.csv'"}),
    [](const testing::TestParamInfo<Malformed>& info) { return std::string(info.param.label); });

}  // namespace
}  // namespace mpcgen::sim::sweep

namespace mpcgen::sim::sweep {
namespace {

// A job that throws is an error reported with its number; the other jobs still run and keep
// their lines. "broken" builds once (for the spec's check), then every construction throws.
TEST(SweepLocalRun, AThrowingJobIsAnErrorAndTheOthersStillRun) {
  VariantRegistry registry = fake_registry();
  auto built = std::make_shared<int>(0);
  registry.add("broken", [built]() -> std::unique_ptr<Controller> {
    if ((*built)++ > 0) throw std::runtime_error("the solver could not be built");
    return std::make_unique<GeneratedMpc<fake::KinLat>>("broken");
  });
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mpcgen_sweep_local_run";
  std::filesystem::create_directories(dir);
  {
    std::ofstream road(dir / "straight.csv");
    for (int i = 0; i <= 100; ++i) road << i * 0.1 << ",0\n";
  }
  const SweepSpec spec = parse_sweep_spec(
      "name: t\ngrid:\n  variant: [fake_kin_lat, broken, fake_kin_lat]\n  road: straight.csv\n  plant: kinematic\n",
      (dir / "t.yaml").string(), registry);
  const LocalRunResult result = run_jobs_locally(spec, registry, 2);
  ASSERT_EQ(result.lines.size(), 3u);
  EXPECT_NE(result.lines[0].find("\"job\":0,\"jobs\":3,\"variant\":\"fake_kin_lat\""), std::string::npos) << result.lines[0];
  EXPECT_TRUE(result.lines[1].empty());
  EXPECT_NE(result.lines[2].find("\"job\":2,"), std::string::npos);
  EXPECT_EQ(result.errors, std::vector<std::string>{"job 1: the solver could not be built"});
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mpcgen::sim::sweep
