// mpcbench end to end: --dump-qp writes QP files that --solve-qp loads back into the generated
// solver and solves to the closed loop's solution; malformed files fail with file:line.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Result {
  int code = -1;
  std::string out;  // stdout and stderr
};

Result run(const std::string& args) {
  Result r;
  const std::string command = std::string(MPCBENCH_EXE) + " " + args + " 2>&1";
  FILE* p = popen(command.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::vector<double> numbers_after(const std::string& text, const std::string& key) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line))
    if (line.rfind(key + " ", 0) == 0) {
      std::istringstream in(line.substr(key.size()));
      std::vector<double> v;
      double d;
      while (in >> d) v.push_back(d);
      return v;
    }
  return {};
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mpcbench_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(MpcbenchCli, DumpThenSolveGivesTheSameSolution) {
  const fs::path dir = temp_dir("dump");
  const Result dump = run("--variant kin_lat_hp10 --no-ipopt --no-footprint --repeats 1 --dump-every 40 --dump-qp " +
                          dir.string());
  ASSERT_EQ(dump.code, 0) << dump.out;
  EXPECT_NE(dump.out.find("| kin_lat_hp10 |"), std::string::npos) << dump.out;
  int files = 0, active = 0;
  for (const auto& entry : fs::directory_iterator(dir / "kin_lat_hp10")) {
    const std::string name = entry.path().filename().string();
    if (name.size() < 8 || name.compare(name.size() - 4, 4, ".txt") != 0 || name.find(".sol.") != std::string::npos ||
        name.find(".stages.") != std::string::npos)
      continue;
    const fs::path sol = entry.path().parent_path() / (entry.path().stem().string() + ".sol.txt");
    ASSERT_TRUE(fs::exists(sol)) << sol;
    ASSERT_TRUE(fs::exists(entry.path().parent_path() / (entry.path().stem().string() + ".stages.txt")));
    const std::vector<double> expected = numbers_after(read(sol), "x");
    // The folder name selects the solver (kin_lat_hp10 is the only one with n = 11, m = 50 anyway).
    const Result solved = run("--solve-qp " + entry.path().string());
    ASSERT_EQ(solved.code, 0) << solved.out;
    EXPECT_NE(solved.out.find("variant kin_lat_hp10\n"), std::string::npos) << solved.out;
    EXPECT_NE(solved.out.find("status optimal\n"), std::string::npos) << solved.out;
    const std::vector<double> x = numbers_after(solved.out, "x");
    ASSERT_EQ(x.size(), 11u) << solved.out;
    ASSERT_EQ(expected.size(), x.size());
    // The closed loop solved warm, --solve-qp solves cold: the same active set, so the same x to rounding.
    for (std::size_t j = 0; j < x.size(); ++j) EXPECT_NEAR(x[j], expected[j], 1e-12) << name << " x[" << j << "]";
    active += numbers_after(solved.out, "active").at(0) > 0;
    ++files;
  }
  EXPECT_GT(files, 10);
  EXPECT_GT(active, 0);
  fs::remove_all(dir);
}

