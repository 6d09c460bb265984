// Roads from files (item 4 of issue 11): the racetrack-database layout and located errors, closed
// tracks, the smoothing spline's curvature against analytic curves, laps with lap times, the run
// that ends where the car leaves the road, and the vehicle presets and files.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/road/centre_line_csv.h"
#include "mpcgen/sim/road/track.h"
#include "mpcgen/sim/vehicle/vehicle_file.h"

namespace mpcgen::sim {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_centre_line_samples(text, "track.csv");
  } catch (const PathFileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TrackFile, ReadsTheRacetrackDatabaseLayoutWithAsymmetricWidths) {
  const CentreLineSamples c =
      parse_centre_line_samples("# x_m,y_m,w_tr_right_m,w_tr_left_m\n0,0,4.5,3.5\n1,0,4.4,3.6\n2,0.1,4.3,3.7\n", "t.csv",
                                2.0, TrackClosure::kOpen);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.width_right[0], 4.5);
  EXPECT_EQ(c.width_left[0], 3.5);
  EXPECT_EQ(c.line[0], 2);
  const Path p = path_from_samples(c);
  EXPECT_EQ(p[1].width_right, 4.4);
  EXPECT_EQ(p[1].width_left, 3.6);
  EXPECT_DOUBLE_EQ(p[1].width(), 8.0);
}

TEST(TrackFile, ErrorsNameTheLineThatIsWrong) {
  // A racetrack-database file whose second data line has 3 fields: the error is on that line
  // (line 2 used to be taken as a header and line 3 blamed).
  EXPECT_EQ(error_of("# x_m,y_m,w_tr_right_m,w_tr_left_m\n0,0,4,4\n1,0,4\n2,0,4,4\n")
                .rfind("track.csv:3: error: expected 4 fields (x,y,w_right,w_left, as on line 2), got 3", 0),
            0u)
      << error_of("# x_m,y_m,w_tr_right_m,w_tr_left_m\n0,0,4,4\n1,0,4\n2,0,4,4\n");
  EXPECT_EQ(error_of("0,0,4,4,4\n").rfind("track.csv:1: error: expected 2, 3 or 4", 0), 0u) << error_of("0,0,4,4,4\n");
  EXPECT_EQ(error_of("x,y,r,l\n0,0,4,4\n1,0,4,-1\n").rfind("track.csv:3: error: distances to the road edges must be positive", 0), 0u);
  EXPECT_EQ(error_of("0,0,4,4\n1,0,4,x\n").rfind("track.csv:2: error: not a finite number", 0), 0u);
}

TEST(TrackFile, RecognisesClosedTracks) {
  // Eight points around a square: the last is one spacing from the first (not repeated).
  const std::string square = "0,0\n5,0\n10,0\n10,5\n10,10\n5,10\n0,10\n0,5\n";
  EXPECT_TRUE(parse_centre_line_samples(square, "t.csv").closed);
  EXPECT_FALSE(parse_centre_line_samples(square, "t.csv", 2.0, TrackClosure::kOpen).closed);
  // A repeated first point closes the track and is dropped.
  const CentreLineSamples c = parse_centre_line_samples(square + "0,0\n", "t.csv");
  EXPECT_TRUE(c.closed);
  EXPECT_EQ(c.size(), 8u);
  // A road whose ends are far apart is open.
  EXPECT_FALSE(parse_centre_line_samples("0,0\n1,0\n2,0\n3,0\n", "t.csv").closed);
}

// Points on an ellipse x = a cos t, y = b sin t, `n` of them, with Gaussian noise `sigma`.
CentreLineSamples ellipse(double a, double b, int n, double sigma, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::ostringstream text;
  text.precision(12);
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * M_PI * i / n;
    text << a * std::cos(t) + (sigma > 0 ? noise(rng) : 0.0) << "," << b * std::sin(t) + (sigma > 0 ? noise(rng) : 0.0)
         << ",1.2,1.0\n";
  }
  return parse_centre_line_samples(text.str(), "ellipse.csv");
}

// Curvature of the ellipse at the point nearest (x, y) (its parameter from the scaled angle).
double ellipse_curvature(double a, double b, double x, double y) {
  const double t = std::atan2(y / b, x / a);
  return a * b / std::pow(a * a * std::sin(t) * std::sin(t) + b * b * std::cos(t) * std::cos(t), 1.5);
}

