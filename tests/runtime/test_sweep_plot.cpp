// mpcsim merge --plot on hand-written job lines: the series and their points (medians and
// fractions computed by hand in the comments), errors naming the flag and the field, and the
// command writing a PNG of the plot's size.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "mpcgen/sim/sweep/sweep_plot.h"
#include "mpcgen/sim/sweep/sweep_scripts.h"

namespace mpcgen::sim::sweep {
namespace {

namespace fs = std::filesystem;

std::string line(int job, int jobs, const char* variant, double speed, double zmax, bool failure, int steps = 100) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "{\"sweep\":\"s\",\"job\":%d,\"jobs\":%d,\"variant\":\"%s\",\"plant\":\"p\",\"speed\":%g,"
                "\"result\":\"x\",\"failure\":%s,\"completed\":%s,\"left_road\":false,\"steps\":%d,\"zmax_cm\":%g,"
                "\"dz_cm\":1,\"udev_deg\":1,\"tsol_median_us\":1}\n",
                job, jobs, variant, speed, failure ? "true" : "false", failure ? "false" : "true", steps, zmax);
  return buffer;
}

// Seven jobs, out of order:
//   job variant speed zmax failure steps
//   0   a       8     1    no      100
//   1   a       8     3    yes     100
//   2   a       10    4    no      100
//   3   a       10    9    yes     0     (no control step: not in the zmax median)
//   4   b       8     2    no      100
//   5   b       12    6    no      100
//   6   b       10    5    no      100
std::vector<LinesFile> seven_jobs() {
  return {{"one.jsonl", line(6, 7, "b", 10, 5, false) + line(0, 7, "a", 8, 1, false) + line(3, 7, "a", 10, 9, true, 0) +
                            line(4, 7, "b", 8, 2, false)},
          {"two.jsonl", line(2, 7, "a", 10, 4, false) + "\n" + line(5, 7, "b", 12, 6, false) +
                            line(1, 7, "a", 8, 3, true)}};
}

TEST(SweepPlot, OneSeriesPerByValueWithMediansAlongX) {
  const LinePlot plot = sweep_plot(seven_jobs(), {"speed", "zmax_cm", {"variant"}});
  EXPECT_EQ(plot.x_label, "speed");
  EXPECT_EQ(plot.y_label, "zmax_cm (median of runs)");
  ASSERT_EQ(plot.series.size(), 2u);
  const PlotSeries& a = plot.series[0];
  EXPECT_EQ(a.label, "a");
  EXPECT_EQ(a.x, (std::vector<double>{8, 10}));
  EXPECT_EQ(a.y, (std::vector<double>{2, 4}));  // median{1, 3}; job 3 made no control step
  const PlotSeries& b = plot.series[1];
  EXPECT_EQ(b.label, "b");
  EXPECT_EQ(b.x, (std::vector<double>{8, 10, 12}));  // sorted, whatever the job order
  EXPECT_EQ(b.y, (std::vector<double>{2, 5, 6}));
  EXPECT_NE(a.colour.r * 65536 + a.colour.g * 256 + a.colour.b, b.colour.r * 65536 + b.colour.g * 256 + b.colour.b);
}

TEST(SweepPlot, TrueFalseFieldsPlotTheFractionOfRuns) {
  const LinePlot plot = sweep_plot(seven_jobs(), {"speed", "failure", {"variant", "speed"}});  // --x left out of --by
  EXPECT_EQ(plot.y_label, "failure (fraction of runs)");
  ASSERT_EQ(plot.series.size(), 2u);
  EXPECT_EQ(plot.series[0].y, (std::vector<double>{0.5, 0.5}));  // a: {no, yes} at 8, {no, yes} at 10
  EXPECT_EQ(plot.series[1].y, (std::vector<double>{0, 0, 0}));
  const LinePlot one = sweep_plot(seven_jobs(), {"speed", "completed", {}});
  ASSERT_EQ(one.series.size(), 1u);
  EXPECT_EQ(one.series[0].label, "");  // a single series has no legend
  ASSERT_EQ(one.series[0].y.size(), 3u);
  EXPECT_DOUBLE_EQ(one.series[0].y[0], 2.0 / 3.0);  // speed 8: jobs 0, 1 (failed), 4
  EXPECT_DOUBLE_EQ(one.series[0].y[1], 2.0 / 3.0);  // speed 10: jobs 2, 3 (failed), 6
  EXPECT_DOUBLE_EQ(one.series[0].y[2], 1.0);
}

