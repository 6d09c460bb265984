#include "mpcbench/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "mpcbench/calibration.h"
#include "mpcgen/sim/report/number_text.h"

#ifndef MPCBENCH_CXX_FLAGS_RELEASE
#define MPCBENCH_CXX_FLAGS_RELEASE "unknown"
#endif
#ifndef MPCBENCH_BUILD_TYPE
#define MPCBENCH_BUILD_TYPE "unknown"
#endif

namespace mpcbench {

Stats compute_stats(std::vector<double> v) {
  Stats s;
  s.count = static_cast<int>(v.size());
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  s.min = v.front();
  s.max = v.back();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(n)));
  s.p99 = v[std::min(n, std::max<std::size_t>(rank, 1)) - 1];
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(n);
  return s;
}

MachineInfo machine_info() {
  MachineInfo m;
  std::ifstream cpu("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpu, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      m.cpu = colon == std::string::npos ? line : line.substr(colon + 1);
      m.cpu.erase(0, m.cpu.find_first_not_of(" \t"));
      break;
    }
  if (m.cpu.empty()) m.cpu = "unknown";
  m.nproc = static_cast<int>(std::thread::hardware_concurrency());
#ifdef __VERSION__
  m.compiler = __VERSION__;
#endif
#if defined(__clang__)
  m.compiler = "clang " + m.compiler;
#elif defined(__GNUC__)
  m.compiler = "GCC " + m.compiler;
#endif
  m.cxx_flags_release = MPCBENCH_CXX_FLAGS_RELEASE;
  m.build_type = MPCBENCH_BUILD_TYPE;
  const std::time_t now = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  m.date = buf;
  return m;
}

namespace {

std::string fmt(const char* f, double v) { return mpcgen::sim::number_text(f, v); }
std::string us(double v) { return v >= 100 ? fmt("%.0f", v) : (v >= 10 ? fmt("%.1f", v) : fmt("%.2f", v)); }
std::string mmm(const Stats& s) { return us(s.median) + " / " + us(s.p99) + " / " + us(s.max); }
std::string sci(double v) { return fmt("%.1e", v); }
std::string ratio(double v) { return v >= 100 ? fmt("%.0f", v) : fmt("%.1f", v); }

nlohmann::json stats_json(const Stats& s) {
  return {{"count", s.count}, {"median", s.median}, {"p99", s.p99}, {"max", s.max}, {"mean", s.mean}, {"min", s.min}};
}

}  // namespace

std::string markdown_report(const MachineInfo& mi, const std::vector<VariantReport>& reports,
                            const ReportOptions& options) {
  std::ostringstream md;
  md << "## mpcbench\n\n";
  md << "- machine: " << mi.cpu << ", nproc = " << mi.nproc << "\n";
  md << "- build: " << mi.build_type << ", CMAKE_CXX_FLAGS_RELEASE = `" << mi.cxx_flags_release << "`, compiler "
     << mi.compiler << "\n";
  md << "- date: " << mi.date << "\n";
  if (!options.command.empty()) md << "- command: `" << options.command << "`\n";
  if (!options.notes.empty()) md << options.notes;
  md << "\n### Time per controller step, µs (median / p99 / max over the run's QPs; each QP's time is the "
        "minimum of its repetitions)\n\n";
  md << "| variant | run | n, m | QPs | linearize | condense | QP warm | step warm | max / median | QP cold | "
        "step cold | iterations warm (med / max) | iterations cold (med / max) |\n";
  md << "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const auto& r : reports) {
    md << "| " << r.variant << " | " << r.table << " " << r.label << (r.shift_warm_start ? " (shifted warm start)" : "")
       << (r.completed ? "" : " (**failed**)") << " | " << r.n << ", " << r.m << " | " << r.steps << " | " << mmm(r.linearize) << " | " << mmm(r.condense) << " | "
       << mmm(r.qp_warm) << " | " << mmm(r.step_warm) << " | "
       << fmt("%.1f", r.step_warm.median > 0 ? r.step_warm.max / r.step_warm.median : 0) << " | " << mmm(r.qp_cold)
       << " | " << mmm(r.step_cold) << " | " << fmt("%.0f", r.iterations_warm.median) << " / "
       << fmt("%.0f", r.iterations_warm.max) << " | " << fmt("%.0f", r.iterations_cold.median) << " / "
       << fmt("%.0f", r.iterations_cold.max) << " |\n";
  }
  if (options.calibration_us > 0) {
    md << "\nCalibration, same run: Eigen's fixed-size " << kCalibrationSize << "×" << kCalibrationSize
       << " Cholesky (LLT) and solve, median of " << kCalibrationRepeats << ": " << us(options.calibration_us)
       << " µs. Warm step median in that unit:";
    for (std::size_t k = 0; k < reports.size(); ++k)
      md << (k == 0 ? " " : ", ") << reports[k].variant << " " << fmt("%.2f", reports[k].step_warm.median / options.calibration_us);
    md << ".\n";
  }
  bool any_ipopt = false;
  for (const auto& r : reports) any_ipopt = any_ipopt || r.ipopt_count > 0;
  if (any_ipopt) {
    md << "\n### Against Ipopt on the same QPs (same run)\n\n";
    md << "| variant | Ipopt QPs (every k-th) | Ipopt µs (median / max) | ratio QP warm | ratio QP cold | "
          "ratio step warm | min ratio (QP warm) | max \\|u − u_ipopt\\| | max rel. objective diff | "
          "max violation (ours / Ipopt) | max \\|x_cold − x_warm\\| | non-optimal (warm / cold) |\n";
    md << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    for (const auto& r : reports) {
      md << "| " << r.variant << " | " << r.ipopt_count << " (k = " << r.ipopt_every << ")"
         << (r.ipopt_failures ? ", " + std::to_string(r.ipopt_failures) + " not ok" : "") << " | " << us(r.ipopt.median)
         << " / " << us(r.ipopt.max) << " | " << ratio(r.ratio_qp_warm) << "× | " << ratio(r.ratio_qp_cold) << "× | "
         << ratio(r.ratio_step_warm) << "× | " << ratio(r.min_ratio_qp_warm) << "× | " << sci(r.max_du) << " | "
         << sci(r.max_rel_objective) << " | " << sci(r.max_violation) << " / " << sci(r.max_violation_ipopt) << " | "
         << sci(r.max_cold_warm_dx) << " | " << r.nonoptimal_warm << " / " << r.nonoptimal_cold << " |\n";
    }
  }
  bool any_fp = false;
  for (const auto& r : reports) any_fp = any_fp || r.has_footprint;
  if (any_fp) {
    md << "\n### Footprint\n\n";
    md << "| variant | sizeof(Workspace) | .text bytes | stack of solve() | largest frame | all frames (bound) | compile time |\n";
    md << "| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    auto num = [](long v) { return v < 0 ? std::string("?") : std::to_string(v); };
    for (const auto& r : reports) {
      if (!r.has_footprint) continue;
      const auto& f = r.footprint;
      md << "| " << r.variant << " | " << f.workspace_bytes << " (" << fmt("%.1f", f.workspace_bytes / 1024.0)
         << " KiB) | " << num(f.text_bytes) << " | " << num(f.stack_solve_bytes)
         << (f.stack_qualifier.empty() ? "" : " (" + f.stack_qualifier + ")") << " | " << num(f.stack_max_bytes)
         << " | " << num(f.stack_total_bytes) << " | " << (f.compile_seconds < 0 ? std::string("not measured") : fmt("%.2f s", f.compile_seconds))
         << " |\n";
    }
  }
  return md.str();
}