TEST(SmoothingSpline, CurvatureOfACircleWithNoisyPoints) {
  const double radius = 20.0;
  const CentreLineSamples c = ellipse(radius, radius, 250, 0.005);  // 0.5 m apart, 5 mm noise
  ASSERT_TRUE(c.closed);
  const Track track = make_track(c);
  EXPECT_NEAR(track.length, 2.0 * M_PI * radius, 0.05);
  double worst = 0.0;
  for (const Waypoint& w : track.lap.waypoints()) {
    worst = std::max(worst, std::fabs(w.curvature - 1.0 / radius));
    EXPECT_NEAR(std::hypot(w.x, w.y), radius, 0.01);
    // Heading: the tangent of a counter-clockwise circle.
    EXPECT_NEAR(std::remainder(w.heading - std::atan2(w.y, w.x) - M_PI / 2, 2 * M_PI), 0.0, 5e-3);
  }
  EXPECT_LT(worst, 0.1 / radius);  // within 10 % at worst; the raw points are off by more than 50 % RMS
  EXPECT_GT(track.raw_curvature_rms_error, 0.5 / radius);
  EXPECT_FALSE(track.warnings.empty());  // the noise is reported
  // Spacing as asked, the closing stretch included.
  const Path& p = track.lap;
  EXPECT_NEAR(p[1].s - p[0].s, 0.045, 1e-3);
  EXPECT_NEAR(std::hypot(p[0].x - p[p.size() - 1].x, p[0].y - p[p.size() - 1].y), p[1].s - p[0].s, 1e-3);
}

TEST(SmoothingSpline, CurvatureOfAnEllipseFollowsTheAnalyticOne) {
  const double a = 60.0, b = 25.0;
  const Track track = make_track(ellipse(a, b, 1400, 0.0));  // exact points about 0.2 m apart
  double worst = 0.0;
  for (const Waypoint& w : track.lap.waypoints())
    worst = std::max(worst, std::fabs(w.curvature - ellipse_curvature(a, b, w.x, w.y)));
  // Tightest corner: b^2 / a = 10.4 m radius, 0.096 1/m.
  EXPECT_LT(worst, 0.02 * a / (b * b)) << worst;
  EXPECT_TRUE(track.warnings.empty()) << track.warnings.front();
}

TEST(SmoothingSpline, WarnsAboutTooCoarsePoints) {
  // 12 points around a 10 m circle: 30 degrees between points.
  const Track track = make_track(ellipse(10.0, 10.0, 12, 0.0));
  ASSERT_FALSE(track.warnings.empty());
  EXPECT_NE(track.warnings.front().find("ellipse.csv:"), std::string::npos);
  EXPECT_NE(track.warnings.front().find("too coarse"), std::string::npos) << track.warnings.front();
}

// Feed-forward steering with a little feedback on the lateral and heading errors of stage 0: a
// stand-in controller that follows a smooth road on the kinematic plant.
class FollowTheRoad : public Controller {
 public:
  explicit FollowTheRoad(double gain = 1.0) : gain_(gain) {}
  std::string name() const override { return "follow"; }
  int horizon() const override { return 5; }
  double sampling_time() const override { return 0.01; }
  bool commands_acceleration() const override { return false; }
  ReferenceModel reference_model() const override { return ReferenceModel::kKinematic; }
  void reset() override {}
  ControllerOutput compute(const ControllerInput& in) override {
    const StageReference& r = in.stages[0];
    const double lateral = -(in.state.X - r.X) * std::sin(r.psi) + (in.state.Y - r.Y) * std::cos(r.psi);
    ControllerOutput out;
    out.u.delta = r.delta - gain_ * (0.5 * lateral + 1.0 * std::remainder(in.state.psi - r.psi, 2 * M_PI));
    out.iterations = 1;
    return out;
  }

 private:
  double gain_;
};

RunResult drive_ellipse(Controller& c, int laps, bool stop_on_leaving_road, double initial_offset = 0.0) {
  const Track track = make_track(ellipse(30.0, 20.0, 400, 0.0));
  const Path path = repeat_laps(track, laps, 20.0);
  auto plant = make_plant(PlantKind::kKinematic, VehicleParams{});
  Scenario scenario;
  scenario.strategy = Strategy::kCruise;
  scenario.profile_settings.constant_speed = 10.0;
  scenario.lap_length = track.length;
  scenario.finish_distance = laps * track.length;
  scenario.stop_on_leaving_road = stop_on_leaving_road;
  scenario.initial_offset = initial_offset;
  scenario.max_time = 200.0;
  return run_closed_loop(path, *plant, c, scenario);
}

TEST(Laps, ThreeLapsAtConstantSpeedTakeTheLapLengthOverTheSpeed) {
  FollowTheRoad c;
  const RunResult run = drive_ellipse(c, 3, true);
  EXPECT_FALSE(run.indicators.failure());
  ASSERT_EQ(run.lap_times.size(), 3u);
  // Ellipse 30 x 20 m: perimeter 159.0 m (Ramanujan), 15.90 s at 10 m/s, to a controller period.
  const double a = 30.0, b = 20.0, h = std::pow((a - b) / (a + b), 2);
  const double perimeter = M_PI * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
  for (double t : run.lap_times) EXPECT_NEAR(t, perimeter / 10.0, 0.03);
  EXPECT_NEAR(run.indicators.distance, 3 * perimeter, 0.2);
  EXPECT_FALSE(run.departure);
}