TEST(MpcbenchCli, MalformedFileFailsWithFileAndLine) {
  const fs::path dir = temp_dir("bad");
  const fs::path bad = dir / "bad.txt";
  std::ofstream(bad) << "2 0\n1 0\n0 1\n1 two\n";
  const Result r = run("--solve-qp " + bad.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find(bad.string() + ":4: f: number 2 is not a number: 'two'"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

// An 8-byte file whose header announces n = 83222 once made the reader reserve n*n doubles
// (55 GB) before reading any data, and std::bad_alloc escaped main.
TEST(MpcbenchCli, HeaderLargerThanTheFileFailsAtItsEnd) {
  const fs::path dir = temp_dir("huge_header");
  const fs::path bad = dir / "huge.qp";
  std::ofstream(bad) << "83222  2";
  const Result r = run("--solve-qp " + bad.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(bad.string() + ":2: unexpected end of file: expected row 1 of H"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("bad_alloc"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

TEST(MpcbenchCli, SizeWithoutSolverIsExplained) {
  const fs::path dir = temp_dir("size");
  const fs::path qp = dir / "tiny.txt";
  std::ofstream(qp) << "1 0\n1\n0\n-1\n1\n";
  const Result r = run("--solve-qp " + qp.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("n = 1, m = 0 fits no generated solver"), std::string::npos) << r.out;
  const Result wrong = run("--solve-qp " + qp.string() + " --variant kin_lat_hp10");
  EXPECT_EQ(wrong.code, 2);
  EXPECT_NE(wrong.out.find("does not fit kin_lat_hp10"), std::string::npos) << wrong.out;
}

TEST(MpcbenchCli, RowsDenserThanTheSolversStructureAreRejected) {
  // kin_lat_hp10 (n = 11, m = 50) stores its rows over their structural spans only; a QP of its
  // size whose every row is dense does not fit and is refused rather than truncated.
  const fs::path dir = temp_dir("dense");
  const fs::path qp = dir / "dense.txt";
  {
    std::ofstream out(qp);
    const int n = 11, m = 50;
    out << n << " " << m << "\n";
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) out << (i == j ? 1 : 0) << (j + 1 < n ? " " : "\n");
    }
    for (int j = 0; j < n; ++j) out << 0 << (j + 1 < n ? " " : "\n");
    for (int r = 0; r < m; ++r) {
      for (int j = 0; j < n; ++j) out << 1 << (j + 1 < n ? " " : "\n");
    }
    for (int side = 0; side < 2; ++side) {
      for (int r = 0; r < m; ++r) out << (side ? "1e20" : "-1e20") << (r + 1 < m ? " " : "\n");
    }
    for (int side = 0; side < 2; ++side) {
      for (int j = 0; j < n; ++j) out << (side ? "1e20" : "-1e20") << (j + 1 < n ? " " : "\n");
    }
  }
  const Result r = run("--solve-qp " + qp.string() + " --variant kin_lat_hp10");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("row coefficients (its structural row spans); this QP's rows need more"), std::string::npos)
      << r.out;
  fs::remove_all(dir);
}

TEST(MpcbenchCli, AmbiguousSizeAsksForVariant) {
  // kin_lat_hp25 and dyn_lat_hp25 both have n = 26, m = 125: outside a dump folder, ask.
  const fs::path dir = temp_dir("ambiguous");
  const Result dump = run("--variant kin_lat_hp25 --no-ipopt --no-footprint --repeats 1 --max-time 0.05 --dump-qp " +
                          dir.string());
  ASSERT_EQ(dump.code, 0) << dump.out;
  const fs::path moved = dir / "qp.txt";
  fs::copy_file(dir / "kin_lat_hp25" / "qp_000000.txt", moved);
  const Result r = run("--solve-qp " + moved.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("fits several solvers, choose one with --variant"), std::string::npos) << r.out;
  const Result ok = run("--solve-qp " + moved.string() + " --variant kin_lat_hp25");
  EXPECT_EQ(ok.code, 0) << ok.out;
  fs::remove_all(dir);
}

// A usage error: exit 2 (every usage error of mpcbench) and the message in the output.
void expect_usage_error(const std::string& args, const std::string& message) {
  const Result r = run(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
  EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
}

TEST(MpcbenchCli, StressFlagsAreValidated) {
  expect_usage_error("--stress 0", "--stress");
  expect_usage_error("--stress many", "--stress");
  expect_usage_error("--seed 3", "--seed");
  expect_usage_error("--stress 5 --variant no_such_solver", "--variant: unknown solver 'no_such_solver'");
}

// The method comparisons run one at a time, and their passes need one of them.
TEST(MpcbenchCli, MethodComparisonFlagsAreValidated) {
  expect_usage_error("--axis-methods --horizon-sweep", "excludes");
  expect_usage_error("--sweep-passes 2", "--sweep-passes needs --horizon-sweep or --axis-methods");
  expect_usage_error("--axis-methods --sweep-passes 0", "--sweep-passes");
  const Result axis = run("--axis-methods --sweep-passes 1 --max-time 2");
  ASSERT_EQ(axis.code, 0) << axis.out;
  EXPECT_NE(axis.out.find("| 40 | Riccati interior point, cold (reset every step) | axis_jerk_hp40_ipm | 40 | 0 |"), std::string::npos)
      << axis.out;
  // Every line of the table has the header's columns.
  std::istringstream lines(axis.out);
  std::string line;
  long columns = -1;
  int table_lines = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("| ", 0) != 0) continue;
    const long bars = std::count(line.begin(), line.end(), '|') - std::count(line.begin(), line.end(), '\\');
    if (columns < 0) columns = bars;
    EXPECT_EQ(bars, columns) << line;
    ++table_lines;
  }
  EXPECT_EQ(table_lines, 2 + 4) << axis.out;  // header, separator, four rows
}

// Numbers are finite and in range, a flag that needs another says so, and a flag the chosen mode
// would ignore is an error naming both.
TEST(MpcbenchCli, FlagsAreValidatedAgainstTheirMode) {
  expect_usage_error("--max-time -1 --variant kin_lat_hp10", "--max-time: '-1' is outside [0");
  expect_usage_error("--max-time nan --variant kin_lat_hp10", "'nan' is not a finite number");
  expect_usage_error("--dump-every 3 --variant kin_lat_hp10 --max-time 1 --no-ipopt --no-footprint",
                     "--dump-every requires --dump-qp");
  expect_usage_error("--no-ipopt --ipopt-every 2 --variant kin_lat_hp10 --max-time 1 --no-footprint",
                     "--no-ipopt excludes --ipopt-every");
  expect_usage_error("--ipopt-every -2 --variant kin_lat_hp10 --max-time 1 --no-footprint", "--ipopt-every");
  expect_usage_error("--passes 0 --variant kin_lat_hp10 --max-time 1 --no-ipopt --no-footprint", "--passes");
  const struct {
    const char* args;
    const char* message;
  } ignored[] = {
      {"--axis-methods --json out.json", "--json does not apply to --axis-methods"},
      {"--horizon-sweep --variant kin_lat_hp10", "--variant does not apply to --horizon-sweep"},
      {"--stress 5 --markdown out.md", "--markdown does not apply to --stress"},
      {"--stress 5 --solve-qp qp.txt", "--solve-qp does not apply to --stress"},
      {"--solve-qp qp.txt --dump-qp dir", "--dump-qp does not apply to --solve-qp"},
      {"--list --variant kin_lat_hp10", "--variant does not apply to --list"},
      {"--stress 5 --passes 2", "--passes does not apply to --stress"},
      {"--horizon-sweep --passes 2", "--passes does not apply to --horizon-sweep"},
  };
  // An empty name is rejected before the run: --markdown '' and --json '' used to run the whole
  // benchmark and write no report, with exit 0.
  for (const std::string flag : {"--markdown", "--json", "--dump-qp", "--solve-qp"})
    expect_usage_error("--variant kin_lat_hp10 --max-time 1 --no-ipopt --no-footprint " + flag + " ''",
                       flag + ": '' is not a");
  for (const auto& c : ignored) expect_usage_error(c.args, std::string("mpcbench: ") + c.message + "\n");
}

// The report files are written whole or not at all: into a missing directory the run fails,
// naming the file, and leaves nothing; a written one has no temporary beside it.
TEST(MpcbenchCli, AReportThatCannotBeWrittenFailsAndLeavesNothing) {
  const fs::path dir = temp_dir("report_write");
  for (const std::string flag : {"--markdown", "--json"}) {
    const fs::path file = dir / "missing" / "report";
    const Result r = run("--variant kin_lat_hp10 --max-time 1 --no-ipopt --no-footprint " + flag + " " + file.string());
    EXPECT_EQ(r.code, 1) << flag << "\n" << r.out;
    EXPECT_NE(r.out.find("mpcbench: " + file.string() + ": cannot write"), std::string::npos) << flag << "\n" << r.out;
  }
  EXPECT_TRUE(fs::is_empty(dir));
  const fs::path written = dir / "report.md";
  const Result ok = run("--variant kin_lat_hp10 --max-time 1 --no-ipopt --no-footprint --markdown " + written.string());
  ASSERT_EQ(ok.code, 0) << ok.out;
  EXPECT_NE(read(written).find("| kin_lat_hp10 |"), std::string::npos);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

// --shift-warm-start overrides the description's choice for the warm replay, and takes on or off only.
TEST(MpcbenchCli, ShiftWarmStartIsOnOrOff) {
  const Result off = run("--variant axis_jerk_hp40 --max-time 1 --no-ipopt --no-footprint --shift-warm-start off");
  ASSERT_EQ(off.code, 0) << off.out;
  EXPECT_NE(off.out.find("| axis_jerk_hp40 | point-to-point moves | 40, 120 |"), std::string::npos) << off.out;
  const Result on = run("--variant kin_lat_hp10 --max-time 1 --no-ipopt --no-footprint --shift-warm-start on");
  ASSERT_EQ(on.code, 0) << on.out;
  EXPECT_NE(on.out.find("(shifted warm start)"), std::string::npos) << on.out;
  // A solver that carries no active set stage by stage ignores the setting and is not labelled
  // shifted: move blocking (kin_coupled_robust's horizon.blocks; kShiftsWarmStart is false).
  const Result ignored =
      run("--variant kin_coupled_robust --max-time 1 --no-ipopt --no-footprint --no-compile-time --shift-warm-start on");
  ASSERT_EQ(ignored.code, 0) << ignored.out;
  EXPECT_NE(ignored.out.find("| kin_coupled_robust | "), std::string::npos) << ignored.out;
  EXPECT_EQ(ignored.out.find("(shifted warm start)"), std::string::npos) << ignored.out;
  const Result bad = run("--variant kin_lat_hp10 --shift-warm-start sideways");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.out.find("--shift-warm-start"), std::string::npos) << bad.out;
}

TEST(MpcbenchCli, StressIsDeterministicInItsSeed) {
  const Result a = run("--stress 25 --seed 5 --variant kin_lat_hp10");
  const Result b = run("--stress 25 --seed 5 --variant kin_lat_hp10");
  ASSERT_EQ(a.code, 0) << a.out;
  EXPECT_NE(a.out.find("| well-conditioned |"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("25 QPs, seed 5"), std::string::npos) << a.out;
  // Identical tables (the run time in the last line differs).
  EXPECT_EQ(a.out.substr(0, a.out.find("25 QPs")), b.out.substr(0, b.out.find("25 QPs")));
}

// The report's machine unit (issue #12): Eigen's 51×51 Cholesky and solve, timed in the same run,
// in the markdown and the JSON, with each variant's warm step median divided by it. Only that
// the numbers are there and consistent is checked, never their size.
TEST(MpcbenchCli, ReportHasTheSameRunCalibration) {
  const fs::path dir = temp_dir("calibration");
  const fs::path json_file = dir / "report.json";
  const Result r = run("--variant kin_lat_hp10 --no-ipopt --no-footprint --no-compile-time --max-time 2 --json " +
                       json_file.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string key = "Cholesky (LLT) and solve, median of 1001: ";
  const auto at = r.out.find(key);
  ASSERT_NE(at, std::string::npos) << r.out;
  const double unit_us = std::strtod(r.out.c_str() + at + key.size(), nullptr);
  EXPECT_GT(unit_us, 0.0);
  const std::string ratio_key = "Warm step median in that unit: kin_lat_hp10 ";
  const auto ratio_at = r.out.find(ratio_key, at);
  ASSERT_NE(ratio_at, std::string::npos) << r.out;
  const double ratio = std::strtod(r.out.c_str() + ratio_at + ratio_key.size(), nullptr);

  const nlohmann::json j = nlohmann::json::parse(read(json_file));
  const double json_unit_us = j.at("calibration").at("eigen_cholesky_solve_median_us").get<double>();
  EXPECT_EQ(j["calibration"]["size"], 51);
  EXPECT_NEAR(json_unit_us, unit_us, 0.01 * json_unit_us);  // the markdown rounds it
  const double step_us = j["variants"][0]["time_us"]["step_warm"]["median"].get<double>();
  EXPECT_NEAR(ratio, step_us / json_unit_us, 0.01 + 0.01 * ratio);
  fs::remove_all(dir);
}

// --passes times every run's QPs again after all runs: the report says so, and no phase's
// statistics can rise (each QP keeps its minimum over the passes). Ipopt's QPs are the same.
TEST(MpcbenchCli, PassesKeepEachQpsMinimum) {
  const fs::path dir = temp_dir("passes");
  const fs::path json_file = dir / "report.json";
  const Result r = run("--variant kin_lat_hp10 --variant dyn_lat_hp25 --ipopt-qps 5 --no-footprint --max-time 1 --passes 3 "
                       "--stability --json " + json_file.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("- 3 passes over all runs, one after another, each timing every QP 5 times"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("mpcbench: pass 3 of 3"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(read(json_file));
  ASSERT_GE(j["variants"].size(), 2u);
  for (const auto& v : j["variants"]) {
    EXPECT_EQ(v["passes"], 3) << v["variant"];
    EXPECT_EQ(v["repeats"], 5) << v["variant"];
    for (const char* phase : {"linearize", "condense", "solve_qp_warm", "solve_qp_cold", "step_warm", "step_cold"}) {
      const auto& t = v["time_us"][phase];
      EXPECT_GT(t["min"].get<double>(), 0.0) << v["variant"] << " " << phase;
      EXPECT_LE(t["median"].get<double>(), t["max"].get<double>()) << v["variant"] << " " << phase;
    }
  }
  fs::remove_all(dir);
}

// The axis tracker's point-to-point run (examples/tracker/axis_jerk_hp40.yaml): every QP solved,
// the moves drive cold solves through many active-set changes, and the solutions agree with
// Ipopt on the same QPs.
TEST(MpcbenchCli, AxisTrackerPointToPointRunAgreesWithIpopt) {
  const fs::path dir = temp_dir("point_to_point");
  const fs::path json_file = dir / "report.json";
  const Result r = run("--variant axis_jerk_hp40 --max-time 6 --ipopt-qps 12 --no-footprint --json " + json_file.string());
  ASSERT_EQ(r.code, 0) << r.out;
  // The example asks for the shifted warm start (solver.warm_start: shifted), and the warm replay uses it.
  EXPECT_NE(r.out.find("| axis_jerk_hp40 | point-to-point moves (shifted warm start) | 40, 120 | 120 |"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(read(json_file));
  const nlohmann::json& v = j.at("variants").at(0);
  EXPECT_EQ(v["run"]["table"], "point-to-point");
  EXPECT_TRUE(v["run"]["completed"].get<bool>()) << "a solve of the recorded run was not optimal";
  EXPECT_EQ(v["qps"], 120);  // 6 s at Ts = 50 ms
  EXPECT_TRUE(v["shift_warm_start"].get<bool>());
  EXPECT_EQ(v["nonoptimal"]["warm"], 0);
  EXPECT_EQ(v["nonoptimal"]["cold"], 0);
  EXPECT_GE(v["iterations"]["cold"]["max"].get<double>(), 20) << "the moves must make bounds active together";
  EXPECT_GE(v["ipopt"]["count"].get<int>(), 10);
  EXPECT_EQ(v["ipopt"]["not_ok"], 0);
  EXPECT_LE(v["ipopt"]["max_abs_du"].get<double>(), 1e-6);
  EXPECT_LE(v["ipopt"]["max_rel_objective"].get<double>(), 1e-9);
  EXPECT_LE(v["ipopt"]["max_violation_ours"].get<double>(), 1e-8);
  fs::remove_all(dir);
}