std::string json_report(const MachineInfo& mi, const std::vector<VariantReport>& reports,
                        const ReportOptions& options) {
  nlohmann::json j;
  j["machine"] = {{"cpu", mi.cpu}, {"nproc", mi.nproc}};
  j["build"] = {{"type", mi.build_type}, {"cxx_flags_release", mi.cxx_flags_release}, {"compiler", mi.compiler}};
  j["date"] = mi.date;
  if (options.calibration_us > 0) j["calibration"] = {{"eigen_cholesky_solve_median_us", options.calibration_us},
                                                      {"size", kCalibrationSize}, {"repeats", kCalibrationRepeats}};
  j["command"] = options.command;
  j["notes"] = options.notes;
  j["units"] = "microseconds; per-QP minimum over `repeats` repetitions in each of `passes` passes";
  auto& arr = j["variants"] = nlohmann::json::array();
  for (const auto& r : reports) {
    nlohmann::json v;
    v["variant"] = r.variant;
    v["run"] = {{"table", r.table}, {"label", r.label}, {"plant", r.plant}, {"strategy", r.strategy},
                {"completed", r.completed}};
    v["n"] = r.n;
    v["m"] = r.m;
    v["qps"] = r.steps;
    v["repeats"] = r.repeats;
    v["passes"] = r.passes;
    v["time_us"] = {{"check_input", stats_json(r.check)}, {"linearize", stats_json(r.linearize)},
                    {"condense", stats_json(r.condense)}, {"solve_qp_warm", stats_json(r.qp_warm)},
                    {"solve_qp_cold", stats_json(r.qp_cold)}, {"recover", stats_json(r.recover)},
                    {"step_warm", stats_json(r.step_warm)}, {"step_cold", stats_json(r.step_cold)}};
    v["iterations"] = {{"warm", stats_json(r.iterations_warm)}, {"cold", stats_json(r.iterations_cold)}};
    v["nonoptimal"] = {{"warm", r.nonoptimal_warm}, {"cold", r.nonoptimal_cold}};
    v["max_cold_warm_dx"] = r.max_cold_warm_dx;
    v["shift_warm_start"] = r.shift_warm_start;
    v["ipopt"] = {{"every", r.ipopt_every},
                  {"count", r.ipopt_count},
                  {"not_ok", r.ipopt_failures},
                  {"time_us", stats_json(r.ipopt)},
                  {"subset_time_us",
                   {{"solve_qp_warm", stats_json(r.qp_warm_subset)},
                    {"solve_qp_cold", stats_json(r.qp_cold_subset)},
                    {"step_warm", stats_json(r.step_warm_subset)}}},
                  {"ratio_median",
                   {{"solve_qp_warm", r.ratio_qp_warm}, {"solve_qp_cold", r.ratio_qp_cold}, {"step_warm", r.ratio_step_warm}}},
                  {"min_ratio_solve_qp_warm", r.min_ratio_qp_warm},
                  {"max_abs_du", r.max_du},
                  {"max_rel_objective", r.max_rel_objective},
                  {"max_violation_ours", r.max_violation},
                  {"max_violation_ipopt", r.max_violation_ipopt}};
    if (r.has_footprint)
      v["footprint"] = {{"workspace_bytes", r.footprint.workspace_bytes},
                        {"text_bytes", r.footprint.text_bytes},
                        {"stack_solve_bytes", r.footprint.stack_solve_bytes},
                        {"stack_solve_qualifier", r.footprint.stack_qualifier},
                        {"stack_max_frame_bytes", r.footprint.stack_max_bytes},
                        {"stack_all_frames_bytes", r.footprint.stack_total_bytes},
                        {"compile_seconds", r.footprint.compile_seconds}};
    arr.push_back(v);
  }
  return j.dump(2) + "\n";
}

}  // namespace mpcbench