TEST(RoadDeparture, TheRunEndsWhereTheCarFirstLeavesTheRoad) {
  class Straight : public FollowTheRoad {
   public:
    ControllerOutput compute(const ControllerInput&) override { return {}; }
  } straight;
  const RunResult ended = drive_ellipse(straight, 1, true);
  ASSERT_TRUE(ended.departure);
  EXPECT_TRUE(ended.indicators.left_road);
  EXPECT_FALSE(ended.indicators.completed);
  // Straight ahead from (30, 0) heading north: the centre line curves left, so the car leaves on
  // the right, 1.2 m out (the right edge), at the last logged step.
  EXPECT_LT(ended.departure->offset, -1.2);
  EXPECT_EQ(ended.departure->edge, 1.2);
  EXPECT_NEAR(ended.departure->t, ended.log.back().t, 1e-12);
  EXPECT_LT(ended.departure->s, 10.0);
  // With stop_on_leaving_road off the run goes on past the departure (to the 5 m abort).
  const RunResult continued = drive_ellipse(straight, 1, false);
  ASSERT_TRUE(continued.departure);
  EXPECT_EQ(continued.departure->t, ended.departure->t);
  EXPECT_GT(continued.log.size(), ended.log.size());
}

TEST(VehiclePresets, SrxIsTheThesisCarAndF1tenthTheGymCar) {
  const VehicleParams srx = vehicle_preset("srx"), defaults;
  EXPECT_EQ(srx.mass, defaults.mass);
  EXPECT_EQ(srx.cf, defaults.cf);
  const VehicleParams f = vehicle_preset("f1tenth");
  EXPECT_EQ(f.mass, 3.74);
  EXPECT_NEAR(f.wheelbase(), 0.3302, 1e-12);
  // cf = mu C_Sf m g lr / L with f1tenth_gym's C_Sf = 4.718.
  EXPECT_NEAR(f.cf, 1.0489 * 4.718 * 3.74 * 9.81 * 0.17145 / 0.3302, 1e-9);
  EXPECT_THROW(vehicle_preset("beetle"), std::invalid_argument);
}

TEST(VehicleFile, ReadsEveryKeyAndLocatesErrors) {
  const std::string base = "mass: 3.74\nyaw_inertia: 0.04712\nlf: 0.15875\nlr: 0.17145\ncf: 94.3\ncr: 100.9\nmu: 1.0489\n";
  const VehicleParams p = parse_vehicle_yaml(base + "pacejka_c: 1.6\n", "car.yaml");
  EXPECT_EQ(p.mass, 3.74);
  EXPECT_EQ(p.cr, 100.9);
  EXPECT_EQ(p.pacejka_c, 1.6);
  EXPECT_EQ(p.pacejka_e, VehicleParams{}.pacejka_e);
  auto error = [](const std::string& text) -> std::string {
    try {
      parse_vehicle_yaml(text, "car.yaml");
    } catch (const VehicleFileError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error(base + "wheels: 4\n").rfind("car.yaml:8:1: error: unknown key 'wheels'", 0), 0u) << error(base + "wheels: 4\n");
  EXPECT_EQ(error(base + "gravity: -1\n").rfind("car.yaml:8:10: error: 'gravity' must be a positive number", 0), 0u)
      << error(base + "gravity: -1\n");
  EXPECT_NE(error("mass: 3\n").find("missing key 'yaw_inertia'"), std::string::npos);
  EXPECT_EQ(error("mass: [1\n").rfind("car.yaml:", 0), 0u);
}

TEST(VehicleFile, TheShippedFilesAreThePresets) {
  const VehicleParams srx = load_vehicle_yaml(MPCGEN_SOURCE_DIR "/runtime/vehicles/srx.yaml");
  EXPECT_EQ(srx.mass, VehicleParams{}.mass);
  EXPECT_EQ(srx.cf, VehicleParams{}.cf);
  EXPECT_EQ(srx.lr, VehicleParams{}.lr);
  const VehicleParams file = load_vehicle_yaml(MPCGEN_SOURCE_DIR "/runtime/vehicles/f1tenth.yaml");
  const VehicleParams preset = vehicle_preset("f1tenth");
  EXPECT_EQ(file.mass, preset.mass);
  EXPECT_EQ(file.lf, preset.lf);
  EXPECT_NEAR(file.cf, preset.cf, 0.05);
  EXPECT_NEAR(file.cr, preset.cr, 0.05);
  EXPECT_EQ(file.mu, preset.mu);
}

}  // namespace
}  // namespace mpcgen::sim
