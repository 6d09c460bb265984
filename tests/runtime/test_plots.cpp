// Plots through cairo: the PNG read back with cairo's own reader (size, where a series' colour
// is), byte-identical output for the same data, SVG/PDF by extension, ticks by hand, and a write
// that fails leaving no file.
#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fake_solvers.h"
#include "mpcgen/sim/control/generated_mpc.h"
#include "mpcgen/sim/report/line_plot.h"
#include "mpcgen/sim/report/run_plots.h"
#include "mpcgen/sim/road/thesis_corner.h"

namespace mpcgen::sim {
namespace {

namespace fs = std::filesystem;

std::string read_bytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A PNG read back by cairo; pixels as 0xRRGGBB.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint32_t> rgb;
  std::uint32_t at(int x, int y) const { return rgb[static_cast<std::size_t>(y) * width + x]; }
};

Image read_png(const std::string& file) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(file.c_str());
  Image image;
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    image.width = cairo_image_surface_get_width(s);
    image.height = cairo_image_surface_get_height(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x)
        image.rgb.push_back(reinterpret_cast<const std::uint32_t*>(data + y * stride)[x] & 0xffffff);
  }
  cairo_surface_destroy(s);
  return image;
}

LinePlot diagonal_plot() {
  LinePlot plot;
  plot.title = "Diagonal";
  plot.x_label = "x [m]";
  plot.y_label = "y [m]";
  plot.width = 640;
  plot.height = 420;
  plot.series = {{"rising", {0.0, 1.0, 2.0}, {0.0, 1.0, 2.0}, {200, 0, 0}, 3, 0},
                 {"dashed", {0.0, 2.0}, {2.0, 0.0}, {0, 0, 200}, 2, 8}};
  return plot;
}

