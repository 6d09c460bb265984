#include <gtest/gtest.h>

#include <algorithm>

#include "fake_solvers.h"
#include "mpcgen/sim/control/generated_mpc.h"
#include "mpcgen/sim/report/line_plot.h"
#include "mpcgen/sim/report/png_writer.h"
#include "mpcgen/sim/report/run_plots.h"
#include "mpcgen/sim/road/thesis_corner.h"

namespace mpcgen::sim {
namespace {

std::uint32_t be32(const std::vector<std::uint8_t>& d, std::size_t at) {
  return (std::uint32_t{d[at]} << 24) | (std::uint32_t{d[at + 1]} << 16) | (std::uint32_t{d[at + 2]} << 8) | d[at + 3];
}

TEST(PngWriter, WritesSignatureHeaderAndCompressesFlatImages) {
  const int w = 300, h = 200;
  std::vector<std::uint8_t> rgb(w * h * 3, 255);
  const std::vector<std::uint8_t> png = encode_png(w, h, rgb);
  const std::vector<std::uint8_t> signature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  ASSERT_GT(png.size(), 33u);
  EXPECT_TRUE(std::equal(signature.begin(), signature.end(), png.begin()));
  EXPECT_EQ(be32(png, 8), 13u);
  EXPECT_EQ(std::string(png.begin() + 12, png.begin() + 16), "IHDR");
  EXPECT_EQ(be32(png, 16), static_cast<std::uint32_t>(w));
  EXPECT_EQ(be32(png, 20), static_cast<std::uint32_t>(h));
  EXPECT_LT(png.size(), rgb.size() / 50);  // runs of equal bytes cost a few bits each
  EXPECT_EQ(std::string(png.end() - 8, png.end() - 4), "IEND");
  EXPECT_THROW(encode_png(w, h, std::vector<std::uint8_t>(10)), std::invalid_argument);
}

TEST(LinePlot, NiceTicksUseOneTwoFiveSteps) {
  EXPECT_EQ(nice_ticks(0.0, 10.0, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const std::vector<double> small = nice_ticks(-0.3, 0.3, 6);
  ASSERT_EQ(small.size(), 7u);
  for (std::size_t i = 0; i < small.size(); ++i) EXPECT_NEAR(small[i], -0.3 + 0.1 * i, 1e-12);
  const std::vector<double> t = nice_ticks(5.3, 81.0, 8);
  EXPECT_EQ(t.front(), 10.0);
  EXPECT_EQ(t.back(), 80.0);
}

TEST(LinePlot, DrawsSeriesInTheirColour) {
  LinePlot plot;
  plot.title = "t";
  plot.series = {{"line", {0.0, 1.0}, {0.0, 1.0}, {200, 0, 0}, 3, 0}};
  const RasterCanvas canvas = render(plot);
  int red = 0;
  for (int y = 0; y < canvas.height(); ++y)
    for (int x = 0; x < canvas.width(); ++x) red += canvas.pixel(x, y).r == 200 && canvas.pixel(x, y).g == 0;
  EXPECT_GT(red, 1000);  // a 3-pixel line across the plot, plus the legend sample
}

TEST(RunPlots, BuildTheThreeThesisFigures) {
  GeneratedMpc<fake::KinLat> mpc("fake_kin_lat");
  const Path path = make_thesis_corner();
  auto plant = make_plant(PlantKind::kKinematic, VehicleParams{});
  Scenario scenario;
  scenario.strategy = Strategy::kCruise;
  const RunResult run = run_closed_loop(path, *plant, mpc, scenario);
  const LinePlot p = path_plot(path, run);
  ASSERT_EQ(p.series.size(), 4u);  // two road edges, centre line, vehicle
  EXPECT_TRUE(p.equal_aspect);
  EXPECT_EQ(p.series[3].x.size(), run.log.size());
  EXPECT_EQ(speed_plot(run).series.size(), 2u);
  const LinePlot steering = steering_plot(run);  // kept: a reference into the temporary was used after free
  const std::vector<double>& reference = steering.series[1].y;
  EXPECT_NEAR(*std::max_element(reference.begin(), reference.end()), std::atan(2.807 / 7.0) * 180 / M_PI, 1e-9);
  const auto files = write_run_plots(::testing::TempDir() + "run_plots_test", path, run);
  EXPECT_EQ(files.size(), 3u);
}

}  // namespace
}  // namespace mpcgen::sim