std::string error_of(const std::vector<LinesFile>& in, const SweepPlotRequest& request) {
  try {
    sweep_plot(in, request);
  } catch (const MergeError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(SweepPlot, BadFieldsNameTheFlagAndTheField) {
  // Lines sort by job: the first line an error can name is job 0, one.jsonl:2.
  EXPECT_NE(error_of(seven_jobs(), {"sped", "zmax_cm", {}}).find("one.jsonl:2: error: --x: the line has no field 'sped'"),
            std::string::npos);
  const std::string y = error_of(seven_jobs(), {"speed", "zmax", {}});
  EXPECT_NE(y.find("--y: the line has no field 'zmax' (its number and true/false fields: "), std::string::npos) << y;
  EXPECT_NE(y.find("zmax_cm"), std::string::npos) << y;
  EXPECT_NE(error_of(seven_jobs(), {"variant", "zmax_cm", {}}).find("--x: 'variant' is not a number here (it is \"a\")"),
            std::string::npos);
  EXPECT_NE(error_of(seven_jobs(), {"speed", "result", {}}).find("--y: 'result' is \"x\" here, a number on"),
            std::string::npos);
  EXPECT_NE(error_of(seven_jobs(), {"speed", "zmax_cm", {"colour"}}).find("--by: the line has no field 'colour'"),
            std::string::npos);
  EXPECT_NE(error_of(seven_jobs(), {"speed", "speed", {}}).find("--y: 'speed' is also the --x field"), std::string::npos);
  std::string many;
  for (int j = 0; j < 13; ++j) many += line(j, 13, ("v" + std::to_string(j)).c_str(), 8, 1, false);
  EXPECT_NE(error_of({{"m.jsonl", many}}, {"speed", "zmax_cm", {"variant"}}).find("m.jsonl:13: error: --by: more than 12 series"),
            std::string::npos);
}

struct Outcome {
  int exit_code;
  std::string output;
};

Outcome run(const std::string& command, const fs::path& dir) {
  const fs::path out = dir / "command_output.txt";
  const int status = std::system(("( " + command + " ) > " + shell_quoted(out.string()) + " 2>&1").c_str());
  std::ifstream in(out);
  std::ostringstream s;
  s << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, s.str()};
}

std::uint32_t be32(const std::string& d, std::size_t at) {
  auto byte = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(d[at + i])); };
  return byte(0) << 24 | byte(1) << 16 | byte(2) << 8 | byte(3);
}

TEST(SweepPlot, MergeWritesThePlotAndRejectsBadFlags) {
  const fs::path dir = fs::path(::testing::TempDir()) / "sweep_plot_command";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream lines(dir / "lines.jsonl");
    for (const LinesFile& f : seven_jobs()) lines << f.text;
  }
  const std::string mpcsim = shell_quoted(MPCSIM_PROGRAM), lines = shell_quoted((dir / "lines.jsonl").string());
  const fs::path png = dir / "plots" / "zmax.png";
  const Outcome ok = run(mpcsim + " merge " + lines + " --by variant --plot " + shell_quoted(png.string()) +
                             " --x speed --y zmax_cm", dir);
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("zmax_cm against speed (2 series, 5 points) in "), std::string::npos) << ok.output;
  std::ifstream in(png, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const std::string p = bytes.str();
  ASSERT_GT(p.size(), 24u);
  EXPECT_EQ(p.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(p.substr(12, 4), "IHDR");
  EXPECT_EQ(be32(p, 16), 900u);
  EXPECT_EQ(be32(p, 20), 600u);

  const Outcome svg = run(mpcsim + " merge " + lines + " --plot " + shell_quoted((dir / "f.svg").string()) +
                              " --x speed --y failure", dir);
  EXPECT_EQ(svg.exit_code, 0) << svg.output;
  EXPECT_TRUE(fs::exists(dir / "f.svg"));

  const fs::path bad = dir / "bad.png", table = dir / "bad.md";
  const std::string bad_args = " --plot " + shell_quoted(bad.string()) + " --markdown " + shell_quoted(table.string());
  const Outcome no_key = run(mpcsim + " merge " + lines + bad_args + " --x speeed --y zmax_cm", dir);
  EXPECT_EQ(no_key.exit_code, 1);
  EXPECT_NE(no_key.output.find("--x: the line has no field 'speeed'"), std::string::npos) << no_key.output;
  const Outcome no_y = run(mpcsim + " merge " + lines + bad_args + " --x speed --y zmax", dir);
  EXPECT_EQ(no_y.exit_code, 1);
  EXPECT_NE(no_y.output.find("--y: the line has no field 'zmax'"), std::string::npos) << no_y.output;
  EXPECT_FALSE(fs::exists(bad));
  EXPECT_FALSE(fs::exists(table));  // nothing is written when the plot cannot be made
  const Outcome missing_y = run(mpcsim + " merge " + lines + " --plot " + shell_quoted(bad.string()) + " --x speed", dir);
  EXPECT_EQ(missing_y.exit_code, 1);
  EXPECT_NE(missing_y.output.find("--plot requires --y"), std::string::npos) << missing_y.output;
  const Outcome x_alone = run(mpcsim + " merge " + lines + " --x speed", dir);
  EXPECT_EQ(x_alone.exit_code, 1);
  EXPECT_NE(x_alone.output.find("--x requires --plot"), std::string::npos) << x_alone.output;
  const Outcome empty_x = run(mpcsim + " merge " + lines + " --plot " + shell_quoted(bad.string()) + " --x '' --y zmax_cm", dir);
  EXPECT_EQ(empty_x.exit_code, 1);
  EXPECT_NE(empty_x.output.find("--x: '' is not a field name"), std::string::npos) << empty_x.output;
}

}  // namespace
}  // namespace mpcgen::sim::sweep