TEST(LinePlot, NiceTicksUseOneTwoFiveSteps) {
  EXPECT_EQ(nice_ticks(0.0, 10.0, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const std::vector<double> small = nice_ticks(-0.3, 0.3, 6);
  ASSERT_EQ(small.size(), 7u);
  for (std::size_t i = 0; i < small.size(); ++i) EXPECT_NEAR(small[i], -0.3 + 0.1 * i, 1e-12);
  const std::vector<double> t = nice_ticks(5.3, 81.0, 8);  // raw step 9.46: steps of 10
  EXPECT_EQ(t.front(), 10.0);
  EXPECT_EQ(t.back(), 80.0);
  EXPECT_EQ(t.size(), 8u);
  EXPECT_EQ(nice_ticks(0.0, 1000.0, 4), (std::vector<double>{0, 500, 1000}));  // raw 250: steps of 500
  EXPECT_EQ(nice_ticks(-7.0, 7.0, 7), (std::vector<double>{-6, -4, -2, 0, 2, 4, 6}));
  EXPECT_EQ(nice_ticks(3.0, 3.0), (std::vector<double>{3.0}));  // an empty range: the one value
}

TEST(LinePlot, PngHasTheSizeAndTheSeriesOnlyInThePlotArea) {
  const std::string file = ::testing::TempDir() + "line_plot_diagonal.png";
  write_plot_png(file, diagonal_plot());
  const std::string bytes = read_bytes(file);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const Image image = read_png(file);
  ASSERT_EQ(image.width, 640);
  ASSERT_EQ(image.height, 420);
  // The plot area is x in [90, 615], y in [50, 355] (margins 90, 25, 50, 65).
  int red_inside = 0, red_outside = 0, blue_inside = 0, white = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const bool inside = x > 90 && x < 615 && y > 50 && y < 355;
      const std::uint32_t p = image.at(x, y);
      if (p == 0xc80000) (inside ? red_inside : red_outside) += 1;
      if (p == 0x0000c8 && inside) ++blue_inside;
      if (p == 0xffffff) ++white;
    }
  EXPECT_GT(red_inside, 600);  // the middle of a 3-pixel line along ~600 pixels of diagonal (its anti-aliased
                               // edges are lighter), and the legend sample
  EXPECT_EQ(red_outside, 0);
  EXPECT_GT(blue_inside, 150);  // half of a dashed 2-pixel line
  EXPECT_GT(white, image.width * image.height / 2);
  // The frame is black at its corners; text is anti-aliased: grey levels between black and white.
  EXPECT_EQ(image.at(90, 50), 0x000000u);
  EXPECT_EQ(image.at(615, 355), 0x000000u);
  int grey_in_title = 0;
  for (int y = 10; y < 35; ++y)
    for (int x = 250; x < 450; ++x) {
      const std::uint32_t p = image.at(x, y);
      grey_in_title += p != 0 && p != 0xffffff && (p & 0xff) == ((p >> 8) & 0xff) && (p & 0xff) == (p >> 16);
    }
  EXPECT_GT(grey_in_title, 20);
}

TEST(LinePlot, TheSameDataGiveTheSameBytes) {
  const std::string a = ::testing::TempDir() + "line_plot_a.png", b = ::testing::TempDir() + "line_plot_b.png";
  write_plot_png(a, diagonal_plot());
  write_plot_png(b, diagonal_plot());
  EXPECT_EQ(read_bytes(a), read_bytes(b));
  EXPECT_EQ(encode_plot(diagonal_plot(), PlotFormat::kPng), read_bytes(a));
  LinePlot other = diagonal_plot();
  other.series[0].y[1] = 1.5;
  EXPECT_NE(encode_plot(other, PlotFormat::kPng), read_bytes(a));
  EXPECT_EQ(encode_plot(diagonal_plot(), PlotFormat::kPdf), encode_plot(diagonal_plot(), PlotFormat::kPdf));
  // Not SVG: cairo numbers its surfaces per process (<g id="surfaceN">), the drawing is the same.
  EXPECT_EQ(encode_plot(diagonal_plot(), PlotFormat::kPdf).find("/CreationDate"), std::string::npos);
}

TEST(LinePlot, SvgAndPdfByExtension) {
  EXPECT_EQ(plot_format_of("a/b.svg"), PlotFormat::kSvg);
  EXPECT_EQ(plot_format_of("B.PDF"), PlotFormat::kPdf);
  EXPECT_EQ(plot_format_of("b.png"), PlotFormat::kPng);
  EXPECT_EQ(plot_format_of("svg"), PlotFormat::kPng);
  const std::string svg = ::testing::TempDir() + "line_plot.svg", pdf = ::testing::TempDir() + "line_plot.pdf";
  write_plot(svg, diagonal_plot());
  write_plot(pdf, diagonal_plot());
  const std::string svg_text = read_bytes(svg);
  EXPECT_NE(svg_text.find("<svg"), std::string::npos);
  EXPECT_NE(svg_text.find("width=\"640pt\""), std::string::npos) << svg_text.substr(0, 300);
  EXPECT_EQ(read_bytes(pdf).substr(0, 5), "%PDF-");
}

TEST(LinePlot, AFailedWriteNamesTheFileAndLeavesNothing) {
  const fs::path dir = fs::path(::testing::TempDir()) / "line_plot_no_such_dir";
  fs::remove_all(dir);
  const std::string file = (dir / "plot.png").string();
  try {
    write_plot_png(file, diagonal_plot());
    FAIL() << "wrote into a folder that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file + ": cannot write the plot: No such file or directory"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir));
  // A folder where the file should be: the rename fails, and the temporary is removed.
  const fs::path blocked = fs::path(::testing::TempDir()) / "line_plot_blocked";
  fs::remove_all(blocked);
  fs::create_directories(blocked / "plot.png");
  EXPECT_THROW(write_plot_png((blocked / "plot.png").string(), diagonal_plot()), std::runtime_error);
  int entries = 0;
  for (const auto& e : fs::directory_iterator(blocked)) entries += e.path().filename() != "plot.png";
  EXPECT_EQ(entries, 0);
  LinePlot tiny = diagonal_plot();
  tiny.width = 10;
  EXPECT_THROW(encode_plot(tiny, PlotFormat::kPng), std::invalid_argument);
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
  ASSERT_EQ(files.size(), 3u);
  for (const std::string& f : files) {
    const Image image = read_png(f);
    EXPECT_EQ(image.width, 900) << f;
    EXPECT_EQ(image.height, 600) << f;
  }
}

}  // namespace
}  // namespace mpcgen::sim
